#!/usr/bin/env bash
# CI test: the glTF and the VRM Animation that `vnect fit` writes, and the avatar of `vnect avatar`,
# play in three.js as vnect fitted them (docs/animation_formats.md):
# * tools/js/check_gltf.mjs: GLTFLoader loads the .glb (no console error or warning) with one
#   SkinnedMesh and one AnimationClip of one key per pose line; played to frame k, every skin joint
#   (body and fingers) lies within 1 mm of the pose line's world joints, at 5 frames.
# * tools/js/check_vrma.mjs: @pixiv/three-vrm loads the avatar of the fit's skeleton (`vnect avatar
#   --skeleton-of FILE.vrma`), @pixiv/three-vrm-animation turns the .vrma into a clip for it; played
#   to frame k, every humanoid bone (the fingers' too) points where the pose line's bone does within
#   5°, at 5 frames.
# * tools/js/validate_gltf.mjs: the Khronos glTF Validator reports no error or warning on any of them.
# * Bad input fails before any work with a clear message and leaves no file: an output path that
#   cannot be written (--gltf, --vrma; a missing folder, a folder's own path), --raw with them, a height no skeleton has, a skeleton from
#   a file that is no glTF or from none (avatar).
# Two motions, each fitted with the default calibration: a real walk (Bandai Namco mocap) through
# `vnect synth`, as tests/bvh_threejs_test.sh; and MediaPipe Holistic's body and hands on the shared
# video (tools/holistic_to_observations.py, as tests/fingers_fit_test.sh): 61 joints.
# Usage: gltf_vrma_threejs_test.sh VNECT_BINARY DATA_DIR TOOLS_JS_DIR
set -euo pipefail
VNECT=$1
DATA=$2
JS=$3
SRC=$(cd "$(dirname "$0")/.." && pwd)
source "$(dirname "$0")/script_test_lib.sh"
[ -d "$JS/node_modules/@pixiv/three-vrm-animation" ] || skip "$JS/node_modules is missing; run 'npm ci' in tools/js"
command -v node >/dev/null || skip "node is not installed"

"$VNECT" synth --bvh "$DATA/bvh/bandai_namco/dataset-1_walk_normal_001.bvh" \
  --out "$WORK/walk.obs.jsonl" --truth "$WORK/truth.jsonl" --info "$WORK/info.json"
# The synthetic camera's floor, given to the fit, so that every pose line has world joints (an
# estimated floor is known only from the 184th of the clip's 195 frames).
HEIGHT_MM=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['floor']['offset_mm'])" "$WORK/info.json")
FLOOR=(--camera-height-mm "$HEIGHT_MM" --camera-pitch-deg 0)

# expect_failure WORDS COMMAND...: a non-zero exit whose message holds WORDS, and no file in $WORK/out.
expect_failure() {
  local words=$1
  shift
  mkdir -p "$WORK/out"
  if "$@" > "$WORK/err.txt" 2>&1; then fail "succeeded: $*"; fi
  grep -qF -- "$words" "$WORK/err.txt" || { cat "$WORK/err.txt"; fail "no '$words' in the message of: $*"; }
  [ -z "$(ls -A "$WORK/out")" ] || fail "left files behind: $(ls "$WORK/out")"
}
expect_failure "--gltf: cannot create output file '/no/such/dir/walk.glb.tmp'" \
  "$VNECT" fit --observations "$WORK/walk.obs.jsonl" --out "$WORK/out/poses.jsonl" --gltf /no/such/dir/walk.glb
expect_failure "--vrma: cannot create output file '/no/such/dir/walk.vrma.tmp'" \
  "$VNECT" fit --observations "$WORK/walk.obs.jsonl" --out "$WORK/out/poses.jsonl" --vrma /no/such/dir/walk.vrma
expect_failure "--out: cannot create output file '/no/such/dir/poses.jsonl.tmp'" \
  "$VNECT" fit --observations "$WORK/walk.obs.jsonl" --out /no/such/dir/poses.jsonl --gltf "$WORK/out/walk.glb"
expect_failure "--bvh: cannot create output file '/no/such/dir/walk.bvh.tmp'" \
  "$VNECT" fit --observations "$WORK/walk.obs.jsonl" --out "$WORK/out/poses.jsonl" --bvh /no/such/dir/walk.bvh
mkdir -p "$WORK/folder"
expect_failure "--gltf: cannot write output file '$WORK/folder': it is a folder" \
  "$VNECT" fit --observations "$WORK/walk.obs.jsonl" --out "$WORK/out/poses.jsonl" --gltf "$WORK/folder"
expect_failure "--vrma needs a fitted skeleton" \
  "$VNECT" fit --observations "$WORK/walk.obs.jsonl" --out "$WORK/out/poses.jsonl" --raw --vrma "$WORK/out/walk.vrma"
expect_failure "--height-mm" "$VNECT" avatar --out "$WORK/out/mannequin.vrm" --height-mm -5
expect_failure "--out: cannot create output file" "$VNECT" avatar --out /no/such/dir/mannequin.vrm
expect_failure "--skeleton-of: $WORK/walk.obs.jsonl: not a binary glTF" \
  "$VNECT" avatar --out "$WORK/out/mannequin.vrm" --skeleton-of "$WORK/walk.obs.jsonl"
expect_failure "--skeleton-of: $WORK/none.vrma: not a binary glTF" \
  "$VNECT" avatar --out "$WORK/out/mannequin.vrm" --skeleton-of "$WORK/none.vrma"

# check_motion NAME POSES_ARGS...: fits NAME's observations with the default calibration and
# --gltf --vrma, builds the avatar of the VRM Animation's skeleton, and plays both in three.js.
check_motion() {
  local name=$1
  shift
  "$VNECT" fit --observations "$WORK/$name.obs.jsonl" --out "$WORK/$name.jsonl" "$@" \
    --gltf "$WORK/$name.glb" --vrma "$WORK/$name.vrma"
  node "$JS/check_gltf.mjs" "$WORK/$name.glb" "$WORK/$name.jsonl" 1.0 5
  # A VRM Animation carries rotations and an avatar keeps its own shape, so the rigid groups (the
  # hips' spread, the shoulders on the chest) point as the pose line's on an avatar of the fit's
  # calibrated skeleton (docs/animation_formats.md).
  "$VNECT" avatar --out "$WORK/$name.vrm" --skeleton-of "$WORK/$name.vrma"
  node "$JS/check_vrma.mjs" "$WORK/$name.vrm" "$WORK/$name.vrma" "$WORK/$name.jsonl" 5 5
}
check_motion walk "${FLOOR[@]}"
python3 "$SRC/tools/holistic_to_observations.py" "$WORK/hands.obs.jsonl" \
  "$DATA/mediapipe_reference/holistic/video/complexity_1"/frame_*.json
# A given floor (this clip's provisional one, about 1.25 m below the camera, pitched 9°), so that
# every pose line has world joints; the checks compare the files with the pose lines.
check_motion hands --camera-height-mm 1250 --camera-pitch-deg 9
"$VNECT" avatar --out "$WORK/mannequin.vrm"
if ls "$WORK" | grep -q '\.tmp$'; then fail "temporaries left: $(ls "$WORK")"; fi
# The Khronos glTF Validator finds no error or warning in any of them.
node "$JS/validate_gltf.mjs" "$WORK/walk.glb" "$WORK/walk.vrma" "$WORK/walk.vrm" "$WORK/hands.glb" \
  "$WORK/hands.vrma" "$WORK/hands.vrm" "$WORK/mannequin.vrm"
echo "PASSED"
