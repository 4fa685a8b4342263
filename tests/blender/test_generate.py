"""test_generate_*: the add-on driving the real generator (hitmm.load(), the bundled model or
HITMM_MODEL_DIR). These need the generator API (hitmm.load, Model.generate/edit, hitmm.Cancelled)."""
import os

import bpy
import numpy as np

import addon_support as sup

QUICK = dict(iterations=4)


def real_model_scene():
    scene = sup.clean_scene()
    sup.use_model(None)
    model_dir = os.environ.get("HITMM_MODEL_DIR")
    if model_dir:
        bpy.context.preferences.addons[sup.ADDON].preferences.model_dir = model_dir
    bpy.ops.hitmm.create_characters(kind='SMPL')
    s = scene.hitmm
    s.prompt = "one person waves, the other waves back"
    s.automatic_length, s.seconds, s.iterations, s.seed = False, 2.0, QUICK["iterations"], 3
    return scene


def model():
    return sup.native_model()


def test_generate_from_text_puts_both_characters_in_motion():
    scene = real_model_scene()
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    take = scene.hitmm.takes[0]
    assert take.n_frames == round(2.0 * model().fps), take.n_frames
    for obj in (scene.hitmm.person1, scene.hitmm.person2):
        action = obj.animation_data.action
        root = [fc for fc in action.fcurves if fc.data_path.endswith(".location")]
        assert all(len(fc.keyframe_points) == take.n_frames for fc in action.fcurves)
        moved = max(np.ptp([k.co[1] for k in fc.keyframe_points]) for fc in action.fcurves if fc not in root)
        assert moved > 0.05, f"{obj.name} hardly moves"


def test_generate_same_seed_gives_the_same_take():
    scene = real_model_scene()
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    a, b = (bpy.data.actions[t.action1] for t in scene.hitmm.takes)
    for fa in a.fcurves:
        fb = b.fcurves.find(fa.data_path, index=fa.array_index)
        assert [k.co[1] for k in fa.keyframe_points] == [k.co[1] for k in fb.keyframe_points]


def test_generate_edit_of_a_range_keeps_keys_outside_it():
    scene = real_model_scene()
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    s = scene.hitmm
    base = s.takes[0]
    scene.use_preview_range = True
    scene.frame_preview_start, scene.frame_preview_end = base.first_frame + 20, base.first_frame + 44
    s.edit_prompt, s.edit_persons = "the second person jumps", 'second'
    assert bpy.ops.hitmm.edit() == {'FINISHED'}
    take = s.takes[s.active_take]
    assert take.pending and take.action1 == base.action1 and take.action2 != base.action2
    old, new = bpy.data.actions[base.action2], bpy.data.actions[take.action2]
    for fo in old.fcurves:
        fn = new.fcurves.find(fo.data_path, index=fo.array_index)
        for ko, kn in zip(fo.keyframe_points, fn.keyframe_points):
            if not 20 <= ko.co[0] - base.first_frame < 45:
                assert ko.co[1] == kn.co[1], f"{fo.data_path} changed outside the range at {ko.co[0]}"


def test_generate_cancel_through_the_progress_callback():
    hitmm = sup.addon_hitmm()
    real_model_scene()
    calls = []

    def stop(fraction, stage):
        calls.append((fraction, stage))
        return False
    try:
        model().generate("two people hug", seconds=2.0, progress=stop, **QUICK)
    except hitmm.Cancelled:
        pass
    else:
        raise AssertionError("returning False from progress did not cancel")
    assert calls and issubclass(hitmm.Cancelled, RuntimeError)


def test_generate_bad_length_is_reported_and_changes_nothing():
    scene = real_model_scene()
    scene.hitmm.seconds = min(20.0, (model().max_frames + model().fps) / model().fps)
    before = sup.counts()
    sup.expect_error(bpy.ops.hitmm.generate, "HiTMM")
    assert sup.counts() == before


def test_generate_sampling_panel_switches_reach_the_generator():
    import hitmm
    scene = real_model_scene()
    s = scene.hitmm
    s.prompt = "two people shake hands"
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    s.refine = False
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    on, off = (sup.take_interaction(t) for t in s.takes)
    direct = model().generate("two people shake hands", seconds=2.0, seed=3, refine=False, **QUICK)
    assert np.allclose(off.joints, direct.joints, atol=1e-5), "refine off is not the generator's refine=False"
    assert not np.array_equal(on.joints, off.joints), "refine on and off give the same take"


def test_generate_status_says_how_the_prompt_was_read():
    scene = real_model_scene()
    s = scene.hitmm
    s.prompt = "they meet and clasp right hands"
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    reading = sup.take_interaction(s.takes[0]).reading
    assert "clasp -> " in reading, reading
    assert reading in s.last_status, s.last_status
    s.wordnet = False
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    assert "clasp -> " not in s.last_status, s.last_status


def test_generate_from_markers_makes_one_take_of_every_prompt():
    scene = real_model_scene()
    scene.frame_end = 150
    for frame, text in ((11, "two people shake hands"), (71, "they walk side by side")):
        scene.timeline_markers.new(text, frame=frame)
    assert bpy.ops.hitmm.generate_sequence() == {'FINISHED'}
    take = scene.hitmm.takes[0]
    inter = sup.take_interaction(take)
    assert take.first_frame == 11 and inter.n_frames == 60 + 80, (take.first_frame, inter.n_frames)
    assert [(s["first"], s["end"]) for s in inter.segments] == [(0, 60), (60, 140)]
    assert "2 prompts" in scene.hitmm.last_status


def test_generate_from_markers_needs_two_named_markers():
    scene = real_model_scene()
    scene.timeline_markers.new("two people hug", frame=1)
    before = sup.counts()
    sup.expect_error(bpy.ops.hitmm.generate_sequence, "two or more timeline markers")
    assert sup.counts() == before


def test_a_long_take_from_markers_is_keyed_throughout_and_edits_inside():
    """22 s from three markers (more than one generation's 10 s), then an edit in its middle:
    keys over the whole take; the edit changes the interaction only inside its range."""
    scene = real_model_scene()
    scene.frame_start, scene.frame_end = 1, 660
    for frame, text in ((1, "two people walk toward each other"), (301, "two people shake hands"),
                        (451, "they walk side by side")):
        scene.timeline_markers.new(text, frame=frame)
    assert bpy.ops.hitmm.generate_sequence() == {'FINISHED'}
    s = scene.hitmm
    take = s.takes[0]
    inter = sup.take_interaction(take)
    spans = [(g["first"], g["end"]) for g in inter.segments]
    assert inter.n_frames == 660 and spans == [(0, 300), (300, 450), (450, 660)], (inter.n_frames, spans)
    for obj in (s.person1, s.person2):
        start, end = obj.animation_data.action.frame_range
        assert start <= 1 and end >= 660, (obj.name, start, end)
    travel = np.linalg.norm(inter.joints[:, -1, 0] - inter.joints[:, 0, 0], axis=-1)
    assert (travel > 0.3).any(), f"nobody moved over 22 s: {travel}"
    scene.timeline_markers.clear()
    scene.use_preview_range = True
    scene.frame_preview_start, scene.frame_preview_end = 401, 460
    s.edit_prompt, s.edit_persons = "the second person waves", 'second'
    assert bpy.ops.hitmm.edit() == {'FINISHED'}, s.last_status
    edited = sup.take_interaction(s.takes[s.active_take])
    assert edited.n_frames == 660
    assert np.array_equal(edited.joints[:, :400], inter.joints[:, :400])
    assert np.array_equal(edited.joints[:, 460:], inter.joints[:, 460:])
    assert np.array_equal(edited.joints[0], inter.joints[0]), "person 1 is kept"
    assert np.abs(edited.joints[1, 400:460] - inter.joints[1, 400:460]).max() > 0.01
