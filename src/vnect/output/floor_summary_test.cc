#include "vnect/output/floor_summary.h"

#include <string>

#include <gtest/gtest.h>

#include "vnect/geometry/floor_frame.h"

namespace vnect {
namespace {

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(FloorSummary, SaysWhenTheFloorWasKnownAndWhereTheCameraStandsOverIt) {
  const GroundPlane toes = ToePlaneFromCameraPose(1400.0, 10.0).value();
  FloorSummary summary;
  EXPECT_FALSE(summary.Note(0, std::nullopt));  // No grounding: nothing to say.
  EXPECT_EQ(summary.Line(), "");
  EXPECT_FALSE(summary.Note(1, GroundEstimate{GroundState::kEstimating, toes}));  // Provisional.
  EXPECT_TRUE(Has(summary.Line(), "floor: never estimated")) << summary.Line();
  EXPECT_TRUE(summary.Note(7, GroundEstimate{GroundState::kEstimated, toes}));
  EXPECT_TRUE(summary.Note(8, GroundEstimate{GroundState::kEstimated, toes}));
  EXPECT_EQ(summary.known_from_frame(), 7);
  EXPECT_TRUE(Has(summary.Line(),
                  "floor: estimated from frame 7: the camera 1400 mm above it, pitched down 10.0°, "
                  "rolled 0.0° (--camera-height-mm 1400 --camera-pitch-deg 10.0 gives it"))
      << summary.Line();

  FloorSummary given;
  EXPECT_TRUE(given.Note(0, GroundEstimate{GroundState::kGiven, toes}));
  EXPECT_EQ(given.Line(), "floor: given: the camera 1400 mm above it, pitched down 10.0°, rolled 0.0°\n");
}

}  // namespace
}  // namespace vnect
