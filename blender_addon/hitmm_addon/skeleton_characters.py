"""Characters that are an interaction's own skeletons, for exporting it as it is: one SMPL armature
per person with that person's rest pose (its median bone lengths; bone j's head is joint j, for
all 22 joints), a one-cylinder-per-bone skin, and an action keying every bone on every frame with
the retargeter's rotation and a location that puts its head exactly on its joint (the joints'
distances vary a little from frame to frame, which rotations alone cannot follow)."""
import bpy
import numpy as np
from mathutils import Vector

from . import characters, keyframes, rig_data
from .rigmath import joint_follow, retarget, smpl, takes

NAMES = ("Person 1", "Person 2")
# Blender's FBX importer connects a bone whose only child's head lies on its axis at its length,
# and a connected bone ignores its location keys: every bone with children has its tail turned
# this far (radians, 0.11 degrees) off the line to its child's head, so that none is connected.
TAIL_TILT = 0.002


def _tilt_tails(context, rig):
    context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode='EDIT')
    try:
        for bone in rig.data.edit_bones:
            if bone.children:
                v = bone.tail - bone.head
                side = v.cross(Vector((0.0, 0.0, 1.0)) if abs(v.normalized().z) < 0.9 else Vector((1.0, 0.0, 0.0)))
                bone.tail = bone.head + v + side.normalized() * (v.length * TAIL_TILT)
    finally:
        bpy.ops.object.mode_set(mode='OBJECT')


def create(context, inter, names=NAMES):
    """Two armatures (with skins) at the world origin, shaped as the interaction's two persons."""
    made = []
    try:
        for p, name in enumerate(names):
            rest = smpl.rest_positions(np.asarray(inter.offsets(p), dtype=np.float64))
            rig = characters.create_smpl_armature(context, name, (0.0, 0.0, 0.0), rest=rest)
            made.append(rig)
            _tilt_tails(context, rig)
            made.append(characters.add_skin(context, rig))
    except Exception:
        for obj in made:
            bpy.data.objects.remove(obj)
        raise
    return [o for o in made if o.type == 'ARMATURE']


def solve(objs, inter):
    """[(obj, channels)] keying each armature onto its person's joints exactly."""
    rigs = [rig_data.read_rig(obj, rig_data.check_armature(obj, label)) for obj, label in zip(objs, NAMES)]
    sources = [retarget.SourcePerson(np.asarray(inter.joints[p]), np.asarray(inter.rotations[p]),
                                     np.asarray(inter.contacts[p]), np.asarray(inter.offsets(p))) for p in (0, 1)]
    placement = retarget.make_placement(sources, rigs)
    out = []
    for obj, rig, src in zip(objs, rigs, sources):
        pose = retarget.retarget(src, rig, placement, lock_feet=False)
        targets = src.positions[:, rig.joint]                        # [T,n,3] each bone's joint
        loc = joint_follow.head_locations(rig, pose.world_rot, targets)
        chans = [(rig.names[b], "rotation_quaternion", pose.basis[:, b]) for b in pose.mapped]
        chans += [(rig.names[b], "location", loc[:, b]) for b in pose.mapped]
        out.append((obj, chans))
    return out


def animate(scene, objs, inter, first_frame=0):
    """Keys both armatures (one action each, named after the text) and sets the scene's range."""
    label = takes.short(inter.text or "interaction")
    for obj, chans in solve(objs, inter):
        keyframes.write_action(obj, takes.action_name(label, obj.name), chans, first_frame)
    scene.frame_start, scene.frame_end = first_frame, first_frame + inter.n_frames - 1
    scene.render.fps = int(round(inter.fps))
    return label
