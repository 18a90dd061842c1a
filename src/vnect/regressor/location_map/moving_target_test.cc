// The moving-target test (issue 5): a real mocap clip, projected into synthetic frames as colour
// blobs, followed by the box tracker and read out by the regressor through a real network.
#include <algorithm>
#include <numeric>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "vnect/regressor/location_map/location_map_regressor.h"
#include "vnect/regressor/location_map/testing/blob_frames.h"
#include "vnect/regressor/location_map/testing/bvh_clip.h"

namespace vnect::location_map {
namespace {

using testing::FixturePath;

// CMU 131_01 (start, walk, stop) joint names for the 21 joints, in the project's order.
const std::array<const char*, kNumJoints> kCmuNames = {
    "Head_end",   "Neck",          "RightShoulder", "RightElbow", "RightWrist", "LeftShoulder",
    "LeftElbow",  "LeftWrist",     "RightHip",      "RightKnee",  "RightAnkle", "LeftHip",
    "LeftKnee",   "LeftAnkle",     "Hips",          "Chest2",     "Head",       "RFingers_end",
    "LFingers_end", "RightToe",    "LeftToe"};

// The colour network's heatmaps with the clip's 3D injected as location maps: the network cannot
// know the 3D of a frame from its pixels, so the test supplies it (in the network's unit,
// decimetres, camera space, not root-relative; the regressor must subtract the root).
class InjectedLocations : public LocationMapNetwork {
 public:
  explicit InjectedLocations(std::unique_ptr<LocationMapNetwork> heatmaps)
      : heatmaps_(std::move(heatmaps)) {}
  Status Run(const cv::Mat& input, LocationMaps* maps) override {
    VNECT_RETURN_IF_ERROR(heatmaps_->Run(input, maps));
    for (int j = 0; j < kNumJoints; ++j) {
      maps->x(j).setTo(joints_in_cam_dm[j].x());
      maps->y(j).setTo(joints_in_cam_dm[j].y());
      maps->z(j).setTo(joints_in_cam_dm[j].z());
    }
    return OkStatus();
  }
  Joints3D joints_in_cam_dm{};

 private:
  std::unique_ptr<LocationMapNetwork> heatmaps_;
};

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * (v.size() - 1) + 0.5))];
}

TEST(MovingTarget, TrackerFollowsAWalkingMocapPersonAndTheReadoutMatchesTheClip) {
  StatusOr<testing::BvhClip> clip = testing::ReadBvhClip(std::string(VNECT_DATA_DIR) +
                                                         "/bvh/cmu/131_01.bvh");
  ASSERT_TRUE(clip.ok()) << clip.status().ToString();
  std::array<int, kNumJoints> index;
  for (int j = 0; j < kNumJoints; ++j) index[j] = clip->Index(kCmuNames[j]);

  // Metric scale: the first frame's standing height (head top over the lower toe) is 1.7 m.
  const auto& first = clip->positions.front();
  const double height_units = first[index[kHeadTop]].y() -
                              std::min(first[index[kLeftToe]].y(), first[index[kRightToe]].y());
  const double mm_per_unit = 1700.0 / height_units;

  // Camera: 960×540, vertical FOV 54° (paper §4.2's default), 1 m above the floor, looking
  // horizontally at the walk's midpoint, 30° off its perpendicular so the legs stay apart.
  const cv::Size frame_size(960, 540);
  const double f = 0.5 * frame_size.height / std::tan(27.0 * M_PI / 180.0);
  const Eigen::Vector3d start = first[index[kPelvis]], end = clip->positions.back()[index[kPelvis]];
  Eigen::Vector3d walk = end - start;
  walk.y() = 0;
  const double walk_mm = walk.norm() * mm_per_unit;
  walk.normalize();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d view =
      Eigen::AngleAxisd(30.0 * M_PI / 180.0, up) * walk.cross(up).normalized();
  const double distance_mm = std::max(4000.0, f * walk_mm * std::cos(M_PI / 6) / (0.6 * frame_size.width));
  const Eigen::Vector3d mid_mm = 0.5 * (start + end) * mm_per_unit;
  Eigen::Vector3d centre_mm = mid_mm - distance_mm * view;
  centre_mm.y() = 1000.0 + std::min(first[index[kLeftToe]].y(), first[index[kRightToe]].y()) * mm_per_unit;
  Eigen::Matrix3d cam_from_world;  // Rows: camera x (right), y (down), z (forward).
  cam_from_world.row(2) = view.transpose();
  cam_from_world.row(1) = -up.transpose();
  cam_from_world.row(0) = (-up).cross(view).transpose();

  StatusOr<ModelDescription> description = LoadModelDescription(FixturePath("colour_onnx.json"));
  ASSERT_TRUE(description.ok());
  StatusOr<std::unique_ptr<LocationMapNetwork>> heatmaps = LoadLocationMapNetwork(*description);
  ASSERT_TRUE(heatmaps.ok());
  auto injected = std::make_unique<InjectedLocations>(std::move(heatmaps).value());
  InjectedLocations* locations = injected.get();
  LocationMapRegressorOptions options;  // Scales 1.0 and 0.7, the paper's tracker: defaults.
  StatusOr<std::unique_ptr<LocationMapRegressor>> regressor =
      LocationMapRegressor::Create(*description, std::move(injected), options);
  ASSERT_TRUE(regressor.ok()) << regressor.status().ToString();

  const auto codes = testing::LoadColourCodes();
  std::vector<double> errors_px, errors_mm;
  int frames = 0, detected = 0, tracked = 0, box_misses = 0;
  double pelvis_x_min = 1e9, pelvis_x_max = -1e9;
  const int step = 4;  // 120 fps → 30 fps.
  for (size_t t = 0; t < clip->positions.size(); t += step, ++frames) {
    const auto& world = clip->positions[t];
    std::array<Eigen::Vector2d, kNumJoints> truth_px;
    std::array<double, kNumJoints> sigma_px;
    Joints3D in_cam_mm;
    for (int j = 0; j < kNumJoints; ++j) {
      in_cam_mm[j] = cam_from_world * (world[index[j]] * mm_per_unit - centre_mm);
      truth_px[j] = {f * in_cam_mm[j].x() / in_cam_mm[j].z() + 0.5 * frame_size.width,
                     f * in_cam_mm[j].y() / in_cam_mm[j].z() + 0.5 * frame_size.height};
      sigma_px[j] = f * 50.0 / in_cam_mm[j].z();  // A ball of 5 cm.
      locations->joints_in_cam_dm[j] = in_cam_mm[j] / 100.0;
    }
    pelvis_x_min = std::min(pelvis_x_min, truth_px[kPelvis].x());
    pelvis_x_max = std::max(pelvis_x_max, truth_px[kPelvis].x());
    const cv::Mat image = testing::RenderBlobs(frame_size, truth_px, sigma_px, codes);
    StatusOr<std::vector<PersonEstimate>> people = (*regressor)->Process(image, int64_t(t) * 8333);
    ASSERT_TRUE(people.ok()) << people.status().ToString();
    if (people->empty()) continue;
    const PersonEstimate* e = &people->front();
    ++detected;
    if (!e->from_detector) ++tracked;
    for (int j = 0; j < kNumJoints; ++j) {
      errors_px.push_back((e->keypoints_2d[j].px - truth_px[j]).norm());
      errors_mm.push_back((e->joints_3d_mm[j] - (in_cam_mm[j] - in_cam_mm[kPelvis])).norm());
      const BoundingBox& b = e->box;
      if (truth_px[j].x() < b.x_min || truth_px[j].x() > b.x_max || truth_px[j].y() < b.y_min ||
          truth_px[j].y() > b.y_max) {
        ++box_misses;
      }
    }
  }
  const double median = Percentile(errors_px, 0.5), p95 = Percentile(errors_px, 0.95);
  const double p99 = Percentile(errors_px, 0.99);
  const double worst = Percentile(errors_px, 1.0), worst_mm = Percentile(errors_mm, 1.0);
  LOG(INFO) << "moving target: " << frames << " frames, " << detected << " detected, " << tracked
            << " from the tracked box; person's pelvis x from " << pelvis_x_min << " to "
            << pelvis_x_max << " px; 2D error median " << median << " px, p95 " << p95
            << " px, p99 " << p99 << " px, max " << worst << " px; 3D error max " << worst_mm << " mm; joints outside "
            << "the crop " << box_misses;
  EXPECT_GT(pelvis_x_max - pelvis_x_min, 0.4 * frame_size.width);  // It does cross the frame.
  EXPECT_EQ(detected, frames);
  EXPECT_GE(tracked, frames - options.tracker.search_frames);
  // The paper's box follows with momentum, so a foot swinging fast towards the bottom edge, or the
  // head rising, can leave the crop for a few frames (its heatmap then has no peak, it drops out
  // of the next box, and comes back as the box catches up): seen here for 39 of 5229 joint-frames.
  EXPECT_LT(box_misses, 0.01 * errors_px.size());
  EXPECT_LT(median, 0.6);
  EXPECT_LT(p95, 1.5);
  EXPECT_LT(p99, 5.0);
  EXPECT_LT(worst_mm, 0.01);
}

}  // namespace
}  // namespace vnect::location_map
