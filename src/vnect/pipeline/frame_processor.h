#pragma once

#include <cstdint>
#include <map>
#include <memory>

#include "vnect/core/parallel_runner.h"
#include "vnect/core/status.h"
#include "vnect/output/frame_result.h"
#include "vnect/pipeline/pose_back_end.h"
#include "vnect/regressor/pose_regressor.h"

namespace vnect {

// The CNN and every person's back end on one frame, with the tracking states (paper §4.1;
// docs/architecture.md, "People and tracks"). It owns the regressor and one back end per track id
// the regressor gives, made when the id first appears. Per person: a frame where their back end
// fits them is kDetected when the regressor (re)found them by a full-image detection, else
// kTracked; a tracked person absent from a frame is lost: their back end is reset (its filters and
// warm start would otherwise pull the pose after their return towards the one before; the
// skeleton, calibrated or not, is kept) and a loss is counted. An id the regressor marks
// new_person (its previous holder gone for good) starts again with a new back end. People are
// independent: their network passes and back ends run side by side on the workers of the
// ParallelRunner the pipeline gives, if any. Thread-free and thread-compatible: the pipeline calls
// it from one thread.
class FrameProcessor {
 public:
  // Makes one back end at once, so that a bad back-end option fails before the first frame; it
  // also gives the camera and the skeleton a new person starts with.
  static StatusOr<std::unique_ptr<FrameProcessor>> Create(std::unique_ptr<PoseRegressor> regressor,
                                                          BackEndFactory make_back_end);

  // Fills `result` from `result.frame`: the people in view with their poses and skeletons, the
  // new person's skeleton, the camera, and the regressor's and back ends' times. A regressor that
  // gives one track id twice in a frame is an internal error. Estimate, Refine, then Fit.
  Status Process(FrameResult& result);
  // The same, with the people's work spread over `runner`'s workers.
  Status Process(FrameResult& result, ParallelRunner& runner);

  // The three stages of Process, which touch disjoint state (the regressor's first stage; its
  // refinement, the hand path: PoseRegressor::Refine; the tracks and their back ends), so that a
  // pipeline may run each on its own thread, frames in order in each: the body networks of frame
  // t + 2 while the hands of t + 1 are found and t is fitted. Estimate fills the people's track
  // ids and estimates and the regressor's time; Refine completes the estimates (hands) and adds
  // its time to the regressor's, with the hands' time (nothing for a one-stage regressor).
  Status Estimate(FrameResult& result, ParallelRunner& runner);
  Status Refine(FrameResult& result, ParallelRunner& runner);
  // Fits the people Estimate found: their poses and skeletons, the new person's skeleton, the
  // camera, the back ends' time, and the losses.
  Status Fit(FrameResult& result, ParallelRunner& runner);

  // Forgets everyone: the regressor searches the whole image again and every track and its back
  // end are dropped, so whoever is found next starts afresh with the default skeleton. Not while
  // either half runs.
  void Reset();

  // Times a person with a skeleton was lost, since Create; Fit's state.
  int64_t losses() const { return losses_; }
  const PoseRegressor& regressor() const { return *regressor_; }

 private:
  struct Track {
    std::unique_ptr<PoseBackEnd> back_end;
    std::shared_ptr<const Skeleton> skeleton;  // The back end's, as last handed out.
    bool tracking = false;                     // Their last frame had a skeleton.
  };

  FrameProcessor(std::unique_ptr<PoseRegressor> regressor, BackEndFactory make_back_end,
                 std::unique_ptr<PoseBackEnd> first_back_end);

  // The track of `id`, made (with a new back end) if it is new or names a new person.
  StatusOr<Track*> TrackFor(int id, bool new_person);
  // Runs the person's back end on their estimate; sets `back_end_us` to its time.
  static Status FitPerson(const Frame& frame, Track& track, PersonResult& person,
                          int64_t& back_end_us);
  // Loses every tracking track that is not among `people`.
  void LoseAbsent(const std::vector<PersonResult>& people);

  std::unique_ptr<PoseRegressor> regressor_;
  BackEndFactory make_back_end_;
  std::unique_ptr<PoseBackEnd> unused_back_end_;  // Made by Create; the first new track takes it.
  std::shared_ptr<const Skeleton> new_person_skeleton_;
  std::shared_ptr<const PinholeCamera> camera_;
  std::map<int, Track> tracks_;
  int64_t losses_ = 0;
};

}  // namespace vnect
