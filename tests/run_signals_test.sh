#!/usr/bin/env bash
# CI test: SIGINT (Ctrl-C) and SIGTERM sent to a running `vnect run` on a file. It stops after the
# frames in flight, finishes every output for the frames done (pose lines parse, the BVH's frame
# count matches its motion lines, the overlay decodes, all with the same count), says so, and
# exits 0, leaving no temporary.
# Usage: run_signals_test.sh VNECT_BINARY DATA_DIR
set -euo pipefail
VNECT=$1
DATA=$2
source "$(dirname "$0")/script_test_lib.sh"
loop_video "$DATA/video/single_person_white_bg.mp4" 4 "$WORK/long.mp4"  # 832 frames.

for signal in INT TERM; do
  out="$WORK/$signal"
  mkdir "$out"
  "$VNECT" run --input "$WORK/long.mp4" --model lite --json "$out/poses.jsonl" \
    --bvh "$out/motion.bvh" --overlay "$out/overlay.mp4" 2> "$WORK/$signal.log" &
  pid=$!
  BACKGROUND_PIDS+=("$pid")
  # Wait for some frames (the pose lines go to the temporary as they are made).
  for _ in $(seq 600); do
    [ "$(cat "$out/poses.jsonl.tmp" 2>/dev/null | wc -l)" -ge 30 ] && break
    sleep 0.1
  done
  kill -"$signal" "$pid"
  status=0
  wait "$pid" || status=$?
  cat "$WORK/$signal.log"
  [ "$status" -eq 0 ] || fail "SIG$signal: exit status $status"
  frames=$(sed -n "s/^vnect run: stopped by SIG$signal after \([0-9]*\) frames$/\1/p" "$WORK/$signal.log")
  [ -n "$frames" ] || fail "SIG$signal: no 'stopped by' message"
  [ "$frames" -ge 30 ] && [ "$frames" -lt 832 ] || fail "SIG$signal: stopped after $frames frames?"
  expect_outputs_hold "$out" "$frames" "SIG$signal"
  echo "SIG$signal: stopped after $frames frames, exit 0, every output holds them"
done
echo "PASSED"
