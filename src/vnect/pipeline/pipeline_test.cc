#include "vnect/pipeline/pipeline.h"

#include <chrono>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace vnect {
namespace {

// Frames whose first pixel's blue value says whether a person is "in view" (non-zero) or not.
cv::Mat FrameShowing(bool person) {
  return cv::Mat(8, 8, CV_8UC3, person ? cv::Scalar(200, 0, 0) : cv::Scalar(0, 0, 0));
}

// A regressor that finds a person exactly when FrameShowing(true) made the frame.
class FakeRegressor : public PoseRegressor {
 public:
  explicit FakeRegressor(std::chrono::microseconds delay = {}) : delay_(delay) {}
  StatusOr<PoseEstimate> Process(const cv::Mat& bgr, int64_t timestamp_us) override {
    if (bgr.empty()) return InvalidArgumentError("empty image");
    if (fail_at_timestamp_us >= 0 && timestamp_us == fail_at_timestamp_us) {
      return InternalError("the network failed");
    }
    if (delay_.count() > 0) std::this_thread::sleep_for(delay_);
    PoseEstimate estimate;
    estimate.detected = bgr.at<cv::Vec3b>(0, 0)[0] > 0;
    for (auto& kp : estimate.keypoints_2d) kp = {Eigen::Vector2d(4, 4), 0.9};
    estimate.box = BoundingBox{1, 1, 7, 7};
    return estimate;
  }
  void Reset() override {}
  std::string name() const override { return "fake"; }

  int64_t fail_at_timestamp_us = -1;

 private:
  std::chrono::microseconds delay_;
};

// Records what it was given; reports kDetected on its first frame after a reset.
class FakeBackEnd : public PoseBackEnd {
 public:
  struct Log {
    std::vector<int64_t> frames;
    int resets = 0;
  };
  explicit FakeBackEnd(Log* log) : log_(log) {}
  StatusOr<SkeletonPose> Process(const Observation& observation) override {
    log_->frames.push_back(observation.frame);
    SkeletonPose pose;
    pose.frame = observation.frame;
    pose.timestamp_us = observation.timestamp_us;
    pose.state = fresh_ ? TrackingState::kDetected : TrackingState::kTracked;
    fresh_ = false;
    return pose;
  }
  void Reset() override {
    ++log_->resets;
    fresh_ = true;
  }

 private:
  Log* log_;
  bool fresh_ = true;
};

// A source of generated frames; `live` makes it behave like a camera (never waits for anyone).
class FakeSource : public FrameSource {
 public:
  FakeSource(std::vector<bool> person, bool live)
      : FrameSource(live ? InputKind::kCamera : InputKind::kImageFolder, "fake", {}),
        person_(std::move(person)) {
    fps_ = 25.0;
    frame_size_ = cv::Size(8, 8);
  }
  int64_t decoded() const { return next_; }

 protected:
  StatusOr<bool> Decode(cv::Mat& bgr, std::optional<int64_t>&) override {
    if (next_ >= static_cast<int64_t>(person_.size())) return false;
    bgr = FrameShowing(person_[next_++]);
    return true;
  }
  StatusOr<bool> Skip() override { return ++next_ <= static_cast<int64_t>(person_.size()); }

 private:
  std::vector<bool> person_;
  int64_t next_ = 0;
};

std::unique_ptr<Pipeline> MakePipeline(std::unique_ptr<FakeRegressor> regressor,
                                       FakeBackEnd::Log* log, PipelineOptions options = {}) {
  auto pipeline = Pipeline::Create(options, std::move(regressor),
                                   std::make_unique<FakeBackEnd>(log));
  CHECK(pipeline.ok()) << pipeline.status().ToString();
  return std::move(pipeline).value();
}

TEST(Pipeline, FileSourceGivesEveryFrameInOrderWithTrackingStates) {
  // A person in view, gone for frames 10–14, back from 15 on.
  std::vector<bool> person(30, true);
  for (int i = 10; i < 15; ++i) person[i] = false;
  FakeSource source(person, /*live=*/false);
  FakeBackEnd::Log log;
  auto pipeline = MakePipeline(std::make_unique<FakeRegressor>(), &log);

  std::vector<FrameResult> seen;
  PipelineSummary summary;
  Status status = pipeline->Run(
      source, [&](const FrameResult& r) { seen.push_back(r); return OkStatus(); }, &summary);
  ASSERT_TRUE(status.ok()) << status.ToString();

  ASSERT_EQ(seen.size(), 30u);
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(seen[i].frame.index, i);
    EXPECT_EQ(seen[i].pose.frame, i);
    EXPECT_EQ(seen[i].pose.timestamp_us, i * 40000);
    if (!person[i]) {
      EXPECT_EQ(seen[i].pose.state, TrackingState::kUntracked) << i;
      EXPECT_FALSE(seen[i].pose.keypoints_2d.has_value()) << "no invented skeleton";
    } else {
      EXPECT_NE(seen[i].pose.state, TrackingState::kUntracked) << i;
      ASSERT_TRUE(seen[i].pose.keypoints_2d.has_value());
      ASSERT_TRUE(seen[i].pose.box.has_value());
    }
  }
  // The back end saw only frames with a person; it was reset once, at the loss, so the first
  // frame after the person returned re-initialised it.
  EXPECT_EQ(log.frames.size(), 25u);
  EXPECT_EQ(log.resets, 1);
  EXPECT_EQ(seen[0].pose.state, TrackingState::kDetected);
  EXPECT_EQ(seen[9].pose.state, TrackingState::kTracked);
  EXPECT_EQ(seen[15].pose.state, TrackingState::kDetected);
  EXPECT_EQ(seen[16].pose.state, TrackingState::kTracked);

  EXPECT_EQ(summary.frames, 30);
  EXPECT_EQ(summary.tracked_frames, 25);
  EXPECT_EQ(summary.dropped_frames, 0);
  EXPECT_EQ(summary.losses, 1);
  EXPECT_EQ(summary.regressor.count(), 30u);
  EXPECT_EQ(summary.back_end.count(), 25u);
  EXPECT_NE(summary.Report().find("tracked 25"), std::string::npos) << summary.Report();
}

TEST(Pipeline, SlowFileConsumerLosesNothing) {
  FakeSource source(std::vector<bool>(40, true), /*live=*/false);
  FakeBackEnd::Log log;
  auto pipeline =
      MakePipeline(std::make_unique<FakeRegressor>(std::chrono::microseconds(2000)), &log);
  PipelineSummary summary;
  int64_t expected = 0;
  bool in_order = true;
  ASSERT_TRUE(pipeline
                  ->Run(source,
                        [&](const FrameResult& r) {
                          in_order &= r.frame.index == expected++;
                          return OkStatus();
                        },
                        &summary)
                  .ok());
  EXPECT_TRUE(in_order);
  EXPECT_EQ(summary.frames, 40);
  EXPECT_EQ(summary.dropped_frames, 0);
}

TEST(Pipeline, LiveSourceDropsFramesInsteadOfQueueing) {
  // The camera produces frames as fast as it can; the CNN takes 3 ms per frame.
  FakeSource source(std::vector<bool>(400, true), /*live=*/true);
  FakeBackEnd::Log log;
  PipelineOptions options;
  options.frame_queue_capacity = 1;
  auto pipeline =
      MakePipeline(std::make_unique<FakeRegressor>(std::chrono::microseconds(3000)), &log, options);
  std::vector<int64_t> indices;
  PipelineSummary summary;
  ASSERT_TRUE(pipeline
                  ->Run(source,
                        [&](const FrameResult& r) {
                          indices.push_back(r.frame.index);
                          return OkStatus();
                        },
                        &summary)
                  .ok());
  EXPECT_GT(summary.dropped_frames, 0);
  EXPECT_LT(summary.frames, 400);
  // Every decoded frame was either processed or counted as dropped (at most the queues' worth
  // of frames in flight at the end, which are processed too).
  EXPECT_EQ(summary.frames + summary.dropped_frames, source.decoded());
  for (size_t i = 1; i < indices.size(); ++i) EXPECT_GT(indices[i], indices[i - 1]);
}

TEST(Pipeline, SinkErrorStopsTheRun) {
  FakeSource source(std::vector<bool>(100, true), /*live=*/false);
  FakeBackEnd::Log log;
  auto pipeline = MakePipeline(std::make_unique<FakeRegressor>(), &log);
  PipelineSummary summary;
  Status status = pipeline->Run(
      source,
      [&](const FrameResult& r) {
        return r.frame.index == 5 ? UnavailableError("disk full") : OkStatus();
      },
      &summary);
  EXPECT_EQ(status.code(), StatusCode::kUnavailable);
  EXPECT_EQ(summary.frames, 5);
  EXPECT_LT(source.decoded(), 100) << "decoding stopped too";
}

TEST(Pipeline, RegressorErrorIsReturnedWithTheFrame) {
  FakeSource source(std::vector<bool>(20, true), /*live=*/false);
  FakeBackEnd::Log log;
  auto regressor = std::make_unique<FakeRegressor>();
  regressor->fail_at_timestamp_us = 7 * 40000;
  auto pipeline = MakePipeline(std::move(regressor), &log);
  PipelineSummary summary;
  Status status = pipeline->Run(source, [](const FrameResult&) { return OkStatus(); }, &summary);
  EXPECT_EQ(status.code(), StatusCode::kInternal);
  EXPECT_NE(status.message().find("frame 7"), std::string::npos) << status.ToString();
  EXPECT_EQ(summary.frames, 7);
}

TEST(Pipeline, RequestStopEndsTheRunCleanly) {
  FakeSource source(std::vector<bool>(1000, true), /*live=*/false);
  FakeBackEnd::Log log;
  auto pipeline = MakePipeline(std::make_unique<FakeRegressor>(), &log);
  PipelineSummary summary;
  Status status = pipeline->Run(
      source,
      [&](const FrameResult& r) {
        if (r.frame.index == 10) pipeline->RequestStop();
        return OkStatus();
      },
      &summary);
  EXPECT_TRUE(status.ok()) << status.ToString();
  EXPECT_GE(summary.frames, 11);
  EXPECT_LT(summary.frames, 1000);
}

TEST(PipelineOptions, RejectsEmptyQueues) {
  PipelineOptions options;
  options.frame_queue_capacity = 0;
  EXPECT_FALSE(options.Validate().ok());
  FakeBackEnd::Log log;
  EXPECT_FALSE(
      Pipeline::Create(options, std::make_unique<FakeRegressor>(), std::make_unique<FakeBackEnd>(&log))
          .ok());
}

}  // namespace
}  // namespace vnect
