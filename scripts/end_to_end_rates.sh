#!/usr/bin/env bash
# Whole-process frame rates of `vnect run` (frames / the process's wall time, 3 runs each, the
# median) on the shared video: full and lite, with and without --hands (Holistic's hand network
# and, with --hand-model lite, MediaPipe Hands' lighter one), and two and four people
# (the video beside its mirror; that stacked twice). Run it on a quiet machine; compare only
# numbers from one run. Usage: bash scripts/end_to_end_rates.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
VNECT=${1:-build}/apps/vnect/vnect
VIDEO=../shared/data/video/single_person_white_bg.mp4
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
ffmpeg -v error -i "$VIDEO" -filter_complex "[0]hflip[m];[0][m]hstack" -an "$WORK/two.mp4"
ffmpeg -v error -i "$WORK/two.mp4" -filter_complex "[0][0]vstack" -an "$WORK/four.mp4"
FRAMES=$(ffprobe -v error -select_streams v -count_frames -show_entries stream=nb_read_frames \
  -of csv=p=0 "$VIDEO")

rate() {  # NAME ARGS...: one line, the three rates, their median and the summary's stage lines.
  local name=$1 rates=() start end
  shift
  for _ in 1 2 3; do
    start=$(date +%s.%N)
    "$VNECT" run "$@" --json "$WORK/poses.jsonl" > "$WORK/summary.txt" 2>&1 ||
      { echo "$name: vnect run failed"; tail -3 "$WORK/summary.txt"; exit 1; }
    end=$(date +%s.%N)
    rates+=("$(echo "$FRAMES / ($end - $start)" | bc -l)")
  done
  printf '%s: median %.1f frames/s (%s); p50 ms: %s\n' "$name" \
    "$(printf '%s\n' "${rates[@]}" | sort -n | sed -n 2p)" "$(printf '%.1f ' "${rates[@]}")" \
    "$(awk '/^  (cnn|hands|back end) / {printf "%s %s; ", $1 ($2 == "end" ? " end" : ""), ($2 == "end" ? $3 : $2)}' "$WORK/summary.txt")"
}
rate "full, 1 person" --input "$VIDEO" --model full
rate "full, 1 person, --hands" --input "$VIDEO" --model full --hands
rate "lite, 1 person" --input "$VIDEO" --model lite
rate "lite, 1 person, --hands" --input "$VIDEO" --model lite --hands
rate "full, 1 person, --hands --hand-model lite" --input "$VIDEO" --model full --hands --hand-model lite
rate "lite, 1 person, --hands --hand-model lite" --input "$VIDEO" --model lite --hands --hand-model lite
rate "full, 2 people" --input "$WORK/two.mp4" --model full --max-people 2
rate "full, 4 people" --input "$WORK/four.mp4" --model full --max-people 4
