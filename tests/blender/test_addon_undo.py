"""Undo restores the scene, one undo step per operation: generate (through the stand-in model,
onto the add-on's own characters), edit, accept, revert, load, re-apply, each called as a click
in the UI calls it (bpy.ops with undo=True, its third positional argument), changes the scene;
one ed.undo() brings back exactly the scene before it (actions and their keys, the takes, each
armature's active action: addon_support.scene_state) and ed.redo() the scene after it. In
background mode the first ed.undo_push() creates the undo stack (addon_support.start_undo_history);
the model runs synchronously here (tests/blender/run_gui_tests.py runs it on the worker thread)."""
import bpy

import addon_support as sup
import test_addon_takes as tk


def ready_scene():
    scene = sup.clean_scene()
    bpy.ops.hitmm.create_characters(kind='SMPL')
    inter = sup.cmu_interaction("two soldiers march")
    sup.use_model(sup.StandInModel(generate=inter, edit=tk.edited_copy(inter, *tk.EDIT)))
    scene.hitmm.prompt = "two soldiers march"
    return scene, inter


def with_edit_range(scene):
    first = scene.frame_start
    scene.use_preview_range = True
    scene.frame_preview_start, scene.frame_preview_end = first + tk.EDIT[0], first + tk.EDIT[1] - 1
    scene.hitmm.edit_prompt = "the first raises his right arm"
    scene.hitmm.edit_persons = 'first'


def one_undo_step(op, **kwargs):
    """Runs op as one undoable operation and checks undo and redo; returns (before, after)."""
    before = sup.start_undo_history()
    assert op('EXEC_DEFAULT', True, **kwargs) == {'FINISHED'}
    after = sup.scene_state()
    assert sup.state_difference(after, before), f"{op.idname_py()} changed nothing"
    assert bpy.ops.ed.undo() == {'FINISHED'}
    sup.assert_same_state(sup.scene_state(), before, f"one undo after {op.idname_py()}")
    assert bpy.ops.ed.redo() == {'FINISHED'}
    sup.assert_same_state(sup.scene_state(), after, f"redo of {op.idname_py()}")
    return before, after


def actions_on_characters():
    s = bpy.context.scene.hitmm
    return [o.animation_data.action.name if o.animation_data and o.animation_data.action else None
            for o in (s.person1, s.person2)]


def test_addon_undo_of_generate_removes_the_take_and_its_actions_and_redo_puts_them_back():
    ready_scene()
    before, after = one_undo_step(bpy.ops.hitmm.generate)
    assert not before["takes"] and not before["actions"] and actions_on_characters() != [None, None]
    assert len(after["takes"]) == 1 and len(after["actions"]) == 2
    bpy.ops.ed.undo()
    assert actions_on_characters() == [None, None] and not len(bpy.context.scene.hitmm.takes)


def test_addon_undo_of_a_second_generate_puts_the_first_takes_actions_back_on_the_characters():
    ready_scene()
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    first = actions_on_characters()
    before, after = one_undo_step(bpy.ops.hitmm.generate)
    assert len(after["takes"]) == 2 and actions_on_characters() != first
    bpy.ops.ed.undo()
    assert actions_on_characters() == first


def test_addon_undo_of_edit_removes_the_pending_take():
    scene, _ = ready_scene()
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    with_edit_range(scene)
    before, after = one_undo_step(bpy.ops.hitmm.edit)
    assert len(after["takes"]) == 2 and len(before["takes"]) == 1
    bpy.ops.ed.undo()
    assert bpy.context.scene.hitmm.active_take == 0


def test_addon_undo_of_accept_makes_the_take_pending_again():
    scene, _ = ready_scene()
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    with_edit_range(scene)
    assert bpy.ops.hitmm.edit() == {'FINISHED'}
    one_undo_step(bpy.ops.hitmm.accept_take)
    bpy.ops.ed.undo()
    s = bpy.context.scene.hitmm
    assert s.takes[s.active_take].pending and bpy.ops.hitmm.accept_take.poll()


def test_addon_undo_of_revert_brings_back_the_edit_and_its_actions():
    scene, _ = ready_scene()
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    with_edit_range(scene)
    assert bpy.ops.hitmm.edit() == {'FINISHED'}
    edited = actions_on_characters()
    before, after = one_undo_step(bpy.ops.hitmm.revert_take)
    assert len(after["takes"]) == 1 and len(after["actions"]) == 2 and len(before["actions"]) == 3
    bpy.ops.ed.undo()
    assert actions_on_characters() == edited and bpy.ops.hitmm.revert_take.poll()


def test_addon_undo_of_load_interaction_and_of_reapply():
    ready_scene()
    path = sup.save_json(sup.cmu_interaction("loaded pair"), "undo_loaded.json")
    one_undo_step(bpy.ops.hitmm.load_interaction, filepath=path)
    s = bpy.context.scene.hitmm
    next(m for m in s.person1.hitmm_mapping if m.joint == "l_foot").bone = ""   # re-applied: one bone less
    before, after = one_undo_step(bpy.ops.hitmm.reapply_take)
    assert before["actions"] != after["actions"]


def test_addon_failed_generate_pushes_no_undo_step_and_changes_nothing():
    ready_scene()
    sup.use_model(sup.StandInModel(error=ValueError("stand-in failure")))
    before = sup.start_undo_history()
    sup.expect_error(lambda **kw: bpy.ops.hitmm.generate('EXEC_DEFAULT', True, **kw), "stand-in failure")
    sup.assert_same_state(sup.scene_state(), before, "after the failed generate")
    assert bpy.ops.ed.undo() == {'FINISHED'}
    assert sup.state_difference(sup.scene_state(), before), "the failed generate pushed an undo step"
