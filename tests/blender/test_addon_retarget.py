"""The CMU interaction retargeted by the add-on onto its own armatures, two Rigify metarigs and a
rolled, turned, scaled rig with Mixamo names: keys on every frame, and where hips, feet and hands
end up in Blender's own evaluation."""
import sys

import bpy
import numpy as np

import addon_support as sup

# Measured on the CMU pair (61 frames): hips_xy 0.0000, hips_z 0.020, feet 0.042 (SMPL) / 0.079
# (Rigify) / 0.052 (Mixamo-named), hands 0.044 / 0.041 / 0.054, solver 0.0000; the limits leave
# about 1.5x headroom.
# hips: midpoint of the hip joints vs the source's scaled by the leg-length ratio, horizontally
#       and vertically (the foot lock may lower the hips by up to 2 cm so a planted leg reaches).
# feet: ankles vs the source's scaled; the foot lock holds planted ankles still where the source
#       itself slides by up to 5 cm, and a rig's own thigh/shin proportions put a swinging ankle
#       a few cm elsewhere (most of Rigify's figure).
# hands: wrist relative to the shoulder (upper-arm joint) vs the source's, scaled by arm length;
#        what remains comes from different upper/lower arm proportions.
TOLERANCE_M = {"hips_xy": 0.005, "hips_z": 0.03, "feet": 0.12, "hands": 0.08, "solver": 0.001}


def modules():
    sup.enable_addon()
    m = sys.modules
    return m["hitmm_addon.rig_data"], m["hitmm_addon.scene_takes"], m["hitmm_addon.rigmath.retarget"]


def load_cmu(scene):
    inter = sup.cmu_interaction()
    result = bpy.ops.hitmm.load_interaction(filepath=sup.save_json(inter, "march.json"))
    assert result == {'FINISHED'}, result
    return inter


def check_every_frame_keyed(obj, first, n):
    action = obj.animation_data.action
    mapping = obj.hitmm_mapping
    mapped = [m.bone for m in mapping if m.bone]
    frames = first + np.arange(n, dtype=np.float32)
    linear = bpy.types.Keyframe.bl_rna.properties["interpolation"].enum_items["LINEAR"].value
    for bone in mapped:
        for k in range(4):
            fc = action.fcurves.find(f'pose.bones["{bone}"].rotation_quaternion', index=k)
            assert fc is not None, f"{obj.name}: {bone} has no rotation key curve {k}"
            co = np.empty(2 * len(fc.keyframe_points), dtype=np.float32)
            fc.keyframe_points.foreach_get("co", co)
            assert np.array_equal(co[0::2], frames), f"{obj.name}: {bone} is not keyed on every frame"
            interp = np.empty(len(fc.keyframe_points), dtype=np.int32)
            fc.keyframe_points.foreach_get("interpolation", interp)
            assert (interp == linear).all()
        q = np.array([[action.fcurves.find(f'pose.bones["{bone}"].rotation_quaternion', index=k).keyframe_points[t].co[1]
                       for k in range(4)] for t in range(n)])
        assert (np.sum(q[1:] * q[:-1], axis=1) >= 0).all(), f"{bone}: quaternion sign flips"
    root = obj.hitmm_mapping[0].bone
    assert all(action.fcurves.find(f'pose.bones["{root}"].location', index=k) for k in range(3))
    return mapped


def follow_errors(scene, inter, label="", measured=None):
    """Largest distances (m) between where the rigs' hips, feet and hands are and where the source
    puts them (scaled to each rig), over every frame of both people. measured: {armature name:
    {joint: bone}}, bones measured in place of the mapped ones (a generated Rigify rig's DEF bones);
    'solver' compares them with where the solver puts the mapped bones."""
    rig_data, scene_takes, retarget = modules()
    objs = scene_takes.characters(scene)
    rigs = [rig_data.read_rig(o, rig_data.mapping_of(o)) for o in objs]
    srcs = scene_takes.sources_of(inter)
    placement = retarget.make_placement(srcs, rigs)
    first = scene.hitmm.takes[scene.hitmm.active_take].first_frame
    frames = first + np.arange(inter.n_frames)
    worst = {k: 0.0 for k in TOLERANCE_M}
    for p, (obj, rig, src) in enumerate(zip(objs, rigs, srcs)):
        bone = {j: rig.names[rig.bone_of(j)] for j in ("l_hip", "r_hip", "l_ankle", "r_ankle", "l_shoulder",
                                                        "r_shoulder", "l_elbow", "r_elbow", "l_wrist", "r_wrist")}
        joints = list(bone)
        instead = (measured or {}).get(obj.name, {})
        heads = sup.evaluated_heads(obj, [instead.get(j, bone[j]) for j in joints], frames)
        h = {j: heads[:, i] for i, j in enumerate(joints)}
        scale = retarget.person_scale(src, rig, placement)
        P = src.positions
        I = sys.modules["hitmm_addon.rigmath.smpl"].INDEX
        S = scale.apply(P)
        hips = 0.5 * (h["l_hip"] + h["r_hip"]) - 0.5 * (S[:, I["l_hip"]] + S[:, I["r_hip"]])
        feet = max(np.linalg.norm(h[a] - S[:, I[a]], axis=-1).max() for a in ("l_ankle", "r_ankle"))
        hands = 0.0
        for s in ("l", "r"):
            rest = rig.rest_head
            arm_t = (np.linalg.norm(rest[rig.bone_of(f"{s}_elbow")] - rest[rig.bone_of(f"{s}_shoulder")])
                     + np.linalg.norm(rest[rig.bone_of(f"{s}_wrist")] - rest[rig.bone_of(f"{s}_elbow")]))
            o = np.asarray(inter.offsets(p))
            arm_s = np.linalg.norm(o[I[f"{s}_elbow"]]) + np.linalg.norm(o[I[f"{s}_wrist"]])
            want = h[f"{s}_shoulder"] + arm_t / arm_s * (P[:, I[f"{s}_wrist"]] - P[:, I[f"{s}_shoulder"]])
            hands = max(hands, np.linalg.norm(h[f"{s}_wrist"] - want, axis=-1).max())
        pose = retarget.retarget(src, rig, placement)
        solver = max(np.linalg.norm(heads[:, i] - pose.heads[:, rig.bone_of(j)], axis=-1).max()
                     for i, j in enumerate(joints))
        for k, v in (("hips_xy", np.linalg.norm(hips[:, :2], axis=-1).max()), ("hips_z", np.abs(hips[:, 2]).max()),
                     ("feet", feet), ("hands", hands), ("solver", solver)):
            worst[k] = max(worst[k], float(v))
    print(f"    {label} worst distances (m): " + ", ".join(f"{k} {v:.4f}" for k, v in worst.items()))
    for k, v in worst.items():
        assert v <= TOLERANCE_M[k], f"{label}: {k} off by {v:.4f} m (tolerance {TOLERANCE_M[k]} m)"
    return worst


def test_addon_retargets_cmu_onto_its_own_armatures():
    scene = sup.clean_scene()
    bpy.ops.hitmm.create_characters(kind='SMPL')
    inter = load_cmu(scene)
    for obj in sup_characters(scene):
        assert obj.hitmm_preset == "SMPL"
        assert len(check_every_frame_keyed(obj, scene.frame_start, inter.n_frames)) == 22
    follow_errors(scene, inter, "SMPL armatures")


def test_addon_retargets_cmu_onto_rigify_metarigs():
    sup.enable_rigify()
    scene = sup.clean_scene()
    bpy.ops.hitmm.create_characters(kind='RIGIFY')
    inter = load_cmu(scene)
    for obj in sup_characters(scene):
        assert obj.hitmm_preset == "RIGIFY_METARIG", obj.hitmm_preset
        assert len(check_every_frame_keyed(obj, scene.frame_start, inter.n_frames)) == 22
    follow_errors(scene, inter, "Rigify metarigs")


def test_addon_retargets_onto_a_rolled_turned_scaled_rig_with_mixamo_names():
    scene = sup.clean_scene()
    bpy.ops.hitmm.create_characters(kind='SMPL')
    rng = np.random.default_rng(7)
    names = {"pelvis": "Hips", "spine1": "Spine", "spine2": "Spine1", "spine3": "Spine2", "neck": "Neck",
             "head": "Head"}
    for side, word in (("l", "Left"), ("r", "Right")):
        names |= {f"{side}_hip": f"{word}UpLeg", f"{side}_knee": f"{word}Leg", f"{side}_ankle": f"{word}Foot",
                  f"{side}_foot": f"{word}ToeBase", f"{side}_collar": f"{word}Shoulder",
                  f"{side}_shoulder": f"{word}Arm", f"{side}_elbow": f"{word}ForeArm", f"{side}_wrist": f"{word}Hand"}
    for obj in sup_characters(scene):
        bpy.context.view_layer.objects.active = obj
        bpy.ops.object.mode_set(mode='EDIT')
        for b in obj.data.edit_bones:
            b.roll = float(rng.uniform(-np.pi, np.pi))
            b.name = "mixamorig:" + names[b.name]
        bpy.ops.object.mode_set(mode='OBJECT')
        obj.rotation_euler = (0.0, 0.0, 2.0)
        obj.scale = (1.25, 1.25, 1.25)
        obj.hitmm_mapping.clear()
    inter = load_cmu(scene)
    for obj in sup_characters(scene):
        assert obj.hitmm_preset == "MIXAMO", obj.hitmm_preset
    follow_errors(scene, inter, "rolled Mixamo-named rigs")


def sup_characters(scene):
    return [scene.hitmm.person1, scene.hitmm.person2]
