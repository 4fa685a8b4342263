"""hitmm eval and hitmm bench summary from the command line (run through ctest, which sets
HITMM_CLI): the Table-II report on the bundled model over a small procedural split, its refusals,
and the Markdown summary of the benchmark results."""
import json
import os
import shutil
import subprocess

import pytest

RESULTS = os.path.join(os.path.dirname(__file__), "..", "..", "bench", "results")


def run(cli, *args):
    # Passive OpenMP waiting: ctest runs other test processes beside this one.
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=600, env=env)


@pytest.fixture(scope="module")
def small_data(cli, tmp_path_factory):
    root = tmp_path_factory.mktemp("synth")
    made = run(cli, "synth", "--out", str(root), "--clips", "60", "--seed", "3")
    assert made.returncode == 0, made.stderr
    return str(root)


def test_eval_writes_the_table_with_ground_truth_and_intervals(cli, small_data, tmp_path):
    out = tmp_path / "eval"
    r = run(cli, "eval", "--data", small_data, "--max-clips", "6", "--batch", "4", "--repetitions", "2",
            "--mm-texts", "2", "--mm-generations", "2", "--edit-clips", "3", "--edit-repetitions", "1",
            "--edit-accuracy-clips", "3", "--sequence-clips", "3", "--iterations", "2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "| Ground Truth |" in r.stdout and "±" in r.stdout
    report = json.loads((tmp_path / "eval.json").read_text())
    assert [row["name"] for row in report["rows"]] == ["Ground Truth", "Tokenizer reconstruction",
                                                      "Reconstruction, estimated placement",
                                                      "Data's base layer, TRT's residual layers", "hitmm"]
    assert report["repetitions"] == 2
    assert 0.0 <= report["rows"][4]["r_precision_top3"]["mean"] <= 1.0
    assert [e["task"] for e in report["editing"]] == ["prefix", "in-between", "suffix"]
    accuracy = report["edit_accuracy"]
    assert [(e["persons"], e["where"]) for e in accuracy[:9]] == [
        (p, w) for p in ("both", "first", "second") for w in ("start", "middle", "end")]
    assert len(accuracy) == 28 and accuracy[-1]["persons"] == "reaction"
    assert all(e["outside_unchanged"] for e in accuracy), "an edit changed frames outside its region"
    assert all(0.0 <= e["r_precision_top3"] <= 1.0 for e in accuracy)
    assert all(e["action_gradings"] >= 0 and 0.0 <= e["action_rate"] <= 1.0 and 0.0 <= e["whole_action_rate"] <= 1.0
               for e in accuracy)
    assert "Action rate↑ (whole generation; persons)" in r.stdout
    assert len(report["sequences"]) == 1 and 0.0 <= report["sequences"][0]["r_precision_top3"] <= 1.0
    assert report["refine"] is True
    assert (tmp_path / "eval.md").read_text().startswith("Test split: ")


def test_eval_refuses_bad_options_with_status_2(cli, small_data, tmp_path):
    r = run(cli, "eval", "--data", small_data, "--repetitions", "0", "--out", str(tmp_path / "x"))
    assert r.returncode == 2
    assert "repetitions" in r.stderr
    r = run(cli, "eval", "--data", str(tmp_path / "missing"), "--out", str(tmp_path / "x"))
    assert r.returncode == 2
    assert not (tmp_path / "x.json").exists()


def test_bench_summary_lists_every_result_and_skips_broken_files(cli, tmp_path):
    for name in ("generate.json", "distributed.json"):
        shutil.copy(os.path.join(RESULTS, name), tmp_path / name)
    (tmp_path / "train_tmt.json").write_text("{ not json")
    r = run(cli, "bench", "summary", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    md = (tmp_path / "summary.md").read_text()
    assert "## Generation (`hitmm bench generate`)" in md
    assert "| models/default | 121 |" in md
    assert "## Data-parallel training" in md
    assert "TMT training" not in md
