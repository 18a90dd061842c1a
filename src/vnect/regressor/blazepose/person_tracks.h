#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vnect/core/status.h"

namespace vnect::blazepose {

// How several people are told apart and kept apart (docs/architecture.md, "People and tracks").
struct PersonTrackOptions {
  int max_people = 1;  // At most this many people followed at once, >= 1.
  // While fewer than max_people are followed (but someone is), the detector looks for newcomers
  // on every this-many-th frame; with nobody followed it runs on every frame. >= 1.
  int detector_interval_frames = 5;
  // A detection whose body centre lies within this many body sizes of a followed person's is
  // that person (the detector found them again), not a newcomer.
  double same_person_distance = 0.25;
  // Two landmark sets whose mean distance is below this many body sizes, or whose bounding boxes
  // overlap by more than this IoU, are one person: two regions have converged on them (a
  // crossing), or the detector found them twice and the network read each region differently (a
  // bent-over player: 0.28 body sizes apart, IoU 0.88), and only one track may keep them.
  double duplicate_distance = 0.1;
  double duplicate_box_iou = 0.6;
  // A lost person's id is kept for their return this long, s (more than one person only).
  double remember_s = 3.0;
  // A newcomer is a lost person come back when their body centre lies within this many body
  // sizes of where that person was predicted to be (or was last seen), their sizes differ by
  // at most return_size_ratio, and no other lost person fits nearly as well.
  double return_distance = 0.75;
  double return_size_ratio = 1.5;
  // A lost person's predicted centre moves on with their last velocity for at most this long, s.
  double prediction_horizon_s = 0.5;

  Status Validate() const;
};

// One person as seen in one frame: the body circle MediaPipe aligns its regions with (centre
// and diameter in pixels; the detector's keypoints 0 and 1, or the landmark network's auxiliary
// landmarks 33 and 34: one construct, so a detection and a landmark set compare directly), and
// for a landmark pass the landmarks (pixels, the same order for everyone).
struct PersonSighting {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double size = 0.0;
  std::vector<Eigen::Vector2d> landmarks;  // Empty for a detection.
};

// Identities of the people the BlazePose regressor follows, with no networks in it: which ids
// are live, when the detector is due, which of two converged tracks keeps a person, whether a
// detection is a newcomer, and whether a newcomer is someone lost a moment ago. Ids are small
// integers: a new person takes the lowest id that no live or remembered person holds, so with
// max_people N they stay below 2N however many people come and go.
//
// A frame: Follow() with every live person's landmark pass, then DetectorDue() and, if the
// detector ran, DetectorRan() and for each detection Tracks() / Add(). With max_people 1 there is nobody to confuse the person with: whoever is
// found is them (id 0 for ever), as the single-person regressor always did.
class PersonTracks {
 public:
  explicit PersonTracks(const PersonTrackOptions& options);

  // The ids followed into the next frame, ascending.
  std::vector<int> live_ids() const;
  // Whether this frame (after its Follow) should run the detector: a frame that began with
  // fewer than max_people followed runs it every frame when it began with nobody, else on every
  // detector_interval_frames-th frame.
  bool DetectorDue() const;
  void DetectorRan() { frames_since_detector_ = 0; }

  // This frame's landmark passes of the live people (`seen` by id; a live id missing from it was
  // not found). Lost people are remembered for their return; of two that are one person
  // (duplicate_distance) the one further from their motion prediction is lost. Returns the ids
  // that stop being followed, ascending.
  std::vector<int> Follow(int64_t timestamp_us, const std::map<int, PersonSighting>& seen);

  // Whether `candidate` is someone already followed: by landmarks when it has them, else by its
  // centre (same_person_distance).
  bool Tracks(const PersonSighting& candidate) const;
  // Whether `candidate`'s landmarks lie on someone followed (their mean distance alone, not the
  // boxes' overlap): for a pass made with everyone followed painted out, whose person may stand
  // right behind someone followed, boxes overlapping, and still be someone else.
  bool LandsOnSomeoneFollowed(const PersonSighting& candidate) const;

  // Follows a newcomer found this frame (after Follow). nullopt when max_people are followed.
  struct Admission {
    int id = 0;
    bool new_person = true;  // False: a lost person came back and has their id again.
  };
  std::optional<Admission> Add(int64_t timestamp_us, const PersonSighting& sighting);

  // Stops following `id` (remembered for their return, as a person not found).
  void Lose(int id);

  // Forgets everyone, the remembered too; ids start again at 0.
  void Reset();

 private:
  struct Track {
    PersonSighting last;
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // px/s, smoothed.
    int64_t timestamp_us = 0;
    Eigen::Vector2d PredictedCenter(int64_t at_us, double horizon_s) const;
  };

  // Lost ids kept for their return (forgotten after remember_s, oldest first beyond max_people).
  void Remember(int id, const Track& track);
  void ForgetOld(int64_t timestamp_us);
  std::optional<int> ReturningId(int64_t timestamp_us, const PersonSighting& sighting) const;
  bool SamePerson(const PersonSighting& a, const PersonSighting& b) const;
  // Their landmarks' mean distance is below duplicate_distance body sizes.
  bool LandmarksCoincide(const PersonSighting& a, const PersonSighting& b) const;
  int LowestFreeId() const;

  PersonTrackOptions options_;
  std::map<int, Track> live_;
  std::map<int, Track> remembered_;
  int frames_since_detector_ = 0;
  size_t followed_into_frame_ = 0;  // Live at the start of the last Follow().
};

// Mean distance between corresponding landmarks, px; infinity when either set is empty or they
// differ in length.
double MeanLandmarkDistance(const std::vector<Eigen::Vector2d>& a,
                            const std::vector<Eigen::Vector2d>& b);
// Intersection over union of the two landmark sets' bounding boxes; 0 when either is empty.
double LandmarkBoxIou(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b);

}  // namespace vnect::blazepose
