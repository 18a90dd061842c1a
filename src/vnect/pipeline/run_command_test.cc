// Runs the built `vnect` binary as a user would: bad inputs fail before any work with a message
// naming the problem; a good run writes every output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "vnect/core/testing/command_runner.h"
#include "vnect/core/testing/temp_dir.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

const std::string kVnect = std::string(VNECT_BINARY_DIR) + "/apps/vnect/vnect";
const std::string kVideo = std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4";

using testing::CommandResult;

CommandResult RunVnect(const std::string& args) {
  return testing::RunCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + kVnect + " run " + args);
}

fs::path TempDir(const std::string& name) { return testing::FreshTempDir("run_command_test", name); }

// A bad run: non-zero exit, the expected words in the message, and no frame processed.
void ExpectFailsBeforeWork(const CommandResult& result, const std::string& words) {
  EXPECT_NE(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find(words), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("frames/s"), std::string::npos) << "no work done:\n" << result.output;
}

TEST(VnectRun, MissingInputFile) {
  ExpectFailsBeforeWork(RunVnect("--input /no/such/clip.mp4"), "does not exist");
}

TEST(VnectRun, FileThatIsNotAVideo) {
  fs::path dir = TempDir("notvideo");
  std::ofstream(dir / "clip.mp4") << "hello\n";
  ExpectFailsBeforeWork(RunVnect("--input " + (dir / "clip.mp4").string()), "not a video");
}

TEST(VnectRun, CameraThatIsNotThere) {
  ExpectFailsBeforeWork(RunVnect("--input 97"), "camera 97 not found");
}

TEST(VnectRun, VideoWithNoFrames) {
  fs::path dir = TempDir("empty");
  std::string path = (dir / "empty.avi").string();
  { cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, cv::Size(64, 48)); }
  CommandResult result = RunVnect("--input " + path);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_TRUE(result.output.find("no frames") != std::string::npos ||
              result.output.find("not a video") != std::string::npos)
      << result.output;
}

TEST(VnectRun, UnwritableOutputs) {
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --json /no/such/dir/poses.jsonl"),
                        "/no/such/dir");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --bvh /no/such/dir/out.bvh"),
                        "/no/such/dir");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --overlay /no/such/dir/out.mp4"),
                        "/no/such/dir");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --gltf /no/such/dir/out.glb"),
                        "--gltf: cannot create output file '/no/such/dir");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --vrma /no/such/dir/out.vrma"),
                        "--vrma: cannot create output file '/no/such/dir");
  fs::path dir = TempDir("unwritable");
  // A folder where a file should go.
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --json " + dir.string()), "is a folder");
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VnectRun, DisplayWithoutAGraphicalSession) {
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --display"), "DISPLAY");
}

TEST(VnectRun, BadOptions) {
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --model medium"), "lite, full or heavy");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --max-frames 0"), "--max-frames");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --person-height-mm -5"), "height");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --camera /no/such/cam.yml"),
                        "/no/such/cam.yml");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --model vnect:/no/such/desc.json"),
                        "/no/such/desc.json");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --smoothing heavy"), "'responsive'");
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --max-people 0"), "--max-people");
  // The height is measured on a known floor only (an estimated one has the fit's own scale).
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --height-from-floor"),
                        "--height-from-floor needs a known floor");
  // The paper's network follows one person: asking it for more fails before any work.
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --model vnect:/no/such/desc.json " +
                                 "--max-people 2"),
                        "follows one person");
}

// A camera file whose floor is not a plane: an error naming it before the video is read or any
// output created (geometry/camera_floor.h).
TEST(VnectRun, CameraFileWithAFloorThatIsNotAPlane) {
  fs::path dir = TempDir("bad_floor");
  const std::string camera = (dir / "camera.yaml").string();
  std::ofstream(camera) << "%YAML:1.0\nimage_width: 1280\nimage_height: 720\n"
                           "camera_matrix: !!opencv-matrix\n  rows: 3\n  cols: 3\n  dt: d\n"
                           "  data: [700, 0, 639.5, 0, 700, 359.5, 0, 0, 1]\n"
                           "floor:\n  normal: [0, 0, 0]\n  offset_mm: 1500\n";
  const std::string json = (dir / "poses.jsonl").string();
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --camera " + camera + " --json " + json),
                        "field 'floor'");
  EXPECT_FALSE(fs::exists(json));
  ExpectFailsBeforeWork(RunVnect("--input " + kVideo + " --vmc 39539 --vmc-frame sideways"),
                        "--vmc-frame");
}

TEST(VnectRun, WritesEveryOutputForAShortRun) {
  fs::path dir = TempDir("good");
  CommandResult result =
      RunVnect("--input " + kVideo + " --max-frames 12 --json " + (dir / "p.jsonl").string() +
               " --bvh " + (dir / "m.bvh").string() + " --overlay " + (dir / "o.mp4").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("frames 12, tracked 12"), std::string::npos) << result.output;
  std::ifstream json(dir / "p.jsonl");
  int lines = 0;
  for (std::string line; std::getline(json, line);) ++lines;
  EXPECT_EQ(lines, 12);
  std::ifstream bvh(dir / "m.bvh");
  std::string bvh_text((std::istreambuf_iterator<char>(bvh)), std::istreambuf_iterator<char>());
  EXPECT_NE(bvh_text.find("Frames: 12"), std::string::npos);
  cv::VideoCapture overlay((dir / "o.mp4").string());
  ASSERT_TRUE(overlay.isOpened());
  EXPECT_EQ(overlay.get(cv::CAP_PROP_FRAME_WIDTH), 960);
  // Nothing but the three outputs is left (no temporaries).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3);
}

}  // namespace
}  // namespace vnect
