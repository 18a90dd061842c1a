#!/usr/bin/env bash
# CI test: the glTF and the VRM Animation that `vnect fit` writes, and the avatar of `vnect avatar`,
# play in three.js as vnect fitted them (docs/animation_formats.md):
# * tools/js/check_gltf.mjs: GLTFLoader loads the .glb (no console error or warning) with one
#   SkinnedMesh and one AnimationClip of one key per pose line; played to frame k, every skin joint
#   lies within 1 mm of the pose line's joints_3d_world, at 5 frames.
# * tools/js/check_vrma.mjs: @pixiv/three-vrm loads the avatar, @pixiv/three-vrm-animation turns the
#   .vrma into a clip for it; played to frame k, every humanoid bone points where the pose line's
#   bone does within 5°, at 5 frames (on a skeleton of the avatar's proportions, see below).
# * tools/js/validate_gltf.mjs: the Khronos glTF Validator reports no error or warning on any of them.
# * Bad input fails before any work with a clear message and leaves no file: an output path that
#   cannot be written (--gltf, --vrma), --raw with them, a height no skeleton has (avatar).
# The motion is a real walk (Bandai Namco mocap) through `vnect synth`, as tests/bvh_threejs_test.sh.
# Usage: gltf_vrma_threejs_test.sh VNECT_BINARY DATA_DIR TOOLS_JS_DIR
set -euo pipefail
VNECT=$1
DATA=$2
JS=$3
source "$(dirname "$0")/script_test_lib.sh"
[ -d "$JS/node_modules/@pixiv/three-vrm-animation" ] || skip "$JS/node_modules is missing; run 'npm ci' in tools/js"
command -v node >/dev/null || skip "node is not installed"

"$VNECT" synth --bvh "$DATA/bvh/bandai_namco/dataset-1_walk_normal_001.bvh" \
  --out "$WORK/obs.jsonl" --truth "$WORK/truth.jsonl" --info "$WORK/info.json"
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
  "$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/out/poses.jsonl" --gltf /no/such/dir/walk.glb
expect_failure "--vrma: cannot create output file '/no/such/dir/walk.vrma.tmp'" \
  "$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/out/poses.jsonl" --vrma /no/such/dir/walk.vrma
expect_failure "--vrma needs a fitted skeleton" \
  "$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/out/poses.jsonl" --raw --vrma "$WORK/out/walk.vrma"
expect_failure "--height-mm" "$VNECT" avatar --out "$WORK/out/mannequin.vrm" --height-mm -5
expect_failure "--out: cannot create output file" "$VNECT" avatar --out /no/such/dir/mannequin.vrm

"$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/poses.jsonl" "${FLOOR[@]}" \
  --gltf "$WORK/walk.glb"
node "$JS/check_gltf.mjs" "$WORK/walk.glb" "$WORK/poses.jsonl" 1.0 5
# A VRM Animation carries rotations: the avatar keeps its own shape (the shoulders' and hips' spread
# from its chest and hips), so the bones of those rigid groups point as the pose line's only on an
# avatar of the fitted proportions: the default ones (no calibration), which `vnect avatar` has.
# With calibrated bones, the limbs and spine still do (docs/animation_formats.md).
"$VNECT" fit --observations "$WORK/obs.jsonl" --out "$WORK/poses_default.jsonl" "${FLOOR[@]}" \
  --calibration-frames 0 --vrma "$WORK/walk.vrma"
"$VNECT" avatar --out "$WORK/mannequin.vrm"
if ls "$WORK" | grep -q '\.tmp$'; then fail "temporaries left: $(ls "$WORK")"; fi
node "$JS/check_vrma.mjs" "$WORK/mannequin.vrm" "$WORK/walk.vrma" "$WORK/poses_default.jsonl" 5 5
# The Khronos glTF Validator finds no error or warning in any of the three.
node "$JS/validate_gltf.mjs" "$WORK/walk.glb" "$WORK/walk.vrma" "$WORK/mannequin.vrm"
echo "PASSED"
