"""Imports a BVH with Blender's own importer and measures, in every frame, the lowest of the foot
joints (r_ankle, r_toe, l_ankle, l_toe: the heads of those bones) above Blender's grid (z = 0; the
importer turns the BVH's Y up into Blender's Z up): the share of frames in which it is within
TOLERANCE of the grid (in the BVH's units, cm for vnect's files) must be at least MIN_FRACTION.
The Blender twin of tools/js/check_bvh_floor.mjs.

Run: blender -b --factory-startup --python-exit-code 1 -P tools/blender/check_bvh_floor.py -- \
         FILE.bvh MIN_FRACTION [TOLERANCE=3]
Exit 0 when the share holds, 1 otherwise (the share is printed either way, on a line starting with
"check_bvh_floor:").
"""
import builtins
import sys

import bpy

FEET = ["r_ankle", "r_toe", "l_ankle", "l_toe"]

# Debian's Blender 3.4 importer opens files with mode 'rU', which Python 3.11 rejects (see
# check_bvh.py).
_builtin_open = builtins.open


def _open_without_universal_newlines(file, mode="r", *args, **kwargs):
    return _builtin_open(file, mode.replace("U", ""), *args, **kwargs)


builtins.open = _open_without_universal_newlines


def fail(message):
    print(f"check_bvh_floor: FAIL {message}")
    sys.exit(1)


arguments = sys.argv[sys.argv.index("--") + 1:]
if len(arguments) not in (2, 3):
    fail("usage: -- FILE.bvh MIN_FRACTION [TOLERANCE=3]")
path, min_fraction = arguments[0], float(arguments[1])
tolerance = float(arguments[2]) if len(arguments) == 3 else 3.0
bpy.ops.wm.read_factory_settings(use_empty=True)
result = bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True)
armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
if result != {"FINISHED"} or len(armatures) != 1:
    fail(f"import of {path} failed: {result}, {len(armatures)} armatures")
armature = armatures[0]
missing = [name for name in FEET if name not in armature.pose.bones]
if missing:
    fail(f"{path} lacks the bones {', '.join(missing)}")
start, end = (int(round(f)) for f in armature.animation_data.action.frame_range)
scene = bpy.context.scene
lowest = []
for frame in range(start, end + 1):
    scene.frame_set(frame)
    lowest.append(min((armature.matrix_world @ armature.pose.bones[name].head).z for name in FEET))
on_floor = sum(abs(z) <= tolerance for z in lowest)
fraction = on_floor / len(lowest)
ordered = sorted(lowest)


def at(q):
    return f"{ordered[round(q * (len(ordered) - 1))]:.1f}"


print(f"check_bvh_floor: {path}: lowest foot joint within {tolerance:g} of the grid in {on_floor} "
      f"of {len(lowest)} frames ({100 * fraction:.1f} %); its height p5 {at(0.05)}, median "
      f"{at(0.5)}, p95 {at(0.95)}")
if fraction < min_fraction:
    fail(f"expected at least {100 * min_fraction:.1f} %")
print("check_bvh_floor: OK")
