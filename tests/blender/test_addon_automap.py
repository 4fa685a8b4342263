"""Auto-Map on real armatures built from tests/python/humanoid_rigs.py (bones rolled at random,
non-deforming helpers, Character Creator's FBX import transform on the object): the structure
alone maps all 22 joints right on each, the Auto-Map button maps the same and marks no joint
unsure, and the CMU interaction retargets onto such rigs as well as onto the add-on's own (the
tolerances of test_addon_retarget)."""
import os
import sys

import bpy
import numpy as np
from mathutils import Matrix, Vector

import addon_support as sup
import test_addon_retarget as rt

sys.path.insert(0, os.path.join(sup.ROOT, "tests", "python"))
import humanoid_rigs as hr  # noqa: E402

# The object transform of a Character Creator FBX import (rotated 90 degrees about X, scale
# 0.01); the bones are in hr.CC_IMPORT's frame, so the character stands upright in the world.
CC_OBJECT = Matrix.Rotation(np.pi / 2, 4, 'X') @ Matrix.Scale(0.01, 4)


def build_armature(rig, name, matrix=None, location=(0.0, 0.0, 0.0), seed=0):
    """An armature object with the rig's bones (rolls random), deform flags as the rig says."""
    rng = np.random.default_rng(seed)
    arm = bpy.data.armatures.new(name)
    obj = bpy.data.objects.new(name, arm)
    bpy.context.collection.objects.link(obj)
    if matrix is not None:
        obj.matrix_world = matrix
    obj.location = location
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.mode_set(mode='EDIT')
    try:
        made = []
        for n, head, tail, deform in zip(rig.names, rig.heads, rig.tails, rig.deform):
            b = arm.edit_bones.new(n)
            b.head, b.tail = Vector(head), Vector(tail)
            b.roll = float(rng.uniform(-np.pi, np.pi))
            b.use_deform = deform
            made.append(b)
        for b, p in zip(made, rig.parents):
            if p >= 0:
                b.parent = made[p]
    finally:
        bpy.ops.object.mode_set(mode='OBJECT')
    assert sorted(b.name for b in arm.bones) == sorted(rig.names), "Blender renamed or dropped bones"
    return obj


def rigs_in_blender():
    """(label, rig, object matrix) of every test rig; the CC one with its import transform."""
    out = []
    for label, rig in hr.all_rigs():
        out.append((label, rig, CC_OBJECT if "FBX import" in label else None))
    return out


def test_addon_structure_alone_maps_all_22_joints_on_every_test_rig():
    sup.clean_scene()
    rig_data = sys.modules["hitmm_addon.rig_data"]
    for i, (label, rig, matrix) in enumerate(rigs_in_blender()):
        obj = build_armature(rig, f"rig {i}", matrix, seed=i)
        found = rig_data.structural_mapping(obj, presets=False)
        wrong = {j: (found.mapping.get(j), b) for j, b in rig.truth.items() if found.mapping.get(j) != b}
        assert not wrong, f"{label}: {wrong}"
        assert not found.unsure(), f"{label}: unsure {found.unsure()}"
        print(f"    {label}: 22 of 22 joints right from the structure alone")


def test_addon_auto_map_button_maps_every_test_rig_and_marks_nothing_unsure():
    scene = sup.clean_scene()
    rig_data = sys.modules["hitmm_addon.rig_data"]
    for i, (label, rig, matrix) in enumerate(rigs_in_blender()):
        obj = build_armature(rig, f"rig {i}", matrix, seed=10 + i)
        scene.hitmm.person1 = obj
        scene.hitmm.mapping_person = '0'
        assert bpy.ops.hitmm.auto_map(preset='AUTO') == {'FINISHED'}
        mapped = rig_data.mapping_of(obj)
        assert mapped == rig.truth, f"{label}: {set(mapped.items()) ^ set(rig.truth.items())}"
        assert rig_data.unsure_joints(obj) == [], label
        assert all(m.confidence >= 0.75 for m in obj.hitmm_mapping), label


def test_addon_mapping_list_marks_an_unsure_joint_until_a_bone_is_picked_by_hand():
    sup.clean_scene()
    rig_data = sys.modules["hitmm_addon.rig_data"]
    rig = hr.smpl_like("T")
    i = rig.names.index("l_shoulder")
    head, elbow = rig.heads[i], rig.tails[i]
    rig.tails[i] = head + 0.9 * (elbow - head)         # a joint close to the elbow: a close call
    rig.add("l_arm_lower", "l_shoulder", rig.tails[i], elbow)
    rig.parents[rig.names.index("l_elbow")] = rig.names.index("l_arm_lower")
    obj = build_armature(rig, "close call")
    rig_data.fill_mapping(obj)
    assert rig_data.mapping_of(obj)["l_elbow"] == "l_elbow"
    assert rig_data.unsure_joints(obj) == ["l_elbow"]
    item = next(m for m in obj.hitmm_mapping if m.joint == "l_elbow")
    item.bone = "l_arm_lower"
    assert rig_data.unsure_joints(obj) == [] and item.confidence == 1.0


# Pairs of rigs (standing upright in the world, of human size: the retarget tolerances are in
# metres) that the CMU pair is put on.
RETARGET_PAIRS = (("character creator A (FBX import frame)", "vroid A"),
                  ("daz genesis 8 A", "meaningless names T"),
                  ("unreal / actorcore A turned 90 degrees", "rigify DEF T"))


def test_addon_retargets_cmu_onto_auto_mapped_rigs_of_other_conventions():
    by_label = {label: (rig, matrix) for label, rig, matrix in rigs_in_blender()}
    by_label["unreal / actorcore A turned 90 degrees"] = (
        hr.unreal_actorcore("A").transformed(hr.rotation((0, 0, 1), 90.0)), None)
    for k, pair in enumerate(RETARGET_PAIRS):
        scene = sup.clean_scene()
        objs = []
        for p, label in enumerate(pair):
            rig, matrix = by_label[label]
            obj = build_armature(rig, f"{label} {p}", matrix, seed=100 * k + p)
            obj.location = obj.location + Vector((-0.6 + 1.2 * p, 0.0, 0.0))
            objs.append(obj)
        scene.hitmm.person1, scene.hitmm.person2 = objs
        inter = rt.load_cmu(scene)
        for obj in objs:
            assert len(rt.check_every_frame_keyed(obj, scene.frame_start, inter.n_frames)) == 22, obj.name
        rt.follow_errors(scene, inter, " + ".join(pair))
