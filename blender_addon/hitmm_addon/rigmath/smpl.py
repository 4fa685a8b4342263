"""The 22-joint SMPL skeleton that hitmm interactions use, and forward kinematics of its local
rotations. Joint order and parents match hitmm.joint_names / hitmm.joint_parents."""
import numpy as np

from .rotations import quat_to_matrix

JOINT_NAMES = (
    "pelvis", "l_hip", "r_hip", "spine1", "l_knee", "r_knee", "spine2", "l_ankle", "r_ankle",
    "spine3", "l_foot", "r_foot", "neck", "l_collar", "r_collar", "head", "l_shoulder",
    "r_shoulder", "l_elbow", "r_elbow", "l_wrist", "r_wrist",
)
PARENTS = (-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19)
INDEX = {name: i for i, name in enumerate(JOINT_NAMES)}

# The child that gives each joint's bone its direction (the next joint along its limb).
CHAIN_CHILD = {
    "spine1": "spine2", "spine2": "spine3", "spine3": "neck", "neck": "head",
    "l_hip": "l_knee", "l_knee": "l_ankle", "l_ankle": "l_foot",
    "r_hip": "r_knee", "r_knee": "r_ankle", "r_ankle": "r_foot",
    "l_collar": "l_shoulder", "l_shoulder": "l_elbow", "l_elbow": "l_wrist",
    "r_collar": "r_shoulder", "r_shoulder": "r_elbow", "r_elbow": "r_wrist",
}

LEGS = {"L": ("l_hip", "l_knee", "l_ankle", "l_foot"), "R": ("r_hip", "r_knee", "r_ankle", "r_foot")}
CONTACT_COLUMNS = {"L": (0, 1), "R": (2, 3)}  # contacts: l_ankle, l_foot, r_ankle, r_foot

# A neutral SMPL-proportioned body in a T-pose (offset of each joint from its parent, metres,
# Y-up, facing +Z), used to build the add-on's own armatures. Ankles end 7.5 cm above the floor.
REST_OFFSETS = np.array([
    [0.0, 0.0, 0.0], [0.06, -0.09, -0.01], [-0.06, -0.09, -0.01], [0.0, 0.11, -0.03],
    [0.04, -0.38, 0.0], [-0.04, -0.38, 0.0], [0.0, 0.14, 0.0], [-0.01, -0.40, -0.04],
    [0.01, -0.40, -0.04], [0.0, 0.06, 0.02], [0.03, -0.06, 0.12], [-0.03, -0.06, 0.12],
    [0.0, 0.21, -0.03], [0.08, 0.12, -0.01], [-0.08, 0.12, -0.01], [0.0, 0.09, 0.05],
    [0.12, 0.05, -0.01], [-0.12, 0.05, -0.01], [0.26, -0.01, -0.02], [-0.26, -0.01, -0.02],
    [0.25, 0.01, 0.0], [-0.25, 0.01, 0.0],
])
REST_PELVIS_HEIGHT = 0.09 + 0.38 + 0.40 + 0.075


def rest_positions(offsets=REST_OFFSETS, root=(0.0, REST_PELVIS_HEIGHT, 0.0)):
    """Joint positions [22,3] of a skeleton whose local rotations are all identity."""
    pos = np.zeros((len(JOINT_NAMES), 3))
    for j, p in enumerate(PARENTS):
        pos[j] = np.asarray(root) if p < 0 else pos[p] + offsets[j]
    return pos


def world_rotations(local_quats):
    """Global rotation matrices [T,22,3,3] from local quaternions [T,22,4] (w,x,y,z)."""
    local = quat_to_matrix(local_quats)
    world = np.empty_like(local)
    for j, p in enumerate(PARENTS):
        world[:, j] = local[:, j] if p < 0 else world[:, p] @ local[:, j]
    return world


def forward_kinematics(local_quats, root_positions, offsets):
    """Joint positions [T,22,3] from local rotations, root positions [T,3] and offsets [22,3]."""
    world = world_rotations(local_quats)
    pos = np.empty(world.shape[:2] + (3,))
    for j, p in enumerate(PARENTS):
        pos[:, j] = root_positions if p < 0 else pos[:, p] + world[:, p] @ offsets[j]
    return pos
