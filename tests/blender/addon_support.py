"""Helpers of the add-on's headless tests: enabling it from the source tree, a clean scene, the
CMU interaction, a stand-in model, and measuring where a retargeted rig's joints end up."""
import hashlib
import os
import sys
import threading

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


def selected(tests):
    """The (name, function) pairs whose name holds the word given as `-k WORD` after Blender's `--`
    (all of them without it)."""
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if "-k" not in argv:
        return tests
    word = argv[argv.index("-k") + 1]
    return [(n, f) for n, f in tests if word in n]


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
    """Answers generate/edit with prepared interactions, records the calls, can fail on demand.
    With steps=N it runs like the real model on the add-on's worker thread, one step at a time:
    before each of its N progress reports it waits for the test to release `gate` (a semaphore),
    so a test decides exactly how far a run gets; `step` says how far it got. A progress
    callback answering False (cancelled) makes it raise the Cancelled of the hitmm the add-on
    runs (the package, or the out-of-process stand-in for it), as the real model does. edit_warning:
    a note its edit appends to its notes list, as the model's does."""
    fps, min_frames, max_frames = 30.0, 15, 300

    def __init__(self, generate=None, edit=None, error=None, steps=0, timeout=60.0, edit_warning=None):
        self.generate_result, self.edit_result, self.error, self.calls = generate, edit, error, []
        self.edit_warning = edit_warning  # a note edit appends, as the model notes an edit made where the persons stand
        self.steps, self.timeout, self.step, self.threads = steps, timeout, 0, []
        self.gate = threading.Semaphore(0)

    def _run(self, progress):
        self.threads.append(threading.get_ident())
        for i in range(1, self.steps + 1):
            if not self.gate.acquire(timeout=self.timeout):
                raise RuntimeError(f"stand-in model: step {i} was never released")
            self.step = i
            if progress is not None and not progress(i / self.steps, f"stand-in step {i}"):
                raise addon_hitmm().Cancelled("cancelled")
        if self.error:
            raise self.error

    def generate(self, text, **kw):
        self.calls.append(("generate", text, kw))
        if kw.get("progress") and not self.steps:
            kw["progress"](0.5, "stand-in")
        self._run(kw.get("progress"))
        return self.generate_result

    def edit(self, inter, text, start, end, **kw):
        self.calls.append(("edit", text, start, end, kw))
        self._run(kw.get("progress"))
        if self.edit_warning:
            kw["notes"].append(self.edit_warning)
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


def addon_hitmm():
    """The hitmm the add-on runs: the package, or its out-of-process stand-in."""
    return sys.modules[ADDON + ".native"].load()


def _idprops(holder):
    return tuple(sorted((k, repr(v.to_dict() if hasattr(v, "to_dict") else v)) for k, v in holder.items()))


def _rna_values(item):
    return tuple((p.identifier, getattr(item, p.identifier)) for p in item.bl_rna.properties
                 if p.identifier != "rna_type" and p.type not in {'POINTER', 'COLLECTION'})


def scene_state():
    """What an operation of the add-on may change, as a comparable value (fetched afresh from
    bpy.data each call: after an undo, older Python references are stale): every action with its
    keys (hashed), custom properties and fake user; the takes list and active take; each
    armature's active action, bone rotation modes, mapping and custom pose-bone properties; the
    objects, texts (hashed), frame range, current frame and fps. The status line, progress and
    running flag are left out: they report on the last run rather than being part of the scene."""
    scene = bpy.context.scene
    s = scene.hitmm
    actions = {}
    for a in bpy.data.actions:
        curves = []
        for fc in a.fcurves:
            co = np.empty(2 * len(fc.keyframe_points), dtype=np.float32)
            fc.keyframe_points.foreach_get("co", co)
            curves.append((fc.data_path, fc.array_index, fc.group.name if fc.group else "",
                           len(fc.keyframe_points), hashlib.sha1(co.tobytes()).hexdigest()))
        actions[a.name] = (a.use_fake_user, _idprops(a), tuple(sorted(curves)))
    armatures = {}
    for obj in bpy.data.objects:
        if obj.type != 'ARMATURE':
            continue
        ad = obj.animation_data
        armatures[obj.name] = (
            ad.action.name if ad and ad.action else None,
            tuple((pb.name, pb.rotation_mode, _idprops(pb)) for pb in obj.pose.bones),
            tuple((m.joint, m.bone) for m in obj.hitmm_mapping), obj.hitmm_preset)
    return {
        "actions": actions,
        "takes": [_rna_values(t) for t in s.takes],
        "active_take": s.active_take,
        "persons": tuple(o.name if o else None for o in (s.person1, s.person2)),
        "armatures": armatures,
        "objects": sorted(o.name for o in bpy.data.objects),
        "texts": {t.name: hashlib.sha1(t.as_string().encode()).hexdigest() for t in bpy.data.texts},
        "frames": (scene.frame_start, scene.frame_end, scene.frame_current, scene.render.fps),
    }


def state_difference(a, b):
    """'' when equal, else which parts of two scene_state() values differ."""
    out = []
    for key in a:
        if a[key] != b[key]:
            if isinstance(a[key], dict):
                changed = sorted(k for k in a[key].keys() | b[key].keys() if a[key].get(k) != b[key].get(k))
                out.append(f"{key}: {changed[:6]}")
            else:
                out.append(f"{key}: {str(a[key])[:200]} != {str(b[key])[:200]}")
    return "; ".join(out)


def assert_same_state(actual, expected, what):
    diff = state_difference(actual, expected)
    assert not diff, f"{what}: {diff}"


def start_undo_history():
    """Pushes two undo steps, the second after a change of the current frame (which
    scene_state includes): one undo past the operation under test must land on the second.
    (In background mode the first undo_push creates the undo stack.) Returns scene_state()."""
    scene = bpy.context.scene
    bpy.ops.ed.undo_push(message="hitmm test: before the baseline")
    scene.frame_current = scene.frame_current + 1 if scene.frame_current < scene.frame_end else scene.frame_start
    bpy.ops.ed.undo_push(message="hitmm test: baseline")
    return scene_state()


def take_interaction(take):
    """The interaction a take keeps (its stored JSON text), as the add-on loads it."""
    return sys.modules[ADDON + ".scene_takes"].load_interaction(take.interaction)
