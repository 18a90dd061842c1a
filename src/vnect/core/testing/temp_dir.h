#pragma once

// For tests that write files (header-only; not part of any library).

#include <unistd.h>

#include <filesystem>
#include <string>

namespace vnect::testing {

// An empty folder `vnect_<suite>_<name>_<pid>` under the system's temporary directory. The
// process id keeps test runs of several checkouts on one machine (which share /tmp) from clearing
// each other's outputs.
inline std::filesystem::path FreshTempDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("vnect_" + suite + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace vnect::testing
