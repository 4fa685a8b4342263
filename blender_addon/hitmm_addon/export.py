"""Writing the two characters (armatures and the meshes they deform) with their animation through
Blender's own exporters: FBX (io_scene_fbx) and binary glTF 2.0 (io_scene_gltf2). Every file is
written under a temporary name beside its target and renamed over it only when all are complete,
so a failure leaves no half-written file and no previous file replaced."""
import os
import tempfile
import time

import addon_utils
import bpy

FORMATS = {".fbx": "FBX", ".glb": "GLB"}
_EXPORTER_ADDONS = {"FBX": "io_scene_fbx", "GLB": "io_scene_gltf2"}


class ExportError(ValueError):
    """An export that cannot be made; the message says why and what is allowed."""


def format_of(path):
    fmt = FORMATS.get(os.path.splitext(path)[1].lower())
    if fmt is None:
        raise ExportError(f"{path}: the extension must be {' or '.join(FORMATS)}")
    return fmt


def _exporter_ready(fmt):
    module = _EXPORTER_ADDONS[fmt]
    if not addon_utils.check(module)[1]:
        addon_utils.enable(module, default_set=True, handle_error=None)
    if not addon_utils.check(module)[1]:
        raise ExportError(f"Blender's {fmt} exporter ({module}) could not be enabled")


def objects_of(characters):
    """The armatures and every mesh or armature below them (their skins)."""
    out = []
    for rig in characters:
        if rig is None or rig.type != 'ARMATURE':
            raise ExportError("export needs two armatures (Person 1 and Person 2)")
        out.append(rig)
        out += [o for o in rig.children_recursive if o.type in ('MESH', 'ARMATURE')]
    return out


def _write(fmt, path, animation_name):
    if fmt == "FBX":
        # Every frame keyed as it is (no simplification), no extra leaf bones, only the actions
        # on the characters.
        result = bpy.ops.export_scene.fbx(
            filepath=path, use_selection=True, object_types={'ARMATURE', 'MESH'}, add_leaf_bones=False,
            bake_anim=True, bake_anim_use_all_actions=False, bake_anim_use_nla_strips=False,
            bake_anim_force_startend_keying=True, bake_anim_step=1.0, bake_anim_simplify_factor=0.0)
    else:
        # Both characters' actions as one glTF animation, sampled on every frame of the scene range.
        result = bpy.ops.export_scene.gltf(
            filepath=path, export_format='GLB', use_selection=True, export_animations=True,
            export_frame_range=True, export_force_sampling=True, export_frame_step=1,
            export_nla_strips=False, export_nla_strips_merged_animation_name=animation_name,
            export_optimize_animation_size=False)
    if result != {'FINISHED'}:
        raise ExportError(f"Blender's {fmt} exporter did not finish ({', '.join(sorted(result))})")


def _temporary_beside(path):
    folder, name = os.path.split(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise ExportError(f"{path}: the folder {folder} does not exist")
    stem, ext = os.path.splitext(name)
    fd, tmp = tempfile.mkstemp(prefix=f".{stem}.", suffix=ext, dir=folder)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)   # mkstemp's 0600 would stay on the renamed file
    return tmp


def export_files(context, characters, paths, animation_name="hitmm"):
    """Writes each of paths (.fbx / .glb) with the characters and their current actions over the
    scene's frame range; returns {path: (size in bytes, seconds its exporter took)}. The selection
    is restored afterwards."""
    fmts = [format_of(p) for p in paths]
    objs = objects_of(characters)
    for fmt in set(fmts):
        _exporter_ready(fmt)
    view_layer = context.view_layer
    selected, active = [o for o in view_layer.objects if o.select_get()], view_layer.objects.active
    if context.object is not None and context.object.mode != 'OBJECT':
        bpy.ops.object.mode_set(mode='OBJECT')
    written, seconds = {}, {}
    try:
        for o in view_layer.objects:
            o.select_set(o in objs)
        view_layer.objects.active = objs[0]
        for fmt, path in zip(fmts, paths):
            tmp = written[path] = _temporary_beside(path)
            start = time.perf_counter()
            _write(fmt, tmp, animation_name)
            seconds[path] = time.perf_counter() - start
            if os.path.getsize(tmp) == 0:
                raise ExportError(f"Blender's {fmt} exporter wrote nothing")
        for path, tmp in written.items():
            os.replace(tmp, path)
        return {path: (os.path.getsize(path), seconds[path]) for path in paths}
    finally:
        for tmp in written.values():
            if os.path.exists(tmp):
                os.remove(tmp)
        for o in view_layer.objects:
            o.select_set(o in selected)
        view_layer.objects.active = active
