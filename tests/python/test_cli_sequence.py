"""Long interactions: hitmm generate --then / --timeline and Model.generate_sequence, on the
bundled default model (run through ctest, which sets HITMM_CLI)."""
import json
import subprocess

import numpy as np
import pytest

import hitmm


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=600)


def test_then_makes_one_take_with_its_segments_recorded(cli, tmp_path):
    out = tmp_path / "long.json"
    r = run(cli, "generate", "--text", "two people shake hands", "--then", "they walk side by side",
            "--then", "they wave goodbye", "--seconds", "3", "--seconds", "4", "--seconds", "2",
            "--seed", "5", "--iterations", "4", "--out", str(out))
    assert r.returncode == 0, r.stderr
    inter = hitmm.load_json(str(out))
    assert inter.n_frames == 90 + 120 + 60
    assert [(s["first"], s["end"]) for s in inter.segments] == [(0, 90), (90, 210), (210, 270)]
    assert inter.segments[2]["text"] == "they wave goodbye"
    assert json.loads(out.read_text())["segments"][1]["persons"] == "both"
    from_python = hitmm.load().generate_sequence(
        [{"text": "two people shake hands", "seconds": 3}, {"text": "they walk side by side", "seconds": 4},
         {"text": "they wave goodbye", "seconds": 2}], seed=5, iterations=4)
    np.testing.assert_allclose(from_python.joints, inter.joints, atol=1e-5)


def test_timeline_file_with_one_person_acting(cli, tmp_path):
    timeline = tmp_path / "t.json"
    timeline.write_text(json.dumps([{"text": "two people walk toward each other", "seconds": 3},
                                    {"text": "the second person waves", "seconds": 2, "persons": "second"}]))
    out = tmp_path / "t_out.json"
    r = run(cli, "generate", "--timeline", str(timeline), "--iterations", "4", "--out", str(out))
    assert r.returncode == 0, r.stderr
    inter = hitmm.load_json(str(out))
    assert inter.n_frames == 150
    assert inter.segments[1]["persons"] == "second"


@pytest.mark.parametrize("args, needle", [
    (["--text", "they hug", "--then", ""], "segment 2: text is empty"),
    (["--text", "they hug", "--then", "they wave", "--seconds", "2", "--seconds", "0.1"], "segment 2: seconds"),
    (["--text", "they hug", "--then", "they wave", "--seconds", "2", "--seconds", "3", "--seconds", "4"],
     "once per segment"),
    (["--text", "they hug", "--then", "they wave", "--variations", "2"], "--variations"),
])
def test_bad_sequences_exit_2_naming_the_segment_and_write_nothing(cli, tmp_path, args, needle):
    out = tmp_path / "bad.json"
    r = run(cli, "generate", *args, "--out", str(out))
    assert r.returncode == 2 and needle in r.stderr, r.stderr
    assert not out.exists()


def test_bad_timeline_files_exit_2_naming_the_segment_and_field(cli, tmp_path):
    cases = [([{"text": "x"}] * 65, "65 segments"), ([{"text": "they hug"}, {"seconds": 2}], "segment 2"),
             ([{"text": "they hug", "persons": "third"}], "persons"), ({"text": "x"}, "non-empty array")]
    for i, (content, needle) in enumerate(cases):
        timeline = tmp_path / f"t{i}.json"
        timeline.write_text(json.dumps(content))
        out = tmp_path / f"o{i}.json"
        r = run(cli, "generate", "--timeline", str(timeline), "--out", str(out))
        assert r.returncode == 2 and needle in r.stderr, (needle, r.stderr)
        assert not out.exists()


def test_generate_sequence_refuses_bad_segments_with_value_error():
    model = hitmm.load()
    with pytest.raises(ValueError, match="segment 1: text is empty"):
        model.generate_sequence([""])
    with pytest.raises(ValueError, match="unknown field"):
        model.generate_sequence([{"text": "they hug", "secs": 2}])
