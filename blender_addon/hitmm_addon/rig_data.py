"""Reads an armature object into the numpy TargetRig the solver works on, and keeps each
armature's joint -> bone mapping (Object.hitmm_mapping)."""
import numpy as np

from .rigmath import automap, bone_names, smpl
from .rigmath.retarget import TargetRig
from .rigmath.rotations import orthonormalize
from .rigmath.structure import UNSURE


class RigError(ValueError):
    """An armature that cannot be driven; the message says which and why."""


def mapping_of(obj):
    """{joint: bone} from the object's mapping list, entries naming a missing bone left out."""
    bones = obj.data.bones
    return {m.joint: m.bone for m in obj.hitmm_mapping if m.bone and m.bone in bones}


def _is_driven(obj, bone):
    """Keys on the bone are overridden: it has an active constraint."""
    return any(c.enabled and c.influence > 0 for c in obj.pose.bones[bone.name].constraints)


def rig_description(obj):
    """The armature's bones for the structural mapper: names, parents (indices, -1), rest heads
    and tails [N, 3] in armature space, whether each deforms and whether its keys take effect."""
    bones = obj.data.bones
    names = [b.name for b in bones]
    index = {n: i for i, n in enumerate(names)}
    return dict(names=names, parents=[index[b.parent.name] if b.parent else -1 for b in bones],
                heads=np.array([b.head_local for b in bones]).reshape(-1, 3),
                tails=np.array([b.tail_local for b in bones]).reshape(-1, 3),
                use=[b.use_deform for b in bones], keyable=[not _is_driven(obj, b) for b in bones])


def structural_mapping(obj, presets=True):
    """rigmath.automap.AutoMap of the armature (presets=False: from its structure alone)."""
    return automap.auto_map(**rig_description(obj), presets=presets)


def fill_mapping(obj, preset=None):
    """Fills the object's mapping list from a preset, or with preset None or "AUTO" from the
    rig's structure (name presets breaking ties), each joint with its confidence. Returns the
    preset used (None when the structure alone decided)."""
    if preset in (None, "AUTO"):
        found = structural_mapping(obj)
        preset, mapping, confidence = found.preset or None, found.mapping, found.confidence
    else:
        mapping = bone_names.map_with_preset([b.name for b in obj.data.bones], preset)
        confidence = {}
    obj.hitmm_mapping.clear()
    for joint in smpl.JOINT_NAMES:
        item = obj.hitmm_mapping.add()
        item.joint = joint
        item.bone = mapping.get(joint, "")
        item.confidence = confidence.get(joint, 1.0)
    obj.hitmm_preset = preset or ""
    return preset


def unsure_joints(obj):
    """Joints of the mapping list whose bone the auto-mapper was not sure of."""
    return [m.joint for m in obj.hitmm_mapping if m.bone and m.confidence < UNSURE]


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


def _copied_bone(obj, bone):
    """The bone that `bone` copies whole, or None: its only active constraint is a full
    world-space Copy Transforms of a bone of obj with the same rest matrix (Rigify's ORG-shoulder
    copying the shoulder control), so it moves exactly as a child of that bone would."""
    active = [c for c in obj.pose.bones[bone.name].constraints if c.enabled and c.influence > 0]
    if len(active) != 1:
        return None
    c = active[0]
    if (c.type != 'COPY_TRANSFORMS' or c.influence < 1 or c.target != obj or c.mix_mode != 'REPLACE'
            or c.owner_space != 'WORLD' or c.target_space != 'WORLD'):
        return None
    target = obj.data.bones.get(c.subtarget)
    same_rest = target is not None and np.allclose(target.matrix_local, bone.matrix_local, atol=1e-5)
    return target if same_rest else None


def _parents(obj):
    """{bone name: the bone it moves with} (its parent, or the bone it copies whole)."""
    return {b.name: _copied_bone(obj, b) or b.parent for b in obj.data.bones}


def read_rig(obj, mapping):
    """TargetRig of the mapped bones and the bones they move with (their parents, or what a
    parent copies), parents first, in world space."""
    bones = obj.data.bones
    parent = _parents(obj)
    needed = set()
    for bone_name in mapping.values():
        b = bones[bone_name]
        while b is not None and b.name not in needed:
            needed.add(b.name)
            b = parent[b.name]
    depth = {}
    for n in needed:
        d, b = 0, bones[n]
        while parent[b.name] is not None:
            d, b = d + 1, parent[b.name]
            if d > len(bones):
                raise RigError(f"'{obj.name}': bone '{n}' follows itself (a parent or Copy Transforms loop)")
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
        parents=np.array([index[parent[n].name] if parent[n] else -1 for n in names]),
        rest_rot=orthonormalize(rest_rot),
        rest_head=rest_head,
        joint=np.array([joint_of.get(n, -1) for n in names]),
        scale=float(np.mean(scale)),
        floor=floor,
    )
