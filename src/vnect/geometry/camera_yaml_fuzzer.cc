// libFuzzer target for the camera calibration reader (`--camera cam.yml`; OpenCV's YAML/XML as
// cv::FileStorage reads it): any file must give a camera or an error Status, never crash, hang or
// leak (built with ASan and UBSan). A camera it accepts must project and undistort its centre.
// Build and run: docs/fuzzing.md; seeds in fuzz_seeds/camera_yaml/.
#include <cstddef>
#include <cstdint>

#include "vnect/core/testing/fuzz_input_file.h"
#include "vnect/geometry/camera.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // cv::FileStorage picks the parser from the file name's extension.
  const std::string path = vnect::testing::WriteFuzzInput(data, size, "camera.yml");
  const vnect::StatusOr<vnect::PinholeCamera> camera = vnect::PinholeCamera::FromOpenCvYaml(path);
  if (!camera.ok()) {
    CHECK(!camera.status().message().empty());
    return 0;
  }
  CHECK(camera->width() > 0 && camera->height() > 0);
  const Eigen::Vector2d centre(camera->cx(), camera->cy());
  CHECK(camera->Project<double>(camera->Unproject(centre, 1000.0)).allFinite());
  camera->UndistortPixel(centre);
  return 0;
}
