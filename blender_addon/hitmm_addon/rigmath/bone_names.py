"""Bone-name presets and auto-mapping of a rig's bones onto the 22 SMPL joints.

Names are compared normalised: the namespace before the last ':' is dropped (mixamorig:,
mixamorig1:), case is ignored and so are spaces, dots, underscores and hyphens."""
import re

from .smpl import JOINT_NAMES


def normalize_name(name):
    return re.sub(r"[\s._\-]", "", name.rsplit(":", 1)[-1]).lower()


def _sided(table):
    """Expand {joint: [names with {s}/{S}/{side}]} for both sides (l_/r_ joints)."""
    out = {}
    for joint, names in table.items():
        if not joint.startswith("x_"):
            out[joint] = list(names)
            continue
        for s, S, side in (("l", "L", "Left"), ("r", "R", "Right")):
            out[s + joint[1:]] = [n.format(s=s, S=S, side=side) for n in names]
    return out


_RIGIFY_LIMBS = {
    "x_hip": ["thigh.{S}"], "x_knee": ["shin.{S}"], "x_ankle": ["foot.{S}"], "x_foot": ["toe.{S}"],
    "x_collar": ["shoulder.{S}"], "x_shoulder": ["upper_arm.{S}"], "x_elbow": ["forearm.{S}"],
    "x_wrist": ["hand.{S}"],
}


def _prefixed(table, prefix):
    return {j: [prefix + n for n in names] for j, names in table.items()}


PRESETS = {
    "SMPL": {j: [j] for j in JOINT_NAMES},
    "RIGIFY_FK": _sided({
        "pelvis": ["torso"], "spine1": ["spine_fk.001"], "spine2": ["spine_fk.002"],
        "spine3": ["spine_fk.003"], "neck": ["neck"], "head": ["head"],
        "x_hip": ["thigh_fk.{S}"], "x_knee": ["shin_fk.{S}"], "x_ankle": ["foot_fk.{S}"],
        "x_foot": ["toe_fk.{S}", "toe.{S}"], "x_collar": ["shoulder.{S}"],
        "x_shoulder": ["upper_arm_fk.{S}"], "x_elbow": ["forearm_fk.{S}"], "x_wrist": ["hand_fk.{S}"],
    }),
    "RIGIFY_METARIG": _sided({
        "pelvis": ["spine"], "spine1": ["spine.001"], "spine2": ["spine.002"], "spine3": ["spine.003"],
        "neck": ["spine.004", "neck"], "head": ["spine.006", "head"], **_RIGIFY_LIMBS,
    }),
    "RIGIFY_DEF": _sided(_prefixed({
        "pelvis": ["spine"], "spine1": ["spine.001"], "spine2": ["spine.002"], "spine3": ["spine.003"],
        "neck": ["spine.004", "neck"], "head": ["spine.006", "head"], **_RIGIFY_LIMBS,
    }, "DEF-")),
    "MIXAMO": _sided({
        "pelvis": ["mixamorig:Hips"], "spine1": ["mixamorig:Spine"], "spine2": ["mixamorig:Spine1"],
        "spine3": ["mixamorig:Spine2"], "neck": ["mixamorig:Neck"], "head": ["mixamorig:Head"],
        "x_hip": ["mixamorig:{side}UpLeg"], "x_knee": ["mixamorig:{side}Leg"],
        "x_ankle": ["mixamorig:{side}Foot"], "x_foot": ["mixamorig:{side}ToeBase"],
        "x_collar": ["mixamorig:{side}Shoulder"], "x_shoulder": ["mixamorig:{side}Arm"],
        "x_elbow": ["mixamorig:{side}ForeArm"], "x_wrist": ["mixamorig:{side}Hand"],
    }),
    "UNREAL": _sided({
        "pelvis": ["pelvis"], "spine1": ["spine_01"], "spine2": ["spine_02"], "spine3": ["spine_03"],
        "neck": ["neck_01"], "head": ["head"], "x_hip": ["thigh_{s}"], "x_knee": ["calf_{s}"],
        "x_ankle": ["foot_{s}"], "x_foot": ["ball_{s}"], "x_collar": ["clavicle_{s}"],
        "x_shoulder": ["upperarm_{s}"], "x_elbow": ["lowerarm_{s}"], "x_wrist": ["hand_{s}"],
    }),
    "CC": _sided({
        "pelvis": ["CC_Base_Hip"], "spine1": ["CC_Base_Waist"], "spine2": ["CC_Base_Spine01"],
        "spine3": ["CC_Base_Spine02"], "neck": ["CC_Base_NeckTwist01"], "head": ["CC_Base_Head"],
        "x_hip": ["CC_Base_{S}_Thigh"], "x_knee": ["CC_Base_{S}_Calf"], "x_ankle": ["CC_Base_{S}_Foot"],
        "x_foot": ["CC_Base_{S}_ToeBase"], "x_collar": ["CC_Base_{S}_Clavicle"],
        "x_shoulder": ["CC_Base_{S}_Upperarm"], "x_elbow": ["CC_Base_{S}_Forearm"], "x_wrist": ["CC_Base_{S}_Hand"],
    }),
    "VROID": _sided({
        "pelvis": ["J_Bip_C_Hips"], "spine1": ["J_Bip_C_Spine"], "spine2": ["J_Bip_C_Chest"],
        "spine3": ["J_Bip_C_UpperChest", "J_Bip_C_Chest"], "neck": ["J_Bip_C_Neck"], "head": ["J_Bip_C_Head"],
        "x_hip": ["J_Bip_{S}_UpperLeg"], "x_knee": ["J_Bip_{S}_LowerLeg"], "x_ankle": ["J_Bip_{S}_Foot"],
        "x_foot": ["J_Bip_{S}_ToeBase"], "x_collar": ["J_Bip_{S}_Shoulder"], "x_shoulder": ["J_Bip_{S}_UpperArm"],
        "x_elbow": ["J_Bip_{S}_LowerArm"], "x_wrist": ["J_Bip_{S}_Hand"],
    }),
    "DAZ_G8": _sided({
        "pelvis": ["hip"], "spine1": ["abdomenLower"], "spine2": ["chestLower"], "spine3": ["chestUpper"],
        "neck": ["neckLower"], "head": ["head"], "x_hip": ["{s}ThighBend"], "x_knee": ["{s}Shin"],
        "x_ankle": ["{s}Foot"], "x_foot": ["{s}Toe"], "x_collar": ["{s}Collar"], "x_shoulder": ["{s}ShldrBend"],
        "x_elbow": ["{s}ForearmBend"], "x_wrist": ["{s}Hand"],
    }),
}

PRESET_LABELS = {
    "SMPL": "SMPL / AMASS", "RIGIFY_FK": "Rigify FK controls", "RIGIFY_METARIG": "Rigify / Blender human metarig",
    "RIGIFY_DEF": "Rigify DEF bones", "MIXAMO": "Mixamo", "UNREAL": "Unreal mannequin",
    "CC": "Character Creator / iClone / ActorCore (CC_Base_)", "VROID": "VRoid / VRM (J_Bip_)",
    "DAZ_G8": "Daz Genesis 8",
}

# Rigify switch properties (custom properties of e.g. upper_arm_parent.L, thigh_parent.L, torso)
# that make each FK control a plain child of its parent chain, as keying FK controls assumes:
# limbs in FK (IK_FK 1), FK limbs following their parent (FK_limb_follow 0, else they keep the
# root's rotation), neck and head following the chest and neck (neck_follow/head_follow 1, else
# they partly keep the torso's rotation).
RIGIFY_FK_SWITCHES = {"IK_FK": 1.0, "FK_limb_follow": 0.0, "neck_follow": 1.0, "head_follow": 1.0}

REQUIRED_JOINTS = ("pelvis", "l_hip", "r_hip", "l_knee", "r_knee", "l_ankle", "r_ankle",
                   "l_shoulder", "r_shoulder", "l_elbow", "r_elbow")


def map_with_preset(bone_names, preset):
    """{joint: bone} for the joints whose preset names exist among bone_names."""
    by_norm = {}
    for b in bone_names:
        by_norm.setdefault(normalize_name(b), b)
    mapping = {}
    for joint, candidates in PRESETS[preset].items():
        for c in candidates:
            bone = by_norm.get(normalize_name(c))
            if bone is not None:
                mapping[joint] = bone
                break
    return mapping


def auto_map(bone_names):
    """Best preset for these bones: returns (preset, {joint: bone}). Ties go to the preset listed
    first in PRESETS (FK controls before DEF bones on a generated Rigify rig)."""
    best = (None, {})
    for preset in PRESETS:
        mapping = map_with_preset(bone_names, preset)
        if len(mapping) > len(best[1]):
            best = (preset, mapping)
    return best


def missing_joints(mapping):
    """Required joints the mapping leaves out (an empty list means the rig can be driven)."""
    return [j for j in REQUIRED_JOINTS if not mapping.get(j)]
