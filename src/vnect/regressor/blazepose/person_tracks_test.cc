#include "vnect/regressor/blazepose/person_tracks.h"

#include <gtest/gtest.h>

namespace vnect::blazepose {
namespace {

constexpr int64_t kFrameUs = 33'333;

// A person of body size 200 px centred at (x, y), with four landmarks around the centre (a
// mirrored person's landmarks swap left and right).
PersonSighting Person(double x, double y, bool mirrored = false) {
  PersonSighting s;
  s.center = Eigen::Vector2d(x, y);
  s.size = 200;
  const double side = mirrored ? -40 : 40;
  s.landmarks = {{x - side, y - 80}, {x + side, y - 80}, {x - side, y + 80}, {x + side / 2, y + 80}};
  return s;
}

PersonSighting Detection(double x, double y) {
  PersonSighting s = Person(x, y);
  s.landmarks.clear();
  return s;
}

PersonTrackOptions Options(int max_people) {
  PersonTrackOptions options;
  options.max_people = max_people;
  options.detector_interval_frames = 3;
  return options;
}

TEST(PersonTracks, OptionsAreValidated) {
  EXPECT_TRUE(Options(2).Validate().ok());
  EXPECT_FALSE(Options(0).Validate().ok());
  PersonTrackOptions bad = Options(2);
  bad.detector_interval_frames = 0;
  EXPECT_FALSE(bad.Validate().ok());
}

TEST(PersonTracks, NewPeopleTakeTheLowestFreeIdsAndTheDetectorRunsOnlyForNewcomers) {
  PersonTracks tracks(Options(2));
  ASSERT_EQ(tracks.Follow(0, {}), std::vector<int>{});
  EXPECT_TRUE(tracks.DetectorDue());  // Nobody followed: every frame.
  tracks.DetectorRan();
  const auto a = tracks.Add(0, Person(100, 300));
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->id, 0);
  EXPECT_TRUE(a->new_person);
  // One of two followed: the detector looks for the second every 3rd frame only.
  tracks.Follow(kFrameUs, {{0, Person(102, 300)}});
  EXPECT_FALSE(tracks.DetectorDue());
  tracks.Follow(2 * kFrameUs, {{0, Person(104, 300)}});
  EXPECT_FALSE(tracks.DetectorDue());
  tracks.Follow(3 * kFrameUs, {{0, Person(106, 300)}});
  EXPECT_TRUE(tracks.DetectorDue());
  tracks.DetectorRan();
  const auto b = tracks.Add(3 * kFrameUs, Person(600, 300));
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->id, 1);
  EXPECT_EQ(tracks.live_ids(), (std::vector<int>{0, 1}));
  // Both followed: no detector, and no room for a third.
  tracks.Follow(4 * kFrameUs, {{0, Person(108, 300)}, {1, Person(600, 300)}});
  EXPECT_FALSE(tracks.DetectorDue());
  EXPECT_FALSE(tracks.Add(4 * kFrameUs, Person(900, 300)).has_value());
}

TEST(PersonTracks, ADetectionOfSomeoneFollowedIsNotANewcomer) {
  PersonTracks tracks(Options(3));
  tracks.Add(0, Person(100, 300));
  tracks.Follow(kFrameUs, {{0, Person(100, 300)}});
  EXPECT_TRUE(tracks.Tracks(Detection(120, 310)));   // 0.11 body sizes away.
  EXPECT_FALSE(tracks.Tracks(Detection(300, 300)));  // A body size away: someone else.
  // With landmarks: nearly the same landmarks, or another reading of the same region (left and
  // right swapped: the same box), are the same person; someone overlapping them by a third is not.
  EXPECT_TRUE(tracks.Tracks(Person(105, 300)));
  EXPECT_TRUE(tracks.Tracks(Person(100, 300, /*mirrored=*/true)));
  EXPECT_FALSE(tracks.Tracks(Person(140, 300)));
}

TEST(PersonTracks, OnlyTheSameLandmarksLandOnSomeoneFollowed) {
  PersonTracks tracks(Options(3));
  tracks.Add(0, Person(100, 300));
  tracks.Follow(kFrameUs, {{0, Person(100, 300)}});
  EXPECT_TRUE(tracks.LandsOnSomeoneFollowed(Person(105, 300)));
  // Left and right swapped: the same box, which Tracks counts as them, but other landmarks.
  EXPECT_TRUE(tracks.Tracks(Person(100, 300, /*mirrored=*/true)));
  EXPECT_FALSE(tracks.LandsOnSomeoneFollowed(Person(100, 300, /*mirrored=*/true)));
  EXPECT_FALSE(tracks.LandsOnSomeoneFollowed(Person(160, 300)));
}

TEST(PersonTracks, OfTwoTracksOnOnePersonTheOneThatJumpedLosesThem) {
  PersonTracks tracks(Options(2));
  tracks.Add(0, Person(100, 300));
  tracks.Add(0, Person(400, 300));
  // Person 0 walks right at 10 px a frame; track 1's region slides onto them.
  tracks.Follow(kFrameUs, {{0, Person(110, 300)}, {1, Person(300, 300)}});
  const std::vector<int> dropped =
      tracks.Follow(2 * kFrameUs, {{0, Person(120, 300)}, {1, Person(121, 300)}});
  EXPECT_EQ(dropped, std::vector<int>{1});
  EXPECT_EQ(tracks.live_ids(), std::vector<int>{0});
}

TEST(PersonTracks, SomeoneBackSoonWhereTheyWerePredictedGetsTheirIdBack) {
  PersonTracks tracks(Options(2));
  tracks.Add(0, Person(100, 300));
  tracks.Add(0, Person(600, 300));
  // Person 1 moves left at 20 px a frame (600 px/s), then is not found.
  tracks.Follow(kFrameUs, {{0, Person(100, 300)}, {1, Person(580, 300)}});
  tracks.Follow(2 * kFrameUs, {{0, Person(100, 300)}, {1, Person(560, 300)}});
  EXPECT_EQ(tracks.Follow(3 * kFrameUs, {{0, Person(100, 300)}}), std::vector<int>{1});
  // Ten frames later a detection where the motion led: them again, not a new person.
  const int64_t later = 13 * kFrameUs;
  tracks.Follow(later, {{0, Person(100, 300)}});
  ASSERT_FALSE(tracks.Tracks(Detection(420, 300)));
  const auto back = tracks.Add(later, Person(420, 300));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->id, 1);
  EXPECT_FALSE(back->new_person);
}

TEST(PersonTracks, AStrangerFarFromAnyoneLostGetsANewIdAndIdsStayBounded) {
  PersonTracks tracks(Options(2));
  tracks.Add(0, Person(100, 300));
  tracks.Follow(kFrameUs, {});  // Person 0 is lost (remembered).
  const auto stranger = tracks.Add(2 * kFrameUs, Person(900, 300));
  ASSERT_TRUE(stranger.has_value());
  EXPECT_EQ(stranger->id, 1);  // 0 is kept for the lost person.
  EXPECT_TRUE(stranger->new_person);
  // Long after (beyond remember_s) people come and go far apart: ids are reused, never above
  // 2 * max_people.
  int64_t t = 10'000'000;
  int highest = 0;
  for (int i = 0; i < 50; ++i, t += 2 * kFrameUs) {
    tracks.Follow(t, {});
    const auto person = tracks.Add(t, Person(100 + 37 * (i % 20), 300));
    ASSERT_TRUE(person.has_value());
    highest = std::max(highest, person->id);
  }
  EXPECT_LT(highest, 4);
}

TEST(PersonTracks, AnAmbiguousReturnIsANewPerson) {
  PersonTracks tracks(Options(3));
  tracks.Add(0, Person(300, 300));
  tracks.Add(0, Person(420, 300));
  tracks.Follow(kFrameUs, {});  // Both lost at once, 0.6 body sizes apart.
  const auto between = tracks.Add(2 * kFrameUs, Person(360, 300));
  ASSERT_TRUE(between.has_value());
  EXPECT_TRUE(between->new_person);  // Equally near both: not clear whose id it is.
  EXPECT_EQ(between->id, 2);
}

TEST(PersonTracks, OnePersonIsAlwaysIdZeroAndAlwaysTheSamePerson) {
  PersonTracks tracks(Options(1));
  const auto first = tracks.Add(0, Person(100, 300));
  ASSERT_TRUE(first.has_value());
  EXPECT_TRUE(first->new_person);
  tracks.Follow(kFrameUs, {{0, Person(100, 300)}});
  EXPECT_FALSE(tracks.DetectorDue());  // Followed: the detector waits until they are lost,
  tracks.Follow(2 * kFrameUs, {});
  EXPECT_FALSE(tracks.DetectorDue());  // and searches from the frame after the loss, as before.
  tracks.Follow(3 * kFrameUs, {});
  EXPECT_TRUE(tracks.DetectorDue());
  // Found anywhere, however long after: the same person.
  const auto again = tracks.Add(60'000'000, Person(900, 100));
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->id, 0);
  EXPECT_FALSE(again->new_person);
  tracks.Reset();
  const auto after_reset = tracks.Add(60'100'000, Person(900, 100));
  ASSERT_TRUE(after_reset.has_value());
  EXPECT_TRUE(after_reset->new_person);
}

TEST(PersonTracks, LandmarkBoxIouIsTheOverlapOfTheBoundingBoxes) {
  // Boxes 0–2 × 0–2 and 1–3 × 0–2: overlap 2, union 6.
  EXPECT_DOUBLE_EQ(LandmarkBoxIou({{0, 0}, {2, 2}}, {{1, 0}, {3, 2}, {2, 1}}), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(LandmarkBoxIou({{0, 0}, {1, 1}}, {{5, 5}, {6, 6}}), 0.0);
  EXPECT_DOUBLE_EQ(LandmarkBoxIou({}, {{5, 5}, {6, 6}}), 0.0);
}

TEST(PersonTracks, MeanLandmarkDistanceNeedsTwoSetsOfOneLength) {
  EXPECT_DOUBLE_EQ(MeanLandmarkDistance({{0, 0}, {0, 0}}, {{3, 4}, {0, 0}}), 2.5);
  EXPECT_TRUE(std::isinf(MeanLandmarkDistance({}, {})));
  EXPECT_TRUE(std::isinf(MeanLandmarkDistance({{0, 0}}, {{0, 0}, {1, 1}})));
}

}  // namespace
}  // namespace vnect::blazepose
