"""rigmath.joint_follow: the pose locations it gives put every bone's head on its target when the
pose is composed the way Blender composes it (checked here with 4x4 matrices, outside Blender)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "blender_addon", "hitmm_addon"))

from rigmath import joint_follow, retarget, smpl  # noqa: E402
from rigmath.rotations import normalize, quat_to_matrix  # noqa: E402

rng = np.random.default_rng(5)


def random_rotations(*shape):
    return quat_to_matrix(normalize(rng.normal(size=shape + (4,))))


def matrix(rot, head):
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = rot, head
    return m


def blender_heads(rig, world_rot, locations, scale):
    """World heads of the bones posed with basis = T(location) R(local rotation), composed as
    Blender does: M_b = M_parent Rest_parent^-1 Rest_b Basis_b (Rest in world, object scale in it)."""
    T, n = world_rot.shape[:2]
    heads = np.empty((T, n, 3))
    for t in range(T):
        posed = {}
        for b in range(n):
            p = int(rig.parents[b])
            rest_b = matrix(scale * rig.rest_rot[b], rig.rest_head[b])
            local = rig.rest_rot[b].T @ world_rot[t, b] if p < 0 else \
                rig.rest_rot[b].T @ rig.rest_rot[p] @ world_rot[t, p].T @ world_rot[t, b]
            basis = matrix(local, locations[t, b])
            if p < 0:
                posed[b] = rest_b @ basis
            else:
                rest_p = matrix(scale * rig.rest_rot[p], rig.rest_head[p])
                posed[b] = posed[p] @ np.linalg.inv(rest_p) @ rest_b @ basis
            heads[t, b] = posed[b][:3, 3]
            np.testing.assert_allclose(posed[b][:3, :3], scale * world_rot[t, b], atol=1e-9)
    return heads


def test_locations_put_every_head_on_its_target_on_a_scaled_turned_rig():
    n, T, scale = len(smpl.JOINT_NAMES), 7, 1.7
    rig = retarget.TargetRig(list(smpl.JOINT_NAMES), np.array(smpl.PARENTS), random_rotations(n),
                             rng.normal(size=(n, 3)), np.arange(n), scale=scale)
    world = random_rotations(T, n)
    targets = rng.normal(size=(T, n, 3))
    loc = joint_follow.head_locations(rig, world, targets)
    np.testing.assert_allclose(blender_heads(rig, world, loc, scale), targets, atol=1e-9)


def test_a_rigid_pose_needs_no_locations():
    """Heads where the rest offsets turned by the parents put them: every location is zero."""
    n, T = len(smpl.JOINT_NAMES), 4
    rig = retarget.TargetRig(list(smpl.JOINT_NAMES), np.array(smpl.PARENTS), random_rotations(n),
                             smpl.rest_positions(), np.arange(n))
    world = random_rotations(T, n)
    heads = np.empty((T, n, 3))
    for b, p in enumerate(smpl.PARENTS):
        heads[:, b] = rig.rest_head[b] if p < 0 else \
            heads[:, p] + (world[:, p] @ rig.rest_rot[p].T @ (rig.rest_head[b] - rig.rest_head[p]))
    np.testing.assert_allclose(joint_follow.head_locations(rig, world, heads), 0.0, atol=1e-12)
