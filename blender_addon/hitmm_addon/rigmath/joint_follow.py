"""Pose locations that put every bone's head exactly on a point, given the bones' world
rotations: what lets a character built as an interaction's own skeleton reproduce its joint
positions on every frame, although the joints' distances vary a little from frame to frame
(generated motion, or a capture whose hips and collars are not rigid with the spine).

Blender composes a pose bone as  M_b = M_parent (Rest_parent^-1 Rest_b) T(location) R(rotation),
so with world rotations W, rest rotations R and rest heads h (all world space) the location that
puts the head of bone b at H_b is
  parented:  R_b^T (R_p W_p^T (H_b - H_p) - (h_b - h_p)) / scale
  root:      R_b^T (H_b - h_b) / scale
(any object rotation cancels out; scale is the object's uniform scale)."""
import numpy as np


def head_locations(rig, world_rot, heads):
    """[T,n,3] pose locations (armature units) of the rig's bones (a retarget.TargetRig whose
    bones follow their real parents) that put bone b's head at heads[:, b] while it turns by
    world_rot[:, b] (rest included: the pose's world rotation)."""
    world_rot = np.asarray(world_rot, dtype=np.float64)   # [T,n,3,3]
    heads = np.asarray(heads, dtype=np.float64)           # [T,n,3]
    loc = np.empty_like(heads)
    for b in range(len(rig.names)):
        p = int(rig.parents[b])
        rest_b = rig.rest_rot[b]
        if p < 0:
            offset = heads[:, b] - rig.rest_head[b]
        else:
            seen = np.einsum("ij,tkj,tk->ti", rig.rest_rot[p], world_rot[:, p], heads[:, b] - heads[:, p])
            offset = seen - (rig.rest_head[b] - rig.rest_head[p])
        loc[:, b] = offset @ rest_b / rig.scale             # R_b^T offset, row-vector form
    return loc
