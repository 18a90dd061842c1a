#!/usr/bin/env bash
# CI test of the live path: FFmpeg serves the shared video as an MJPEG stream over HTTP at its own
# frame rate (a network camera); `vnect run` reads the URL, timestamps frames on arrival, drops
# frames when it falls behind (and counts them), tracks the person, and ends by itself when the
# stream stops: with exit status 1 and a message, since a stream that stops is a loss to it.
# Usage: live_stream_test.sh VNECT_BINARY DATA_DIR
set -euo pipefail
VNECT=$1
DATA=$2
source "$(dirname "$0")/script_test_lib.sh"
PORT=$(free_port tcp)
URL="http://127.0.0.1:$PORT/feed.mjpg"
ffmpeg -loglevel error -re -i "$DATA/video/single_person_white_bg.mp4" -f mpjpeg -q:v 3 \
  -listen 1 "$URL" &
SERVER_PID=$!
BACKGROUND_PIDS+=("$SERVER_PID")
sleep 1
status=0
"$VNECT" run --input "$URL" --model lite --json "$WORK/poses.jsonl" 2> "$WORK/summary.txt" ||
  status=$?
wait "$SERVER_PID" || true
cat "$WORK/summary.txt"
[ "$status" -eq 1 ] || fail "exit status $status when the stream stopped, expected 1"
grep -q "stopped delivering frames" "$WORK/summary.txt" || fail "no message saying the stream stopped"

# 208 frames were sent; the summary says how many were processed and dropped.
read -r frames tracked dropped < <(sed -n 's/^frames \([0-9]*\), tracked \([0-9]*\) .*dropped \([0-9]*\),.*/\1 \2 \3/p' \
  "$WORK/summary.txt")
lines=$(grep -c . "$WORK/poses.jsonl")
echo "processed $frames (pose lines $lines), tracked $tracked, dropped $dropped"
[ "$lines" -eq "$frames" ] || fail "$lines pose lines for $frames frames"
total=$((frames + dropped))
# A stream may lose a frame or two at its start; nothing may be invented.
[ "$total" -ge 200 ] && [ "$total" -le 208 ] || fail "processed + dropped = $total, sent 208"
[ "$tracked" -ge $((frames * 9 / 10)) ] || fail "only $tracked of $frames frames tracked"
# Arrival timestamps strictly increase and span about the stream's 8.3 s.
python3 - "$WORK/poses.jsonl" <<'PY'
import json, sys
stamps = [json.loads(line)["timestamp_us"] for line in open(sys.argv[1])]
assert all(b > a for a, b in zip(stamps, stamps[1:])), "timestamps do not increase"
span = (stamps[-1] - stamps[0]) / 1e6
print(f"timestamps span {span:.2f} s")
assert 6.0 < span < 12.0, f"span {span:.2f} s is not the stream's ~8.3 s"
PY
echo "PASSED"
