"""Operators: generate, edit, cancel, load an interaction file, create characters, auto-map,
re-apply, accept and revert a take. Model calls run on a worker thread driven by a modal timer
(synchronously in background mode); every operator is one undo step and leaves the scene as it
was when it fails."""
import bpy
from bpy.props import EnumProperty, StringProperty
from bpy_extras.io_utils import ImportHelper

from . import characters, jobs, native, rig_data, scene_takes
from .registration import register_classes, unregister_classes
from .reporting import report_failure, run_reported
from .rigmath import bone_names, takes

PRESET_ITEMS = [("AUTO", "Automatic", "From the rig's structure and rest pose (names only break ties)")] + [
    (key, label, f"{label} bone names") for key, label in bone_names.PRESET_LABELS.items()]


def _model_dir(context):
    addon = context.preferences.addons.get(__package__)
    path = getattr(addon.preferences, "model_dir", "") if addon else ""
    return bpy.path.abspath(path) if path else None


def _is_cancel(job):
    cancelled = getattr(native.hitmm, "Cancelled", None)
    return job.cancelled or (cancelled is not None and isinstance(job.error, cancelled))


class _ModelJob:
    """Shared run machinery: prepare() validates and returns the work (run on the thread),
    finish() applies the result on the main thread and returns a message."""
    bl_options = {'REGISTER', 'UNDO'}
    verb = "Working"

    @classmethod
    def poll(cls, context):
        if native.load() is None:
            cls.poll_message_set(native.problem or "hitmm is not available")
            return False
        if jobs.running is not None:
            cls.poll_message_set("HiTMM is already running")
            return False
        return True

    def execute(self, context):
        return run_reported(self, lambda: self._start(context))

    def _start(self, context):
        job = jobs.Job(self.prepare(context), self.verb)
        if bpy.app.background or not context.window_manager.windows:
            return self._conclude(context, job.run())
        jobs.running = self._job = job.start()
        wm = context.window_manager
        wm.progress_begin(0, 100)
        self._timer = wm.event_timer_add(0.1, window=context.window)
        wm.modal_handler_add(self)
        return {'RUNNING_MODAL'}

    def modal(self, context, event):
        job = self._job
        if event.type == 'ESC' and event.value == 'PRESS':
            job.cancel()
            return {'RUNNING_MODAL'}
        if event.type != 'TIMER':
            return {'PASS_THROUGH'}
        context.window_manager.progress_update(int(100 * job.fraction))
        for area in context.screen.areas if context.screen else ():
            if area.type == 'VIEW_3D':
                area.tag_redraw()
        if not job.done:
            return {'PASS_THROUGH'}
        return self._conclude(context, job)

    def _stop(self, context):
        if getattr(self, "_timer", None) is not None:
            context.window_manager.event_timer_remove(self._timer)
            context.window_manager.progress_end()
            self._timer = None
        jobs.running = None

    def cancel(self, context):
        """Blender ends the run (the window closes, another file is opened): stop the worker."""
        self._job.cancel()
        self._stop(context)

    def _conclude(self, context, job):
        self._stop(context)
        s = context.scene.hitmm
        if job.error is not None or job.cancelled:
            if _is_cancel(job):
                s.last_status = "Cancelled"
                self.report({'WARNING'}, "HiTMM: cancelled; nothing was changed")
                return {'CANCELLED'}
            return report_failure(self, job.error, s)
        return run_reported(self, lambda: self._finished(context, job.result), s)

    def _finished(self, context, result):
        message = self.finish(context, result)
        context.scene.hitmm.last_status = message
        self.report({'INFO'}, message)
        return {'FINISHED'}


class HITMM_OT_generate(_ModelJob, bpy.types.Operator):
    """Generate a two-person interaction from the prompt and put it on both characters"""
    bl_idname = "hitmm.generate"
    bl_label = "Generate"
    verb = "Generating"

    def prepare(self, context):
        s = context.scene.hitmm
        prompt = s.prompt.strip()
        if not prompt:
            raise ValueError("Type a prompt first")
        scene_takes.check_characters(context.scene)
        model_dir = _model_dir(context)
        args = dict(seconds=None if s.automatic_length else s.seconds, seed=s.seed, variations=s.variations,
                    iterations=s.iterations, cfg_tmt=s.cfg_tmt, cfg_trt=s.cfg_trt,
                    temperature=s.temperature, top_k=s.top_k, choice_noise=s.choice_noise,
                    refine=s.refine, wordnet=s.wordnet)
        return lambda progress: native.get_model(model_dir).generate(prompt, progress=progress, **args)

    def finish(self, context, result):
        results = result if isinstance(result, (list, tuple)) else [result]
        scene = context.scene
        first = len(scene.hitmm.takes)
        scene_takes.add_generated_all(scene, results)
        scene.hitmm.active_take = first
        return (f"Generated {len(results)} take{'s' if len(results) > 1 else ''} of '{takes.short(results[0].text)}'"
                + _read_as(results[0]))


def marker_segments(scene):
    """The timeline markers named with prompts, in frame order, as segments: each lasts until the
    next marker; the last one until the scene's end frame (estimated when the end is not after
    it). Lengths are in frames: the take plays at the model's rate (the scene is set to it), so a
    prompt starts on its marker's frame whatever the scene's rate was. -> (first frame,
    [{"text", "frames" (None: estimated)}])."""
    markers = sorted((m for m in scene.timeline_markers if m.name.strip()), key=lambda m: m.frame)
    if len(markers) < 2:
        raise ValueError("Put two or more timeline markers named with prompts (M adds one, F2 names it)")
    segments = []
    for i, m in enumerate(markers):
        end = markers[i + 1].frame if i + 1 < len(markers) else scene.frame_end + 1
        if end <= m.frame and i + 1 < len(markers):
            raise ValueError(f"Markers '{m.name}' and '{markers[i + 1].name}' are on the same frame")
        segments.append({"text": m.name.strip(), "frames": end - m.frame if end > m.frame else None})
    return markers[0].frame, segments


def _timed(segments, fps):
    """Segments with frames -> the model's {"text", "seconds"} at its frame rate."""
    return [{"text": g["text"], "seconds": None if g["frames"] is None else g["frames"] / fps} for g in segments]


def _read_as(interaction):
    """'; read as ...' when the model mapped or lacked words of the prompt, else ''."""
    reading = getattr(interaction, "reading", "")
    return f"; read as {reading}" if reading else ""


class HITMM_OT_generate_sequence(_ModelJob, bpy.types.Operator):
    """Generate one take from the prompts of the timeline markers, one after the other"""
    bl_idname = "hitmm.generate_sequence"
    bl_label = "Generate from Markers"
    verb = "Generating"

    def prepare(self, context):
        s = context.scene.hitmm
        self._first, segments = marker_segments(context.scene)
        scene_takes.check_characters(context.scene)
        model_dir = _model_dir(context)
        args = dict(seed=s.seed, iterations=s.iterations, cfg_tmt=s.cfg_tmt, cfg_trt=s.cfg_trt,
                    temperature=s.temperature, top_k=s.top_k, choice_noise=s.choice_noise,
                    refine=s.refine, wordnet=s.wordnet)

        def work(progress):
            model = native.get_model(model_dir)
            return model.generate_sequence(_timed(segments, model.fps), progress=progress, **args)
        return work

    def finish(self, context, result):
        scene = context.scene
        first = len(scene.hitmm.takes)
        scene_takes.add_generated(scene, result, first_frame=self._first)
        scene.hitmm.active_take = first
        return f"Generated a take of {len(result.segments)} prompts, {result.n_frames} frames" + _read_as(result)


def edit_range(scene, take):
    """The interaction frames [start, end) picked by the preview range or by two markers."""
    s = scene.hitmm
    if s.edit_range == 'PREVIEW':
        if not scene.use_preview_range:
            raise ValueError("Set a preview range first (Timeline: View > Set Preview Range)")
        a, b = scene.frame_preview_start, scene.frame_preview_end
    else:
        markers = [m for m in scene.timeline_markers if m.select]
        if len(markers) != 2:
            markers = list(scene.timeline_markers)
        if len(markers) != 2:
            raise ValueError("Select two markers (or have exactly two) to mark the range to edit")
        a, b = (m.frame for m in markers)
    return takes.interaction_range(a, b, take.first_frame, take.n_frames)


EDIT_PERSONS = {"both": (0, 1), "first": (0,), "second": (1,)}


class HITMM_OT_edit(_ModelJob, bpy.types.Operator):
    """Regenerate a frame range of the active take with a new prompt, as a new take"""
    bl_idname = "hitmm.edit"
    bl_label = "Edit Range"
    verb = "Editing"

    def prepare(self, context):
        scene = context.scene
        s = scene.hitmm
        take = scene_takes.active_take(scene)
        if take is None:
            raise ValueError("There is no take to edit: generate or load an interaction first")
        prompt = s.edit_prompt.strip()
        if not prompt:
            raise ValueError("Type the new prompt for the range first")
        start, end = edit_range(scene, take)
        scene_takes.check_characters(scene)
        inter = scene_takes.load_interaction(take.interaction)
        self._base, self._range, self._persons = take.name, (start, end), EDIT_PERSONS[s.edit_persons]
        model_dir = _model_dir(context)
        args = dict(persons=s.edit_persons, seed=s.seed, iterations=s.iterations, cfg_tmt=s.cfg_tmt,
                    cfg_trt=s.cfg_trt, temperature=s.temperature, top_k=s.top_k, choice_noise=s.choice_noise,
                    refine=s.refine, wordnet=s.wordnet)
        def run(progress):
            notes = []  # the model's notes: why it edited where the persons stand, ...
            return native.get_model(model_dir).edit(inter, prompt, start, end, progress=progress, notes=notes,
                                                    **args), notes
        return run

    def finish(self, context, result):
        result, notes = result
        _, base = scene_takes.find_take(context.scene, self._base)
        if base is None:
            raise ValueError(f"the take '{self._base}' is gone")
        take = scene_takes.add_edit(context.scene, base, result, self._persons, *self._range)
        return (f"New take '{take.name}': Accept to keep it, Revert to go back to '{base.name}'" + _read_as(result)
                + "".join(f"; note: {n}" for n in notes))


class HITMM_OT_cancel(bpy.types.Operator):
    """Stop the running generation (nothing is changed)"""
    bl_idname = "hitmm.cancel"
    bl_label = "Cancel"

    def execute(self, context):
        if jobs.running is not None:
            jobs.running.cancel()
        return {'FINISHED'}


class HITMM_OT_load_interaction(bpy.types.Operator, ImportHelper):
    """Load a hitmm interaction (.json) and put it on both characters as a new take"""
    bl_idname = "hitmm.load_interaction"
    bl_label = "Load Interaction"
    bl_options = {'REGISTER', 'UNDO'}
    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={'HIDDEN'})

    @classmethod
    def poll(cls, context):
        return native.load() is not None

    def execute(self, context):
        return run_reported(self, lambda: self._load(context))

    def _load(self, context):
        inter = native.load().load_json(self.filepath)
        take = scene_takes.add_generated(context.scene, inter)
        self.report({'INFO'}, f"Loaded '{take.name}' ({inter.n_frames} frames)")
        return {'FINISHED'}


class HITMM_OT_create_characters(bpy.types.Operator):
    """Add two characters and use them as Person 1 and Person 2"""
    bl_idname = "hitmm.create_characters"
    bl_label = "Create Characters"
    bl_options = {'REGISTER', 'UNDO'}
    kind: EnumProperty(name="Kind", items=[('SCENE', "As in the panel", ""), ('SMPL', "SMPL armatures", ""),
                                           ('RIGIFY', "Rigify metarigs", "")])

    def execute(self, context):
        return run_reported(self, lambda: self._create(context))

    def _create(self, context):
        s = context.scene.hitmm
        kind = s.character_kind if self.kind == 'SCENE' else self.kind
        if context.object is not None and context.object.mode != 'OBJECT':
            bpy.ops.object.mode_set(mode='OBJECT')
        s.person1, s.person2 = characters.create_pair(context, kind)
        return {'FINISHED'}


class HITMM_OT_auto_map(bpy.types.Operator):
    """Fill the bone mapping of the chosen character from its structure, or from a name preset"""
    bl_idname = "hitmm.auto_map"
    bl_label = "Auto-Map Bones"
    bl_options = {'REGISTER', 'UNDO'}
    preset: EnumProperty(name="Preset", items=PRESET_ITEMS)

    def execute(self, context):
        return run_reported(self, lambda: self._map(context))

    def _map(self, context):
        s = context.scene.hitmm
        obj = scene_takes.characters(context.scene)[int(s.mapping_person)]
        if obj is None or obj.type != 'ARMATURE':
            raise ValueError("choose the character's armature first")
        preset = rig_data.fill_mapping(obj, self.preset)
        found = len(rig_data.mapping_of(obj))
        unsure = rig_data.unsure_joints(obj)
        check = f"; check {', '.join(unsure)}" if unsure else ""
        source = "from its structure" if self.preset == "AUTO" else "by name"
        self.report({'INFO'}, f"{obj.name}: {found} of 22 joints mapped {source} "
                              f"({preset or 'no preset matched'}){check}")
        return {'FINISHED'}


class HITMM_OT_reapply_take(bpy.types.Operator):
    """Retarget the active take again (after changing a character or its bone mapping)"""
    bl_idname = "hitmm.reapply_take"
    bl_label = "Re-apply Take"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        return run_reported(self, lambda: self._reapply(context))

    def _reapply(self, context):
        take = scene_takes.active_take(context.scene)
        if take is None:
            raise ValueError("there is no take")
        scene_takes.reapply(context.scene, take)
        return {'FINISHED'}


class HITMM_OT_accept_take(bpy.types.Operator):
    """Keep the edited take"""
    bl_idname = "hitmm.accept_take"
    bl_label = "Accept"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        take = scene_takes.active_take(context.scene)
        return take is not None and take.pending

    def execute(self, context):
        scene_takes.accept(context.scene, scene_takes.active_take(context.scene))
        return {'FINISHED'}


class HITMM_OT_revert_take(bpy.types.Operator):
    """Drop the edited take and go back to the take it was made from"""
    bl_idname = "hitmm.revert_take"
    bl_label = "Revert"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        take = scene_takes.active_take(context.scene)
        return take is not None and take.pending

    def execute(self, context):
        scene_takes.revert(context.scene, scene_takes.active_take(context.scene))
        return {'FINISHED'}


classes = (HITMM_OT_generate, HITMM_OT_generate_sequence, HITMM_OT_edit, HITMM_OT_cancel, HITMM_OT_load_interaction,
           HITMM_OT_create_characters, HITMM_OT_auto_map, HITMM_OT_reapply_take,
           HITMM_OT_accept_take, HITMM_OT_revert_take)


def register():
    register_classes(classes)


def unregister():
    unregister_classes(classes)
