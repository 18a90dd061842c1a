#include "vnect/pipeline/frame_processor.h"

#include <algorithm>
#include <string>
#include <utility>

#include "vnect/core/stopwatch.h"

namespace vnect {
namespace {

// The skeleton `back_end` holds, as a shared object that is new only when it changed.
std::shared_ptr<const Skeleton> SharedSkeleton(const PoseBackEnd& back_end,
                                               std::shared_ptr<const Skeleton> previous) {
  const Skeleton& current = back_end.skeleton();
  if (previous == nullptr || previous->rest_offsets() != current.rest_offsets()) {
    return std::make_shared<const Skeleton>(current);
  }
  return previous;
}

}  // namespace

StatusOr<std::unique_ptr<FrameProcessor>> FrameProcessor::Create(
    std::unique_ptr<PoseRegressor> regressor, BackEndFactory make_back_end) {
  if (regressor == nullptr || !make_back_end) {
    return InvalidArgumentError("FrameProcessor needs a regressor and a back-end factory");
  }
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<PoseBackEnd> first_back_end, make_back_end());
  if (first_back_end == nullptr) return InvalidArgumentError("the back-end factory gave nothing");
  return std::unique_ptr<FrameProcessor>(
      new FrameProcessor(std::move(regressor), std::move(make_back_end), std::move(first_back_end)));
}

FrameProcessor::FrameProcessor(std::unique_ptr<PoseRegressor> regressor,
                               BackEndFactory make_back_end,
                               std::unique_ptr<PoseBackEnd> first_back_end)
    : regressor_(std::move(regressor)),
      make_back_end_(std::move(make_back_end)),
      unused_back_end_(std::move(first_back_end)),
      new_person_skeleton_(SharedSkeleton(*unused_back_end_, nullptr)),
      camera_(std::make_shared<const PinholeCamera>(unused_back_end_->camera())) {}

Status FrameProcessor::Process(FrameResult& result) {
  SequentialRunner sequential;
  return Process(result, sequential);
}

Status FrameProcessor::Process(FrameResult& result, ParallelRunner& runner) {
  VNECT_RETURN_IF_ERROR(Estimate(result, runner));
  VNECT_RETURN_IF_ERROR(Refine(result, runner));
  return Fit(result, runner);
}

Status FrameProcessor::Estimate(FrameResult& result, ParallelRunner& runner) {
  const Frame& frame = result.frame;
  Stopwatch watch;
  VNECT_ASSIGN_OR_RETURN(std::vector<PersonEstimate> estimates,
                         regressor_->ProcessUnrefined(frame.bgr, frame.timestamp_us, runner));
  result.times.regressor_us = watch.ElapsedMicros();
  result.people.clear();
  result.people.reserve(estimates.size());
  for (PersonEstimate& estimate : estimates) {
    const int id = estimate.track_id;
    if (std::any_of(result.people.begin(), result.people.end(),
                    [id](const PersonResult& p) { return p.track_id == id; })) {
      return InternalError(regressor_->name() + " gave track id " + std::to_string(id) +
                           " to two people in one frame");
    }
    PersonResult& person = result.people.emplace_back();
    person.track_id = id;
    person.estimate = std::move(estimate);
  }
  return OkStatus();
}

Status FrameProcessor::Refine(FrameResult& result, ParallelRunner& runner) {
  if (!regressor_->refines()) return OkStatus();
  std::vector<PersonEstimate> estimates;
  estimates.reserve(result.people.size());
  for (PersonResult& person : result.people) estimates.push_back(std::move(person.estimate));
  Stopwatch watch;
  const Status refined =
      regressor_->Refine(result.frame.bgr, result.frame.timestamp_us, estimates, runner);
  result.times.regressor_us += watch.ElapsedMicros();
  VNECT_RETURN_IF_ERROR(refined);
  if (estimates.size() != result.people.size()) {
    return InternalError(regressor_->name() + " changed the number of people when refining");
  }
  for (size_t i = 0; i < estimates.size(); ++i) result.people[i].estimate = std::move(estimates[i]);
  const std::optional<int64_t> hands_us = regressor_->last_hands_us();
  result.hand_path = hands_us.has_value();
  result.times.hands_us = hands_us.value_or(0);
  return OkStatus();
}

Status FrameProcessor::Fit(FrameResult& result, ParallelRunner& runner) {
  std::vector<Track*> tracks;
  tracks.reserve(result.people.size());
  for (const PersonResult& person : result.people) {
    VNECT_ASSIGN_OR_RETURN(tracks.emplace_back(),
                           TrackFor(person.track_id, person.estimate.new_person));
  }
  // Each person's back end touches only their track and result: side by side.
  const int n = static_cast<int>(tracks.size());
  std::vector<Status> fits(n);
  std::vector<int64_t> fit_us(n, 0);
  runner.Run(n, [&](int i, int) {
    fits[i] = FitPerson(result.frame, *tracks[i], result.people[i], fit_us[i]);
  });
  result.times.back_end_us = 0;
  for (int i = 0; i < n; ++i) {
    VNECT_RETURN_IF_ERROR(fits[i]);
    result.times.back_end_us += fit_us[i];
  }
  LoseAbsent(result.people);
  result.new_person_skeleton = new_person_skeleton_;
  result.camera = camera_;
  return OkStatus();
}

StatusOr<FrameProcessor::Track*> FrameProcessor::TrackFor(int id, bool new_person) {
  auto it = tracks_.find(id);
  if (it != tracks_.end() && !new_person) return &it->second;
  Track track;
  if (unused_back_end_ != nullptr) {
    track.back_end = std::move(unused_back_end_);
  } else {
    VNECT_ASSIGN_OR_RETURN(track.back_end, make_back_end_());
    if (track.back_end == nullptr) return InternalError("the back-end factory gave nothing");
  }
  Track& made = tracks_[id];
  made = std::move(track);
  return &made;
}

Status FrameProcessor::FitPerson(const Frame& frame, Track& track, PersonResult& person,
                                 int64_t& back_end_us) {
  const PersonEstimate& estimate = person.estimate;
  Observation observation;
  observation.frame = frame.index;
  observation.timestamp_us = frame.timestamp_us;
  observation.image_size = Eigen::Vector2i(frame.bgr.cols, frame.bgr.rows);
  observation.keypoints_2d = estimate.keypoints_2d;
  observation.joints_3d_mm = estimate.joints_3d_mm;
  observation.hands = estimate.hands;
  Stopwatch watch;
  VNECT_ASSIGN_OR_RETURN(person.pose, track.back_end->Process(observation));
  back_end_us = watch.ElapsedMicros();
  SkeletonPose& pose = person.pose;
  pose.frame = frame.index;
  pose.timestamp_us = frame.timestamp_us;
  if (!pose.keypoints_2d) pose.keypoints_2d = estimate.keypoints_2d;
  if (!pose.box) pose.box = estimate.box;
  track.tracking = pose.state != TrackingState::kUntracked;
  if (track.tracking && estimate.from_detector) pose.state = TrackingState::kDetected;
  track.skeleton = SharedSkeleton(*track.back_end, track.skeleton);
  person.skeleton = track.skeleton;
  return OkStatus();
}

void FrameProcessor::LoseAbsent(const std::vector<PersonResult>& people) {
  for (auto& [id, track] : tracks_) {
    if (!track.tracking) continue;
    const bool present = std::any_of(people.begin(), people.end(),
                                     [id = id](const PersonResult& p) { return p.track_id == id; });
    if (present) continue;
    track.back_end->Reset();
    track.tracking = false;
    ++losses_;
  }
}

void FrameProcessor::Reset() {
  regressor_->Reset();
  tracks_.clear();
}

}  // namespace vnect
