"""Imports a BVH with Blender's own importer and checks its bone and frame counts.

Run: blender -b --factory-startup --python-exit-code 1 -P tools/blender/check_bvh.py -- \
         FILE.bvh EXPECTED_BONES EXPECTED_FRAMES
Exit 0 when the import succeeds with the expected counts, 1 otherwise.
"""
import builtins
import sys

import bpy

# Debian's Blender 3.4 importer opens files with mode 'rU', which Python 3.11 rejects; the 'U' flag
# was a no-op for years, so dropping it changes nothing else.
_builtin_open = builtins.open


def _open_without_universal_newlines(file, mode="r", *args, **kwargs):
    return _builtin_open(file, mode.replace("U", ""), *args, **kwargs)


builtins.open = _open_without_universal_newlines

path, expected_bones, expected_frames = sys.argv[sys.argv.index("--") + 1:][:3]
bpy.ops.wm.read_factory_settings(use_empty=True)
result = bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True)
armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
if result != {"FINISHED"} or len(armatures) != 1:
    print(f"check_bvh: import of {path} failed: {result}, {len(armatures)} armatures")
    sys.exit(1)
armature = armatures[0]
bones = len(armature.data.bones)
start, end = armature.animation_data.action.frame_range
frames = int(round(end - start)) + 1
print(f"check_bvh: {path}: {bones} bones, {frames} frames, scene fps {bpy.context.scene.render.fps}")
sys.exit(0 if bones == int(expected_bones) and frames == int(expected_frames) else 1)
