#!/usr/bin/env bash
# CI test: a BVH written by `vnect fit` imports into three.js's BVHLoader (npm `three`, pinned in
# tools/js/package.json) without console errors, with 21 joints and one frame per observation.
# Usage: bvh_threejs_test.sh VNECT_BINARY DATA_DIR TOOLS_JS_DIR. Exit 77 (skipped) without node_modules.
set -euo pipefail
VNECT=$1
DATA=$2
JS=$3
source "$(dirname "$0")/require_threejs.sh"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
"$VNECT" synth --bvh "$DATA/bvh/bandai_namco/dataset-1_walk_normal_001.bvh" \
  --out "$WORK/obs.jsonl" --truth "$WORK/truth.jsonl"
"$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/poses.jsonl" --bvh "$WORK/walk.bvh"
frames=$(grep -c . "$WORK/obs.jsonl")
node "$JS/check_bvh.mjs" "$WORK/walk.bvh" 21 "$frames"
