#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vnect/regressor/location_map/location_map_network.h"
#include "vnect/regressor/location_map/model_description.h"
#include "vnect/regressor/pose_regressor.h"
#include "vnect/tracking/box_tracker.h"

namespace vnect::location_map {

struct LocationMapRegressorOptions {
  // Scales at which each tracked crop is evaluated; the maps are averaged in the crop's own
  // coordinates (paper §4.1 and Table 4: 1.0 and 0.7). Each in (0, 4]; non-empty. {1.0} is half
  // the cost.
  std::vector<double> scales = {1.0, 0.7};
  // Scales of the full-image search on the first frames and after a loss (§4.1). At scale 1 the
  // whole frame is resized to the network's input height (keeping its aspect); larger scales find
  // smaller people (the network was trained on persons 250–340 px tall, §4.1). Same range.
  std::vector<double> search_scales = {1.0, 1.5, 2.0};
  // The box tracker (§4.1); its min_confidence and min_keypoints also decide `detected`.
  tracking::BoxTrackerOptions tracker;

  Status Validate() const;
};

// What one evaluation of a region gave, before tracking (for tests and tools).
struct RegionEstimate {
  Keypoints2D keypoints_2d{};   // Frame pixels; confidence = heatmap maximum clamped to [0, 1].
  Joints3D joints_3d_mm{};      // Root-relative, mm, the network's axes.
};

// The paper's CNN stage (§4.1) for any network of the location-map formulation: the box tracker
// picks the crop (the whole frame while searching), the crop is resized into the network input at
// each scale, the maps of all scales are averaged in the crop's coordinates, and per joint the
// heatmap maximum (sub-cell refined) gives the 2D keypoint while X, Y, Z read there (bilinear),
// times the unit, minus the root's, give the root-relative 3D in mm.
class LocationMapRegressor : public PoseRegressor {
 public:
  static StatusOr<std::unique_ptr<LocationMapRegressor>> Create(
      const ModelDescription& description, std::unique_ptr<LocationMapNetwork> network,
      const LocationMapRegressorOptions& options);

  // None or one person (track id 0): the paper's network is single-person.
  StatusOr<std::vector<PersonEstimate>> Process(const cv::Mat& bgr_image,
                                                int64_t timestamp_us) override;
  void Reset() override { tracker_.Reset(); }
  std::string name() const override;

  // Evaluates `region` of the frame (image pixels, any aspect; the network input's aspect is
  // kept by growing it) at `scales`, averaged. Scales up to 1 shrink the region into the network
  // input (padding it); larger ones grow the input. No tracking state is used or changed.
  StatusOr<RegionEstimate> EstimateRegion(const cv::Mat& bgr_image, const BoundingBox& region,
                                          const std::vector<double>& scales);

  const tracking::BoxTracker& tracker() const { return tracker_; }

 private:
  LocationMapRegressor(const ModelDescription& description,
                       std::unique_ptr<LocationMapNetwork> network,
                       const LocationMapRegressorOptions& options);

  // EstimateRegion with an input canvas of `base` pixels at scale 1.
  StatusOr<RegionEstimate> Estimate(const cv::Mat& bgr_image, const BoundingBox& region,
                                    const std::vector<double>& scales, cv::Size base);

  ModelDescription description_;
  std::unique_ptr<LocationMapNetwork> network_;
  LocationMapRegressorOptions options_;
  tracking::BoxTracker tracker_;
  // Buffers reused across frames.
  cv::Mat canvas_u8_, canvas_f32_, resampled_;
  LocationMaps maps_, average_;
};

// The entry point for `vnect run --model vnect:DESC.json` and `vnect detect`: loads the
// description, its network (Caffe, ONNX or TFLite) and returns the regressor. Errors name the file
// and field (see LoadModelDescription, LoadLocationMapNetwork).
StatusOr<std::unique_ptr<PoseRegressor>> CreateLocationMapRegressor(
    const std::string& description_path,
    const LocationMapRegressorOptions& options = LocationMapRegressorOptions());

}  // namespace vnect::location_map
