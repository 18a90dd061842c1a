"""Imports a BVH with Blender's own importer and checks its bone and frame counts and, given the
expected joint positions, where every bone's head lies at the last frame.

Run: blender -b --factory-startup --python-exit-code 1 -P tools/blender/check_bvh.py -- \
         FILE.bvh EXPECTED_BONES EXPECTED_FRAMES [EXPECTED.json TOLERANCE]
EXPECTED.json: {"frames": N, "joints": {"name": [x, y, z], ...}} in BVH units and axes, the file
tools/js/check_bvh_joints.mjs reads for three.js. Exit 0 when every check holds, 1 otherwise.
"""
import builtins
import json
import sys

import bpy
from mathutils import Vector

# Debian's Blender 3.4 importer opens files with mode 'rU', which Python 3.11 rejects; the 'U' flag
# was a no-op for years, so dropping it changes nothing else.
_builtin_open = builtins.open


def _open_without_universal_newlines(file, mode="r", *args, **kwargs):
    return _builtin_open(file, mode.replace("U", ""), *args, **kwargs)


builtins.open = _open_without_universal_newlines


def worst_joint_error(armature, expected):
    """The largest distance (BVH units) between a posed bone head at the last frame and where the
    expected file puts that joint, and the joints the armature lacks."""
    scene = bpy.context.scene
    scene.frame_set(scene.frame_start + expected["frames"] - 1)
    worst, missing = 0.0, []
    for name, position in expected["joints"].items():
        bone = armature.pose.bones.get(name)
        if bone is None:
            missing.append(name)
            continue
        head = armature.matrix_world @ bone.head
        worst = max(worst, (head - Vector(position)).length)
    return worst, missing


arguments = sys.argv[sys.argv.index("--") + 1:]
path, expected_bones, expected_frames = arguments[:3]
bpy.ops.wm.read_factory_settings(use_empty=True)
# Forward Y and up Z are Blender's own axes: no axis conversion, so bone heads stay in BVH axes.
result = bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True,
                                 axis_forward="Y", axis_up="Z")
armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
if result != {"FINISHED"} or len(armatures) != 1:
    print(f"check_bvh: import of {path} failed: {result}, {len(armatures)} armatures")
    sys.exit(1)
armature = armatures[0]
bones = len(armature.data.bones)
start, end = armature.animation_data.action.frame_range
frames = int(round(end - start)) + 1
print(f"check_bvh: {path}: {bones} bones, {frames} frames, scene fps {bpy.context.scene.render.fps}")
passed = bones == int(expected_bones) and frames == int(expected_frames)
if len(arguments) >= 5:
    expected = json.load(open(arguments[3]))
    worst, missing = worst_joint_error(armature, expected)
    print(f"check_bvh: worst joint {worst:.6f} BVH units from the expected position; "
          f"missing: {missing or 'none'}")
    passed = passed and not missing and worst <= float(arguments[4])
sys.exit(0 if passed else 1)
