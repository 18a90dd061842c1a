#!/usr/bin/env bash
# CI test: Blender 3.4's own BVH importer takes what `vnect run --bvh` (feet locked) writes for the
# shared video, and the lowest foot joint stands within 3 cm of Blender's grid in at least
# MIN_ON_GRID of the frames (tools/blender/check_bvh_floor.py; three.js reads the same share,
# src/vnect/pipeline/run_bvh_threejs_test.sh): issue 13's 95 %; 100 % on 2026-12-25 (the 29
# frames before the floor is known are not locked; docs/fitting.md, "Grounding"). The same file
# raised by 10 cm must fail the check.
# Usage: run_bvh_floor_blender_test.sh VNECT_BINARY DATA_DIR SOURCE_DIR. Skipped (exit 77) without
# blender, a failure under CI=true (tests/script_test_lib.sh).
set -euo pipefail
VNECT=$1
DATA=$2
SRC=$3
source "$(dirname "$0")/script_test_lib.sh"
command -v blender >/dev/null || skip "blender is not installed (apt-get install blender)"
MIN_ON_GRID=0.95
on_grid() {  # BVH, minimum share
  blender -b --factory-startup --python-exit-code 1 -P "$SRC/tools/blender/check_bvh_floor.py" -- \
    "$1" "$2" 3 | grep '^check_bvh_floor:'
}
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --bvh "$WORK/run.bvh" --quiet
on_grid "$WORK/run.bvh" "$MIN_ON_GRID" || fail "the run's feet are not on Blender's grid"
# The root's Yposition (the second channel) 10 cm up in every frame: the feet float.
awk 'motion && NF > 6 { $2 += 10 } /^Frame Time:/ { motion = 1 } { print }' "$WORK/run.bvh" \
  > "$WORK/raised.bvh"
if on_grid "$WORK/raised.bvh" "$MIN_ON_GRID"; then fail "a BVH 10 cm above the grid passed"; fi
echo "OK"
