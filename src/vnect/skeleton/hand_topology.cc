#include "vnect/skeleton/hand_topology.h"

#include <string>
#include <vector>

#include "vnect/core/joints.h"

namespace vnect {

namespace {

constexpr std::string_view kSidePrefix[] = {"r_", "l_"};

// The right hand's offsets, each from its parent (the first joint of each finger from r_hand, which
// sits 90 mm beyond the wrist, at the knuckles), mm. In the rest pose the right arm points along −x,
// the palm faces down (+y) and the thumb points to the person's front (−z). Phalanx lengths are
// rounded means for adults (Buryanov & Kotiuk 2010, "Proportions of hand segments", Int. J.
// Morphol. 28(3)); the spread of the knuckles (about 20 mm apart) and the thumb's CMC 25 mm from
// the wrist on the radial side are an assumption from the same tables' palm width. Only the
// proportions matter: the skeleton scales them with the body.
constexpr double kRightHandOffsets[kNumHandJoints][3] = {
    {65, 5, -20},    // thumb_cmc (from r_hand: back towards the wrist, forward).
    {-30, 5, -33},   // thumb_mcp: the thumb's metacarpal, 45 mm.
    {-22, 3, -23},   // thumb_ip: proximal phalanx, 32 mm.
    {-19, 2, -19},   // thumb_tip: distal phalanx, 27 mm.
    {-5, 0, -30},    // index_mcp.
    {-40, 0, -2},    // index_pip: 40 mm.
    {-23, 0, -1},    // index_dip: 23 mm.
    {-19, 0, 0},     // index_tip: 19 mm.
    {-8, 0, -10},    // middle_mcp.
    {-45, 0, 0},     // middle_pip: 45 mm.
    {-27, 0, 0},     // middle_dip: 27 mm.
    {-20, 0, 0},     // middle_tip: 20 mm.
    {-5, 0, 10},     // ring_mcp.
    {-42, 0, 1},     // ring_pip: 42 mm.
    {-26, 0, 1},     // ring_dip: 26 mm.
    {-20, 0, 0},     // ring_tip: 20 mm.
    {0, 0, 28},      // pinky_mcp.
    {-33, 0, 3},     // pinky_pip: 33 mm.
    {-18, 0, 2},     // pinky_dip: 18 mm.
    {-17, 0, 1},     // pinky_tip: 17 mm.
};

}  // namespace

int HandJointId(HandSide side, int index) {
  return kNumJoints + (side == HandSide::kRight ? 0 : kNumHandJoints) + index;
}

const std::shared_ptr<const SkeletonTopology>& BodyWithHandsTopology() {
  static const std::shared_ptr<const SkeletonTopology> topology = [] {
    std::vector<JointSpec> hands;
    for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
      const int hand = side == HandSide::kRight ? kRightHand : kLeftHand;
      const std::string prefix(kSidePrefix[side == HandSide::kRight ? 0 : 1]);
      for (int i = 0; i < kNumHandJoints; ++i) {
        const int parent = kHandJointParent[i] < 0 ? hand : HandJointId(side, kHandJointParent[i]);
        hands.push_back({prefix + std::string(kHandJointName[i]), parent});
      }
    }
    // Constant tables; hand_topology_test checks that they are a valid tree.
    return SkeletonTopology::Body()->WithJoints(hands).value();
  }();
  return topology;
}

std::optional<Eigen::Vector3d> DefaultHandJointOffset(std::string_view name) {
  for (int side = 0; side < 2; ++side) {
    if (name.substr(0, 2) != kSidePrefix[side]) continue;
    for (int i = 0; i < kNumHandJoints; ++i) {
      if (name.substr(2) != kHandJointName[i]) continue;
      const double* o = kRightHandOffsets[i];
      // The left hand is the right one mirrored across the body's midplane (x).
      return Eigen::Vector3d(side == 0 ? o[0] : -o[0], o[1], o[2]);
    }
  }
  return std::nullopt;
}

}  // namespace vnect
