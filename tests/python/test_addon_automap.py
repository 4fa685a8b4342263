"""The add-on's structural auto-mapper (blender_addon/hitmm_addon/rigmath/structure.py and
automap.py) on rigs built by script in the naming conventions of humanoid_rigs.py: the structure
alone maps all 22 joints right, sides come from the rest pose, names only break ties."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "blender_addon", "hitmm_addon"))

import humanoid_rigs as hr  # noqa: E402
from rigmath import automap, smpl, structure  # noqa: E402

RIGS = hr.all_rigs()


def _structural(rig, use="deform", prefer=None):
    heads, tails = rig.arrays()
    return structure.map_structure(rig.names, rig.parents, heads, tails,
                                   use=rig.deform if use == "deform" else None, prefer=prefer)


def _wrong(mapping, truth):
    return {j: (mapping.get(j), b) for j, b in truth.items() if mapping.get(j) != b}


def test_every_test_rig_says_where_all_22_joints_are():
    conventions = {rig.convention for _, rig in RIGS}
    assert len(conventions) >= 8, conventions
    for label, rig in RIGS:
        assert sorted(rig.truth) == sorted(smpl.JOINT_NAMES), label
        extra = len(rig.names) - 22
        assert extra >= 0, label


@pytest.mark.parametrize("label,rig", RIGS, ids=[label for label, _ in RIGS])
@pytest.mark.parametrize("use", ["deform", "all bones"])
def test_structure_alone_maps_all_22_joints_right(label, rig, use):
    found = _structural(rig, use)
    assert _wrong(found.mapping, rig.truth) == {}
    assert len(found.mapping) == 22
    assert found.unsure() == [], found.confidence


@pytest.mark.parametrize("label,rig", RIGS, ids=[label for label, _ in RIGS])
def test_auto_map_with_presets_maps_the_same_and_names_the_agreeing_preset(label, rig):
    heads, tails = rig.arrays()
    found = automap.auto_map(rig.names, rig.parents, heads, tails, use=rig.deform)
    assert _wrong(found.mapping, rig.truth) == {}
    expected = {"Mixamo": "MIXAMO", "Rigify metarig": "RIGIFY_METARIG", "Rigify DEF": "RIGIFY_DEF",
                "Character Creator": "CC", "VRoid": "VROID", "Daz Genesis 8": "DAZ_G8",
                "Unreal / ActorCore": "UNREAL", "Meaningless names": "", "SMPL": "SMPL"}
    assert found.preset == expected[rig.convention]


def test_rest_frame_is_found_in_any_orientation_and_scale():
    for label, rig in RIGS:
        if "FBX import" in label:
            found = _structural(rig)
            # Character Creator's FBX frame: Y up, the character facing +Z, its left at +X
            np.testing.assert_allclose(found.up, [0, 1, 0], atol=0.1)
            np.testing.assert_allclose(found.left, [1, 0, 0], atol=0.05)
            np.testing.assert_allclose(found.forward, [0, 0, 1], atol=0.1)
            return
    raise AssertionError("no rig in an import frame")


def test_sides_come_from_the_rest_pose_not_from_names():
    rig = hr.mixamo("A")
    swap = {n: n.replace("Left", "@").replace("Right", "Left").replace("@", "Right") for n in rig.names}
    rig.names = [swap[n] for n in rig.names]
    truth = {j: swap[b] for j, b in rig.truth.items()}
    assert truth["l_hip"] == "mixamorig:RightUpLeg"
    assert _wrong(_structural(rig).mapping, truth) == {}


def test_a_character_facing_backwards_keeps_its_own_left():
    rig = hr.vroid("T").transformed(hr.rotation((0, 0, 1), 180.0))
    assert _wrong(_structural(rig).mapping, rig.truth) == {}


def _with_control_duplicate():
    """The SMPL rig with a non-deforming control bone exactly on the left upper arm."""
    rig = hr.smpl_like("T")
    i = rig.names.index("l_shoulder")
    rig.add("upper_arm_ctrl.L", None, rig.heads[i], rig.heads[i] + 0.5 * (rig.tails[i] - rig.heads[i]), deform=False)
    return rig


def test_a_preferred_name_at_the_same_place_breaks_the_tie():
    rig = _with_control_duplicate()
    assert _structural(rig).mapping["l_shoulder"] == "l_shoulder"
    found = _structural(rig, prefer={"l_shoulder": {"upper_arm_ctrl.L"}})
    assert found.mapping["l_shoulder"] == "upper_arm_ctrl.L"


def test_a_preferred_name_does_not_override_the_structure():
    rig = hr.smpl_like("A")
    found = _structural(rig, prefer={"l_elbow": {"l_shoulder"}, "spine2": {"spine1"}, "l_hip": {"r_hip"}})
    assert _wrong(found.mapping, rig.truth) == {}


def _split_upper_arm(rig, at):
    """The rig with its left upper arm split into two chained bones at fraction `at`."""
    i = rig.names.index("l_shoulder")
    head, elbow = rig.heads[i], rig.tails[i]
    rig.tails[i] = head + at * (elbow - head)
    rig.add("l_upper_arm_lower_half", "l_shoulder", rig.tails[i], elbow)
    rig.parents[rig.names.index("l_elbow")] = rig.names.index("l_upper_arm_lower_half")
    return rig


def test_a_twist_joint_inside_a_limb_is_skipped_and_a_close_call_is_unsure():
    clear = _structural(_split_upper_arm(hr.smpl_like("T"), 0.5))
    assert clear.mapping["l_elbow"] == "l_elbow" and "l_elbow" not in clear.unsure()
    close = _structural(_split_upper_arm(hr.smpl_like("T"), 0.9))
    assert close.mapping["l_elbow"] == "l_elbow"
    assert "l_elbow" in close.unsure(), close.confidence["l_elbow"]


def test_a_close_call_goes_to_the_preferred_name_and_a_clear_one_does_not():
    close = _structural(_split_upper_arm(hr.smpl_like("T"), 0.9), prefer={"l_elbow": {"l_upper_arm_lower_half"}})
    assert close.mapping["l_elbow"] == "l_upper_arm_lower_half"
    clear = _structural(_split_upper_arm(hr.smpl_like("T"), 0.5), prefer={"l_elbow": {"l_upper_arm_lower_half"}})
    assert clear.mapping["l_elbow"] == "l_elbow"


def test_what_is_not_a_humanoid_is_refused_with_the_reason():
    n = 30
    heads = np.c_[np.zeros(n), np.zeros(n), np.arange(n) * 0.1]
    with pytest.raises(structure.StructureError, match="body"):
        structure.map_structure([f"b{i}" for i in range(n)], np.arange(n) - 1, heads, heads + [0, 0, 0.1])
    with pytest.raises(structure.StructureError, match="usable bones"):
        structure.map_structure(["a", "b"], [-1, 0], np.zeros((2, 3)), np.ones((2, 3)))
    with pytest.raises(ValueError, match="one parent, head and tail per bone"):
        structure.map_structure(["a", "b"], [-1], np.zeros((2, 3)), np.ones((2, 3)))
    with pytest.raises(ValueError, match="loop"):
        structure.map_structure(["a", "b"] * 9, [1, 0] * 9, np.zeros((18, 3)), np.ones((18, 3)))


def test_without_a_readable_structure_names_alone_map_and_every_joint_is_unsure():
    rig = hr.mixamo("T")
    keep = [i for i, n in enumerate(rig.names) if not any(w in n for w in ("UpLeg", "Leg", "Foot", "Toe"))]
    names = [rig.names[i] for i in keep]      # no legs: no body shape, but the names still match
    index = {old: new for new, old in enumerate(keep)}
    parents = [index.get(rig.parents[i], -1) for i in keep]
    heads, tails = rig.arrays()
    found = automap.auto_map(names, parents, heads[keep], tails[keep])
    assert "body" in found.problem and found.preset == "MIXAMO"
    assert found.mapping["l_elbow"] == "mixamorig:LeftForeArm" and "l_knee" not in found.mapping
    assert sorted(found.unsure()) == sorted(found.mapping)


def test_driven_bones_give_way_to_a_preset_of_keyable_controls():
    rig = hr.rigify_def("T")
    heads, tails = rig.arrays()
    names = list(rig.names)
    controls = {"pelvis": "torso", "spine1": "spine_fk.001", "spine2": "spine_fk.002", "spine3": "spine_fk.003",
                "neck": "neck", "head": "head"}
    for j, b in rig.truth.items():
        if j not in controls:
            side = "L" if j.startswith("l_") else "R"
            kind = {"hip": "thigh_fk", "knee": "shin_fk", "ankle": "foot_fk", "foot": "toe_fk",
                    "collar": "shoulder", "shoulder": "upper_arm_fk", "elbow": "forearm_fk",
                    "wrist": "hand_fk"}[j[2:]]
            controls[j] = f"{kind}.{side}"
    for j, control in controls.items():
        if control not in names:
            i = names.index(rig.truth[j])
            names.append(control)
            rig.parents.append(names.index("root"))
            heads = np.vstack([heads, heads[i]])
            tails = np.vstack([tails, tails[i]])
            rig.deform.append(False)
    keyable = [not n.startswith("DEF-") for n in names]
    found = automap.auto_map(names, rig.parents, heads, tails, use=rig.deform, keyable=keyable)
    assert found.preset == "RIGIFY_FK" and found.mapping == controls
    assert found.confidence["l_hip"] == 1.0
    alone = automap.auto_map(names, rig.parents, heads, tails, use=rig.deform, keyable=keyable, presets=False)
    assert _wrong(alone.mapping, rig.truth) == {}
