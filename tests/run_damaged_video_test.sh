#!/usr/bin/env bash
# CI test: a video truncated, or corrupt, half-way. `vnect run` processes the frames before the
# damage, finishes every output for exactly those frames (pose lines parse, the BVH's frame count
# matches its motion lines, the overlay decodes), names the frame in its message and exits 1.
# Usage: run_damaged_video_test.sh VNECT_BINARY DATA_DIR
set -euo pipefail
VNECT=$1
DATA=$2
source "$(dirname "$0")/script_test_lib.sh"
VIDEO="$DATA/video/single_person_white_bg.mp4"  # 1.39 MB, 208 frames, its index at the start.

# Cut after 700 kB: the index still states 208 frames.
head -c 700000 "$VIDEO" > "$WORK/truncated.mp4"
# 300 kB of zeros over the middle of the frames' data.
cp "$VIDEO" "$WORK/corrupt.mp4"
chmod u+w "$WORK/corrupt.mp4"
dd if=/dev/zero of="$WORK/corrupt.mp4" bs=1000 seek=700 count=300 conv=notrunc status=none

for damaged in truncated corrupt; do
  out="$WORK/$damaged"
  mkdir "$out"
  status=0
  "$VNECT" run --input "$WORK/$damaged.mp4" --model lite --quiet --json "$out/poses.jsonl" \
    --bvh "$out/motion.bvh" --overlay "$out/overlay.mp4" 2> "$WORK/$damaged.log" || status=$?
  cat "$WORK/$damaged.log"
  [ "$status" -eq 1 ] || fail "$damaged video: exit status $status, expected 1"
  frame=$(sed -n 's/.*cannot be decoded from frame \([0-9]*\) on.*/\1/p' "$WORK/$damaged.log")
  [ -n "$frame" ] || fail "$damaged video: no message naming the frame"
  [ "$frame" -gt 50 ] && [ "$frame" -lt 208 ] || fail "$damaged video: damage at frame $frame?"
  grep -q "wrote $out/motion.bvh with the $frame frames before the error" "$WORK/$damaged.log" ||
    fail "$damaged video: the message does not list the BVH written"
  expect_outputs_hold "$out" "$frame" "$damaged video"
  echo "$damaged video: stopped at frame $frame with exit 1; the outputs hold frames 0-$((frame - 1))"
done
echo "PASSED"
