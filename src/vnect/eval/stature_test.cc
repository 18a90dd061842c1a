#include "vnect/eval/stature.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "vnect/skeleton/kinematics.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {
namespace {

// Root-relative joints of `skeleton` in `frames` random poses (every joint turned up to ~70°).
std::vector<Joints3D> RandomPoses(const Skeleton& skeleton, int frames) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 0.7);
  std::vector<Joints3D> poses;
  for (int f = 0; f < frames; ++f) {
    JointRotations rotations = IdentityRotations();
    for (Eigen::Matrix3d& r : rotations) {
      const Eigen::Vector3d axis_angle(normal(rng), normal(rng), normal(rng));
      r = Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()).toRotationMatrix();
    }
    poses.push_back(BodyJoints(ForwardKinematics(skeleton, rotations, Eigen::Vector3d::Zero())));
  }
  return poses;
}

// The stature of a skeleton's motion is its HeightMm(), whatever the poses: what
// `--person-height-mm` scales a calibrated skeleton to.
TEST(StatureMm, IsTheSkeletonsHeightWhateverThePoses) {
  for (const double height_mm : {1550.0, 1700.0, 1850.0}) {
    const Skeleton skeleton = Skeleton::Default(height_mm).value();
    const auto stature = StatureMm(RandomPoses(skeleton, 50));
    ASSERT_TRUE(stature.ok()) << stature.status().ToString();
    EXPECT_NEAR(*stature, height_mm, 0.5);
  }
}

TEST(StatureMm, ScalesWithTheBones) {
  const Skeleton skeleton = Skeleton::Default().value();
  std::vector<Joints3D> poses = RandomPoses(skeleton, 30), larger = poses;
  for (Joints3D& p : larger) {
    for (Eigen::Vector3d& x : p) x *= 1.05;
  }
  EXPECT_NEAR(StatureMm(larger).value() / StatureMm(poses).value(), 1.05, 1e-6);
}

TEST(StatureMm, NoFramesIsAnError) { EXPECT_FALSE(StatureMm({}).ok()); }

}  // namespace
}  // namespace vnect
