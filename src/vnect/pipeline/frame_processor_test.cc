#include "vnect/pipeline/frame_processor.h"

#include <map>
#include <optional>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "vnect/pipeline/worker_pool.h"

namespace vnect {
namespace {

// A person as a regressor would report them, with recognisable keypoints.
PersonEstimate Person(int track_id, bool from_detector = false) {
  PersonEstimate person;
  person.track_id = track_id;
  person.from_detector = from_detector;
  person.box = BoundingBox{1, 2, 30, 40};
  for (auto& k : person.keypoints_2d) k = {Eigen::Vector2d(10 + track_id, 20), 0.8};
  return person;
}

// Gives, frame after frame, the people of its script (nobody once the script ends).
class ScriptedRegressor : public PoseRegressor {
 public:
  ScriptedRegressor(std::vector<std::vector<PersonEstimate>> script, int* resets)
      : script_(std::move(script)), resets_(resets) {}
  StatusOr<std::vector<PersonEstimate>> Process(const cv::Mat&, int64_t) override {
    if (next_ >= script_.size()) return std::vector<PersonEstimate>();
    return script_[next_++];
  }
  void Reset() override { ++*resets_; }
  std::string name() const override { return "scripted"; }

 private:
  std::vector<std::vector<PersonEstimate>> script_;
  size_t next_ = 0;
  int* resets_;
};

// What each back end the factory made was given, by the order it was made in.
struct BackEndLog {
  struct One {
    std::vector<int64_t> frames;
    std::vector<Keypoints2D> keypoints;
    std::vector<Hands> hands;
    Eigen::Vector2i image_size = Eigen::Vector2i::Zero();
    int resets = 0;
  };
  std::vector<One> made;
  std::set<int64_t> cannot_fit_frames;  // Frames where every back end has too little to fit.
  int64_t recalibrate_at_frame = -1;    // Where every back end's skeleton changes.
};

// Says kTracked (never kDetected: the processor decides that), with its ordinal as the root's x.
class RecordingBackEnd : public PoseBackEnd {
 public:
  RecordingBackEnd(BackEndLog* log, int ordinal) : log_(log), ordinal_(ordinal) {}
  StatusOr<SkeletonPose> Process(const Observation& observation) override {
    BackEndLog::One& mine = log_->made[ordinal_];
    mine.frames.push_back(observation.frame);
    mine.keypoints.push_back(observation.keypoints_2d);
    mine.hands.push_back(observation.hands);
    mine.image_size = observation.image_size;
    if (observation.frame == log_->recalibrate_at_frame) skeleton_ = *Skeleton::Default(1900.0);
    SkeletonPose pose;
    pose.state = log_->cannot_fit_frames.count(observation.frame) ? TrackingState::kUntracked
                                                                  : TrackingState::kTracked;
    pose.root_mm = Eigen::Vector3d(ordinal_, 0, 3000);
    return pose;
  }
  void Reset() override { ++log_->made[ordinal_].resets; }
  const Skeleton& skeleton() const override { return skeleton_; }
  const PinholeCamera& camera() const override { return camera_; }

 private:
  BackEndLog* log_;
  int ordinal_;
  Skeleton skeleton_ = *Skeleton::Default(1600.0);
  PinholeCamera camera_{10, 10, 4, 4, 8, 8};
};

BackEndFactory RecordingFactory(BackEndLog* log) {
  return [log]() -> StatusOr<std::unique_ptr<PoseBackEnd>> {
    log->made.emplace_back();
    return std::unique_ptr<PoseBackEnd>(
        std::make_unique<RecordingBackEnd>(log, static_cast<int>(log->made.size()) - 1));
  };
}

class FrameProcessorTest : public ::testing::Test {
 protected:
  void Start(std::vector<std::vector<PersonEstimate>> script) {
    auto processor = FrameProcessor::Create(
        std::make_unique<ScriptedRegressor>(std::move(script), &regressor_resets_),
        RecordingFactory(&log_));
    ASSERT_TRUE(processor.ok()) << processor.status().ToString();
    processor_ = std::move(processor).value();
  }
  // Processes the next frame (640×480, 40 ms apart), the people's work on `runner`.
  FrameResult Next(ParallelRunner* runner = nullptr) {
    FrameResult result;
    result.frame.index = frame_;
    result.frame.timestamp_us = frame_ * 40000;
    result.frame.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0));
    ++frame_;
    Status status = runner ? processor_->Process(result, *runner) : processor_->Process(result);
    EXPECT_TRUE(status.ok()) << status.ToString();
    return result;
  }
  // The one person of a frame's result, or nothing.
  static std::optional<TrackingState> StateOf(const FrameResult& result) {
    EXPECT_LE(result.people.size(), 1u);
    if (result.people.empty()) return std::nullopt;
    return result.people.front().pose.state;
  }

  BackEndLog log_;
  int regressor_resets_ = 0;
  std::unique_ptr<FrameProcessor> processor_;
  int64_t frame_ = 0;
};

// Nobody, found by the detector, followed, lost for two frames, found again, followed.
TEST_F(FrameProcessorTest, UntrackedDetectedTrackedLostAndFoundAgain) {
  Start({{}, {Person(0, true)}, {Person(0)}, {Person(0)}, {}, {}, {Person(0, true)}, {Person(0)}});
  std::vector<std::optional<TrackingState>> states;
  for (int i = 0; i < 8; ++i) states.push_back(StateOf(Next()));
  const std::vector<std::optional<TrackingState>> expected = {
      std::nullopt, TrackingState::kDetected, TrackingState::kTracked, TrackingState::kTracked,
      std::nullopt, std::nullopt, TrackingState::kDetected, TrackingState::kTracked};
  EXPECT_EQ(states, expected);
  // One person, one back end (the one Create made): it saw only the frames with the person, and
  // was reset once, at the loss, so the fit after the return starts afresh; the skeleton stays.
  ASSERT_EQ(log_.made.size(), 1u);
  EXPECT_EQ(log_.made[0].frames, (std::vector<int64_t>{1, 2, 3, 6, 7}));
  EXPECT_EQ(log_.made[0].resets, 1);
  EXPECT_EQ(processor_->losses(), 1);
  EXPECT_EQ(regressor_resets_, 0) << "the regressor keeps its own state through a loss";
}

// An id the regressor hands to someone new (its previous holder gone for good) starts afresh:
// a new back end, so nothing of the previous person's fit or skeleton carries over.
TEST_F(FrameProcessorTest, AnIdGivenToANewPersonGetsANewBackEnd) {
  PersonEstimate newcomer = Person(0, true);
  newcomer.new_person = true;
  Start({{Person(0, true)}, {Person(0)}, {}, {newcomer}, {Person(0)}});
  for (int i = 0; i < 5; ++i) Next();
  ASSERT_EQ(log_.made.size(), 2u);
  EXPECT_EQ(log_.made[0].frames, (std::vector<int64_t>{0, 1}));
  EXPECT_EQ(log_.made[1].frames, (std::vector<int64_t>{3, 4}));
}

// People's back ends side by side on two workers give what one thread gives.
TEST_F(FrameProcessorTest, PeopleFittedSideBySideAreFittedAsOneByOne) {
  Start({{Person(0, true), Person(1, true), Person(2, true)},
         {Person(0), Person(1), Person(2)}});
  WorkerPool pool(2);
  const FrameResult first = Next(&pool);
  const FrameResult second = Next(&pool);
  ASSERT_EQ(second.people.size(), 3u);
  ASSERT_EQ(log_.made.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(second.people[i].track_id, i);
    EXPECT_EQ(second.people[i].pose.state, TrackingState::kTracked);
    EXPECT_EQ(first.people[i].pose.state, TrackingState::kDetected);
    // Each person's keypoints went to their own back end, in frame order.
    EXPECT_EQ(log_.made[i].frames, (std::vector<int64_t>{0, 1}));
    EXPECT_EQ(log_.made[i].keypoints[1][0].px.x(), 10 + i);
  }
}

TEST_F(FrameProcessorTest, APoseCarriesTheFrameTheEstimateAndTheSharedObjects) {
  Start({{Person(0, true)}});
  const FrameResult result = Next();
  ASSERT_EQ(result.people.size(), 1u);
  const PersonResult& person = result.people.front();
  EXPECT_EQ(person.track_id, 0);
  EXPECT_EQ(person.pose.frame, 0);
  EXPECT_EQ(person.pose.timestamp_us, 0);
  ASSERT_TRUE(person.pose.keypoints_2d.has_value());
  EXPECT_EQ((*person.pose.keypoints_2d)[kPelvis].px, Eigen::Vector2d(10, 20));
  ASSERT_TRUE(person.pose.box.has_value());
  EXPECT_EQ(person.pose.box->y_max, 40);
  EXPECT_EQ(log_.made[0].image_size, Eigen::Vector2i(640, 480));
  ASSERT_NE(person.skeleton, nullptr);
  ASSERT_NE(result.camera, nullptr);
  EXPECT_EQ(result.camera->width(), 8);
  ASSERT_NE(result.new_person_skeleton, nullptr);
  EXPECT_NEAR(result.new_person_skeleton->HeightMm(), 1600.0, 1e-6);
}

TEST_F(FrameProcessorTest, NobodyInViewGivesNoPeopleButTheSharedObjects) {
  Start({});
  const FrameResult result = Next();
  EXPECT_TRUE(result.people.empty());
  EXPECT_NE(result.camera, nullptr);
  EXPECT_NE(result.new_person_skeleton, nullptr);
  EXPECT_EQ(result.times.back_end_us, 0);
  EXPECT_TRUE(log_.made[0].frames.empty());
}

// A back end with too little to fit reports kUntracked for a person in view; that person had no
// skeleton, so their absence next frame is no loss and resets nothing.
TEST_F(FrameProcessorTest, APersonTheBackEndCannotFitIsNotLost) {
  log_.cannot_fit_frames = {1};
  Start({{Person(0, true)}, {Person(0)}, {}});
  EXPECT_EQ(StateOf(Next()), TrackingState::kDetected);
  EXPECT_EQ(StateOf(Next()), TrackingState::kUntracked);
  EXPECT_EQ(StateOf(Next()), std::nullopt);
  EXPECT_EQ(log_.made[0].resets, 0);
  EXPECT_EQ(processor_->losses(), 0);
}

// Two people: each track id has its own back end, made when the id first appears, fed only that
// person's observations and reset only at that person's loss.
TEST_F(FrameProcessorTest, TwoPeopleHaveABackEndEach) {
  Start({{Person(0, true)}, {Person(0), Person(7, true)}, {Person(7)}, {Person(0, true), Person(7)}});
  const FrameResult first = Next();
  ASSERT_EQ(first.people.size(), 1u);
  const FrameResult both = Next();
  ASSERT_EQ(both.people.size(), 2u);
  EXPECT_EQ(both.people[0].track_id, 0);
  EXPECT_EQ(both.people[0].pose.state, TrackingState::kTracked);
  EXPECT_EQ(both.people[1].track_id, 7);
  EXPECT_EQ(both.people[1].pose.state, TrackingState::kDetected);
  EXPECT_NE(both.people[0].skeleton, both.people[1].skeleton) << "a skeleton each";
  EXPECT_EQ(both.people[0].pose.root_mm.x(), 0) << "person 0's back end";
  EXPECT_EQ(both.people[1].pose.root_mm.x(), 1) << "person 7's back end, made second";
  const FrameResult one = Next();
  ASSERT_EQ(one.people.size(), 1u);
  EXPECT_EQ(one.people[0].track_id, 7);
  EXPECT_EQ(processor_->losses(), 1) << "person 0 was lost";
  const FrameResult again = Next();
  ASSERT_EQ(again.people.size(), 2u);
  EXPECT_EQ(again.people[0].pose.state, TrackingState::kDetected);
  EXPECT_EQ(again.people[1].pose.state, TrackingState::kTracked);

  ASSERT_EQ(log_.made.size(), 2u);
  EXPECT_EQ(log_.made[0].frames, (std::vector<int64_t>{0, 1, 3}));
  EXPECT_EQ(log_.made[0].resets, 1);
  EXPECT_EQ(log_.made[1].frames, (std::vector<int64_t>{1, 2, 3}));
  EXPECT_EQ(log_.made[1].resets, 0);
  EXPECT_EQ(log_.made[1].keypoints[0][kPelvis].px, Eigen::Vector2d(17, 20)) << "person 7's own";
}

TEST_F(FrameProcessorTest, OneTrackIdTwiceInAFrameIsAnError) {
  Start({{Person(3), Person(3)}});
  FrameResult result;
  result.frame.bgr = cv::Mat(4, 4, CV_8UC3);
  Status status = processor_->Process(result);
  EXPECT_EQ(status.code(), StatusCode::kInternal);
  EXPECT_NE(status.message().find("track id 3"), std::string::npos) << status.ToString();
}

// Reset forgets everyone: the regressor searches afresh, and the person found next gets a new
// back end (default skeleton, no filter state), not the old one.
TEST_F(FrameProcessorTest, ResetDropsEveryTrackAndResetsTheRegressor) {
  Start({{Person(0, true)}, {Person(0, true)}});
  Next();
  processor_->Reset();
  EXPECT_EQ(regressor_resets_, 1);
  EXPECT_EQ(StateOf(Next()), TrackingState::kDetected);
  ASSERT_EQ(log_.made.size(), 2u);
  EXPECT_EQ(log_.made[0].frames, (std::vector<int64_t>{0}));
  EXPECT_EQ(log_.made[0].resets, 0) << "dropped, not reset";
  EXPECT_EQ(log_.made[1].frames, (std::vector<int64_t>{1}));
  EXPECT_EQ(processor_->losses(), 0);
}

// A person's skeleton is one shared object per version: a new one exactly when it changed.
TEST_F(FrameProcessorTest, ASkeletonIsANewObjectExactlyWhenItChanged) {
  log_.recalibrate_at_frame = 3;
  Start(std::vector<std::vector<PersonEstimate>>(6, {Person(0)}));
  std::vector<std::shared_ptr<const Skeleton>> skeletons;
  for (int i = 0; i < 6; ++i) skeletons.push_back(Next().people.at(0).skeleton);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(skeletons[i]->HeightMm(), i < 3 ? 1600.0 : 1900.0, 1e-6) << i;
    if (i > 0) EXPECT_EQ(skeletons[i] == skeletons[i - 1], i != 3) << i;
  }
}

// A person's hands (--hands) reach their back end in the observation; a regressor without a hand
// path marks the frame so (no "hands" in the pose lines).
TEST_F(FrameProcessorTest, HandsReachTheBackEnd) {
  PersonEstimate person = Person(0, true);
  person.hands.left = HandObservation();
  person.hands.left->landmarks_px[8] = Eigen::Vector3d(100, 200, -3);
  person.hands.left->tracked = true;
  Start({{person}});
  const FrameResult result = Next();
  EXPECT_FALSE(result.hand_path);
  ASSERT_EQ(log_.made.size(), 1u);
  ASSERT_EQ(log_.made[0].hands.size(), 1u);
  const Hands& seen = log_.made[0].hands[0];
  ASSERT_TRUE(seen.left.has_value());
  EXPECT_FALSE(seen.right.has_value());
  EXPECT_EQ(seen.left->landmarks_px[8], Eigen::Vector3d(100, 200, -3));
  EXPECT_TRUE(seen.left->tracked);
}

TEST(FrameProcessor, ABackEndThatCannotBeMadeFailsAtCreate) {
  int resets = 0;
  auto processor = FrameProcessor::Create(
      std::make_unique<ScriptedRegressor>(std::vector<std::vector<PersonEstimate>>{}, &resets),
      []() -> StatusOr<std::unique_ptr<PoseBackEnd>> {
        return InvalidArgumentError("bad tracker options");
      });
  ASSERT_FALSE(processor.ok());
  EXPECT_EQ(processor.status().code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(FrameProcessor::Create(nullptr, RecordingFactory(nullptr)).ok());
}

}  // namespace
}  // namespace vnect
