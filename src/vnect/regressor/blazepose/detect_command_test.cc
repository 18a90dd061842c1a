// Runs the built `vnect detect` as a user would: the JSON of issue 3 on a real photo, "detected":
// false (exit 0) on a photo MediaPipe finds nobody in, and clear errors (exit 1) on bad input.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vnect/core/testing/command_runner.h"
#include "vnect/core/testing/temp_dir.h"
#include "vnect/regressor/blazepose/mediapipe_reference.h"

namespace vnect::blazepose {
namespace {

namespace fs = std::filesystem;

const std::string kVnect = std::string(VNECT_BINARY_DIR) + "/apps/vnect/vnect";
const std::string kImages = std::string(VNECT_DATA_DIR) + "/images";

using vnect::testing::CommandResult;

CommandResult RunDetect(const std::string& args) {
  return vnect::testing::RunCommand(kVnect + " detect " + args);
}

fs::path TempDir(const std::string& name) { return vnect::testing::FreshTempDir("detect_test", name); }

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

TEST(VnectDetect, WritesTheIssuesJsonAndADrawing) {
  const fs::path dir = TempDir("standing");
  const CommandResult r = RunDetect("--image " + kImages + "/standing_white_bg.jpg --model lite --json " +
                                    (dir / "out.json").string() + " --draw " +
                                    (dir / "out.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = ReadJson(dir / "out.json");
  EXPECT_EQ(j["image_size"], nlohmann::json({368, 538}));
  EXPECT_TRUE(j["detected"].get<bool>());
  ASSERT_EQ(j["keypoints_2d"].size(), 21u);
  ASSERT_EQ(j["joints_3d"].size(), 21u);
  ASSERT_EQ(j["landmarks"].size(), 33u);
  ASSERT_EQ(j["world_landmarks"].size(), 33u);
  EXPECT_EQ(j["landmarks"][0].size(), 5u);
  EXPECT_EQ(j["keypoints_2d"][0].size(), 3u);
  // Pelvis (joint 14) is the 3D origin.
  for (int a = 0; a < 3; ++a) EXPECT_EQ(j["joints_3d"][14][a].get<double>(), 0.0);
  // The landmarks are MediaPipe's (lite, static mode) to well under a pixel.
  const testing::ReferenceFrame ref = testing::ReadReference(
      testing::ReferenceDir() + "/static/complexity_0/standing_white_bg.json");
  for (int i = 0; i < 33; ++i) {
    EXPECT_NEAR(j["landmarks"][i][0].get<double>(), ref.landmarks[i].x, 0.1) << i;
    EXPECT_NEAR(j["landmarks"][i][1].get<double>(), ref.landmarks[i].y, 0.1) << i;
    EXPECT_NEAR(j["world_landmarks"][i][2].get<double>(), ref.world_landmarks[i].z, 1e-3) << i;
  }
  // Joints are mm with y down: the right ankle is more than 50 cm below the pelvis.
  EXPECT_GT(j["joints_3d"][10][1].get<double>(), 500.0);
  EXPECT_TRUE(fs::file_size(dir / "out.png") > 1000);
}

// `vnect detect --max-people 6` on a shared photo (a path under the images folder): its JSON.
nlohmann::json DetectPeople(const std::string& photo, const std::string& name) {
  const fs::path dir = TempDir(name);
  const CommandResult r = RunDetect("--image " + kImages + "/" + photo + " --max-people 6 --json " +
                                    (dir / "out.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return r.exit_code == 0 ? ReadJson(dir / "out.json") : nlohmann::json::object();
}

// Several people: everyone on the shared photo of five children sitting in a row, each once.
TEST(VnectDetect, FindsEveryChildOfTheRowOnce) {
  const nlohmann::json j = DetectPeople("more/children_sitting.jpg", "children");
  EXPECT_EQ(j["image_size"], nlohmann::json({600, 400}));
  ASSERT_EQ(j["people"].size(), 5u);
  std::vector<double> noses;
  std::set<int> ids;
  for (const nlohmann::json& person : j["people"]) {
    ids.insert(person["id"].get<int>());
    ASSERT_EQ(person["landmarks"].size(), 33u);
    ASSERT_EQ(person["keypoints_2d"].size(), 21u);
    noses.push_back(person["landmarks"][0][0].get<double>());
  }
  EXPECT_EQ(ids.size(), 5u);
  // Five different children: their noses at least 60 px apart across the 600-px row.
  std::sort(noses.begin(), noses.end());
  for (size_t i = 1; i < noses.size(); ++i) EXPECT_GT(noses[i] - noses[i - 1], 60.0) << i;
}

// Two of the five skiers stand behind others. The detector finds four; the landmark pass in the
// fourth one's region lands on the skier in front of him unless that skier is painted out
// (person_mask.h). The fifth, half hidden behind the blue one, the detector does not find.
TEST(VnectDetect, FindsTheSkierBehindAnother) {
  const nlohmann::json j = DetectPeople("more/coco_000000197388.jpg", "skiers");
  ASSERT_EQ(j["people"].size(), 4u);
  // The one behind: his nose (bib 30, top right) at about (586, 82); the nose of the one in front
  // of him is 100 px lower.
  int near_bib_30 = 0;
  for (const nlohmann::json& person : j["people"]) {
    const double x = person["landmarks"][0][0].get<double>();
    const double y = person["landmarks"][0][1].get<double>();
    if (std::hypot(x - 586.0, y - 82.0) < 30.0) ++near_bib_30;
  }
  EXPECT_EQ(near_bib_30, 1);
}

TEST(VnectDetect, NobodyIsNotAnError) {
  const fs::path dir = TempDir("catcher");
  // MediaPipe's detector scores this crop 0.486 < 0.5: nobody.
  const CommandResult r = RunDetect("--image " + kImages + "/crouching_catcher.png --model lite --json " +
                                    (dir / "out.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = ReadJson(dir / "out.json");
  EXPECT_FALSE(j["detected"].get<bool>());
  EXPECT_TRUE(j["landmarks"].empty());
  EXPECT_EQ(j["image_size"], nlohmann::json({224, 224}));
}

TEST(VnectDetect, BadInputsFailWithAMessage) {
  const fs::path dir = TempDir("bad");
  auto expect_error = [](const CommandResult& r, const std::string& words) {
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << r.output;
  };
  expect_error(RunDetect("--image /no/such/photo.jpg"), "does not exist");
  std::ofstream(dir / "empty.jpg").close();
  expect_error(RunDetect("--image " + (dir / "empty.jpg").string()), "empty file");
  std::ofstream(dir / "text.png") << "this is not a picture\n";
  expect_error(RunDetect("--image " + (dir / "text.png").string()), "not an image");
  expect_error(RunDetect("--image " + kImages + "/standing_white_bg.jpg --model-dir " +
                         dir.string()),
               "scripts/fetch_models.sh");
  expect_error(RunDetect("--image " + kImages + "/standing_white_bg.jpg --model lite --draw " +
                         (dir / "out.unknown").string()),
               "cannot write drawing");
  const CommandResult bad_model = RunDetect("--image x.jpg --model medium");
  EXPECT_NE(bad_model.exit_code, 0);
  EXPECT_NE(bad_model.output.find("medium"), std::string::npos) << bad_model.output;
}

}  // namespace
}  // namespace vnect::blazepose
