#include "vnect/regressor/blazepose/person_mask.h"

#include <gtest/gtest.h>

namespace vnect::blazepose {
namespace {

// A person standing upright in a 200 × 200 image: every landmark on the vertical line x = 100,
// shoulders at y 60 (x 80 and 120), hips at y 110 (x 90 and 110), the nose at y 30, body size 160.
BlazePoseResult StandingPerson() {
  BlazePoseResult person;
  person.detected = true;
  person.landmarks.assign(kNumBodyLandmarks, Landmark{.x = 100, .y = 150});
  person.landmarks[0] = {.x = 100, .y = 30};
  person.landmarks[7] = {.x = 90, .y = 30};
  person.landmarks[8] = {.x = 110, .y = 30};
  person.landmarks[11] = {.x = 120, .y = 60};
  person.landmarks[12] = {.x = 80, .y = 60};
  person.landmarks[23] = {.x = 110, .y = 110};
  person.landmarks[24] = {.x = 90, .y = 110};
  person.auxiliary_px = {Point2f{100, 110}, Point2f{100, 30}};
  return person;
}

TEST(MaskPeople, PaintsTheBodyGreyAndLeavesTheRest) {
  const cv::Mat image(200, 200, CV_8UC3, cv::Scalar(10, 20, 30));
  const BlazePoseResult person = StandingPerson();
  const cv::Mat masked = MaskPeople(image, {&person});
  ASSERT_EQ(masked.size(), image.size());
  const cv::Vec3b grey(128, 128, 128), background(10, 20, 30);
  EXPECT_EQ(masked.at<cv::Vec3b>(85, 100), grey);   // The torso (row 85, column 100).
  EXPECT_EQ(masked.at<cv::Vec3b>(30, 100), grey);   // The head.
  EXPECT_EQ(masked.at<cv::Vec3b>(130, 100), grey);  // The legs.
  EXPECT_EQ(masked.at<cv::Vec3b>(100, 20), background);
  EXPECT_EQ(masked.at<cv::Vec3b>(190, 190), background);
  EXPECT_EQ(image.at<cv::Vec3b>(85, 100), background);  // The input is not touched.
}

TEST(MaskPeople, LeavesPeopleNotFoundAsTheyAre) {
  const cv::Mat image(200, 200, CV_8UC3, cv::Scalar(10, 20, 30));
  BlazePoseResult person = StandingPerson();
  person.detected = false;
  const cv::Mat masked = MaskPeople(image, {&person});
  EXPECT_EQ(cv::norm(masked, image, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace vnect::blazepose
