#!/usr/bin/env bash
# CI test: BVH files written by `vnect fit` and by `vnect run` import with Blender 3.4's own importer
# (Debian `blender`, installed by scripts/setup.sh), with 21 bones and one frame per pose line
# (tools/blender/check_bvh.py); with --hands, `vnect run`'s BVH has the 40 finger joints too (61
# bones).
# Usage: bvh_blender_test.sh VNECT_BINARY DATA_DIR SOURCE_DIR. Skipped (77) without blender, a
# failure under CI.
set -euo pipefail
VNECT=$1
DATA=$2
SRC=$3
source "$(dirname "$0")/script_test_lib.sh"
command -v blender >/dev/null || skip "blender is not installed (scripts/setup.sh installs it)"
check() {  # BVH, expected frame count, expected bone count (21 without fingers)
  blender -b --factory-startup --python-exit-code 1 -P "$SRC/tools/blender/check_bvh.py" -- \
    "$1" "${3:-21}" "$2" | grep '^check_bvh:'
}
"$VNECT" synth --bvh "$DATA/bvh/cmu/01_01.bvh" --out "$WORK/obs.jsonl" --truth "$WORK/truth.jsonl"
"$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/fit.jsonl" --bvh "$WORK/fit.bvh"
check "$WORK/fit.bvh" "$(grep -c . "$WORK/obs.jsonl")"
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --model lite --max-frames 50 \
  --json "$WORK/run.jsonl" --bvh "$WORK/run.bvh" --quiet
check "$WORK/run.bvh" "$(grep -c . "$WORK/run.jsonl")"
"$VNECT" run --input "$DATA/video/upper_body_thumbs_up.mp4" --model lite --max-frames 30 --hands \
  --json "$WORK/hands.jsonl" --bvh "$WORK/hands.bvh" --quiet
check "$WORK/hands.bvh" "$(grep -c . "$WORK/hands.jsonl")" 61
