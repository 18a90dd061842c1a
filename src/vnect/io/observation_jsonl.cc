#include "vnect/io/observation_jsonl.h"

#include <string>
#include <utility>

#include "vnect/io/hands_json.h"

namespace vnect {

using jsonl::FieldError;
using jsonl::Location;

StatusOr<Observation> ObservationFromJson(const nlohmann::json& line, const Location& where) {
  Observation obs;
  VNECT_ASSIGN_OR_RETURN(obs.frame, jsonl::GetInt(line, "frame", where));
  if (obs.frame < 0) return FieldError(where, "frame", "must be >= 0");
  VNECT_ASSIGN_OR_RETURN(obs.timestamp_us, jsonl::GetInt(line, "timestamp_us", where));

  const auto size_it = line.find("image_size");
  if (size_it == line.end()) return FieldError(where, "image_size", "missing");
  // Bounded, so that the values fit the int they are read into (4294967936 read as 640 before).
  constexpr int64_t kMaxImageSide = 1 << 16;
  const auto is_side = [](const nlohmann::json& v) {
    return v.is_number_integer() && v.get<int64_t>() > 0 && v.get<int64_t>() <= kMaxImageSide;
  };
  if (!size_it->is_array() || size_it->size() != 2 || !is_side((*size_it)[0]) ||
      !is_side((*size_it)[1])) {
    return FieldError(where, "image_size",
                      "expected [width, height] as two integers in 1.." +
                          std::to_string(kMaxImageSide) + ", got " + size_it->dump());
  }
  obs.image_size = {(*size_it)[0].get<int>(), (*size_it)[1].get<int>()};

  VNECT_ASSIGN_OR_RETURN(const auto keypoints,
                         jsonl::GetJointArray<3>(line, "keypoints_2d", where));
  for (int j = 0; j < kNumJoints; ++j) {
    const double conf = keypoints[j].z();
    if (conf < 0.0 || conf > 1.0) {
      return FieldError(where, "keypoints_2d[" + std::to_string(j) + "][2]",
                        "confidence " + std::to_string(conf) + " is outside [0, 1]");
    }
    obs.keypoints_2d[j] = {keypoints[j].head<2>(), conf};
  }
  VNECT_ASSIGN_OR_RETURN(obs.joints_3d_mm, jsonl::GetJointArray<3>(line, "joints_3d", where));
  // Optional: lines without it (every file before issue 9) have no hands.
  const auto hands_it = line.find("hands");
  if (hands_it != line.end()) {
    VNECT_ASSIGN_OR_RETURN(obs.hands, jsonl::HandsFromJson(*hands_it, "hands", where));
  }
  return obs;
}

nlohmann::json ObservationToJson(const Observation& observation) {
  nlohmann::json keypoints = nlohmann::json::array();
  for (const Keypoint2D& k : observation.keypoints_2d) {
    keypoints.push_back(
        {jsonl::Round(k.px.x()), jsonl::Round(k.px.y()), jsonl::Round(k.confidence)});
  }
  nlohmann::json out;
  out["frame"] = observation.frame;
  out["timestamp_us"] = observation.timestamp_us;
  out["image_size"] = {observation.image_size.x(), observation.image_size.y()};
  out["keypoints_2d"] = std::move(keypoints);
  out["joints_3d"] = jsonl::JointArrayToJson<3>(observation.joints_3d_mm);
  if (observation.hands.left || observation.hands.right) {
    out["hands"] = jsonl::HandsToJson(observation.hands);
  }
  return out;
}

StatusOr<ObservationReader> ObservationReader::Open(const std::string& path) {
  VNECT_ASSIGN_OR_RETURN(auto lines, jsonl::LineReader::Open(path));
  return ObservationReader(std::move(lines));
}

StatusOr<std::optional<Observation>> ObservationReader::Next() {
  VNECT_ASSIGN_OR_RETURN(const std::optional<nlohmann::json> line, lines_.Next());
  if (!line.has_value()) return std::optional<Observation>();
  const Location& where = lines_.location();
  VNECT_ASSIGN_OR_RETURN(Observation obs, ObservationFromJson(*line, where));
  VNECT_RETURN_IF_ERROR(order_.Check(where, obs.frame, obs.timestamp_us));
  return std::optional<Observation>(std::move(obs));
}

StatusOr<std::vector<Observation>> ReadObservations(const std::string& path) {
  VNECT_ASSIGN_OR_RETURN(ObservationReader reader, ObservationReader::Open(path));
  std::vector<Observation> out;
  while (true) {
    VNECT_ASSIGN_OR_RETURN(std::optional<Observation> obs, reader.Next());
    if (!obs.has_value()) return out;
    out.push_back(std::move(*obs));
  }
}

void WriteObservationLine(const Observation& observation, std::ostream& out) {
  out << ObservationToJson(observation).dump() << '\n';
}

}  // namespace vnect
