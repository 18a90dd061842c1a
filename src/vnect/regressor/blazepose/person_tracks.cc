#include "vnect/regressor/blazepose/person_tracks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vnect::blazepose {
namespace {

// Weight of the newest frame in a track's velocity: steady enough that one jittery frame does
// not throw a lost person's prediction off, quick enough to follow a change of direction.
constexpr double kVelocityGain = 0.5;
// A return is clear when the best lost person fits at least this much better than the next.
constexpr double kClearReturnRatio = 2.0;

double SizeRatio(double a, double b) {
  return std::max(a, b) / std::max(std::min(a, b), 1e-9);
}

}  // namespace

Status PersonTrackOptions::Validate() const {
  if (max_people < 1) return InvalidArgumentError("--max-people must be >= 1");
  if (detector_interval_frames < 1) {
    return InvalidArgumentError("the detector interval must be >= 1 frame");
  }
  if (!(duplicate_box_iou > 0 && duplicate_box_iou <= 1)) {
    return InvalidArgumentError("the duplicate box IoU must be in (0, 1]");
  }
  if (!(same_person_distance > 0 && duplicate_distance > 0 && return_distance > 0)) {
    return InvalidArgumentError("person track distances must be > 0");
  }
  if (!(remember_s >= 0 && prediction_horizon_s >= 0 && return_size_ratio >= 1)) {
    return InvalidArgumentError("person track times must be >= 0 and the size ratio >= 1");
  }
  return OkStatus();
}

double MeanLandmarkDistance(const std::vector<Eigen::Vector2d>& a,
                            const std::vector<Eigen::Vector2d>& b) {
  if (a.empty() || a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).norm();
  return sum / a.size();
}

double LandmarkBoxIou(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  if (a.empty() || b.empty()) return 0.0;
  auto bounds = [](const std::vector<Eigen::Vector2d>& points) {
    Eigen::Vector2d low = points.front(), high = points.front();
    for (const Eigen::Vector2d& p : points) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    return std::make_pair(low, high);
  };
  const auto [a_low, a_high] = bounds(a);
  const auto [b_low, b_high] = bounds(b);
  const Eigen::Vector2d overlap =
      (a_high.cwiseMin(b_high) - a_low.cwiseMax(b_low)).cwiseMax(Eigen::Vector2d::Zero());
  const double intersection = overlap.prod();
  const double united = (a_high - a_low).prod() + (b_high - b_low).prod() - intersection;
  return united > 0 ? intersection / united : 0.0;
}

Eigen::Vector2d PersonTracks::Track::PredictedCenter(int64_t at_us, double horizon_s) const {
  const double dt = std::clamp((at_us - timestamp_us) * 1e-6, 0.0, horizon_s);
  return last.center + velocity * dt;
}

PersonTracks::PersonTracks(const PersonTrackOptions& options)
    : options_(options), frames_since_detector_(options.detector_interval_frames) {}

std::vector<int> PersonTracks::live_ids() const {
  std::vector<int> ids;
  for (const auto& [id, track] : live_) ids.push_back(id);
  return ids;
}

bool PersonTracks::DetectorDue() const {
  if (followed_into_frame_ == 0) return true;
  return static_cast<int>(followed_into_frame_) < options_.max_people &&
         frames_since_detector_ >= options_.detector_interval_frames;
}

std::vector<int> PersonTracks::Follow(int64_t timestamp_us,
                                      const std::map<int, PersonSighting>& seen) {
  ++frames_since_detector_;
  followed_into_frame_ = live_.size();
  ForgetOld(timestamp_us);
  std::vector<int> dropped;
  for (const auto& [id, track] : live_) {
    if (seen.count(id) == 0) dropped.push_back(id);
  }
  // Two regions on one person: the track that jumped there (furthest from its prediction, in
  // its body sizes) lost them; the other keeps them.
  auto prediction_error = [&](int id) {
    const Track& track = live_.at(id);
    const PersonSighting& now = seen.at(id);
    return (now.center - track.PredictedCenter(timestamp_us, options_.prediction_horizon_s))
               .norm() /
           std::max(track.last.size, 1e-9);
  };
  for (auto a = seen.begin(); a != seen.end(); ++a) {
    if (live_.count(a->first) == 0) continue;
    for (auto b = std::next(a); b != seen.end(); ++b) {
      if (live_.count(b->first) == 0) continue;
      if (std::find(dropped.begin(), dropped.end(), a->first) != dropped.end()) break;
      if (std::find(dropped.begin(), dropped.end(), b->first) != dropped.end()) continue;
      if (!SamePerson(a->second, b->second)) continue;
      dropped.push_back(prediction_error(b->first) < prediction_error(a->first) ? a->first
                                                                                 : b->first);
    }
  }
  for (int id : dropped) {
    Remember(id, live_.at(id));
    live_.erase(id);
  }
  for (auto& [id, track] : live_) {
    const PersonSighting& now = seen.at(id);
    const double dt = (timestamp_us - track.timestamp_us) * 1e-6;
    if (dt > 0) {
      track.velocity += kVelocityGain * ((now.center - track.last.center) / dt - track.velocity);
    }
    track.last = now;
    track.timestamp_us = timestamp_us;
  }
  std::sort(dropped.begin(), dropped.end());
  return dropped;
}

bool PersonTracks::Tracks(const PersonSighting& candidate) const {
  for (const auto& [id, track] : live_) {
    if (!candidate.landmarks.empty()) {
      if (SamePerson(candidate, track.last)) return true;
    } else if ((candidate.center - track.last.center).norm() <
               options_.same_person_distance * std::max(candidate.size, track.last.size)) {
      return true;
    }
  }
  return false;
}

bool PersonTracks::LandsOnSomeoneFollowed(const PersonSighting& candidate) const {
  return std::any_of(live_.begin(), live_.end(), [&](const auto& entry) {
    return LandmarksCoincide(candidate, entry.second.last);
  });
}

bool PersonTracks::LandmarksCoincide(const PersonSighting& a, const PersonSighting& b) const {
  return MeanLandmarkDistance(a.landmarks, b.landmarks) <
         options_.duplicate_distance * std::max(a.size, b.size);
}

bool PersonTracks::SamePerson(const PersonSighting& a, const PersonSighting& b) const {
  return LandmarksCoincide(a, b) ||
         LandmarkBoxIou(a.landmarks, b.landmarks) > options_.duplicate_box_iou;
}

std::optional<PersonTracks::Admission> PersonTracks::Add(int64_t timestamp_us,
                                                         const PersonSighting& sighting) {
  if (static_cast<int>(live_.size()) >= options_.max_people) return std::nullopt;
  ForgetOld(timestamp_us);
  Admission admission;
  if (std::optional<int> returning = ReturningId(timestamp_us, sighting)) {
    admission.id = *returning;
    admission.new_person = false;
    remembered_.erase(*returning);
  } else {
    admission.id = LowestFreeId();
  }
  Track& track = live_[admission.id];
  track.last = sighting;
  track.timestamp_us = timestamp_us;
  return admission;
}

void PersonTracks::Lose(int id) {
  auto it = live_.find(id);
  if (it == live_.end()) return;
  Remember(id, it->second);
  live_.erase(it);
}

void PersonTracks::Reset() {
  live_.clear();
  remembered_.clear();
  followed_into_frame_ = 0;
  frames_since_detector_ = options_.detector_interval_frames;
}

void PersonTracks::Remember(int id, const Track& track) {
  remembered_[id] = track;
  while (static_cast<int>(remembered_.size()) > options_.max_people) {
    auto oldest = std::min_element(remembered_.begin(), remembered_.end(),
                                   [](const auto& a, const auto& b) {
                                     return a.second.timestamp_us < b.second.timestamp_us;
                                   });
    remembered_.erase(oldest);
  }
}

void PersonTracks::ForgetOld(int64_t timestamp_us) {
  if (options_.max_people == 1) return;  // The one person is never forgotten.
  for (auto it = remembered_.begin(); it != remembered_.end();) {
    if ((timestamp_us - it->second.timestamp_us) * 1e-6 > options_.remember_s) {
      it = remembered_.erase(it);
    } else {
      ++it;
    }
  }
}

std::optional<int> PersonTracks::ReturningId(int64_t timestamp_us,
                                             const PersonSighting& sighting) const {
  if (options_.max_people == 1) {
    if (remembered_.empty()) return std::nullopt;
    return remembered_.begin()->first;
  }
  // Each lost person's distance to the newcomer, in body sizes: from where they were predicted
  // to be or where they were last seen, whichever is nearer (people who leave often stop).
  std::vector<std::pair<double, int>> fits;
  for (const auto& [id, track] : remembered_) {
    if (SizeRatio(sighting.size, track.last.size) > options_.return_size_ratio) continue;
    const Eigen::Vector2d predicted =
        track.PredictedCenter(timestamp_us, options_.prediction_horizon_s);
    const double distance = std::min((sighting.center - predicted).norm(),
                                     (sighting.center - track.last.center).norm()) /
                            std::max(track.last.size, 1e-9);
    fits.emplace_back(distance, id);
  }
  std::sort(fits.begin(), fits.end());
  if (fits.empty() || fits[0].first > options_.return_distance) return std::nullopt;
  if (fits.size() > 1 && fits[1].first < kClearReturnRatio * fits[0].first) return std::nullopt;
  return fits[0].second;
}

int PersonTracks::LowestFreeId() const {
  int id = 0;
  while (live_.count(id) > 0 || remembered_.count(id) > 0) ++id;
  return id;
}

}  // namespace vnect::blazepose
