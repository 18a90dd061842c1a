#!/usr/bin/env bash
# CI test: `vnect run --vmc` on the shared video, received by liblo's own `oscdump` (a real OSC
# receiver): one /VMC/Ext/OK 1 per tracked frame of the pose lines, 16 bones per frame, and the
# root in front of the camera (Unity frame: z < 0) at a plausible distance (1–6 m).
# Usage: vmc_oscdump_test.sh VNECT_BINARY DATA_DIR
# Skipped (77) without oscdump, a failure under CI (scripts/setup.sh installs it).
set -euo pipefail
VNECT=$1
DATA=$2
source "$(dirname "$0")/script_test_lib.sh"
command -v oscdump >/dev/null || skip "oscdump is not installed (Debian package liblo-tools)"
PORT=$(free_port udp)
oscdump -L "$PORT" > "$WORK/dump.txt" 2>&1 &
DUMP_PID=$!
BACKGROUND_PIDS+=("$DUMP_PID")
sleep 0.5
# At the video's own rate, as a camera would send: a receiver is not flooded faster than live.
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --model lite --max-frames 50 \
  --realtime --vmc "$PORT" --json "$WORK/poses.jsonl" --quiet
sleep 0.5
kill "$DUMP_PID"; wait "$DUMP_PID" 2>/dev/null || true

tracked=$(grep -c '"state":"tracked"' "$WORK/poses.jsonl" || true)
ok=$(grep -c '/VMC/Ext/OK i 1' "$WORK/dump.txt" || true)
bones=$(grep -c '/VMC/Ext/Bone/Pos sfffffff' "$WORK/dump.txt" || true)
echo "tracked frames $tracked, /VMC/Ext/OK 1 received $ok, bone messages $bones"
[ "$tracked" -gt 0 ] || fail "no tracked frame"
[ "$ok" -eq "$tracked" ] || fail "expected $tracked OK messages"
[ "$bones" -eq $((16 * tracked)) ] || fail "expected $((16 * tracked)) bone messages"
# Root position: `/VMC/Ext/Root/Pos sfffffff "root" x y z qx qy qz qw`.
awk '/\/VMC\/Ext\/Root\/Pos/ { z = $(NF - 4); n++; if (z > -1.0 || z < -6.0) bad++ }
     END { printf "root z: %d messages, %d outside [-6, -1] m\n", n, bad; exit (n > 0 && bad == 0) ? 0 : 1 }' \
  "$WORK/dump.txt" || { grep -m3 Root/Pos "$WORK/dump.txt"; fail "root not in front of the camera"; }
echo "PASSED"
