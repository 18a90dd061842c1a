#!/usr/bin/env bash
# CI test: `vnect run --vmc` on the shared video, received by liblo's own `oscdump` (a real OSC
# receiver): one /VMC/Ext/OK 1 per tracked frame of the pose lines, 16 bones per frame, and the
# root in front of the camera (Unity frame: z < 0) at a plausible distance (1–6 m).
# Usage: vmc_oscdump_test.sh VNECT_BINARY DATA_DIR
# Exit 77 (skipped) without oscdump, except under CI (CI=true): scripts/setup.sh installs it.
set -euo pipefail
VNECT=$1
DATA=$2
command -v oscdump >/dev/null || {
  if [ "${CI:-}" = "true" ]; then echo "FAILED (CI): oscdump is missing (liblo-tools)"; exit 1; fi
  echo "SKIPPED: oscdump is not installed (Debian package liblo-tools)"; exit 77
}
WORK=$(mktemp -d)
DUMP_PID=""
cleanup() {
  if [ -n "$DUMP_PID" ]; then kill "$DUMP_PID" 2>/dev/null || true; fi
  rm -rf "$WORK"
}
trap cleanup EXIT
PORT=$(python3 -c 'import socket; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
oscdump -L "$PORT" > "$WORK/dump.txt" 2>&1 &
DUMP_PID=$!
sleep 0.5
# At the video's own rate, as a camera would send: a receiver is not flooded faster than live.
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --model lite --max-frames 50 \
  --realtime --vmc "$PORT" --json "$WORK/poses.jsonl" --quiet
sleep 0.5
kill "$DUMP_PID"; wait "$DUMP_PID" 2>/dev/null || true; DUMP_PID=""

tracked=$(grep -c '"state":"tracked"' "$WORK/poses.jsonl" || true)
ok=$(grep -c '/VMC/Ext/OK i 1' "$WORK/dump.txt" || true)
bones=$(grep -c '/VMC/Ext/Bone/Pos sfffffff' "$WORK/dump.txt" || true)
echo "tracked frames $tracked, /VMC/Ext/OK 1 received $ok, bone messages $bones"
[ "$tracked" -gt 0 ] || { echo "FAILED: no tracked frame"; exit 1; }
[ "$ok" -eq "$tracked" ] || { echo "FAILED: expected $tracked OK messages"; exit 1; }
[ "$bones" -eq $((16 * tracked)) ] || { echo "FAILED: expected $((16 * tracked)) bone messages"; exit 1; }
# Root position: `/VMC/Ext/Root/Pos sfffffff "root" x y z qx qy qz qw`.
awk '/\/VMC\/Ext\/Root\/Pos/ { z = $(NF - 4); n++; if (z > -1.0 || z < -6.0) bad++ }
     END { printf "root z: %d messages, %d outside [-6, -1] m\n", n, bad; exit (n > 0 && bad == 0) ? 0 : 1 }' \
  "$WORK/dump.txt" || { grep -m3 Root/Pos "$WORK/dump.txt"; echo "FAILED: root not in front of the camera"; exit 1; }
echo "PASSED"
