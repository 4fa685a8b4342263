"""Hostile and unlucky inputs (issue 26): bounded reads, one error contract, consistent files.
Every bad value is exit status 2 / ValueError, every I/O failure names the file; nothing is an
"internal error", a CLI11 status (104, 105) or a TypeError."""
import json
import os
import subprocess

import numpy as np
import pytest

import hitmm

MAX_SEED = 2**63 - 1


def run(cli, *args, env=None):
    return subprocess.run([cli, *args], capture_output=True, timeout=300, env=env)


def stderr(done):
    return done.stderr.decode("utf-8", "replace")


def expect_bad_input(done, *words):
    text = stderr(done)
    assert done.returncode == 2, (done.returncode, text)
    assert "internal error" not in text, text
    for word in words:
        assert word in text, (word, text)


def standing_pair(cmu_pair, T=20):
    base = hitmm.convert_pair(*cmu_pair).joints[:, :1]
    return np.repeat(base, T, axis=1).astype(np.float32)


def test_devices_are_refused_before_reading(cli, cmu_pair, tmp_path):
    done = run(cli, "edit", "--in", "/dev/zero", "--text", "hug", "--from", "0", "--to", "5",
               "--out", str(tmp_path / "y.json"))
    expect_bad_input(done, "/dev/zero", "not a regular file")
    done = run(cli, "convert", "/dev/zero", cmu_pair[1], "--out", str(tmp_path / "o"))
    expect_bad_input(done, "/dev/zero", "not a regular file")
    with pytest.raises(RuntimeError, match="/dev/zero.*not a regular file"):
        hitmm.load_json("/dev/zero")
    with pytest.raises(RuntimeError, match="/dev/zero"):
        hitmm.read_bvh("/dev/zero")


def test_cli_parse_errors_are_bad_input(cli, cmu_pair, tmp_path):
    expect_bad_input(run(cli, "--threads", "0", "generate", "--text", "hug", "--out", str(tmp_path / "a.json")),
                     "--threads")
    expect_bad_input(run(cli, "generate", "--text", "hug", "--variations", "1e9", "--out", str(tmp_path / "a.json")),
                     "variations")
    expect_bad_input(run(cli, "convert", *cmu_pair, "--fps", "0", "--out", str(tmp_path / "o")), "--fps")


@pytest.mark.parametrize("seed", ["-1", str(2**63), str(2**64 - 1), str(2**70)])
def test_cli_seeds_outside_the_range_are_refused(cli, tmp_path, seed):
    done = run(cli, "generate", "--text", "two people hug", "--seed", seed, "--out", str(tmp_path / "a.json"))
    expect_bad_input(done, "seed", str(MAX_SEED))
    assert not (tmp_path / "a.json").exists()


def test_cli_largest_seed_is_kept_exactly(cli, tmp_path):
    out = tmp_path / "a.json"
    done = run(cli, "generate", "--text", "two people hug", "--frames", "21", "--iterations", "2",
               "--seed", str(MAX_SEED), "--out", str(out))
    assert done.returncode == 0, stderr(done)
    assert json.loads(out.read_text())["seed"] == MAX_SEED


def test_cli_invalid_utf8_text_is_bad_input(cli, cmu_pair, tmp_path):
    done = subprocess.run([cli.encode(), b"convert", cmu_pair[0].encode(), cmu_pair[1].encode(), b"--text",
                           b"two \xff people", b"--out", str(tmp_path / "o").encode()], capture_output=True,
                          timeout=300)
    expect_bad_input(done, "UTF-8")


def test_cli_unusable_outputs_name_the_path(cli, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    done = run(cli, "generate", "--text", "two people hug", "--frames", "21", "--iterations", "2",
               "--out", str(blocker / "sub" / "a.json"))
    expect_bad_input(done, str(blocker))
    done = run(cli, "generate", "--text", "two people hug", "--frames", "21", "--iterations", "2",
               "--out", str(tmp_path / ("n" * 300 + ".json")))
    expect_bad_input(done, "n" * 40)


def test_cli_symlink_loop_as_model_folder(cli, tmp_path):
    loop = tmp_path / "loop"
    os.symlink(loop, loop)
    env = dict(os.environ, HITMM_MODEL_DIR=str(loop))
    done = run(cli, "generate", "--text", "two people hug", "--out", str(tmp_path / "a.json"), env=env)
    expect_bad_input(done, str(loop))


def test_interaction_files_with_wrong_types_or_counts(cmu_pair, tmp_path):
    good = json.loads(hitmm.interaction_to_json(hitmm.Interaction(standing_pair(cmu_pair))))
    for field, value, needle in [("version", "1", "version"), ("fps", "thirty", "fps"), ("seed", "7", "seed"),
                                 ("text", 5, "text"), ("n_frames", 19, "n_frames"), ("seed", 2**63, "seed"),
                                 ("seed", -2, "seed")]:
        bad = dict(good, **{field: value})
        with pytest.raises(ValueError, match=needle):
            hitmm.interaction_from_json(json.dumps(bad), "bad.json")
    zero = dict(good)
    zero["persons"] = [dict(p) for p in good["persons"]]
    rotations = np.array(zero["persons"][1]["rotations"])
    rotations[3, 5] = 0
    zero["persons"][1]["rotations"] = rotations.tolist()
    with pytest.raises(ValueError, match="zero quaternion"):
        hitmm.interaction_from_json(json.dumps(zero), "zero.json")


def test_binding_arguments_outside_their_types_are_value_errors(cmu_pair, tmp_path):
    joints = standing_pair(cmu_pair)
    with pytest.raises(ValueError, match="text.*UTF-8"):
        hitmm.Interaction(joints, text="two \ud800 people")
    with pytest.raises(ValueError, match="seed"):
        hitmm.Interaction(joints, seed=2**64)
    with pytest.raises(ValueError, match="seed"):
        hitmm.Interaction(joints, seed=-2)
    rotations = hitmm.Interaction(joints).rotations.copy()
    rotations[0, 2, 7] = 0
    with pytest.raises(ValueError, match="zero quaternion"):
        hitmm.Interaction(joints, rotations=rotations)
    for n in (0, 1025, 10000, 2**70):
        with pytest.raises(ValueError, match=r"\[1, 1024\]"):
            hitmm.set_num_threads(n)
    before = hitmm.num_threads()
    hitmm.set_num_threads(1)
    hitmm.set_num_threads(before)


def test_paths_are_any_file_system_name_and_other_types_value_errors(cmu_pair, tmp_path):
    """A path is what Python opens: a str (lone surrogates too: os.fsdecode of a name that is not
    UTF-8), bytes or os.PathLike; another type is a ValueError, never a TypeError."""
    inter = hitmm.convert_pair(*[__import__("pathlib").Path(p) for p in cmu_pair])
    odd = os.path.join(os.fsdecode(bytes(tmp_path)), os.fsdecode(b"caf\xe9.json"))  # '\udce9' inside
    inter.save_json(odd)
    assert os.path.exists(os.fsencode(odd))
    back = hitmm.load_json(odd)
    assert np.abs(back.joints - inter.joints).max() < 1e-5  # the JSON keeps micrometres
    assert np.array_equal(hitmm.load_json(os.fsencode(odd)).joints, back.joints)
    inter.save_json(tmp_path / "path.json")
    assert hitmm.load_json(tmp_path / "path.json").n_frames == inter.n_frames
    with pytest.raises(RuntimeError, match="missing"):
        hitmm.load_json(os.path.join(os.fsdecode(bytes(tmp_path)), "\udc80missing.json"))
    for bad in (3, None, ["a.json"]):
        with pytest.raises(ValueError, match="path must be a str, bytes or os.PathLike"):
            hitmm.load_json(bad)
    with pytest.raises(ValueError, match="path must be"):
        hitmm.read_bvh(1.5)


@pytest.fixture(scope="module")
def model():
    return hitmm.load()


@pytest.mark.parametrize("kwargs, needle", [
    ({"seed": -1}, "seed"), ({"seed": 2**63}, "seed"), ({"seed": 2**64}, "seed"),
    ({"top_k": 2**63}, "top_k"), ({"variations": 10**9}, "variations"), ({"iterations": 2**80}, "iterations"),
])
def test_generate_arguments_out_of_range_are_value_errors(model, kwargs, needle):
    with pytest.raises(ValueError, match=needle):
        model.generate("two people hug", frames=21, **kwargs)


def test_generate_refuses_a_lone_surrogate(model):
    with pytest.raises(ValueError, match="UTF-8"):
        model.generate("two people \udc80 hug", frames=21)


def test_edit_refuses_another_frame_rate(model, cmu_pair):
    sixty = hitmm.Interaction(standing_pair(cmu_pair, T=61), fps=60.0)
    with pytest.raises(ValueError, match="60.*fps"):
        model.edit(sixty, "two people hug", 10, 30)
