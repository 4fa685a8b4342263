"""hitmm export: FBX and glTF written through Blender's exporters, imported back into a fresh
Blender with its importers, joints compared with the interaction's on every frame.

On the built characters every one of the 22 joints is a bone head (bone j of the SMPL armature
starts at joint j), so the comparison takes all 22 heads. Measured (max over frames, joints and
persons): see ROUND_TRIP_M. Runs `hitmm export` (HITMM_CLI, else build/hitmm) and a second
Blender per import (tests/blender/import_joints.py)."""
import atexit
import os
import shutil
import subprocess
import sys
import tempfile

import bpy
import numpy as np

import addon_support as sup

TOLERANCE_M = 0.01
HERE = os.path.dirname(os.path.abspath(__file__))
Y_UP_TO_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def cli():
    path = os.environ.get("HITMM_CLI") or os.path.join(sup.ROOT, "build", "hitmm")
    assert os.path.isfile(path), f"the hitmm command is not built ({path}); ctest sets HITMM_CLI"
    return path


def workdir():
    path = tempfile.mkdtemp(prefix="hitmm_export_")
    atexit.register(shutil.rmtree, path, True)
    return path


def run_export(*args, expect=0):
    done = subprocess.run([cli(), "export", *args], capture_output=True, text=True)
    assert done.returncode == expect, f"exit {done.returncode}\n{done.stdout}\n{done.stderr}"
    return done


def import_heads(path, armatures, bones, fps=30):
    """[2, T, len(bones), 3] bone heads of the imported file, and its frames."""
    out = path + ".heads.npz"
    done = subprocess.run([bpy.app.binary_path, "-b", "--factory-startup", "--python-exit-code", "1",
                           "--python", os.path.join(HERE, "import_joints.py"), "--", path, out,
                           ",".join(armatures), ",".join(bones), str(int(round(fps)))],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    data = np.load(out)
    return data["heads"], data["frames"]


def joints_z_up(inter):
    return np.asarray(inter.joints, dtype=np.float64) @ Y_UP_TO_Z_UP.T      # [2, T, 22, 3]


def round_trip_errors(json_path, inter, folder):
    """{format: max joint distance in metres} for an export of json_path on the built characters."""
    import hitmm
    fbx, glb = os.path.join(folder, "pair.fbx"), os.path.join(folder, "pair.glb")
    run_export("--in", json_path, "--fbx", fbx, "--glb", glb)
    assert sorted(os.listdir(folder)) == sorted([os.path.basename(json_path), "pair.fbx", "pair.glb"]), \
        f"files besides the outputs: {os.listdir(folder)}"
    expected = joints_z_up(inter)
    errors = {}
    for path in (fbx, glb):
        heads, frames = import_heads(path, ["Person 1", "Person 2"], hitmm.joint_names)
        assert heads.shape == expected.shape, (path, heads.shape, expected.shape)
        errors[os.path.splitext(path)[1]] = float(np.linalg.norm(heads - expected, axis=-1).max())
    return errors


def test_export_round_trip_of_a_capture_within_1cm_on_every_frame():
    """The CMU pair: a real capture, whose hips and collars are not rigid with the spine."""
    inter = sup.cmu_interaction()
    folder = workdir()
    path = os.path.join(folder, "march.json")
    inter.save_json(path)
    errors = round_trip_errors(path, inter, folder)
    print(f"export round trip, CMU pair ({inter.n_frames} frames): max joint error "
          + ", ".join(f"{k} {v * 1000:.3f} mm" for k, v in errors.items()))
    assert all(e <= TOLERANCE_M for e in errors.values()), errors


def test_export_round_trip_of_a_generated_interaction_within_1cm_on_every_frame():
    import hitmm
    folder = workdir()
    path = os.path.join(folder, "wave.json")
    subprocess.run([cli(), "generate", "--text", "one person waves, the other waves back", "--seconds", "4",
                    "--seed", "1", "--iterations", "4", "--out", path], check=True, capture_output=True)
    inter = hitmm.load_json(path)
    errors = round_trip_errors(path, inter, folder)
    print(f"export round trip, generated ({inter.n_frames} frames): max joint error "
          + ", ".join(f"{k} {v * 1000:.3f} mm" for k, v in errors.items()))
    assert all(e <= TOLERANCE_M for e in errors.values()), errors


def characters_blend(folder, names, filename="characters.blend"):
    """A .blend holding one add-on SMPL armature (with its skin) per name, saved to folder."""
    scene = sup.clean_scene()
    characters = sys.modules["hitmm_addon.characters"]
    rigs = []
    for i, name in enumerate(names):
        rig = characters.create_smpl_armature(bpy.context, name, (1.5 * i, 0.5, 0.0))
        characters.add_skin(bpy.context, rig)
        rig.hitmm_mapping.clear()       # mapped by the export's auto-map, as a user's rig would be
        rigs.append(rig)
    path = os.path.join(folder, filename)
    bpy.ops.wm.save_as_mainfile(filepath=path, copy=True)
    return scene, rigs, path


def test_export_onto_the_users_characters_matches_the_addon_in_blender():
    """--characters with --armatures picks the named armatures (a third is left alone), auto-maps
    them, and the exported animation is the one the add-on puts on them in Blender."""
    import hitmm
    folder = workdir()
    inter = sup.cmu_interaction()
    json_path = os.path.join(folder, "march.json")
    inter.save_json(json_path)
    scene, rigs, blend = characters_blend(folder, ["Zed", "Bob", "Alice"])
    scene.frame_start = 0
    scene.hitmm.person1, scene.hitmm.person2 = rigs[1], rigs[2]
    sys.modules["hitmm_addon.scene_takes"].add_generated(scene, inter, first_frame=0)
    expected = np.empty((2, inter.n_frames, 22, 3))
    for t in range(inter.n_frames):
        scene.frame_set(t)
        for p, rig in enumerate(rigs[1:]):
            expected[p, t] = [rig.matrix_world @ rig.pose.bones[j].head for j in hitmm.joint_names]
    glb = os.path.join(folder, "mine.glb")
    fbx = os.path.join(folder, "mine.fbx")
    out = run_export("--in", json_path, "--characters", blend, "--armatures", "Bob,Alice", "--glb", glb, "--fbx", fbx)
    assert "'Bob' and 'Alice'" in out.stdout, out.stdout
    for path in (glb, fbx):
        heads, _ = import_heads(path, ["Bob", "Alice"], hitmm.joint_names)
        error = float(np.linalg.norm(heads - expected, axis=-1).max())
        assert error <= TOLERANCE_M, (path, error)


def test_export_errors_for_a_blend_without_two_armatures_and_unknown_names():
    folder = workdir()
    json_path = os.path.join(folder, "march.json")
    sup.cmu_interaction().save_json(json_path)
    _, _, blend = characters_blend(folder, ["Solo"])
    fbx = os.path.join(folder, "out.fbx")
    with open(fbx, "w") as f:
        f.write("an earlier export")
    done = run_export("--in", json_path, "--characters", blend, "--fbx", fbx, expect=2)
    assert "holds 1 armature(s)" in done.stderr and "'Solo'" in done.stderr, done.stderr
    _, _, blend = characters_blend(folder, ["Ann", "Ben"], "two.blend")
    done = run_export("--in", json_path, "--characters", blend, "--armatures", "Ann,Carl", "--fbx", fbx, expect=2)
    assert "no armature named 'Carl'" in done.stderr and "'Ann', 'Ben'" in done.stderr, done.stderr
    with open(fbx) as f:
        assert f.read() == "an earlier export", "a failed export replaced the earlier file"
    assert sorted(os.listdir(folder)) == ["characters.blend", "march.json", "out.fbx", "two.blend"], os.listdir(folder)


def test_export_take_button_writes_the_active_take():
    """The add-on's Export Take (run with a file path, as the file browser would) writes the active
    take on both characters; without a take it cannot run."""
    import hitmm
    scene = sup.clean_scene()
    assert bpy.ops.hitmm.create_characters(kind='SMPL') == {'FINISHED'}
    assert not bpy.ops.hitmm.export_take.poll()
    inter = sup.cmu_interaction()
    assert bpy.ops.hitmm.load_interaction(filepath=sup.save_json(inter, "march.json")) == {'FINISHED'}
    take = scene.hitmm.takes[0]
    rigs = [scene.hitmm.person1, scene.hitmm.person2]
    expected = np.empty((2, take.n_frames, 22, 3))
    for t in range(take.n_frames):
        scene.frame_set(take.first_frame + t)
        for p, rig in enumerate(rigs):
            expected[p, t] = [rig.matrix_world @ rig.pose.bones[j].head for j in hitmm.joint_names]
    path = os.path.join(workdir(), "take.glb")
    assert bpy.ops.hitmm.export_take(filepath=path, file_format='GLB') == {'FINISHED'}
    heads, frames = import_heads(path, [r.name for r in rigs], hitmm.joint_names)
    assert len(frames) == take.n_frames
    error = float(np.linalg.norm(heads - expected, axis=-1).max())
    assert error <= TOLERANCE_M, error


def test_batch_scenes_exports_each_prompt():
    """examples/batch_scenes.py --export fbx --export glb writes NAME.fbx and NAME.glb beside the
    .blend (with --interaction, so no model runs), readable by others as any file the user writes."""
    folder = workdir()
    json_path = os.path.join(folder, "march.json")
    sup.cmu_interaction().save_json(json_path)
    prompts = os.path.join(folder, "prompts.txt")
    with open(prompts, "w") as f:
        f.write("two soldiers march\n")
    out = os.path.join(folder, "out")
    done = subprocess.run([bpy.app.binary_path, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                           os.path.join(sup.ROOT, "examples", "batch_scenes.py"), "--", prompts, out,
                           "--interaction", json_path, "--export", "fbx", "--export", "glb"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    names = sorted(os.listdir(out))
    assert names == ["001_two_soldiers_march." + e for e in ("blend", "fbx", "glb", "png")], names
    umask = os.umask(0)
    os.umask(umask)
    for e in ("fbx", "glb"):
        path = os.path.join(out, "001_two_soldiers_march." + e)
        assert os.path.getsize(path) > 10000
        assert os.stat(path).st_mode & 0o777 == 0o666 & ~umask, oct(os.stat(path).st_mode)
    heads, frames = import_heads(os.path.join(out, "001_two_soldiers_march.glb"),
                                 ["HiTMM Person 1", "HiTMM Person 2"], ["pelvis", "l_wrist"])
    assert len(frames) == 61 and np.ptp(heads[:, :, 0, :2], axis=1).max() > 0.1, "the characters do not move"
