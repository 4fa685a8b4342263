"""Export time of a 4-second interaction: `hitmm export` end to end (Blender's start, the two
characters built and keyed, Blender's exporters) for FBX, binary glTF and both, beside a bare
headless Blender start, median of REPEATS; the exporters' own seconds as the script reports them.

    /usr/bin/python3 bench/export.py [--cli build/hitmm] [--repeats 3]

Generates the interaction with `hitmm generate --seconds 4 --seed 1` (the bundled model), prints
a table and writes bench/results/export.json."""
import argparse
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
TEXT = "one person waves, the other waves back"


def timed(cmd):
    start = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"bench/export.py: {' '.join(cmd)} failed ({done.returncode}):\n{done.stderr[-2000:]}")
    return seconds, done.stdout


def exporter_seconds(stdout):
    """{'.fbx' | '.glb': seconds} and the build-and-key seconds from hitmm export's summary."""
    files = {os.path.splitext(m.group(1))[1]: float(m.group(2))
             for m in re.finditer(r"wrote (\S+) \(\d+ bytes, ([\d.]+) s\)", stdout)}
    built = re.search(r"built and keyed in ([\d.]+) s", stdout)
    return files, float(built.group(1)) if built else None


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            return next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        return platform.machine()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cli", default=os.path.join(ROOT, "build", "hitmm"))
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args()
    blender = shutil.which("blender")
    if blender is None:
        raise SystemExit("bench/export.py: blender is not on PATH")
    work = tempfile.mkdtemp(prefix="hitmm_bench_export_")
    inter = os.path.join(work, "wave.json")
    timed([args.cli, "generate", "--text", TEXT, "--seconds", "4", "--seed", "1", "--out", inter])
    cases = {
        "blender_start": [blender, "-b", "--factory-startup", "--python-expr", "pass"],
        "fbx": [args.cli, "export", "--in", inter, "--fbx", os.path.join(work, "a.fbx")],
        "glb": [args.cli, "export", "--in", inter, "--glb", os.path.join(work, "a.glb")],
        "fbx_and_glb": [args.cli, "export", "--in", inter, "--fbx", os.path.join(work, "b.fbx"),
                        "--glb", os.path.join(work, "b.glb")],
    }
    runs = {name: [] for name in cases}
    inside = {name: [] for name in cases}
    for _ in range(args.repeats):
        for name, cmd in cases.items():
            seconds, out = timed(cmd)
            runs[name].append(seconds)
            inside[name].append(exporter_seconds(out))
    median = {name: statistics.median(v) for name, v in runs.items()}
    both_files, both_built = zip(*inside["fbx_and_glb"])
    result = {
        "what": "hitmm export of a 4 s interaction (120 frames, two built characters with skins), wall time "
                "of the whole command, median of repeats",
        "command": "/usr/bin/python3 bench/export.py --repeats %d" % args.repeats,
        "interaction": f"hitmm generate --text '{TEXT}' --seconds 4 --seed 1",
        "median_s": median,
        "inside_blender_median_s": {
            "build_and_key": statistics.median(both_built),
            "fbx_exporter": statistics.median(f[".fbx"] for f in both_files),
            "glb_exporter": statistics.median(f[".glb"] for f in both_files),
        },
        "sizes_bytes": {os.path.basename(f): os.path.getsize(os.path.join(work, f))
                        for f in ("b.fbx", "b.glb")},
        "runs_s": runs,
        "machine": {"cpu": cpu_name(), "cores": os.cpu_count(),
                    "load_average": os.getloadavg()[0]},
    }
    print(f"{'case':<14} {'median s':>9}")
    for name, s in median.items():
        print(f"{name:<14} {s:9.2f}")
    for name, s in result["inside_blender_median_s"].items():
        print(f"  inside Blender, {name}: {s:.2f} s")
    out = os.path.join(ROOT, "bench", "results", "export.json")
    with open(out + ".part", "w") as f:
        json.dump(result, f, indent=2)
    os.replace(out + ".part", out)
    shutil.rmtree(work)
    print(f"wrote {out}")


main()
