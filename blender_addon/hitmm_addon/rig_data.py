"""Reads an armature object into the numpy TargetRig the solver works on, and keeps each
armature's joint -> bone mapping (Object.hitmm_mapping)."""
import numpy as np

from .rigmath import bone_names, smpl
from .rigmath.retarget import TargetRig
from .rigmath.rotations import orthonormalize


class RigError(ValueError):
    """An armature that cannot be driven; the message says which and why."""


def mapping_of(obj):
    """{joint: bone} from the object's mapping list, entries naming a missing bone left out."""
    bones = obj.data.bones
    return {m.joint: m.bone for m in obj.hitmm_mapping if m.bone and m.bone in bones}


def fill_mapping(obj, preset=None):
    """Fills the object's mapping list from a preset (None: the best-matching preset).
    Returns the preset used."""
    names = [b.name for b in obj.data.bones]
    if preset in (None, "AUTO"):
        preset, mapping = bone_names.auto_map(names)
    else:
        mapping = bone_names.map_with_preset(names, preset)
    obj.hitmm_mapping.clear()
    for joint in smpl.JOINT_NAMES:
        item = obj.hitmm_mapping.add()
        item.joint = joint
        item.bone = mapping.get(joint, "")
    obj.hitmm_preset = preset or ""
    return preset


def check_armature(obj, label):
    """The mapping to use for obj (auto-mapped if its list is empty), or RigError."""
    if obj is None:
        raise RigError(f"{label}: no armature chosen (pick one in the HiTMM panel or use Create characters)")
    if obj.type != 'ARMATURE':
        raise RigError(f"{label}: '{obj.name}' is not an armature")
    if obj.library is not None or (obj.override_library is None and obj.data.library is not None):
        raise RigError(f"{label}: '{obj.name}' is linked from a library; make it local or a library override")
    if not len(obj.hitmm_mapping):
        fill_mapping(obj)
    mapping = mapping_of(obj)
    missing = bone_names.missing_joints(mapping)
    if missing:
        raise RigError(f"{label}: '{obj.name}' cannot be mapped: no bone for {', '.join(missing)} "
                       f"({len(mapping)} of 22 joints found). Pick the bones in the mapping list "
                       "or choose a preset.")
    return mapping


def read_rig(obj, mapping):
    """TargetRig of the mapped bones and their ancestors, parents first, in world space."""
    bones = obj.data.bones
    needed = set()
    for bone_name in mapping.values():
        b = bones[bone_name]
        while b is not None and b.name not in needed:
            needed.add(b.name)
            b = b.parent
    depth = {}
    for n in needed:
        d, b = 0, bones[n]
        while b.parent is not None:
            d, b = d + 1, b.parent
        depth[n] = d
    names = sorted(needed, key=lambda n: (depth[n], n))
    index = {n: i for i, n in enumerate(names)}
    world = np.array(obj.matrix_world)
    loc, rot, scale = obj.matrix_world.decompose()
    obj_rot = np.array(rot.to_matrix())
    joint_of = {bone: smpl.INDEX[j] for j, bone in mapping.items()}
    rest_rot = np.array([obj_rot @ np.array(bones[n].matrix_local.to_3x3()) for n in names])
    rest_head = np.array([(world @ np.append(np.array(bones[n].head_local), 1.0))[:3] for n in names])
    points = np.array([p for b in bones for p in (b.head_local, b.tail_local)])
    floor = float((np.c_[points, np.ones(len(points))] @ world.T)[:, 2].min())
    return TargetRig(
        names=names,
        parents=np.array([index[bones[n].parent.name] if bones[n].parent else -1 for n in names]),
        rest_rot=orthonormalize(rest_rot),
        rest_head=rest_head,
        joint=np.array([joint_of.get(n, -1) for n in names]),
        scale=float(np.mean(scale)),
        floor=floor,
    )
