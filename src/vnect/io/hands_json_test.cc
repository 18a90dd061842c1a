#include "vnect/io/hands_json.h"

#include <gtest/gtest.h>

#include <string>

namespace vnect::jsonl {
namespace {

HandObservation MakeHand(double offset) {
  HandObservation hand;
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    hand.landmarks_px[i] = {offset + i * 1.5, 200.25 - i, -0.125 * i};
    hand.world_landmarks_mm[i] = {i * 4.0, -i * 2.5, offset + 0.5 * i};
  }
  hand.score = 0.875;
  hand.tracked = true;
  return hand;
}

const Location kWhere{"obs.jsonl", 3};

TEST(HandsJson, RoundTripsBothHandsAndAMissingOne) {
  Hands hands;
  hands.left = MakeHand(100.0);
  const nlohmann::json json = HandsToJson(hands);
  EXPECT_TRUE(json.at("right").is_null());
  ASSERT_EQ(json.at("left").at("landmarks").size(), 21u);

  const auto read = HandsFromJson(nlohmann::json::parse(json.dump()), "hands", kWhere);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_FALSE(read->right.has_value());
  ASSERT_TRUE(read->left.has_value());
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    EXPECT_NEAR((read->left->landmarks_px[i] - hands.left->landmarks_px[i]).norm(), 0.0, 1e-9);
    EXPECT_NEAR((read->left->world_landmarks_mm[i] - hands.left->world_landmarks_mm[i]).norm(),
                0.0, 1e-9);
  }
  EXPECT_DOUBLE_EQ(read->left->score, 0.875);
  EXPECT_TRUE(read->left->tracked);
}

// A bad value is an error that names the file, the line and the field.
TEST(HandsJson, BadValuesNameTheField) {
  const auto message = [](nlohmann::json hands) {
    const auto read = HandsFromJson(hands, "hands", kWhere);
    EXPECT_FALSE(read.ok());
    return read.ok() ? std::string() : read.status().ToString();
  };
  const nlohmann::json good = HandsToJson(Hands{MakeHand(0.0), MakeHand(50.0)});

  EXPECT_NE(message(nlohmann::json::array()).find("obs.jsonl:3: field 'hands'"),
            std::string::npos);
  nlohmann::json no_right = good;
  no_right.erase("right");
  EXPECT_NE(message(no_right).find("'hands.right': missing"), std::string::npos);
  nlohmann::json short_landmarks = good;
  short_landmarks["left"]["landmarks"].erase(0);
  EXPECT_NE(message(short_landmarks).find("'hands.left.landmarks'"), std::string::npos);
  nlohmann::json nan_landmark = good;
  nan_landmark["right"]["world_landmarks"][4][1] = "x";
  EXPECT_NE(message(nan_landmark).find("hands.right.world_landmarks[4]"), std::string::npos);
  nlohmann::json bad_score = good;
  bad_score["left"]["score"] = 1.5;
  EXPECT_NE(message(bad_score).find("'hands.left.score'"), std::string::npos);
  nlohmann::json bad_tracked = good;
  bad_tracked["left"]["tracked"] = 1;
  EXPECT_NE(message(bad_tracked).find("'hands.left.tracked'"), std::string::npos);
}

}  // namespace
}  // namespace vnect::jsonl
