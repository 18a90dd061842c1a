#!/usr/bin/env bash
# CI test: a network stream that drops, stalls or comes back. FFmpeg serves the shared video
# (looped) as an HTTP MJPEG stream at its frame rate, and is killed, paused (SIGSTOP) or restarted
# under a running `vnect run`:
#   dropped: the run ends with a message naming the frame and exit 1, its outputs finished;
#   stalled: the same within the 5 s read timeout, not a hang;
#   --reconnect: the run waits, reconnects to the restarted server and goes on; Ctrl-C ends it
#   with exit 0 and outputs holding the frames of both connections.
# Usage: run_stream_faults_test.sh VNECT_BINARY DATA_DIR
set -euo pipefail
VNECT=$1
DATA=$2
source "$(dirname "$0")/script_test_lib.sh"
loop_video "$DATA/video/single_person_white_bg.mp4" 8 "$WORK/long.mp4"  # 55 s.
PORT=$(free_port tcp)
URL="http://127.0.0.1:$PORT/feed.mjpg"

start_server() {
  ffmpeg -loglevel error -re -i "$WORK/long.mp4" -f mpjpeg -q:v 3 -listen 1 "$URL" &
  SERVER_PID=$!
  BACKGROUND_PIDS+=("$SERVER_PID")
  sleep 1
}

# wait_for_lines FILE N: until FILE (a pose-line temporary) has N lines (at most 60 s).
wait_for_lines() {
  for _ in $(seq 600); do
    [ "$(cat "$1" 2>/dev/null | wc -l)" -ge "$2" ] && return 0
    sleep 0.1
  done
  fail "$1 did not reach $2 lines"
}

# start_run NAME ARGS...: `vnect run` on the stream in the background, outputs in $WORK/NAME.
start_run() {
  local name=$1
  shift
  mkdir "$WORK/$name"
  "$VNECT" run --input "$URL" --model lite --json "$WORK/$name/poses.jsonl" \
    --bvh "$WORK/$name/motion.bvh" "$@" 2> "$WORK/$name.log" &
  RUN_PID=$!
  BACKGROUND_PIDS+=("$RUN_PID")
}

# expect_lost NAME: the run ended on its own with exit 1 and a message naming the frame, and its
# outputs hold the frames before it.
expect_lost() {
  local status=0
  wait "$RUN_PID" || status=$?
  cat "$WORK/$1.log"
  [ "$status" -eq 1 ] || fail "$1: exit status $status, expected 1"
  local frame
  frame=$(sed -n "s/.*stream '.*' stopped delivering frames at frame \([0-9]*\) .*/\1/p" "$WORK/$1.log")
  [ -n "$frame" ] || fail "$1: no message naming the frame"
  local held
  held=$(python3 "$CHECK" --json "$WORK/$1/poses.jsonl" --bvh "$WORK/$1/motion.bvh") ||
    { echo "$held"; fail "$1 outputs"; }
  echo "$1: exit 1 at frame $frame; the outputs hold $held processed frames"
}

# The server is killed.
start_server
start_run dropped
wait_for_lines "$WORK/dropped/poses.jsonl.tmp" 20
kill -KILL "$SERVER_PID"
expect_lost dropped

# The server stops sending but keeps the connection open.
start_server
start_run stalled
wait_for_lines "$WORK/stalled/poses.jsonl.tmp" 20
kill -STOP "$SERVER_PID"
stalled_at=$SECONDS
expect_lost stalled
waited=$((SECONDS - stalled_at))
kill -KILL "$SERVER_PID"
kill -CONT "$SERVER_PID" 2>/dev/null || true
[ "$waited" -le 20 ] || fail "stalled: the run took $waited s to notice"
echo "stalled: noticed within $waited s"

# The server goes away and comes back; the run reconnects.
start_server
start_run reconnect --reconnect
wait_for_lines "$WORK/reconnect/poses.jsonl.tmp" 20
kill -KILL "$SERVER_PID"
before=$(wc -l < "$WORK/reconnect/poses.jsonl.tmp")
sleep 2
kill -0 "$RUN_PID" 2>/dev/null || { cat "$WORK/reconnect.log"; fail "--reconnect: the run ended"; }
start_server
wait_for_lines "$WORK/reconnect/poses.jsonl.tmp" $((before + 20))
grep -q "reconnected" "$WORK/reconnect.log" || fail "--reconnect: no 'reconnected' message"
interrupt_and_expect_clean_exit "$RUN_PID" "$WORK/reconnect.log"
cat "$WORK/reconnect.log"
held=$(python3 "$CHECK" --json "$WORK/reconnect/poses.jsonl" --bvh "$WORK/reconnect/motion.bvh") ||
  { echo "$held"; fail "--reconnect outputs"; }
[ "$held" -ge $((before + 20)) ] || fail "--reconnect: $held frames, fewer than before + 20"
echo "--reconnect: $before frames before the server went, $held in all after reconnecting"
echo "PASSED"
