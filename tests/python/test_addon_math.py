"""The Blender add-on's numpy-only modules (blender_addon/hitmm_addon/rigmath, abi, jobs) and
make_zip, tested with the system Python: no Blender needed."""
import os
import sys
import time
import zipfile

import numpy as np
import pytest

ADDON_DIR = os.path.join(os.path.dirname(__file__), "..", "..", "blender_addon")
sys.path.insert(0, os.path.join(ADDON_DIR, "hitmm_addon"))
sys.path.insert(0, ADDON_DIR)

import abi  # noqa: E402
import jobs  # noqa: E402
import make_zip  # noqa: E402
from rigmath import bone_names, foot_lock, retarget, smpl, takes  # noqa: E402
from rigmath.rotations import (Y_UP_TO_Z_UP, continuous_quats, kabsch, matrix_to_quat, normalize,  # noqa: E402
                               quat_to_matrix, rotation_between)

rng = np.random.default_rng(11)


def random_quats(n):
    return normalize(rng.normal(size=(n, 4)))


def test_quaternion_matrix_round_trip_and_orthonormality():
    q = random_quats(500)
    m = quat_to_matrix(q)
    np.testing.assert_allclose(m @ np.swapaxes(m, -1, -2), np.broadcast_to(np.eye(3), m.shape), atol=1e-12)
    back = matrix_to_quat(m)
    np.testing.assert_allclose(np.abs(np.sum(back * q, axis=-1)), 1.0, atol=1e-9)


def test_rotation_between_including_opposite_directions():
    a, b = normalize(rng.normal(size=(200, 3))), normalize(rng.normal(size=(200, 3)))
    b[:5] = -a[:5]
    r = rotation_between(a, b)
    np.testing.assert_allclose(np.einsum("nij,nj->ni", r, a), b, atol=1e-9)
    np.testing.assert_allclose(np.linalg.det(r), 1.0, atol=1e-9)


def test_kabsch_recovers_a_rotation():
    truth = quat_to_matrix(random_quats(7))
    rest = rng.normal(size=(4, 3))
    current = np.einsum("tij,nj->tni", truth, rest)
    np.testing.assert_allclose(kabsch(rest, current, np.ones(4)), truth, atol=1e-9)


def test_continuous_quats_removes_sign_flips_only():
    q = random_quats(1)[0] + 0.05 * np.cumsum(rng.normal(size=(50, 4)), axis=0)
    q = normalize(q)
    flipped = q * np.where(rng.random(50) < 0.5, -1.0, 1.0)[:, None]
    fixed = continuous_quats(flipped[:, None])[:, 0]
    assert (np.sum(fixed[1:] * fixed[:-1], axis=-1) > 0).all()
    np.testing.assert_allclose(np.abs(np.sum(fixed * q, axis=-1)), 1.0)


def test_y_up_to_z_up_matches_the_convention():
    np.testing.assert_array_equal(Y_UP_TO_Z_UP @ [1.0, 2.0, 3.0], [1.0, -3.0, 2.0])


@pytest.mark.parametrize("names, preset, hip", [
    (["spine", "spine.001", "spine.002", "spine.003", "spine.004", "spine.005", "spine.006", "thigh.L",
      "shin.L", "foot.L", "toe.L", "thigh.R", "shin.R", "foot.R", "toe.R", "shoulder.L", "upper_arm.L",
      "forearm.L", "hand.L", "shoulder.R", "upper_arm.R", "forearm.R", "hand.R", "heel.02.L"],
     "RIGIFY_METARIG", "thigh.L"),
    ([f"mixamorig1:{n}" for n in ("Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "LeftUpLeg", "LeftLeg",
                                  "LeftFoot", "RightUpLeg", "RightLeg", "RightFoot", "LeftArm", "LeftForeArm",
                                  "RightArm", "RightForeArm")], "MIXAMO", "mixamorig1:LeftUpLeg"),
    (["Pelvis", "L_Hip", "R_Hip", "Spine1", "L_Knee", "R_Knee"], "SMPL", "L_Hip"),
    (["DEF-spine", "DEF-spine.001", "DEF-thigh.L", "DEF-thigh.L.001", "DEF-shin.L", "ORG-thigh.L"], "RIGIFY_DEF",
     "DEF-thigh.L"),
    (["torso", "hips", "spine_fk.001", "thigh_fk.L", "thigh_ik.L", "DEF-thigh.L", "DEF-spine", "ORG-thigh.L",
      "shin_fk.L", "DEF-shin.L", "upper_arm_fk.L", "DEF-upper_arm.L"], "RIGIFY_FK", "thigh_fk.L"),
])
def test_auto_map_picks_the_preset_of_each_naming(names, preset, hip):
    found, mapping = bone_names.auto_map(names)
    assert found == preset
    assert mapping["l_hip"] == hip


def test_missing_joints_names_what_a_rig_lacks():
    _, mapping = bone_names.auto_map(["Hips", "LeftUpLeg"])
    assert "pelvis" in bone_names.missing_joints({})
    assert bone_names.missing_joints(bone_names.map_with_preset(list(smpl.JOINT_NAMES), "SMPL")) == []


def numpy_rig(scale=1.0, yaw=0.0, shift=(0.0, 0.0, 0.0), roll=True, seed=0):
    """The add-on's SMPL armature as a TargetRig: bone frames with Y along the bone and a random
    roll, turned by yaw about Z, scaled and moved."""
    r = np.random.default_rng(seed)
    pos = smpl.rest_positions() @ Y_UP_TO_Z_UP.T * scale
    c, s = np.cos(yaw), np.sin(yaw)
    turn = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    pos = pos @ turn.T + shift
    rots = []
    for j, name in enumerate(smpl.JOINT_NAMES):
        child = smpl.CHAIN_CHILD.get(name)
        if child:
            y = pos[smpl.INDEX[child]] - pos[j]
        elif j:
            y = pos[j] - pos[smpl.PARENTS[j]]
        else:
            y = turn[:, 2]
        y = normalize(y)
        x = normalize(np.cross(y, r.normal(size=3) if roll else turn[:, 0]))
        rots.append(np.stack([x, y, np.cross(x, y)], axis=1))
    return retarget.TargetRig(list(smpl.JOINT_NAMES), np.array(smpl.PARENTS), np.array(rots), pos,
                              np.arange(22), 1.0, float(pos[:, 2].min() - 0.06 * scale))


def world_from_basis(rig, pose):
    """Forward kinematics of the pose's local quaternions, the way Blender composes them."""
    local = quat_to_matrix(pose.basis)
    world = np.empty_like(pose.world_rot)
    for b, p in enumerate(rig.parents):
        world[:, b] = (rig.rest_rot[b] @ local[:, b] if p < 0 else
                       world[:, p] @ (rig.rest_rot[p].T @ rig.rest_rot[b]) @ local[:, b])
    return world


@pytest.fixture(scope="module")
def cmu_sources(cmu_pair):
    import hitmm
    inter = hitmm.convert_pair(*cmu_pair)
    return [retarget.SourcePerson(inter.joints[p], inter.rotations[p], inter.contacts[p], inter.offsets(p))
            for p in range(2)]


@pytest.mark.parametrize("kw", [dict(), dict(scale=1.2, yaw=2.0, shift=(3.0, 1.0, 0.5))])
def test_retarget_follows_the_source_limbs_on_a_rolled_turned_rig(cmu_sources, kw):
    rigs = [numpy_rig(seed=1, **kw), numpy_rig(seed=2, **kw)]
    placement = retarget.make_placement(cmu_sources, rigs)
    for src, rig in zip(cmu_sources, rigs):
        pose = retarget.retarget(src, rig, placement, lock_feet=False)
        np.testing.assert_allclose(world_from_basis(rig, pose), pose.world_rot, atol=1e-6)
        P = src.positions
        for joint in ("l_hip", "l_knee", "r_shoulder", "r_elbow", "spine2"):
            child = smpl.CHAIN_CHILD[joint]
            j, c = smpl.INDEX[joint], smpl.INDEX[child]
            cos = np.sum(normalize(pose.heads[:, c] - pose.heads[:, j]) * normalize(P[:, c] - P[:, j]), axis=-1)
            assert np.degrees(np.arccos(np.clip(cos, -1, 1))).max() < 0.01, joint
        mid = 0.5 * (pose.heads[:, 1] + pose.heads[:, 2])
        np.testing.assert_allclose(mid, pose.scale.apply(0.5 * (P[:, 1] + P[:, 2])), atol=1e-9)


def test_retarget_of_the_rest_pose_onto_a_matching_rig_is_the_rest_pose():
    rig = numpy_rig(roll=True, seed=4)
    offsets = smpl.REST_OFFSETS
    T = 3
    joints = np.broadcast_to(smpl.rest_positions(), (T, 22, 3)).copy()
    src = retarget.SourcePerson(joints, np.tile([1.0, 0, 0, 0], (T, 22, 1)), np.zeros((T, 4)), offsets)
    pose = retarget.retarget(src, rig, retarget.make_placement([src, src], [rig, rig]))
    np.testing.assert_allclose(np.abs(pose.basis[..., 0]), 1.0, atol=1e-9)


def test_foot_lock_holds_planted_ankles_still(cmu_sources):
    rig = numpy_rig(seed=3)
    placement = retarget.make_placement(cmu_sources, [rig, rig])
    src = cmu_sources[0]
    free = retarget.retarget(src, rig, placement, lock_feet=False)
    locked = retarget.retarget(src, rig, placement, lock_feet=True)
    for side, ankle in (("L", "l_ankle"), ("R", "r_ankle")):
        a = smpl.INDEX[ankle]
        for s, e in foot_lock.contact_spans(src.contacts[:, smpl.CONTACT_COLUMNS[side][0]] > 0.5):
            drift = lambda pose: np.linalg.norm(pose.heads[s:e, a] - pose.heads[s:e, a].mean(0), axis=-1).max()
            assert drift(locked) <= 0.6 * drift(free) + 1e-4, (side, s, e, drift(locked), drift(free))
    hips = lambda pose: pose.heads[:, smpl.INDEX["pelvis"], 2]
    assert (hips(free) - hips(locked)).max() <= 0.02 + 1e-9


def test_contact_spans_and_lock_targets():
    mask = np.array([0, 1, 1, 1, 0, 0, 1, 0, 1, 1], bool)
    assert foot_lock.contact_spans(mask) == [(1, 4), (8, 10)]
    free = np.cumsum(np.ones((10, 3)), axis=0)
    goal, weight = foot_lock.lock_targets(free, mask, blend=2)
    np.testing.assert_allclose(goal[1:4], np.broadcast_to(free[1:4].mean(0), (3, 3)))
    assert weight[2] == 1.0 and 1.0 > weight[4] > weight[5] > 0 and 0 < weight[6] < weight[7] < 1.0
    np.testing.assert_allclose(goal[4] - free[4], weight[4] * (goal[3] - free[3]))


def test_two_bone_ik_reaches_the_goal_and_keeps_lengths():
    T = 50
    hip = rng.normal(size=(T, 3))
    knee = hip + normalize(rng.normal(size=(T, 3))) * 0.45
    ankle = knee + normalize(rng.normal(size=(T, 3))) * 0.42
    goal = hip + normalize(rng.normal(size=(T, 3))) * rng.uniform(0.1, 0.8, (T, 1))
    d_thigh, d_shin = foot_lock.two_bone_ik(hip, knee, ankle, goal)
    new_knee = hip + np.einsum("tij,tj->ti", d_thigh, knee - hip)
    new_ankle = new_knee + np.einsum("tij,tj->ti", d_shin, ankle - knee)
    np.testing.assert_allclose(new_ankle, goal, atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(new_knee - hip, axis=-1), 0.45, atol=1e-9)


def test_hip_drop_is_capped_and_smooth():
    hips = np.zeros((1, 20, 3))
    goals = np.tile([0.0, 0.0, -1.2], (1, 20, 1))
    weights = np.zeros((1, 20))
    weights[0, 8:12] = 1
    drop = foot_lock.hip_drop(hips, goals, np.ones((1, 20)), weights, most=0.05)
    assert drop.max() <= 0.05 + 1e-12 and drop[0] == 0 and drop[10] > 0


def test_take_labels_ranges_and_splicing():
    assert takes.take_label("wave", {"wave", "wave take 2"}) == "wave take 3"
    assert takes.interaction_range(30, 11, first_frame=1, n_frames=61) == (10, 30)
    assert takes.interaction_range(-5, 100, first_frame=1, n_frames=61) == (0, 61)
    with pytest.raises(ValueError, match="outside"):
        takes.interaction_range(100, 120, first_frame=1, n_frames=61)
    old, new = normalize(rng.normal(size=(40, 4))), normalize(rng.normal(size=(40, 4)))
    out = takes.splice(old, new, 10, 20, quaternion=True)
    np.testing.assert_array_equal(out[:10], old[:10])
    np.testing.assert_array_equal(out[20:], old[20:])
    np.testing.assert_allclose(np.abs(np.sum(out[14] * new[14])), 1.0)
    assert len(takes.short("x" * 100)) == takes.MAX_LABEL


def test_abi_check_names_both_pythons(tmp_path):
    assert abi.built_for("_hitmm.cpython-311-x86_64-linux-gnu.so") == (3, 11)
    assert abi.built_for("_hitmm.so") is None
    (tmp_path / "_hitmm.cpython-311-x86_64-linux-gnu.so").write_bytes(b"")
    assert abi.mismatch_message(str(tmp_path), (3, 11, 2)) is None
    message = abi.mismatch_message(str(tmp_path), (3, 10, 1), "/opt/blender/python/bin/python3.10")
    assert "3.11" in message and "3.10" in message and "/opt/blender/python/bin/python3.10" in message
    assert "no native module" in abi.mismatch_message(str(tmp_path / "nothing"), (3, 11))


def test_job_reports_progress_cancels_and_hands_errors_back():
    seen = []

    def work(progress):
        for i in range(100):
            if progress(i / 100, "sampling") is False:
                raise RuntimeError("cancelled")
            seen.append(i)
            time.sleep(0.001)
        return "done"
    finished = jobs.Job(work, "Generating").run()
    assert finished.result == "done" and finished.text == "Generating: sampling 99%"
    job = jobs.Job(work).start()
    job.cancel()
    assert job.wait(5) and job.cancelled and isinstance(job.error, RuntimeError)
    assert job.text.endswith(" (cancelling)")


def test_make_zip_carries_the_package_the_native_module_and_the_model(tmp_path):
    python_dir = tmp_path / "python"
    (python_dir / "hitmm").mkdir(parents=True)
    (python_dir / "hitmm" / "__init__.py").write_text("")
    (python_dir / "hitmm" / "_hitmm.cpython-311-x86_64-linux-gnu.so").write_bytes(b"\0")
    model = tmp_path / "model"
    model.mkdir()
    (model / "config.json").write_text("{}")
    out = tmp_path / "dist" / "hitmm_addon.zip"
    make_zip.main([str(python_dir), str(model), str(out)])
    names = zipfile.ZipFile(out).namelist()
    for must in ("hitmm_addon/__init__.py", "hitmm_addon/rigmath/retarget.py", "hitmm_addon/hitmm/__init__.py",
                 "hitmm_addon/hitmm/_hitmm.cpython-311-x86_64-linux-gnu.so", "hitmm_addon/model/config.json"):
        assert must in names, must
    assert not any("__pycache__" in n for n in names)
    (python_dir / "hitmm" / "_hitmm.cpython-311-x86_64-linux-gnu.so").unlink()
    with pytest.raises(SystemExit, match="native module"):
        make_zip.main([str(python_dir), "", str(out)])
