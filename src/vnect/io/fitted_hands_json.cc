#include "vnect/io/fitted_hands_json.h"

#include <string>

namespace vnect::jsonl {
namespace {

constexpr const char* kPositions = "hand_joints_3d_global";
constexpr const char* kRotations = "hand_joint_rotations";
constexpr const char* kTracked = "hands_tracked";

// Reads `key` as an array of `count` vectors of Dims finite numbers.
template <int Dims>
StatusOr<std::vector<Eigen::Matrix<double, Dims, 1>>> GetVectors(const nlohmann::json& line,
                                                                 const char* key, size_t count,
                                                                 const Location& where) {
  const auto it = line.find(key);
  if (it == line.end()) return FieldError(where, key, "missing");
  if (!it->is_array() || it->size() != count) {
    return FieldError(where, key, "expected " + std::to_string(count) + " entries");
  }
  std::vector<Eigen::Matrix<double, Dims, 1>> out(count);
  for (size_t i = 0; i < count; ++i) {
    VNECT_ASSIGN_OR_RETURN(out[i], GetVector<Dims>((*it)[i], std::string(key) + "[" +
                                                                 std::to_string(i) + "]", where));
  }
  return out;
}

}  // namespace

void AddFittedHands(const SkeletonPose& pose, bool rotations, nlohmann::json* line) {
  if (!pose.hands_tracked.has_value()) return;
  nlohmann::json positions = nlohmann::json::array();
  for (const Eigen::Vector3d& p : pose.extra_joints_3d_global_mm) positions.push_back(VectorToJson<3>(p));
  (*line)[kPositions] = std::move(positions);
  if (rotations) {
    nlohmann::json out = nlohmann::json::array();
    for (const Eigen::Quaterniond& q : pose.extra_joint_rotations) {
      out.push_back({Round(q.w(), 6), Round(q.x(), 6), Round(q.y(), 6), Round(q.z(), 6)});
    }
    (*line)[kRotations] = std::move(out);
  }
  (*line)[kTracked] = {{"left", pose.hands_tracked->left}, {"right", pose.hands_tracked->right}};
}

Status ReadFittedHands(const nlohmann::json& line, const Location& where, SkeletonPose* pose) {
  const auto tracked = line.find(kTracked);
  if (tracked == line.end()) return OkStatus();
  HandsTracked hands;
  for (const char* side : {"left", "right"}) {
    const auto it = tracked->is_object() ? tracked->find(side) : tracked->end();
    if (it == tracked->end() || !it->is_boolean()) {
      return FieldError(where, std::string(kTracked) + "." + side, "expected true or false");
    }
    (std::string(side) == "left" ? hands.left : hands.right) = it->get<bool>();
  }
  const auto positions = line.find(kPositions);
  if (positions == line.end() || !positions->is_array()) {
    return FieldError(where, kPositions, "expected an array with hands_tracked");
  }
  const size_t count = positions->size();
  VNECT_ASSIGN_OR_RETURN(pose->extra_joints_3d_global_mm, GetVectors<3>(line, kPositions, count, where));
  pose->extra_joint_rotations.assign(count, Eigen::Quaterniond::Identity());
  if (line.contains(kRotations)) {
    VNECT_ASSIGN_OR_RETURN(const auto rotations, GetVectors<4>(line, kRotations, count, where));
    for (size_t i = 0; i < count; ++i) {
      const Eigen::Vector4d& q = rotations[i];
      if (!(q.norm() > 0.5)) {
        return FieldError(where, std::string(kRotations) + "[" + std::to_string(i) + "]",
                          "not a unit quaternion");
      }
      pose->extra_joint_rotations[i] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
    }
  }
  pose->hands_tracked = hands;
  return OkStatus();
}

}  // namespace vnect::jsonl
