#include "vnect/io/hands_json.h"

#include <string>

namespace vnect::jsonl {
namespace {

using Landmarks = std::array<Eigen::Vector3d, kNumHandLandmarks>;

nlohmann::json LandmarksToJson(const Landmarks& landmarks) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector3d& p : landmarks) out.push_back(VectorToJson<3>(p));
  return out;
}

nlohmann::json HandToJson(const std::optional<HandObservation>& hand) {
  if (!hand) return nullptr;
  return {{"landmarks", LandmarksToJson(hand->landmarks_px)},
          {"world_landmarks", LandmarksToJson(hand->world_landmarks_mm)},
          {"tracked", hand->tracked},
          {"score", Round(hand->score, 4)}};
}

StatusOr<Landmarks> GetLandmarks(const nlohmann::json& hand, const char* key,
                                 const std::string& field, const Location& where) {
  const std::string name = field + "." + key;
  const auto it = hand.find(key);
  if (it == hand.end()) return FieldError(where, name, "missing");
  if (!it->is_array() || it->size() != kNumHandLandmarks) {
    return FieldError(where, name,
                      "expected an array of " + std::to_string(kNumHandLandmarks) + " landmarks");
  }
  Landmarks out;
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    VNECT_ASSIGN_OR_RETURN(out[i],
                           GetVector<3>((*it)[i], name + "[" + std::to_string(i) + "]", where));
  }
  return out;
}

StatusOr<std::optional<HandObservation>> HandFromJson(const nlohmann::json& value,
                                                      const std::string& field,
                                                      const Location& where) {
  if (value.is_null()) return std::optional<HandObservation>();
  if (!value.is_object()) return FieldError(where, field, "expected an object or null");
  HandObservation hand;
  VNECT_ASSIGN_OR_RETURN(hand.landmarks_px, GetLandmarks(value, "landmarks", field, where));
  VNECT_ASSIGN_OR_RETURN(hand.world_landmarks_mm,
                         GetLandmarks(value, "world_landmarks", field, where));
  const auto tracked = value.find("tracked");
  if (tracked == value.end() || !tracked->is_boolean()) {
    return FieldError(where, field + ".tracked", "expected true or false");
  }
  hand.tracked = tracked->get<bool>();
  const auto score = value.find("score");
  if (score == value.end()) return FieldError(where, field + ".score", "missing");
  VNECT_ASSIGN_OR_RETURN(hand.score, GetFiniteDouble(*score, field + ".score", where));
  if (hand.score < 0.0 || hand.score > 1.0) {
    return FieldError(where, field + ".score", "expected a value in [0, 1]");
  }
  return std::optional<HandObservation>(hand);
}

}  // namespace

nlohmann::json HandsToJson(const Hands& hands) {
  return {{"left", HandToJson(hands.left)}, {"right", HandToJson(hands.right)}};
}

StatusOr<Hands> HandsFromJson(const nlohmann::json& value, const std::string& field,
                              const Location& where) {
  if (!value.is_object()) return FieldError(where, field, "expected an object");
  const auto side = [&](const char* key) -> StatusOr<std::optional<HandObservation>> {
    const auto it = value.find(key);
    if (it == value.end()) return FieldError(where, field + "." + key, "missing");
    return HandFromJson(*it, field + "." + key, where);
  };
  Hands hands;
  VNECT_ASSIGN_OR_RETURN(hands.left, side("left"));
  VNECT_ASSIGN_OR_RETURN(hands.right, side("right"));
  return hands;
}

}  // namespace vnect::jsonl
