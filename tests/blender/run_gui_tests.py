"""GUI tests of the add-on: Blender with a real window (under Xvfb), so Generate runs as a click
in the sidebar runs it: the operator returns RUNNING_MODAL, the model runs on jobs.py's worker
thread and the operator's modal timer reports its progress and applies the result. Run by ctest
(blender_gui_tests) as
  xvfb-run -a -s "-screen 0 1024x768x24" blender --factory-startup --window-geometry 0 0 800 600 \
      --enable-event-simulate --python-exit-code 1 --python tests/blender/run_gui_tests.py [-- -k WORD]
The model is addon_support.StandInModel with steps: it waits for the test to release each step,
so how far a run gets never depends on timing. Each gui_* function is a generator, run one after
another from a bpy.app.timers callback inside the event loop; a scenario yields to let the loop
turn (the add-on's modal operator gets its TIMER events meanwhile) and waits for conditions (the
model's step, the operator's state), never for fixed delays. A failure, or the watchdog
(HITMM_GUI_TIMEOUT seconds, default 120), ends Blender with exit code 1 (an exception inside a
timer alone would not change the exit code)."""
import atexit
import os
import shutil
import sys
import tempfile
import threading
import time
import traceback

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import addon_support as sup  # noqa: E402

POLL = 0.02          # seconds between checks of a condition while the event loop turns
WAIT = 30.0          # longest wait for one condition
STEPS = 4            # stand-in model steps of a run
MAIN_THREAD = threading.get_ident()


def jobs_module():
    return sys.modules[sup.ADDON + ".jobs"]


def hitmm_state():
    return bpy.context.scene.hitmm


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        raise AssertionError(what)


def wait_until(pred, what, timeout=WAIT):
    t0 = time.monotonic()
    while not pred():
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}")
        yield POLL


def ui_context():
    """The context of a click in the 3D View's sidebar (where the HiTMM panel is)."""
    win = bpy.context.window_manager.windows[0]
    area = next(a for a in win.screen.areas if a.type == 'VIEW_3D')
    region = next(r for r in area.regions if r.type == 'UI')
    return bpy.context.temp_override(window=win, screen=win.screen, area=area, region=region)


def click(op, **kwargs):
    """Calls op as a button does: INVOKE_DEFAULT, one undo step of its own if it has UNDO."""
    with ui_context():
        return op('INVOKE_DEFAULT', True, **kwargs)


def info_area():
    win = bpy.context.window_manager.windows[0]
    area = next((a for a in win.screen.areas if a.type == 'INFO'), None)
    if area is None:  # the Timeline at the bottom of the default layout becomes an Info editor
        area = next(a for a in win.screen.areas if a.type == 'DOPESHEET_EDITOR')
        area.type = 'INFO'
    return win, area


def reports():
    """The text of all reports shown in the Info editor (what the user sees as reports)."""
    win, area = info_area()
    region = next(r for r in area.regions if r.type == 'WINDOW')
    with bpy.context.temp_override(window=win, screen=win.screen, area=area, region=region):
        bpy.ops.info.select_all(action='SELECT')
        bpy.ops.info.report_copy()
    return bpy.context.window_manager.clipboard


def ready_scene(**model_kwargs):
    """The add-on's characters, a prompt and a stepped stand-in model; returns the model."""
    scene = sup.clean_scene()
    assert bpy.ops.hitmm.create_characters(kind='SMPL') == {'FINISHED'}
    model = sup.StandInModel(generate=sup.cmu_interaction("two soldiers march"), steps=STEPS, **model_kwargs)
    sup.use_model(model)
    scene.hitmm.prompt = "two soldiers march"
    return model


def start_run(model):
    """Clicks Generate; returns once the model waits on the worker thread for its first step."""
    check(click(bpy.ops.hitmm.generate) == {'RUNNING_MODAL'}, "Generate returns at once (RUNNING_MODAL)")
    yield from wait_until(lambda: model.threads, "the model to start")
    check(model.threads[0] != MAIN_THREAD, "the model runs on a worker thread, not Blender's main thread")
    check(hitmm_state().running and not bpy.ops.hitmm.generate.poll(),
          "while it runs the add-on says so and Generate cannot start a second run")
    return jobs_module().running


def step_to(model, i):
    """Lets the model take step i and waits until the modal operator shows its progress."""
    model.gate.release()
    yield from wait_until(lambda: model.step == i, f"the model to reach step {i}")
    pct = 100 * i / STEPS
    s = hitmm_state()
    yield from wait_until(lambda: f"stand-in step {i} {pct:.0f}%" in s.status and abs(s.progress - pct) < 1e-3,
                          f"the status and progress bar to show {pct:.0f}% (status: '{s.status}')")


def without_frames(state):
    return {k: v for k, v in state.items() if k != "frames"}


def check_no_undo_step(before, what):
    """One undo goes past the operation: to the step before addon_support's baseline, which
    differs from it only in the current frame."""
    check(bpy.ops.ed.undo() == {'FINISHED'}, "undo runs")
    now = sup.scene_state()
    check(without_frames(now) == without_frames(before) and now["frames"] != before["frames"],
          f"{what} pushed no undo step")


def gui_generate_runs_off_the_main_thread_reports_progress_and_is_one_undo_step():
    model = ready_scene()
    before = sup.start_undo_history()
    t0 = time.monotonic()
    yield from start_run(model)
    for i in range(1, STEPS):
        yield from step_to(model, i)
        sup.assert_same_state(sup.scene_state(), before, f"the scene at step {i} of the run")
    check(True, f"progress {', '.join(f'{100 * i / STEPS:.0f}%' for i in range(1, STEPS))} shown; "
                "the scene unchanged while the model runs")
    model.gate.release()
    yield from wait_until(lambda: not hitmm_state().running, "the run to finish")
    print(f"     (run of {STEPS} steps finished in {time.monotonic() - t0:.2f} s)")
    s = hitmm_state()
    check(s.status == "Generated 1 take of 'two soldiers march'", f"status: {s.status}")
    check("Generated 1 take of 'two soldiers march'" in reports(), "the result is reported")
    take = s.takes[0]
    check(len(s.takes) == 1 and s.person1.animation_data.action.name == take.action1
          and s.person2.animation_data.action.name == take.action2, "both armatures play the take's actions")
    after = sup.scene_state()
    check(bpy.ops.ed.undo() == {'FINISHED'}, "undo runs")
    sup.assert_same_state(sup.scene_state(), before, "one undo after the run")
    check(True, "one undo restores the scene exactly as before the run")
    check(bpy.ops.ed.redo() == {'FINISHED'}, "redo runs")
    sup.assert_same_state(sup.scene_state(), after, "redo of the run")
    check(True, "redo puts the take back")


def gui_the_real_model_generates_in_the_window():
    """The bundled model (in Blender's Python, or the hitmm executable out of process when the
    tests run with HITMM_ADDON_BACKEND=executable) through the modal operator."""
    scene = sup.clean_scene()
    assert bpy.ops.hitmm.create_characters(kind='SMPL') == {'FINISHED'}
    sup.use_model(None)
    s = scene.hitmm
    s.prompt, s.automatic_length, s.seconds, s.iterations, s.seed = "two people shake hands", False, 2.0, 4, 1
    native = sys.modules[sup.ADDON + ".native"]
    check(native.load() is not None, f"hitmm is available ({native.problem})")
    check(click(bpy.ops.hitmm.generate) == {'RUNNING_MODAL'}, "Generate returns at once (RUNNING_MODAL)")
    yield from wait_until(lambda: not hitmm_state().running, "the real model's run to finish", timeout=90)
    check(s.status.startswith("Generated 1 take of 'two people shake hands'"), f"status: {s.status}")
    check(len(s.takes) == 1 and s.takes[0].n_frames == 60, "one take of 2 s at 30 fps")
    check(s.person1.animation_data.action.name == s.takes[0].action1, "person 1 plays the take")
    print(f"     (ran {'out of process: ' if native.out_of_process() else 'in Blender: '}{native.source})")


def gui_cancel_button_stops_a_run_part_way_and_changes_nothing():
    model = ready_scene()
    before = sup.start_undo_history()
    job = yield from start_run(model)
    yield from step_to(model, 1)
    yield from step_to(model, 2)
    check(click(bpy.ops.hitmm.cancel) == {'FINISHED'} and job.cancelled, "Cancel asks the job to stop")
    yield from wait_until(lambda: "(cancelling)" in hitmm_state().status, "the status to say it is cancelling")
    model.gate.release()  # the model's next progress report learns it is cancelled
    yield from wait_until(lambda: not hitmm_state().running, "the cancelled run to end")
    check(model.step == 3 and hitmm_state().status == "Cancelled", f"stopped at step {model.step} of {STEPS}")
    check("HiTMM: cancelled; nothing was changed" in reports(), "the cancellation is reported")
    sup.assert_same_state(sup.scene_state(), before, "the scene after a cancelled run")
    check(True, "a cancelled run leaves the scene as it was")
    check_no_undo_step(before, "the cancelled run")


def gui_escape_stops_a_run():
    if not bpy.app.use_event_simulate:
        print("skip (needs --enable-event-simulate)")
        return
    model = ready_scene()
    before = sup.start_undo_history()
    job = yield from start_run(model)
    yield from step_to(model, 1)
    win = bpy.context.window_manager.windows[0]
    win.event_simulate(type='ESC', value='PRESS')
    win.event_simulate(type='ESC', value='RELEASE')
    yield from wait_until(lambda: job.cancelled, "Esc to reach the operator")
    model.gate.release()
    yield from wait_until(lambda: not hitmm_state().running, "the cancelled run to end")
    check(model.step == 2 and hitmm_state().status == "Cancelled", "Esc cancels the run")
    sup.assert_same_state(sup.scene_state(), before, "the scene after Esc")
    check_no_undo_step(before, "the run cancelled with Esc")


def gui_model_error_is_reported_and_changes_nothing():
    model = ready_scene(error=ValueError("stand-in model failure"))
    before = sup.start_undo_history()
    yield from start_run(model)
    yield from step_to(model, 1)
    for _ in range(STEPS - 1):
        model.gate.release()
    yield from wait_until(lambda: not hitmm_state().running, "the failed run to end")
    s = hitmm_state()
    check(s.status == "Failed: stand-in model failure", f"status: {s.status}")
    check("HiTMM: stand-in model failure" in reports(), "the error is reported")
    sup.assert_same_state(sup.scene_state(), before, "the scene after the model failed")
    check(True, "a failed run leaves the scene as it was")
    check_no_undo_step(before, "the failed run")
    check(bpy.ops.hitmm.generate.poll(), "Generate can run again")


def gui_an_undo_step_pushed_during_a_run_does_not_bring_the_run_back():
    """The user does something undoable while the model runs; after the run, undoing back to
    that step must not leave the add-on believing a run is going on (a flag stored in the scene
    would come back with the step and block Generate for good), nor showing the run's progress."""
    model = ready_scene()
    before = sup.start_undo_history()
    yield from start_run(model)
    yield from step_to(model, 1)
    bpy.context.scene.frame_current += 1
    bpy.ops.ed.undo_push(message="hitmm test: the user changes the frame during the run")
    for _ in range(STEPS - 1):
        model.gate.release()
    yield from wait_until(lambda: not hitmm_state().running, "the run to finish")
    check(len(hitmm_state().takes) == 1, "the run made its take")
    check(bpy.ops.ed.undo() == {'FINISHED'}, "undo runs")
    check(not len(hitmm_state().takes) and without_frames(sup.scene_state()) == without_frames(before),
          "one undo removes the run's take")
    check(not hitmm_state().running and bpy.ops.hitmm.generate.poll(),
          "after undoing to a step made during the run, nothing is running and Generate can run")
    check("Generating" not in hitmm_state().status, f"nor does the panel show the run's progress: '{hitmm_state().status}'")


def gui_panel_shows_the_progress_bar_and_cancel_while_running():
    ui = sys.modules[sup.ADDON + ".ui"]
    panel = ui.HITMM_PT_main
    drawn = []

    def draw(self, context):
        s = context.scene.hitmm
        try:
            panel_draw(self, context)
            drawn.append((s.running, round(s.progress, 3), None))
        except Exception as e:  # noqa: BLE001 - recorded, checked below
            drawn.append((s.running, round(s.progress, 3), e))
            raise

    panel_draw = panel.draw
    panel.draw = draw  # Blender looks the method up at each draw
    try:
        model = ready_scene()
        yield from start_run(model)
        yield from step_to(model, 1)
        yield from step_to(model, 2)
        with ui_context():
            bpy.ops.wm.call_panel(name="HITMM_PT_main", keep_open=True)
        yield from wait_until(lambda: drawn, "the panel to be drawn")
        check(drawn[-1] == (True, 50.0, None), f"the panel drew the running state at 50% ({drawn[-1]})")
        prop = hitmm_state().bl_rna.properties["progress"]
        check(prop.subtype == 'PERCENTAGE' and prop.is_readonly, "the bar shows a read-only percentage")
        for _ in range(STEPS - 2):
            model.gate.release()
        yield from wait_until(lambda: not hitmm_state().running, "the run to finish")
    finally:
        panel.draw = panel_draw


def gui_opening_another_file_during_a_run_stops_it():
    """Blender drops the operator (its cancel() runs): the worker is told to stop and the
    add-on can generate again in the new file."""
    model = ready_scene()
    job = yield from start_run(model)
    yield from step_to(model, 1)
    bpy.ops.wm.read_homefile()
    check(job.cancelled and jobs_module().running is None, "the run is cancelled with the file it ran in")
    model.gate.release()
    yield from wait_until(lambda: job.done, "the worker to end")
    sup.clean_scene()
    check(bpy.ops.hitmm.create_characters(kind='SMPL') == {'FINISHED'} and bpy.ops.hitmm.generate.poll(),
          "Generate can run in the new file")


def collect():
    tests = [(n, f) for n, f in globals().items() if n.startswith("gui_") and callable(f)]
    return sup.selected(tests)


def run_all():
    tests = collect()
    for name, fn in tests:
        print(f"--- {name}", flush=True)
        t0 = time.monotonic()
        result = fn()
        if result is not None:
            yield from result
        print(f"PASSED {name} ({time.monotonic() - t0:.2f} s)", flush=True)
    print(f"{len(tests)} passed", flush=True)


def watchdog(seconds, tmp):
    """Ends Blender with exit code 1 after `seconds`, even if its main thread is stuck."""
    def expire():
        print(f"FAILED: the GUI tests did not finish within {seconds:.0f} s (watchdog)", flush=True)
        shutil.rmtree(tmp, True)
        os._exit(1)
    timer = threading.Timer(seconds, expire)
    timer.daemon = True
    timer.start()


def main():
    if bpy.app.background:
        raise SystemExit("run_gui_tests.py needs a window: run it without -b, under xvfb-run")
    prefs = bpy.context.preferences
    prefs.view.show_splash = False
    tmp = tempfile.mkdtemp(prefix="hitmm_gui_tests_")  # Blender writes quit.blend here on quitting
    prefs.filepaths.temporary_directory = tmp
    atexit.register(shutil.rmtree, tmp, True)
    watchdog(float(os.environ.get("HITMM_GUI_TIMEOUT", "120")), tmp)
    sup.enable_addon()
    steps = run_all()

    def tick():
        try:
            return next(steps)
        except StopIteration:
            bpy.ops.wm.quit_blender()
        except BaseException:
            traceback.print_exc()
            print("FAILED", flush=True)
            sys.stdout.flush()
            sys.exit(1)
        return None

    bpy.app.timers.register(tick, first_interval=0.1, persistent=True)


main()
