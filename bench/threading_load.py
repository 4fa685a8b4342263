"""In-process generation under ordinary conditions, with no threading variable set: a 4 s
interaction from hitmm.load().generate() on an idle machine, with one busy process beside it, and
four (and eight) Python threads calling generate on one model against the same calls in
sequence; in a plain Python and inside Blender.

    /usr/bin/python3 bench/threading_load.py [--repeats 5] [--no-blender]

Each case runs in a fresh interpreter whose environment has OMP_*, GOMP_*, OPENBLAS_* and
HITMM_NUM_THREADS removed. Prints a table and writes bench/results/threading.json and .md.
PYTHONPATH must reach the hitmm package (build/python)."""
import argparse
import json
import os
import platform
import shutil
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))

# Runs in the measured interpreter: prints one JSON line of timings.
CASE = r'''
import json, sys, threading, time
import hitmm
repeats, callers = int(sys.argv[-2]), int(sys.argv[-1])
model = hitmm.load()
kw = dict(seconds=4.0, iterations=12)
model.generate("two people shake hands", seed=99, **kw)  # warm-up: first-call allocations
def one(seed):
    t0 = time.perf_counter()
    model.generate("two people shake hands", seed=seed, **kw)
    return time.perf_counter() - t0
single = sorted(one(s) for s in range(repeats))[repeats // 2]
out = {"single_s": single, "threads": hitmm.num_threads()}
if callers > 1:
    t0 = time.perf_counter()
    for s in range(callers):
        one(s)
    out["sequential_s"] = time.perf_counter() - t0
    ts = [threading.Thread(target=one, args=(s,)) for s in range(callers)]
    t0 = time.perf_counter()
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    out["concurrent_s"] = time.perf_counter() - t0
print("RESULT " + json.dumps(out), flush=True)
'''

BEFORE = """Each model call runs on one intra-op thread unless a count is pinned, and as many calls
at once as there are cores (core/compute_session.h); more callers wait their turn. Before
(libtorch's team of one thread per core for every call), on this machine: a 4 s interaction took
0.16 s idle with two threads and 1.1 s (7x) with one busy process beside it, against 0.135 s on one
thread; issue 26 measured four concurrent callers at 5.4 s against 0.35 s in sequence, stacks
spinning in OpenBLAS's exec_blas. One thread per call was as fast as two on this 2-core machine
idle (0.17-0.20 s against 0.16-0.18 s, within the noise of runs), and it makes the result of a seed
independent of the load; pin more (`hitmm.set_num_threads`, `HITMM_NUM_THREADS`, `--threads`)
on a machine with cores to spare.
"""

CLEARED = ("OMP_", "GOMP_", "OPENBLAS_", "KMP_", "MKL_")


def clean_env():
    env = {k: v for k, v in os.environ.items() if not k.startswith(CLEARED) and k != "HITMM_NUM_THREADS"}
    env["PYTHONPATH"] = os.environ.get("PYTHONPATH", os.path.join(ROOT, "build", "python"))
    return env


def run_case(where, repeats, callers, busy):
    script = os.path.join("/tmp", f"hitmm_threading_case_{os.getpid()}.py")
    with open(script, "w") as f:
        f.write(CASE)
    if where == "python":
        argv = ["/usr/bin/python3", script, str(repeats), str(callers)]
    else:
        argv = ["blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python", script, "--",
                str(repeats), str(callers)]
    spinner = subprocess.Popen(["/usr/bin/python3", "-c", "while True: pass"]) if busy else None
    try:
        run = subprocess.run(argv, env=clean_env(), capture_output=True, text=True, timeout=1800)
    finally:
        if spinner:
            spinner.kill()
            spinner.wait()
    line = next((l for l in run.stdout.splitlines() if l.startswith("RESULT ")), None)
    if line is None:
        raise SystemExit(f"{where} case failed:\n{run.stdout[-2000:]}\n{run.stderr[-2000:]}")
    return json.loads(line[len("RESULT "):])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--no-blender", action="store_true")
    args = ap.parse_args()
    places = ["python"] + ([] if args.no_blender or not shutil.which("blender") else ["blender"])
    rows = []
    for where in places:
        idle = run_case(where, args.repeats, 4, busy=False)
        busy = run_case(where, args.repeats, 1, busy=True)
        eight = run_case(where, 2, 8, busy=False)
        rows.append({"where": where, "threads": idle["threads"], "idle_s": idle["single_s"],
                     "busy_core_s": busy["single_s"], "busy_ratio": busy["single_s"] / idle["single_s"],
                     "four_sequential_s": idle["sequential_s"], "four_concurrent_s": idle["concurrent_s"],
                     "four_ratio": idle["concurrent_s"] / idle["sequential_s"],
                     "eight_sequential_s": eight["sequential_s"], "eight_concurrent_s": eight["concurrent_s"],
                     "eight_ratio": eight["concurrent_s"] / eight["sequential_s"]})
    lines = ["| where | threads | idle (s) | one busy core beside (s) | ratio (bar 1.5) | 4 callers: sequence / concurrent (s) | ratio (bar 1.2) | 8 callers: sequence / concurrent (s) | ratio |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['where']} | {r['threads']} | {r['idle_s']:.3f} | {r['busy_core_s']:.3f} | {r['busy_ratio']:.2f} | "
                     f"{r['four_sequential_s']:.2f} / {r['four_concurrent_s']:.2f} | {r['four_ratio']:.2f} | "
                     f"{r['eight_sequential_s']:.2f} / {r['eight_concurrent_s']:.2f} | {r['eight_ratio']:.2f} |")
    table = "\n".join(lines)
    print(table)
    machine = f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores"
    result = {"machine": machine, "date": time.strftime("%Y-%m-%d"), "rows": rows,
              "command": "/usr/bin/python3 bench/threading_load.py"}
    os.makedirs(os.path.join(ROOT, "bench", "results"), exist_ok=True)
    with open(os.path.join(ROOT, "bench", "results", "threading.json"), "w") as f:
        json.dump(result, f, indent=2)
    with open(os.path.join(ROOT, "bench", "results", "threading.md"), "w") as f:
        f.write(f"# In-process generation under load ({result['date']}, {machine})\n\n"
                "`/usr/bin/python3 bench/threading_load.py`: a 4 s interaction (12 iterations) from "
                "`hitmm.load().generate()`, median of the repeats, no OMP_/GOMP_/OPENBLAS_ variable set; "
                "the busy core is a `python3 -c 'while True: pass'` beside it.\n\n" + table + "\n\n" + BEFORE)


if __name__ == "__main__":
    main()
