// libFuzzer target for the pose JSON Lines reader (`vnect eval --pred/--truth`): any file must read
// as poses or give an error Status, never crash, hang or leak (built with ASan and UBSan). A pose
// it accepts must read back after the writer wrote it.
// Build and run: docs/fuzzing.md; seeds in fuzz_seeds/pose_jsonl/.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "vnect/core/testing/fuzz_input_file.h"
#include "vnect/io/pose_jsonl.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = vnect::testing::WriteFuzzInput(data, size, "poses.jsonl");
  const vnect::StatusOr<std::vector<vnect::SkeletonPose>> poses = vnect::ReadPoses(path);
  if (!poses.ok()) {
    CHECK(!poses.status().message().empty());
    return 0;
  }
  for (size_t i = 0; i < poses->size(); ++i) {
    const vnect::SkeletonPose& pose = (*poses)[i];
    if (i > 0) CHECK_GT(pose.frame, (*poses)[i - 1].frame);
    std::stringstream line;
    vnect::WritePoseLine(pose, line);
    const vnect::StatusOr<vnect::SkeletonPose> again =
        vnect::PoseFromJson(nlohmann::json::parse(line.str()), {"written", 1});
    CHECK(again.ok()) << again.status().ToString() << " for " << line.str();
    CHECK(again->state == pose.state);
  }
  return 0;
}
