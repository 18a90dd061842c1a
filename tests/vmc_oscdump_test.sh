#!/usr/bin/env bash
# CI test: `vnect run --vmc` on the shared video, received by liblo's own `oscdump` (a real OSC
# receiver). With --vmc-frame camera: one /VMC/Ext/OK 1 per tracked frame of the pose lines, 16
# bones per frame, the root in front of the camera (Unity frame: z < 0) at a plausible distance
# (1–6 m), and, with --calibration-frames, bone offsets that are the fitted (calibrated)
# skeleton's: each bone's length in the last bundle equals the distance of its joints in the last
# pose line. With the default --vmc-frame world and a given floor: every frame's hips (Root/Pos +
# the Hips bone's offset) are the pose line's joints_3d_world pelvis in Unity's axes (X ↦ −x).
# Usage: vmc_oscdump_test.sh VNECT_BINARY DATA_DIR
# Skipped (77) without oscdump, a failure under CI (scripts/setup.sh installs it).
set -euo pipefail
VNECT=$1
DATA=$2
source "$(dirname "$0")/script_test_lib.sh"
command -v oscdump >/dev/null || skip "oscdump is not installed (Debian package liblo-tools)"
PORT=$(free_port udp)
oscdump -L "$PORT" > "$WORK/dump.txt" 2>&1 &
DUMP_PID=$!
BACKGROUND_PIDS+=("$DUMP_PID")
sleep 0.5
# At the video's own rate, as a camera would send: a receiver is not flooded faster than live.
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --model lite --max-frames 50 \
  --realtime --calibration-frames 10 --vmc "$PORT" --vmc-frame camera --json "$WORK/poses.jsonl" \
  --quiet
sleep 0.5
kill "$DUMP_PID"; wait "$DUMP_PID" 2>/dev/null || true

tracked=$(grep -c '"state":"\(tracked\|detected\)"' "$WORK/poses.jsonl" || true)
ok=$(grep -c '/VMC/Ext/OK i 1' "$WORK/dump.txt" || true)
bones=$(grep -c '/VMC/Ext/Bone/Pos sfffffff' "$WORK/dump.txt" || true)
echo "tracked frames $tracked, /VMC/Ext/OK 1 received $ok, bone messages $bones"
[ "$tracked" -gt 0 ] || fail "no tracked frame"
[ "$ok" -eq "$tracked" ] || fail "expected $tracked OK messages"
[ "$bones" -eq $((16 * tracked)) ] || fail "expected $((16 * tracked)) bone messages"
# Root position: `/VMC/Ext/Root/Pos sfffffff "root" x y z qx qy qz qw`.
awk '/\/VMC\/Ext\/Root\/Pos/ { z = $(NF - 4); n++; if (z > -1.0 || z < -6.0) bad++ }
     END { printf "root z: %d messages, %d outside [-6, -1] m\n", n, bad; exit (n > 0 && bad == 0) ? 0 : 1 }' \
  "$WORK/dump.txt" || { grep -m3 Root/Pos "$WORK/dump.txt"; fail "root not in front of the camera"; }
# Bone offsets: the last bundle's against the last tracked pose line's bone lengths (frame 50 is
# long after calibration at frame 10, so both are the calibrated skeleton's; the default skeleton
# of the same height differs by centimetres).
python3 - "$WORK/dump.txt" "$WORK/poses.jsonl" <<'PY' || fail "bone offsets are not the fitted skeleton's"
import json, math, sys
# Unity bone -> (joint, parent joint), joint ids of core/joints.h (skeleton/humanoid_bones.h).
bones = {"Spine": (15, 14), "Chest": (1, 15), "Head": (16, 1), "RightUpperArm": (2, 1),
         "RightLowerArm": (3, 2), "RightHand": (4, 3), "LeftUpperArm": (5, 1),
         "LeftLowerArm": (6, 5), "LeftHand": (7, 6), "RightUpperLeg": (8, 14),
         "RightLowerLeg": (9, 8), "RightFoot": (10, 9), "LeftUpperLeg": (11, 14),
         "LeftLowerLeg": (12, 11), "LeftFoot": (13, 12)}
sent = {}
for line in open(sys.argv[1]):
    f = line.split()
    # ... /VMC/Ext/Bone/Pos sfffffff "Name" px py pz qx qy qz qw
    if len(f) >= 10 and f[-10] == "/VMC/Ext/Bone/Pos":
        sent[f[-8].strip('"')] = [float(v) for v in f[-7:-4]]
lines = [json.loads(l) for l in open(sys.argv[2])]
last = [l for l in lines if l["state"] != "untracked"][-1]["joints_3d"]
worst = 0.0
for name, (j, p) in bones.items():
    fitted_mm = math.dist(last[j], last[p])
    sent_mm = 1000.0 * math.hypot(*sent[name])
    worst = max(worst, abs(fitted_mm - sent_mm))
print(f"bone offsets: worst |sent - fitted| {worst:.3f} mm over {len(bones)} bones")
sys.exit(0 if worst < 0.05 else 1)
PY

# The floor frame (the default), with a given floor so that it is known from the first frame.
oscdump -L "$PORT" > "$WORK/world.txt" 2>&1 &
DUMP_PID=$!
BACKGROUND_PIDS+=("$DUMP_PID")
sleep 0.5
"$VNECT" run --input "$DATA/video/single_person_white_bg.mp4" --model lite --max-frames 30 \
  --realtime --camera-height-mm 1200 --camera-pitch-deg 10 --vmc "$PORT" \
  --json "$WORK/world.jsonl" --quiet
sleep 0.5
kill "$DUMP_PID"; wait "$DUMP_PID" 2>/dev/null || true
python3 - "$WORK/world.txt" "$WORK/world.jsonl" <<'PY' || fail "VMC's root is not in the floor frame"
import json, sys
roots, hips = [], []
for line in open(sys.argv[1]):
    f = line.split()
    if len(f) >= 10 and f[-10] == "/VMC/Ext/Root/Pos":
        roots.append([float(v) for v in f[-7:-4]])
    if len(f) >= 10 and f[-10] == "/VMC/Ext/Bone/Pos" and f[-8] == '"Hips"':
        hips.append([float(v) for v in f[-7:-4]])
lines = [json.loads(l) for l in open(sys.argv[2])]
world = [l["joints_3d_world"][14] for l in lines if l["state"] != "untracked"]
if not world or len(roots) != len(world) or len(hips) != len(world):
    print(f"{len(world)} tracked frames with world joints, {len(roots)} roots, {len(hips)} hips sent")
    sys.exit(1)
worst = 0.0
for root, hip, pelvis in zip(roots, hips, world):
    unity_mm = [-pelvis[0], pelvis[1], pelvis[2]]
    worst = max(worst, max(abs(1000.0 * (r + h) - u) for r, h, u in zip(root, hip, unity_mm)))
print(f"floor frame: {len(world)} frames, worst |sent hips - world pelvis| {worst:.2f} mm; "
      f"first pelvis height {world[0][1]:.0f} mm")
sys.exit(0 if worst < 1.0 else 1)
PY
echo "PASSED"
