#include "vnect/pipeline/pipeline.h"

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/geometry/floor_frame.h"
#include "vnect/io/bvh_reader.h"
#include "vnect/io/pose_jsonl.h"
#include "vnect/output/run_outputs.h"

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
  StatusOr<std::vector<PersonEstimate>> Process(const cv::Mat& bgr, int64_t timestamp_us) override {
    if (bgr.empty()) return InvalidArgumentError("empty image");
    if (fail_at_timestamp_us >= 0 && timestamp_us == fail_at_timestamp_us) {
      return InternalError("the network failed");
    }
    if (throw_at_timestamp_us >= 0 && timestamp_us == throw_at_timestamp_us) {
      throw std::runtime_error("cv::Exception from deep inside");
    }
    if (delay_.count() > 0) std::this_thread::sleep_for(delay_);
    std::vector<PersonEstimate> people;
    if (bgr.at<cv::Vec3b>(0, 0)[0] == 0) return people;
    PersonEstimate& person = people.emplace_back();
    for (auto& kp : person.keypoints_2d) kp = {Eigen::Vector2d(4, 4), 0.9};
    person.box = BoundingBox{1, 1, 7, 7};
    return people;
  }
  void Reset() override {}
  std::string name() const override { return "fake"; }

  int64_t fail_at_timestamp_us = -1;
  int64_t throw_at_timestamp_us = -1;

 private:
  std::chrono::microseconds delay_;
};

// A regressor in two stages, as the hand path makes one: its refinement marks each person's box
// with the frame's timestamp (x_min = timestamp / 1000) and notes the thread it ran on.
class FakeRefiningRegressor : public FakeRegressor {
 public:
  bool refines() const override { return true; }
  StatusOr<std::vector<PersonEstimate>> ProcessUnrefined(const cv::Mat& bgr, int64_t timestamp_us,
                                                         ParallelRunner&) override {
    first_stage_thread = std::this_thread::get_id();
    return Process(bgr, timestamp_us);
  }
  Status Refine(const cv::Mat&, int64_t timestamp_us, std::vector<PersonEstimate>& people,
                ParallelRunner&) override {
    refine_thread = std::this_thread::get_id();
    for (PersonEstimate& person : people) person.box.x_min = timestamp_us / 1000.0;
    return OkStatus();
  }
  std::optional<int64_t> last_hands_us() const override { return 5; }

  std::thread::id first_stage_thread, refine_thread;
};

// Records what it was given; every pose it returns is kTracked.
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
    pose.state = TrackingState::kTracked;
    pose.root_mm = Eigen::Vector3d(0, 0, 3000);
    for (auto& q : pose.joint_rotations) q.setIdentity();
    return pose;
  }
  void Reset() override { ++log_->resets; }
  const Skeleton& skeleton() const override { return skeleton_; }
  const PinholeCamera& camera() const override { return camera_; }

 private:
  Log* log_;
  Skeleton skeleton_ = *Skeleton::Default(1600.0);
  PinholeCamera camera_{10, 10, 4, 4, 8, 8};
};

// A sink that hands each frame to a function; `finished` counts Finish() calls.
class CallbackSink : public FrameSink {
 public:
  explicit CallbackSink(std::function<Status(const FrameResult&)> write = nullptr)
      : write_(std::move(write)) {}
  Status Write(const FrameResult& result) override {
    return write_ ? write_(result) : OkStatus();
  }
  Status Finish() override {
    ++finished;
    return OkStatus();
  }
  int finished = 0;

 private:
  std::function<Status(const FrameResult&)> write_;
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
    if (next_ >= static_cast<int64_t>(person_.size())) {
      // A live source that stops delivering is a loss (FrameSource::Next); here the user stopped it.
      if (captures_live()) Cancel();
      return false;
    }
    bgr = FrameShowing(person_[next_++]);
    return true;
  }
  StatusOr<bool> Skip() override { return ++next_ <= static_cast<int64_t>(person_.size()); }

 private:
  std::vector<bool> person_;
  int64_t next_ = 0;
};

std::unique_ptr<FrameProcessor> MakeProcessor(std::unique_ptr<FakeRegressor> regressor,
                                              FakeBackEnd::Log* log) {
  auto processor = FrameProcessor::Create(
      std::move(regressor), [log]() -> StatusOr<std::unique_ptr<PoseBackEnd>> {
        return std::unique_ptr<PoseBackEnd>(std::make_unique<FakeBackEnd>(log));
      });
  CHECK(processor.ok()) << processor.status().ToString();
  return std::move(processor).value();
}

std::unique_ptr<Pipeline> MakePipeline(std::unique_ptr<FakeRegressor> regressor,
                                       FakeBackEnd::Log* log, PipelineOptions options = {}) {
  auto pipeline = Pipeline::Create(options, MakeProcessor(std::move(regressor), log));
  CHECK(pipeline.ok()) << pipeline.status().ToString();
  return std::move(pipeline).value();
}

// What the processor made of each frame reaches the sink, in order, and the summary counts it
// (the tracking states themselves are the processor's: frame_processor_test.cc).
TEST(Pipeline, FileSourceGivesEveryFrameInOrderWithItsPeople) {
  // A person in view, gone for frames 10–14, back from 15 on.
  std::vector<bool> person(30, true);
  for (int i = 10; i < 15; ++i) person[i] = false;
  FakeSource source(person, /*live=*/false);
  FakeBackEnd::Log log;
  auto pipeline = MakePipeline(std::make_unique<FakeRegressor>(), &log);

  std::vector<FrameResult> seen;
  CallbackSink sink([&](const FrameResult& r) {
    seen.push_back(r);
    return OkStatus();
  });
  PipelineSummary summary;
  Status status = pipeline->Run(source, sink, nullptr, &summary);
  ASSERT_TRUE(status.ok()) << status.ToString();
  EXPECT_EQ(sink.finished, 1);

  ASSERT_EQ(seen.size(), 30u);
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(seen[i].frame.index, i);
    EXPECT_EQ(seen[i].frame.timestamp_us, i * 40000);
    EXPECT_NE(seen[i].camera, nullptr);
    EXPECT_NE(seen[i].new_person_skeleton, nullptr);
    if (!person[i]) {
      EXPECT_TRUE(seen[i].people.empty()) << i;
    } else {
      ASSERT_EQ(seen[i].people.size(), 1u) << i;
      EXPECT_EQ(seen[i].people[0].pose.frame, i);
      EXPECT_EQ(seen[i].people[0].pose.state, TrackingState::kTracked) << i;
    }
  }
  // The back end saw only frames with a person and was reset at the loss.
  EXPECT_EQ(log.frames.size(), 25u);
  EXPECT_EQ(log.resets, 1);

  EXPECT_EQ(summary.frames, 30);
  EXPECT_EQ(summary.tracked_frames, 25);
  EXPECT_EQ(summary.dropped_frames, 0);
  EXPECT_EQ(summary.losses, 1);
  EXPECT_EQ(summary.regressor.count(), 30u);
  EXPECT_EQ(summary.back_end.count(), 25u);
  EXPECT_NE(summary.Report().find("tracked 25"), std::string::npos) << summary.Report();
}

// The summary's floor line is the first person's (in the regressor's order) whose floor is known.
TEST(PipelineSummary, ReportsTheFirstKnownFloorOfAFrame) {
  FrameResult result;
  result.frame.index = 3;
  for (const GroundState state : {GroundState::kEstimating, GroundState::kGiven}) {
    PersonResult person;
    person.pose.state = TrackingState::kTracked;
    person.pose.ground = GroundEstimate{state, ToePlaneFromCameraPose(1400.0, 10.0).value()};
    result.people.push_back(person);
  }
  PipelineSummary summary;
  summary.NotePeople(result);
  EXPECT_NE(summary.Report().find("floor: given: the camera 1400 mm above it"), std::string::npos)
      << summary.Report();
}

// A skeleton whose height changed during the run (--height-from-floor, a streaming calibration)
// is reported with the height it started with; an unchanged one is not.
TEST(PipelineSummary, ReportsASkeletonHeightThatChanged) {
  const auto frame_with = [](int64_t index, double height_mm) {
    FrameResult result;
    result.frame.index = index;
    PersonResult person;
    person.pose.state = TrackingState::kTracked;
    person.skeleton = std::make_shared<const Skeleton>(Skeleton::Default(height_mm).value());
    result.people.push_back(person);
    return result;
  };
  PipelineSummary summary;
  summary.NotePeople(frame_with(0, 1700.0));
  EXPECT_EQ(summary.Report().find("skeleton:"), std::string::npos) << summary.Report();
  summary.NotePeople(frame_with(1, 1612.0));
  EXPECT_NE(summary.Report().find("skeleton: 1612 mm tall (1700 mm at the start)"), std::string::npos)
      << summary.Report();
}

// The refinement of frame t runs on a thread of its own, beside the first stage of t + 1, and
// every frame reaches the sink refined, in order, with the hands' time.
TEST(Pipeline, ARefiningRegressorsSecondStageRunsOnItsOwnThread) {
  std::vector<bool> person(20, true);
  person[7] = false;
  FakeSource source(person, /*live=*/false);
  FakeBackEnd::Log log;
  auto regressor = std::make_unique<FakeRefiningRegressor>();
  FakeRefiningRegressor* fake = regressor.get();
  auto pipeline = MakePipeline(std::move(regressor), &log);
  std::vector<FrameResult> seen;
  CallbackSink sink([&](const FrameResult& r) {
    seen.push_back(r);
    return OkStatus();
  });
  PipelineSummary summary;
  ASSERT_TRUE(pipeline->Run(source, sink, nullptr, &summary).ok());
  ASSERT_EQ(seen.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(seen[i].frame.index, i);
    EXPECT_TRUE(seen[i].hand_path);
    EXPECT_EQ(seen[i].times.hands_us, 5);
    if (!person[i]) continue;
    ASSERT_EQ(seen[i].people.size(), 1u) << i;
    EXPECT_EQ(seen[i].people[0].estimate.box.x_min, seen[i].frame.timestamp_us / 1000.0) << i;
  }
  EXPECT_NE(fake->first_stage_thread, std::thread::id());
  EXPECT_NE(fake->refine_thread, std::thread::id());
  EXPECT_NE(fake->first_stage_thread, fake->refine_thread);
  EXPECT_EQ(summary.hands.count(), 20u);
}

TEST(Pipeline, SlowFileConsumerLosesNothing) {
  FakeSource source(std::vector<bool>(40, true), /*live=*/false);
  FakeBackEnd::Log log;
  auto pipeline =
      MakePipeline(std::make_unique<FakeRegressor>(std::chrono::microseconds(2000)), &log);
  PipelineSummary summary;
  int64_t expected = 0;
  bool in_order = true;
  CallbackSink sink([&](const FrameResult& r) {
    in_order &= r.frame.index == expected++;
    return OkStatus();
  });
  ASSERT_TRUE(pipeline->Run(source, sink, nullptr, &summary).ok());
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
  CallbackSink sink([&](const FrameResult& r) {
    indices.push_back(r.frame.index);
    return OkStatus();
  });
  ASSERT_TRUE(pipeline->Run(source, sink, nullptr, &summary).ok());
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
  CallbackSink sink([&](const FrameResult& r) {
    return r.frame.index == 5 ? UnavailableError("disk full") : OkStatus();
  });
  Status status = pipeline->Run(source, sink, nullptr, &summary);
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
  CallbackSink sink;
  Status status = pipeline->Run(source, sink, nullptr, &summary);
  EXPECT_EQ(status.code(), StatusCode::kInternal);
  EXPECT_NE(status.message().find("frame 7"), std::string::npos) << status.ToString();
  EXPECT_EQ(summary.frames, 7);
  EXPECT_EQ(sink.finished, 1) << "the outputs hold the 7 frames done";
}

TEST(Pipeline, RequestStopEndsTheRunCleanly) {
  FakeSource source(std::vector<bool>(1000, true), /*live=*/false);
  FakeBackEnd::Log log;
  auto pipeline = MakePipeline(std::make_unique<FakeRegressor>(), &log);
  PipelineSummary summary;
  CallbackSink sink([&](const FrameResult& r) {
    if (r.frame.index == 10) pipeline->RequestStop();
    return OkStatus();
  });
  Status status = pipeline->Run(source, sink, nullptr, &summary);
  EXPECT_TRUE(status.ok()) << status.ToString();
  EXPECT_GE(summary.frames, 11);
  EXPECT_LT(summary.frames, 1000);
}

TEST(Pipeline, ObserverSeesTheSinksTimeAndTheLatency) {
  FakeSource source(std::vector<bool>(5, true), /*live=*/false);
  FakeBackEnd::Log log;
  auto pipeline = MakePipeline(std::make_unique<FakeRegressor>(), &log);
  CallbackSink sink([](const FrameResult&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return OkStatus();
  });
  int observed = 0;
  PipelineSummary summary;
  ASSERT_TRUE(pipeline
                  ->Run(source, sink,
                        [&](const FrameResult& r, const PipelineSummary& so_far) {
                          ++observed;
                          EXPECT_EQ(so_far.frames, observed);
                          EXPECT_GE(r.times.sink_us, 2000);
                          EXPECT_GE(r.times.latency_us, r.times.sink_us);
                        },
                        &summary)
                  .ok());
  EXPECT_EQ(observed, 5);
  EXPECT_GE(summary.sink.QuantileMicros(0.5), 2000);
}

// A stage that throws (here the CNN stage at frame 7) ends the run with an error naming the frame
// and what was thrown, not std::terminate; the outputs are finished with the 7 frames done.
TEST(Pipeline, StageThatThrowsEndsTheRunWithAnErrorAndFinishedOutputs) {
  namespace fs = std::filesystem;
  const fs::path dir = testing::FreshTempDir("pipeline_test", "throws");
  FakeSource source(std::vector<bool>(20, true), /*live=*/false);
  FakeBackEnd::Log log;
  auto regressor = std::make_unique<FakeRegressor>();
  regressor->throw_at_timestamp_us = 7 * 40000;
  auto pipeline = MakePipeline(std::move(regressor), &log);
  RunOutputsOptions outputs;
  outputs.json_path = (dir / "poses.jsonl").string();
  outputs.bvh_path = (dir / "motion.bvh").string();
  auto sinks = OpenRunOutputs(outputs, StreamInfo{.fps = 25.0, .frame_size = cv::Size(8, 8)});
  ASSERT_TRUE(sinks.ok()) << sinks.status().ToString();
  PipelineSummary summary;
  Status status = pipeline->Run(source, **sinks, nullptr, &summary);
  EXPECT_EQ(status.code(), StatusCode::kInternal);
  EXPECT_NE(status.message().find("frame 7"), std::string::npos) << status.ToString();
  EXPECT_NE(status.message().find("cv::Exception from deep inside"), std::string::npos)
      << status.ToString();
  EXPECT_EQ(summary.frames, 7);

  EXPECT_EQ((*sinks)->files().size(), 2u);
  auto poses = ReadPoses(outputs.json_path);
  ASSERT_TRUE(poses.ok()) << poses.status().ToString();
  EXPECT_EQ(poses->size(), 7u);
  auto bvh = ReadBvh(outputs.bvh_path);
  ASSERT_TRUE(bvh.ok()) << bvh.status().ToString();
  EXPECT_EQ(bvh->num_frames(), 7);
  fs::remove_all(dir);
}

TEST(Pipeline, SinkThatThrowsEndsTheRunWithAnError) {
  FakeSource source(std::vector<bool>(20, true), /*live=*/false);
  FakeBackEnd::Log log;
  auto pipeline = MakePipeline(std::make_unique<FakeRegressor>(), &log);
  CallbackSink sink([](const FrameResult& r) -> Status {
    if (r.frame.index == 3) throw std::out_of_range("vector::at");
    return OkStatus();
  });
  PipelineSummary summary;
  Status status = pipeline->Run(source, sink, nullptr, &summary);
  EXPECT_EQ(status.code(), StatusCode::kInternal);
  EXPECT_NE(status.message().find("writing frame 3"), std::string::npos) << status.ToString();
  EXPECT_NE(status.message().find("vector::at"), std::string::npos) << status.ToString();
  EXPECT_EQ(summary.frames, 3);
}

TEST(PipelineOptions, RejectsEmptyQueues) {
  PipelineOptions options;
  options.frame_queue_capacity = 0;
  EXPECT_FALSE(options.Validate().ok());
  FakeBackEnd::Log log;
  EXPECT_FALSE(Pipeline::Create(options, MakeProcessor(std::make_unique<FakeRegressor>(), &log)).ok());
  EXPECT_FALSE(Pipeline::Create(PipelineOptions(), nullptr).ok());
}

}  // namespace
}  // namespace vnect
