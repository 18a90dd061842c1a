#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "vnect/core/observation.h"
#include "vnect/core/status.h"
#include "vnect/io/jsonl.h"

namespace vnect {

// The observation line (docs/data_formats.md), one per frame:
//   {"frame": int, "timestamp_us": int, "image_size": [W, H],
//    "keypoints_2d": [[u, v, conf] ×21], "joints_3d": [[x, y, z] ×21], "hands": {...}}
// Pixels in the project's image convention, conf in [0, 1] (0 = missing), joints_3d root-relative
// in mm with camera-aligned axes; joint order as core/joints.h; "hands" optional (io/hands_json.h;
// absent: no hands, written only when a hand was looked for). Unknown fields are ignored.

// Parses one observation line's object; errors name where.file, where.line and the field.
StatusOr<Observation> ObservationFromJson(const nlohmann::json& line, const jsonl::Location& where);
nlohmann::json ObservationToJson(const Observation& observation);

// Streams observations from a JSON Lines file, checking each line and that frame and
// timestamp_us strictly increase from line to line.
class ObservationReader {
 public:
  static StatusOr<ObservationReader> Open(const std::string& path);

  // The next observation, nullopt at the end of the file, or the first error.
  StatusOr<std::optional<Observation>> Next();

 private:
  explicit ObservationReader(jsonl::LineReader lines) : lines_(std::move(lines)) {}

  jsonl::LineReader lines_;
  jsonl::OrderCheck order_;
};

// Reads a whole observation file.
StatusOr<std::vector<Observation>> ReadObservations(const std::string& path);

// Writes one line (with a trailing newline).
void WriteObservationLine(const Observation& observation, std::ostream& out);

}  // namespace vnect
