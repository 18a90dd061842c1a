#include "vnect/geometry/camera.h"

#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <numbers>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "vnect/geometry/camera_file.h"

namespace vnect {

PinholeCamera::PinholeCamera(double fx, double fy, double cx, double cy, int width, int height)
    : fx_(fx), fy_(fy), cx_(cx), cy_(cy), width_(width), height_(height) {
  CHECK(std::isfinite(fx) && fx > 0 && std::isfinite(fy) && fy > 0) << "focal " << fx << ", " << fy;
  CHECK(std::isfinite(cx) && std::isfinite(cy)) << "principal point " << cx << ", " << cy;
  CHECK(width > 0 && height > 0) << "image size " << width << "x" << height;
}

StatusOr<PinholeCamera> PinholeCamera::FromVerticalFov(double vertical_fov_deg, int width,
                                                       int height) {
  if (!(vertical_fov_deg > 0.0 && vertical_fov_deg < 180.0)) {
    return InvalidArgumentError("vertical field of view must be in (0, 180) degrees, got " +
                                std::to_string(vertical_fov_deg));
  }
  if (width <= 0 || height <= 0) {
    return InvalidArgumentError("image size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  const double half_fov_rad = 0.5 * vertical_fov_deg * std::numbers::pi / 180.0;
  const double f = 0.5 * height / std::tan(half_fov_rad);
  return PinholeCamera(f, f, 0.5 * width, 0.5 * height, width, height);
}

namespace {

// Reads an int field, or fails naming the file and field.
Status ReadPositiveInt(const cv::FileNode& node, const std::string& path, const std::string& field,
                       int* value) {
  if (!node.isInt() && !node.isReal()) {
    return InvalidArgumentError(path + ": field '" + field + "' must be a number");
  }
  const double v = static_cast<double>(node);
  if (!(v >= 1 && v == std::floor(v) && v < 1e6)) {
    return InvalidArgumentError(path + ": field '" + field + "' must be a positive integer");
  }
  *value = static_cast<int>(v);
  return OkStatus();
}

// The rows and cols that an `!!opencv-matrix` node declares, read before cv::FileStorage makes
// the matrix: OpenCV allocates rows x cols elements first and compares them with the data after,
// so a few bytes of header could otherwise ask for gigabytes (found by camera_yaml_fuzzer).
Status ReadMatrixSize(const cv::FileNode& node, const std::string& path, const std::string& field,
                      int* rows, int* cols) {
  const Status not_a_matrix = InvalidArgumentError(
      path + ": field '" + field + "' is not an OpenCV matrix (rows, cols, dt, data)");
  if (!node.isMap()) return not_a_matrix;
  const cv::FileNode r = node["rows"], c = node["cols"];
  if (!r.isInt() || !c.isInt() || static_cast<int>(r) < 1 || static_cast<int>(c) < 1) {
    return not_a_matrix;
  }
  *rows = static_cast<int>(r);
  *cols = static_cast<int>(c);
  return OkStatus();
}

StatusOr<PinholeCamera> ReadCalibration(const cv::FileStorage& fs, const std::string& path) {
  cv::Mat k;
  cv::FileNode k_node = fs["camera_matrix"];
  if (k_node.empty()) return InvalidArgumentError(path + ": field 'camera_matrix' is missing");
  int k_rows = 0, k_cols = 0;
  VNECT_RETURN_IF_ERROR(ReadMatrixSize(k_node, path, "camera_matrix", &k_rows, &k_cols));
  if (k_rows != 3 || k_cols != 3) {
    return InvalidArgumentError(path + ": field 'camera_matrix' must be 3x3, got " +
                                std::to_string(k_rows) + "x" + std::to_string(k_cols));
  }
  try {
    k_node >> k;
  } catch (const cv::Exception& e) {
    return InvalidArgumentError(path + ": field 'camera_matrix' is not an OpenCV matrix");
  }
  if (k.channels() != 1) {
    return InvalidArgumentError(path + ": field 'camera_matrix' must have one channel (dt: d)");
  }
  k.convertTo(k, CV_64F);
  const double fx = k.at<double>(0, 0), fy = k.at<double>(1, 1);
  const double cx = k.at<double>(0, 2), cy = k.at<double>(1, 2);
  for (double v : {fx, fy, cx, cy}) {
    if (!std::isfinite(v)) return InvalidArgumentError(path + ": field 'camera_matrix' is not finite");
  }
  if (!(fx > 0 && fy > 0)) {
    return InvalidArgumentError(path + ": field 'camera_matrix' has non-positive focal length");
  }

  int width = 0, height = 0;
  if (!fs["image_size"].empty()) {
    cv::FileNode size = fs["image_size"];
    if (!size.isSeq() || size.size() != 2) {
      return InvalidArgumentError(path + ": field 'image_size' must be [width, height]");
    }
    VNECT_RETURN_IF_ERROR(ReadPositiveInt(size[0], path, "image_size[0]", &width));
    VNECT_RETURN_IF_ERROR(ReadPositiveInt(size[1], path, "image_size[1]", &height));
  } else {
    if (fs["image_width"].empty() || fs["image_height"].empty()) {
      return InvalidArgumentError(path +
                                  ": fields 'image_width' and 'image_height' (or 'image_size') "
                                  "are missing");
    }
    VNECT_RETURN_IF_ERROR(ReadPositiveInt(fs["image_width"], path, "image_width", &width));
    VNECT_RETURN_IF_ERROR(ReadPositiveInt(fs["image_height"], path, "image_height", &height));
  }

  // OpenCV: pixel centres at integer coordinates; the project: at +0.5 (core/observation.h).
  PinholeCamera camera(fx, fy, cx + 0.5, cy + 0.5, width, height);

  for (const char* field : {"distortion_coefficients", "dist_coeffs"}) {
    cv::FileNode d_node = fs[field];
    if (d_node.empty()) continue;
    int d_rows = 0, d_cols = 0;
    VNECT_RETURN_IF_ERROR(ReadMatrixSize(d_node, path, field, &d_rows, &d_cols));
    if (int64_t{d_rows} * d_cols > 8) {
      return InvalidArgumentError(path + ": field '" + field + "': distortion needs 4, 5 or 8 "
                                  "coefficients, got " + std::to_string(d_rows) + "x" +
                                  std::to_string(d_cols));
    }
    cv::Mat d;
    try {
      d_node >> d;
    } catch (const cv::Exception& e) {
      return InvalidArgumentError(path + ": field '" + field + "' is not an OpenCV matrix");
    }
    if (d.channels() != 1) {
      return InvalidArgumentError(path + ": field '" + field + "' must have one channel (dt: d)");
    }
    d.convertTo(d, CV_64F);
    std::vector<double> coefficients(d.begin<double>(), d.end<double>());
    Status status = camera.SetDistortion(coefficients);
    if (!status.ok()) return status.WithContext(path + ": field '" + field + "'");
    break;
  }
  return camera;
}

}  // namespace

// cv::FileStorage throws cv::Exception on malformed files, and its nodes on access of the wrong
// kind (a key looked up in a list); its YAML parser also lets std::length_error out of some
// (found by camera_yaml_fuzzer). These two functions are the one place we translate exceptions
// from a third-party API into a Status.
Status OpenCameraFile(const std::string& path, cv::FileStorage* fs) {
  if (!std::filesystem::is_regular_file(path)) {
    return NotFoundError("camera file '" + path + "' does not exist or is not a file");
  }
  try {
    if (!fs->open(path, cv::FileStorage::READ)) {
      return DataLossError("camera file '" + path + "' could not be parsed by cv::FileStorage");
    }
  } catch (const std::exception& e) {  // cv::Exception is one.
    return DataLossError("camera file '" + path + "' is malformed: " + e.what());
  }
  return OkStatus();
}

StatusOr<PinholeCamera> PinholeCamera::FromOpenCvYaml(const std::string& path) {
  cv::FileStorage fs;
  VNECT_RETURN_IF_ERROR(OpenCameraFile(path, &fs));
  try {
    return ReadCalibration(fs, path);
  } catch (const std::exception& e) {
    return DataLossError("camera file '" + path + "' is malformed: " + e.what());
  }
}

double PinholeCamera::VerticalFovDeg() const {
  return 2.0 * std::atan(0.5 * height_ / fy_) * 180.0 / std::numbers::pi;
}

bool PinholeCamera::has_distortion() const {
  for (double d : distortion_) {
    if (d != 0.0) return true;
  }
  return false;
}

Status PinholeCamera::SetDistortion(const std::vector<double>& coefficients) {
  if (coefficients.size() != 4 && coefficients.size() != 5 && coefficients.size() != 8) {
    return InvalidArgumentError("distortion needs 4, 5 or 8 coefficients, got " +
                                std::to_string(coefficients.size()));
  }
  for (double c : coefficients) {
    if (!std::isfinite(c)) return InvalidArgumentError("distortion coefficient is not finite");
  }
  distortion_.fill(0.0);
  std::copy(coefficients.begin(), coefficients.end(), distortion_.begin());
  return OkStatus();
}

Eigen::Matrix<double, 2, 3> PinholeCamera::ProjectJacobian(const Eigen::Vector3d& p) const {
  const double inv_z = 1.0 / p.z();
  Eigen::Matrix<double, 2, 3> j;
  j << fx_ * inv_z, 0.0, -fx_ * p.x() * inv_z * inv_z,  //
      0.0, fy_ * inv_z, -fy_ * p.y() * inv_z * inv_z;
  return j;
}

namespace {

cv::Matx33d CameraMatrixOpenCv(double fx, double fy, double cx, double cy) {
  // Back to OpenCV's integer pixel centres.
  return {fx, 0.0, cx - 0.5, 0.0, fy, cy - 0.5, 0.0, 0.0, 1.0};
}

}  // namespace

Eigen::Vector2d PinholeCamera::ProjectDistorted(const Eigen::Vector3d& p) const {
  if (!has_distortion()) return Project<double>(p);
  std::vector<cv::Point3d> object = {{p.x(), p.y(), p.z()}};
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                    CameraMatrixOpenCv(fx_, fy_, cx_, cy_), cv::Mat(distortion_, false), image);
  return {image[0].x + 0.5, image[0].y + 0.5};
}

Eigen::Vector2d PinholeCamera::UndistortPixel(const Eigen::Vector2d& px) const {
  if (!has_distortion()) return px;
  const cv::Matx33d k = CameraMatrixOpenCv(fx_, fy_, cx_, cy_);
  std::vector<cv::Point2d> in = {{px.x() - 0.5, px.y() - 0.5}}, out;
  // P = K maps the normalised result back to pixels; iterate enough for strong distortion.
  cv::undistortPoints(in, out, k, cv::Mat(distortion_, false), cv::noArray(), k,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-9));
  return {out[0].x + 0.5, out[0].y + 0.5};
}

Eigen::Vector3d PinholeCamera::Unproject(const Eigen::Vector2d& px, double depth_mm) const {
  return {(px.x() - cx_) / fx_ * depth_mm, (px.y() - cy_) / fy_ * depth_mm, depth_mm};
}

}  // namespace vnect
