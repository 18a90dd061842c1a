// `vnect detect --hands` and `vnect run --hands` as a user runs them: the "hands" field where the
// hand path found MediaPipe Holistic's hands, absent without --hands, and a missing hand model as
// a clear error naming the file (exit 1, no output left behind).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vnect/core/testing/command_runner.h"
#include "vnect/core/testing/temp_dir.h"
#include "vnect/regressor/blazepose/mediapipe_reference.h"

namespace vnect::hands {
namespace {

namespace fs = std::filesystem;
using vnect::testing::CommandResult;
using vnect::testing::RunCommand;

const std::string kVnect = std::string(VNECT_BINARY_DIR) + "/apps/vnect/vnect";
const std::string kImages = std::string(VNECT_DATA_DIR) + "/images";
const std::string kSharedVideo = std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4";

fs::path TempDir(const std::string& name) {
  return vnect::testing::FreshTempDir("hands_command_test", name);
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

// `vnect run --hands` with `flags` on the shared video's first 10 frames, pose lines to `json`.
CommandResult RunTenFramesWithHands(const std::string& flags, const fs::path& json) {
  return RunCommand(kVnect + " run --input " + kSharedVideo + " --max-frames 10 --hands " + flags +
                    " --json " + json.string());
}

// Of a run's pose lines: the tracked ones, which must all carry "hands", and the hands found in
// them.
struct HandCounts {
  int lines_with_hands = 0;
  int found = 0;
};
HandCounts CountHands(const fs::path& pose_lines) {
  std::ifstream lines(pose_lines);
  std::string line;
  HandCounts counts;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.at("state") == "untracked") continue;
    EXPECT_TRUE(j.contains("hands")) << line.substr(0, 200);
    counts.lines_with_hands += j.contains("hands");
    for (const char* side : {"left", "right"}) {
      const nlohmann::json& hand = j["hands"][side];
      if (hand.is_object() && hand.at("tracked").get<bool>()) ++counts.found;
    }
  }
  return counts;
}

// `vnect detect --hands FLAGS` on standing_white_bg.jpg: for each of its two hands, which
// MediaPipe Holistic finds, the distances (px, sorted) of our 21 landmarks to Holistic's.
std::map<std::string, std::vector<double>> DetectHandErrorsPx(const fs::path& dir,
                                                               const std::string& flags) {
  const fs::path json = dir / "out.json";
  const CommandResult r = RunCommand(kVnect + " detect --image " + kImages +
                                     "/standing_white_bg.jpg --hands " + flags + " --json " +
                                     json.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("hands: left found, right found"), std::string::npos) << r.output;
  std::map<std::string, std::vector<double>> errors;
  if (r.exit_code != 0) return errors;
  const nlohmann::json j = ReadJson(json);
  const auto ref = blazepose::testing::ReadReference(
      blazepose::testing::ReferenceDir() + "/holistic/static/complexity_1/standing_white_bg.json");
  for (const auto& [side, hand] :
       {std::pair{"left", ref.left_hand}, std::pair{"right", ref.right_hand}}) {
    const nlohmann::json& ours = j.at("hands").at(side);
    EXPECT_TRUE(ours.is_object() && ours.at("tracked").get<bool>()) << side;
    EXPECT_EQ(ours.at("world_landmarks").size(), 21u) << side;
    if (!ours.is_object() || ours.at("landmarks").size() != 21u || hand.landmarks.size() != 21u) {
      ADD_FAILURE() << side << ": not 21 landmarks";
      continue;
    }
    for (int i = 0; i < 21; ++i) {
      errors[side].push_back(
          std::hypot(ours["landmarks"][i][0].get<double>() - hand.landmarks[i].x,
                     ours["landmarks"][i][1].get<double>() - hand.landmarks[i].y));
    }
    std::sort(errors[side].begin(), errors[side].end());
  }
  return errors;
}

TEST(VnectDetectHands, WritesBothHandsWhereMediaPipeFindsThem) {
  const fs::path dir = TempDir("detect");
  const auto errors = DetectHandErrorsPx(dir, "");
  ASSERT_EQ(errors.size(), 2u);
  for (const auto& [side, e] : errors) EXPECT_LT(e.back(), 0.5) << side;  // Every landmark.
  // Without --hands the JSON has no "hands" field.
  const CommandResult plain = RunCommand(kVnect + " detect --image " + kImages +
                                         "/standing_white_bg.jpg --json " +
                                         (dir / "plain.json").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_FALSE(ReadJson(dir / "plain.json").contains("hands"));
}

// `vnect detect --hands --hand-model lite`: MediaPipe Hands' lighter network finds both hands of
// the photo, near Holistic's (measured: per-hand median 1.34 and 4.45 px, worst landmark 9.6 px);
// --hand-model without --hands is refused.
TEST(VnectDetectHands, LiteHandModelOnRequest) {
  const fs::path dir = TempDir("detect_lite");
  const std::string photo = kImages + "/standing_white_bg.jpg";
  const auto errors = DetectHandErrorsPx(dir, "--hand-model lite");
  ASSERT_EQ(errors.size(), 2u);
  for (const auto& [side, e] : errors) {
    EXPECT_LT(e[10], 6.0) << side;  // The median.
    EXPECT_LT(e.back(), 15.0) << side;
  }
  const CommandResult without_hands =
      RunCommand(kVnect + " detect --image " + photo + " --hand-model lite");
  EXPECT_NE(without_hands.exit_code, 0);
  EXPECT_NE(without_hands.output.find("--hands"), std::string::npos) << without_hands.output;
}

TEST(VnectDetectHands, NoHandLookedForWhereTheWristIsNotVisible) {
  const fs::path dir = TempDir("tennis");
  const CommandResult r = RunCommand(kVnect + " detect --image " + kImages +
                                     "/coco_415_tennis.jpg --hands --json " +
                                     (dir / "out.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json hands = ReadJson(dir / "out.json").at("hands");
  // README of mediapipe_reference: left wrist not visible, right hand flag 0.01.
  EXPECT_TRUE(hands.at("left").is_null());
  ASSERT_TRUE(hands.at("right").is_object());
  EXPECT_FALSE(hands.at("right").at("tracked").get<bool>());
}

TEST(VnectHands, MissingHandModelIsAnErrorNamingTheFile) {
  const fs::path dir = TempDir("missing");
  const fs::path models = dir / "models";
  fs::create_directories(models);
  for (const char* file : {"pose_detection.tflite", "pose_landmark_lite.tflite"}) {
    fs::copy_file(fs::path(VNECT_MODEL_DIR) / file, models / file);
  }
  fs::copy_file(fs::path(VNECT_MODEL_DIR) / "hand_recrop.tflite", models / "hand_recrop.tflite");
  const CommandResult detect = RunCommand(
      kVnect + " detect --image " + kImages + "/standing_white_bg.jpg --model lite --hands " +
      "--model-dir " + models.string() + " --json " + (dir / "out.json").string());
  EXPECT_EQ(detect.exit_code, 1) << detect.output;
  EXPECT_NE(detect.output.find("hand_landmark_full.tflite"), std::string::npos) << detect.output;
  EXPECT_FALSE(fs::exists(dir / "out.json"));
  const CommandResult run = RunCommand(
      kVnect + " run --input " + kImages + "/standing_white_bg.jpg --model lite --hands " +
      "--model-dir " + models.string() + " --json " + (dir / "out.jsonl").string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("hand_landmark_full.tflite"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out.jsonl"));
  // Without --hands the hand models are not needed.
  const CommandResult body = RunCommand(
      kVnect + " run --input " + kImages + "/standing_white_bg.jpg --model lite --model-dir " +
      models.string() + " --json " + (dir / "body.jsonl").string());
  EXPECT_EQ(body.exit_code, 0) << body.output;
}

// --hand-model lite: MediaPipe Hands' lighter network in the same path, named in the summary;
// its file missing is an error naming it; the flag means nothing without --hands, and only lite
// and full are networks.
TEST(VnectRunHands, LiteHandModelOnRequest) {
  const fs::path dir = TempDir("lite");
  const std::string& input = kSharedVideo;
  const CommandResult r = RunTenFramesWithHands("--hand-model lite", dir / "lite.jsonl");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("+hands-lite"), std::string::npos) << r.output;
  const HandCounts counts = CountHands(dir / "lite.jsonl");
  EXPECT_EQ(counts.lines_with_hands, 10);
  EXPECT_GT(counts.found, 10);

  const fs::path models = dir / "models";
  fs::create_directories(models);
  for (const char* file : {"pose_detection.tflite", "pose_landmark_full.tflite",
                           "hand_recrop.tflite", "hand_landmark_full.tflite"}) {
    fs::copy_file(fs::path(VNECT_MODEL_DIR) / file, models / file);
  }
  const CommandResult missing = RunCommand(kVnect + " run --input " + input +
                                           " --max-frames 3 --hands --hand-model lite " +
                                           "--model-dir " + models.string());
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("hand_landmark_lite.tflite"), std::string::npos)
      << missing.output;

  const CommandResult without_hands =
      RunCommand(kVnect + " run --input " + input + " --max-frames 3 --hand-model lite");
  EXPECT_NE(without_hands.exit_code, 0);
  EXPECT_NE(without_hands.output.find("--hands"), std::string::npos) << without_hands.output;
  const CommandResult unknown =
      RunCommand(kVnect + " run --input " + input + " --max-frames 3 --hands --hand-model tiny");
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("tiny"), std::string::npos) << unknown.output;
}

TEST(VnectRunHands, PoseLinesCarryTheHandsOnlyWithTheFlag) {
  const fs::path dir = TempDir("run");
  const std::string& input = kSharedVideo;
  const CommandResult r = RunTenFramesWithHands("", dir / "hands.jsonl");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("  hands "), std::string::npos) << "no hand stage in the summary\n"
                                                          << r.output;
  const HandCounts counts = CountHands(dir / "hands.jsonl");
  EXPECT_EQ(counts.lines_with_hands, 10);
  EXPECT_GT(counts.found, 10);  // Both hands are in view on most of these frames.
  const CommandResult plain = RunCommand(kVnect + " run --input " + input +
                                         " --max-frames 3 --json " +
                                         (dir / "plain.jsonl").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_EQ(plain.output.find("  hands "), std::string::npos) << plain.output;
  std::ifstream plain_lines(dir / "plain.jsonl");
  std::string line;
  while (std::getline(plain_lines, line)) {
    EXPECT_FALSE(nlohmann::json::parse(line).contains("hands"));
  }
}

// With --hands the fingers are fitted and every animation output has them: the BVH's hierarchy
// is the body with both hands (61 joints, as the pose lines' rotations), and so is the glTF's.
TEST(VnectRunHands, FittedFingersReachThePoseLinesAndTheAnimationFiles) {
  const fs::path dir = TempDir("animation");
  const std::string& input = kSharedVideo;
  const CommandResult r = RunCommand(kVnect + " run --input " + input +
                                     " --max-frames 10 --hands --json " +
                                     (dir / "p.jsonl").string() + " --bvh " +
                                     (dir / "m.bvh").string() + " --gltf " +
                                     (dir / "m.glb").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream lines(dir / "p.jsonl");
  std::string line;
  int fitted = 0;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.at("state") == "untracked") continue;
    ASSERT_TRUE(j.contains("hand_joints_3d_global")) << line.substr(0, 200);
    EXPECT_EQ(j["hand_joints_3d_global"].size(), 40u);
    ++fitted;
  }
  EXPECT_EQ(fitted, 10);
  std::ifstream bvh(dir / "m.bvh");
  const std::string text((std::istreambuf_iterator<char>(bvh)), std::istreambuf_iterator<char>());
  int joints = 0;
  for (size_t at = text.find("JOINT "); at != std::string::npos; at = text.find("JOINT ", at + 1)) {
    ++joints;
  }
  EXPECT_EQ(joints + 1, 61);  // ROOT pelvis and 60 joints.
  EXPECT_NE(text.find("JOINT r_index_tip"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "m.glb"));
}

}  // namespace
}  // namespace vnect::hands
