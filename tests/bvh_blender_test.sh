#!/usr/bin/env bash
# Opt-in test (runs where Debian's `blender` is installed; `apt-get install blender`): BVH files
# written by `vnect fit` and by `vnect run` import with Blender 3.4's own importer, with 21 bones and
# one frame per pose line (tools/blender/check_bvh.py).
# Usage: bvh_blender_test.sh VNECT_BINARY DATA_DIR SOURCE_DIR. Exit 77 (skipped) without blender.
set -euo pipefail
VNECT=$1
DATA=$2
SRC=$3
command -v blender >/dev/null || { echo "SKIPPED: blender is not installed"; exit 77; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
check() {  # BVH, expected frame count
  blender -b --factory-startup --python-exit-code 1 -P "$SRC/tools/blender/check_bvh.py" -- \
    "$1" 21 "$2" | grep '^check_bvh:'
}
"$VNECT" synth --bvh "$DATA/bvh/cmu/01_01.bvh" --out "$WORK/obs.jsonl" --truth "$WORK/truth.jsonl"
"$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/fit.jsonl" --bvh "$WORK/fit.bvh"
check "$WORK/fit.bvh" "$(grep -c . "$WORK/obs.jsonl")"
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --model lite --max-frames 50 \
  --json "$WORK/run.jsonl" --bvh "$WORK/run.bvh" --quiet
check "$WORK/run.bvh" "$(grep -c . "$WORK/run.jsonl")"
