#!/usr/bin/env bash
# Partial views (issue 14; docs/fitting.md, "Partial views"): makes the two cut-down copies of the
# shared video with FFmpeg, runs `vnect run --json` on them, on the uncropped video and on the
# desk-style clip, and prints the measures of scripts/partial_view_metrics.py.
#   bash scripts/partial_views.sh [OUT_DIR] [extra vnect run flags, e.g. --lower-body sit]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
data="$root/../shared/data/video"
out="${1:-/tmp/vnect_partial_views}"
shift || true
vnect="${VNECT:-$root/build/apps/vnect/vnect}"
metrics="$root/scripts/partial_view_metrics.py"
mkdir -p "$out"

# Head to hips: the top 300 rows (the issue's crop).
ffmpeg -v error -y -i "$data/single_person_white_bg.mp4" -vf crop=960:300:0:0 "$out/upper.mp4"
# Walking out of the left side and back: the white 304 px strip around her, padded with white to
# 1264 px, seen through a 480 px window that moves right (she moves left): centred until 1 s,
# half out 2–3.5 s, wholly out 4–5 s, back in the centre from 6.5 s.
x='if(lt(t,1),408,if(lt(t,2),408+242*(t-1),if(lt(t,3.5),650,if(lt(t,4),650+268*(t-3.5),if(lt(t,5),784,if(lt(t,6.5),784-250.67*(t-5),408))))))'
ffmpeg -v error -y -i "$data/single_person_white_bg.mp4" \
  -vf "crop=304:540:328:0,pad=1264:540:480:0:white,crop=480:540:'$x':0" -an "$out/walkout.mp4"
# The uncropped run's camera (54° over 540 rows) for the crop, in OpenCV's convention (principal
# point 0.5 px less than the project's).
f=$(python3 -c 'import math; print(270 / math.tan(math.radians(27)))')
cat > "$out/upper_camera.yml" <<EOF
%YAML:1.0
---
camera_matrix: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [$f, 0., 479.5, 0., $f, 269.5, 0., 0., 1.]
image_width: 960
image_height: 300
EOF

run() { "$vnect" run --quiet "$@"; }
run --input "$data/single_person_white_bg.mp4" --json "$out/full.jsonl" "$@"
run --input "$out/upper.mp4" --json "$out/upper.jsonl" "$@"
run --input "$out/upper.mp4" --camera "$out/upper_camera.yml" --json "$out/upper_same_camera.jsonl" "$@"
run --input "$out/walkout.mp4" --json "$out/walkout.jsonl" "$@"
run --input "$data/upper_body_thumbs_up.mp4" --json "$out/desk.jsonl" "$@"

echo "== full video"; python3 "$metrics" "$out/full.jsonl" --image-size 960x540
echo "== top 300 rows, 54° over them"
python3 "$metrics" "$out/upper.jsonl" --image-size 960x300 --reference "$out/full.jsonl"
echo "== top 300 rows, the full video's camera"
python3 "$metrics" "$out/upper_same_camera.jsonl" --image-size 960x300 --focal-px "$f" \
  --principal-point 480,270 --reference "$out/full.jsonl"
echo "== walking out of the frame and back"
python3 "$metrics" "$out/walkout.jsonl" --image-size 480x540
echo "== desk clip"; python3 "$metrics" "$out/desk.jsonl" --image-size 1280x720
