#include "vnect/io/pose_jsonl.h"

#include <cmath>
#include <string>
#include <utility>

#include "vnect/io/fitted_hands_json.h"

namespace vnect {

using jsonl::FieldError;
using jsonl::Location;

std::string_view TrackingStateName(TrackingState state) {
  switch (state) {
    case TrackingState::kUntracked:
      return "untracked";
    case TrackingState::kDetected:
      return "detected";
    case TrackingState::kTracked:
      return "tracked";
  }
  LOG(FATAL) << "unknown TrackingState " << static_cast<int>(state);
}

namespace {

nlohmann::json GroundToJson(const GroundEstimate& ground) {
  nlohmann::json out = {{"state", GroundStateName(ground.state)}};
  if (ground.plane.has_value()) {
    // 6 decimals: a unit normal to 1e-6 is a tilt below 1e-4 degrees.
    out["normal"] = jsonl::VectorToJson<3>(ground.plane->normal, 6);
    out["offset_mm"] = jsonl::Round(ground.plane->offset_mm);
  } else {
    out["normal"] = nullptr;
    out["offset_mm"] = nullptr;
  }
  return out;
}

StatusOr<GroundEstimate> GroundFromJson(const nlohmann::json& value, const Location& where) {
  if (!value.is_object()) return FieldError(where, "ground", "expected an object");
  GroundEstimate ground;
  const auto state = value.find("state");
  if (state == value.end() || !state->is_string()) {
    return FieldError(where, "ground.state", "expected \"estimating\", \"estimated\" or \"given\"");
  }
  const std::optional<GroundState> parsed = GroundStateFromName(state->get<std::string>());
  if (!parsed.has_value()) {
    return FieldError(where, "ground.state",
                      "expected \"estimating\", \"estimated\" or \"given\", got " + state->dump());
  }
  ground.state = *parsed;
  const auto normal = value.find("normal");
  if (normal == value.end() || normal->is_null()) {
    if (ground.state != GroundState::kEstimating) {
      return FieldError(where, "ground.normal", "required unless the state is \"estimating\"");
    }
    return ground;
  }
  GroundPlane plane;
  VNECT_ASSIGN_OR_RETURN(plane.normal, jsonl::GetVector<3>(*normal, "ground.normal", where));
  if (std::abs(plane.normal.norm() - 1.0) > 1e-3) {
    return FieldError(where, "ground.normal", "not a unit vector");
  }
  plane.normal.normalize();
  if (!value.contains("offset_mm")) return FieldError(where, "ground.offset_mm", "missing");
  VNECT_ASSIGN_OR_RETURN(plane.offset_mm,
                         jsonl::GetFiniteDouble(value["offset_mm"], "ground.offset_mm", where));
  ground.plane = plane;
  return ground;
}

StatusOr<FootContacts> ContactsFromJson(const nlohmann::json& value, const Location& where) {
  if (!value.is_object()) return FieldError(where, "contacts", "expected an object");
  FootContacts contacts;
  for (int i = 0; i < kNumFootPoints; ++i) {
    const std::string name(kJointName[kFootJoints[i]]);
    const auto it = value.find(name);
    if (it == value.end() || !it->is_boolean()) {
      return FieldError(where, "contacts." + name, "expected true or false");
    }
    contacts[i] = it->get<bool>();
  }
  return contacts;
}

}  // namespace

nlohmann::json PoseToJson(const SkeletonPose& pose, const PoseLineOptions& options) {
  nlohmann::json out;
  out["frame"] = pose.frame;
  out["timestamp_us"] = pose.timestamp_us;
  out["state"] = TrackingStateName(pose.state);
  if (pose.state == TrackingState::kUntracked) return out;
  out["joints_3d_global"] = jsonl::JointArrayToJson<3>(pose.joints_3d_global_mm);
  out["root_mm"] = jsonl::VectorToJson<3>(pose.root_mm);
  out["joints_3d"] = jsonl::JointArrayToJson<3>(pose.joints_3d_mm);
  if (options.rotations) {
    nlohmann::json rotations = nlohmann::json::array();
    for (const Eigen::Quaterniond& q : pose.joint_rotations) {
      // 6 decimals: 1e-6 in a unit quaternion is about 1e-4 degrees.
      rotations.push_back({jsonl::Round(q.w(), 6), jsonl::Round(q.x(), 6), jsonl::Round(q.y(), 6),
                           jsonl::Round(q.z(), 6)});
    }
    out["joint_rotations"] = std::move(rotations);
  }
  if (options.fit) {
    out["fit"] = {{"iterations", pose.fit.iterations},
                  {"cost", pose.fit.cost},
                  {"time_us", pose.fit.time_us}};
  }
  if (pose.joint_confidence.has_value()) {
    nlohmann::json confidence = nlohmann::json::array();
    for (double c : *pose.joint_confidence) confidence.push_back(jsonl::Round(c));
    out["joint_confidence"] = std::move(confidence);
  }
  if (pose.keypoints_2d.has_value()) {
    nlohmann::json keypoints = nlohmann::json::array();
    for (const Keypoint2D& k : *pose.keypoints_2d) {
      keypoints.push_back(
          {jsonl::Round(k.px.x()), jsonl::Round(k.px.y()), jsonl::Round(k.confidence)});
    }
    out["keypoints_2d"] = std::move(keypoints);
  }
  if (pose.box.has_value()) {
    out["box"] = {jsonl::Round(pose.box->x_min), jsonl::Round(pose.box->y_min),
                  jsonl::Round(pose.box->x_max), jsonl::Round(pose.box->y_max)};
  }
  if (pose.ground.has_value()) out["ground"] = GroundToJson(*pose.ground);
  if (pose.contacts.has_value()) {
    nlohmann::json contacts = nlohmann::json::object();
    for (int i = 0; i < kNumFootPoints; ++i) {
      contacts[std::string(kJointName[kFootJoints[i]])] = (*pose.contacts)[i];
    }
    out["contacts"] = std::move(contacts);
  }
  if (pose.joints_3d_world_mm.has_value()) {
    out["joints_3d_world"] = jsonl::JointArrayToJson<3>(*pose.joints_3d_world_mm);
  }
  jsonl::AddFittedHands(pose, options.rotations, &out);
  return out;
}

StatusOr<SkeletonPose> PoseFromJson(const nlohmann::json& line, const Location& where) {
  SkeletonPose pose;
  VNECT_ASSIGN_OR_RETURN(pose.frame, jsonl::GetInt(line, "frame", where));
  if (pose.frame < 0) return FieldError(where, "frame", "must be >= 0");
  VNECT_ASSIGN_OR_RETURN(pose.timestamp_us, jsonl::GetInt(line, "timestamp_us", where));
  pose.state = TrackingState::kTracked;
  if (const auto it = line.find("state"); it != line.end()) {
    const std::string name = it->is_string() ? it->get<std::string>() : std::string();
    if (name == "untracked") {
      pose.state = TrackingState::kUntracked;
    } else if (name == "detected") {
      pose.state = TrackingState::kDetected;
    } else if (name != "tracked") {
      return FieldError(where, "state",
                        "expected \"tracked\", \"detected\" or \"untracked\", got " + it->dump());
    }
  }
  for (Eigen::Quaterniond& q : pose.joint_rotations) q.setIdentity();
  if (pose.state == TrackingState::kUntracked) return pose;

  VNECT_ASSIGN_OR_RETURN(pose.joints_3d_global_mm,
                         jsonl::GetJointArray<3>(line, "joints_3d_global", where));
  pose.root_mm = pose.joints_3d_global_mm[kRootJoint];
  if (const auto it = line.find("root_mm"); it != line.end()) {
    VNECT_ASSIGN_OR_RETURN(pose.root_mm, jsonl::GetVector<3>(*it, "root_mm", where));
  }
  if (line.contains("joints_3d")) {
    VNECT_ASSIGN_OR_RETURN(pose.joints_3d_mm, jsonl::GetJointArray<3>(line, "joints_3d", where));
  } else {
    for (int j = 0; j < kNumJoints; ++j) {
      pose.joints_3d_mm[j] = pose.joints_3d_global_mm[j] - pose.root_mm;
    }
  }
  if (line.contains("joint_rotations")) {
    VNECT_ASSIGN_OR_RETURN(const auto wxyz,
                           jsonl::GetJointArray<4>(line, "joint_rotations", where));
    for (int j = 0; j < kNumJoints; ++j) {
      const double norm = wxyz[j].norm();
      if (std::abs(norm - 1.0) > 1e-3) {
        return FieldError(where, "joint_rotations[" + std::to_string(j) + "]",
                          "not a unit quaternion [w, x, y, z] (norm " + std::to_string(norm) + ")");
      }
      pose.joint_rotations[j] =
          Eigen::Quaterniond(wxyz[j][0], wxyz[j][1], wxyz[j][2], wxyz[j][3]).normalized();
    }
  }
  if (const auto it = line.find("fit"); it != line.end()) {
    if (!it->is_object()) return FieldError(where, "fit", "expected an object");
    VNECT_ASSIGN_OR_RETURN(const int64_t iterations, jsonl::GetInt(*it, "iterations", where));
    pose.fit.iterations = static_cast<int>(iterations);
    if (!it->contains("cost")) return FieldError(where, "fit.cost", "missing");
    VNECT_ASSIGN_OR_RETURN(pose.fit.cost, jsonl::GetFiniteDouble((*it)["cost"], "fit.cost", where));
    VNECT_ASSIGN_OR_RETURN(pose.fit.time_us, jsonl::GetInt(*it, "time_us", where));
  }
  if (const auto it = line.find("joint_confidence"); it != line.end()) {
    if (!it->is_array() || it->size() != kNumJoints) {
      return FieldError(where, "joint_confidence",
                        "expected an array of " + std::to_string(kNumJoints) + " numbers");
    }
    std::array<double, kNumJoints> confidence;
    for (int j = 0; j < kNumJoints; ++j) {
      const std::string field = "joint_confidence[" + std::to_string(j) + "]";
      VNECT_ASSIGN_OR_RETURN(confidence[j], jsonl::GetFiniteDouble((*it)[j], field, where));
      if (confidence[j] < 0.0 || confidence[j] > 1.0) {
        return FieldError(where, field, "outside [0, 1]");
      }
    }
    pose.joint_confidence = confidence;
  }
  if (line.contains("keypoints_2d")) {
    VNECT_ASSIGN_OR_RETURN(const auto k, jsonl::GetJointArray<3>(line, "keypoints_2d", where));
    Keypoints2D keypoints;
    for (int j = 0; j < kNumJoints; ++j) {
      if (k[j].z() < 0.0 || k[j].z() > 1.0) {
        return FieldError(where, "keypoints_2d[" + std::to_string(j) + "][2]",
                          "confidence outside [0, 1]");
      }
      keypoints[j] = {k[j].head<2>(), k[j].z()};
    }
    pose.keypoints_2d = keypoints;
  }
  if (const auto it = line.find("box"); it != line.end()) {
    VNECT_ASSIGN_OR_RETURN(const Eigen::Vector4d b, jsonl::GetVector<4>(*it, "box", where));
    pose.box = BoundingBox{b[0], b[1], b[2], b[3]};
  }
  if (const auto it = line.find("ground"); it != line.end()) {
    VNECT_ASSIGN_OR_RETURN(pose.ground, GroundFromJson(*it, where));
  }
  if (const auto it = line.find("contacts"); it != line.end()) {
    VNECT_ASSIGN_OR_RETURN(pose.contacts, ContactsFromJson(*it, where));
  }
  if (line.contains("joints_3d_world")) {
    VNECT_ASSIGN_OR_RETURN(pose.joints_3d_world_mm,
                           jsonl::GetJointArray<3>(line, "joints_3d_world", where));
  }
  VNECT_RETURN_IF_ERROR(jsonl::ReadFittedHands(line, where, &pose));
  return pose;
}

StatusOr<PoseReader> PoseReader::Open(const std::string& path) {
  VNECT_ASSIGN_OR_RETURN(auto lines, jsonl::LineReader::Open(path));
  return PoseReader(std::move(lines));
}

StatusOr<std::optional<SkeletonPose>> PoseReader::Next() {
  VNECT_ASSIGN_OR_RETURN(const std::optional<nlohmann::json> line, lines_.Next());
  if (!line.has_value()) return std::optional<SkeletonPose>();
  const Location& where = lines_.location();
  VNECT_ASSIGN_OR_RETURN(SkeletonPose pose, PoseFromJson(*line, where));
  VNECT_RETURN_IF_ERROR(order_.Check(where, pose.frame, pose.timestamp_us));
  return std::optional<SkeletonPose>(std::move(pose));
}

StatusOr<std::vector<SkeletonPose>> ReadPoses(const std::string& path) {
  VNECT_ASSIGN_OR_RETURN(PoseReader reader, PoseReader::Open(path));
  std::vector<SkeletonPose> out;
  while (true) {
    VNECT_ASSIGN_OR_RETURN(std::optional<SkeletonPose> pose, reader.Next());
    if (!pose.has_value()) return out;
    out.push_back(std::move(*pose));
  }
}

void WritePoseLine(const SkeletonPose& pose, std::ostream& out, const PoseLineOptions& options) {
  out << PoseToJson(pose, options).dump() << '\n';
}

}  // namespace vnect
