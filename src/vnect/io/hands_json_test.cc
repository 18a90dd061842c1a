#include "vnect/io/hands_json.h"

#include <gtest/gtest.h>

namespace vnect::jsonl {
namespace {

HandObservation MakeHand(double offset) {
  HandObservation hand;
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    hand.landmarks_px[i] = {100.5 + i + offset, 200.25 - i, 0.125 * i};
    hand.world_landmarks_mm[i] = {-10.0 + i, 5.5 * i + offset, 2.0 - i};
  }
  hand.score = 0.875;
  hand.tracked = true;
  return hand;
}

const Location kWhere{"obs.jsonl", 3};

TEST(HandsJson, RoundTripsBothHandsAndNull) {
  Hands hands;
  hands.left = MakeHand(1.0);
  const nlohmann::json json = HandsToJson(hands);
  EXPECT_TRUE(json.at("right").is_null());
  const StatusOr<Hands> read = HandsFromJson(json, "hands", kWhere);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_FALSE(read->right.has_value());
  ASSERT_TRUE(read->left.has_value());
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    EXPECT_NEAR((read->left->landmarks_px[i] - hands.left->landmarks_px[i]).norm(), 0.0, 1e-9);
    EXPECT_NEAR((read->left->world_landmarks_mm[i] - hands.left->world_landmarks_mm[i]).norm(), 0.0,
                1e-9);
  }
  EXPECT_DOUBLE_EQ(read->left->score, 0.875);
  EXPECT_TRUE(read->left->tracked);
}

TEST(HandsJson, BadFieldsAreNamed) {
  Hands hands;
  hands.right = MakeHand(0.0);
  nlohmann::json short_hand = HandsToJson(hands);
  short_hand["right"]["landmarks"].erase(0);
  nlohmann::json bad_score = HandsToJson(hands);
  bad_score["right"]["score"] = 1.5;
  nlohmann::json no_side = HandsToJson(hands);
  no_side.erase("left");
  const std::pair<nlohmann::json, std::string> cases[] = {
      {short_hand, "hands.right.landmarks"},
      {bad_score, "hands.right.score"},
      {no_side, "hands.left"},
      {nlohmann::json::array(), "'hands'"},
  };
  for (const auto& [json, field] : cases) {
    const StatusOr<Hands> read = HandsFromJson(json, "hands", kWhere);
    ASSERT_FALSE(read.ok()) << json.dump();
    EXPECT_NE(read.status().message().find(field), std::string::npos) << read.status().ToString();
    EXPECT_NE(read.status().message().find("obs.jsonl:3"), std::string::npos);
  }
}

}  // namespace
}  // namespace vnect::jsonl
