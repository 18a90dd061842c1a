#!/usr/bin/env bash
# The back end against the raw per-frame baseline on every shared mocap clip, under every named
# noise setting of `vnect synth` and with and without the true stature (issue 13's "must show";
# issue 2's table is the default-noise, no-height part of it). For each BVH under
# ../shared/data/bvh and each setting: `vnect synth --noise S --info` -> `vnect fit --raw`,
# `vnect fit` and `vnect fit --person-height-mm <true stature>` -> `vnect eval --json`; then the
# tables go into README.md between the grounding-table markers (and issue 2's between the
# backend-table markers), or are printed with --print.
# Usage: bash scripts/grounding_table.sh [--print] [--only-default]
#   --only-default: default noise and no height only, and only issue 2's table (what
#   scripts/backend_table.sh runs).
#   env: VNECT=build/apps/vnect/vnect, DATA=../shared/data, JOBS=2 (clips run in parallel, under
#   nice), NOISE="default half ..." (default: every setting of `vnect synth --list-noise`),
#   CLIPS=regex (only clips whose path matches), KEEP=dir (keep the per-clip JSON there).
set -euo pipefail
cd "$(dirname "$0")/.."
VNECT=${VNECT:-build/apps/vnect/vnect}
DATA=${DATA:-../shared/data}
JOBS=${JOBS:-2}
DOC=README.md
PRINT=0
ONLY_DEFAULT=0
for arg in "$@"; do
  case "$arg" in
    --print) PRINT=1 ;;
    --only-default) ONLY_DEFAULT=1 ;;
    *) echo "grounding_table.sh: unknown argument $arg" >&2; exit 2 ;;
  esac
done
[ -x "$VNECT" ] || { echo "grounding_table.sh: no vnect binary at $VNECT (build first)" >&2; exit 1; }
if [ "$ONLY_DEFAULT" = 1 ]; then
  NOISE=default
  HEIGHTS=none
else
  # The names, from the one table of them (SynthNoiseSettings in synthetic_observations.cc).
  NOISE=${NOISE:-$("$VNECT" synth --list-noise | tr '\n' ' ')}
  HEIGHTS="none true"
fi
[ -n "$NOISE" ] || { echo "grounding_table.sh: no noise settings found" >&2; exit 1; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
RESULTS=${KEEP:-$WORK/results}
mkdir -p "$RESULTS"
export VNECT DATA WORK RESULTS HEIGHTS

# One clip under one setting: writes $RESULTS/<n>.<setting>.json with the clip's facts and the
# eval of raw, fit (no height) and, unless HEIGHTS=none, fit at the true stature.
# A result already in $RESULTS (KEEP from an interrupted run) is kept.
run_one() {
  local index=$1 clip=$2 noise=$3
  local result="$RESULTS/$index.$noise.json" dir="$WORK/$index.$noise"
  [ -s "$result" ] && return 0
  mkdir -p "$dir"
  "$VNECT" synth --bvh "$clip" --noise "$noise" --out "$dir/obs.jsonl" --truth "$dir/truth.jsonl" \
    --info "$dir/info.json" 2>/dev/null
  "$VNECT" fit --observations "$dir/obs.jsonl" --out "$dir/raw.jsonl" --raw 2>/dev/null
  "$VNECT" fit --observations "$dir/obs.jsonl" --out "$dir/fit.jsonl" 2>/dev/null
  local preds=("$dir/raw.jsonl" "$dir/fit.jsonl")
  if [ "$HEIGHTS" != none ]; then
    local stature
    stature=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["stature_mm"])' "$dir/info.json")
    "$VNECT" fit --observations "$dir/obs.jsonl" --out "$dir/fit_height.jsonl" \
      --person-height-mm "$stature" 2>/dev/null
    preds+=("$dir/fit_height.jsonl")
  fi
  # One eval for all (the binary's start-up, ~0.45 s of CPU here, is most of an eval's time).
  "$VNECT" eval --truth "$dir/truth.jsonl" --json --pred "${preds[@]}" > "$dir/evals.jsonl"
  python3 - "$clip" "$noise" "$dir" > "$result.part" <<'PY'
import json, sys
clip, noise, d = sys.argv[1:4]
evals = [json.loads(line) for line in open(f"{d}/evals.jsonl")]
print(json.dumps({"clip": clip, "noise": noise, "info": json.load(open(f"{d}/info.json")),
                  "raw": evals[0], "fit": evals[1], "fit_height": evals[2] if len(evals) > 2 else None}))
PY
  mv "$result.part" "$result"
  rm -rf "$dir"
}
export -f run_one

reused=$(find "$RESULTS" -name '*.json' | wc -l)
start=$(date +%s)
# Clips numbered in name order (the result files' names), run largest file first so that the
# parallel jobs end together.
find "$DATA/bvh" -name '*.bvh' | sort | { if [ -n "${CLIPS:-}" ]; then grep -E "$CLIPS"; else cat; fi; } |
  awk '{ print NR, $0 }' | while read -r index clip; do echo "$(stat -c %s "$clip") $index $clip"; done |
  sort -k1,1nr | awk -v noise="$NOISE" '{ n = split(noise, s, " "); for (i = 1; i <= n; ++i) print $2, $3, s[i] }' |
  nice xargs -P "$JOBS" -L 1 bash -c 'run_one "$0" "$1" "$2"'
elapsed=$(( $(date +%s) - start ))

python3 scripts/grounding_tables.py --data "$DATA" --results "$RESULTS" --elapsed-s "$elapsed" \
  --jobs "$JOBS" --reused "$reused" --commit "$(git rev-parse --short HEAD 2>/dev/null || true)" \
  $([ "$ONLY_DEFAULT" = 1 ] && echo --only-default) \
  $([ "$PRINT" = 1 ] && echo --print || echo --doc "$DOC")
