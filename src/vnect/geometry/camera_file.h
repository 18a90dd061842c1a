#pragma once

#include <string>

#include <opencv2/core/persistence.hpp>

#include "vnect/core/status.h"

namespace vnect {

// Opens an OpenCV calibration file (YAML or XML) for reading, for the readers of its parts (the
// camera, geometry/camera.h; its floor, geometry/camera_floor.h). Fails (not found, or data loss
// naming the parser's complaint) instead of letting cv::FileStorage throw.
Status OpenCameraFile(const std::string& path, cv::FileStorage* fs);

}  // namespace vnect
