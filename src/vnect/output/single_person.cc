#include "vnect/output/single_person.h"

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

}  // namespace vnect
