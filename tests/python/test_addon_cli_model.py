"""The add-on's out-of-process path outside Blender: its pure-Python interaction reader and writer
against the native module's, and the hitmm executable driven as the add-on drives it (progress
lines, cancellation that ends the process, errors as ValueError naming the value)."""
import importlib
import json
import os
import sys
import types

import numpy as np
import pytest

import hitmm

ADDON = os.path.join(os.path.dirname(__file__), "..", "..", "blender_addon", "hitmm_addon")
CLI = os.environ.get("HITMM_CLI", os.path.join(os.path.dirname(__file__), "..", "..", "build", "hitmm"))
DATA = os.environ.get("HITMM_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))


def _addon_module(name):
    """hitmm_addon.<name> without running the add-on's __init__ (which needs bpy)."""
    if "hitmm_addon" not in sys.modules:
        package = types.ModuleType("hitmm_addon")
        package.__path__ = [os.path.abspath(ADDON)]
        sys.modules["hitmm_addon"] = package
    return importlib.import_module(f"hitmm_addon.{name}")


interaction_file = _addon_module("interaction_file")
cli_model = _addon_module("cli_model")


@pytest.fixture(scope="module")
def capture():
    inter = hitmm.convert_pair(os.path.join(DATA, "cmu", "20_07.bvh"), os.path.join(DATA, "cmu", "21_07.bvh"),
                               text="two soldiers march")
    return inter


def test_pure_reader_reads_what_the_native_reader_reads(capture):
    text = hitmm.interaction_to_json(capture)
    pure, native = interaction_file.from_json(text, "capture"), hitmm.interaction_from_json(text)
    for name in ("joints", "rotations", "contacts"):
        assert np.array_equal(getattr(pure, name), getattr(native, name)), name
    assert (pure.n_frames, pure.fps, pure.text, pure.seed) == (native.n_frames, native.fps, native.text, native.seed)
    for p in (0, 1):
        assert np.abs(pure.offsets(p) - native.offsets(p)).max() < 1e-5, p


def test_pure_writer_is_read_back_by_the_native_module_unchanged(capture):
    again = hitmm.interaction_from_json(interaction_file.to_json(capture), source_name="pure")
    for name in ("joints", "rotations", "contacts"):
        assert np.array_equal(getattr(again, name), getattr(capture, name)), name
    assert (again.text, again.seed, again.fps) == (capture.text, capture.seed, capture.fps)


def test_pure_reader_keeps_segments_and_reading():
    model = hitmm.load()
    take = model.generate_sequence([{"text": "two people wave", "seconds": 1.0}, "they hug"], seed=2, iterations=2)
    pure = interaction_file.from_json(hitmm.interaction_to_json(take), "take")
    assert pure.segments == take.segments and len(pure.segments) == 2
    assert pure.reading == take.reading


@pytest.mark.parametrize("change, needle", [
    (lambda j: j.update(version="1"), '"version" = "1"'),
    (lambda j: j.update(n_frames=5), '"n_frames" = 5 disagrees'),
    (lambda j: j.update(fps="thirty"), '"fps" = "thirty"'),
    (lambda j: j.update(seed=-3), '"seed" = -3'),
    (lambda j: j["persons"][1]["joints"].pop(), "persons[1].joints has shape"),
    (lambda j: j["persons"][0]["rotations"][3].__setitem__(0, [0, 0, 0, 0]), "zero quaternion"),
    (lambda j: j["persons"][0].pop("rotations"), 'no "rotations"'),
    (lambda j: j.update(segments=[{"text": "a", "first": 0, "end": 10 ** 6}]), "segments[0]"),
])
def test_pure_reader_refuses_bad_files_naming_the_field(capture, change, needle):
    j = json.loads(hitmm.interaction_to_json(capture))
    change(j)
    with pytest.raises(ValueError, match="bad.json") as e:
        interaction_file.from_json(json.dumps(j), "bad.json")
    assert needle in str(e.value)


def test_executable_model_generates_what_the_module_generates():
    backend = cli_model.Backend(CLI)
    assert backend.__version__ == hitmm.__version__
    model = backend.load()
    stages = []
    out = model.generate("two people shake hands", seconds=2.0, seed=4, iterations=3,
                         progress=lambda f, s: stages.append((f, s)))
    same = hitmm.load().generate("two people shake hands", seconds=2.0, seed=4, iterations=3)
    assert out.n_frames == 60 and model.fps == 30.0 and model.min_frames <= 60 <= model.max_frames
    assert np.abs(out.joints - same.joints).max() < 1e-3  # the executable's thread count may differ
    fractions = [f for f, _ in stages]
    assert fractions == sorted(fractions) and fractions[-1] == 1.0 and len(stages) > 5


def test_executable_model_edits_and_makes_sequences():
    model = cli_model.Backend(CLI).load()
    base = model.generate("two people walk toward each other", seconds=3.0, seed=1, iterations=2)
    edited = model.edit(base, "the second person waves", 30, 60, persons="second", seed=0, iterations=2)
    assert edited.n_frames == base.n_frames
    assert np.array_equal(edited.joints[:, :30], base.joints[:, :30])
    take = model.generate_sequence([{"text": "two people wave", "seconds": 1.0}, {"text": "they hug", "seconds": 2.0}],
                                   seed=3, iterations=2)
    assert [s["text"] for s in take.segments] == ["two people wave", "they hug"]


def test_executable_model_warns_or_notes_what_the_executable_warns():
    model = cli_model.Backend(CLI).load()
    wave = model.generate("one person waves, the other waves back", seed=0)  # the persons 3 m apart
    with pytest.warns(UserWarning, match="walking up is made only"):
        edited = model.edit(wave, "the second person pushes the first", 30, 70, persons="second")
    assert np.array_equal(edited.joints[0], wave.joints[0])
    notes = []  # or collected, as the add-on's worker thread does
    again = model.edit(wave, "the second person pushes the first", 30, 70, persons="second", notes=notes)
    assert len(notes) == 1 and '"the second person pushes the first"' in notes[0], notes
    assert np.array_equal(again.joints, edited.joints)


def test_executable_model_cancels_by_ending_the_process(tmp_path):
    model = cli_model.Backend(CLI).load()
    calls = []

    def stop(fraction, stage):
        calls.append(fraction)
        return False
    with pytest.raises(cli_model.Cancelled):
        model.generate("two people hug", seconds=4.0, progress=stop)
    assert len(calls) == 1


def test_executable_model_reports_bad_values_as_value_errors():
    model = cli_model.Backend(CLI).load()
    with pytest.raises(ValueError, match="outside the allowed range"):
        model.generate("two people wave", seconds=99.0)
    with pytest.raises(ValueError, match="not a hitmm model folder"):
        cli_model.Backend(CLI).load("/nonexistent/model").generate("two people wave", seconds=2.0)


def test_a_file_that_is_not_hitmm_is_refused_as_the_executable(tmp_path):
    fake = tmp_path / "hitmm"
    fake.write_text("#!/bin/sh\necho something else\n")
    fake.chmod(0o755)
    with pytest.raises(cli_model.ExecutableError, match="not the hitmm executable"):
        cli_model.Backend(str(fake))


def test_a_failed_load_is_tried_again_only_after_a_while_or_when_the_settings_change(tmp_path, monkeypatch):
    """The panel asks for the model on every redraw: a wrong executable must not start a process
    each time."""
    native = _addon_module("native")
    runs = tmp_path / "runs"
    wrong = tmp_path / "not_hitmm"
    wrong.write_text(f"#!/bin/sh\necho run >> {runs}\necho 'something else 1.0'\n")
    wrong.chmod(0o755)
    clock = [1000.0]
    monkeypatch.setattr(native.time, "monotonic", lambda: clock[0])
    native.configure("executable", str(wrong))
    try:
        for _ in range(3):
            assert native.load() is None
        assert "is not the hitmm executable" in native.problem, native.problem
        assert runs.read_text().count("run") == 1
        clock[0] += native.RETRY_SECONDS + 1
        assert native.load() is None
        assert runs.read_text().count("run") == 2
        native.configure("executable", CLI)  # a new setting is tried at once
        assert native.load() is not None, native.problem
    finally:
        native.configure("auto", "")
