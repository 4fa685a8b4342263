"""Bad inputs are reported and change nothing; the add-on loads with a clear message, not a
traceback, when its bundled native module was built for another Python. These check that a failed
operation leaves no new action, object, text or take; undo itself is tested in test_addon_undo.py
(headless: the first ed.undo_push() creates the undo stack) and, for a run on the worker thread
in a real window, in run_gui_tests.py."""
import os
import shutil
import sys
import tempfile

import addon_utils
import bpy

import addon_support as sup


def ready_scene():
    scene = sup.clean_scene()
    bpy.ops.hitmm.create_characters(kind='SMPL')
    sup.use_model(sup.StandInModel(generate=sup.cmu_interaction("x")))
    scene.hitmm.prompt = "two people shake hands"
    return scene


def test_addon_reports_a_missing_armature_and_changes_nothing():
    scene = ready_scene()
    scene.hitmm.person2 = None
    before = sup.counts()
    sup.expect_error(bpy.ops.hitmm.generate, "Person 2", "no armature")
    assert sup.counts() == before
    assert not sup.native_model().calls, "the model ran although the input was bad"


def test_addon_reports_an_armature_that_cannot_be_mapped_and_changes_nothing():
    scene = ready_scene()
    arm = bpy.data.armatures.new("odd")
    obj = bpy.data.objects.new("odd rig", arm)
    scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.mode_set(mode='EDIT')
    for name in ("a", "b", "c"):
        b = arm.edit_bones.new(name)
        b.head, b.tail = (0, 0, 0), (0, 0, 1)
    bpy.ops.object.mode_set(mode='OBJECT')
    scene.hitmm.person1 = obj
    before = sup.counts()
    sup.expect_error(bpy.ops.hitmm.generate, "odd rig", "cannot be mapped", "pelvis")
    assert sup.counts() == before


def test_addon_reports_an_empty_prompt_and_changes_nothing():
    scene = ready_scene()
    scene.hitmm.prompt = "   "
    before = sup.counts()
    sup.expect_error(bpy.ops.hitmm.generate, "prompt")
    assert sup.counts() == before


def test_addon_reports_a_model_error_and_changes_nothing():
    scene = ready_scene()
    sup.use_model(sup.StandInModel(error=ValueError("seconds must be between 1 and 10")))
    before = sup.counts()
    sup.expect_error(bpy.ops.hitmm.generate, "seconds must be between 1 and 10")
    assert sup.counts() == before
    assert scene.hitmm.status.startswith("Failed")


def test_addon_a_later_variation_that_fails_leaves_no_take_of_its_run():
    """Three variations, the second cannot be written: the first is taken back too, and the
    take shown before the run is on the characters again."""
    scene = ready_scene()
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    inter = sup.cmu_interaction("two people shake hands")
    sup.use_model(sup.StandInModel(generate=[inter, inter, inter]))
    scene.hitmm.variations = 3
    module = sys.modules[sup.ADDON + ".scene_takes"]
    real, calls = module.write_take, []

    def second_fails(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise RuntimeError("stand-in: the second take could not be written")
        return real(*args, **kwargs)

    before, state = sup.counts(), sup.scene_state()
    module.write_take = second_fails
    try:
        sup.expect_error(bpy.ops.hitmm.generate, "second take could not be written")
    finally:
        module.write_take = real
    assert len(calls) == 2
    assert sup.counts() == before
    sup.assert_same_state(sup.scene_state(), state, "after the failed run")


def test_addon_reports_an_edit_without_a_range_and_changes_nothing():
    scene = ready_scene()
    assert bpy.ops.hitmm.generate() == {'FINISHED'}
    scene.hitmm.edit_prompt = "they hug"
    before = sup.counts()
    sup.expect_error(bpy.ops.hitmm.edit, "preview range")
    scene.hitmm.edit_range = 'MARKERS'
    sup.expect_error(bpy.ops.hitmm.edit, "two markers")
    scene.use_preview_range = True
    scene.hitmm.edit_range = 'PREVIEW'
    scene.frame_preview_start, scene.frame_preview_end = 500, 600
    sup.expect_error(bpy.ops.hitmm.edit, "outside the interaction")
    assert sup.counts() == before


def test_addon_reports_a_bad_interaction_file_and_changes_nothing():
    ready_scene()
    path = os.path.join(tempfile.mkdtemp(), "broken.json")
    with open(path, "w") as f:
        f.write('{"format": "hitmm.interaction", "version": 1, "persons": []}')
    before = sup.counts()
    sup.expect_error(bpy.ops.hitmm.load_interaction, "broken.json", filepath=path)
    assert sup.counts() == before


def _enable_copy_with_module_for_python_39(backend):
    """A copy of the add-on carrying a hitmm package whose .so is tagged for Python 3.9, enabled
    with $HITMM_ADDON_BACKEND = backend; -> (its native module, root to remove from sys.path)."""
    root = tempfile.mkdtemp()
    copy = os.path.join(root, "hitmm_addon_abi_check")
    shutil.copytree(os.path.join(sup.ADDON_PARENT, sup.ADDON), copy,
                    ignore=shutil.ignore_patterns("__pycache__"))
    os.makedirs(os.path.join(copy, "hitmm"))
    open(os.path.join(copy, "hitmm", "__init__.py"), "w").close()
    open(os.path.join(copy, "hitmm", "_hitmm.cpython-39-x86_64-linux-gnu.so"), "wb").close()
    addon_utils.disable(sup.ADDON, default_set=True)
    sys.path.insert(0, root)
    os.environ["HITMM_ADDON_BACKEND"] = backend
    assert addon_utils.enable("hitmm_addon_abi_check", default_set=True, handle_error=None) is not None
    return sys.modules["hitmm_addon_abi_check.native"], root


def _restore(root, backend):
    addon_utils.disable("hitmm_addon_abi_check", default_set=True)
    sys.path.remove(root)
    if backend is None:
        os.environ.pop("HITMM_ADDON_BACKEND", None)
    else:
        os.environ["HITMM_ADDON_BACKEND"] = backend
    for name in [m for m in sys.modules if m.startswith("hitmm_addon_abi_check")]:
        del sys.modules[name]
    sup.enable_addon()


def test_addon_with_a_native_module_for_another_python_says_what_to_rebuild_when_told_to_use_it():
    before = os.environ.get("HITMM_ADDON_BACKEND")
    native, root = _enable_copy_with_module_for_python_39("module")
    try:
        problem = native.problem
        assert "built for Python 3.9" in problem and "3.11" in problem and "Rebuild" in problem, problem
        assert not bpy.ops.hitmm.generate.poll()
    finally:
        _restore(root, before)
    assert bpy.ops.hitmm.generate.poll()


def test_addon_with_a_native_module_for_another_python_runs_the_model_out_of_process():
    """Automatic: the module does not fit this Python, so the hitmm executable runs the model."""
    before = os.environ.get("HITMM_ADDON_BACKEND")
    native, root = _enable_copy_with_module_for_python_39("auto")
    try:
        assert native.load() is not None, native.problem
        assert native.out_of_process() and "out of process" in native.source, native.source
        assert bpy.ops.hitmm.generate.poll()
    finally:
        _restore(root, before)
    assert bpy.ops.hitmm.generate.poll()


def test_addon_runs_the_model_as_the_environment_asks():
    """ctest runs these tests twice: the native module in Blender's Python, and (with
    HITMM_ADDON_BACKEND=executable) the hitmm executable out of process."""
    native = sys.modules[sup.ADDON + ".native"]
    assert native.load() is not None, native.problem
    forced = os.environ.get("HITMM_ADDON_BACKEND")
    assert native.out_of_process() == (forced == "executable"), (forced, native.source)
