"""Imports a binary glTF that `vnect --gltf` wrote with Blender's own glTF importer and checks it.

Checks: one armature of EXPECTED_BONES bones named by vnect's joint names and a skinned mesh, one
action whose every curve has one key per pose line; and, at FRAMES frames spread over those pose
lines that have world joints, every body joint's bone head (Blender: Z up, the importer turns
glTF's Y up) within TOLERANCE_MM of the pose line's joints_3d_world.

Run: blender -b --factory-startup --python-exit-code 1 -P tools/blender/check_gltf.py -- \
         FILE.glb POSES.jsonl EXPECTED_BONES TOLERANCE_MM FRAMES
Exit 0 when every check holds, 1 otherwise (the reasons on stdout, lines starting "check_gltf:").
"""
import json
import sys

import numpy

# Debian's Blender 3.4 glTF importer uses numpy.bool, an alias of bool that numpy 1.24 removed;
# restoring the alias changes nothing else.
numpy.bool = bool

import bpy  # noqa: E402 (after the alias, which the importer needs when it runs)
from mathutils import Vector  # noqa: E402

BODY_JOINTS = ["head_top", "neck", "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow",
               "l_wrist", "r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle", "pelvis",
               "spine", "head", "r_hand", "l_hand", "r_toe", "l_toe"]

path, poses_path, expected_bones, tolerance_mm, frame_count = sys.argv[sys.argv.index("--") + 1:][:5]
poses = [json.loads(line) for line in open(poses_path) if line.strip()]
problems = []
bpy.ops.wm.read_factory_settings(use_empty=True)
result = bpy.ops.import_scene.gltf(filepath=path)
objects = bpy.context.scene.objects
armatures = [o for o in objects if o.type == "ARMATURE"]
meshes = [o for o in objects if o.type == "MESH" and o.find_armature() is not None]
if result != {"FINISHED"} or len(armatures) != 1 or len(meshes) != 1:
    print(f"check_gltf: import of {path} failed: {result}, {len(armatures)} armatures, "
          f"{len(meshes)} skinned meshes")
    sys.exit(1)
armature = armatures[0]
bones = armature.data.bones
if len(bones) != int(expected_bones):
    problems.append(f"{len(bones)} bones, expected {expected_bones}")
missing = [name for name in BODY_JOINTS if name not in bones]
if missing:
    problems.append(f"no bone for {', '.join(missing)}")
action = armature.animation_data.action if armature.animation_data else None
if action is None or len(bpy.data.actions) != 1:
    print(f"check_gltf: {path}: expected one action, got {len(bpy.data.actions)}")
    sys.exit(1)
keys = {len(curve.keyframe_points) for curve in action.fcurves}
if keys != {len(poses)}:
    problems.append(f"keys per curve {sorted(keys)}, expected {len(poses)} (one per pose line)")

# Where the importer put key k (its time × the scene's frame rate): the first curve's k-th key.
key_frames = [k.co[0] for k in action.fcurves[0].keyframe_points]
with_world = [i for i, pose in enumerate(poses) if "joints_3d_world" in pose and i < len(key_frames)]
count = min(int(frame_count), len(with_world))
checked = sorted({with_world[round(i * (len(with_world) - 1) / max(count - 1, 1))] for i in range(count)})
if len(checked) < int(frame_count):
    problems.append(f"only {len(checked)} pose lines with world joints to check")
worst_mm = 0.0
for k in checked:
    whole = int(key_frames[k])
    bpy.context.scene.frame_set(whole, subframe=key_frames[k] - whole)
    for j, name in enumerate(BODY_JOINTS):
        if name not in armature.pose.bones:
            continue
        head_m = armature.matrix_world @ armature.pose.bones[name].head
        x, y, z = poses[k]["joints_3d_world"][j]
        want_m = Vector((x, -z, y)) / 1000.0  # glTF's (x, y, z) is Blender's (x, -z, y).
        error_mm = (head_m - want_m).length * 1000.0
        worst_mm = max(worst_mm, error_mm)
        if not error_mm <= float(tolerance_mm):
            problems.append(f"frame {k} {name}: {error_mm:.3f} mm off")
for problem in problems[:20]:
    print(f"check_gltf: {path}: {problem}")
if problems:
    sys.exit(1)
print(f"check_gltf: {path}: {len(bones)} bones, one action of {len(poses)} keys a curve "
      f"({len(action.fcurves)} curves); body joints at frames {', '.join(map(str, checked))} within "
      f"{worst_mm:.4f} mm of the pose lines")
