#pragma once

#include <fstream>
#include <memory>
#include <string>

#include "vnect/core/status.h"

namespace vnect {

// An output file that appears under its final name only when complete. Everything is written to
// `path.tmp`; Commit() flushes, closes and renames it to `path`. If Commit() is never called (an
// error, an early return), the destructor removes `path.tmp`, so no partial output is ever left
// looking complete. Every tool that writes output files uses this. Move-only, thread-compatible.
class AtomicOutputFile {
 public:
  // Creates `path.tmp` for writing. Fails if it cannot be created (missing folder, permissions)
  // or if `path` is a folder (which the rename at Commit() could not replace).
  static StatusOr<AtomicOutputFile> Open(const std::string& path);

  AtomicOutputFile(AtomicOutputFile&&) noexcept;
  AtomicOutputFile& operator=(AtomicOutputFile&&) noexcept;
  ~AtomicOutputFile();  // Removes the temporary file unless committed.

  // Where to write. Stream errors are reported by Commit(), and by WriteStatus() as they happen.
  std::ostream& stream() { return *stream_; }

  // An error once a write has failed (the disk is full, the file is over the size limit): a
  // writer that checks it after each record stops at the first lost one instead of working on
  // to a Commit() that must fail. The stream buffers, so it shows within a buffer's worth.
  Status WriteStatus() const;

  // Flushes and renames the temporary file to the final path. After a failure the temporary file is
  // removed and the final path is untouched. Call at most once.
  Status Commit();

  const std::string& path() const { return path_; }

 private:
  AtomicOutputFile(std::string path, std::unique_ptr<std::ofstream> stream);
  void Discard();

  std::string path_;
  std::unique_ptr<std::ofstream> stream_;  // Null once committed or discarded.
};

}  // namespace vnect
