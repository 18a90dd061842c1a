#include "vnect/io/mocap_clip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace vnect {
namespace {

// Where one of the 21 joints comes from in a rig.
struct Source {
  enum Kind { kJoint, kEndSite, kExtend } kind = kJoint;
  std::string_view bvh_joint;
  // kExtend: the point this far (mm) beyond bvh_joint along its incoming bone, rigidly attached
  // to bvh_joint's frame (so a head_top follows the head's rotation).
  double extend_mm = 0.0;
};

constexpr Source J(std::string_view name) { return {Source::kJoint, name, 0.0}; }
constexpr Source E(std::string_view name) { return {Source::kEndSite, name, 0.0}; }
constexpr Source X(std::string_view name, double mm) { return {Source::kExtend, name, mm}; }

// Lengths of derived joints where a rig has no usable End Site. The rigs' head joints sit at the
// base of the skull, about 200 mm below the crown for an adult; wrist to the middle knuckles is
// about 80 mm.
constexpr double kHeadTopAboveSkullBaseMm = 200.0;
constexpr double kHandBeyondWristMm = 80.0;

struct Unit {
  std::string_view name;
  double mm;
};

constexpr Unit kCentimetre{"cm", 10.0};
constexpr Unit kCmuUnit{"cmu (inch/0.45)", 25.4 / 0.45};  // CMU's asf2bvh scale.

struct Rig {
  std::string_view name;
  std::string_view signature;             // A joint name only this family has.
  Unit usual_unit;                        // What the family's exporters write.
  std::array<Source, kNumJoints> joints;  // In core/joints.h order.
};

// Per family, in the order head_top, neck, r_shoulder, r_elbow, r_wrist, l_shoulder, l_elbow,
// l_wrist, r_hip, r_knee, r_ankle, l_hip, l_knee, l_ankle, pelvis, spine, head, r_hand, l_hand,
// r_toe, l_toe. The shoulder joints are the upper-arm heads (not the clavicles, which some rigs
// call "Shoulder").
const std::array<Rig, 7>& Rigs() {
  // clang-format off
  static const std::array<Rig, 7> kRigs = {{
      // CMU's asf2bvh naming; "LeftShoulder" is the clavicle here.
      {"cmu31", "LeftUpLeg", kCmuUnit,
       {E("Head"), J("Neck1"), J("RightArm"), J("RightForeArm"), J("RightHand"), J("LeftArm"),
        J("LeftForeArm"), J("LeftHand"), J("RightUpLeg"), J("RightLeg"), J("RightFoot"),
        J("LeftUpLeg"), J("LeftLeg"), J("LeftFoot"), J("Hips"), J("Spine"), J("Head"),
        E("RFingers"), E("LFingers"), J("RightToeBase"), J("LeftToeBase")}},
      // CMU's second naming; "LeftShoulder" is the upper arm here.
      {"cmu31_alt", "LeftCollar", kCmuUnit,
       {E("Head"), J("Neck"), J("RightShoulder"), J("RightElbow"), J("RightWrist"),
        J("LeftShoulder"), J("LeftElbow"), J("LeftWrist"), J("RightHip"), J("RightKnee"),
        J("RightAnkle"), J("LeftHip"), J("LeftKnee"), J("LeftAnkle"), J("Hips"), J("Chest"),
        J("Head"), E("RFingers"), E("LFingers"), J("RightToe"), J("LeftToe")}},
      // Reallusion Character Creator (CMU motions retargeted): no head End Site.
      {"character_creator", "CC_Base_Hip", kCentimetre,
       {X("CC_Base_Head", kHeadTopAboveSkullBaseMm), J("CC_Base_NeckTwist01"),
        J("CC_Base_R_Upperarm"), J("CC_Base_R_Forearm"), J("CC_Base_R_Hand"),
        J("CC_Base_L_Upperarm"), J("CC_Base_L_Forearm"), J("CC_Base_L_Hand"),
        J("CC_Base_R_Thigh"), J("CC_Base_R_Calf"), J("CC_Base_R_Foot"), J("CC_Base_L_Thigh"),
        J("CC_Base_L_Calf"), J("CC_Base_L_Foot"), J("CC_Base_Hip"), J("CC_Base_Spine02"),
        J("CC_Base_Head"), J("CC_Base_R_Mid1"), J("CC_Base_L_Mid1"), J("CC_Base_R_ToeBase"),
        J("CC_Base_L_ToeBase")}},
      // Head and hand End Sites have zero length.
      {"bandai_namco", "UpperLeg_L", kCentimetre,
       {X("Head", kHeadTopAboveSkullBaseMm), J("Neck"), J("UpperArm_R"), J("LowerArm_R"),
        J("Hand_R"), J("UpperArm_L"), J("LowerArm_L"), J("Hand_L"), J("UpperLeg_R"),
        J("LowerLeg_R"), J("Foot_R"), J("UpperLeg_L"), J("LowerLeg_L"), J("Foot_L"), J("Hips"),
        J("Spine"), J("Head"), X("Hand_R", kHandBeyondWristMm), X("Hand_L", kHandBeyondWristMm),
        J("Toes_R"), J("Toes_L")}},
      // Poser/SecondLife naming, no toes: the foot's End Site is the toe.
      {"secondlife", "lShldr", kCentimetre,
       {X("head", kHeadTopAboveSkullBaseMm), J("neck"), J("rShldr"), J("rForeArm"), J("rHand"),
        J("lShldr"), J("lForeArm"), J("lHand"), J("rThigh"), J("rShin"), J("rFoot"), J("lThigh"),
        J("lShin"), J("lFoot"), J("hip"), J("abdomen"), J("head"), J("rMid1"), J("lMid1"),
        E("rFoot"), E("lFoot")}},
      // MakeHuman's CMU-retarget rig (165 joints, face and toes).
      {"makehuman", "lbuttock", kCentimetre,
       {X("head", kHeadTopAboveSkullBaseMm), J("neck"), J("rshoulder"), J("relbow"), J("rhand"),
        J("lshoulder"), J("lelbow"), J("lhand"), J("rhip"), J("rknee"), J("rfoot"), J("lhip"),
        J("lknee"), J("lfoot"), J("hip"), J("abdomen"), J("head"), J("finger3-1.r"),
        J("finger3-1.l"), J("toe3-1.r"), J("toe3-1.l")}},
      // Head End Site has ~zero length, hand End Sites vary.
      {"motionbuilder", "Character1_Hips", kCentimetre,
       {X("Character1_Head", kHeadTopAboveSkullBaseMm), J("Character1_Neck"),
        J("Character1_RightArm"), J("Character1_RightForeArm"), J("Character1_RightHand"),
        J("Character1_LeftArm"), J("Character1_LeftForeArm"), J("Character1_LeftHand"),
        J("Character1_RightUpLeg"), J("Character1_RightLeg"), J("Character1_RightFoot"),
        J("Character1_LeftUpLeg"), J("Character1_LeftLeg"), J("Character1_LeftFoot"),
        J("Character1_Hips"), J("Character1_Spine"), J("Character1_Head"),
        X("Character1_RightHand", kHandBeyondWristMm), X("Character1_LeftHand", kHandBeyondWristMm),
        J("Character1_RightToeBase"), J("Character1_LeftToeBase")}},
  }};
  // clang-format on
  return kRigs;
}

// A resolved Source: a BVH joint index and a point in that joint's frame (file units).
struct ResolvedSource {
  int bvh_joint = -1;
  Eigen::Vector3d point_in_joint = Eigen::Vector3d::Zero();
};

StatusOr<std::array<ResolvedSource, kNumJoints>> Resolve(const BvhClip& bvh, const Rig& rig,
                                                         double unit_mm) {
  std::array<ResolvedSource, kNumJoints> out;
  for (int j = 0; j < kNumJoints; ++j) {
    const Source& source = rig.joints[j];
    const int index = bvh.FindJoint(source.bvh_joint);
    const std::string what = std::string(kJointName[j]) + " (from '" +
                             std::string(source.bvh_joint) + "', rig " + std::string(rig.name) +
                             ")";
    if (index < 0) {
      return InvalidArgumentError(bvh.path + ": joint '" + std::string(source.bvh_joint) +
                                  "' is missing, needed for " + what);
    }
    out[j].bvh_joint = index;
    const BvhJoint& joint = bvh.joints[index];
    switch (source.kind) {
      case Source::kJoint:
        break;
      case Source::kEndSite:
        if (!joint.end_site.has_value() || joint.end_site->norm() == 0.0) {
          return InvalidArgumentError(bvh.path + ": joint '" + joint.name +
                                      "' has no End Site of non-zero length, needed for " + what);
        }
        out[j].point_in_joint = *joint.end_site;
        break;
      case Source::kExtend:
        if (joint.offset.norm() == 0.0) {
          return InvalidArgumentError(bvh.path + ": joint '" + joint.name +
                                      "' has a zero OFFSET, so its bone cannot be extended for " +
                                      what);
        }
        out[j].point_in_joint = joint.offset.normalized() * (source.extend_mm / unit_mm);
        break;
    }
  }
  return out;
}

// The 21 joints of one frame in file units and axes.
Joints3D JointsInFile(const BvhClip& bvh, const std::array<ResolvedSource, kNumJoints>& sources,
                      int frame) {
  const std::vector<Eigen::Isometry3d> world = BvhForwardKinematics(bvh, frame);
  Joints3D out;
  for (int j = 0; j < kNumJoints; ++j)
    out[j] = world[sources[j].bvh_joint] * sources[j].point_in_joint;
  return out;
}

double Dist(const Joints3D& p, Joint a, Joint b) { return (p[a] - p[b]).norm(); }

// Pelvis–spine–neck plus the mean hip–knee–ankle length: about 1340 mm for a 1.70 m adult
// (Winter's anthropometric proportions: trunk 0.288 H... pelvis to neck ≈ 0.30 H, thigh and
// shank ≈ 0.245 H each).
constexpr double kReferenceSizeMm = 1340.0;

double SkeletonSize(const Joints3D& p) {
  return Dist(p, kPelvis, kSpine) + Dist(p, kSpine, kNeck) +
         0.5 * (Dist(p, kRightHip, kRightKnee) + Dist(p, kRightKnee, kRightAnkle) +
                Dist(p, kLeftHip, kLeftKnee) + Dist(p, kLeftKnee, kLeftAnkle));
}

// The file's unit. The rig family's usual unit is taken when it gives a human size (within 35 %
// of the reference); otherwise the closest common unit within 20 %; otherwise the clip is scaled to
// the reference size (e.g. cmu_secondlife/60_10_salsa_scaled.bvh, written at 1/128 scale).
Unit DetectUnit(double size_in_file_units, const Unit& usual) {
  const auto log_error = [&](const Unit& u) {
    return std::abs(std::log(size_in_file_units * u.mm / kReferenceSizeMm));
  };
  if (log_error(usual) < std::log(1.35)) return usual;
  static constexpr std::array<Unit, 7> kUnits = {{{"mm", 1.0},
                                                  kCentimetre,
                                                  {"dm", 100.0},
                                                  {"m", 1000.0},
                                                  {"inch", 25.4},
                                                  {"foot", 304.8},
                                                  kCmuUnit}};
  const Unit* best = &kUnits[0];
  for (const Unit& u : kUnits) {
    if (log_error(u) < log_error(*best)) best = &u;
  }
  if (log_error(*best) < std::log(1.2)) return *best;
  return {"unknown (scaled to a 1.70 m person)", kReferenceSizeMm / size_in_file_units};
}

// The rotation taking the file's up axis to +Y, and that axis's name.
std::pair<Eigen::Matrix3d, std::string> UpRotation(const std::vector<Joints3D>& frames) {
  Eigen::Vector3d up_sum = Eigen::Vector3d::Zero();
  for (const Joints3D& p : frames) {
    const Eigen::Vector3d up = p[kHeadTop] - 0.5 * (p[kLeftAnkle] + p[kRightAnkle]);
    if (up.norm() > 0) up_sum += up.normalized();
  }
  int axis = 0;
  up_sum.cwiseAbs().maxCoeff(&axis);
  const bool negative = up_sum[axis] < 0;
  const std::string name = std::string(negative ? "-" : "+") + "xyz"[axis];
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  switch (axis) {
    case 0:  // ±X up: a quarter turn about Z.
      return {AngleAxisd(negative ? -M_PI_2 : M_PI_2, Vector3d::UnitZ()).toRotationMatrix(), name};
    case 1:
      return {negative ? AngleAxisd(M_PI, Vector3d::UnitX()).toRotationMatrix()
                       : Eigen::Matrix3d::Identity(),
              name};
    default:  // ±Z up: a quarter turn about X.
      return {AngleAxisd(negative ? M_PI_2 : -M_PI_2, Vector3d::UnitX()).toRotationMatrix(), name};
  }
}

// The floor height of a clip: the 5th percentile over frames of the lowest ankle or toe (mm, Y-up).
double FloorHeight(const std::vector<Joints3D>& frames) {
  std::vector<double> lowest;
  lowest.reserve(frames.size());
  for (const Joints3D& p : frames) {
    lowest.push_back(
        std::min({p[kLeftAnkle].y(), p[kRightAnkle].y(), p[kLeftToe].y(), p[kRightToe].y()}));
  }
  const size_t k = lowest.size() / 20;
  std::nth_element(lowest.begin(), lowest.begin() + k, lowest.end());
  return lowest[k];
}

// The index of the frame after the last implausible jump among the first max(10, 5 %) frames
// (0 if there is none): the frames before it are a rest pose or a blend, not the motion.
int LeadingFramesBeforeLastJump(const std::vector<Joints3D>& frames, double max_step_mm) {
  const size_t search = std::min(frames.size(), std::max<size_t>(10, frames.size() / 20));
  int start = 0;
  for (size_t t = 1; t < search; ++t) {
    for (int j = 0; j < kNumJoints; ++j) {
      if ((frames[t][j] - frames[t - 1][j]).norm() > max_step_mm) {
        start = static_cast<int>(t);
        break;
      }
    }
  }
  return start;
}

bool RootHasPositionChannels(const BvhJoint& root) {
  return std::any_of(root.channels.begin(), root.channels.end(), [](BvhChannel c) {
    return c == BvhChannel::kXposition || c == BvhChannel::kYposition ||
           c == BvhChannel::kZposition;
  });
}

}  // namespace

Status MocapClipOptions::Validate() const {
  if (!std::isfinite(unit_mm) || unit_mm < 0) {
    return InvalidArgumentError("unit_mm must be >= 0 (0 = detect), got " +
                                std::to_string(unit_mm));
  }
  if (!(max_joint_speed_m_s > 0) || !std::isfinite(max_joint_speed_m_s)) {
    return InvalidArgumentError("max_joint_speed_m_s must be > 0, got " +
                                std::to_string(max_joint_speed_m_s));
  }
  if (!std::isfinite(frame_time_s) || frame_time_s < 0) {
    return InvalidArgumentError("frame_time_s must be >= 0 (0 = the file's), got " +
                                std::to_string(frame_time_s));
  }
  return OkStatus();
}

StatusOr<MocapClip> MocapClipFromBvh(const BvhClip& bvh, const MocapClipOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  if (bvh.num_frames() == 0) return InvalidArgumentError(bvh.path + ": the clip has no frames");
  const auto rig = std::find_if(Rigs().begin(), Rigs().end(),
                                [&](const Rig& r) { return bvh.FindJoint(r.signature) >= 0; });
  if (rig == Rigs().end()) {
    return UnimplementedError(bvh.path + ": unknown rig (root '" + bvh.joints[0].name +
                              "'); supported: CMU 31-joint, Character Creator, Bandai Namco, "
                              "SecondLife, MakeHuman and MotionBuilder joint names");
  }
  MocapClip clip;
  clip.path = bvh.path;
  clip.rig = rig->name;
  clip.frame_time_s = options.frame_time_s > 0 ? options.frame_time_s : bvh.frame_time_s;

  // Derived joints are placed in mm, so the unit is needed first; the size measure uses only
  // joints that are never derived.
  VNECT_ASSIGN_OR_RETURN(auto sources, Resolve(bvh, *rig, 1.0));
  Unit unit{"given", options.unit_mm};
  if (options.unit_mm == 0.0) {
    const double size = SkeletonSize(JointsInFile(bvh, sources, 0));
    if (!(size > 0)) return InvalidArgumentError(bvh.path + ": the skeleton has zero size");
    unit = DetectUnit(size, rig->usual_unit);
  }
  clip.unit_mm = unit.mm;
  clip.unit_name = unit.name;
  VNECT_ASSIGN_OR_RETURN(sources, Resolve(bvh, *rig, unit.mm));

  clip.frames_mm.reserve(bvh.num_frames());
  for (int f = 0; f < bvh.num_frames(); ++f)
    clip.frames_mm.push_back(JointsInFile(bvh, sources, f));
  const auto [up_from_file, up_name] = UpRotation(clip.frames_mm);
  clip.up_axis = up_name;
  for (Joints3D& p : clip.frames_mm) {
    for (Eigen::Vector3d& x : p) x = unit.mm * (up_from_file * x);
  }
  // Position channels normally replace the root's OFFSET (BvhForwardKinematics), but the
  // Character Creator exports animate the root relative to an OFFSET that holds the rest height:
  // read as usual, the person walks 1 m below the floor. Which reading a file means is not in
  // the file, so take the one that puts the feet nearer the floor (y = 0).
  const BvhJoint& root = bvh.joints[0];
  if (RootHasPositionChannels(root) && root.offset.norm() > 0) {
    const Eigen::Vector3d shift_mm = unit.mm * (up_from_file * root.offset);
    const double floor_mm = FloorHeight(clip.frames_mm);
    if (std::abs(floor_mm + shift_mm.y()) < std::abs(floor_mm)) {
      clip.root_offset_added = true;
      for (Joints3D& p : clip.frames_mm) {
        for (Eigen::Vector3d& x : p) x += shift_mm;
      }
    }
  }
  if (options.trim_leading_jumps) {
    clip.trimmed_leading_frames = LeadingFramesBeforeLastJump(
        clip.frames_mm, options.max_joint_speed_m_s * clip.frame_time_s * 1000.0);
    clip.frames_mm.erase(clip.frames_mm.begin(),
                         clip.frames_mm.begin() + clip.trimmed_leading_frames);
  }
  return clip;
}

StatusOr<MocapClip> LoadMocapClip(const std::string& path, const MocapClipOptions& options) {
  VNECT_ASSIGN_OR_RETURN(const BvhClip bvh, ReadBvh(path));
  return MocapClipFromBvh(bvh, options);
}

}  // namespace vnect
