// libFuzzer target for the BVH reader and the rig mapping behind it (`vnect synth --bvh`, the
// mocap tests): any text must parse into a clip or give an error Status, never crash, hang or
// leak (built with ASan and UBSan). A clip that parses has every frame's values, and its forward
// kinematics and the mapping onto the 21 joints run on it.
// Build and run: docs/fuzzing.md; seeds in fuzz_seeds/bvh_reader/.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vnect/io/bvh_reader.h"
#include "vnect/io/mocap_clip.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const vnect::StatusOr<vnect::BvhClip> clip = vnect::ParseBvh(text, "fuzz.bvh");
  if (!clip.ok()) {
    CHECK(!clip.status().message().empty());
    return 0;
  }
  CHECK_EQ(clip->motion.size(),
           static_cast<size_t>(clip->num_frames()) * static_cast<size_t>(clip->num_channels));
  if (clip->num_frames() > 0) {
    CHECK_EQ(vnect::BvhForwardKinematics(*clip, 0).size(), clip->joints.size());
  }
  const vnect::StatusOr<vnect::MocapClip> mocap = vnect::MocapClipFromBvh(*clip);
  if (!mocap.ok()) CHECK(!mocap.status().message().empty());
  return 0;
}
