#pragma once

// For libFuzzer targets of readers that take a path (header-only; not part of any library).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace vnect::testing {

// A folder of this fuzzer process's own under the system's temporary directory (libFuzzer's
// -fork/-jobs modes run several processes, which must not overwrite each other's inputs). It is
// removed when the process exits normally; after a crash it stays, with the input that crashed.
inline const std::filesystem::path& FuzzDir() {
  struct Folder {
    Folder()
        : path(std::filesystem::temp_directory_path() /
               ("vnect_fuzz_" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
    std::filesystem::path path;
  };
  static const Folder folder;
  return folder.path;
}

// Writes one fuzz input to FuzzDir()/file_name and returns the file's path.
inline std::string WriteFuzzInput(const uint8_t* data, size_t size, const std::string& file_name) {
  const std::filesystem::path path = FuzzDir() / file_name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

}  // namespace vnect::testing
