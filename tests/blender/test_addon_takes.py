"""Generating through a stand-in model, editing a range as a new take (keys change only inside
it), switching, accepting and reverting takes."""
import sys

import bpy
import numpy as np

import addon_support as sup

EDIT = (20, 40)  # interaction frames [start, end) changed by the stand-in edit


def edited_copy(inter, start, end):
    """The interaction with person 1's right arm raised on frames [start, end) and every other
    frame identical."""
    import hitmm
    smpl = sys.modules["hitmm_addon.rigmath.smpl"]
    rot = np.array(inter.rotations, dtype=np.float64)
    joints = np.array(inter.joints, dtype=np.float64)
    offsets = np.asarray(inter.offsets(0), dtype=np.float64)
    before = smpl.forward_kinematics(rot[0], joints[0, :, 0], offsets)
    angle = np.radians(70.0)
    lift = np.array([np.cos(angle / 2), 0.0, 0.0, np.sin(angle / 2)])
    sh = smpl.INDEX["r_shoulder"]
    for t in range(start, end):
        w1, v1 = lift[0], lift[1:]
        w2, v2 = rot[0, t, sh, 0], rot[0, t, sh, 1:]
        rot[0, t, sh] = np.r_[w1 * w2 - v1 @ v2, w1 * v2 + w2 * v1 + np.cross(v1, v2)]
    after = smpl.forward_kinematics(rot[0], joints[0, :, 0], offsets)
    joints[0] += after - before
    return hitmm.Interaction(joints.astype(np.float32), inter.text, inter.seed, inter.fps,
                             rot.astype(np.float32), inter.contacts)


def setup(kind='SMPL'):
    scene = sup.clean_scene()
    bpy.ops.hitmm.create_characters(kind=kind)
    inter = sup.cmu_interaction("two soldiers march")
    sup.use_model(sup.StandInModel(generate=inter, edit=edited_copy(inter, *EDIT)))
    scene.hitmm.prompt = "two soldiers march"
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    return scene, inter


def keys(action):
    out = {}
    for fc in action.fcurves:
        co = np.empty(2 * len(fc.keyframe_points), dtype=np.float32)
        fc.keyframe_points.foreach_get("co", co)
        out[(fc.data_path, fc.array_index)] = co.reshape(-1, 2)
    return out


def test_addon_generate_through_the_model_makes_one_take_with_an_action_per_character():
    scene, inter = setup()
    s = scene.hitmm
    assert [t.name for t in s.takes] == ["two soldiers march"]
    take = s.takes[0]
    assert take.action1 == "two soldiers march - HiTMM Person 1", take.action1
    assert s.person1.animation_data.action.name == take.action1
    assert s.person2.animation_data.action.name == take.action2
    assert scene.frame_end - scene.frame_start + 1 == inter.n_frames
    model = sys.modules["hitmm_addon.native"].get_model()
    (kind, text, kw), = model.calls
    assert kind == "generate" and text == "two soldiers march"
    import hitmm
    assert kw["seconds"] is None
    # The add-on's settings start at the native core's sampling defaults.
    sent = {k: kw[k] for k in hitmm.SAMPLING_DEFAULTS}
    assert sent == hitmm.SAMPLING_DEFAULTS, (sent, hitmm.SAMPLING_DEFAULTS)


def test_addon_edit_take_changes_keys_only_inside_its_range():
    scene, inter = setup()
    s = scene.hitmm
    first = scene.frame_start
    scene.use_preview_range = True
    scene.frame_preview_start, scene.frame_preview_end = first + EDIT[0], first + EDIT[1] - 1
    s.edit_prompt = "the first raises his right arm"
    s.edit_persons = 'first'
    original = [s.person1.animation_data.action, s.person2.animation_data.action]
    before = [keys(a) for a in original]
    assert bpy.ops.hitmm.edit() == {'FINISHED'}
    (kind, text, start, end, kw), = [c for c in sup.native_model().calls if c[0] == "edit"]
    assert (text, start, end, kw["persons"]) == ("the first raises his right arm", *EDIT, "first")
    take = s.takes[s.active_take]
    assert take.name == "two soldiers march take 2" and take.pending and take.base == "two soldiers march"
    new = bpy.data.actions[take.action1]
    assert new != original[0] and s.person1.animation_data.action == new
    assert take.action2 == original[1].name, "person 2 was not edited and keeps its action"
    for action, old in zip(original, before):
        assert all(np.array_equal(v, keys(action)[k]) for k, v in old.items()), "the original action changed"
    after = keys(new)
    frames = before[0][next(iter(before[0]))][:, 0] - first
    outside = (frames < EDIT[0]) | (frames >= EDIT[1])
    changed_inside = 0
    for k, old in before[0].items():
        assert np.array_equal(after[k][outside], old[outside]), f"{k} changed outside the edit range"
        changed_inside += int(np.abs(after[k][~outside, 1] - old[~outside, 1]).max() > 1e-3)
    assert changed_inside >= 4, "the edit changed (almost) nothing inside its range"


def test_addon_edit_says_why_the_model_edited_where_the_persons_stand():
    scene, inter = setup()
    s = scene.hitmm
    why = ("the persons stand 3.3 m apart at frame 30 and \"the first person pushes the second\" stands them "
           "0.4 m apart: walking up is made only where they need not walk back before frame 70")
    sup.native_model().edit_warning = why
    scene.use_preview_range = True
    scene.frame_preview_start, scene.frame_preview_end = scene.frame_start + EDIT[0], scene.frame_start + EDIT[1] - 1
    s.edit_prompt = "the second person pushes the first"
    assert bpy.ops.hitmm.edit() == {'FINISHED'}
    assert "note: " + why in s.last_status, s.last_status
    assert s.takes[s.active_take].pending, "the edit is still made, as a take"


def test_addon_revert_restores_the_original_actions_and_accept_keeps_the_take():
    scene, inter = setup()
    s = scene.hitmm
    first = scene.frame_start
    scene.timeline_markers.new("a", frame=first + EDIT[0])
    scene.timeline_markers.new("b", frame=first + EDIT[1] - 1)
    s.edit_range = 'MARKERS'
    s.edit_prompt = "both wave"
    original = (s.person1.animation_data.action.name, s.person2.animation_data.action.name)
    assert bpy.ops.hitmm.edit() == {'FINISHED'}
    take = s.takes[s.active_take]
    made = (take.action1, take.action2)
    assert set(made).isdisjoint(original)
    assert bpy.ops.hitmm.revert_take() == {'FINISHED'}
    assert (s.person1.animation_data.action.name, s.person2.animation_data.action.name) == original
    assert [t.name for t in s.takes] == ["two soldiers march"]
    assert not any(bpy.data.actions.get(n) for n in made)
    assert bpy.ops.hitmm.edit() == {'FINISHED'}
    assert bpy.ops.hitmm.accept_take() == {'FINISHED'}
    assert not s.takes[s.active_take].pending
    s.active_take = 0
    assert s.person1.animation_data.action.name == original[0], "switching takes puts their actions back"
    s.active_take = 1
    assert s.person1.animation_data.action.name == s.takes[1].action1


def test_addon_variations_become_switchable_takes():
    scene = sup.clean_scene()
    bpy.ops.hitmm.create_characters(kind='SMPL')
    inter = sup.cmu_interaction("a pair")
    sup.use_model(sup.StandInModel(generate=[inter, inter, inter]))
    scene.hitmm.prompt = "a pair"
    scene.hitmm.variations = 3
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    assert [t.name for t in scene.hitmm.takes] == ["a pair", "a pair take 2", "a pair take 3"]
    assert scene.hitmm.active_take == 0
