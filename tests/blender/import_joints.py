"""Imports an exported .fbx or .glb into a fresh scene with Blender's own importer and writes the
world positions of the named bones' heads on every frame of the imported animation:

    blender -b --factory-startup --python-exit-code 1 --python tests/blender/import_joints.py -- \\
        FILE.fbx|FILE.glb OUT.npz ARMATURE1,ARMATURE2 BONE1,BONE2,... FPS

The fresh scene is set to FPS first, so that the importers, which turn the file's times into
frames at the scene's rate, put one key on each frame. Debian's Blender 3.4 glTF importer uses
numpy.bool, which numpy 1.24 removed: it is set to bool before importing. OUT.npz holds heads [2, T, n_bones, 3] (Blender's world frame, metres) and frames [T]. Run by
test_export.py in a Blender of its own, so nothing of the exporting scene is left over."""
import os
import sys

import bpy
import numpy as np


def main():
    path, out, armatures, bones, fps = sys.argv[sys.argv.index("--") + 1:]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps, bpy.context.scene.render.fps_base = int(fps), 1.0
    if os.path.splitext(path)[1].lower() == ".fbx":
        result = bpy.ops.import_scene.fbx(filepath=path)
    else:
        if "bool" not in np.__dict__:
            np.bool = bool
        result = bpy.ops.import_scene.gltf(filepath=path)
    assert result == {'FINISHED'}, result
    rigs = [bpy.data.objects[name] for name in armatures.split(",")]
    bones = bones.split(",")
    ranges = {tuple(int(round(f)) for f in rig.animation_data.action.frame_range) for rig in rigs}
    assert len(ranges) == 1, f"the armatures' actions cover different frames: {ranges}"
    first, last = ranges.pop()
    frames = np.arange(first, last + 1)
    scene = bpy.context.scene
    heads = np.empty((len(rigs), len(frames), len(bones), 3))
    for t, f in enumerate(frames):
        scene.frame_set(int(f))
        for p, rig in enumerate(rigs):
            heads[p, t] = [rig.matrix_world @ rig.pose.bones[b].head for b in bones]
    np.savez(out, heads=heads, frames=frames)
    print(f"import_joints: {path}: {len(frames)} frames ({first}..{last}) -> {out}")


main()
