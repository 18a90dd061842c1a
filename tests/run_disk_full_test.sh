#!/usr/bin/env bash
# CI test: the disk fills during a run. A file size limit (RLIMIT_FSIZE, `ulimit -f`, with SIGXFSZ
# ignored so that writes fail with EFBIG as on a full disk) stands in for a full disk. `vnect run`
# stops with a message naming the output and exits 1; no file appears under the final name of the
# output that could not be written, and no temporary is left. An output that fits is finished for
# the frames done.
# Usage: run_disk_full_test.sh VNECT_BINARY DATA_DIR
set -euo pipefail
VNECT=$1
DATA=$2
source "$(dirname "$0")/script_test_lib.sh"
VIDEO="$DATA/video/single_person_white_bg.mp4"

# run_limited KBYTES LOG ARGS...: `vnect run` with files limited to KBYTES kB.
run_limited() {
  local kbytes=$1 log=$2
  shift 2
  local status=0
  (trap '' XFSZ; ulimit -f "$kbytes"; exec "$VNECT" run --input "$VIDEO" --model lite --quiet "$@") \
    2> "$log" || status=$?
  cat "$log"
  return "$status"
}

# Pose lines (~2 kB a frame) outgrow 100 kB within 60 frames; the BVH (~1 kB a frame) fits.
mkdir "$WORK/json"
status=0
run_limited 100 "$WORK/json.log" --max-frames 60 --json "$WORK/json/poses.jsonl" \
  --bvh "$WORK/json/motion.bvh" || status=$?
[ "$status" -eq 1 ] || fail "--json over the limit: exit status $status, expected 1"
grep -q "disk full" "$WORK/json.log" || fail "--json over the limit: no message"
[ ! -e "$WORK/json/poses.jsonl" ] || fail "a partial poses.jsonl was left under its final name"
frames=$(python3 "$CHECK" --bvh "$WORK/json/motion.bvh") || { echo "$frames"; fail "BVH"; }
[ "$frames" -lt 60 ] || fail "the run went on to frame 60 after the pose lines failed"
leftovers=$(ls -A "$WORK/json" | grep -v -x motion.bvh || true)
[ -z "$leftovers" ] || fail "--json over the limit: left $leftovers"
echo "--json over the limit: stopped after $frames frames, exit 1, no poses.jsonl, the BVH holds them"

# The overlay video (MPEG-4, ~20 kB a frame) outgrows 200 kB.
mkdir "$WORK/overlay"
status=0
run_limited 200 "$WORK/overlay.log" --max-frames 30 --overlay "$WORK/overlay/overlay.mp4" ||
  status=$?
[ "$status" -eq 1 ] || fail "--overlay over the limit: exit status $status, expected 1"
grep -q "disk full" "$WORK/overlay.log" || fail "--overlay over the limit: no message"
[ -z "$(ls -A "$WORK/overlay")" ] || fail "--overlay over the limit: left $(ls -A "$WORK/overlay")"
echo "--overlay over the limit: exit 1, nothing left"
echo "PASSED"
