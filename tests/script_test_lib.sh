# Sourced by the shell tests in tests/: a scratch folder, background processes that are killed on
# exit, "skipped" that is a failure under CI, free ports, and the shared video looped.
# After sourcing: $WORK exists and is removed at exit, with every PID in BACKGROUND_PIDS killed.

# Exit 77 (ctest: skipped) when an optional consumer is missing, except under CI (CI=true; .ci/run
# sets it), where scripts/setup.sh must have installed it, so a missing one is a failure.
skip() {
  if [ "${CI:-}" = "true" ]; then echo "FAILED (CI): $1"; exit 1; fi
  echo "SKIPPED: $1"; exit 77
}

fail() { echo "FAILED: $1"; exit 1; }

WORK=$(mktemp -d)
BACKGROUND_PIDS=()
cleanup_script_test() {
  for pid in "${BACKGROUND_PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  rm -rf "$WORK"
}
trap cleanup_script_test EXIT

# free_port tcp|udp: a loopback port nobody uses now (the kernel picks it).
free_port() {
  local kind=SOCK_STREAM
  [ "$1" = "udp" ] && kind=SOCK_DGRAM
  python3 -c "import socket; s = socket.socket(socket.AF_INET, socket.$kind); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])"
}

# loop_video SRC TIMES OUT: SRC played TIMES times in a row, without re-encoding.
loop_video() {
  ffmpeg -loglevel error -stream_loop $(($2 - 1)) -i "$1" -c copy -y "$3"
}

# interrupt_and_expect_clean_exit PID LOG: Ctrl-C (SIGINT) must end a run with exit status 0.
interrupt_and_expect_clean_exit() {
  kill -INT "$1"
  local status=0
  wait "$1" || status=$?
  [ "$status" -eq 0 ] || { cat "$2"; fail "vnect run exited $status after SIGINT"; }
}

# Reads the outputs of a run back (tests/check_run_outputs.py): pose lines parse, the BVH's frame
# count matches its motion lines, the overlay decodes.
CHECK="$(dirname "${BASH_SOURCE[0]}")/check_run_outputs.py"

# expect_outputs_hold DIR FRAMES LABEL: DIR holds exactly poses.jsonl, motion.bvh and overlay.mp4
# (no temporary left), each with FRAMES frames.
expect_outputs_hold() {
  local held leftovers
  held=$(python3 "$CHECK" --json "$1/poses.jsonl" --bvh "$1/motion.bvh" --overlay "$1/overlay.mp4" \
    --frames "$2") || { echo "$held"; fail "$3: outputs"; }
  leftovers=$(ls -A "$1" | grep -v -x -e poses.jsonl -e motion.bvh -e overlay.mp4 || true)
  [ -z "$leftovers" ] || fail "$3: temporaries left: $leftovers"
}

# expect_viewer_draws POSES MIN_FRAMES MODES WHAT: the web viewer (tools/web/viewer.html) in
# headless Chromium, its WebSocket answered with the pose lines of POSES, passes
# tools/js/check_viewer.mjs's checks for MODES; needs SRC (the source tree). Where Chromium or
# playwright-core is missing it says so and returns (a failure under CI).
expect_viewer_draws() {
  local chromium=${CHROMIUM:-/usr/bin/chromium}
  if [ ! -d "$SRC/tools/js/node_modules/playwright-core" ] || [ ! -x "$chromium" ]; then
    [ "${CI:-}" = "true" ] && fail "Chromium or playwright-core is not installed"
    echo "Chromium or playwright-core not installed: the viewer not checked"
    return 0
  fi
  # The port is never opened: Playwright answers the page's WebSocket itself.
  CHROMIUM=$chromium node "$SRC/tools/js/check_viewer.mjs" "$SRC/tools/web/viewer.html" 8765 "$2" \
    "$3" "$1" || fail "the viewer does not draw $4"
}
