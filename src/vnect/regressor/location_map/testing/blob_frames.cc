#include "vnect/regressor/location_map/testing/blob_frames.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include <glog/logging.h>
#include <nlohmann/json.hpp>

namespace vnect::location_map::testing {

std::string FixturePath(const std::string& name) {
  return std::string(LOCATION_MAP_FIXTURE_DIR) + "/" + name;
}

std::array<Eigen::Vector3d, kNumJoints> LoadColourCodes() {
  std::ifstream in(FixturePath("colour_codes.json"));
  CHECK(in) << "missing colour_codes.json: build the location_map_fixtures target";
  const nlohmann::json j = nlohmann::json::parse(in);
  std::array<Eigen::Vector3d, kNumJoints> codes;
  for (int i = 0; i < kNumJoints; ++i) {
    for (int c = 0; c < 3; ++c) codes[i][c] = j["codes_bgr"][i][c].get<double>();
  }
  return codes;
}

cv::Mat RenderBlobs(cv::Size size, const std::array<Eigen::Vector2d, kNumJoints>& centres_px,
                    const std::array<double, kNumJoints>& sigma_px,
                    const std::array<Eigen::Vector3d, kNumJoints>& codes) {
  cv::Mat image(size, CV_8UC3, cv::Scalar::all(0));
  cv::Mat nearest(size, CV_32F, cv::Scalar(std::numeric_limits<float>::infinity()));
  for (int j = 0; j < kNumJoints; ++j) {
    const double sigma = sigma_px[j];
    const double reach = sigma * std::sqrt(2 * std::log(20.0));  // Gaussian 0.05.
    const Eigen::Vector2d c = centres_px[j];
    const int x0 = std::max(0, int(std::floor(c.x() - reach)));
    const int x1 = std::min(size.width - 1, int(std::ceil(c.x() + reach)));
    const int y0 = std::max(0, int(std::floor(c.y() - reach)));
    const int y1 = std::min(size.height - 1, int(std::ceil(c.y() + reach)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double dx = x + 0.5 - c.x(), dy = y + 0.5 - c.y();
        const double r2 = dx * dx + dy * dy;
        if (r2 > reach * reach || r2 >= nearest.at<float>(y, x)) continue;
        nearest.at<float>(y, x) = float(r2);
        const double g = std::exp(-r2 / (2 * sigma * sigma));
        cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
        for (int k = 0; k < 3; ++k) p[k] = cv::saturate_cast<uchar>(255.0 * g * codes[j][k]);
      }
    }
  }
  return image;
}

}  // namespace vnect::location_map::testing
