"""The CMU interaction retargeted with the "Rigify FK controls" preset onto a rig that Rigify
generates from its human metarig (Person 2 is the other metarig): the generated rig's deform
(DEF-) bones, which follow the FK controls through MCH, ORG and tweak bones and their
constraints, end up where the solver puts the joints, and hips, feet and hands follow the source
as closely as on a metarig (tolerances: TOLERANCE_M of test_addon_retarget)."""
import sys

import bpy
import numpy as np

import addon_support as sup
import test_addon_retarget as rt

# Measured on the CMU pair (61 frames), the generated rig's DEF bones: hips_xy 0.0000, hips_z
# 0.020, feet 0.048, hands 0.041, solver 0.0000, head 0.0000 m / 0.01 deg (the metarig as Person 2:
# feet 0.079, hands 0.031, which the worst distances printed include). Before the add-on followed
# Rigify's set-up: hips_xy 0.041 and feet 0.072 (the legs hang from spine_fk.001, which turns with
# spine1, not from the torso), hands 0.090 and solver 0.111 (the arms follow the shoulder control
# through ORG-shoulder's Copy Transforms, not through a parent), head 0.010 m / 20.4 deg
# (neck_follow 0.5 and head_follow 0 kept part or all of the torso's rotation).
# HEAD_TOLERANCE: the head bone's head (m) and rotation (degrees) against the solver's.
HEAD_TOLERANCE = (0.001, 0.5)

DEF_BONES = {f"{s}_{joint}": f"DEF-{bone}.{S}" for s, S in (("l", "L"), ("r", "R")) for joint, bone in (
    ("hip", "thigh"), ("ankle", "foot"), ("shoulder", "upper_arm"), ("elbow", "forearm"), ("wrist", "hand"))}


def generate_rig(metarig):
    """The rig Rigify generates from metarig (Rigify's own operator, on the active object)."""
    bpy.context.view_layer.objects.active = metarig
    assert bpy.ops.pose.rigify_generate() == {'FINISHED'}
    rig = bpy.context.view_layer.objects.active
    assert rig is not metarig and "DEF-thigh.L" in rig.data.bones, rig
    return rig


def head_errors(scene, inter, obj):
    """Largest distance (m) and angle (degrees) between DEF-spine.006 (a copy of the head control)
    and where the solver puts the head bone, over every frame."""
    rig_data, scene_takes, retarget = rt.modules()
    objs = scene_takes.characters(scene)
    rigs = [rig_data.read_rig(o, rig_data.mapping_of(o)) for o in objs]
    srcs = scene_takes.sources_of(inter)
    p = objs.index(obj)
    pose = retarget.retarget(srcs[p], rigs[p], retarget.make_placement(srcs, rigs))
    head = rigs[p].bone_of("head")
    first = scene.hitmm.takes[scene.hitmm.active_take].first_frame
    distance = angle = 0.0
    for t in range(inter.n_frames):
        scene.frame_set(first + t)
        m = obj.matrix_world @ obj.pose.bones["DEF-spine.006"].matrix
        rot = np.array(m.to_3x3().normalized())
        cos = (np.trace(rot.T @ pose.world_rot[t, head]) - 1) / 2
        distance = max(distance, float(np.linalg.norm(np.array(m.translation) - pose.heads[t, head])))
        angle = max(angle, float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))))
    return distance, angle


def test_addon_retargets_cmu_onto_a_generated_rigify_rig_through_its_fk_controls():
    sup.enable_rigify()
    scene = sup.clean_scene()
    bpy.ops.hitmm.create_characters(kind='RIGIFY')
    rig = generate_rig(scene.hitmm.person1)
    scene.hitmm.person1 = rig
    inter = rt.load_cmu(scene)
    assert rig.hitmm_preset == "RIGIFY_FK", rig.hitmm_preset
    assert sys.modules["hitmm_addon.rig_data"].unsure_joints(rig) == []
    assert len(rt.check_every_frame_keyed(rig, scene.frame_start, inter.n_frames)) == 22
    switches = sys.modules["hitmm_addon.rigmath.bone_names"].RIGIFY_FK_SWITCHES
    for holder, name in (("thigh_parent.L", "IK_FK"), ("upper_arm_parent.R", "FK_limb_follow"),
                         ("torso", "neck_follow"), ("torso", "head_follow")):
        assert rig.pose.bones[holder][name] == switches[name], (holder, name)
    rt.follow_errors(scene, inter, "generated Rigify rig (DEF bones)", measured={rig.name: DEF_BONES})
    distance, angle = head_errors(scene, inter, rig)
    print(f"    head of the generated rig: {distance:.4f} m, {angle:.2f} deg")
    assert distance <= HEAD_TOLERANCE[0] and angle <= HEAD_TOLERANCE[1], (distance, angle)
