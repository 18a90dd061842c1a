#!/usr/bin/env bash
# CI test: the live viewer page (tools/web/viewer.html) in headless Chromium draws what
# `vnect run --websocket` serves. The shared video, looped 8 times (55 s, so that two slow browsers
# starting on a loaded machine still find the stream), is replayed at its own frame rate
# (--realtime), as a camera would deliver it, while tools/js/check_viewer.mjs opens the page, waits
# for 20 pose lines and for the floor to be known, and checks the drawing (a tracked, upright,
# person-sized skeleton standing on the floor grid, the grey mannequin in the same pose to its
# right; no console error; SCREENSHOT=x.png keeps a screenshot), and at the same time over HTTP with
# `vnect avatar`'s VRM in the mannequin's place (VRM_SCREENSHOT=y.png keeps one); then the run is stopped
# with SIGINT and must exit cleanly.
# Usage: viewer_chromium_test.sh VNECT_BINARY DATA_DIR SOURCE_DIR
# Skipped (77) without Chromium or tools/js/node_modules, a failure under CI (scripts/setup.sh
# installs both).
set -euo pipefail
VNECT=$1
DATA=$2
SOURCE=$3
JS=$SOURCE/tools/js
CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
source "$(dirname "$0")/script_test_lib.sh"
[ -d "$JS/node_modules/playwright-core" ] || skip "$JS/node_modules is missing; run 'npm ci' in tools/js"
[ -x "$CHROMIUM" ] || skip "$CHROMIUM is not installed (Debian package chromium)"
command -v node >/dev/null || skip "node is not installed"

PORT=$(free_port tcp)
loop_video "$DATA/video/single_person_white_bg.mp4" 8 "$WORK/loop.mp4"
"$VNECT" run --input "$WORK/loop.mp4" --model lite --realtime \
  --websocket "$PORT" --quiet 2> "$WORK/run.err" &
RUN_PID=$!
BACKGROUND_PIDS+=("$RUN_PID")
# The server is up once the port accepts connections (model loading takes a moment).
for _ in $(seq 100); do
  if (exec 3<>"/dev/tcp/127.0.0.1/$PORT") 2>/dev/null; then break; fi
  kill -0 "$RUN_PID" 2>/dev/null || { cat "$WORK/run.err"; fail "vnect run exited early"; }
  sleep 0.1
done
CHROMIUM=$CHROMIUM node "$JS/check_viewer.mjs" "$SOURCE/tools/web/viewer.html" "$PORT" 20 floor &
FILE_PAGE_PID=$!
BACKGROUND_PIDS+=("$FILE_PAGE_PID")
# At the same time, the page served over HTTP (modules do not load from file://) with `vnect
# avatar`'s VRM in the mannequin's place (?vrm=), on the same run.
mkdir -p "$WORK/site"
"$VNECT" avatar --out "$WORK/site/mannequin.vrm" 2> "$WORK/avatar.err" || { cat "$WORK/avatar.err"; fail "vnect avatar"; }
ln -s "$(cd "$SOURCE" && pwd)/tools" "$WORK/site/tools"
HTTP_PORT=$(free_port tcp)
python3 -m http.server "$HTTP_PORT" --bind 127.0.0.1 --directory "$WORK/site" 2> "$WORK/http.err" &
BACKGROUND_PIDS+=("$!")
for _ in $(seq 50); do
  if (exec 3<>"/dev/tcp/127.0.0.1/$HTTP_PORT") 2>/dev/null; then break; fi
  sleep 0.1
done
SCREENSHOT=${VRM_SCREENSHOT:-} CHROMIUM=$CHROMIUM node "$JS/check_viewer.mjs" \
  "http://127.0.0.1:$HTTP_PORT/tools/web/viewer.html?vrm=/mannequin.vrm" "$PORT" 20 floor,vrm
wait "$FILE_PAGE_PID" || fail "the viewer from file:// (above)"
interrupt_and_expect_clean_exit "$RUN_PID" "$WORK/run.err"
echo "PASSED"
