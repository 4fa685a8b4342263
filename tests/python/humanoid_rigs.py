"""Humanoid rigs built by script in the naming conventions of common character sources, with the
bones such rigs carry besides the 22 joints (fingers, toes, twist and roll bones, IK targets,
poles, props, face and breast bones), in a T- or A-pose, optionally moved into an import's frame
(e.g. Character Creator's FBX: centimetres, Y up). Each rig says which bone is each SMPL joint.

Shared by tests/python (as numpy descriptions) and tests/blender (built as real armatures).
Positions: metres, Z up, the character facing -Y, its left at +X (Blender's front view)."""
from dataclasses import dataclass, field

import numpy as np

SIDES = (("l", +1.0), ("r", -1.0))


@dataclass
class Rig:
    convention: str
    names: list = field(default_factory=list)
    parents: list = field(default_factory=list)
    heads: list = field(default_factory=list)
    tails: list = field(default_factory=list)
    deform: list = field(default_factory=list)
    truth: dict = field(default_factory=dict)    # {joint: bone name}

    def add(self, name, parent, head, tail, deform=True, joint=None):
        if np.linalg.norm(np.subtract(tail, head)) < 1e-6:
            raise ValueError(f"{name}: a bone needs a length")
        self.names.append(name)
        self.parents.append(-1 if parent is None else self.names.index(parent))
        self.heads.append(np.asarray(head, dtype=np.float64))
        self.tails.append(np.asarray(tail, dtype=np.float64))
        self.deform.append(bool(deform))
        if joint:
            self.truth[joint] = name
        return name

    def arrays(self):
        return np.array(self.heads), np.array(self.tails)

    def transformed(self, matrix, offset=(0.0, 0.0, 0.0)):
        """The rig with heads and tails mapped by p -> matrix @ p + offset (an import's frame)."""
        m = np.asarray(matrix, dtype=np.float64)
        out = Rig(self.convention, list(self.names), list(self.parents),
                  [m @ h + offset for h in self.heads], [m @ t + offset for t in self.tails],
                  list(self.deform), dict(self.truth))
        return out


class Body:
    """Rest joint positions of one body: pose 'T' (arms level) or 'A' (arms 45 degrees down)."""

    def __init__(self, pose="T", height=1.0):
        k = height
        arm = np.radians(0.0 if pose == "T" else 45.0)
        self.arm_dir = {s: np.array([x * np.cos(arm), 0.0, -np.sin(arm)]) for s, x in SIDES}
        self.p = {"pelvis": np.array([0.0, 0.0, 0.95]) * k}
        spine = {"spine1": (0.0, 0.0, 1.05), "spine2": (0.0, 0.01, 1.18), "spine3": (0.0, 0.01, 1.32),
                 "neck": (0.0, 0.02, 1.50), "head": (0.0, 0.0, 1.60), "head_top": (0.0, 0.0, 1.80)}
        self.p |= {j: np.array(v) * k for j, v in spine.items()}
        for s, x in SIDES:
            legs = {"hip": (0.09, 0.0, 0.88), "knee": (0.10, -0.01, 0.50), "ankle": (0.11, 0.03, 0.08),
                    "ball": (0.12, -0.10, 0.02), "toe_tip": (0.12, -0.17, 0.01), "heel": (0.11, 0.06, 0.0)}
            self.p |= {f"{s}_{j}": np.array([x * v[0], v[1], v[2]]) * k for j, v in legs.items()}
            d = self.arm_dir[s]
            collar = np.array([x * 0.03, 0.0, 1.45]) * k
            shoulder = np.array([x * 0.18, 0.01, 1.45]) * k
            elbow = shoulder + 0.28 * k * d + np.array([0.0, -0.01, 0.0]) * k
            wrist = elbow + 0.26 * k * d
            self.p |= {f"{s}_collar": collar, f"{s}_shoulder": shoulder, f"{s}_elbow": elbow, f"{s}_wrist": wrist,
                       f"{s}_knuckles": wrist + 0.09 * k * d}
        self.k = k

    def __getitem__(self, key):
        return self.p[key]

    def lerp(self, a, b, t):
        return self.p[a] + t * (self.p[b] - self.p[a])


def _fingers(rig, body, s, x, hand, name, bones_per_finger=3, ends=False, root=None):
    """Five fingers from the hand (their bases spread across the knuckles), name(finger, i)."""
    d = body.arm_dir[s]
    side = np.cross(d, [0.0, 0.0, 1.0]) * x     # across the palm, toward the thumb (front)
    for f, finger in enumerate(("thumb", "index", "middle", "ring", "pinky")):
        base = body[f"{s}_knuckles"] + (0.02 * (1.5 - f) * side) * body.k
        if finger == "thumb":
            base = body[f"{s}_wrist"] + (0.03 * d + 0.03 * side) * body.k
        parent = hand if root is None else root(finger, base)
        step = 0.03 * body.k * (d + (0.4 * side if finger == "thumb" else 0.0))
        for i in range(bones_per_finger + (1 if ends else 0)):
            parent = rig.add(name(finger, i + 1), parent, base + i * step, base + (i + 1) * step)
    return rig


def _toes(rig, body, s, x, toe_base, name):
    for t in range(5):
        base = body[f"{s}_ball"] + np.array([x * (0.02 - 0.01 * t), -0.01, 0.0]) * body.k
        tip = base + np.array([0.0, -0.05 + 0.005 * t, -0.01]) * body.k
        rig.add(name(t), toe_base, base, tip)


def _twist_leaves(rig, parent, a, b, names):
    """Twist bones riding along the segment a-b, one per name (heads spread along it)."""
    for i, n in enumerate(names):
        t0 = i / len(names)
        rig.add(n, parent, a + t0 * (b - a), a + (t0 + 0.5 / len(names)) * (b - a))


def mixamo(pose="T"):
    b, r = Body(pose), Rig("Mixamo")
    pre = "mixamorig:"
    r.add(pre + "Hips", None, b["pelvis"], b["spine1"], joint="pelvis")
    r.add(pre + "Spine", pre + "Hips", b["spine1"], b["spine2"], joint="spine1")
    r.add(pre + "Spine1", pre + "Spine", b["spine2"], b["spine3"], joint="spine2")
    r.add(pre + "Spine2", pre + "Spine1", b["spine3"], b["neck"], joint="spine3")
    r.add(pre + "Neck", pre + "Spine2", b["neck"], b["head"], joint="neck")
    r.add(pre + "Head", pre + "Neck", b["head"], b["head_top"], joint="head")
    r.add(pre + "HeadTop_End", pre + "Head", b["head_top"], b["head_top"] + [0, 0, 0.18])
    for s, x in SIDES:
        S = "Left" if s == "l" else "Right"
        r.add(pre + f"{S}UpLeg", pre + "Hips", b[f"{s}_hip"], b[f"{s}_knee"], joint=f"{s}_hip")
        r.add(pre + f"{S}Leg", pre + f"{S}UpLeg", b[f"{s}_knee"], b[f"{s}_ankle"], joint=f"{s}_knee")
        r.add(pre + f"{S}Foot", pre + f"{S}Leg", b[f"{s}_ankle"], b[f"{s}_ball"], joint=f"{s}_ankle")
        r.add(pre + f"{S}ToeBase", pre + f"{S}Foot", b[f"{s}_ball"], b[f"{s}_toe_tip"], joint=f"{s}_foot")
        r.add(pre + f"{S}Toe_End", pre + f"{S}ToeBase", b[f"{s}_toe_tip"], b[f"{s}_toe_tip"] + [0, -0.05, 0])
        r.add(pre + f"{S}Shoulder", pre + "Spine2", b[f"{s}_collar"], b[f"{s}_shoulder"], joint=f"{s}_collar")
        r.add(pre + f"{S}Arm", pre + f"{S}Shoulder", b[f"{s}_shoulder"], b[f"{s}_elbow"], joint=f"{s}_shoulder")
        r.add(pre + f"{S}ForeArm", pre + f"{S}Arm", b[f"{s}_elbow"], b[f"{s}_wrist"], joint=f"{s}_elbow")
        r.add(pre + f"{S}Hand", pre + f"{S}ForeArm", b[f"{s}_wrist"], b[f"{s}_knuckles"], joint=f"{s}_wrist")
        _fingers(r, b, s, x, pre + f"{S}Hand", lambda f, i, S=S: pre + f"{S}Hand{f.title()}{i}", ends=True)
    # a prop in the right hand, IK targets and a pole hanging from nothing (as Mixamo's Auto-Rig
    # exports leave them)
    r.add(pre + "RightHandProp", pre + "RightHand", b["r_knuckles"], b["r_knuckles"] + [0, -0.4, 0.1])
    for s, _ in SIDES:
        r.add(f"IK_foot.{s}", None, b[f"{s}_ankle"], b[f"{s}_ankle"] + [0, -0.15, 0], deform=False)
        r.add(f"pole_knee.{s}", None, b[f"{s}_knee"] + [0, -0.5, 0], b[f"{s}_knee"] + [0, -0.6, 0], deform=False)
    return r


def rigify_metarig(pose="A"):
    """Blender's human metarig: spine.xxx chain, .L/.R limbs, palm bones, heel and pelvis bones."""
    b, r = Body(pose), Rig("Rigify metarig")
    spine = [("spine", "pelvis", "spine1"), ("spine.001", "spine1", "spine2"), ("spine.002", "spine2", "spine3"),
             ("spine.003", "spine3", "neck")]
    parent = None
    for name, a, c in spine:
        parent = r.add(name, parent, b[a], b[c], joint=a if a != "pelvis" else "pelvis")
    r.truth.update({"spine1": "spine.001", "spine2": "spine.002", "spine3": "spine.003"})
    r.add("spine.004", "spine.003", b["neck"], b.lerp("neck", "head", 0.5), joint="neck")
    r.add("spine.005", "spine.004", b.lerp("neck", "head", 0.5), b["head"])
    r.add("spine.006", "spine.005", b["head"], b["head_top"], joint="head")
    r.add("face", "spine.006", b["head"] + [0, -0.02, 0.02], b["head"] + [0, -0.02, 0.12])
    for n, dx in (("eye.L", 0.03), ("eye.R", -0.03)):
        r.add(n, "face", b["head"] + [dx, -0.09, 0.08], b["head"] + [dx, -0.11, 0.08])
    r.add("jaw", "face", b["head"] + [0, -0.01, 0.0], b["head"] + [0, -0.1, -0.03])
    for s, x in SIDES:
        S = s.upper()
        r.add(f"pelvis.{S}", "spine", b["pelvis"], b["pelvis"] + [x * 0.12, -0.05, 0.1])
        r.add(f"thigh.{S}", "spine", b[f"{s}_hip"], b[f"{s}_knee"], joint=f"{s}_hip")
        r.add(f"shin.{S}", f"thigh.{S}", b[f"{s}_knee"], b[f"{s}_ankle"], joint=f"{s}_knee")
        r.add(f"foot.{S}", f"shin.{S}", b[f"{s}_ankle"], b[f"{s}_ball"], joint=f"{s}_ankle")
        r.add(f"toe.{S}", f"foot.{S}", b[f"{s}_ball"], b[f"{s}_toe_tip"], joint=f"{s}_foot")
        r.add(f"heel.02.{S}", f"foot.{S}", b[f"{s}_heel"] + [-x * 0.03, 0, 0], b[f"{s}_heel"] + [x * 0.03, 0, 0])
        r.add(f"breast.{S}", "spine.003", b["spine3"] + [x * 0.1, -0.08, 0.04], b["spine3"] + [x * 0.1, -0.16, 0.04])
        r.add(f"shoulder.{S}", "spine.003", b[f"{s}_collar"], b[f"{s}_shoulder"], joint=f"{s}_collar")
        r.add(f"upper_arm.{S}", f"shoulder.{S}", b[f"{s}_shoulder"], b[f"{s}_elbow"], joint=f"{s}_shoulder")
        r.add(f"forearm.{S}", f"upper_arm.{S}", b[f"{s}_elbow"], b[f"{s}_wrist"], joint=f"{s}_elbow")
        r.add(f"hand.{S}", f"forearm.{S}", b[f"{s}_wrist"], b[f"{s}_knuckles"], joint=f"{s}_wrist")
        palms = {}

        def palm(finger, base, S=S, s=s):
            if finger == "thumb":
                return f"hand.{S}"
            n = f"palm.0{len(palms) + 1}.{S}"
            palms[finger] = r.add(n, f"hand.{S}", b[f"{s}_wrist"] + 0.4 * (base - b[f"{s}_wrist"]), base)
            return n
        names = {"thumb": "thumb", "index": "f_index", "middle": "f_middle", "ring": "f_ring", "pinky": "f_pinky"}
        _fingers(r, b, s, x, f"hand.{S}", lambda f, i, S=S: f"{names[f]}.0{i}.{S}", root=palm)
    return r


def rigify_def(pose="T"):
    """Deform bones of a generated Rigify rig exported for a game engine: limbs split into two
    segments each (DEF-upper_arm.L, DEF-upper_arm.L.001), with the rig's non-deforming ORG, MCH
    and control bones (duplicates of the deform bones, IK targets, poles) still in the file."""
    b, r = Body(pose), Rig("Rigify DEF")
    r.add("root", None, [0, 0, 0], [0, -0.5, 0], deform=False)
    r.add("DEF-spine", "root", b["pelvis"], b["spine1"], joint="pelvis")
    r.add("DEF-spine.001", "DEF-spine", b["spine1"], b["spine2"], joint="spine1")
    r.add("DEF-spine.002", "DEF-spine.001", b["spine2"], b["spine3"], joint="spine2")
    r.add("DEF-spine.003", "DEF-spine.002", b["spine3"], b["neck"], joint="spine3")
    r.add("DEF-spine.004", "DEF-spine.003", b["neck"], b.lerp("neck", "head", 0.5), joint="neck")
    r.add("DEF-spine.005", "DEF-spine.004", b.lerp("neck", "head", 0.5), b["head"])
    r.add("DEF-spine.006", "DEF-spine.005", b["head"], b["head_top"], joint="head")
    r.add("ORG-spine", "root", b["pelvis"], b["spine1"], deform=False)
    r.add("torso", "root", b["spine1"], b["spine1"] + [0, 0.3, 0], deform=False)
    for s, x in SIDES:
        S = s.upper()

        def split(name, parent, a, c, joint):
            r.add(f"DEF-{name}.{S}", parent, b[a], b.lerp(a, c, 0.5), joint=joint)
            return r.add(f"DEF-{name}.{S}.001", f"DEF-{name}.{S}", b.lerp(a, c, 0.5), b[c])
        p = split("thigh", "DEF-spine", f"{s}_hip", f"{s}_knee", f"{s}_hip")
        p = split("shin", p, f"{s}_knee", f"{s}_ankle", f"{s}_knee")
        r.add(f"DEF-foot.{S}", p, b[f"{s}_ankle"], b[f"{s}_ball"], joint=f"{s}_ankle")
        r.add(f"DEF-toe.{S}", f"DEF-foot.{S}", b[f"{s}_ball"], b[f"{s}_toe_tip"], joint=f"{s}_foot")
        r.add(f"DEF-shoulder.{S}", "DEF-spine.003", b[f"{s}_collar"], b[f"{s}_shoulder"], joint=f"{s}_collar")
        p = split("upper_arm", f"DEF-shoulder.{S}", f"{s}_shoulder", f"{s}_elbow", f"{s}_shoulder")
        p = split("forearm", p, f"{s}_elbow", f"{s}_wrist", f"{s}_elbow")
        r.add(f"DEF-hand.{S}", p, b[f"{s}_wrist"], b[f"{s}_knuckles"], joint=f"{s}_wrist")
        names = {"thumb": "thumb", "index": "f_index", "middle": "f_middle", "ring": "f_ring", "pinky": "f_pinky"}
        _fingers(r, b, s, x, f"DEF-hand.{S}", lambda f, i, S=S: f"DEF-{names[f]}.0{i}.{S}")
        for name, a, c in (("thigh", "hip", "knee"), ("shin", "knee", "ankle"), ("upper_arm", "shoulder", "elbow")):
            r.add(f"ORG-{name}.{S}", "ORG-spine", b[f"{s}_{a}"], b[f"{s}_{c}"], deform=False)
            r.add(f"{name}_fk.{S}", "torso", b[f"{s}_{a}"], b[f"{s}_{c}"], deform=False)
        r.add(f"foot_ik.{S}", "root", b[f"{s}_ankle"], b[f"{s}_ankle"] + [0, -0.2, 0], deform=False)
        r.add(f"thigh_ik_target.{S}", "root", b[f"{s}_knee"] + [0, -0.6, 0], b[f"{s}_knee"] + [0, -0.7, 0],
              deform=False)
        r.add(f"hand_ik.{S}", "root", b[f"{s}_wrist"], b[f"{s}_knuckles"], deform=False)
    return r


def character_creator(pose="A"):
    """Character Creator / iClone (CC_Base_*): Hip over Pelvis (the legs) and Waist (the spine),
    twist and share bones riding along the limbs, toes, face and breast bones."""
    b, r = Body(pose), Rig("Character Creator")
    c = "CC_Base_"
    r.add(c + "BoneRoot", None, [0, 0, 0], [0, 0, 0.1])
    r.add(c + "Hip", c + "BoneRoot", b["pelvis"], b["pelvis"] + [0, 0, 0.08], joint="pelvis")
    r.add(c + "Pelvis", c + "Hip", b["pelvis"], b["pelvis"] + [0, 0, -0.08])
    r.add(c + "Waist", c + "Hip", b["spine1"], b["spine2"], joint="spine1")
    r.add(c + "Spine01", c + "Waist", b["spine2"], b["spine3"], joint="spine2")
    r.add(c + "Spine02", c + "Spine01", b["spine3"], b["neck"], joint="spine3")
    r.add(c + "NeckTwist01", c + "Spine02", b["neck"], b.lerp("neck", "head", 0.5), joint="neck")
    r.add(c + "NeckTwist02", c + "NeckTwist01", b.lerp("neck", "head", 0.5), b["head"])
    r.add(c + "Head", c + "NeckTwist02", b["head"], b["head_top"], joint="head")
    r.add(c + "FacialBone", c + "Head", b["head"] + [0, -0.05, 0.05], b["head"] + [0, -0.1, 0.05])
    r.add(c + "JawRoot", c + "FacialBone", b["head"] + [0, -0.02, 0.0], b["head"] + [0, -0.1, -0.04])
    for n, dx in (("L_Eye", 0.03), ("R_Eye", -0.03)):
        r.add(c + n, c + "FacialBone", b["head"] + [dx, -0.09, 0.08], b["head"] + [dx, -0.11, 0.08])
    for s, x in SIDES:
        S = s.upper()
        r.add(c + f"{S}_Thigh", c + "Pelvis", b[f"{s}_hip"], b[f"{s}_knee"], joint=f"{s}_hip")
        _twist_leaves(r, c + f"{S}_Thigh", b[f"{s}_hip"], b[f"{s}_knee"], [c + f"{S}_ThighTwist01", c + f"{S}_ThighTwist02"])
        r.add(c + f"{S}_Calf", c + f"{S}_Thigh", b[f"{s}_knee"], b[f"{s}_ankle"], joint=f"{s}_knee")
        _twist_leaves(r, c + f"{S}_Calf", b[f"{s}_knee"], b[f"{s}_ankle"], [c + f"{S}_CalfTwist01", c + f"{S}_CalfTwist02"])
        r.add(c + f"{S}_KneeShareBone", c + f"{S}_Calf", b[f"{s}_knee"], b[f"{s}_knee"] + [0, -0.06, 0])
        r.add(c + f"{S}_Foot", c + f"{S}_Calf", b[f"{s}_ankle"], b[f"{s}_ball"], joint=f"{s}_ankle")
        r.add(c + f"{S}_ToeBase", c + f"{S}_Foot", b[f"{s}_ball"], b[f"{s}_toe_tip"], joint=f"{s}_foot")
        _toes(r, b, s, x, c + f"{S}_ToeBase", lambda t, S=S: c + f"{S}_{('Big', 'Index', 'Mid', 'Ring', 'Pinky')[t]}Toe1")
        r.add(c + f"{S}_Breast", c + "Spine02", b["spine3"] + [x * 0.1, -0.08, 0.04], b["spine3"] + [x * 0.1, -0.16, 0.04])
        r.add(c + f"{S}_RibsTwist", c + "Spine02", b["spine3"] + [x * 0.12, 0, 0], b["spine3"] + [x * 0.12, 0, -0.1])
        r.add(c + f"{S}_Clavicle", c + "Spine02", b[f"{s}_collar"], b[f"{s}_shoulder"], joint=f"{s}_collar")
        r.add(c + f"{S}_Upperarm", c + f"{S}_Clavicle", b[f"{s}_shoulder"], b[f"{s}_elbow"], joint=f"{s}_shoulder")
        _twist_leaves(r, c + f"{S}_Upperarm", b[f"{s}_shoulder"], b[f"{s}_elbow"],
                      [c + f"{S}_UpperarmTwist01", c + f"{S}_UpperarmTwist02"])
        r.add(c + f"{S}_Forearm", c + f"{S}_Upperarm", b[f"{s}_elbow"], b[f"{s}_wrist"], joint=f"{s}_elbow")
        _twist_leaves(r, c + f"{S}_Forearm", b[f"{s}_elbow"], b[f"{s}_wrist"],
                      [c + f"{S}_ForearmTwist01", c + f"{S}_ForearmTwist02"])
        r.add(c + f"{S}_ElbowShareBone", c + f"{S}_Forearm", b[f"{s}_elbow"], b[f"{s}_elbow"] + [0, 0.05, 0])
        r.add(c + f"{S}_Hand", c + f"{S}_Forearm", b[f"{s}_wrist"], b[f"{s}_knuckles"], joint=f"{s}_wrist")
        names = {"thumb": "Thumb", "index": "Index", "middle": "Mid", "ring": "Ring", "pinky": "Pinky"}
        _fingers(r, b, s, x, c + f"{S}_Hand", lambda f, i, S=S: c + f"{S}_{names[f]}{i}")
    return r


def vroid(pose="T"):
    """VRoid Studio / VRM (J_Bip_C_*, J_Bip_L_*): UpperChest, secondary bust and hair bones."""
    b, r = Body(pose), Rig("VRoid")
    r.add("Root", None, [0, 0, 0], [0, -0.1, 0])
    r.add("J_Bip_C_Hips", "Root", b["pelvis"], b["spine1"], joint="pelvis")
    r.add("J_Bip_C_Spine", "J_Bip_C_Hips", b["spine1"], b["spine2"], joint="spine1")
    r.add("J_Bip_C_Chest", "J_Bip_C_Spine", b["spine2"], b["spine3"], joint="spine2")
    r.add("J_Bip_C_UpperChest", "J_Bip_C_Chest", b["spine3"], b["neck"], joint="spine3")
    r.add("J_Bip_C_Neck", "J_Bip_C_UpperChest", b["neck"], b["head"], joint="neck")
    r.add("J_Bip_C_Head", "J_Bip_C_Neck", b["head"], b["head_top"], joint="head")
    for n, dx in (("J_Adj_L_FaceEye", 0.03), ("J_Adj_R_FaceEye", -0.03)):
        r.add(n, "J_Bip_C_Head", b["head"] + [dx, -0.09, 0.08], b["head"] + [dx, -0.11, 0.08])
    p = "J_Bip_C_Head"
    for i in range(3):
        p = r.add(f"J_Sec_Hair{i + 1}_01", p, b["head_top"] + [0, 0.05 * i, -0.05 * i],
                  b["head_top"] + [0, 0.05 * i + 0.05, -0.05 * i - 0.05])
    for s, x in SIDES:
        S = s.upper()
        r.add(f"J_Bip_{S}_UpperLeg", "J_Bip_C_Hips", b[f"{s}_hip"], b[f"{s}_knee"], joint=f"{s}_hip")
        r.add(f"J_Bip_{S}_LowerLeg", f"J_Bip_{S}_UpperLeg", b[f"{s}_knee"], b[f"{s}_ankle"], joint=f"{s}_knee")
        r.add(f"J_Bip_{S}_Foot", f"J_Bip_{S}_LowerLeg", b[f"{s}_ankle"], b[f"{s}_ball"], joint=f"{s}_ankle")
        r.add(f"J_Bip_{S}_ToeBase", f"J_Bip_{S}_Foot", b[f"{s}_ball"], b[f"{s}_toe_tip"], joint=f"{s}_foot")
        r.add(f"J_Sec_{S}_Bust1", "J_Bip_C_UpperChest", b["spine3"] + [x * 0.09, -0.06, 0.0],
              b["spine3"] + [x * 0.09, -0.12, 0.0])
        r.add(f"J_Sec_{S}_Bust2", f"J_Sec_{S}_Bust1", b["spine3"] + [x * 0.09, -0.12, 0.0],
              b["spine3"] + [x * 0.09, -0.16, 0.0])
        r.add(f"J_Bip_{S}_Shoulder", "J_Bip_C_UpperChest", b[f"{s}_collar"], b[f"{s}_shoulder"], joint=f"{s}_collar")
        r.add(f"J_Bip_{S}_UpperArm", f"J_Bip_{S}_Shoulder", b[f"{s}_shoulder"], b[f"{s}_elbow"], joint=f"{s}_shoulder")
        r.add(f"J_Bip_{S}_LowerArm", f"J_Bip_{S}_UpperArm", b[f"{s}_elbow"], b[f"{s}_wrist"], joint=f"{s}_elbow")
        r.add(f"J_Bip_{S}_Hand", f"J_Bip_{S}_LowerArm", b[f"{s}_wrist"], b[f"{s}_knuckles"], joint=f"{s}_wrist")
        names = {"thumb": "Thumb", "index": "Index", "middle": "Middle", "ring": "Ring", "pinky": "Little"}
        _fingers(r, b, s, x, f"J_Bip_{S}_Hand", lambda f, i, S=S: f"J_Bip_{S}_{names[f]}{i}")
    return r


def daz_genesis8(pose="A"):
    """Daz Genesis 8: twist bones inside the limb chains (lShldrBend -> lShldrTwist ->
    lForearmBend -> lForearmTwist -> lHand), four spine bones, metatarsals, toes and carpals."""
    b, r = Body(pose), Rig("Daz Genesis 8")
    r.add("hip", None, b["pelvis"], b["pelvis"] + [0, 0, -0.1], joint="pelvis")
    r.add("pelvis", "hip", b["pelvis"], b["pelvis"] + [0, 0, -0.1])
    r.add("abdomenLower", "hip", b["spine1"], b.lerp("spine1", "spine2", 0.6), joint="spine1")
    r.add("abdomenUpper", "abdomenLower", b.lerp("spine1", "spine2", 0.6), b.lerp("spine2", "spine3", 0.4))
    r.add("chestLower", "abdomenUpper", b.lerp("spine2", "spine3", 0.4), b["spine3"], joint="spine2")
    r.add("chestUpper", "chestLower", b["spine3"], b["neck"], joint="spine3")
    r.add("neckLower", "chestUpper", b["neck"], b.lerp("neck", "head", 0.5), joint="neck")
    r.add("neckUpper", "neckLower", b.lerp("neck", "head", 0.5), b["head"])
    r.add("head", "neckUpper", b["head"], b["head_top"], joint="head")
    for n, dx in (("lEye", 0.03), ("rEye", -0.03)):
        r.add(n, "head", b["head"] + [dx, -0.09, 0.08], b["head"] + [dx, -0.11, 0.08])
    r.add("lowerJaw", "head", b["head"] + [0, -0.01, 0.0], b["head"] + [0, -0.1, -0.04])
    for s, x in SIDES:
        r.add(f"{s}ThighBend", "pelvis", b[f"{s}_hip"], b.lerp(f"{s}_hip", f"{s}_knee", 0.4), joint=f"{s}_hip")
        r.add(f"{s}ThighTwist", f"{s}ThighBend", b.lerp(f"{s}_hip", f"{s}_knee", 0.4), b[f"{s}_knee"])
        r.add(f"{s}Shin", f"{s}ThighTwist", b[f"{s}_knee"], b[f"{s}_ankle"], joint=f"{s}_knee")
        r.add(f"{s}Foot", f"{s}Shin", b[f"{s}_ankle"], b.lerp(f"{s}_ankle", f"{s}_ball", 0.35), joint=f"{s}_ankle")
        r.add(f"{s}Metatarsals", f"{s}Foot", b.lerp(f"{s}_ankle", f"{s}_ball", 0.35), b[f"{s}_ball"])
        r.add(f"{s}Toe", f"{s}Metatarsals", b[f"{s}_ball"], b[f"{s}_toe_tip"], joint=f"{s}_foot")
        _toes(r, b, s, x, f"{s}Toe", lambda t, s=s: f"{s}{('BigToe', 'SmallToe1', 'SmallToe2', 'SmallToe3', 'SmallToe4')[t]}")
        r.add(f"{s}Pectoral", "chestUpper", b["spine3"] + [x * 0.1, -0.08, 0.04], b["spine3"] + [x * 0.1, -0.16, 0.04])
        r.add(f"{s}Collar", "chestUpper", b[f"{s}_collar"], b[f"{s}_shoulder"], joint=f"{s}_collar")
        r.add(f"{s}ShldrBend", f"{s}Collar", b[f"{s}_shoulder"], b.lerp(f"{s}_shoulder", f"{s}_elbow", 0.45),
              joint=f"{s}_shoulder")
        r.add(f"{s}ShldrTwist", f"{s}ShldrBend", b.lerp(f"{s}_shoulder", f"{s}_elbow", 0.45), b[f"{s}_elbow"])
        r.add(f"{s}ForearmBend", f"{s}ShldrTwist", b[f"{s}_elbow"], b.lerp(f"{s}_elbow", f"{s}_wrist", 0.45),
              joint=f"{s}_elbow")
        r.add(f"{s}ForearmTwist", f"{s}ForearmBend", b.lerp(f"{s}_elbow", f"{s}_wrist", 0.45), b[f"{s}_wrist"])
        r.add(f"{s}Hand", f"{s}ForearmTwist", b[f"{s}_wrist"], b[f"{s}_knuckles"], joint=f"{s}_wrist")
        carpals = {}

        def carpal(finger, base, s=s):
            if finger == "thumb":
                return f"{s}Hand"
            group = 1 if finger in ("index", "middle") else 2
            if group not in carpals:
                carpals[group] = r.add(f"{s}Carpal{group}", f"{s}Hand", b[f"{s}_wrist"],
                                       b[f"{s}_wrist"] + 0.7 * (base - b[f"{s}_wrist"]))
            return carpals[group]
        names = {"thumb": "Thumb", "index": "Index", "middle": "Mid", "ring": "Ring", "pinky": "Pinky"}
        _fingers(r, b, s, x, f"{s}Hand", lambda f, i, s=s: f"{s}{names[f]}{i}", root=carpal)
    return r


def unreal_actorcore(pose="A"):
    """The Unreal mannequin layout (as ActorCore and other game-ready characters ship): a root on
    the floor, five spine and two neck bones, twist leaves, metacarpals, and IK bones (ik_foot_*,
    ik_hand_* under ik_hand_gun) and a weapon bone, all deforming as FBX imports make them."""
    b, r = Body(pose), Rig("Unreal / ActorCore")
    r.add("root", None, [0, 0, 0], [0, -0.2, 0])
    r.add("pelvis", "root", b["pelvis"], b["spine1"], joint="pelvis")
    heights = np.linspace(0, 1, 6)
    parent = "pelvis"
    for i in range(5):
        a = b["spine1"] + heights[i] * (b["spine3"] - b["spine1"])
        c = b["spine1"] + heights[i + 1] * (b["spine3"] - b["spine1"])
        if i == 4:
            a, c = b["spine3"], b["neck"]
        elif i == 3:
            c = b["spine3"]
        parent = r.add(f"spine_0{i + 1}", parent, a, c)
    r.truth.update({"spine1": "spine_01", "spine2": "spine_04", "spine3": "spine_05"})
    r.add("neck_01", "spine_05", b["neck"], b.lerp("neck", "head", 0.5), joint="neck")
    r.add("neck_02", "neck_01", b.lerp("neck", "head", 0.5), b["head"])
    r.add("head", "neck_02", b["head"], b["head_top"], joint="head")
    r.add("ik_foot_root", "root", [0, 0, 0], [0, 0, 0.1])
    r.add("ik_hand_root", "root", [0, 0, 0], [0, 0, 0.1])
    r.add("ik_hand_gun", "ik_hand_root", b["r_wrist"], b["r_wrist"] + [0, -0.1, 0])
    for s, x in SIDES:
        r.add(f"thigh_{s}", "pelvis", b[f"{s}_hip"], b[f"{s}_knee"], joint=f"{s}_hip")
        _twist_leaves(r, f"thigh_{s}", b[f"{s}_hip"], b[f"{s}_knee"], [f"thigh_twist_01_{s}"])
        r.add(f"calf_{s}", f"thigh_{s}", b[f"{s}_knee"], b[f"{s}_ankle"], joint=f"{s}_knee")
        _twist_leaves(r, f"calf_{s}", b[f"{s}_knee"], b[f"{s}_ankle"], [f"calf_twist_01_{s}"])
        r.add(f"foot_{s}", f"calf_{s}", b[f"{s}_ankle"], b[f"{s}_ball"], joint=f"{s}_ankle")
        r.add(f"ball_{s}", f"foot_{s}", b[f"{s}_ball"], b[f"{s}_toe_tip"], joint=f"{s}_foot")
        r.add(f"clavicle_{s}", "spine_05", b[f"{s}_collar"], b[f"{s}_shoulder"], joint=f"{s}_collar")
        r.add(f"upperarm_{s}", f"clavicle_{s}", b[f"{s}_shoulder"], b[f"{s}_elbow"], joint=f"{s}_shoulder")
        _twist_leaves(r, f"upperarm_{s}", b[f"{s}_shoulder"], b[f"{s}_elbow"],
                      [f"upperarm_twist_01_{s}", f"upperarm_twist_02_{s}"])
        r.add(f"lowerarm_{s}", f"upperarm_{s}", b[f"{s}_elbow"], b[f"{s}_wrist"], joint=f"{s}_elbow")
        _twist_leaves(r, f"lowerarm_{s}", b[f"{s}_elbow"], b[f"{s}_wrist"],
                      [f"lowerarm_twist_01_{s}", f"lowerarm_twist_02_{s}"])
        r.add(f"hand_{s}", f"lowerarm_{s}", b[f"{s}_wrist"], b[f"{s}_knuckles"], joint=f"{s}_wrist")

        def metacarpal(finger, base, s=s):
            if finger == "thumb":
                return f"hand_{s}"
            return r.add(f"{finger}_metacarpal_{s}", f"hand_{s}", b[f"{s}_wrist"], base)
        _fingers(r, b, s, x, f"hand_{s}", lambda f, i, s=s: f"{f}_0{i}_{s}", root=metacarpal)
        r.add(f"ik_foot_{s}", "ik_foot_root", b[f"{s}_ankle"], b[f"{s}_ankle"] + [0, -0.1, 0])
        r.add(f"ik_hand_{s}", "ik_hand_gun", b[f"{s}_wrist"], b[f"{s}_wrist"] + [0, -0.1, 0])
    r.add("weapon_r", "hand_r", b["r_knuckles"], b["r_knuckles"] + [0, -0.1, 0.3])
    return r


def meaningless(pose="A"):
    """Bones named Bone, Bone.001, ... in an order that says nothing (arms first, legs last), with
    fingers, a twist leaf per limb segment and a prop."""
    b, r = Body(pose), Rig("Meaningless names")
    made = {}
    order = []

    def add(key, parent, head, tail, joint=None):
        order.append((key, parent, head, tail, joint))

    add("hips", None, b["pelvis"], b["spine1"], "pelvis")
    add("s1", "hips", b["spine1"], b["spine2"], "spine1")
    add("s2", "s1", b["spine2"], b["spine3"], "spine2")
    add("s3", "s2", b["spine3"], b["neck"], "spine3")
    add("neck", "s3", b["neck"], b["head"], "neck")
    add("head", "neck", b["head"], b["head_top"], "head")
    for s, _ in SIDES:
        add(f"{s}c", "s3", b[f"{s}_collar"], b[f"{s}_shoulder"], f"{s}_collar")
        add(f"{s}u", f"{s}c", b[f"{s}_shoulder"], b[f"{s}_elbow"], f"{s}_shoulder")
        add(f"{s}ut", f"{s}u", b.lerp(f"{s}_shoulder", f"{s}_elbow", 0.3), b.lerp(f"{s}_shoulder", f"{s}_elbow", 0.7))
        add(f"{s}f", f"{s}u", b[f"{s}_elbow"], b[f"{s}_wrist"], f"{s}_elbow")
        add(f"{s}h", f"{s}f", b[f"{s}_wrist"], b[f"{s}_knuckles"], f"{s}_wrist")
        add(f"{s}t", f"{s}h", b[f"{s}_knuckles"], b[f"{s}_knuckles"] + 0.08 * b.arm_dir[s])
        add(f"{s}i", f"{s}h", b[f"{s}_wrist"] + [0, -0.03, 0], b[f"{s}_knuckles"] + [0, -0.04, 0])
        add(f"{s}p", f"{s}h", b[f"{s}_wrist"] + [0, 0.02, 0], b[f"{s}_knuckles"] + [0, 0.03, 0])
    for s, _ in SIDES:
        add(f"{s}th", "hips", b[f"{s}_hip"], b[f"{s}_knee"], f"{s}_hip")
        add(f"{s}sh", f"{s}th", b[f"{s}_knee"], b[f"{s}_ankle"], f"{s}_knee")
        add(f"{s}st", f"{s}sh", b.lerp(f"{s}_knee", f"{s}_ankle", 0.2), b.lerp(f"{s}_knee", f"{s}_ankle", 0.6))
        add(f"{s}ft", f"{s}sh", b[f"{s}_ankle"], b[f"{s}_ball"], f"{s}_ankle")
        add(f"{s}to", f"{s}ft", b[f"{s}_ball"], b[f"{s}_toe_tip"], f"{s}_foot")
    add("prop", "rh", b["r_knuckles"], b["r_knuckles"] + [0, -0.5, 0.2])
    rng = np.random.default_rng(5)
    shuffled = [order[0]] + [order[i] for i in 1 + rng.permutation(len(order) - 1)]
    pending = list(shuffled)
    while pending:                      # parents before children, otherwise in the shuffled order
        for item in pending:
            key, parent, head, tail, joint = item
            if parent is None or parent in made:
                name = "Bone" if not made else f"Bone.{len(made):03d}"
                made[key] = r.add(name, made.get(parent), head, tail, joint=joint)
                pending.remove(item)
                break
    return r


def smpl_like(pose="T"):
    """The add-on's own kind of armature: one bone per SMPL joint, named after it."""
    b, r = Body(pose), Rig("SMPL")
    r.add("pelvis", None, b["pelvis"], b["spine1"], joint="pelvis")
    r.add("spine1", "pelvis", b["spine1"], b["spine2"], joint="spine1")
    r.add("spine2", "spine1", b["spine2"], b["spine3"], joint="spine2")
    r.add("spine3", "spine2", b["spine3"], b["neck"], joint="spine3")
    r.add("neck", "spine3", b["neck"], b["head"], joint="neck")
    r.add("head", "neck", b["head"], b["head"] + [0, 0, 0.2], joint="head")
    for s, _ in SIDES:
        r.add(f"{s}_hip", "pelvis", b[f"{s}_hip"], b[f"{s}_knee"], joint=f"{s}_hip")
        r.add(f"{s}_knee", f"{s}_hip", b[f"{s}_knee"], b[f"{s}_ankle"], joint=f"{s}_knee")
        r.add(f"{s}_ankle", f"{s}_knee", b[f"{s}_ankle"], b[f"{s}_ball"], joint=f"{s}_ankle")
        r.add(f"{s}_foot", f"{s}_ankle", b[f"{s}_ball"], b[f"{s}_ball"] + [0, -0.07, -0.02], joint=f"{s}_foot")
        r.add(f"{s}_collar", "spine3", b[f"{s}_collar"], b[f"{s}_shoulder"], joint=f"{s}_collar")
        r.add(f"{s}_shoulder", f"{s}_collar", b[f"{s}_shoulder"], b[f"{s}_elbow"], joint=f"{s}_shoulder")
        r.add(f"{s}_elbow", f"{s}_shoulder", b[f"{s}_elbow"], b[f"{s}_wrist"], joint=f"{s}_elbow")
        r.add(f"{s}_wrist", f"{s}_elbow", b[f"{s}_wrist"], b[f"{s}_knuckles"], joint=f"{s}_wrist")
    return r


def rotation(axis, degrees):
    a = np.radians(degrees)
    c, s = np.cos(a), np.sin(a)
    x, y, z = np.asarray(axis, dtype=np.float64) / np.linalg.norm(axis)
    return np.array([[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
                     [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]])


# Character Creator's FBX in Blender: the armature object is turned 90 degrees about X and scaled
# by 0.01, so in armature space the character stands along +Y in centimetres.
CC_IMPORT = 100.0 * rotation((1, 0, 0), -90.0)


def all_rigs():
    """(label, rig) for every convention and pose the mapper is tested on."""
    return [
        ("mixamo T", mixamo("T")),
        ("mixamo A", mixamo("A")),
        ("rigify metarig A", rigify_metarig("A")),
        ("rigify DEF T", rigify_def("T")),
        ("character creator A (FBX import frame)", character_creator("A").transformed(CC_IMPORT)),
        ("character creator T", character_creator("T")),
        ("vroid T", vroid("T")),
        ("vroid A", vroid("A")),
        ("daz genesis 8 A", daz_genesis8("A")),
        ("unreal / actorcore A turned 90 degrees, x3", unreal_actorcore("A").transformed(3.0 * rotation((0, 0, 1), 90.0))),
        ("meaningless names A, turned and tilted", meaningless("A").transformed(rotation((1, 2, 3), 130.0), (5, -2, 1))),
        ("meaningless names T", meaningless("T")),
        ("smpl T", smpl_like("T")),
    ]
