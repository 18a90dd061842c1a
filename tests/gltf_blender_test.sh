#!/usr/bin/env bash
# CI test where Blender is (scripts/setup.sh installs Debian's `blender`; without it: skipped, a
# failure under CI=true): the glTF that `vnect fit --gltf` writes imports with Blender 3.4's own
# glTF importer (tools/blender/check_gltf.py): one armature with a bone per joint and the skinned
# mannequin, one action with one key per pose line on every curve, and every body joint's bone at
# the pose line's joints_3d_world within 1 mm at 5 frames. Twice: the walk of the shared mocap
# (21 bones) and the fingers fitted to MediaPipe Holistic's hands on the shared video (61 bones).
# Usage: gltf_blender_test.sh VNECT_BINARY DATA_DIR SOURCE_DIR
set -euo pipefail
VNECT=$1
DATA=$2
SRC=$3
source "$(dirname "$0")/script_test_lib.sh"
command -v blender >/dev/null || skip "blender is not installed"
check() {  # GLB POSES EXPECTED_BONES
  local out status=0
  out=$(blender -b --factory-startup --python-exit-code 1 -P "$SRC/tools/blender/check_gltf.py" -- \
    "$1" "$2" "$3" 1.0 5 2>&1) || status=$?
  grep '^check_gltf:' <<< "$out" || { echo "$out" | tail -20; fail "Blender did not run the check"; }
  [ "$status" -eq 0 ] || fail "Blender's glTF import of $1"
}

"$VNECT" synth --bvh "$DATA/bvh/bandai_namco/dataset-1_walk_normal_001.bvh" \
  --out "$WORK/walk_obs.jsonl" --truth "$WORK/truth.jsonl" --info "$WORK/info.json"
HEIGHT_MM=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['floor']['offset_mm'])" "$WORK/info.json")
"$VNECT" fit --observations "$WORK/walk_obs.jsonl" --out "$WORK/walk.jsonl" \
  --camera-height-mm "$HEIGHT_MM" --camera-pitch-deg 0 --gltf "$WORK/walk.glb"
check "$WORK/walk.glb" "$WORK/walk.jsonl" 21

python3 "$SRC/tools/holistic_to_observations.py" "$WORK/hands_obs.jsonl" \
  "$DATA/mediapipe_reference/holistic/video/complexity_1"/frame_*.json
# A given floor (this clip's provisional one, about 1.25 m below the camera, pitched 9°), so that
# every pose line has world joints; the check compares the file with the pose lines.
"$VNECT" fit --observations "$WORK/hands_obs.jsonl" --out "$WORK/hands.jsonl" \
  --camera-height-mm 1250 --camera-pitch-deg 9 --gltf "$WORK/hands.glb"
check "$WORK/hands.glb" "$WORK/hands.jsonl" 61
echo "PASSED"
