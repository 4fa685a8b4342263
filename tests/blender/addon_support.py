"""Helpers of the add-on's headless tests: enabling it from the source tree, a clean scene, the
CMU interaction, a stand-in model, and measuring where a retargeted rig's joints end up."""
import os
import sys

import addon_utils
import bpy
import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ADDON_PARENT = os.path.join(ROOT, "blender_addon")
ADDON = "hitmm_addon"


def cmu_files():
    data = os.environ.get("HITMM_TEST_DATA_DIR", os.path.join(ROOT, "data"))
    return os.path.join(data, "cmu", "20_07.bvh"), os.path.join(data, "cmu", "21_07.bvh")


def enable_addon():
    """The add-on enabled from blender_addon/ (put on sys.path; addon_utils.enable imports it by
    name and, with default_set, lists it in the preferences as an installed add-on would be)."""
    if ADDON_PARENT not in sys.path:
        sys.path.insert(0, ADDON_PARENT)
    if ADDON not in bpy.context.preferences.addons:
        mod = addon_utils.enable(ADDON, default_set=True, handle_error=None)
        assert mod is not None, "addon_utils.enable returned None"
    return sys.modules[ADDON]


def enable_rigify():
    addon_utils.enable("rigify", default_set=True, handle_error=None)
    assert addon_utils.check("rigify")[1], "Rigify did not load"


def clean_scene():
    enable_addon()
    scene = bpy.context.scene
    for collection in (bpy.data.objects, bpy.data.actions, bpy.data.armatures, bpy.data.meshes, bpy.data.texts):
        for item in list(collection):
            collection.remove(item)
    scene.hitmm.takes.clear()
    for prop in scene.hitmm.bl_rna.properties:
        if prop.identifier != "rna_type" and not prop.is_readonly:
            scene.hitmm.property_unset(prop.identifier)
    scene.timeline_markers.clear()
    scene.use_preview_range = False
    scene.frame_start, scene.frame_end = 1, 250
    return scene


def cmu_interaction(text="two soldiers march"):
    import hitmm
    return hitmm.convert_pair(*cmu_files(), text=text)


def save_json(inter, name):
    path = os.path.join(bpy.app.tempdir or "/tmp", name)
    inter.save_json(path)
    return path


class StandInModel:
    """Answers generate/edit with prepared interactions, records the calls, can fail on demand."""
    fps, min_frames, max_frames = 30.0, 15, 300

    def __init__(self, generate=None, edit=None, error=None):
        self.generate_result, self.edit_result, self.error, self.calls = generate, edit, error, []

    def generate(self, text, **kw):
        self.calls.append(("generate", text, kw))
        if kw.get("progress"):
            kw["progress"](0.5, "stand-in")
        if self.error:
            raise self.error
        return self.generate_result

    def edit(self, inter, text, start, end, **kw):
        self.calls.append(("edit", text, start, end, kw))
        if self.error:
            raise self.error
        return self.edit_result


_real_load_model = []


def use_model(model):
    """Makes the add-on use `model` instead of hitmm.load(...); None: the real hitmm.load."""
    native = sys.modules[ADDON + ".native"]
    if not _real_load_model:
        _real_load_model.append(native.load_model)
    native.forget_models()
    native.load_model = (lambda model_dir: model) if model is not None else _real_load_model[0]


def counts():
    return {name: len(getattr(bpy.data, name)) for name in ("objects", "actions", "texts", "armatures")} | {
        "takes": len(bpy.context.scene.hitmm.takes)}


def expect_error(op, *needles, **kwargs):
    """Runs a bpy.ops operator that must fail with an ERROR report naming all needles."""
    try:
        op(**kwargs)
    except RuntimeError as e:
        message = str(e)
    else:
        raise AssertionError(f"{op.idname_py()} did not fail")
    for n in needles:
        assert n.lower() in message.lower(), f"'{n}' not in: {message}"
    return message


def evaluated_heads(obj, bones, frames):
    """World head positions [len(frames), len(bones), 3] of pose bones, from Blender's own
    evaluation of the action at each frame."""
    scene = bpy.context.scene
    out = np.empty((len(frames), len(bones), 3))
    mw = obj.matrix_world
    for i, f in enumerate(frames):
        scene.frame_set(int(f))
        for k, b in enumerate(bones):
            out[i, k] = mw @ obj.pose.bones[b].head
    return out


def native_model():
    return sys.modules[ADDON + ".native"].get_model()
