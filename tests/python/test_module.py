import os
import subprocess

import numpy as np
import pytest

import hitmm


def walking_pair(T=20):
    """Two straight-standing skeletons built from the CMU pair's first frame, drifting in x."""
    rng = np.random.default_rng(3)
    base = hitmm.convert_pair(*_cmu()).joints[:, :1]  # [2, 1, 22, 3]
    drift = np.linspace(0, 0.4, T, dtype=np.float32)[None, :, None, None] * np.array([1, 0, 0], np.float32)
    return (base + drift + rng.normal(0, 1e-4, (2, T, 22, 3))).astype(np.float32)


def _cmu():
    data = os.environ.get("HITMM_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
    return os.path.join(data, "cmu", "20_07.bvh"), os.path.join(data, "cmu", "21_07.bvh")


def test_version_and_skeleton():
    assert hitmm.__version__
    assert len(hitmm.joint_names) == 22 and hitmm.joint_names[0] == "pelvis"
    assert hitmm.joint_parents[:4] == [-1, 0, 0, 0]


def test_interaction_round_trips_through_numpy():
    joints = walking_pair()
    inter = hitmm.Interaction(joints, text="two people", seed=5)
    assert inter.joints.dtype == np.float32 and inter.joints.shape == (2, 20, 22, 3)
    np.testing.assert_array_equal(inter.joints, joints)
    assert inter.rotations.shape == (2, 20, 22, 4)
    assert inter.contacts.shape == (2, 20, 4)
    again = hitmm.Interaction(inter.joints, inter.text, inter.seed, inter.fps, inter.rotations, inter.contacts)
    np.testing.assert_array_equal(again.joints, inter.joints)
    np.testing.assert_array_equal(again.rotations, inter.rotations)
    assert again.text == "two people" and again.seed == 5


def test_arrays_are_views_not_copies():
    inter = hitmm.Interaction(walking_pair())
    a, b = inter.joints, inter.joints
    assert np.shares_memory(a, b)
    assert a.base is not None


def test_bad_input_raises_value_error_with_the_field():
    with pytest.raises(ValueError, match="joints"):
        hitmm.Interaction(np.zeros((3, 5, 22, 3), np.float32))
    bad = walking_pair()
    bad[1, 3, 4, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        hitmm.Interaction(bad)
    with pytest.raises(ValueError, match="numeric"):
        hitmm.Interaction("not an array")
    with pytest.raises(ValueError):
        hitmm.set_num_threads(0)


def test_missing_and_malformed_files(tmp_path):
    with pytest.raises(RuntimeError, match="missing.bvh"):
        hitmm.read_bvh(str(tmp_path / "missing.bvh"))
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT Hips\n{\n")
    with pytest.raises(ValueError, match="bad.bvh"):
        hitmm.read_bvh(str(bad))


def test_convert_pair_and_json_round_trip(cmu_pair, tmp_path):
    inter = hitmm.convert_pair(*cmu_pair, text="soldiers march")
    assert inter.n_frames == 61 and inter.fps == 30.0
    assert abs(float(inter.joints[..., 1].min())) < 1e-6
    path = tmp_path / "pair.json"
    inter.save_json(str(path))
    back = hitmm.load_json(str(path))
    np.testing.assert_allclose(back.joints, inter.joints, atol=1e-6)
    assert back.text == "soldiers march"


def test_json_text_round_trip_matches_the_file(cmu_pair, tmp_path):
    inter = hitmm.convert_pair(*cmu_pair, text="soldiers march")
    text = hitmm.interaction_to_json(inter)
    path = tmp_path / "pair.json"
    inter.save_json(str(path))
    assert text == path.read_text(encoding="utf-8")
    back = hitmm.interaction_from_json(text)
    np.testing.assert_allclose(back.joints, inter.joints, atol=1e-6)
    np.testing.assert_allclose(back.rotations, inter.rotations, atol=1e-6)
    np.testing.assert_allclose(back.contacts, inter.contacts, atol=1e-6)
    assert (back.text, back.seed, back.fps, back.n_frames) == ("soldiers march", inter.seed, 30.0, 61)


def test_json_text_errors_name_the_source_and_the_problem(cmu_pair):
    with pytest.raises(ValueError, match="my take.*not valid JSON"):
        hitmm.interaction_from_json("{not json", source_name="my take")
    with pytest.raises(ValueError, match="JSON text.*hitmm.interaction"):
        hitmm.interaction_from_json('{"format": "something else"}')
    text = hitmm.interaction_to_json(hitmm.convert_pair(*cmu_pair))
    assert '"version":1' in text
    with pytest.raises(ValueError, match="version"):
        hitmm.interaction_from_json(text.replace('"version":1', '"version":7'))


def test_threads_can_be_set():
    before = hitmm.num_threads()
    hitmm.set_num_threads(1)
    assert hitmm.num_threads() == 1
    hitmm.set_num_threads(before)


def test_cli_convert_writes_files_that_load_back(cmu_pair, tmp_path):
    cli = os.environ.get("HITMM_CLI")
    if not cli:
        pytest.skip("HITMM_CLI is not set (run through ctest)")
    out = tmp_path / "out"
    result = subprocess.run([cli, "convert", *cmu_pair, "--out", str(out), "--name", "march"],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    inter = hitmm.load_json(str(out / "march.json"))
    assert inter.n_frames == 61
    for p in (1, 2):
        bvh = hitmm.read_bvh(str(out / f"march_person{p}.bvh"))
        assert bvh.n_frames == 61 and len(bvh.joint_names) == 22
        order = [bvh.joint_names.index(name) for name in hitmm.joint_names]
        error = np.abs(bvh.global_positions()[:, order] - inter.joints[p - 1]).max(axis=(0, 2))
        # A BVH has fixed offsets; in this real capture the hips and collars are not rigid with the
        # spine (measured: up to 21 mm there), while the pelvis-spine-head chain is exact.
        spine_chain = [0, 3, 6, 9, 12, 15]
        assert error[spine_chain].max() < 2e-3, error
        assert error.max() < 0.025, error
        raw = np.load(out / "motions_processed" / f"person{p}" / "march.npy")
        assert raw.shape == (61, 312) and raw.dtype == np.float32
    clip = hitmm.read_interhuman_clip(str(out), "march")
    np.testing.assert_allclose(clip.joints, inter.joints, atol=1e-5)


def test_cli_reports_bad_input(tmp_path):
    cli = os.environ.get("HITMM_CLI")
    if not cli:
        pytest.skip("HITMM_CLI is not set (run through ctest)")
    bad = tmp_path / "bad.bvh"
    bad.write_text("garbage")
    result = subprocess.run([cli, "convert", str(bad), str(bad), "--out", str(tmp_path / "o")],
                            capture_output=True, text=True)
    assert result.returncode == 2
    assert "bad.bvh" in result.stderr
    assert not (tmp_path / "o" / "bad_bad.json").exists()
