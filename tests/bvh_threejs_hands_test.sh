#!/usr/bin/env bash
# CI test: the BVH of the body with both hands (hand_skeleton_bvh_test: fingers fitted to known
# rotations) imports into three.js's BVHLoader with every finger joint, each at the position vnect
# fitted (0.001 BVH units = 0.01 mm). Usage: bvh_threejs_hands_test.sh HAND_TEST_BINARY TOOLS_JS_DIR.
# Exit 77 (skipped) without node_modules.
set -euo pipefail
TEST=$1
JS=$2
source "$(dirname "$0")/require_threejs.sh"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
VNECT_HAND_BVH_DIR="$WORK" "$TEST" --gtest_filter=HandSkeleton.FitsKnownFingerRotationsAndWritesThemToBvh
for hand in r l; do
  for joint in thumb_cmc thumb_mcp thumb_ip thumb_tip index_mcp index_pip index_dip index_tip \
               middle_mcp middle_pip middle_dip middle_tip ring_mcp ring_pip ring_dip ring_tip \
               pinky_mcp pinky_pip pinky_dip pinky_tip; do
    grep -q "\"${hand}_${joint}\"" "$WORK/expected.json" || { echo "FAIL: ${hand}_${joint} not written"; exit 1; }
  done
done
node "$JS/check_bvh_joints.mjs" "$WORK/hands.bvh" "$WORK/expected.json" 0.001
