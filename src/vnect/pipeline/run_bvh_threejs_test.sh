#!/usr/bin/env bash
# CI test: the BVH that `vnect run` writes for the shared video imports into three.js's BVHLoader
# (tools/js/check_bvh.mjs: no console error, 21 joints, one frame per video frame), and, played by
# three.js's AnimationMixer, stands on the grid (tools/js/check_bvh_floor.mjs): the lowest foot
# joint within 3 cm of y = 0 in at least MIN_ON_FLOOR of the frames: issue 13's 95 %, which the
# default run's foot locks give (100 % on 2026-12-25; the first 29 frames, before the floor is
# known, are not locked). With --no-lock-feet the share is what the filters alone give (69.2 %).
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
MIN_ON_FLOOR=0.95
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
# With --no-lock-feet the feet stay where the filters put them: 69.2 % on the grid.
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --no-lock-feet --quiet \
  --bvh "$WORK/unlocked.bvh"
node "$JS/check_bvh.mjs" "$WORK/unlocked.bvh" 21 "$frames"
node "$JS/check_bvh_floor.mjs" "$WORK/unlocked.bvh" 0.68 3
