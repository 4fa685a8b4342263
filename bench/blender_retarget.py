"""Retarget + keyframe two characters x 300 frames onto Rigify metarigs with the HiTMM add-on,
beside two baselines measured in the same run on the same rigs and motion:
  keyframe_insert   the add-on's solved pose written bone by bone, frame by frame, with
                    PoseBone.keyframe_insert (how many scripts key);
  constraint bake   a source armature carrying the motion, Copy Rotation / Copy Location
                    constraints on the metarig's mapped bones and bpy.ops.nla.bake with visual
                    keying (how constraint-based retargeters work; timing only, no rest alignment).

    blender -b --factory-startup --python bench/blender_retarget.py

Prints a table and writes bench/results/blender_retarget.json. PYTHONPATH must reach the hitmm
package (build/python) and HITMM_TEST_DATA_DIR the data folder (default: data/)."""
import json
import os
import platform
import sys
import time

import addon_utils
import bpy
import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
FRAMES = 300
REPEATS = 5


def enable():
    sys.path.insert(0, os.path.join(ROOT, "blender_addon"))
    addon_utils.enable("hitmm_addon", default_set=True, handle_error=None)
    addon_utils.enable("rigify", default_set=True, handle_error=None)
    return {n: sys.modules[f"hitmm_addon.{n}"] for n in ("scene_takes", "keyframes", "characters", "rig_data")}


def long_interaction():
    """The CMU pair played forwards and backwards up to FRAMES frames."""
    import hitmm
    data = os.environ.get("HITMM_TEST_DATA_DIR", os.path.join(ROOT, "data"))
    cmu = hitmm.convert_pair(os.path.join(data, "cmu", "20_07.bvh"), os.path.join(data, "cmu", "21_07.bvh"),
                             text="soldiers march (bench)")
    n = cmu.n_frames
    order = np.array([t % (2 * n - 2) for t in range(FRAMES)])
    order = np.where(order < n, order, 2 * n - 2 - order)
    pick = lambda a: np.ascontiguousarray(np.asarray(a)[:, order])
    return hitmm.Interaction(pick(cmu.joints), cmu.text, 0, cmu.fps, pick(cmu.rotations), pick(cmu.contacts))


def clean():
    scene = bpy.context.scene
    for coll in (bpy.data.objects, bpy.data.actions, bpy.data.armatures, bpy.data.meshes, bpy.data.texts):
        for item in list(coll):
            coll.remove(item)
    scene.hitmm.takes.clear()
    return scene


def metarigs(m, scene):
    rigs = m["characters"].create_pair(bpy.context, 'RIGIFY')
    scene.hitmm.person1, scene.hitmm.person2 = rigs
    return rigs


def timed(fn):
    t = time.perf_counter()
    out = fn()
    return time.perf_counter() - t, out


def bench_addon(m, inter):
    scene = clean()
    metarigs(m, scene)
    t_total, take = timed(lambda: m["scene_takes"].add_generated(scene, inter))
    t_solve, _ = timed(lambda: m["scene_takes"].solve(scene, inter))
    keys = sum(len(fc.keyframe_points) for name in (take.action1, take.action2) for fc in bpy.data.actions[name].fcurves)
    return {"total_s": t_total, "solve_s": t_solve, "keys": keys}


def bench_keyframe_insert(m, inter):
    scene = clean()
    metarigs(m, scene)
    solved = m["scene_takes"].solve(scene, inter)
    t0 = time.perf_counter()
    keys = 0
    for _, obj, rig, pose in solved:
        obj.animation_data_create()
        obj.animation_data.action = bpy.data.actions.new("keyframe_insert " + obj.name)
        bones = [(obj.pose.bones[rig.names[b]], b) for b in pose.mapped]
        root = obj.pose.bones[rig.names[pose.root]]
        for pb, _ in bones:
            pb.rotation_mode = 'QUATERNION'
        for t in range(inter.n_frames):
            f = scene.frame_start + t
            for pb, b in bones:
                pb.rotation_quaternion = pose.basis[t, b]
                pb.keyframe_insert("rotation_quaternion", frame=f)
                keys += 4
            root.location = pose.root_location[t]
            root.keyframe_insert("location", frame=f)
            keys += 3
    return {"total_s": time.perf_counter() - t0, "keys": keys}


def bench_constraint_bake(m, inter):
    """Source: the add-on's SMPL armatures keyed with the motion (not timed). Timed: adding the
    constraints and baking both metarigs with visual keying."""
    scene = clean()
    sources = m["characters"].create_pair(bpy.context, 'SMPL')
    for o in list(bpy.data.objects):
        if o.type == 'MESH':
            bpy.data.objects.remove(o)
    scene.hitmm.person1, scene.hitmm.person2 = sources
    m["scene_takes"].add_generated(scene, inter)
    targets = metarigs(m, scene)
    t0 = time.perf_counter()
    keys = 0
    for src, dst in zip(sources, targets):
        mapping = m["rig_data"].mapping_of(dst)
        for joint, bone in mapping.items():
            pb = dst.pose.bones[bone]
            c = pb.constraints.new('COPY_ROTATION')
            c.target, c.subtarget = src, joint
            if joint == "pelvis":
                c = pb.constraints.new('COPY_LOCATION')
                c.target, c.subtarget = src, joint
        bpy.ops.object.mode_set(mode='OBJECT')
        for o in scene.objects:
            o.select_set(False)
        dst.select_set(True)
        bpy.context.view_layer.objects.active = dst
        bpy.ops.object.mode_set(mode='POSE')
        for b in dst.data.bones:
            b.select = b.name in mapping.values()
        bpy.ops.nla.bake(frame_start=scene.frame_start, frame_end=scene.frame_start + inter.n_frames - 1,
                         only_selected=True, visual_keying=True, clear_constraints=True, bake_types={'POSE'})
        bpy.ops.object.mode_set(mode='OBJECT')
        keys += sum(len(fc.keyframe_points) for fc in dst.animation_data.action.fcurves)
    return {"total_s": time.perf_counter() - t0, "keys": keys}


def machine():
    cpu = platform.processor()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "os": platform.platform(), "blender": bpy.app.version_string,
            "python": platform.python_version(), "numpy": np.__version__,
            "load_average": os.getloadavg()[0] if hasattr(os, "getloadavg") else None}


def median(runs):
    return {k: float(np.median([r[k] for r in runs])) for k in runs[0]}


def main():
    m = enable()
    inter = long_interaction()
    results = {"addon": [], "keyframe_insert": [], "constraint_bake": []}
    for _ in range(REPEATS):
        results["addon"].append(bench_addon(m, inter))
        results["keyframe_insert"].append(bench_keyframe_insert(m, inter))
        results["constraint_bake"].append(bench_constraint_bake(m, inter))
    out = {
        "what": "retarget + keyframe 2 characters x %d frames onto Rigify human metarigs (22 mapped bones each)" % FRAMES,
        "repeats": REPEATS, "median_of_repeats": {k: median(v) for k, v in results.items()}, "runs": results,
        "machine": machine(),
    }
    a, k, c = (out["median_of_repeats"][n] for n in ("addon", "keyframe_insert", "constraint_bake"))
    print(f"median of {REPEATS} runs; load average {out['machine']['load_average']:.1f} on {out['machine']['cores']} cores")
    print(f"{'method':<44}{'seconds':>10}{'keys':>9}")
    print(f"{'add-on: solve + write (foreach_set) + store':<44}{a['total_s']:>10.3f}{a['keys']:>9.0f}")
    print(f"{'  of which the solve (numpy)':<44}{a['solve_s']:>10.3f}")
    print(f"{'keyframe_insert of the same pose':<44}{k['total_s']:>10.3f}{k['keys']:>9.0f}")
    print(f"{'constraints + nla.bake(visual_keying)':<44}{c['total_s']:>10.3f}{c['keys']:>9.0f}")
    path = os.path.join(ROOT, "bench", "results", "blender_retarget.json")
    with open(path, "w") as f:
        json.dump(out, f, indent=2)
    print(f"wrote {path}")


main()
