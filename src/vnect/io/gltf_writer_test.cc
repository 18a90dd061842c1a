#include "vnect/io/gltf_writer.h"

#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/geometry/rotation.h"
#include "vnect/io/animation_file.h"
#include "vnect/io/vrm_animation_writer.h"
#include "vnect/io/vrm_avatar_writer.h"
#include "vnect/io/vrm_humanoid.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect {
namespace {

// Tracked poses of `skeleton` with random rotations, in front of the camera, each with a floor
// frame (a camera pitched down and turned a little) and its world joints, as the tracker gives.
std::vector<SkeletonPose> RandomPoses(const Skeleton& skeleton, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  world_from_camera.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(M_PI + 0.25, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  world_from_camera.translation() = Eigen::Vector3d(100, 1500, 3000);
  std::vector<SkeletonPose> poses;
  for (int f = 0; f < count; ++f) {
    JointRotations r = IdentityRotations();
    for (int j = 0; j < kNumJoints; ++j) {
      if (!skeleton.topology().children(j).empty()) r[j] = ExpSO3(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    }
    SkeletonPose pose;
    pose.frame = f;
    pose.timestamp_us = f * 33'333;
    pose.state = TrackingState::kTracked;
    pose.root_mm = Eigen::Vector3d(300 * u(rng), 200 * u(rng), 3000 + 500 * u(rng));
    pose.joints_3d_global_mm = BodyJoints(ForwardKinematics(skeleton, r, pose.root_mm));
    for (int j = 0; j < kNumJoints; ++j) pose.joint_rotations[j] = Eigen::Quaterniond(r[j]);
    pose.world_from_camera = world_from_camera;
    Joints3D world;
    for (int j = 0; j < kNumJoints; ++j) world[j] = world_from_camera * pose.joints_3d_global_mm[j];
    pose.joints_3d_world_mm = world;
    poses.push_back(pose);
  }
  return poses;
}

SkeletalAnimation Record(const std::vector<SkeletonPose>& poses) {
  SkeletalAnimationRecorder recorder(SkeletonTopology::Body(), 1.0 / 30);
  for (const SkeletonPose& pose : poses) EXPECT_TRUE(recorder.Add(pose).ok());
  return recorder.Build();
}

tinygltf::Model ReadGlb(const std::string& bytes) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  EXPECT_TRUE(loader.LoadBinaryFromMemory(&model, &error, &warning,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned int>(bytes.size())))
      << error;
  EXPECT_EQ(warning, "");
  return model;
}

template <typename T>
const T* AccessorData(const tinygltf::Model& model, int accessor) {
  const tinygltf::Accessor& a = model.accessors[accessor];
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  return reinterpret_cast<const T*>(model.buffers[view.buffer].data.data() + view.byteOffset +
                                    a.byteOffset);
}

// Every node's world position (m) at key `frame` of the model's animation, by glTF's rules:
// node = translation · rotation, animated values replacing the static ones.
std::vector<Eigen::Vector3d> WorldPositionsAt(const tinygltf::Model& model, int frame) {
  std::vector<Eigen::Vector3d> translation(model.nodes.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Quaterniond> rotation(model.nodes.size(), Eigen::Quaterniond::Identity());
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    const std::vector<double>& t = model.nodes[n].translation;
    if (t.size() == 3) translation[n] = Eigen::Vector3d(t[0], t[1], t[2]);
  }
  const tinygltf::Animation& animation = model.animations.at(0);
  for (const tinygltf::AnimationChannel& channel : animation.channels) {
    const int output = animation.samplers[channel.sampler].output;
    const float* v = AccessorData<float>(model, output);
    if (channel.target_path == "translation") {
      translation[channel.target_node] = Eigen::Vector3f(v + 3 * frame).cast<double>();
    } else {
      const float* q = v + 4 * frame;
      rotation[channel.target_node] = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
    }
  }
  std::vector<Eigen::Vector3d> world(model.nodes.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Quaterniond> world_rotation(model.nodes.size(), Eigen::Quaterniond::Identity());
  // The scene's roots first, then down the children.
  std::vector<int> stack(model.scenes[0].nodes.begin(), model.scenes[0].nodes.end());
  for (int n : stack) world[n] = translation[n], world_rotation[n] = rotation[n];
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    for (int c : model.nodes[n].children) {
      world[c] = world[n] + world_rotation[n] * translation[c];
      world_rotation[c] = world_rotation[n] * rotation[c];
      stack.push_back(c);
    }
  }
  return world;
}

TEST(WriteGltfAnimation, NodesPlayedToEachKeyAreThePosesWorldJoints) {
  const Skeleton skeleton = Skeleton::Default().value();
  const std::vector<SkeletonPose> poses = RandomPoses(skeleton, 20, 1);
  std::ostringstream out;
  ASSERT_TRUE(WriteGltfAnimation(skeleton, Record(poses), out).ok());
  const tinygltf::Model model = ReadGlb(out.str());
  ASSERT_EQ(model.skins.size(), 1u);
  ASSERT_EQ(model.skins[0].joints.size(), static_cast<size_t>(kNumJoints));
  ASSERT_EQ(model.meshes.size(), 1u);
  ASSERT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.animations[0].channels.size(), 1u + kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(model.nodes[model.skins[0].joints[j]].name, kJointName[j]);
  const int input = model.animations[0].samplers[0].input;
  EXPECT_EQ(model.accessors[input].count, poses.size());
  for (int f : {0, 7, 19}) {
    const std::vector<Eigen::Vector3d> world = WorldPositionsAt(model, f);
    for (int j = 0; j < kNumJoints; ++j) {
      const Eigen::Vector3d want_m = (*poses[f].joints_3d_world_mm)[j] * 1e-3;
      EXPECT_LT((world[model.skins[0].joints[j]] - want_m).norm(), 1e-5) << "frame " << f << " " << kJointName[j];
    }
  }
}

TEST(WriteGltfAnimation, UntrackedFramesHoldTheLastPose) {
  const Skeleton skeleton = Skeleton::Default().value();
  std::vector<SkeletonPose> poses = RandomPoses(skeleton, 4, 2);
  SkeletonPose lost;
  lost.frame = 2;
  poses[2] = lost;
  const SkeletalAnimation animation = Record(poses);
  ASSERT_EQ(animation.frames(), 4);
  EXPECT_EQ(animation.root_translation_m[2], animation.root_translation_m[1]);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_TRUE(animation.rotations[2 * kNumJoints + j].isApprox(animation.rotations[kNumJoints + j]));
  }
}

TEST(WriteGltfAnimation, TheMannequinIsBoundToTheRestPoseOnTheFloor) {
  const Skeleton skeleton = Skeleton::Default(1800).value();
  const GltfRestPose rest = GltfRestPoseOf(skeleton);
  const SkinnedMesh mesh = MannequinMesh(skeleton, rest);
  ASSERT_FALSE(mesh.positions.empty());
  ASSERT_EQ(mesh.positions.size(), mesh.joints.size());
  float lowest = 1e9f, highest = -1e9f;
  for (const Eigen::Vector3f& p : mesh.positions) {
    lowest = std::min(lowest, p.y());
    highest = std::max(highest, p.y());
  }
  // The feet stand on the floor (y = 0, to 5 mm) and the head ends near the height.
  EXPECT_GT(lowest, -0.005f);
  EXPECT_LT(lowest, 0.02f);
  EXPECT_NEAR(highest, 1.8f, 0.02f);
  for (uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
}

TEST(VrmHumanoid, NamesTheRequiredBonesASkeletonLacks) {
  std::vector<JointSpec> joints;
  for (int j = 0; j < kNumJoints; ++j) {
    if (j == kLeftWrist || j == kLeftHand) continue;  // An arm that ends at the elbow.
    const int parent = kJointParent[j];
    joints.push_back({std::string(kJointName[j]), parent});
  }
  // Re-index the parents onto the remaining joints.
  std::vector<int> ids;
  for (int j = 0; j < kNumJoints; ++j) {
    if (j != kLeftWrist && j != kLeftHand) ids.push_back(j);
  }
  for (JointSpec& joint : joints) {
    if (joint.parent >= 0) joint.parent = static_cast<int>(std::find(ids.begin(), ids.end(), joint.parent) - ids.begin());
  }
  std::vector<int> order;
  for (int j : kJointsParentFirst) {
    if (j != kLeftWrist && j != kLeftHand) order.push_back(static_cast<int>(std::find(ids.begin(), ids.end(), j) - ids.begin()));
  }
  auto topology = SkeletonTopology::Create(joints, order);
  ASSERT_TRUE(topology.ok()) << topology.status().ToString();
  const auto bones = VrmHumanoidOf(**topology);
  ASSERT_FALSE(bones.ok());
  EXPECT_NE(bones.status().message().find("leftHand (joint l_wrist)"), std::string::npos)
      << bones.status().ToString();

  // `--vrma` on it fails at Open, before any frame, and leaves no file.
  const std::filesystem::path dir = testing::FreshTempDir("VrmHumanoid", "lacking");
  const std::string path = (dir / "out.vrma").string();
  auto file = AnimationFile::Open(path, AnimationFormat::kVrma, 1.0 / 30, *topology);
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.status().ToString().find("--vrma"), std::string::npos) << file.status().ToString();
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  // The body has every bone VRM requires.
  EXPECT_TRUE(VrmHumanoidOf(*SkeletonTopology::Body()).ok());
}

TEST(AnimationFile, AnUnwritablePathFailsAtOpen) {
  for (AnimationFormat format : {AnimationFormat::kGltf, AnimationFormat::kVrma}) {
    auto file = AnimationFile::Open("/nonexistent-folder/out.glb", format, 1.0 / 30);
    ASSERT_FALSE(file.ok());
    EXPECT_NE(file.status().ToString().find(format == AnimationFormat::kGltf ? "--gltf" : "--vrma"),
              std::string::npos);
  }
}

TEST(AnimationFile, CommitsOnlyAtFinish) {
  const Skeleton skeleton = Skeleton::Default().value();
  const std::filesystem::path dir = testing::FreshTempDir("AnimationFile", "commit");
  const std::string path = (dir / "out.glb").string();
  auto file = AnimationFile::Open(path, AnimationFormat::kGltf, 1.0 / 25);
  ASSERT_TRUE(file.ok()) << file.status().ToString();
  EXPECT_FALSE((*file)->Finish(skeleton).ok());  // No frame yet.
  for (const SkeletonPose& pose : RandomPoses(skeleton, 3, 3)) ASSERT_TRUE((*file)->Add(pose).ok());
  EXPECT_FALSE(std::filesystem::exists(path));
  ASSERT_TRUE((*file)->Finish(skeleton).ok());
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
}

TEST(VrmFiles, CarryTheExtensionsWithEveryRequiredBone) {
  const Skeleton skeleton = Skeleton::Default().value();
  std::ostringstream avatar_out, animation_out;
  ASSERT_TRUE(WriteVrmAvatar(skeleton, avatar_out).ok());
  ASSERT_TRUE(WriteVrmAnimation(skeleton, Record(RandomPoses(skeleton, 5, 4)), animation_out).ok());
  for (const auto& [bytes, extension] : {std::pair{avatar_out.str(), "VRMC_vrm"},
                                         std::pair{animation_out.str(), "VRMC_vrm_animation"}}) {
    const tinygltf::Model model = ReadGlb(bytes);
    ASSERT_EQ(model.extensions.count(extension), 1u) << extension;
    const tinygltf::Value& humanoid = model.extensions.at(extension).Get("humanoid");
    const tinygltf::Value& bones = humanoid.Get("humanBones");
    for (std::string_view bone : kVrmRequiredBones) {
      ASSERT_TRUE(bones.Has(std::string(bone))) << extension << " " << bone;
      const int node = bones.Get(std::string(bone)).Get("node").GetNumberAsInt();
      // VRM's rest pose: no node rotation.
      EXPECT_TRUE(model.nodes.at(node).rotation.empty()) << bone;
    }
    EXPECT_EQ(model.extensions.at(extension).Get("specVersion").Get<std::string>(), "1.0");
  }
}

}  // namespace
}  // namespace vnect
