#!/usr/bin/env bash
# Soak of the live path (a benchmark, not CI): `vnect run --realtime --websocket` on the shared
# video looped, for DURATION_S seconds, with a WebSocket client that reads far slower than the pose
# lines come and one that reconnects every few seconds. Records the process's RSS every 10 s and,
# at the end, the pipeline's summary (frames, drops, the output stage's p50/p99) and the
# WebSocket server's sent/dropped counts.
# Usage: scripts/soak_live.sh [DURATION_S (default 1800)] [OUT_DIR (default: a fresh temp dir)]
# Needs a built build/apps/vnect/vnect. NO_CLIENTS=1: the same run with no client (the baseline
# for the output stage's times).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DURATION_S=${1:-1800}
OUT=${2:-$(mktemp -d -t vnect_soak.XXXXXX)}
mkdir -p "$OUT"
VNECT=${VNECT:-$ROOT/build/apps/vnect/vnect}
VIDEO=${VIDEO:-$ROOT/../shared/data/video/single_person_white_bg.mp4}
RECONNECT_EVERY_S=${RECONNECT_EVERY_S:-3}
PIDS=()
trap 'for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done' EXIT

# The video looped to last the soak (8.3 s a loop), without re-encoding.
loops=$(( DURATION_S * 10 / 83 + 2 ))
ffmpeg -loglevel error -stream_loop $((loops - 1)) -i "$VIDEO" -c copy -y "$OUT/looped.mp4"
PORT=$(python3 -c "import socket; s = socket.socket(); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])")

"$VNECT" run --input "$OUT/looped.mp4" --realtime --model lite --websocket "$PORT" \
  2> "$OUT/vnect.log" &
VNECT_PID=$!
PIDS+=("$VNECT_PID")
for _ in $(seq 300); do
  python3 -c "import socket; socket.create_connection(('127.0.0.1', $PORT), 1)" 2>/dev/null && break
  sleep 0.2
done
touch "$OUT/slow_client.log" "$OUT/reconnecting_client.log"
if [ -z "${NO_CLIENTS:-}" ]; then
  python3 "$ROOT/scripts/soak_clients.py" slow 127.0.0.1 "$PORT" "$OUT/slow_client.log" &
  PIDS+=("$!")
  python3 "$ROOT/scripts/soak_clients.py" reconnecting 127.0.0.1 "$PORT" "$RECONNECT_EVERY_S" \
    "$OUT/reconnecting_client.log" &
  PIDS+=("$!")
fi

echo "elapsed_s rss_kb" > "$OUT/rss.txt"
start=$SECONDS
while [ $((SECONDS - start)) -lt "$DURATION_S" ] && kill -0 "$VNECT_PID" 2>/dev/null; do
  rss=$(awk '/^VmRSS/ {print $2}' "/proc/$VNECT_PID/status")
  echo "$((SECONDS - start)) $rss" >> "$OUT/rss.txt"
  sleep 10
done
kill -INT "$VNECT_PID"
status=0
wait "$VNECT_PID" || status=$?
echo "vnect run exit status $status after $((SECONDS - start)) s" | tee -a "$OUT/vnect.log"

python3 - "$OUT" <<'PY'
import re, sys
out = sys.argv[1]
rss = [tuple(map(int, line.split())) for line in open(f"{out}/rss.txt").readlines()[1:]]
log = open(f"{out}/vnect.log").read()
print(f"soak: {rss[-1][0]} s; RSS (MB) at 60 s {next((r for t, r in rss if t >= 60), rss[0][1]) / 1024:.1f}, "
      f"at the end {rss[-1][1] / 1024:.1f}, max {max(r for _, r in rss) / 1024:.1f}")
late = [(t, r) for t, r in rss if t >= 60]
if len(late) > 2:
    n = len(late)
    mt = sum(t for t, _ in late) / n
    mr = sum(r for _, r in late) / n
    slope = sum((t - mt) * (r - mr) for t, r in late) / sum((t - mt) ** 2 for t, _ in late)
    print(f"RSS trend after the first minute: {slope * 3600 / 1024:+.1f} MB/hour")
for pattern in (r"frames \d+, .*", r"throughput .*", r"  output .*", r"  latency .*", r"websocket: .*"):
    for match in re.findall(pattern, log):
        print(match)
connections = [l for l in open(f"{out}/reconnecting_client.log") if "connection:" in l]
counts = [int(re.search(r"connection: (\d+) messages", l).group(1)) for l in connections]
gaps = [int(re.search(r"largest frame gap (\d+)", l).group(1)) for l in connections]
if counts:
    print(f"reconnecting client: {len(counts)} connections, messages per connection min {min(counts)} "
          f"median {sorted(counts)[len(counts) // 2]} max {max(counts)}, largest frame gap {max(gaps)}")
slow = open(f"{out}/slow_client.log").read().splitlines()
print(f"slow client: {slow[-1] if slow else 'no log'}")
PY
echo "logs in $OUT"
