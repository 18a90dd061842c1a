#!/usr/bin/env bash
# The back end against the raw per-frame baseline on every shared mocap clip (issue 2's "must
# show"): for each BVH under ../shared/data/bvh, `vnect synth` (default noise) -> `vnect fit` and
# `vnect fit --raw` -> `vnect eval --json`, then a markdown table put into README.md between
# the backend-table markers (or printed with --print).
# Usage: bash scripts/backend_table.sh [--print]   (env: VNECT=build/apps/vnect/vnect, DATA=../shared/data)
set -euo pipefail
cd "$(dirname "$0")/.."
VNECT=${VNECT:-build/apps/vnect/vnect}
DATA=${DATA:-../shared/data}
DOC=README.md
[ -x "$VNECT" ] || { echo "backend_table.sh: no vnect binary at $VNECT (build first)" >&2; exit 1; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

TABLE="$WORK/table.md"
{
  echo "| clip | frames | MPJPE raw / fit (mm) | accel. error raw / fit (mm/frame²) | ratio | PCK@150 raw / fit | root depth err. raw / fit (mm) | bone std max fit (mm) | holds |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
} > "$TABLE"
holds=0
total=0
while IFS= read -r clip; do
  name=${clip#"$DATA/bvh/"}
  "$VNECT" synth --bvh "$clip" --out "$WORK/obs.jsonl" --truth "$WORK/truth.jsonl" 2>/dev/null
  "$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/fit.jsonl" 2>/dev/null
  "$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/raw.jsonl" --raw 2>/dev/null
  "$VNECT" eval --pred "$WORK/fit.jsonl" --truth "$WORK/truth.jsonl" --json > "$WORK/fit.json"
  "$VNECT" eval --pred "$WORK/raw.jsonl" --truth "$WORK/truth.jsonl" --json > "$WORK/raw.json"
  row=$(python3 - "$name" "$WORK/raw.json" "$WORK/fit.json" <<'PY'
import json, sys
name, raw, fit = sys.argv[1], json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
ratio = raw["accel_error_mm_per_frame2"] / max(fit["accel_error_mm_per_frame2"], 1e-9)
ok = (ratio >= 3 and fit["mpjpe_mm"] < raw["mpjpe_mm"] and fit["pck"] > raw["pck"]
      and fit["bone_length_std_max_mm"] <= 0.1)
print(f'| {name} | {fit["matched_frames"]} | {raw["mpjpe_mm"]:.1f} / {fit["mpjpe_mm"]:.1f} | '
      f'{raw["accel_error_mm_per_frame2"]:.1f} / {fit["accel_error_mm_per_frame2"]:.1f} | {ratio:.1f}× | '
      f'{raw["pck"]:.3f} / {fit["pck"]:.3f} | {raw["root_depth_error_mm"]:.0f} / {fit["root_depth_error_mm"]:.0f} | '
      f'{fit["bone_length_std_max_mm"]:.4f} | {"yes" if ok else "**no**"} |')
PY
)
  echo "$row" >> "$TABLE"
  total=$((total + 1))
  case "$row" in *"| yes |") holds=$((holds + 1));; esac
done < <(find "$DATA/bvh" -name '*.bvh' | sort)
echo "" >> "$TABLE"
echo "All criteria (accel. ≥ 3× better, MPJPE and PCK better, bone std ≤ 0.1 mm) hold on $holds of $total clips." >> "$TABLE"

if [ "${1:-}" = "--print" ]; then
  cat "$TABLE"
  exit 0
fi
python3 - "$DOC" "$TABLE" <<'PY'
import sys
doc, table = sys.argv[1], open(sys.argv[2]).read()
text = open(doc).read()
begin, end = "<!-- backend-table:begin -->", "<!-- backend-table:end -->"
i, j = text.index(begin) + len(begin), text.index(end)
open(doc, "w").write(text[:i] + "\n" + table + text[j:])
PY
echo "backend_table.sh: $holds of $total clips hold; table written to $DOC"
