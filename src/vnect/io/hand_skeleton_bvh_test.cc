// The body with two five-finger hands end to end: known finger rotations → FK positions as the
// fit's targets → recovered by SkeletonFitter's Levenberg–Marquardt solve (warm-started from
// straight fingers) → a BVH with every finger joint. With VNECT_HAND_BVH_DIR set, the BVH and the
// last frame's joint positions in BVH space (expected.json) are left there for
// tests/bvh_threejs_hands_test.sh, which imports the file with three.js.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/fitting/skeleton_fitter.h"
#include "vnect/geometry/output_frames.h"
#include "vnect/geometry/rotation.h"
#include "vnect/io/bvh_writer.h"
#include "vnect/skeleton/hand_topology.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect {
namespace {

constexpr double kUnitsPerMm = 0.1;

// A body pose (arms half down, a turned head, bent knees) with the fingers straight.
JointRotations BodyPose(int num_joints) {
  JointRotations r = IdentityRotations(num_joints);
  r[kPelvis] = ExpSO3(Eigen::Vector3d(0.05, 0.3, 0.0));
  r[kRightShoulder] = ExpSO3(Eigen::Vector3d(0.2, 0.1, -0.7));
  r[kLeftShoulder] = ExpSO3(Eigen::Vector3d(-0.1, 0.2, 0.6));
  r[kRightElbow] = ExpSO3(Eigen::Vector3d(0.0, 0.5, 0.0));
  r[kLeftElbow] = ExpSO3(Eigen::Vector3d(0.0, -0.4, 0.1));
  r[kRightWrist] = ExpSO3(Eigen::Vector3d(0.3, 0.0, 0.2));
  r[kLeftWrist] = ExpSO3(Eigen::Vector3d(-0.2, 0.1, 0.0));
  r[kNeck] = ExpSO3(Eigen::Vector3d(0.0, 0.2, 0.0));
  r[kRightKnee] = ExpSO3(Eigen::Vector3d(0.3, 0.0, 0.0));
  r[kLeftKnee] = ExpSO3(Eigen::Vector3d(0.2, 0.0, 0.0));
  return r;
}

// The same with every finger curled: flexion towards the palm (+y at rest; about −z for the right
// hand, whose fingers point along −x, about +z for the left), more at each joint towards the tip,
// a little spread at the knuckles, and the thumb turned across the palm.
JointRotations CurledFingers(int num_joints) {
  JointRotations r = BodyPose(num_joints);
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    const double flex = side == HandSide::kRight ? -1.0 : 1.0;
    for (int finger = 1; finger <= 4; ++finger) {
      const int mcp = 4 * finger;  // kHandJointName: index_mcp = 4, middle_mcp = 8, ...
      const double spread = 0.08 * (finger - 2.5);
      r[HandJointId(side, mcp)] = ExpSO3(Eigen::Vector3d(0.0, spread, flex * (0.35 + 0.1 * finger)));
      r[HandJointId(side, mcp + 1)] = ExpSO3(Eigen::Vector3d(0.0, 0.0, flex * (0.7 + 0.05 * finger)));
      r[HandJointId(side, mcp + 2)] = ExpSO3(Eigen::Vector3d(0.0, 0.0, flex * 0.5));
    }
    r[HandJointId(side, 0)] = ExpSO3(Eigen::Vector3d(0.3, 0.2, flex * 0.3));  // thumb_cmc
    r[HandJointId(side, 1)] = ExpSO3(Eigen::Vector3d(0.0, 0.3, flex * 0.2));  // thumb_mcp
    r[HandJointId(side, 2)] = ExpSO3(Eigen::Vector3d(0.0, 0.4, 0.0));         // thumb_ip
  }
  return r;
}

// Targets that the pose (rotations, root) meets exactly: every joint's root-relative position and
// its projection, all weighted 1, no prior.
fitting::FitTarget TargetOf(const Skeleton& skeleton, const PinholeCamera& camera,
                            const JointRotations& rotations, const Eigen::Vector3d& root) {
  const JointPositions p = ForwardKinematics(skeleton, rotations, root);
  fitting::FitTarget target(skeleton.num_joints());
  for (int j = 0; j < skeleton.num_joints(); ++j) {
    target.joints_3d_mm[j] = p[j] - root;
    target.joints_3d_weight[j] = 1.0;
    target.keypoints_px[j] = camera.Project<double>(p[j]);
    target.keypoints_weight[j] = 1.0;
  }
  return target;
}

SkeletonPose PoseOf(const fitting::FitResult& fit, int64_t frame) {
  SkeletonPose pose;
  pose.frame = frame;
  pose.timestamp_us = frame * 33'333;
  pose.state = TrackingState::kTracked;
  pose.root_mm = fit.root_in_cam;
  pose.joints_3d_global_mm = BodyJoints(fit.joints_3d_global_mm);
  for (int j = 0; j < kNumJoints; ++j) {
    pose.joints_3d_mm[j] = pose.joints_3d_global_mm[j] - pose.root_mm;
    pose.joint_rotations[j] = Eigen::Quaterniond(fit.rotations[j]);
  }
  for (size_t j = kNumJoints; j < fit.rotations.size(); ++j) {
    pose.extra_joints_3d_global_mm.push_back(fit.joints_3d_global_mm[j]);
    pose.extra_joint_rotations.push_back(Eigen::Quaterniond(fit.rotations[j]));
  }
  return pose;
}

TEST(HandSkeleton, FitsKnownFingerRotationsAndWritesThemToBvh) {
  const std::shared_ptr<const SkeletonTopology>& topology = BodyWithHandsTopology();
  ASSERT_EQ(topology->num_joints(), kNumJoints + 2 * kNumHandJoints);
  // Five children of one joint (the kinematics once stopped at three).
  EXPECT_EQ(topology->children(kRightHand).size(), 5u);
  const Skeleton skeleton = Skeleton::Default(1700.0, topology).value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  fitting::SkeletonFitterOptions options;
  options.max_iterations = 50;  // From straight to curled fingers in one warm solve.
  // The rotation prior's default (100 mm²/rad², tuned against the body's 250-450 mm bones) holds a
  // 20 mm finger phalanx back by 0.09 rad, 2 mm at a tip (measured); a small weight still pins
  // the unobservable twist of the bones that end in a tip while the data decide the bends.
  options.rotation_prior_weight = 0.01;
  auto fitter = fitting::SkeletonFitter::Create(skeleton, camera, options).value();

  const Eigen::Vector3d root(100.0, -50.0, 2500.0);
  const int n = topology->num_joints();
  // Frame 0: straight fingers, the closed-form start. Frame 1: curled fingers, a warm LM solve
  // from frame 0's straight ones.
  const auto first = fitter->Fit(TargetOf(skeleton, camera, BodyPose(n), root), 0);
  ASSERT_TRUE(first.ok()) << first.status().ToString();
  const JointRotations truth = CurledFingers(n);
  const auto second = fitter->Fit(TargetOf(skeleton, camera, truth, root), 33'333);
  ASSERT_TRUE(second.ok()) << second.status().ToString();
  EXPECT_FALSE(second->summary.initialized);
  EXPECT_FALSE(second->summary.reinitialized);
  EXPECT_GT(second->summary.iterations, 1);

  const JointPositions truth_mm = ForwardKinematics(skeleton, truth, root);
  for (int j = 0; j < n; ++j) {
    EXPECT_LT((second->joints_3d_global_mm[j] - truth_mm[j]).norm(), 0.5) << topology->name(j);
  }
  // The finger rotations: each joint's global rotation turns its bones as the truth's does. Its
  // local rotation alone is not observable: a twist of a phalanx about its own bone, undone by
  // the next joint, moves no joint.
  JointRotations fitted_global, truth_global;
  ForwardKinematics(skeleton, second->rotations, root, &fitted_global);
  ForwardKinematics(skeleton, truth, root, &truth_global);
  for (int j = kNumJoints; j < n; ++j) {
    for (const int child : topology->children(j)) {
      const Eigen::Vector3d fitted = fitted_global[j] * skeleton.rest_offset(child);
      const Eigen::Vector3d expected = truth_global[j] * skeleton.rest_offset(child);
      EXPECT_LT(std::acos(std::min(1.0, fitted.normalized().dot(expected.normalized()))), 0.01)
          << topology->name(j);
    }
  }

  const std::vector<SkeletonPose> poses = {PoseOf(*first, 0), PoseOf(*second, 1)};
  BvhWriterOptions bvh_options;
  bvh_options.units_per_mm = kUnitsPerMm;
  bvh_options.floor_frame = false;
  std::ostringstream bvh;
  ASSERT_TRUE(WriteBvh(skeleton, poses, bvh_options, bvh).ok());
  for (int j = 0; j < n; ++j) {
    const std::string keyword = j == topology->root() ? "ROOT " : "JOINT ";
    EXPECT_NE(bvh.str().find(keyword + topology->name(j) + "\n"), std::string::npos)
        << topology->name(j);
  }

  const char* out_dir = std::getenv("VNECT_HAND_BVH_DIR");
  const std::filesystem::path dir = out_dir != nullptr
                                        ? std::filesystem::path(out_dir)
                                        : testing::FreshTempDir("HandSkeleton", "bvh");
  std::ofstream(dir / "hands.bvh") << bvh.str();
  // What a BVH importer must find at the last frame: every joint in BVH space and units.
  nlohmann::json expected;
  expected["frames"] = poses.size();
  const FrameTransform bvh_from_camera = BvhFromCamera();
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d p = kUnitsPerMm * bvh_from_camera.Point(second->joints_3d_global_mm[j]);
    expected["joints"][topology->name(j)] = {p.x(), p.y(), p.z()};
  }
  std::ofstream(dir / "expected.json") << expected.dump(1);
  EXPECT_TRUE(std::filesystem::exists(dir / "hands.bvh"));
}

TEST(HandSkeleton, BvhWriterRefusesPosesOfAnotherTopology) {
  // A body-only pose written with the hands' hierarchy would shift every channel column.
  const Skeleton skeleton = Skeleton::Default(1700.0, BodyWithHandsTopology()).value();
  SkeletonPose pose;
  pose.state = TrackingState::kTracked;
  pose.root_mm = Eigen::Vector3d(0, 0, 3000);
  for (auto& q : pose.joint_rotations) q.setIdentity();
  std::ostringstream out;
  const Status status = WriteBvh(skeleton, std::vector<SkeletonPose>{pose}, BvhWriterOptions(), out);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << status.ToString();
}

}  // namespace
}  // namespace vnect
