#include "vnect/output/single_person.h"

#include <algorithm>

#include "vnect/io/hands_json.h"
#include "vnect/io/pose_jsonl.h"

namespace vnect {

const PersonResult* SinglePerson(const FrameResult& result) {
  return result.people.empty() ? nullptr : &result.people.front();
}

const PersonResult* LowestIdPerson(const FrameResult& result) {
  auto lowest = std::min_element(
      result.people.begin(), result.people.end(),
      [](const PersonResult& a, const PersonResult& b) { return a.track_id < b.track_id; });
  return lowest == result.people.end() ? nullptr : &*lowest;
}

const PersonResult* PersonWithId(const FrameResult& result, int id) {
  auto it = std::find_if(result.people.begin(), result.people.end(),
                         [id](const PersonResult& p) { return p.track_id == id; });
  return it == result.people.end() ? nullptr : &*it;
}

SkeletonPose PoseOrUntracked(const FrameResult& result, const PersonResult* person) {
  if (person != nullptr) return person->pose;
  SkeletonPose nobody;
  nobody.frame = result.frame.index;
  nobody.timestamp_us = result.frame.timestamp_us;
  nobody.state = TrackingState::kUntracked;
  return nobody;
}

nlohmann::json PersonPoseLine(const FrameResult& result, const PersonResult* person) {
  const SkeletonPose pose = PoseOrUntracked(result, person);
  nlohmann::json line = PoseToJson(pose);
  if (result.hand_path && person != nullptr && pose.state != TrackingState::kUntracked) {
    line["hands"] = jsonl::HandsToJson(person->estimate.hands);
  }
  return line;
}

nlohmann::json SinglePersonPoseLine(const FrameResult& result) {
  return PersonPoseLine(result, SinglePerson(result));
}

SkeletonPose SinglePersonPose(const FrameResult& result) {
  return PoseOrUntracked(result, SinglePerson(result));
}

FrameResult FrameWithOnly(const FrameResult& result, const PersonResult* person) {
  FrameResult only;
  only.frame = result.frame;
  if (person != nullptr) only.people.push_back(*person);
  only.new_person_skeleton = result.new_person_skeleton;
  only.camera = result.camera;
  only.times = result.times;
  only.hand_path = result.hand_path;
  return only;
}

}  // namespace vnect
