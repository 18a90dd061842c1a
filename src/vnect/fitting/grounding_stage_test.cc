#include "vnect/fitting/grounding_stage.h"

#include <random>

#include <gtest/gtest.h>

namespace vnect::fitting {
namespace {

constexpr int64_t kFrameUs = 33'333;

// A person standing in the rest pose 4 m in front of a level camera; the floor is the plane the
// rest pose's toes stand on. The "filtered" root the stage is given wobbles in depth by ±30 mm
// (what the weakly observed depth does) and by ±3 mm across the image.
class GroundingStageTest : public ::testing::Test {
 protected:
  GroundingStageTest() : skeleton_(Skeleton::Default(1700).value()), rng_(11) {
    const JointPositions rest = ForwardKinematics(skeleton_, IdentityRotations(), kRoot);
    floor_ = GroundPlane{-Eigen::Vector3d::UnitY(), rest[kRightToe].y()};
  }
  Eigen::Vector3d NoisyRoot(double lift_mm) {
    std::uniform_real_distribution<double> depth(-30.0, 30.0), across(-3.0, 3.0);
    return kRoot + Eigen::Vector3d(across(rng_), across(rng_) - lift_mm, depth(rng_));
  }

  static inline const Eigen::Vector3d kRoot{0.0, 0.0, 4000.0};
  Skeleton skeleton_;
  GroundPlane floor_;
  std::mt19937 rng_;
};

TEST_F(GroundingStageTest, EstimatesTheFloorThenHoldsPlantedFeetAndSetsTheDepth) {
  GroundingOptions options;
  auto stage = GroundingStage::Create(skeleton_, options).value();
  // The stage's contact speeds see the depth wobble; slow it to what a filtered root does.
  Eigen::Vector3d root = kRoot;
  double input_motion = 0.0, output_motion = 0.0;
  int measured = 0;
  std::optional<Eigen::Vector3d> previous_toe, previous_input_toe;
  GroundedPose last;
  for (int frame = 0; frame < 150; ++frame) {
    root = 0.8 * root + 0.2 * NoisyRoot(0.0);
    last = stage->Process(IdentityRotations(), root, frame * kFrameUs);
    const Eigen::Vector3d toe = last.joints_3d_global_mm[kRightToe];
    const Eigen::Vector3d input_toe = ForwardKinematics(skeleton_, IdentityRotations(), root)[kRightToe];
    if (frame >= 90 && previous_toe.has_value()) {
      output_motion += (toe - *previous_toe).norm();
      input_motion += (input_toe - *previous_input_toe).norm();
      ++measured;
      EXPECT_TRUE(last.contacts[1]) << frame;
    }
    previous_toe = toe;
    previous_input_toe = input_toe;
  }
  ASSERT_EQ(last.ground.state, GroundState::kEstimated);
  EXPECT_LT(std::acos(last.ground.plane->normal.dot(floor_.normal)) * 180.0 / M_PI, 2.0);
  EXPECT_NEAR(last.ground.plane->HeightMm(last.joints_3d_global_mm[kRightToe]), 0.0, 15.0);
  // The held toe moves a small fraction of what the wobbling input moves.
  EXPECT_LT(output_motion / measured, 0.2 * input_motion / measured)
      << output_motion / measured << " vs " << input_motion / measured;
  // World joints: the toes on the world floor, Y up.
  ASSERT_TRUE(last.joints_3d_world_mm.has_value());
  EXPECT_NEAR((*last.joints_3d_world_mm)[kRightToe].y(), 0.0, 15.0);
  EXPECT_GT((*last.joints_3d_world_mm)[kHeadTop].y(), 1500.0);
}

TEST_F(GroundingStageTest, AHeldFootMovesWithTheFloorsEstimate) {
  auto stage = GroundingStage::Create(skeleton_, GroundingOptions()).value();
  Eigen::Vector3d root = kRoot;
  GroundedPose pose;
  for (int frame = 0; frame < 240; ++frame) {
    // Standing for 3 s, then the filtered feet settle 30 mm lower (within the plane fit's inlier
    // distance, so the estimate follows them part of the way) while the contact holds.
    const double drop_mm = frame < 90 ? 0.0 : std::min(30.0, 3.0 * (frame - 90));
    root = 0.8 * root + 0.2 * NoisyRoot(-drop_mm);
    pose = stage->Process(IdentityRotations(), root, frame * kFrameUs);
    if (frame == 89) {
      ASSERT_EQ(pose.ground.state, GroundState::kEstimated);
      ASSERT_TRUE(pose.contacts[1]);
    }
  }
  ASSERT_TRUE(pose.contacts[1]);
  const GroundPlane& floor = *pose.ground.plane;
  // The estimate moved down from where the toes first stood ...
  const Eigen::Vector3d first_toe = ForwardKinematics(skeleton_, IdentityRotations(), kRoot)[kRightToe];
  std::printf("floor moved %.1f mm, held toe %.1f mm above it\n", floor.HeightMm(first_toe),
              floor.HeightMm(pose.joints_3d_global_mm[kRightToe]));
  EXPECT_GT(floor.HeightMm(first_toe), 5.0);
  // ... and the held toe stands on it, not on the floor as it was when the lock began.
  EXPECT_NEAR(floor.HeightMm(pose.joints_3d_global_mm[kRightToe]), 0.0, 3.0);
}

TEST_F(GroundingStageTest, AJumpIsNotHeld) {
  GroundingOptions options;
  options.given_floor = floor_;
  auto stage = GroundingStage::Create(skeleton_, options).value();
  for (int frame = 0; frame < 60; ++frame) {
    // Standing for 1 s, then up 300 mm at 2 m/s for 0.5 s, then down again.
    const int t = frame - 30;
    const double lift_mm = t < 0 ? 0.0 : t < 5 ? 66.0 * t : t < 10 ? 330.0 : t < 15 ? 66.0 * (15 - t) : 0.0;
    const Eigen::Vector3d root = kRoot - Eigen::Vector3d(0.0, lift_mm, 0.0);
    const GroundedPose pose = stage->Process(IdentityRotations(), root, frame * kFrameUs);
    EXPECT_EQ(pose.ground.state, GroundState::kGiven);
    const double toe_height = floor_.HeightMm(ForwardKinematics(skeleton_, IdentityRotations(), root)[kRightToe]);
    if (toe_height > 100.0) {
      EXPECT_FALSE(pose.contacts[1]) << frame;
      EXPECT_FALSE(pose.contacts[3]) << frame;
      // And the published foot follows the person up.
      EXPECT_GT(floor_.HeightMm(pose.joints_3d_global_mm[kRightToe]), 80.0) << frame;
    }
    if (frame > 5 && frame < 30) EXPECT_TRUE(pose.contacts[1]) << frame;
  }
}

TEST_F(GroundingStageTest, AReleasedFootGlidesOverTheFloorNotThroughIt) {
  GroundingOptions options;
  options.given_floor = floor_;
  auto stage = GroundingStage::Create(skeleton_, options).value();
  bool released = false;
  for (int frame = 0; frame < 50; ++frame) {
    // Planted for 1 s, then the filtered pose slides sideways at 1.8 m/s (faster than a contact
    // lasts) and sinks 50 mm into the floor: the held feet are let go, gliding to the filtered
    // ones, which are in the floor.
    const int t = std::max(0, frame - 30);
    const Eigen::Vector3d root = kRoot + Eigen::Vector3d(60.0 * t, std::min(50.0, 10.0 * t), 0.0);
    const GroundedPose pose = stage->Process(IdentityRotations(), root, frame * kFrameUs);
    if (frame == 29) ASSERT_TRUE(pose.contacts[1]);
    released = released || (frame > 30 && !pose.contacts[1]);
    if (released) {
      EXPECT_GT(floor_.HeightMm(pose.joints_3d_global_mm[kRightToe]), -5.0) << frame;
      EXPECT_GT(floor_.HeightMm(pose.joints_3d_global_mm[kLeftToe]), -5.0) << frame;
    }
  }
  EXPECT_TRUE(released);
}

TEST_F(GroundingStageTest, KeepsFeetOutOfTheFloor) {
  GroundingOptions options;
  options.given_floor = floor_;
  auto stage = GroundingStage::Create(skeleton_, options).value();
  // The filtered pose sinks 50 mm through the floor while moving sideways (no contact holds).
  for (int frame = 0; frame < 20; ++frame) {
    const Eigen::Vector3d root = kRoot + Eigen::Vector3d(40.0 * frame, 50.0, 0.0);
    const GroundedPose pose = stage->Process(IdentityRotations(), root, frame * kFrameUs);
    EXPECT_GT(floor_.HeightMm(pose.joints_3d_global_mm[kRightToe]), -5.0) << frame;
    EXPECT_GT(floor_.HeightMm(pose.joints_3d_global_mm[kLeftToe]), -5.0) << frame;
  }
}

// The mean |second difference| of the published root over frames 30-119 of a person standing
// still whose filtered legs swing by ±2° at the hips each frame (what the network's leg noise
// does), the root itself steady; *toe_motion: the held right toe's mean motion per frame.
double RootJitterWithLegNoise(const Skeleton& skeleton, const GroundPlane& floor,
                              const GroundingOptions& options, double* toe_motion) {
  auto stage = GroundingStage::Create(skeleton, options).value();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> swing(-2.0 * M_PI / 180.0, 2.0 * M_PI / 180.0);
  const Eigen::Vector3d root(0.0, 0.0, 4000.0);
  std::vector<Eigen::Vector3d> roots, toes;
  for (int frame = 0; frame < 120; ++frame) {
    JointRotations rotations = IdentityRotations();
    for (Joint hip : {kRightHip, kLeftHip}) {
      rotations[hip] = Eigen::AngleAxisd(swing(rng), Eigen::Vector3d::UnitX()).toRotationMatrix();
    }
    const GroundedPose pose = stage->Process(rotations, root, frame * kFrameUs);
    if (frame < 30) continue;
    roots.push_back(pose.root_mm);
    toes.push_back(pose.joints_3d_global_mm[kRightToe]);
  }
  double jitter = 0.0, motion = 0.0;
  for (size_t k = 2; k < roots.size(); ++k) {
    jitter += (roots[k] - 2.0 * roots[k - 1] + roots[k - 2]).norm() / (roots.size() - 2);
  }
  for (size_t k = 1; k < toes.size(); ++k) motion += (toes[k] - toes[k - 1]).norm() / (toes.size() - 1);
  *toe_motion = motion;
  return jitter;
}

// `vnect run`'s grounding: the root where the filters put it, the legs bend to hold the feet.
GroundingOptions StiffRoot(const GroundPlane& floor) {
  GroundingOptions options;
  options.given_floor = floor;
  options.solver.root_sigma_mm = Eigen::Vector3d::Constant(0.1);
  options.feet_set_depth = false;
  return options;
}

// The foot-lock solve as `vnect run` sets it (pipeline/cnn_tracker_options.cc): a stiff root,
// anchors on the viewing rays, every joint kept on its ray, only the legs moving, ω_lock 10.
GroundingOptions RunsSolve(const GroundPlane& floor) {
  GroundingOptions options = StiffRoot(floor);
  options.anchors_on_rays = true;
  options.solver.ray_weight = 100.0;
  options.solver.legs_only = true;
  options.solver.lock_weight = 10.0;
  return options;
}

TEST_F(GroundingStageTest, AStiffRootDoesNotTakeTheLegsNoise) {
  GroundingOptions loose;
  loose.given_floor = floor_;
  // The hips' swing moves the toes by up to ±30 mm a frame: let the contacts hold anyway.
  loose.contacts.on_speed_mm_per_s = 5000.0;
  loose.contacts.off_speed_mm_per_s = 6000.0;
  GroundingOptions stiff = StiffRoot(floor_);
  stiff.contacts = loose.contacts;
  double loose_toe = 0.0, stiff_toe = 0.0;
  const double loose_jitter = RootJitterWithLegNoise(skeleton_, floor_, loose, &loose_toe);
  const double stiff_jitter = RootJitterWithLegNoise(skeleton_, floor_, stiff, &stiff_toe);
  // The loose root takes the swing; the stiff one stays where the (steady) filtered root is.
  EXPECT_GT(loose_jitter, 5.0);
  EXPECT_LT(stiff_jitter, 0.1 * loose_jitter) << stiff_jitter << " vs " << loose_jitter;
  // Both hold the toe: it moves a few mm a frame where the filtered toe swings by tens.
  EXPECT_LT(stiff_toe, 5.0);
  EXPECT_LT(loose_toe, 5.0);
}

TEST_F(GroundingStageTest, RayAnchorsPutTheFootOnTheFloorWhereTheImageSeesIt) {
  GroundingOptions options = StiffRoot(floor_);
  options.anchors_on_rays = true;
  auto stage = GroundingStage::Create(skeleton_, options).value();
  // The filtered person sinks 30 mm into the floor while sliding sideways at 0.3 m/s (slow
  // enough to stay in contact): the held toe comes up onto the floor along its own viewing ray,
  // so it stays where the image sees it, and slides with it.
  for (int frame = 0; frame < 40; ++frame) {
    const Eigen::Vector3d root = kRoot + Eigen::Vector3d(10.0 * frame, 30.0, 0.0);
    const GroundedPose pose = stage->Process(IdentityRotations(), root, frame * kFrameUs);
    if (frame < 10) continue;
    ASSERT_TRUE(pose.contacts[1]) << frame;
    const Eigen::Vector3d toe = pose.joints_3d_global_mm[kRightToe];
    const Eigen::Vector3d filtered_toe =
        ForwardKinematics(skeleton_, IdentityRotations(), root)[kRightToe];
    EXPECT_NEAR(floor_.HeightMm(toe), 0.0, 3.0) << frame;
    EXPECT_LT(std::acos(std::min(1.0, toe.normalized().dot(filtered_toe.normalized()))), 1e-3)
        << frame;
    // The root barely moves: the legs take most of lifting a 30 mm sink along the rays
    // (measured 4.9 mm of root).
    EXPECT_LT((pose.root_mm - root).norm(), 8.0) << frame;
  }
}

// legs_only (`vnect run`): holding a foot bends its leg and nothing else. The filtered person
// sinks 30 mm into the floor: the held toes come up onto it, while the root and every joint above
// the hips stay exactly where the filters put them, and the hips too (their place is the root's
// and the pelvis's).
TEST_F(GroundingStageTest, LegsOnlyLeavesEverythingAboveTheLegsAsFiltered) {
  GroundingOptions options = RunsSolve(floor_);
  auto stage = GroundingStage::Create(skeleton_, options).value();
  const Eigen::Vector3d root = kRoot + Eigen::Vector3d(0.0, 30.0, 0.0);
  const JointPositions filtered = ForwardKinematics(skeleton_, IdentityRotations(), root);
  GroundedPose pose;
  for (int frame = 0; frame < 20; ++frame) {
    pose = stage->Process(IdentityRotations(), root, frame * kFrameUs);
  }
  ASSERT_TRUE(pose.contacts[1] && pose.contacts[3]);
  EXPECT_EQ(pose.root_mm, root);
  for (Joint joint : {kPelvis, kSpine, kNeck, kHead, kHeadTop, kRightShoulder, kLeftWrist,
                      kRightHip, kLeftHip}) {
    EXPECT_LT((pose.joints_3d_global_mm[joint] - filtered[joint]).norm(), 1e-9) << joint;
  }
  for (Joint toe : {kRightToe, kLeftToe}) {
    EXPECT_GT(floor_.HeightMm(pose.joints_3d_global_mm[toe]), -3.0) << toe;
    EXPECT_NEAR(floor_.HeightMm(filtered[toe]), -30.0, 1e-6);
  }
}

// A contact that comes back while its release is still gliding resumes where the point was
// published, fully held: it is not dropped to the filtered foot and drawn in again (a foot whose
// contact flickers would otherwise jump each time; without this the toe below moved 25 mm in the
// frame the contact came back). The filtered person stands 20 mm above the floor, so the lock
// holds the toe on the floor along its ray; for two frames the filtered body rises 100 mm (the
// contacts end), then comes back.
TEST_F(GroundingStageTest, AContactBackDuringItsReleaseResumesWithoutAJump) {
  GroundingOptions options = RunsSolve(floor_);
  // Speeds are not what this is about: let the contacts follow the heights.
  options.contacts.on_speed_mm_per_s = 1e5;
  options.contacts.off_speed_mm_per_s = 2e5;
  auto stage = GroundingStage::Create(skeleton_, options).value();
  int released = 0, resumed_frames = 0;
  Eigen::Vector3d held_toe = Eigen::Vector3d::Zero();
  for (int frame = 0; frame < 40; ++frame) {
    const double lift_mm = frame == 20 || frame == 21 ? 100.0 : 20.0;
    const Eigen::Vector3d root = kRoot + Eigen::Vector3d(0.0, -lift_mm, 0.0);
    const GroundedPose pose = stage->Process(IdentityRotations(), root, frame * kFrameUs);
    const Eigen::Vector3d toe = pose.joints_3d_global_mm[kRightToe];
    if (frame == 19) held_toe = toe;
    if (frame == 20) released += !pose.contacts[1];
    if (frame < 22 || frame > 26) continue;
    ASSERT_TRUE(pose.contacts[1]) << frame;
    ++resumed_frames;
    // Held where it was held before the lift, not drawn in again from the filtered toe.
    EXPECT_LT((toe - held_toe).norm(), 1.0) << frame;
  }
  EXPECT_EQ(released, 1);
  EXPECT_EQ(resumed_frames, 5);
}

// only_seen_feet (`vnect run`): a foot point the network does not see is never in contact, so it
// is not held, and gives the floor no samples. The filtered person stands 20 mm above the floor
// (within the contact heights): a held toe is drawn down onto it, a free one stays. The right toe
// and ankle are unseen (a leg below the frame's edge), the left ones seen.
TEST_F(GroundingStageTest, AnUnseenFootIsNeitherHeldNorAFloorSample) {
  GroundingOptions options = StiffRoot(floor_);
  options.only_seen_feet = true;
  auto stage = GroundingStage::Create(skeleton_, options).value();
  const Eigen::Vector3d root = kRoot + Eigen::Vector3d(0.0, -20.0, 0.0);
  const FootContacts left_seen = {false, false, true, true};
  GroundedPose pose;
  for (int frame = 0; frame < 20; ++frame) {
    pose = stage->Process(IdentityRotations(), root, frame * kFrameUs, left_seen);
    ASSERT_FALSE(pose.contacts[0] || pose.contacts[1]) << frame;
  }
  ASSERT_TRUE(pose.contacts[3]);  // The left toe (its ankle is above its on-height here).
  const JointPositions filtered = ForwardKinematics(skeleton_, IdentityRotations(), root);
  EXPECT_NEAR(floor_.HeightMm(filtered[kRightToe]), 20.0, 1e-6);
  EXPECT_GT(floor_.HeightMm(pose.joints_3d_global_mm[kRightToe]), 15.0);  // Free.
  EXPECT_LT(floor_.HeightMm(pose.joints_3d_global_mm[kLeftToe]), 5.0);    // Held on the floor.

  // With the floor to be estimated, toes never seen give it nothing: it stays "estimating".
  GroundingOptions estimating = options;
  estimating.given_floor.reset();
  auto blind = GroundingStage::Create(skeleton_, estimating).value();
  for (int frame = 0; frame < 120; ++frame) {
    pose = blind->Process(IdentityRotations(), kRoot, frame * kFrameUs, {false, false, false, false});
  }
  EXPECT_EQ(pose.ground.state, GroundState::kEstimating);
  // Seen, the same feet give it one.
  auto seeing = GroundingStage::Create(skeleton_, estimating).value();
  for (int frame = 0; frame < 120; ++frame) {
    pose = seeing->Process(IdentityRotations(), kRoot, frame * kFrameUs);
  }
  EXPECT_EQ(pose.ground.state, GroundState::kEstimated);
}

}  // namespace
}  // namespace vnect::fitting
