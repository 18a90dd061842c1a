#!/usr/bin/env bash
# Two people from real footage (issue 10): the shared video and its mirror image side by side.
# `vnect run --max-people 2` must track both in every frame, each keeping one id throughout, with
# each person's keypoints within a median 1 px of a single-person run on their half of the frame
# alone (tests/check_people_halves.py). The halves are cut from the two-person video losslessly
# (FFV1), so all three runs see the same pixels. The web viewer (headless Chromium, its pose lines
# replayed to its WebSocket) draws both, each in their colour, side by side.
# Usage: multi_person_halves_test.sh VNECT_BINARY DATA_DIR SOURCE_DIR
set -euo pipefail
VNECT=$1
DATA=$2
SRC=$3
source "$(dirname "$0")/script_test_lib.sh"
ffmpeg -loglevel error -i "$DATA/video/single_person_white_bg.mp4" \
  -filter_complex "[0]hflip[m];[0][m]hstack" -y "$WORK/two.mp4"
ffmpeg -loglevel error -i "$WORK/two.mp4" -vf crop=960:540:0:0 -c:v ffv1 -y "$WORK/left.mkv"
ffmpeg -loglevel error -i "$WORK/two.mp4" -vf crop=960:540:960:0 -c:v ffv1 -y "$WORK/right.mkv"
"$VNECT" run --input "$WORK/two.mp4" --max-people 2 --json "$WORK/two.jsonl" \
  --bvh "$WORK/two.bvh" --quiet
"$VNECT" run --input "$WORK/left.mkv" --json "$WORK/left.jsonl" --quiet
"$VNECT" run --input "$WORK/right.mkv" --json "$WORK/right.jsonl" --quiet
/usr/bin/python3 "$(dirname "$0")/check_people_halves.py" "$WORK/two.jsonl" "$WORK/left.jsonl" \
  "$WORK/right.jsonl" 960 1.0
# One BVH per person, named by id, each with every frame.
frames=$(grep -c . "$WORK/two.jsonl")
for id in $(python3 -c "import json; print(' '.join(sorted({str(p['id']) for l in open('$WORK/two.jsonl') for p in json.loads(l)['people']})))"); do
  [ -f "$WORK/two.$id.bvh" ] || fail "no two.$id.bvh"
  grep -q "^Frames: $frames\$" "$WORK/two.$id.bvh" || fail "two.$id.bvh does not hold $frames frames"
done
[ ! -e "$WORK/two.bvh" ] || fail "two.bvh written beside the per-person files"
expect_viewer_draws "$WORK/two.jsonl" 60 people "both people"
echo "PASSED"
