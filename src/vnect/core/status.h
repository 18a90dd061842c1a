#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

#include <glog/logging.h>

namespace vnect {

// What went wrong, coarse enough for a caller to branch on; the message says the rest.
enum class StatusCode {
  kOk = 0,
  kInvalidArgument,   // The caller passed something malformed (bad flag, NaN, wrong size).
  kNotFound,          // A file, camera, model or tensor does not exist.
  kDataLoss,          // A file exists but is truncated or corrupt.
  kFailedPrecondition,  // The system is not in a state to do this (e.g. models not fetched).
  kOutOfRange,        // Reading past the end of a stream.
  kUnavailable,       // A device or network endpoint cannot be used now.
  kInternal,          // A broken invariant that we could still report.
  kUnimplemented,     // A feature or model op this build does not support.
};

const char* StatusCodeName(StatusCode code);

// A recoverable error, or success. Messages are written for the user: they name the file, line and
// field where there is one, and say what to do where we know.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "NOT_FOUND: cannot open 'x.mp4'" style, for logs and the CLI.
  std::string ToString() const;

  // Returns a copy with "context: " put in front of the message, for adding where an error happened.
  Status WithContext(const std::string& context) const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status OkStatus() { return Status(); }
inline Status InvalidArgumentError(std::string m) { return {StatusCode::kInvalidArgument, std::move(m)}; }
inline Status NotFoundError(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
inline Status DataLossError(std::string m) { return {StatusCode::kDataLoss, std::move(m)}; }
inline Status FailedPreconditionError(std::string m) {
  return {StatusCode::kFailedPrecondition, std::move(m)};
}
inline Status OutOfRangeError(std::string m) { return {StatusCode::kOutOfRange, std::move(m)}; }
inline Status UnavailableError(std::string m) { return {StatusCode::kUnavailable, std::move(m)}; }
inline Status InternalError(std::string m) { return {StatusCode::kInternal, std::move(m)}; }
inline Status UnimplementedError(std::string m) { return {StatusCode::kUnimplemented, std::move(m)}; }

// A value or the Status that says why there is none.
template <typename T>
class [[nodiscard]] StatusOr {
 public:
  StatusOr(const T& value) : value_(value) {}             // NOLINT: implicit like absl::StatusOr.
  StatusOr(T&& value) : value_(std::move(value)) {}       // NOLINT
  StatusOr(const Status& status) : status_(status) {      // NOLINT
    CHECK(!status.ok()) << "StatusOr constructed from an OK status without a value";
  }

  bool ok() const { return value_.has_value(); }
  const Status& status() const { return status_; }

  const T& value() const& { CHECK(ok()) << status_.ToString(); return *value_; }
  T& value() & { CHECK(ok()) << status_.ToString(); return *value_; }
  T&& value() && { CHECK(ok()) << status_.ToString(); return std::move(*value_); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  T&& operator*() && { return std::move(*this).value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace vnect

#define VNECT_STATUS_CONCAT_INNER(a, b) a##b
#define VNECT_STATUS_CONCAT(a, b) VNECT_STATUS_CONCAT_INNER(a, b)

// Returns from the enclosing function if `expr` (a Status) is not OK.
#define VNECT_RETURN_IF_ERROR(expr)               \
  do {                                            \
    ::vnect::Status vnect_status_ = (expr);       \
    if (!vnect_status_.ok()) return vnect_status_; \
  } while (false)

// `VNECT_ASSIGN_OR_RETURN(auto x, MakeX());` declares x from a StatusOr or returns its error.
#define VNECT_ASSIGN_OR_RETURN(lhs, expr) \
  VNECT_ASSIGN_OR_RETURN_IMPL(VNECT_STATUS_CONCAT(vnect_statusor_, __LINE__), lhs, expr)
#define VNECT_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                                \
  if (!tmp.ok()) return tmp.status();               \
  lhs = std::move(tmp).value()
