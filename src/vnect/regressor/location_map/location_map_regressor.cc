#include "vnect/regressor/location_map/location_map_regressor.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vnect/regressor/location_map/heatmap_readout.h"

namespace vnect::location_map {
namespace {

Status ValidateScales(const std::vector<double>& scales, const char* field) {
  if (scales.empty()) return InvalidArgumentError(std::string(field) + " is empty");
  for (double s : scales) {
    if (!(s > 0 && s <= 4)) {
      return InvalidArgumentError(std::string(field) + ": scale " + std::to_string(s) +
                                  " is outside (0, 4]");
    }
  }
  return OkStatus();
}

// The affine map from frame pixels to network-input pixels (both continuous, pixel centres at
// +0.5) that puts `region` into a canvas of `canvas` pixels at `scale` × `base`/region, centred.
struct CropTransform {
  double a_x, a_y, b_x, b_y;  // input = a · frame + b.
};

CropTransform MakeTransform(const BoundingBox& region, double scale, cv::Size base,
                            cv::Size canvas) {
  CropTransform t;
  t.a_x = scale * base.width / region.width();
  t.a_y = scale * base.height / region.height();
  t.b_x = 0.5 * canvas.width - t.a_x * 0.5 * (region.x_min + region.x_max);
  t.b_y = 0.5 * canvas.height - t.a_y * 0.5 * (region.y_min + region.y_max);
  return t;
}

// At scales above 1 the canvas grows (rounded up to the stride) so that nothing of the region is
// cut off; at or below 1 it stays `base` and the region shrinks into it, padded (§4.1's scale 0.7).
// A network with a fixed input size always gets `base`.
cv::Size CanvasSize(cv::Size base, double scale, int stride, bool any_size) {
  if (scale <= 1.0 || !any_size) return base;
  auto grow = [&](int n) { return int(std::ceil(n * scale / stride)) * stride; };
  return {grow(base.width), grow(base.height)};
}

}  // namespace

Status LocationMapRegressorOptions::Validate() const {
  VNECT_RETURN_IF_ERROR(ValidateScales(scales, "scales"));
  VNECT_RETURN_IF_ERROR(ValidateScales(search_scales, "search_scales"));
  return tracker.Validate();
}

LocationMapRegressor::LocationMapRegressor(const ModelDescription& description,
                                           std::unique_ptr<LocationMapNetwork> network,
                                           const LocationMapRegressorOptions& options)
    : description_(description),
      network_(std::move(network)),
      options_(options),
      tracker_(options.tracker) {}

StatusOr<std::unique_ptr<LocationMapRegressor>> LocationMapRegressor::Create(
    const ModelDescription& description, std::unique_ptr<LocationMapNetwork> network,
    const LocationMapRegressorOptions& options) {
  VNECT_RETURN_IF_ERROR(description.Validate());
  VNECT_RETURN_IF_ERROR(options.Validate());
  if (network == nullptr) return InvalidArgumentError("location-map regressor: no network");
  return std::unique_ptr<LocationMapRegressor>(
      new LocationMapRegressor(description, std::move(network), options));
}

std::string LocationMapRegressor::name() const {
  return "vnect:" + (description_.name.empty() ? description_.description_path : description_.name);
}

StatusOr<RegionEstimate> LocationMapRegressor::EstimateRegion(const cv::Mat& bgr_image,
                                                              const BoundingBox& region,
                                                              const std::vector<double>& scales) {
  return Estimate(bgr_image, region, scales,
                  cv::Size(description_.input_width, description_.input_height));
}

StatusOr<RegionEstimate> LocationMapRegressor::Estimate(const cv::Mat& bgr_image,
                                                        const BoundingBox& region_in,
                                                        const std::vector<double>& scales,
                                                        cv::Size base) {
  const ModelDescription& d = description_;
  const BoundingBox region = tracking::RegionAround(region_in, double(base.width) / base.height);
  if (!(region.width() > 0) || !std::isfinite(region.x_min) || !std::isfinite(region.y_min)) {
    return InvalidArgumentError("location-map regressor: empty or non-finite region");
  }
  const int J = d.num_joints();
  const double st = d.stride, off = d.map_offset_px;
  // The reference grid: the maps of the region at scale 1 in a `base` canvas.
  const CropTransform ref = MakeTransform(region, 1.0, base, base);
  const cv::Size ref_cells(int(std::lround(double(base.width) / st)),
                           int(std::lround(double(base.height) / st)));
  average_.Allocate(J, ref_cells.height, ref_cells.width);
  for (cv::Mat& p : average_.planes) p.setTo(0);
  for (const double scale : scales) {
    const cv::Size canvas = CanvasSize(base, scale, d.stride, network_->accepts_any_input_size());
    CropTransform t = MakeTransform(region, scale, base, canvas);
    const CropTransform to_canvas = t;
    // Strong downscaling with bilinear sampling aliases; area-average the frame first.
    const cv::Mat* source = &bgr_image;
    cv::Mat reduced;
    const double shrink = std::min(t.a_x, t.a_y);
    if (shrink < 0.5) {
      cv::resize(bgr_image, reduced, cv::Size(), 2 * shrink, 2 * shrink, cv::INTER_AREA);
      t.a_x *= double(bgr_image.cols) / reduced.cols;
      t.a_y *= double(bgr_image.rows) / reduced.rows;
      source = &reduced;
    }
    // warpAffine works in pixel indices (centres at integers): shift by half a pixel each side.
    const cv::Matx23d m(t.a_x, 0, t.b_x + 0.5 * t.a_x - 0.5, 0, t.a_y, t.b_y + 0.5 * t.a_y - 0.5);
    cv::warpAffine(*source, canvas_u8_, m, canvas, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                   cv::Scalar::all(d.pad_pixel));
    if (d.channel_order == ChannelOrder::kRgb) cv::cvtColor(canvas_u8_, canvas_u8_, cv::COLOR_BGR2RGB);
    canvas_u8_.convertTo(canvas_f32_, CV_32FC3, d.pixel_scale, d.pixel_offset);
    VNECT_RETURN_IF_ERROR(network_->Run(canvas_f32_, &maps_));
    if (maps_.num_joints != J) return InternalError("network gave the wrong number of joints");
    // Reference cell u → input pixel (u + 0.5)·stride + offset → frame point → this scale's
    // input pixel → this scale's cell: an axis-aligned affine map, sampled bilinearly.
    auto to_cell = [&](double u, double a_ref, double b_ref, double a, double b) {
      const double frame = ((u + 0.5) * st + off - b_ref) / a_ref;
      return (a * frame + b - off) / st - 0.5;
    };
    const double ox = to_cell(0, ref.a_x, ref.b_x, to_canvas.a_x, to_canvas.b_x);
    const double oy = to_cell(0, ref.a_y, ref.b_y, to_canvas.a_y, to_canvas.b_y);
    const double kx = to_cell(1, ref.a_x, ref.b_x, to_canvas.a_x, to_canvas.b_x) - ox;
    const double ky = to_cell(1, ref.a_y, ref.b_y, to_canvas.a_y, to_canvas.b_y) - oy;
    const bool identity = maps_.width() == ref_cells.width && maps_.height() == ref_cells.height &&
                          std::abs(kx - 1) + std::abs(ky - 1) + std::abs(ox) + std::abs(oy) < 1e-9;
    const cv::Matx23d to_scale(kx, 0, ox, 0, ky, oy);
    const double weight = 1.0 / scales.size();
    for (int p = 0; p < 4 * J; ++p) {
      const cv::Mat* plane = &maps_.planes[p];
      if (!identity) {
        cv::warpAffine(maps_.planes[p], resampled_, to_scale, ref_cells,
                       cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
        plane = &resampled_;
      }
      cv::scaleAdd(*plane, weight, average_.planes[p], average_.planes[p]);
    }
  }

  // Read out on the averaged maps and map cells back to the frame.
  RegionEstimate estimate;
  std::array<Eigen::Vector3d, kNumJoints> location{};
  for (int j = 0; j < J; ++j) {
    const HeatmapPeak peak = FindPeak(average_.heatmap(j));
    const Joint joint = d.joints[j];
    const Eigen::Vector2d input_px = (peak.cell.array() + 0.5) * st + off;
    Keypoint2D& k = estimate.keypoints_2d[joint];
    k.px = {(input_px.x() - ref.b_x) / ref.a_x, (input_px.y() - ref.b_y) / ref.a_y};
    k.confidence = std::clamp(peak.value, 0.0, 1.0);
    location[joint] = d.location_unit_mm * Eigen::Vector3d(SampleBilinear(average_.x(j), peak.cell),
                                                           SampleBilinear(average_.y(j), peak.cell),
                                                           SampleBilinear(average_.z(j), peak.cell));
  }
  const Eigen::Vector3d root = location[d.root_joint];
  for (const Joint joint : d.joints) estimate.joints_3d_mm[joint] = location[joint] - root;
  return estimate;
}

StatusOr<std::vector<PersonEstimate>> LocationMapRegressor::Process(const cv::Mat& bgr_image,
                                                                    int64_t) {
  if (bgr_image.empty() || bgr_image.type() != CV_8UC3) {
    return InvalidArgumentError("location-map regressor: expected a non-empty 8-bit BGR image");
  }
  const bool searching = tracker_.searching();
  const int in_w = description_.input_width, in_h = description_.input_height;
  BoundingBox region;
  cv::Size base(in_w, in_h);
  if (!searching) {
    region = *tracker_.box();
  } else {
    // The fully-convolutional network takes the whole frame (§4.1): an input of the frame's
    // aspect with the network's input height (or width, for portrait frames); a network of fixed
    // input size gets the frame padded into that size.
    region = {0, 0, double(bgr_image.cols), double(bgr_image.rows)};
    const int stride = description_.stride;
    auto to_stride = [&](double n) { return std::max(stride, int(std::lround(n / stride)) * stride); };
    if (network_->accepts_any_input_size() && bgr_image.cols * in_h >= bgr_image.rows * in_w) {
      base = {to_stride(double(in_h) * bgr_image.cols / bgr_image.rows), in_h};
    } else if (network_->accepts_any_input_size()) {
      base = {in_w, to_stride(double(in_w) * bgr_image.rows / bgr_image.cols)};
    }
  }
  region = tracking::RegionAround(region, double(base.width) / base.height);
  VNECT_ASSIGN_OR_RETURN(
      RegionEstimate estimate,
      Estimate(bgr_image, region, searching ? options_.search_scales : options_.scales, base));
  std::vector<PersonEstimate> people;
  if (!tracker_.Update(estimate.keypoints_2d)) return people;
  PersonEstimate& person = people.emplace_back();
  person.keypoints_2d = estimate.keypoints_2d;
  person.joints_3d_mm = estimate.joints_3d_mm;
  person.box = region;
  person.from_detector = searching;
  // The network's own landmarks are the 21 joints; its heatmap confidence stands for both of
  // BlazePose's visibility and presence.
  person.landmarks.resize(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    NetworkLandmark& landmark = person.landmarks[j];
    landmark.px = estimate.keypoints_2d[j].px;
    landmark.position_mm = estimate.joints_3d_mm[j];
    landmark.visibility = landmark.presence = estimate.keypoints_2d[j].confidence;
  }
  return people;
}

StatusOr<std::unique_ptr<PoseRegressor>> CreateLocationMapRegressor(
    const std::string& description_path, const LocationMapRegressorOptions& options) {
  VNECT_ASSIGN_OR_RETURN(ModelDescription description, LoadModelDescription(description_path));
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<LocationMapNetwork> network,
                         LoadLocationMapNetwork(description));
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<LocationMapRegressor> regressor,
                         LocationMapRegressor::Create(description, std::move(network), options));
  return std::unique_ptr<PoseRegressor>(std::move(regressor));
}

}  // namespace vnect::location_map
