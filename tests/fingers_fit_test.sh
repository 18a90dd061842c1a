#!/usr/bin/env bash
# CI test: `vnect fit` fits the fingers to MediaPipe Holistic's hand landmarks on the shared video
# (data/mediapipe_reference/holistic/video, every 5th frame; tools/holistic_to_observations.py),
# clean and varied: landmark noise x0.5, x1, x2 (nominal: 4 mm on the world landmarks, 2 px on the
# image ones), the right hand missing for frames 10-19, the hands swapped in frame 25. Checks with
# tools/check_fitted_fingers.py (positions vs the clean world landmarks, constant bone lengths, no
# finger bent backwards, hands_tracked), and that the BVH (--bvh) has every finger joint, where
# three.js's BVHLoader and Blender's importer put them (each a failure under CI when missing).
# Usage: fingers_fit_test.sh VNECT_BINARY DATA_DIR SOURCE_DIR
set -euo pipefail
VNECT=$1
DATA=$2
SRC=$3
source "$(dirname "$0")/script_test_lib.sh"
REF="$DATA/mediapipe_reference/holistic/video/complexity_1"
python3 "$SRC/tools/holistic_to_observations.py" "$WORK/clean.jsonl" "$REF"/frame_*.json
[ "$(wc -l < "$WORK/clean.jsonl")" -eq 42 ] || fail "expected 42 observations"

# Variants of the observations: noise (scale, seed), a missing right hand, a swap.
python3 - "$WORK" <<'PY'
import json, random, sys
work = sys.argv[1]
clean = [json.loads(l) for l in open(f"{work}/clean.jsonl")]
def write(name, lines):
    with open(f"{work}/{name}.jsonl", "w") as f:
        for l in lines: f.write(json.dumps(l) + "\n")
for scale in (0.5, 1.0, 2.0):
    rng = random.Random(int(10 * scale))
    noisy = json.loads(json.dumps(clean))
    for o in noisy:
        for hand in o["hands"].values():
            if not hand or not hand["tracked"]: continue
            hand["world_landmarks"] = [[v + rng.gauss(0, 4.0 * scale) for v in p] for p in hand["world_landmarks"]]
            hand["landmarks"] = [[p[0] + rng.gauss(0, 2.0 * scale), p[1] + rng.gauss(0, 2.0 * scale), p[2]]
                                 for p in hand["landmarks"]]
    write(f"noise_{scale}", noisy)
missing = json.loads(json.dumps(clean))
for o in missing[10:20]: o["hands"]["right"] = None
write("missing", missing)
swapped = json.loads(json.dumps(clean))
h = swapped[25]["hands"]; h["left"], h["right"] = h["right"], h["left"]
write("swapped", swapped)
PY

CHECK="python3 $SRC/tools/check_fitted_fingers.py $WORK/clean.jsonl"
echo "== clean"
"$VNECT" fit --observations "$WORK/clean.jsonl" --out "$WORK/clean_poses.jsonl" --bvh "$WORK/hands.bvh" 2>/dev/null
$CHECK "$WORK/clean_poses.jsonl" --max-median-mm 15 --max-worst-mm 90 || fail "clean"
for scale in 0.5 1.0 2.0; do
  echo "== landmark noise x$scale"
  "$VNECT" fit --observations "$WORK/noise_$scale.jsonl" --out "$WORK/noise_$scale.poses.jsonl" 2>/dev/null
  $CHECK "$WORK/noise_$scale.poses.jsonl" --max-median-mm 25 --max-worst-mm 250 --max-dropped 3 || fail "noise x$scale"
done
echo "== right hand missing in frames 10-19"
"$VNECT" fit --observations "$WORK/missing.jsonl" --out "$WORK/missing_poses.jsonl" 2>/dev/null
$CHECK "$WORK/missing_poses.jsonl" --untracked-right 10 11 12 13 14 15 16 17 18 19 \
  --max-median-mm 15 --max-worst-mm 90 || fail "missing hand"
echo "== hands swapped in frame 25"
"$VNECT" fit --observations "$WORK/swapped.jsonl" --out "$WORK/swapped_poses.jsonl" 2>/dev/null
# A swapped hand's wrist lies at the other wrist: neither hand is fitted in that frame.
$CHECK "$WORK/swapped_poses.jsonl" --untracked-right 25 --untracked-left 25 \
  --max-median-mm 15 --max-worst-mm 90 || fail "swapped hands"

# The BVH has both hands' 20 joints each.
for hand in r l; do
  for joint in thumb_cmc thumb_mcp thumb_ip thumb_tip index_mcp index_pip index_dip index_tip \
               middle_mcp middle_pip middle_dip middle_tip ring_mcp ring_pip ring_dip ring_tip \
               pinky_mcp pinky_pip pinky_dip pinky_tip; do
    grep -q "JOINT ${hand}_${joint}\$" "$WORK/hands.bvh" || fail "BVH: no joint ${hand}_${joint}"
  done
done
# three.js's BVHLoader and Blender's importer bring it in with every finger joint where vnect fitted
# it (camera frame: BVH = 0.1 (x, -y, -z) of the pose line's camera space, last frame), within
# 0.001 BVH units = 0.01 mm in three.js (float64) and 0.005 = 0.05 mm in Blender, which poses bones
# in float32 (0.0009 measured, at joints some 300 units from the origin).
"$VNECT" fit --observations "$WORK/clean.jsonl" --out "$WORK/camera_poses.jsonl" \
  --bvh "$WORK/camera.bvh" --bvh-frame camera 2>/dev/null
python3 - "$WORK/camera_poses.jsonl" "$WORK/expected.json" <<'PY'
import json, sys
body = ["head_top", "neck", "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow", "l_wrist",
        "r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle", "pelvis", "spine", "head",
        "r_hand", "l_hand", "r_toe", "l_toe"]
hand = ["thumb_cmc", "thumb_mcp", "thumb_ip", "thumb_tip"] + [
    f"{f}_{j}" for f in ("index", "middle", "ring", "pinky") for j in ("mcp", "pip", "dip", "tip")]
names = body + ["r_" + n for n in hand] + ["l_" + n for n in hand]
poses = [json.loads(l) for l in open(sys.argv[1])]
last = poses[-1]
points = last["joints_3d_global"] + last["hand_joints_3d_global"]
joints = {n: [0.1 * p[0], -0.1 * p[1], -0.1 * p[2]] for n, p in zip(names, points)}
json.dump({"frames": len(poses), "joints": joints}, open(sys.argv[2], "w"))
PY
if [ -d "$SRC/tools/js/node_modules/three" ]; then
  node "$SRC/tools/js/check_bvh_joints.mjs" "$WORK/camera.bvh" "$WORK/expected.json" 0.001 ||
    fail "three.js: the fingers are not where vnect fitted them"
else
  [ "${CI:-}" = "true" ] && fail "three.js is not installed (tools/js/node_modules)"
  echo "three.js not installed: BVH import not checked"
fi
if command -v blender >/dev/null; then
  blender -b --factory-startup --python-exit-code 1 -P "$SRC/tools/blender/check_bvh.py" -- \
    "$WORK/camera.bvh" 61 42 "$WORK/expected.json" 0.005 | grep '^check_bvh:' ||
    fail "Blender: the fingers are not where vnect fitted them"
else
  [ "${CI:-}" = "true" ] && fail "Blender is not installed (scripts/setup.sh installs it)"
  echo "Blender not installed: BVH import not checked"
fi
expect_viewer_draws "$WORK/clean_poses.jsonl" 42 hands "the fingers"
echo "PASSED"
