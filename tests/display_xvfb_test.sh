#!/usr/bin/env bash
# CI test: `vnect run --display` opens a real window and shows the overlay. Runs under a virtual X
# server (Xvfb), replays the shared video at its frame rate (--realtime), screenshots the window
# "vnect" with FFmpeg's x11grab and checks that it shows the video (mostly its white background) with
# the drawn skeleton (the overlay's red right side and blue left side); then Ctrl-C (SIGINT) must end
# the run cleanly (exit 0).
# Usage: display_xvfb_test.sh VNECT_BINARY DATA_DIR
# Skipped (77) without xvfb-run/xwininfo, a failure under CI (scripts/setup.sh installs them).
set -euo pipefail
VNECT=$1
DATA=$2
source "$(dirname "$0")/script_test_lib.sh"
command -v xvfb-run >/dev/null || skip "xvfb-run is not installed (Debian package xvfb)"
command -v xwininfo >/dev/null || skip "xwininfo is not installed (Debian package x11-utils)"

if [ -z "${VNECT_IN_XVFB:-}" ]; then
  VNECT_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1920x1080x24" bash "$0" "$@"
fi

# The video looped 4 times (33 s at its frame rate), so that the run is still going when SIGINT comes.
loop_video "$DATA/video/single_person_white_bg.mp4" 4 "$WORK/loop.mp4"
export XDG_RUNTIME_DIR=$WORK  # Qt wants one; the test has no session.
"$VNECT" run --input "$WORK/loop.mp4" --model lite --realtime --display \
  --quiet 2> "$WORK/run.err" &
RUN_PID=$!
BACKGROUND_PIDS+=("$RUN_PID")
window_geometry() {  # x y width height of the window "vnect" once it is on screen
  local info
  info=$(xwininfo -name vnect 2>/dev/null) || return 1
  [ "$(awk '/Map State/ {print $3}' <<< "$info")" = "IsViewable" ] || return 1
  awk '/Absolute upper-left X/ {x=$4} /Absolute upper-left Y/ {y=$4}
       /Width:/ {w=$2} /Height:/ {h=$2} END {print x, y, w, h}' <<< "$info"
}
for _ in $(seq 150); do
  window_geometry > /dev/null && break
  kill -0 "$RUN_PID" 2>/dev/null || { cat "$WORK/run.err"; fail "vnect run exited early"; }
  sleep 0.1
done
# Let it show frames with a tracked person (the window takes the picture's size on the first one).
sleep 2
geometry=$(window_geometry) || { cat "$WORK/run.err"; fail "no window named 'vnect' appeared"; }
read -r x y w h <<< "$geometry"
echo "window 'vnect' at $x,$y size ${w}x$h"
ffmpeg -loglevel error -f x11grab -video_size "${w}x${h}" -i "$DISPLAY+$x,$y" -frames:v 1 \
  -f rawvideo -pix_fmt rgb24 -y "$WORK/shot.rgb"
python3 - "$WORK/shot.rgb" <<'PY'
import sys
data = open(sys.argv[1], "rb").read()
n = len(data) // 3
white = red = blue = 0
for i in range(0, 3 * n, 3):
    r, g, b = data[i], data[i + 1], data[i + 2]
    if r > 200 and g > 200 and b > 200: white += 1
    elif r > 150 and g < 90 and b < 90: red += 1
    elif b > 150 and r < 90 and g < 140: blue += 1
print(f"{n} pixels: {100 * white / n:.1f}% white, {red} red, {blue} blue")
ok = white > 0.4 * n and red > 200 and blue > 200
sys.exit(0 if ok else 1)
PY
interrupt_and_expect_clean_exit "$RUN_PID" "$WORK/run.err"
echo "PASSED"
