#include "vnect/output/single_person.h"

#include "vnect/io/hands_json.h"
#include "vnect/io/pose_jsonl.h"

namespace vnect {

const PersonResult* SinglePerson(const FrameResult& result) {
  return result.people.empty() ? nullptr : &result.people.front();
}

SkeletonPose SinglePersonPose(const FrameResult& result) {
  if (const PersonResult* person = SinglePerson(result)) return person->pose;
  SkeletonPose nobody;
  nobody.frame = result.frame.index;
  nobody.timestamp_us = result.frame.timestamp_us;
  nobody.state = TrackingState::kUntracked;
  return nobody;
}

nlohmann::json SinglePersonPoseLine(const FrameResult& result) {
  const SkeletonPose pose = SinglePersonPose(result);
  nlohmann::json line = PoseToJson(pose);
  if (result.hand_path && pose.state != TrackingState::kUntracked) {
    line["hands"] = jsonl::HandsToJson(SinglePerson(result)->estimate.hands);
  }
  return line;
}

}  // namespace vnect
