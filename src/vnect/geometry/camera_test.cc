#include "vnect/geometry/camera.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace vnect {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (std::to_string(::getpid()) + "_" + name)).string();
}

TEST(PinholeCamera, VerticalFovGivesFocalLengthAndCentre) {
  auto camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720);
  ASSERT_TRUE(camera.ok()) << camera.status().ToString();
  // f = (H / 2) / tan(27 deg).
  EXPECT_NEAR(camera->fy(), 360.0 / std::tan(27.0 * M_PI / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(camera->fx(), camera->fy());
  EXPECT_DOUBLE_EQ(camera->cx(), 640.0);
  EXPECT_DOUBLE_EQ(camera->cy(), 360.0);
  EXPECT_NEAR(camera->VerticalFovDeg(), 54.0, 1e-9);
}

TEST(PinholeCamera, RejectsBadFovAndSize) {
  EXPECT_FALSE(PinholeCamera::FromVerticalFov(0.0, 640, 480).ok());
  EXPECT_FALSE(PinholeCamera::FromVerticalFov(180.0, 640, 480).ok());
  EXPECT_FALSE(PinholeCamera::FromVerticalFov(54.0, 0, 480).ok());
}

TEST(PinholeCamera, ProjectsTheTopOfTheFieldOfViewToTheImageEdge) {
  auto camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  // A point at 27 degrees above the optical axis lands on the top edge (y = 0).
  const double z = 3000.0;
  const Eigen::Vector2d px =
      camera.Project<double>(Eigen::Vector3d(0.0, -z * std::tan(27.0 * M_PI / 180.0), z));
  EXPECT_NEAR(px.x(), 640.0, 1e-9);
  EXPECT_NEAR(px.y(), 0.0, 1e-9);
}

TEST(PinholeCamera, UnprojectInvertsProject) {
  PinholeCamera camera(1000.0, 1010.0, 640.5, 360.5, 1280, 720);
  const Eigen::Vector3d p(-312.0, 455.0, 2870.0);
  const Eigen::Vector2d px = camera.Project<double>(p);
  EXPECT_LT((camera.Unproject(px, p.z()) - p).norm(), 1e-9);
}

TEST(PinholeCamera, ProjectJacobianMatchesFiniteDifferences) {
  PinholeCamera camera(1000.0, 1010.0, 640.5, 360.5, 1280, 720);
  const Eigen::Vector3d p(-312.0, 455.0, 2870.0);
  const Eigen::Matrix<double, 2, 3> j = camera.ProjectJacobian(p);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    h[k] = 1e-3;
    const Eigen::Vector2d numeric =
        (camera.Project<double>(p + h) - camera.Project<double>(p - h)) / 2e-3;
    EXPECT_LT((j.col(k) - numeric).norm(), 1e-6) << "column " << k;
  }
}

TEST(PinholeCamera, ReadsOpenCvCalibrationAndShiftsPrincipalPoint) {
  const std::string path = TempPath("calib.yml");
  {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "image_width" << 1920 << "image_height" << 1080;
    fs << "camera_matrix" << cv::Mat(cv::Matx33d(1400, 0, 959.5, 0, 1390, 539.5, 0, 0, 1));
    fs << "distortion_coefficients" << cv::Mat(cv::Matx<double, 1, 5>(-0.2, 0.05, 0.001, -0.002, 0));
  }
  auto camera = PinholeCamera::FromOpenCvYaml(path);
  ASSERT_TRUE(camera.ok()) << camera.status().ToString();
  EXPECT_DOUBLE_EQ(camera->fx(), 1400.0);
  EXPECT_DOUBLE_EQ(camera->fy(), 1390.0);
  EXPECT_DOUBLE_EQ(camera->cx(), 960.0);  // OpenCV's 959.5 + half a pixel.
  EXPECT_DOUBLE_EQ(camera->cy(), 540.0);
  EXPECT_EQ(camera->width(), 1920);
  EXPECT_EQ(camera->height(), 1080);
  EXPECT_TRUE(camera->has_distortion());
  EXPECT_DOUBLE_EQ(camera->distortion()[0], -0.2);
  std::filesystem::remove(path);
}

TEST(PinholeCamera, UndistortInvertsDistortedProjection) {
  PinholeCamera camera(1400, 1390, 960, 540, 1920, 1080);
  ASSERT_TRUE(camera.SetDistortion({-0.2, 0.05, 0.001, -0.002, 0.0}).ok());
  const Eigen::Vector3d p(600.0, -400.0, 2500.0);
  const Eigen::Vector2d distorted = camera.ProjectDistorted(p);
  // Barrel distortion pulls the point towards the centre.
  EXPECT_GT((distorted - camera.Project<double>(p)).norm(), 5.0);
  EXPECT_LT((camera.UndistortPixel(distorted) - camera.Project<double>(p)).norm(), 1e-3);
}

TEST(PinholeCamera, ErrorsNameTheFileAndField) {
  const std::string path = TempPath("bad_calib.yml");
  {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "image_width" << 640 << "image_height" << 480;
    fs << "camera_matrix" << cv::Mat(cv::Matx22d(1, 0, 0, 1));
  }
  auto camera = PinholeCamera::FromOpenCvYaml(path);
  ASSERT_FALSE(camera.ok());
  EXPECT_NE(camera.status().message().find(path), std::string::npos);
  EXPECT_NE(camera.status().message().find("camera_matrix"), std::string::npos);

  {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "camera_matrix" << cv::Mat(cv::Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1));
  }
  camera = PinholeCamera::FromOpenCvYaml(path);
  ASSERT_FALSE(camera.ok());
  EXPECT_NE(camera.status().message().find("image_width"), std::string::npos);

  std::ofstream(path) << "%YAML:1.0\ncamera_matrix: [unterminated\n";
  camera = PinholeCamera::FromOpenCvYaml(path);
  ASSERT_FALSE(camera.ok());
  EXPECT_NE(camera.status().message().find(path), std::string::npos);
  std::filesystem::remove(path);

  camera = PinholeCamera::FromOpenCvYaml(path);
  ASSERT_FALSE(camera.ok());
  EXPECT_EQ(camera.status().code(), StatusCode::kNotFound);
}

// Found by camera_yaml_fuzzer: a matrix header declaring 3 x 10^9 elements made OpenCV allocate
// them (24 GB) before it compared them with the data. The size is now checked first.
TEST(PinholeCamera, RejectsAHugeMatrixHeaderBeforeAllocatingIt) {
  const std::string path = TempPath("huge_matrix.yml");
  std::ofstream(path) << "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
                         "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 1000000000\n"
                         "   dt: d\n   data: [ 1. ]\n";
  auto camera = PinholeCamera::FromOpenCvYaml(path);
  ASSERT_FALSE(camera.ok());
  EXPECT_NE(camera.status().message().find("must be 3x3, got 3x1000000000"), std::string::npos)
      << camera.status().message();

  std::ofstream(path) << "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
                         "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                         "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n"
                         "dist_coeffs: !!opencv-matrix\n   rows: 100000\n   cols: 100000\n"
                         "   dt: d\n   data: [ 0. ]\n";
  camera = PinholeCamera::FromOpenCvYaml(path);
  ASSERT_FALSE(camera.ok());
  EXPECT_NE(camera.status().message().find("4, 5 or 8 coefficients, got 100000x100000"),
            std::string::npos)
      << camera.status().message();

  // Nodes of the wrong kind (a list where a map is read, a scalar for the matrix) are errors too.
  std::ofstream(path) << "%YAML:1.0\ncamera_matrix: [ 1, 2, 3 ]\n";
  camera = PinholeCamera::FromOpenCvYaml(path);
  ASSERT_FALSE(camera.ok());
  EXPECT_NE(camera.status().message().find("not an OpenCV matrix"), std::string::npos);
  std::filesystem::remove(path);
}

// Found by camera_yaml_fuzzer: OpenCV's YAML parser throws std::length_error (not a
// cv::Exception) on this file, which ended the program.
TEST(PinholeCamera, AFileThatOpenCvsParserThrowsOnIsAnError) {
  const std::string path = TempPath("length_error.yml");
  std::ofstream(path) << "%YAML:1.0\nimage_size: [ 640, 480 ]\ncamera_matrix: !!opencv-matrix\n"
                         "   rows: 0\n   cols: 3\n   dt: f\n"
                         "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n"
                         "dist_coeffs: !!opencv-matrix\n   rows: 8\n   cols: 1\n   : \n"
                         "ddt   data: [ 0.1, -0.2, 0., 0., 0.05, 0. 0., ., 0. ]\n";
  const auto camera = PinholeCamera::FromOpenCvYaml(path);
  ASSERT_FALSE(camera.ok());
  EXPECT_EQ(camera.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(camera.status().message().find("is malformed"), std::string::npos)
      << camera.status().message();
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace vnect
