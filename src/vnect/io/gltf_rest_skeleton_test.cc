#include "vnect/io/gltf_rest_skeleton.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/io/vrm_avatar_writer.h"
#include "vnect/io/vrm_humanoid.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect {
namespace {

// The default skeleton with other proportions, as a calibration leaves it: hips 30 % wider,
// shoulders 40 mm lower, the left forearm 20 mm longer.
Skeleton Calibrated(const std::shared_ptr<const SkeletonTopology>& topology) {
  const Skeleton base = Skeleton::Default(1640.0, topology).value();
  std::vector<Eigen::Vector3d> offsets = base.rest_offsets();
  offsets[kRightHip].x() *= 1.3;
  offsets[kLeftHip].x() *= 1.3;
  offsets[kRightShoulder].y() += 40.0;
  offsets[kLeftShoulder].y() += 40.0;
  offsets[kLeftWrist] += 20.0 * offsets[kLeftWrist].normalized();
  return base.WithRestOffsets(offsets).value();
}

std::string WriteAvatar(const Skeleton& skeleton, const std::string& name) {
  const std::string path =
      (testing::FreshTempDir("GltfRestSkeleton", name) / "avatar.vrm").string();
  std::ofstream out(path, std::ios::binary);
  EXPECT_TRUE(WriteVrmAvatar(skeleton, out).ok());
  return path;
}

TEST(ReadGltfRestSkeleton, GivesBackTheSkeletonOfTheFile) {
  for (const auto& topology : {SkeletonTopology::Body(), BodyWithHandsTopology()}) {
    const Skeleton written = Calibrated(topology);
    const StatusOr<Skeleton> read =
        ReadGltfRestSkeleton(WriteAvatar(written, std::to_string(topology->num_joints())));
    ASSERT_TRUE(read.ok()) << read.status().ToString();
    ASSERT_EQ(read->num_joints(), topology->num_joints());
    for (int j = 0; j < topology->num_joints(); ++j) {
      EXPECT_EQ(read->topology().name(j), topology->name(j));
      EXPECT_LT((read->rest_offset(j) - written.rest_offset(j)).norm(), 1e-6) << topology->name(j);
    }
  }
}

TEST(ReadGltfRestSkeleton, FailsOnWhatVnectDidNotWrite) {
  const std::filesystem::path dir = testing::FreshTempDir("GltfRestSkeleton", "bad");
  const std::string text = (dir / "poses.jsonl").string();
  std::ofstream(text) << "{\"frame\": 0}\n";
  const StatusOr<Skeleton> not_gltf = ReadGltfRestSkeleton(text);
  ASSERT_FALSE(not_gltf.ok());
  EXPECT_NE(not_gltf.status().message().find(text + ": not a binary glTF"), std::string::npos)
      << not_gltf.status().ToString();
  EXPECT_FALSE(ReadGltfRestSkeleton((dir / "missing.vrma").string()).ok());
}

TEST(VrmHumanoid, MapsBothHandsFingersWhenTheTopologyHasThem) {
  const std::shared_ptr<const SkeletonTopology>& topology = BodyWithHandsTopology();
  const StatusOr<std::vector<VrmHumanBone>> bones = VrmHumanoidOf(*topology);
  ASSERT_TRUE(bones.ok()) << bones.status().ToString();
  const StatusOr<std::vector<VrmHumanBone>> body = VrmHumanoidOf(*SkeletonTopology::Body());
  ASSERT_TRUE(body.ok());
  EXPECT_EQ(bones->size(), body->size() + 30);
  auto joint_of = [&](const std::string& vrm_name) {
    for (const VrmHumanBone& bone : *bones) {
      if (bone.vrm_name == vrm_name) return topology->name(bone.joint);
    }
    return std::string("none");
  };
  // VRM 1.0's thumb is anatomical: its metacarpal is the CMC joint's bone.
  EXPECT_EQ(joint_of("leftThumbMetacarpal"), "l_thumb_cmc");
  EXPECT_EQ(joint_of("leftThumbProximal"), "l_thumb_mcp");
  EXPECT_EQ(joint_of("rightThumbDistal"), "r_thumb_ip");
  EXPECT_EQ(joint_of("rightIndexProximal"), "r_index_mcp");
  EXPECT_EQ(joint_of("leftMiddleIntermediate"), "l_middle_pip");
  EXPECT_EQ(joint_of("rightLittleDistal"), "r_pinky_dip");
  EXPECT_EQ(joint_of("leftHand"), "l_wrist");
}

}  // namespace
}  // namespace vnect
