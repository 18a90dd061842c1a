#include "vnect/io/atomic_output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

namespace vnect {
namespace {

std::string TempPath(const std::string& path) { return path + ".tmp"; }

}  // namespace

StatusOr<AtomicOutputFile> AtomicOutputFile::Open(const std::string& path) {
  // A folder in the way would fail only at Commit(), after all the work.
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    return InvalidArgumentError("cannot write output file '" + path + "': it is a folder");
  }
  auto stream = std::make_unique<std::ofstream>(TempPath(path), std::ios::binary | std::ios::trunc);
  if (!stream->is_open()) {
    return NotFoundError("cannot create output file '" + TempPath(path) + "': " +
                         std::strerror(errno) + " (does its folder exist and is it writable?)");
  }
  return AtomicOutputFile(path, std::move(stream));
}

AtomicOutputFile::AtomicOutputFile(std::string path, std::unique_ptr<std::ofstream> stream)
    : path_(std::move(path)), stream_(std::move(stream)) {}

AtomicOutputFile::AtomicOutputFile(AtomicOutputFile&& other) noexcept
    : path_(std::move(other.path_)), stream_(std::move(other.stream_)) {}

AtomicOutputFile& AtomicOutputFile::operator=(AtomicOutputFile&& other) noexcept {
  if (this != &other) {
    Discard();
    path_ = std::move(other.path_);
    stream_ = std::move(other.stream_);
  }
  return *this;
}

AtomicOutputFile::~AtomicOutputFile() { Discard(); }

void AtomicOutputFile::Discard() {
  if (stream_ == nullptr) return;
  stream_->close();
  stream_.reset();
  std::remove(TempPath(path_).c_str());
}

Status AtomicOutputFile::WriteStatus() const {
  if (stream_ != nullptr && !stream_->good()) {
    return DataLossError("writing '" + TempPath(path_) + "' failed (disk full, or over the file " +
                         "size limit?); '" + path_ + "' will not be written");
  }
  return OkStatus();
}

Status AtomicOutputFile::Commit() {
  CHECK(stream_ != nullptr) << "AtomicOutputFile::Commit called twice for " << path_;
  stream_->flush();
  const bool write_ok = stream_->good();
  stream_->close();
  const bool close_ok = !stream_->fail();
  stream_.reset();
  const std::string tmp = TempPath(path_);
  if (!write_ok || !close_ok) {
    std::remove(tmp.c_str());
    return DataLossError("writing '" + tmp + "' failed (disk full?); '" + path_ +
                         "' was not written");
  }
  if (std::rename(tmp.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    return DataLossError("cannot rename '" + tmp + "' to '" + path_ + "': " + reason);
  }
  return OkStatus();
}

}  // namespace vnect
