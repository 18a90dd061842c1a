// libFuzzer target for the observation JSON Lines reader (`vnect fit --observations`): any file
// must read as observations or give an error Status, never crash, hang or leak (built with ASan
// and UBSan). What it accepts must be what the format promises (finite values, confidences in
// [0, 1], increasing frames), and must read back the same after the writer wrote it.
// Build and run: docs/fuzzing.md; seeds in fuzz_seeds/observation_jsonl/.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "vnect/core/testing/fuzz_input_file.h"
#include "vnect/io/observation_jsonl.h"

namespace {

void CheckReadsBack(const vnect::Observation& observation) {
  std::stringstream line;
  vnect::WriteObservationLine(observation, line);
  const nlohmann::json json = nlohmann::json::parse(line.str());
  const vnect::StatusOr<vnect::Observation> again =
      vnect::ObservationFromJson(json, {"written", 1});
  CHECK(again.ok()) << again.status().ToString() << " for " << line.str();
  CHECK_EQ(again->frame, observation.frame);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = vnect::testing::WriteFuzzInput(data, size, "obs.jsonl");
  const vnect::StatusOr<std::vector<vnect::Observation>> observations =
      vnect::ReadObservations(path);
  if (!observations.ok()) {
    CHECK(!observations.status().message().empty());
    return 0;
  }
  for (size_t i = 0; i < observations->size(); ++i) {
    const vnect::Observation& o = (*observations)[i];
    if (i > 0) CHECK_GT(o.frame, (*observations)[i - 1].frame);
    CHECK(o.image_size.x() > 0 && o.image_size.y() > 0);
    for (int j = 0; j < vnect::kNumJoints; ++j) {
      CHECK(o.keypoints_2d[j].px.allFinite() && o.joints_3d_mm[j].allFinite());
      CHECK(o.keypoints_2d[j].confidence >= 0.0 && o.keypoints_2d[j].confidence <= 1.0);
    }
    CheckReadsBack(o);
  }
  return 0;
}
