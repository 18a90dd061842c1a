#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "vnect/core/joints.h"
#include "vnect/core/status.h"

// Shared plumbing of the project's JSON Lines formats (observation and pose lines): reading a file
// line by line, and typed field access whose errors name the file, the line and the field.
namespace vnect::jsonl {

// Where a value came from, for error messages: "obs.jsonl:12: field 'keypoints_2d[3][2]': ...".
struct Location {
  std::string file;
  int64_t line = 0;  // 1-based.
};

// An INVALID_ARGUMENT error "file:line: field 'field': what".
Status FieldError(const Location& where, std::string_view field, std::string_view what);

// Reads a JSON Lines file one non-blank line at a time. Thread-compatible.
class LineReader {
 public:
  static StatusOr<LineReader> Open(const std::string& path);

  // The next non-blank line parsed as a JSON object, or nullopt at the end of the file.
  // A line that is not valid JSON, or not an object, is an error naming file and line.
  StatusOr<std::optional<nlohmann::json>> Next();

  // The location of the line last returned by Next().
  const Location& location() const { return location_; }

 private:
  explicit LineReader(std::unique_ptr<std::ifstream> in, std::string path);

  std::unique_ptr<std::ifstream> in_;
  Location location_;
};

// Checks that frame and timestamp_us strictly increase from one line to the next.
class OrderCheck {
 public:
  Status Check(const Location& where, int64_t frame, int64_t timestamp_us);

 private:
  std::optional<int64_t> previous_frame_;
  int64_t previous_timestamp_us_ = 0;
};

// Typed access to required fields of a line's object.
StatusOr<int64_t> GetInt(const nlohmann::json& object, const char* key, const Location& where);
StatusOr<double> GetFiniteDouble(const nlohmann::json& value, const std::string& field,
                                 const Location& where);

// Reads `key` as an array of kNumJoints arrays of `Dims` finite numbers.
template <int Dims>
StatusOr<std::array<Eigen::Matrix<double, Dims, 1>, kNumJoints>> GetJointArray(
    const nlohmann::json& object, const char* key, const Location& where);

// Reads a fixed-size array of finite numbers (e.g. "root_mm": [x, y, z]).
template <int Dims>
StatusOr<Eigen::Matrix<double, Dims, 1>> GetVector(const nlohmann::json& value,
                                                   const std::string& field, const Location& where);

// Rounds to a fixed number of decimals, so lines stay short and diffable; 3 decimals keep
// positions to 1 µm and pixels to 1/1000 px, far below any error the pipeline can reach.
double Round(double value, int decimals = 3);

// Writes a value array as JSON, rounded.
template <int Dims>
nlohmann::json VectorToJson(const Eigen::Matrix<double, Dims, 1>& v, int decimals = 3) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < Dims; ++i) out.push_back(Round(v[i], decimals));
  return out;
}

template <int Dims>
nlohmann::json JointArrayToJson(
    const std::array<Eigen::Matrix<double, Dims, 1>, kNumJoints>& joints, int decimals = 3) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& j : joints) out.push_back(VectorToJson<Dims>(j, decimals));
  return out;
}

}  // namespace vnect::jsonl
