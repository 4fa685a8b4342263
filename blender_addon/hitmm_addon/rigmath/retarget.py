"""Retargeting a hitmm person onto an armature with its own rest pose, bone roll, proportions and
names. All quantities are in Blender's world frame (Z-up, metres).

For a target bone with rest world rotation B and source joint j:
  limb swing  the bone's rest vector (its head to the head of the bone mapped to the next joint of
              the limb) is aligned with the source's rest segment (A, chained from the root down,
              so a rig facing another way or in an A-pose is handled), turned by the source's world
              change G_j = W_j (the source rest is the identity), then swung onto the segment
              between the source joint positions;
  twist       from the source's local rotations (carried in G_j);
  root        facing and tilt from the hips, spine and shoulders (a weighted Kabsch fit), the hips'
              midpoint placed at the source's, scaled by the ratio of leg lengths (through the
              bones between root and hips, which on a generated Rigify rig turn with spine1);
  feet        ankles held still while their contact label is on (a heel-planted foot; toe-only
              contact lets the heel roll) by a two-bone IK on hip and knee (foot_lock).
Local pose rotations follow from world rotations parents first:
  basis = B^-1 B_parent W_parent^-1 W;  unmapped bones follow their parent: W = W_parent B_parent^-1 B.
"""
from dataclasses import dataclass, field

import numpy as np

from . import foot_lock, smpl
from .rotations import (Y_UP_TO_Z_UP, continuous_quats, kabsch, matrix_to_quat, normalize,
                        rotation_between)

_TOP_JOINTS = ("neck", "spine3", "spine2", "spine1")


@dataclass
class TargetRig:
    """The bones a retarget needs (mapped ones and their ancestors), parents first."""
    names: list
    parents: np.ndarray     # [n] index in names of the bone each moves with (its parent), -1 for none
    rest_rot: np.ndarray    # [n,3,3] rest rotation in world space (orthonormal)
    rest_head: np.ndarray   # [n,3] rest head position in world space
    joint: np.ndarray       # [n] SMPL joint index driving the bone, -1 when unmapped
    scale: float = 1.0      # world units per armature unit (the object's uniform scale)
    floor: float = 0.0      # world height of the rig's lowest rest point

    def bone_of(self, joint_name):
        hits = np.flatnonzero(self.joint == smpl.INDEX[joint_name])
        return int(hits[0]) if len(hits) else -1

    def is_descendant(self, bone, ancestor):
        while bone >= 0:
            if bone == ancestor:
                return True
            bone = int(self.parents[bone])
        return False

    def leg_length(self):
        lengths = []
        for hip, knee, ankle, _ in smpl.LEGS.values():
            h, k, a = (self.bone_of(n) for n in (hip, knee, ankle))
            if min(h, k, a) >= 0:
                lengths.append(np.linalg.norm(self.rest_head[k] - self.rest_head[h])
                               + np.linalg.norm(self.rest_head[a] - self.rest_head[k]))
        if not lengths:
            raise ValueError("the rig has no mapped hip, knee and ankle")
        return float(np.mean(lengths))

    def ankle_height(self):
        ankles = [self.bone_of(leg[2]) for leg in smpl.LEGS.values()]
        return float(np.mean([self.rest_head[a, 2] for a in ankles if a >= 0])) - self.floor


@dataclass
class SourcePerson:
    """One person of a hitmm Interaction, in hitmm's own Y-up frame."""
    joints: np.ndarray      # [T,22,3]
    rotations: np.ndarray   # [T,22,4] local (w,x,y,z)
    contacts: np.ndarray    # [T,4] l_ankle, l_foot, r_ankle, r_foot
    offsets: np.ndarray     # [22,3] rest offsets (identity rotations give the rest pose)

    @property
    def positions(self):
        """Joint positions [T,22,3] in Blender's frame."""
        return np.asarray(self.joints, dtype=np.float64) @ Y_UP_TO_Z_UP.T

    def rest_positions(self):
        return smpl.rest_positions(np.asarray(self.offsets, dtype=np.float64) @ Y_UP_TO_Z_UP.T,
                                   root=(0.0, 0.0, 0.0))

    def leg_length(self):
        o = np.asarray(self.offsets, dtype=np.float64)
        return float(np.mean([np.linalg.norm(o[smpl.INDEX[k]]) + np.linalg.norm(o[smpl.INDEX[a]])
                              for _, k, a, _ in smpl.LEGS.values()]))

    def ankle_height(self):
        """Height of the ankles when the feet are planted (median over ankle-contact frames)."""
        heights = []
        for side, (col, _) in smpl.CONTACT_COLUMNS.items():
            y = np.asarray(self.joints)[:, smpl.INDEX[smpl.LEGS[side][2]], 1]
            planted = np.asarray(self.contacts)[:, col] > 0.5
            heights.append(y[planted] if planted.any() else [np.percentile(y, 5)])
        return float(np.median(np.concatenate(heights)))


@dataclass
class Placement:
    """Where both characters go: horizontal positions are scaled by the pair's mean leg ratio
    about the pair's starting midpoint, so the two keep their layout; heights by each one's own."""
    centre: np.ndarray
    pair_scale: float


def make_placement(sources, rigs):
    ratios = [rig.leg_length() / src.leg_length() for src, rig in zip(sources, rigs) if rig is not None]
    centre = np.mean([src.positions[0, smpl.INDEX["pelvis"], :2] for src in sources], axis=0)
    return Placement(centre=centre, pair_scale=float(np.mean(ratios)) if ratios else 1.0)


@dataclass
class PersonScale:
    """Maps source points (Blender frame) to where the target's matching points should be."""
    placement: Placement
    ratio: float
    source_ankle: float
    target_ankle: float

    def apply(self, points):
        p = np.array(points, dtype=np.float64)
        p[..., :2] = self.placement.centre + self.placement.pair_scale * (p[..., :2] - self.placement.centre)
        p[..., 2] = self.target_ankle + self.ratio * (p[..., 2] - self.source_ankle)
        return p


@dataclass
class Pose:
    world_rot: np.ndarray    # [T,n,3,3]
    heads: np.ndarray        # [T,n,3] world head positions
    basis: np.ndarray        # [T,n,4] local pose quaternions (w,x,y,z), sign-continuous
    root: int                # index of the bone that carries the translation
    root_location: np.ndarray  # [T,3] its pose location, armature units
    mapped: list = field(default_factory=list)
    scale: PersonScale = None


def person_scale(src, rig, placement):
    return PersonScale(placement, rig.leg_length() / src.leg_length(), src.ankle_height(), rig.ankle_height())


def _chain_child(rig, bone, joint_name):
    child = smpl.CHAIN_CHILD.get(joint_name)
    while child is not None:
        c = rig.bone_of(child)
        if c >= 0 and rig.is_descendant(c, bone):
            return child, c
        child = smpl.CHAIN_CHILD.get(child)
    return None, -1


def _root_vectors(points, top):
    """Unit vectors from the pelvis to both hips and the spine, and the shoulder line."""
    i = smpl.INDEX
    p = points[..., i["pelvis"], :]
    return np.stack([normalize(points[..., i["l_hip"], :] - p), normalize(points[..., i["r_hip"], :] - p),
                     normalize(points[..., i[top], :] - p),
                     normalize(points[..., i["l_shoulder"], :] - points[..., i["r_shoulder"], :])], axis=-2)


ROOT_WEIGHTS = np.array([1.0, 1.0, 1.0, 0.25])


def _root_alignment(rig, rest):
    """Rotation taking the target's rest hips/spine frame onto the source's rest frame."""
    i = smpl.INDEX
    top = next(j for j in _TOP_JOINTS if rig.bone_of(j) >= 0)
    h = lambda j: rig.rest_head[rig.bone_of(j)]
    across_t, across_s = h("l_hip") - h("r_hip"), rest[i["l_hip"]] - rest[i["r_hip"]]
    up_t = h(top) - 0.5 * (h("l_hip") + h("r_hip"))
    up_s = rest[i[top]] - 0.5 * (rest[i["l_hip"]] + rest[i["r_hip"]])
    return kabsch(normalize(np.stack([across_t, up_t])), normalize(np.stack([across_s, up_s]))[None],
                  np.ones(2))[0], top


def _follow(rig, world, mapped):
    for b in range(len(rig.names)):
        if b in mapped:
            continue
        p = rig.parents[b]
        world[:, b] = rig.rest_rot[b] if p < 0 else world[:, p] @ (rig.rest_rot[p].T @ rig.rest_rot[b])


def _heads(rig, world, root, root_head):
    heads = np.empty(world.shape[:2] + (3,))
    for b in range(len(rig.names)):
        p = rig.parents[b]
        if b == root:
            heads[:, b] = root_head
        elif p < 0:
            heads[:, b] = rig.rest_head[b]
        else:
            offset = rig.rest_rot[p].T @ (rig.rest_head[b] - rig.rest_head[p])
            heads[:, b] = heads[:, p] + world[:, p] @ offset
    return heads


def _legs(rig):
    for side, (hip, knee, ankle, _) in smpl.LEGS.items():
        h, k, a = (rig.bone_of(n) for n in (hip, knee, ankle))
        if min(h, k, a) >= 0 and rig.is_descendant(a, k) and rig.is_descendant(k, h):
            yield side, ankle, (h, k, a)


def _lock_feet(rig, world, root, root_head, src):
    """Holds planted ankles still: lowers the hips where a locked leg cannot reach, then bends
    each leg onto its goal. Returns the new root head positions [T,3]."""
    heads = _heads(rig, world, root, root_head)
    legs = []
    for side, ankle, (h, k, a) in _legs(rig):
        mask = np.asarray(src.contacts)[:, smpl.CONTACT_COLUMNS[side][0]] > 0.5
        goal, weight = foot_lock.lock_targets(heads[:, a], mask)
        length = (np.linalg.norm(heads[:, k] - heads[:, h], axis=-1)
                  + np.linalg.norm(heads[:, a] - heads[:, k], axis=-1))
        legs.append(((h, k, a), goal, weight, length))
    if not legs:
        return root_head
    drop = foot_lock.hip_drop(np.stack([heads[:, l[0][0]] for l in legs]), np.stack([l[1] for l in legs]),
                              np.stack([l[3] for l in legs]), np.stack([l[2] for l in legs]))
    root_head = root_head - drop[:, None] * np.array([0.0, 0.0, 1.0])
    heads = _heads(rig, world, root, root_head)
    for (h, k, a), goal, weight, _ in legs:
        t = np.flatnonzero(weight > 0)
        if len(t):
            d_thigh, d_shin = foot_lock.two_bone_ik(heads[t, h], heads[t, k], heads[t, a], goal[t])
            world[t, h] = d_thigh @ world[t, h]
            world[t, k] = d_shin @ world[t, k]
    return root_head


def retarget(src, rig, placement, lock_feet=True):
    """Pose of the rig following the source person on every frame."""
    P = src.positions
    rest = src.rest_positions()
    G = Y_UP_TO_Z_UP @ smpl.world_rotations(src.rotations) @ Y_UP_TO_Z_UP.T
    T, n = len(P), len(rig.names)
    root = rig.bone_of("pelvis")
    if root < 0:
        raise ValueError("the rig has no bone mapped to the pelvis")
    scale = person_scale(src, rig, placement)
    A_root, top = _root_alignment(rig, rest)

    world = np.empty((T, n, 3, 3))
    align = {}
    mapped = [b for b in range(n) if rig.joint[b] >= 0]
    for b in mapped:
        j = int(rig.joint[b])
        name = smpl.JOINT_NAMES[j]
        if b == root:
            G_root = kabsch(_root_vectors(rest, top), _root_vectors(P, top), ROOT_WEIGHTS)
            align[b] = A_root
            world[:, b] = G_root @ A_root @ rig.rest_rot[b]
            continue
        anc = rig.parents[b]
        while anc >= 0 and anc not in align:
            anc = rig.parents[anc]
        A = align.get(anc, A_root)
        child, c = _chain_child(rig, b, name)
        if c >= 0:
            d_t = rig.rest_head[c] - rig.rest_head[b]
            d_s = rest[smpl.INDEX[child]] - rest[j]
            A = rotation_between(A @ d_t, d_s) @ A
        align[b] = A
        W = G[:, j] @ (A @ rig.rest_rot[b])
        if c >= 0:
            W = rotation_between(G[:, j] @ d_s, P[:, smpl.INDEX[child]] - P[:, j]) @ W
        world[:, b] = W
    mapped_set = set(mapped)
    _follow(rig, world, mapped_set)

    i = smpl.INDEX
    l_hip, r_hip = rig.bone_of("l_hip"), rig.bone_of("r_hip")
    hips_mid = scale.apply(0.5 * (P[:, i["l_hip"]] + P[:, i["r_hip"]]))
    at_origin = _heads(rig, world, root, np.zeros(3))
    root_head = hips_mid - 0.5 * (at_origin[:, l_hip] + at_origin[:, r_hip])
    if lock_feet:
        root_head = _lock_feet(rig, world, root, root_head, src)
        _follow(rig, world, mapped_set)
    heads = _heads(rig, world, root, root_head)

    basis = np.empty((T, n, 4))
    for b in mapped:
        p = rig.parents[b]
        if p < 0:
            local = rig.rest_rot[b].T @ world[:, b]
        else:
            local = (rig.rest_rot[b].T @ rig.rest_rot[p]) @ np.swapaxes(world[:, p], -1, -2) @ world[:, b]
        basis[:, b] = continuous_quats(matrix_to_quat(local))

    p = rig.parents[root]
    if p < 0:
        frame, follow = np.broadcast_to(rig.rest_rot[root], (T, 3, 3)), rig.rest_head[root]
    else:
        frame = world[:, p] @ (rig.rest_rot[p].T @ rig.rest_rot[root])
        follow = heads[:, p] + world[:, p] @ (rig.rest_rot[p].T @ (rig.rest_head[root] - rig.rest_head[p]))
    root_location = np.einsum("tji,tj->ti", frame, root_head - follow) / rig.scale
    return Pose(world, heads, basis, root, root_location, mapped, scale)
