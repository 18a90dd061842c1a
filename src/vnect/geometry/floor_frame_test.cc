#include "vnect/geometry/floor_frame.h"

#include <utility>

#include <gtest/gtest.h>

namespace vnect {
namespace {

TEST(FloorFrame, LevelCameraMapsDownToMinusYAndKeepsRight) {
  const GroundPlane floor = GroundFromCameraPose(1500.0, 0.0).value();
  const Eigen::Isometry3d floor_from_camera = FloorFromCamera(floor, Eigen::Vector3d(100, 200, 4000));
  // The point under the origin pelvis is the world origin.
  EXPECT_NEAR((floor_from_camera * Eigen::Vector3d(100, 1500, 4000)).norm(), 0.0, 1e-9);
  // The camera centre is 1.5 m up and in front of the person (+Z), on the camera's side.
  const Eigen::Vector3d camera_in_floor = floor_from_camera * Eigen::Vector3d::Zero();
  EXPECT_NEAR(camera_in_floor.y(), 1500.0, 1e-9);
  EXPECT_NEAR(camera_in_floor.z(), 4000.0, 1e-9);
  // Camera right is world +X, camera down is world −Y.
  EXPECT_TRUE(floor_from_camera.linear().col(0).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(floor_from_camera.linear().col(1).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(floor_from_camera.linear().determinant(), 1.0, 1e-12);
}

TEST(FloorFrame, PitchedCameraSeesTheFloorAtItsHeight) {
  const double height_mm = 2000.0, pitch_deg = 30.0;
  const GroundPlane floor = GroundFromCameraPose(height_mm, pitch_deg).value();
  // The optical axis hits the floor at distance h / sin(pitch).
  const double along_axis_mm = height_mm / std::sin(pitch_deg * M_PI / 180.0);
  EXPECT_NEAR(floor.HeightMm(Eigen::Vector3d(0, 0, along_axis_mm)), 0.0, 1e-6);
  EXPECT_NEAR(floor.HeightMm(Eigen::Vector3d::Zero()), height_mm, 1e-9);
  const Eigen::Isometry3d floor_from_camera = FloorFromCamera(floor, Eigen::Vector3d(0, 0, along_axis_mm));
  // Heights in the floor frame are heights above the plane, wherever the point is.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(300, -200, 5000), Eigen::Vector3d(-800, 900, 2500)}) {
    EXPECT_NEAR((floor_from_camera * p).y(), floor.HeightMm(p), 1e-9);
  }
}

TEST(FloorFrame, ToePlaneIsTheFloorRaisedByTheToeJoints) {
  const GroundPlane floor = GroundFromCameraPose(1500.0, 20.0).value();
  const GroundPlane toes = ToePlaneFromCameraPose(1500.0, 20.0).value();
  const Eigen::Vector3d p(100.0, 800.0, 3000.0);
  EXPECT_NEAR(floor.HeightMm(p) - toes.HeightMm(p), kToeJointHeightMm, 1e-9);
  EXPECT_FALSE(ToePlaneFromCameraPose(10.0, 0.0).ok());
}

TEST(FloorFrame, TheCameraPoseOverAToePlaneIsWhatMadeIt) {
  for (const auto& [height_mm, pitch_deg] : {std::pair{1500.0, 20.0}, std::pair{900.0, -5.0}}) {
    const CameraPoseOverFloor pose =
        CameraPoseOverToePlane(ToePlaneFromCameraPose(height_mm, pitch_deg).value());
    EXPECT_NEAR(pose.height_mm, height_mm, 1e-9);
    EXPECT_NEAR(pose.pitch_deg, pitch_deg, 1e-9);
    EXPECT_NEAR(pose.roll_deg, 0.0, 1e-9);
  }
  // Rolled 10° (the image's right side down): the floor's up leans towards the image's −x.
  const double roll = 10.0 * M_PI / 180.0;
  const GroundPlane rolled{Eigen::Vector3d(-std::sin(roll), -std::cos(roll), 0.0), 1200.0};
  EXPECT_NEAR(CameraPoseOverToePlane(rolled).roll_deg, 10.0, 1e-9);
  EXPECT_NEAR(CameraPoseOverToePlane(rolled).height_mm, 1200.0 + kToeJointHeightMm, 1e-9);
}

TEST(FloorFrame, RejectsImpossibleCameraPosesAndDegeneratePlanes) {
  EXPECT_FALSE(GroundFromCameraPose(0.0, 10.0).ok());
  EXPECT_FALSE(GroundFromCameraPose(-5.0, 10.0).ok());
  EXPECT_FALSE(GroundFromCameraPose(1500.0, 90.0).ok());
  EXPECT_FALSE(GroundFromCameraPose(1500.0, std::nan("")).ok());
  EXPECT_FALSE(MakeGroundPlane(Eigen::Vector3d::Zero(), 100.0).ok());
  EXPECT_FALSE(MakeGroundPlane(Eigen::Vector3d(0, std::nan(""), 0), 100.0).ok());
  // A normal along the camera's x axis leaves the floor frame's X undefined.
  EXPECT_FALSE(MakeGroundPlane(Eigen::Vector3d(1, 0.05, 0), 100.0).ok());
  // The toe plane needs the camera above the toes.
  EXPECT_FALSE(ToePlaneFromFloor(MakeGroundPlane(Eigen::Vector3d(0, -1, 0), 20.0).value()).ok());
  EXPECT_NEAR(ToePlaneFromFloor(MakeGroundPlane(Eigen::Vector3d(0, -1, 0), 1500.0).value())
                  ->offset_mm, 1500.0 - kToeJointHeightMm, 1e-12);
  // A downward normal is turned up, with its offset: the same plane.
  const GroundPlane up = MakeGroundPlane(Eigen::Vector3d(0, 2, 0), -3000.0).value();
  EXPECT_TRUE(up.normal.isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ(up.offset_mm, 1500.0);
}

}  // namespace
}  // namespace vnect
