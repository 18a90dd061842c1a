#include "vnect/io/observation_jsonl.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vnect {
namespace {

Observation MakeObservation(int64_t frame) {
  Observation obs;
  obs.frame = frame;
  obs.timestamp_us = 1000 + frame * 33'333;
  obs.image_size = {1280, 720};
  for (int j = 0; j < kNumJoints; ++j) {
    obs.keypoints_2d[j] = {{100.25 + j, 200.5 - j}, j == kLeftWrist ? 0.0 : 0.5 + 0.01 * j};
    obs.joints_3d_mm[j] = {j * 10.125, -j * 3.5, frame + 0.001 * j};
  }
  return obs;
}

std::string WriteFile(const std::string& name, const std::string& content) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << content;
  return path;
}

std::string Line(const Observation& obs) {
  std::ostringstream out;
  WriteObservationLine(obs, out);
  return out.str();
}

TEST(ObservationJsonl, RoundTrips) {
  const std::string path =
      WriteFile("obs_ok.jsonl", Line(MakeObservation(0)) + "\n" + Line(MakeObservation(2)));
  const auto read = ReadObservations(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ASSERT_EQ(read->size(), 2u);  // The blank line is skipped.
  const Observation expected = MakeObservation(2);
  const Observation& got = (*read)[1];
  EXPECT_EQ(got.frame, 2);
  EXPECT_EQ(got.timestamp_us, expected.timestamp_us);
  EXPECT_EQ(got.image_size, expected.image_size);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR((got.keypoints_2d[j].px - expected.keypoints_2d[j].px).norm(), 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(got.keypoints_2d[j].confidence, expected.keypoints_2d[j].confidence);
    EXPECT_NEAR((got.joints_3d_mm[j] - expected.joints_3d_mm[j]).norm(), 0.0, 1e-9);
  }
}

TEST(ObservationJsonl, HandsRoundTripAndAbsentMeansNone) {
  Observation with_hands = MakeObservation(1);
  HandObservation hand;
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    hand.landmarks_px[i] = {300.5 + i, 150.25, -0.5 * i};
    hand.world_landmarks_mm[i] = {i * 2.0, -i * 1.5, 3.0};
  }
  hand.score = 0.75;
  hand.tracked = true;
  with_hands.hands.right = hand;
  EXPECT_EQ(Line(MakeObservation(0)).find("hands"), std::string::npos);  // Old lines unchanged.
  const std::string path =
      WriteFile("obs_hands.jsonl", Line(MakeObservation(0)) + Line(with_hands));
  const auto read = ReadObservations(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ASSERT_EQ(read->size(), 2u);
  EXPECT_FALSE((*read)[0].hands.left || (*read)[0].hands.right);
  EXPECT_FALSE((*read)[1].hands.left.has_value());
  ASSERT_TRUE((*read)[1].hands.right.has_value());
  EXPECT_NEAR(((*read)[1].hands.right->landmarks_px[20] - hand.landmarks_px[20]).norm(), 0.0, 1e-9);
  EXPECT_NEAR(((*read)[1].hands.right->world_landmarks_mm[7] - hand.world_landmarks_mm[7]).norm(),
              0.0, 1e-9);
}

// Each bad line must give an error naming the file, the line number and the field.
struct BadCase {
  std::string name;
  std::string second_line;
  std::string expected;  // Substring of the message after "file:2: ".
};

class ObservationJsonlBadInput : public testing::TestWithParam<BadCase> {};

TEST_P(ObservationJsonlBadInput, ReportsFileLineAndField) {
  const BadCase& c = GetParam();
  const std::string path =
      WriteFile("obs_" + c.name + ".jsonl", Line(MakeObservation(0)) + c.second_line + "\n");
  const auto read = ReadObservations(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.status().code(), StatusCode::kInvalidArgument);
  const std::string& message = read.status().message();
  EXPECT_NE(message.find(path + ":2: "), std::string::npos) << message;
  EXPECT_NE(message.find(c.expected), std::string::npos) << message;
}

std::string Edited(const std::string& from, const std::string& to) {
  std::string line = Line(MakeObservation(1));
  line.pop_back();
  const size_t at = line.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return line.replace(at, from.size(), to);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ObservationJsonlBadInput,
    testing::Values(BadCase{"malformed", R"({"frame": 1, "timestamp_us": )", "not valid JSON"},
                    BadCase{"not_object", "[1, 2]", "expected a JSON object"},
                    BadCase{"missing_field", Edited("\"frame\":1,", ""), "field 'frame': missing"},
                    BadCase{"joint_count", Edited("[[100.25", "[[1,2,0.5],[100.25"),
                            "field 'keypoints_2d': expected 21 joints, got 22"},
                    BadCase{"nan", Edited("[[0.0,0.0,1.0]", "[[NaN,0.0,1.0]"),
                            "field 'joints_3d[0][0]': not a finite number (NaN)"},
                    BadCase{"inf", Edited("[[0.0,0.0,1.0]", "[[0.0,-Infinity,1.0]"),
                            "field 'joints_3d[0][1]': not a finite number"},
                    // A std::regex quoted bare NaNs before and overflowed the stack on a long
                    // line (here 10^6 spaces; a crash before, found by review while fuzzing).
                    BadCase{"nan_after_long_space",
                            Edited("[[0.0,0.0,1.0]", "[[" + std::string(1'000'000, ' ') +
                                                         "NaN,0.0,1.0]"),
                            "field 'joints_3d[0][0]': not a finite number (NaN)"},
                    BadCase{"overflow", Edited("[[0.0,0.0,1.0]", "[[0.0,1e999,1.0]"),
                            "number overflow parsing '1e999'"},
                    BadCase{"conf", Edited("[100.25,200.5,0.5]", "[100.25,200.5,1.5]"),
                            "field 'keypoints_2d[0][2]': confidence 1.5"},
                    BadCase{"string", Edited("[100.25,200.5,0.5]", "[\"x\",200.5,0.5]"),
                            "field 'keypoints_2d[0][0]': expected a number"},
                    BadCase{"image_size", Edited("[1280,720]", "[1280]"), "field 'image_size'"},
                    BadCase{"image_size_beyond_int", Edited("[1280,720]", "[4294967936,720]"),
                            "field 'image_size': expected [width, height] as two integers"},
                    BadCase{"timestamp", Edited("\"timestamp_us\":34333", "\"timestamp_us\":1000"),
                            "field 'timestamp_us': 1000 does not increase"},
                    BadCase{"frame", Edited("\"frame\":1", "\"frame\":0"),
                            "field 'frame': 0 does not increase"},
                    BadCase{"hands", Edited("\"frame\":1,", "\"frame\":1,\"hands\":{\"left\":7},"),
                            "field 'hands.left': expected an object or null"}),
    [](const testing::TestParamInfo<BadCase>& info) { return info.param.name; });

// Printing a value recurses once per level: a field nested 10^5 deep crashed the error message
// that quotes it (found by review while fuzzing); lines deeper than the formats are refused.
TEST(ObservationJsonl, DeeplyNestedValuesAreAnError) {
  const std::string path = WriteFile(
      "obs_deep.jsonl", "{\"frame\":" + std::string(100'000, '[') + std::string(100'000, ']') + "}\n");
  const auto read = ReadObservations(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find(path + ":1: values nested deeper than 16 levels"),
            std::string::npos)
      << read.status().message();
}

TEST(ObservationJsonl, MissingFileIsNotFound) {
  const auto read = ReadObservations("/nonexistent/obs.jsonl");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace vnect
