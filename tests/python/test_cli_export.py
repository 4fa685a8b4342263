"""hitmm export's checks before and around Blender (run through ctest, which sets HITMM_CLI): a
missing input, a wrong extension, no output, no Blender, a bad armature list all exit with status
2 and say what is allowed, and nothing is written. The round trips through Blender are in
tests/blender/test_export.py."""
import os
import subprocess

import pytest

import hitmm


@pytest.fixture()
def pair_json(tmp_path, cmu_pair):
    path = tmp_path / "march.json"
    hitmm.convert_pair(*cmu_pair).save_json(str(path))
    return str(path)


def export(cli, *args, env=None):
    return subprocess.run([cli, "export", *args], capture_output=True, text=True, timeout=300, env=env)


def expect_error(done, *words):
    assert done.returncode == 2, (done.returncode, done.stdout, done.stderr)
    assert done.stderr.startswith("hitmm export: "), done.stderr
    for w in words:
        assert w in done.stderr, (w, done.stderr)


def test_a_missing_or_malformed_input_is_refused(cli, tmp_path):
    expect_error(export(cli, "--in", str(tmp_path / "none.json"), "--fbx", str(tmp_path / "a.fbx")),
                 "none.json", "no such file")
    expect_error(export(cli, "--in", str(tmp_path / "x.bvh"), "--fbx", str(tmp_path / "a.fbx")),
                 "--in", "must be .json")
    bad = tmp_path / "bad.json"
    bad.write_text("{\"joints\": 3}")
    done = export(cli, "--in", str(bad), "--fbx", str(tmp_path / "a.fbx"))
    expect_error(done, "bad.json")
    assert sorted(os.listdir(tmp_path)) == ["bad.json"]


def test_outputs_need_their_extension_and_an_existing_folder(cli, tmp_path, pair_json):
    expect_error(export(cli, "--in", pair_json), "--fbx OUT.fbx and/or --glb OUT.glb")
    expect_error(export(cli, "--in", pair_json, "--fbx", str(tmp_path / "a.obj")), "--fbx", "must be .fbx")
    expect_error(export(cli, "--in", pair_json, "--glb", str(tmp_path / "a.gltf")), "--glb", "must be .glb")
    expect_error(export(cli, "--in", pair_json, "--glb", str(tmp_path / "no" / "a.glb")), "does not exist")


def test_characters_and_armatures_are_checked(cli, tmp_path, pair_json):
    fbx = str(tmp_path / "a.fbx")
    expect_error(export(cli, "--in", pair_json, "--fbx", fbx, "--characters", str(tmp_path / "c.blend")),
                 "c.blend", "no such file")
    expect_error(export(cli, "--in", pair_json, "--fbx", fbx, "--characters", pair_json), "must be .blend")
    expect_error(export(cli, "--in", pair_json, "--fbx", fbx, "--armatures", "A,B"), "--characters")
    blend = tmp_path / "c.blend"
    blend.write_bytes(b"BLENDER")
    for bad in ("A", "A,", "A,A", "A,B,C"):
        expect_error(export(cli, "--in", pair_json, "--fbx", fbx, "--characters", str(blend), "--armatures", bad),
                     "--armatures", "two different armature names")


def test_no_blender_is_a_clear_error(cli, tmp_path, pair_json):
    fbx = str(tmp_path / "a.fbx")
    env = dict(os.environ, PATH=str(tmp_path))
    expect_error(export(cli, "--in", pair_json, "--fbx", fbx, env=env), "Blender was not found on PATH", "--blender")
    expect_error(export(cli, "--in", pair_json, "--fbx", fbx, "--blender", str(tmp_path / "blender")),
                 "--blender", "not an executable file")
    assert not os.path.exists(fbx)
