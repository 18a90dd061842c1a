#include "vnect/output/run_outputs.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/io/bvh_reader.h"
#include "vnect/io/pose_jsonl.h"
#include "vnect/video/frame_source.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) { return testing::FreshTempDir("outputs_test", name); }

const StreamInfo kStream{.fps = 25.0, .frame_size = cv::Size(160, 120)};

// Frame `index` with one person in view (tracked) or nobody; `skeleton` is the person's and the
// one a new person would start with.
FrameResult ResultAt(int64_t index, bool tracked,
                     std::shared_ptr<const Skeleton> skeleton =
                         std::make_shared<const Skeleton>(*Skeleton::Default())) {
  FrameResult result;
  result.frame.index = index;
  result.frame.timestamp_us = index * 40000;
  result.frame.bgr = cv::Mat(120, 160, CV_8UC3, cv::Scalar(255, 255, 255));
  result.new_person_skeleton = skeleton;
  result.camera = std::make_shared<const PinholeCamera>(500, 500, 80, 60, 160, 120);
  if (!tracked) return result;
  PersonResult& person = result.people.emplace_back();
  person.skeleton = std::move(skeleton);
  SkeletonPose& pose = person.pose;
  pose.frame = index;
  pose.timestamp_us = index * 40000;
  pose.state = TrackingState::kTracked;
  for (int j = 0; j < kNumJoints; ++j) {
    pose.joints_3d_mm[j] = Eigen::Vector3d(10.0 * j, 50.0 * j - 500, 0);
    pose.joints_3d_global_mm[j] = pose.joints_3d_mm[j] + Eigen::Vector3d(0, 0, 4000);
  }
  pose.root_mm = Eigen::Vector3d(0, 0, 4000);
  pose.joint_rotations.fill(Eigen::Quaterniond::Identity());
  pose.keypoints_2d = Keypoints2D{};
  return result;
}

TEST(OpenRunOutputs, WritesEveryFrameToEachOutputOnFinish) {
  fs::path dir = TempDir("all");
  RunOutputsOptions options;
  options.json_path = (dir / "poses.jsonl").string();
  options.bvh_path = (dir / "motion.bvh").string();
  options.overlay_path = (dir / "overlay.mp4").string();
  auto outputs = OpenRunOutputs(options, kStream);
  ASSERT_TRUE(outputs.ok()) << outputs.status().ToString();
  for (int i = 0; i < 6; ++i) ASSERT_TRUE((*outputs)->Write(ResultAt(i, i != 3)).ok());
  EXPECT_FALSE(fs::exists(options.json_path));
  EXPECT_FALSE(fs::exists(options.bvh_path));
  EXPECT_FALSE(fs::exists(options.overlay_path));
  EXPECT_TRUE((*outputs)->files().empty());
  ASSERT_TRUE((*outputs)->Finish().ok());
  EXPECT_EQ((*outputs)->files(),
            (std::vector<std::string>{options.json_path, options.bvh_path, options.overlay_path}));

  auto poses = ReadPoses(options.json_path);
  ASSERT_TRUE(poses.ok()) << poses.status().ToString();
  ASSERT_EQ(poses->size(), 6u);
  EXPECT_EQ((*poses)[3].state, TrackingState::kUntracked);
  EXPECT_EQ((*poses)[3].frame, 3) << "a frame with nobody is still a line, with its index";
  EXPECT_EQ((*poses)[3].timestamp_us, 3 * 40000);
  EXPECT_EQ((*poses)[4].state, TrackingState::kTracked);
  EXPECT_NEAR((*poses)[4].joints_3d_global_mm[20].z(), 4000.0, 1e-6);

  auto bvh = ReadBvh(options.bvh_path);
  ASSERT_TRUE(bvh.ok()) << bvh.status().ToString();
  EXPECT_EQ(bvh->num_frames(), 6);
  EXPECT_NEAR(bvh->frame_time_s, 0.04, 1e-9);

  auto video = OpenFrameSource(options.overlay_path, {});
  ASSERT_TRUE(video.ok()) << video.status().ToString();
  EXPECT_EQ((*video)->frame_size(), cv::Size(160, 120));
}

// The BVH's rest pose is the person's skeleton as it ended (calibration replaced it), also when
// nobody is in view at the end.
TEST(OpenRunOutputs, BvhTakesTheSkeletonFromTheFrames) {
  fs::path dir = TempDir("skeleton");
  RunOutputsOptions options;
  options.bvh_path = (dir / "motion.bvh").string();
  auto outputs = OpenRunOutputs(options, kStream);
  ASSERT_TRUE(outputs.ok()) << outputs.status().ToString();
  auto provisional = std::make_shared<const Skeleton>(*Skeleton::Default(1600.0));
  auto calibrated = std::make_shared<const Skeleton>(*Skeleton::Default(1850.0));
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE((*outputs)->Write(ResultAt(i, true, i < 2 ? provisional : calibrated)).ok());
  }
  ASSERT_TRUE((*outputs)->Write(ResultAt(4, /*tracked=*/false, provisional)).ok());
  ASSERT_TRUE((*outputs)->Finish().ok());
  auto bvh = ReadBvh(options.bvh_path);
  ASSERT_TRUE(bvh.ok()) << bvh.status().ToString();
  const int elbow = bvh->FindJoint("r_elbow");
  ASSERT_GE(elbow, 0);
  EXPECT_NEAR(bvh->joints[elbow].offset.norm(), 0.1 * calibrated->bone_length_mm(kRightElbow), 1e-5);
}

// With nobody ever in view the BVH is the skeleton a person would have had, held in its rest pose.
TEST(OpenRunOutputs, BvhOfNobodyHasTheNewPersonSkeleton) {
  fs::path dir = TempDir("nobody");
  RunOutputsOptions options;
  options.bvh_path = (dir / "motion.bvh").string();
  auto outputs = OpenRunOutputs(options, kStream);
  ASSERT_TRUE(outputs.ok()) << outputs.status().ToString();
  auto skeleton = std::make_shared<const Skeleton>(*Skeleton::Default(1850.0));
  for (int i = 0; i < 3; ++i) ASSERT_TRUE((*outputs)->Write(ResultAt(i, false, skeleton)).ok());
  ASSERT_TRUE((*outputs)->Finish().ok());
  auto bvh = ReadBvh(options.bvh_path);
  ASSERT_TRUE(bvh.ok()) << bvh.status().ToString();
  EXPECT_EQ(bvh->num_frames(), 3);
  const int elbow = bvh->FindJoint("r_elbow");
  ASSERT_GE(elbow, 0);
  EXPECT_NEAR(bvh->joints[elbow].offset.norm(), 0.1 * skeleton->bone_length_mm(kRightElbow), 1e-5);
}

TEST(OpenRunOutputs, UnwritablePathFailsAtOpenAndLeavesNothing) {
  RunOutputsOptions options;
  options.json_path = "/no/such/folder/poses.jsonl";
  auto outputs = OpenRunOutputs(options, kStream);
  ASSERT_FALSE(outputs.ok());
  EXPECT_NE(outputs.status().message().find("/no/such/folder"), std::string::npos);

  fs::path dir = TempDir("folder");
  options.json_path = dir.string();
  EXPECT_FALSE(OpenRunOutputs(options, kStream).ok());

  options.json_path = (dir / "poses.jsonl").string();
  options.bvh_path = (dir / "motion.bvh").string();
  options.overlay_path = "/no/such/folder/out.mp4";
  EXPECT_FALSE(OpenRunOutputs(options, kStream).ok());
  EXPECT_TRUE(fs::is_empty(dir)) << "the temporaries of the failed open are gone";
}

TEST(OpenRunOutputs, AbandonedRunLeavesNoFiles) {
  fs::path dir = TempDir("abandoned");
  RunOutputsOptions options;
  options.json_path = (dir / "poses.jsonl").string();
  options.bvh_path = (dir / "motion.bvh").string();
  options.overlay_path = (dir / "overlay.mp4").string();
  {
    auto outputs = OpenRunOutputs(options, kStream);
    ASSERT_TRUE(outputs.ok());
    ASSERT_TRUE((*outputs)->Write(ResultAt(0, true)).ok());
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(OpenRunOutputs, DisplayWithoutAGraphicalSessionFailsClearly) {
  const char* display = std::getenv("DISPLAY");
  std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  std::string saved_wayland = wayland ? wayland : "";
  unsetenv("WAYLAND_DISPLAY");
  RunOutputsOptions options;
  options.display = true;
  auto outputs = OpenRunOutputs(options, kStream);
  ASSERT_FALSE(outputs.ok());
  EXPECT_EQ(outputs.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(outputs.status().message().find("DISPLAY"), std::string::npos);
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
  if (!saved_wayland.empty()) setenv("WAYLAND_DISPLAY", saved_wayland.c_str(), 1);
}

// Several people: a people line per frame (ascending ids, everyone's single-person fields, an
// empty list for nobody) and one BVH per person from the frame they appear to the end.
TEST(OpenRunOutputs, SeveralPeopleGetPeopleLinesAndABvhEach) {
  fs::path dir = TempDir("people");
  RunOutputsOptions options;
  options.max_people = 2;
  options.json_path = (dir / "poses.jsonl").string();
  options.bvh_path = (dir / "motion.bvh").string();
  auto outputs = OpenRunOutputs(options, kStream);
  ASSERT_TRUE(outputs.ok()) << outputs.status().ToString();
  for (int i = 0; i < 5; ++i) {
    FrameResult result = ResultAt(i, /*tracked=*/i != 2);
    if (!result.people.empty()) result.people.front().track_id = 3;
    if (i >= 3) {  // A second person, id 1, listed first by the regressor.
      PersonResult second = ResultAt(i, true).people.front();
      second.track_id = 1;
      second.pose.root_mm.x() = 700;
      result.people.insert(result.people.begin(), second);
    }
    ASSERT_TRUE((*outputs)->Write(result).ok());
  }
  ASSERT_TRUE((*outputs)->Finish().ok());
  const std::string bvh_1 = (dir / "motion.1.bvh").string(), bvh_3 = (dir / "motion.3.bvh").string();
  EXPECT_EQ((*outputs)->files(), (std::vector<std::string>{options.json_path, bvh_1, bvh_3}));
  EXPECT_FALSE(fs::exists(options.bvh_path));

  std::ifstream lines(options.json_path);
  std::vector<nlohmann::json> parsed;
  for (std::string line; std::getline(lines, line);) parsed.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(parsed.size(), 5u);
  EXPECT_EQ(parsed[2]["frame"], 2);
  EXPECT_EQ(parsed[2]["people"], nlohmann::json::array());
  ASSERT_EQ(parsed[4]["people"].size(), 2u);
  EXPECT_EQ(parsed[4]["people"][0]["id"], 1);
  EXPECT_EQ(parsed[4]["people"][1]["id"], 3);
  EXPECT_EQ(parsed[4]["people"][0]["root_mm"][0], 700.0);
  EXPECT_EQ(parsed[4]["people"][1]["state"], "tracked");
  EXPECT_FALSE(parsed[4]["people"][1].contains("frame"));  // Once, on the line.
  // A person's fields are their single-person pose line's.
  nlohmann::json single = PoseToJson(ResultAt(4, true).people.front().pose);
  single.erase("frame");
  single.erase("timestamp_us");
  nlohmann::json written = parsed[4]["people"][1];
  written.erase("id");
  EXPECT_EQ(written, single);

  auto clip_3 = ReadBvh(bvh_3);
  auto clip_1 = ReadBvh(bvh_1);
  ASSERT_TRUE(clip_3.ok() && clip_1.ok());
  EXPECT_EQ(clip_3->num_frames(), 5);  // From frame 0; frame 2 holds the last pose.
  EXPECT_EQ(clip_1->num_frames(), 2);  // From frame 3, where they appear.
}

TEST(OpenRunOutputs, SeveralPeopleWithNobodyEverInViewFailsAtFinish) {
  fs::path dir = TempDir("nobody");
  RunOutputsOptions options;
  options.max_people = 3;
  options.bvh_path = (dir / "motion.bvh").string();
  auto outputs = OpenRunOutputs(options, kStream);
  ASSERT_TRUE(outputs.ok()) << outputs.status().ToString();
  ASSERT_TRUE((*outputs)->Write(ResultAt(0, false)).ok());
  const Status finished = (*outputs)->Finish();
  EXPECT_FALSE(finished.ok());
  EXPECT_NE(finished.message().find("nobody was in view"), std::string::npos) << finished.ToString();
}

}  // namespace
}  // namespace vnect
