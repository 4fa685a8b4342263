"""Writes a solved pose as an action: one fcurve per channel, every frame keyed in one go with
keyframe_points.add + foreach_set (never keyframe_insert), LINEAR interpolation."""
import bpy
import numpy as np

_LINEAR = bpy.types.Keyframe.bl_rna.properties["interpolation"].enum_items["LINEAR"].value


def bone_path(bone, prop):
    return f'pose.bones["{bpy.utils.escape_identifier(bone)}"].{prop}'


def _add_curve(action, path, index, group, frames, values):
    fc = action.fcurves.new(path, index=index, action_group=group)
    n = len(frames)
    fc.keyframe_points.add(n)
    co = np.empty(2 * n, dtype=np.float32)
    co[0::2], co[1::2] = frames, values
    fc.keyframe_points.foreach_set("co", co)
    fc.keyframe_points.foreach_set("interpolation", np.full(n, _LINEAR, dtype=np.int32))
    fc.update()
    return fc


def channels(rig, pose):
    """(bone, prop, [T,k] values) for every channel to key: rotation of each mapped bone and the
    location of the root bone."""
    out = [(rig.names[b], "rotation_quaternion", pose.basis[:, b]) for b in pose.mapped]
    out.append((rig.names[pose.root], "location", pose.root_location))
    return out


def write_action(obj, name, chans, first_frame):
    """A new action on obj holding chans (see channels); returns it. Pose bones keyed here are
    switched to quaternion rotation."""
    action = bpy.data.actions.new(name)
    action.id_root = 'OBJECT'
    try:
        for bone, prop, values in chans:
            frames = first_frame + np.arange(len(values), dtype=np.float32)
            for k in range(values.shape[1]):
                _add_curve(action, bone_path(bone, prop), k, bone, frames, values[:, k])
    except Exception:
        bpy.data.actions.remove(action)
        raise
    for bone, prop, _ in chans:
        if prop == "rotation_quaternion":
            obj.pose.bones[bone].rotation_mode = 'QUATERNION'
    if obj.animation_data is None:
        obj.animation_data_create()
    obj.animation_data.action = action
    return action


def read_channel(action, bone, prop, width, frames):
    """[len(frames), width] values of a channel sampled from an existing action, or None."""
    path = bone_path(bone, prop)
    curves = [action.fcurves.find(path, index=k) for k in range(width)]
    if any(c is None for c in curves):
        return None
    return np.array([[c.evaluate(f) for c in curves] for f in frames])


def set_switches(obj, switches):
    """Sets each custom property named in switches ({name: value}) on every pose bone of obj
    that carries it (Rigify's IK_FK, FK_limb_follow, neck_follow, head_follow)."""
    for pb in obj.pose.bones:
        for name, value in switches.items():
            if name in pb.keys():
                pb[name] = value
