#!/usr/bin/env bash
# Grounding on the shared real videos (issue 13's "must show" on video; docs/fitting.md,
# "Grounding"): for each video, `vnect run --json --bvh` with the feet locked and without, then per
# run: the first frame whose floor is known, how far its normal moves after that (max, degrees), the
# share of the tracked frames from then on whose lowest foot point of "joints_3d_world" is within
# 30 mm of the floor (scripts/grounding_video_metrics.py), the share of all BVH frames whose lowest
# foot joint is within 3 cm of the grid when three.js's BVHLoader plays the file
# (tools/js/check_bvh_floor.mjs), and the median distance of the fitted skeleton's projection to
# the network's confident keypoints (14 evaluation joints, confidence >= 0.5), px, and the jitter
# (mean |second difference|, camera space, mm/frame²) of the root and of all joints.
# Usage: bash scripts/grounding_videos.sh [VIDEO_NAME...]   (default: all five below)
#   env: VNECT=build/apps/vnect/vnect, DATA=../shared/data, KEEP=dir (keep the runs there),
#   RUN_ARGS="..." (more `vnect run` arguments for every run).
set -euo pipefail
cd "$(dirname "$0")/.."
VNECT=${VNECT:-build/apps/vnect/vnect}
DATA=${DATA:-../shared/data}
[ -x "$VNECT" ] || { echo "grounding_videos.sh: no vnect binary at $VNECT (build first)" >&2; exit 1; }
command -v node >/dev/null && [ -d tools/js/node_modules/three ] ||
  { echo "grounding_videos.sh: needs node and tools/js/node_modules (scripts/setup.sh)" >&2; exit 1; }
VIDEOS=("$@")
[ ${#VIDEOS[@]} -gt 0 ] || VIDEOS=(single_person_white_bg walk_jump_park_static taiji_indoor
                                    squats_5fps basketball_two_people_static)
WORK=${KEEP:-$(mktemp -d)}
mkdir -p "$WORK"
[ -n "${KEEP:-}" ] || trap 'rm -rf "$WORK"' EXIT
# label and the `vnect run` flags that make it.
MODES=("unlocked:--no-lock-feet" "locked:--lock-feet")

printf '%-30s %-9s %12s %13s %15s %13s %9s %11s %12s\n' video feet floor_known normal_moves \
  on_floor_world on_grid_bvh kp_px root_jitter joint_jitter
for video in "${VIDEOS[@]}"; do
  input="$DATA/video/$video.mp4"
  [ -f "$input" ] || { echo "grounding_videos.sh: no video $input" >&2; exit 1; }
  size=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=s=x:p=0 \
    "$input")
  for mode in "${MODES[@]}"; do
    label=${mode%%:*}
    flags=${mode#*:}
    out="$WORK/$video.$label"
    # shellcheck disable=SC2086  # the flags are words.
    "$VNECT" run --input "$input" $flags ${RUN_ARGS:-} --json "$out.jsonl" --bvh "$out.bvh" \
      --quiet
    metrics=$(python3 scripts/grounding_video_metrics.py "$out.jsonl" --image-size "$size" --json)
    # The three.js share is printed in any case; a share below 0 never fails.
    grid=$(node tools/js/check_bvh_floor.mjs "$out.bvh" 0 3 | grep -o '([0-9.]* %)' | tr -d '()% ')
    python3 - "$video" "$label" "$grid" "$metrics" <<'EOF'
import json, sys
video, label, grid, metrics = sys.argv[1], sys.argv[2], sys.argv[3], json.loads(sys.argv[4])
def pct(x): return "-" if x is None or x != x else f"{100 * x:.1f} %"
def deg(x): return "-" if x is None else f"{x:.2f}"
known = metrics["floor_known_frame"]
print(f"{video:30s} {label:9s} {'-' if known is None else known:>12} "
      f"{deg(metrics.get('normal_moves_max_deg')):>13} {pct(metrics['on_floor_fraction']):>15} "
      f"{grid + ' %':>13} {metrics['reprojection_median_px']:>9.2f} "
      f"{metrics['root_jitter_mm']:>11.2f} {metrics['joint_jitter_mm']:>12.2f}")
EOF
  done
done
