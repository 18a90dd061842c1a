#include "vnect/output/gltf_sink.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/io/skeletal_animation.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

const StreamInfo kStream{.fps = 25.0, .frame_size = cv::Size(160, 120)};

// Frame `index` with `skeleton`'s person in view in its rest pose, or nobody.
FrameResult ResultAt(int64_t index, bool tracked, std::shared_ptr<const Skeleton> skeleton) {
  FrameResult result;
  result.frame.index = index;
  result.frame.timestamp_us = index * 40000;
  result.new_person_skeleton = skeleton;
  if (!tracked) return result;
  PersonResult& person = result.people.emplace_back();
  person.skeleton = std::move(skeleton);
  person.pose.frame = index;
  person.pose.timestamp_us = index * 40000;
  person.pose.state = TrackingState::kTracked;
  person.pose.root_mm = Eigen::Vector3d(0, 0, 4000);
  person.pose.joint_rotations.fill(Eigen::Quaterniond::Identity());
  return result;
}

tinygltf::Model Read(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, path)) << error;
  return model;
}

// One key per frame at the stream's rate, untracked frames included; the rest pose is the
// person's skeleton as it ended (calibration replaced it), also when nobody is in view at the end.
TEST(GltfSink, OneKeyPerFrameAndTheSkeletonAsItEnded) {
  const fs::path dir = testing::FreshTempDir("gltf_sink_test", "keys");
  auto provisional = std::make_shared<const Skeleton>(*Skeleton::Default(1600.0));
  auto calibrated = std::make_shared<const Skeleton>(*Skeleton::Default(1850.0));
  for (AnimationFormat format : {AnimationFormat::kGltf, AnimationFormat::kVrma}) {
    const std::string path = (dir / (format == AnimationFormat::kGltf ? "m.glb" : "m.vrma")).string();
    auto sink = GltfSink::Open(path, format, kStream);
    ASSERT_TRUE(sink.ok()) << sink.status().ToString();
    for (int i = 0; i < 4; ++i) {
      ASSERT_TRUE((*sink)->Write(ResultAt(i, i != 2, i < 1 ? provisional : calibrated)).ok());
    }
    ASSERT_TRUE((*sink)->Write(ResultAt(4, /*tracked=*/false, provisional)).ok());
    EXPECT_FALSE(fs::exists(path));
    ASSERT_TRUE((*sink)->Finish().ok());
    EXPECT_EQ((*sink)->files(), std::vector<std::string>{path});

    const tinygltf::Model model = Read(path);
    ASSERT_EQ(model.animations.size(), 1u);
    const tinygltf::Accessor& times = model.accessors[model.animations[0].samplers[0].input];
    EXPECT_EQ(times.count, 5u);
    EXPECT_NEAR(times.maxValues.at(0), 4 * 0.04, 1e-6);
    const int pelvis = model.scenes[0].nodes[0];
    EXPECT_EQ(model.nodes[pelvis].name, "pelvis");
    EXPECT_NEAR(model.nodes[pelvis].translation.at(1), GltfRestPoseOf(*calibrated).root_m.y(), 1e-9);
    EXPECT_EQ(model.meshes.size(), format == AnimationFormat::kGltf ? 1u : 0u);
  }
}

TEST(GltfSink, WithoutFinishLeavesNothing) {
  const fs::path dir = testing::FreshTempDir("gltf_sink_test", "abandoned");
  {
    auto sink = GltfSink::Open((dir / "m.glb").string(), AnimationFormat::kGltf, kStream);
    ASSERT_TRUE(sink.ok());
    auto skeleton = std::make_shared<const Skeleton>(*Skeleton::Default());
    ASSERT_TRUE((*sink)->Write(ResultAt(0, true, skeleton)).ok());
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace vnect
