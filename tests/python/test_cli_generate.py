"""hitmm generate / edit from the command line, on the bundled default model (run through ctest,
which sets HITMM_CLI)."""
import subprocess

import numpy as np

import hitmm


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=300)


def test_generate_writes_json_bvh_and_npy_and_edit_keeps_the_rest(cli, tmp_path):
    base = ["generate", "--text", "two people shake hands", "--frames", "60", "--seed", "4"]
    assert run(cli, *base, "--out", str(tmp_path / "a.json")).returncode == 0
    assert run(cli, *base, "--out", str(tmp_path / "a.bvh")).returncode == 0
    assert run(cli, *base, "--out", str(tmp_path / "a.npy")).returncode == 0
    inter = hitmm.load_json(str(tmp_path / "a.json"))
    assert inter.joints.shape == (2, 60, 22, 3)
    assert np.allclose(np.load(tmp_path / "a.npy"), inter.joints, atol=1e-6)
    bvh = hitmm.read_bvh(str(tmp_path / "a_person2.bvh"))
    assert bvh.n_frames == 60
    edit = run(cli, "edit", "--in", str(tmp_path / "a.json"), "--text", "two people hug", "--from", "20",
               "--to", "40", "--persons", "first", "--out", str(tmp_path / "b.json"))
    assert edit.returncode == 0, edit.stderr
    edited = hitmm.load_json(str(tmp_path / "b.json"))
    assert np.allclose(edited.joints[:, :20], inter.joints[:, :20], atol=1e-5)
    assert np.allclose(edited.joints[1], inter.joints[1], atol=1e-5)


def test_python_and_the_cli_share_the_sampling_defaults(cli, tmp_path):
    assert set(hitmm.SAMPLING_DEFAULTS) == {"iterations", "cfg_tmt", "cfg_trt", "temperature", "top_k",
                                            "choice_noise"}
    out = tmp_path / "d.json"
    r = run(cli, "generate", "--text", "two people hug", "--frames", "40", "--seed", "2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    model = hitmm.load()
    from_python = model.generate("two people hug", frames=40, seed=2)
    np.testing.assert_allclose(hitmm.load_json(str(out)).joints, from_python.joints, atol=1e-5)
    other = model.generate("two people hug", frames=40, seed=2,
                           cfg_tmt=hitmm.SAMPLING_DEFAULTS["cfg_tmt"] + 1.0)
    assert not np.allclose(other.joints, from_python.joints, atol=1e-3)


def test_generate_variations_get_numbered_files(cli, tmp_path):
    r = run(cli, "generate", "--text", "two people hug", "--frames", "30", "--variations", "2",
            "--out", str(tmp_path / "v.json"))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "v_v1.json").exists() and (tmp_path / "v_v2.json").exists()


def test_bad_generate_input_exits_2_naming_the_field(cli, tmp_path):
    r = run(cli, "generate", "--text", "two people hug", "--frames", "5", "--out", str(tmp_path / "x.json"))
    assert r.returncode == 2 and "frames = 5" in r.stderr
    r = run(cli, "generate", "--text", "two people hug", "--out", str(tmp_path / "x.txt"))
    assert r.returncode == 2 and ".json, .bvh or .npy" in r.stderr
    r = run(cli, "edit", "--in", str(tmp_path / "missing.json"), "--text", "hug", "--from", "0", "--to", "5",
            "--out", str(tmp_path / "y.json"))
    assert r.returncode == 2 and "missing.json" in r.stderr
    assert not (tmp_path / "x.json").exists() and not (tmp_path / "y.json").exists()


def test_no_refine_gives_the_decoded_motion(cli, tmp_path):
    base = ["generate", "--text", "two people shake hands", "--frames", "90", "--seed", "1"]
    r = run(cli, *base, "--no-refine", "--out", str(tmp_path / "raw.json"))
    assert r.returncode == 0, r.stderr
    model = hitmm.load()
    np.testing.assert_allclose(hitmm.load_json(str(tmp_path / "raw.json")).joints,
                               model.generate("two people shake hands", frames=90, seed=1, refine=False).joints,
                               atol=1e-5)
    edit = run(cli, "edit", "--in", str(tmp_path / "raw.json"), "--text", "two people hug", "--from", "20",
               "--to", "60", "--no-refine", "--out", str(tmp_path / "e.json"))
    assert edit.returncode == 0, edit.stderr
