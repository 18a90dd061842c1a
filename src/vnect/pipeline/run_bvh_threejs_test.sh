#!/usr/bin/env bash
# CI test: the BVH that `vnect run` writes for the shared video imports into three.js's BVHLoader
# (tools/js/check_bvh.mjs: no console error, 21 joints, one frame per video frame).
# Usage: run_bvh_threejs_test.sh VNECT_BINARY DATA_DIR TOOLS_JS_DIR. Exit 77 (skipped) without
# node or tools/js/node_modules.
set -euo pipefail
VNECT=$1
DATA=$2
JS=$3
if [ ! -d "$JS/node_modules/three" ] || [ ! -f "$JS/check_bvh.mjs" ]; then
  echo "SKIPPED: $JS/node_modules is missing; run 'npm ci' in tools/js (scripts/setup.sh does)"
  exit 77
fi
command -v node >/dev/null || { echo "SKIPPED: node is not installed"; exit 77; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --json "$WORK/poses.jsonl" \
  --bvh "$WORK/run.bvh"
frames=$(grep -c . "$WORK/poses.jsonl")
node "$JS/check_bvh.mjs" "$WORK/run.bvh" 21 "$frames"
