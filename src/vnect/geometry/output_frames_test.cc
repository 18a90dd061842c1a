#include "vnect/geometry/output_frames.h"

#include <random>

#include <gtest/gtest.h>

#include "vnect/geometry/floor_frame.h"
#include "vnect/geometry/rotation.h"

namespace vnect {
namespace {

const Eigen::Vector3d kCameraRight = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kCameraDown = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kCameraForward = Eigen::Vector3d::UnitZ();

TEST(BvhFromCamera, IsAHalfTurnAboutXToYUp) {
  const FrameTransform bvh_from_camera = BvhFromCamera();
  EXPECT_TRUE(bvh_from_camera.PreservesHandedness());
  EXPECT_EQ(bvh_from_camera.Point(kCameraRight), Eigen::Vector3d::UnitX());
  EXPECT_EQ(bvh_from_camera.Point(-kCameraDown), Eigen::Vector3d::UnitY()) << "up is +Y";
  // The rest pose faces the camera (its front is camera −z), which is BVH's +Z.
  EXPECT_EQ(bvh_from_camera.Direction(-kCameraForward), Eigen::Vector3d::UnitZ());
  // Its own inverse.
  const FrameTransform twice = bvh_from_camera * bvh_from_camera;
  EXPECT_EQ(twice.linear(), Eigen::Matrix3d::Identity());
}

TEST(UnityFromCamera, IsAPointReflectionIntoLeftHandedYUp) {
  const FrameTransform unity_from_camera = UnityFromCamera();
  EXPECT_FALSE(unity_from_camera.PreservesHandedness());
  const Eigen::Vector3d up = unity_from_camera.Direction(-kCameraDown);
  const Eigen::Vector3d forward = unity_from_camera.Direction(kCameraForward);
  const Eigen::Vector3d right = unity_from_camera.Direction(kCameraRight);
  EXPECT_EQ(up, Eigen::Vector3d::UnitY());
  EXPECT_EQ(forward, -Eigen::Vector3d::UnitZ()) << "the camera looks along Unity's -z";
  // Camera space is right-handed: right = down × forward. In Unity's left-handed axes the same
  // formula gives the opposite of the camera's right; Unity's own rule (Vector3.Cross(up, forward)
  // = right, the same formula in left-handed axes) gives it.
  EXPECT_EQ(kCameraDown.cross(kCameraForward), kCameraRight);
  EXPECT_EQ(unity_from_camera.Direction(kCameraDown).cross(forward), -right);
  EXPECT_EQ(up.cross(forward), right);
}

TEST(UnityFromCamera, LeavesRotationsAsTheyAre) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix3d r = ExpSO3(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    EXPECT_EQ(UnityFromCamera().Rotation(r), r);
    // A rotation turns points the same way in either frame: T(r p) = T(r) T(p).
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    for (const FrameTransform& t : {UnityFromCamera(), BvhFromCamera()}) {
      EXPECT_LT((t.Direction(r * p) - t.Rotation(r) * t.Direction(p)).norm(), 1e-12);
      EXPECT_NEAR(t.Rotation(r).determinant(), 1.0, 1e-12);
    }
  }
}

// For a level camera the floor frame is camera space turned up (Y up, Z back to the camera), so
// Unity's axes reached through it are UnityFromCamera()'s; for a pitched camera, Unity's y is the
// floor's normal, not the camera's up.
TEST(UnityFromWorld, AgreesWithUnityFromCameraForALevelCameraAndStandsOnAPitchedFloor) {
  const GroundPlane level = *GroundFromCameraPose(1500.0, 0.0);
  const FrameTransform level_unity =
      UnityFromWorld() * WorldFromCamera(FloorFromCamera(level, Eigen::Vector3d(0, 0, 3000)));
  EXPECT_LT((level_unity.linear() - UnityFromCamera().linear()).norm(), 1e-12);
  EXPECT_FALSE(level_unity.PreservesHandedness());

  const GroundPlane pitched = *GroundFromCameraPose(1500.0, 20.0);
  const Eigen::Vector3d pelvis(300.0, 200.0, 4000.0);
  const FrameTransform unity_from_camera =
      UnityFromWorld() * WorldFromCamera(FloorFromCamera(pitched, pelvis));
  EXPECT_LT((unity_from_camera.Direction(pitched.normal) - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  // The origin is on the floor under the pelvis: the pelvis is straight above it, at its height.
  const Eigen::Vector3d pelvis_in_unity = unity_from_camera.Point(pelvis);
  EXPECT_NEAR(pelvis_in_unity.x(), 0.0, 1e-9);
  EXPECT_NEAR(pelvis_in_unity.z(), 0.0, 1e-9);
  EXPECT_NEAR(pelvis_in_unity.y(), pitched.HeightMm(pelvis), 1e-9);
  // The camera's right stays Unity's −x (as in UnityFromCamera), laid flat.
  EXPECT_LT(unity_from_camera.Direction(kCameraRight).x(), -0.99);
}

}  // namespace
}  // namespace vnect
