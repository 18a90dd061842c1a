#include "vnect/geometry/camera_floor.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "vnect/geometry/camera.h"
#include "vnect/geometry/floor_frame.h"

namespace vnect {
namespace {

constexpr char kCamera[] =
    "%YAML:1.0\n"
    "image_width: 640\n"
    "image_height: 480\n"
    "camera_matrix: !!opencv-matrix\n"
    "  rows: 3\n  cols: 3\n  dt: d\n  data: [500, 0, 319.5, 0, 500, 239.5, 0, 0, 1]\n";

// A calibration file with `floor_yaml` appended, in the temporary folder.
std::string CameraFile(const std::string& name, const std::string& floor_yaml) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            (std::to_string(::getpid()) + "_" + name + ".yaml")).string();
  std::ofstream(path) << kCamera << floor_yaml;
  return path;
}

TEST(ReadCameraFileFloor, NoFloorNodeIsNoFloorAndTheCameraStillReads) {
  const std::string path = CameraFile("no_floor", "");
  const auto floor = ReadCameraFileFloor(path);
  ASSERT_TRUE(floor.ok()) << floor.status().ToString();
  EXPECT_FALSE(floor->has_value());
  EXPECT_TRUE(PinholeCamera::FromOpenCvYaml(path).ok());
  std::filesystem::remove(path);
}

TEST(ReadCameraFileFloor, ReadsAPlaneTurnedUpAndNormalised) {
  // A downward normal of length 2: the same plane as (0, -1, 0)·p + 1500 = 0.
  const std::string path =
      CameraFile("plane", "floor:\n  normal: [0, 2, 0]\n  offset_mm: -3000\n");
  const auto floor = ReadCameraFileFloor(path);
  ASSERT_TRUE(floor.ok()) << floor.status().ToString();
  ASSERT_TRUE(floor->has_value());
  EXPECT_TRUE((*floor)->normal.isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ((*floor)->offset_mm, 1500.0);
  // A camera file with a floor is still a camera file.
  EXPECT_TRUE(PinholeCamera::FromOpenCvYaml(path).ok());
  std::filesystem::remove(path);
}

TEST(ReadCameraFileFloor, HeightAndPitchGiveTheSamePlaneAsTheFlags) {
  const std::string path =
      CameraFile("pose", "floor:\n  camera_height_mm: 1400\n  camera_pitch_deg: 12.5\n");
  const auto given = GivenToePlane(path, std::nullopt, std::nullopt);
  ASSERT_TRUE(given.ok()) << given.status().ToString();
  ASSERT_TRUE(given->has_value());
  const GroundPlane from_flags = *ToePlaneFromCameraPose(1400.0, 12.5);
  EXPECT_TRUE((*given)->normal.isApprox(from_flags.normal, 1e-12));
  EXPECT_NEAR((*given)->offset_mm, from_flags.offset_mm, 1e-9);
  // The flags and the file both giving a floor is ambiguous.
  EXPECT_FALSE(GivenToePlane(path, 1400.0, 12.5).ok());
  std::filesystem::remove(path);
}

TEST(ReadCameraFileFloor, AFloorThatIsNotAPlaneIsAnErrorNamingTheFileAndField) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"zero_normal", "floor:\n  normal: [0, 0, 0]\n  offset_mm: 1500\n"},
      {"nan_normal", "floor:\n  normal: [0, .nan, 0]\n  offset_mm: 1500\n"},
      {"inf_normal", "floor:\n  normal: [0, -.inf, 0]\n  offset_mm: 1500\n"},
      {"nan_offset", "floor:\n  normal: [0, -1, 0]\n  offset_mm: .nan\n"},
      {"short_normal", "floor:\n  normal: [0, -1]\n  offset_mm: 1500\n"},
      {"text_normal", "floor:\n  normal: [0, up, 0]\n  offset_mm: 1500\n"},
      {"no_offset", "floor:\n  normal: [0, -1, 0]\n"},
      {"below", "floor:\n  normal: [0, -1, 0]\n  offset_mm: -1500\n"},
      {"on_side", "floor:\n  normal: [1, 0, 0]\n  offset_mm: 1500\n"},
      {"both_forms", "floor:\n  normal: [0, -1, 0]\n  offset_mm: 1500\n  camera_height_mm: 1500\n"
                     "  camera_pitch_deg: 0\n"},
      {"no_pitch", "floor:\n  camera_height_mm: 1500\n"},
      {"bad_pitch", "floor:\n  camera_height_mm: 1500\n  camera_pitch_deg: 95\n"},
      {"scalar", "floor: 1500\n"},
  };
  for (const auto& [name, yaml] : bad) {
    const std::string path = CameraFile(name, yaml);
    const auto floor = ReadCameraFileFloor(path);
    EXPECT_FALSE(floor.ok()) << name;
    if (!floor.ok()) {
      const std::string& message = floor.status().message();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find("floor"), std::string::npos) << message;
    }
    EXPECT_FALSE(GivenToePlane(path, std::nullopt, std::nullopt).ok()) << name;
    std::filesystem::remove(path);
  }
}

TEST(GivenToePlane, FlagsAloneOrNothing) {
  const auto none = GivenToePlane("", std::nullopt, std::nullopt);
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
  EXPECT_TRUE(GivenToePlane("", 1500.0, 10.0)->has_value());
  EXPECT_FALSE(GivenToePlane("", 1500.0, std::nullopt).ok());
  EXPECT_FALSE(GivenToePlane("", -1.0, 10.0).ok());
  EXPECT_FALSE(GivenToePlane("/nonexistent/camera.yaml", std::nullopt, std::nullopt).ok());
}

}  // namespace
}  // namespace vnect
