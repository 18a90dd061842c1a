#!/usr/bin/env bash
# CI test: the BVH that `vnect run` writes for the shared video imports into three.js's BVHLoader
# (tools/js/check_bvh.mjs: no console error, 21 joints, one frame per video frame), and, played by
# three.js's AnimationMixer, stands on the grid (tools/js/check_bvh_floor.mjs): the lowest foot
# joint within 3 cm of y = 0 in at least MIN_ON_FLOOR of the frames. That share is what `vnect run`
# achieves today with the floor estimated and feet not locked (69.2 % on 2026-12-18 with the tilt
# held once estimated, 73.6 % when it still moved 7°; the first 29 frames before the floor is known
# included), not issue 13's 95 % (docs/fitting.md, "Grounding": why, and what foot locking gives).
# The run's glTF and VRM Animation play in three.js with every joint where the pose lines put it
# (below).
# Usage: run_bvh_threejs_test.sh VNECT_BINARY DATA_DIR TOOLS_JS_DIR. Exit 77 (skipped) without
# node or tools/js/node_modules.
set -euo pipefail
VNECT=$1
DATA=$2
JS=$3
source "$(dirname "$0")/../../../tests/require_threejs.sh"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --json "$WORK/poses.jsonl" \
  --bvh "$WORK/run.bvh" --gltf "$WORK/run.glb" --vrma "$WORK/run.vrma"
frames=$(grep -c . "$WORK/poses.jsonl")
node "$JS/check_bvh.mjs" "$WORK/run.bvh" 21 "$frames"
MIN_ON_FLOOR=0.68
node "$JS/check_bvh_floor.mjs" "$WORK/run.bvh" "$MIN_ON_FLOOR" 3
# The same run's glTF and VRM Animation (docs/animation_formats.md): every joint within 1 mm of the
# pose line at 5 frames with a floor; on the VRM of the run's skeleton (`vnect avatar
# --skeleton-of`: the BlazePose proportions the run starts from, level shoulders), every humanoid
# bone within 5°.
node "$JS/check_gltf.mjs" "$WORK/run.glb" "$WORK/poses.jsonl" 1.0 5
"$VNECT" avatar --out "$WORK/run.vrm" --skeleton-of "$WORK/run.vrma"
node "$JS/check_vrma.mjs" "$WORK/run.vrm" "$WORK/run.vrma" "$WORK/poses.jsonl" 5 5
# With --hands the files have the fingers (61 joints): every joint within 1 mm, and on the VRM of
# that skeleton every humanoid bone, the 30 finger bones included, within 5°.
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --hands --quiet \
  --json "$WORK/hands.jsonl" --gltf "$WORK/hands.glb" --vrma "$WORK/hands.vrma"
node "$JS/check_gltf.mjs" "$WORK/hands.glb" "$WORK/hands.jsonl" 1.0 5
"$VNECT" avatar --out "$WORK/hands.vrm" --skeleton-of "$WORK/hands.vrma"
node "$JS/check_vrma.mjs" "$WORK/hands.vrm" "$WORK/hands.vrma" "$WORK/hands.jsonl" 5 5
# With --lock-feet the held feet are put on the floor: 96.2 % on 2026-12-18 (the 29 frames before
# the floor is known are not locked), issue 13's 95 %.
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --lock-feet --bvh "$WORK/locked.bvh"
node "$JS/check_bvh.mjs" "$WORK/locked.bvh" 21 "$frames"
node "$JS/check_bvh_floor.mjs" "$WORK/locked.bvh" 0.95 3
