"""Edits whose text needs the persons to stand elsewhere (docs/generation.md, "Where an edit's text
needs the persons to stand"): on the README's main job (the bundled model's "one person waves, the
other waves back", seed 0, the persons about 3.3 m apart), each edit below for seeds 0-5, with the
approach (the default) and with --no-approach. Per row: the contact's closest distance (median over
seeds) and how many seeds touch (within 5 cm of the surface: person 2's wrist 20 cm from person 1's
chest joint for a push, wrists 5 cm apart for a handshake, chest joints 46 cm apart for a hug:
10 cm for trunks), person 2's foot sliding in the region (cm/frame on frames its feet are flagged
planted, as `hitmm eval` measures it) and its pelvis travel, warnings, and the seconds an edit
takes here.

    PYTHONPATH=build/python /usr/bin/python3 bench/edit_approach.py

Writes bench/results/edit_approach.json and .md."""
import json
import os
import statistics
import time
import warnings

import numpy as np

import hitmm

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
SEEDS = range(6)
L_WRIST, R_WRIST, SPINE3 = 20, 21, 9
FEET = (7, 10, 8, 11)  # l_ankle, l_foot, r_ankle, r_foot: the order of an interaction's contact flags

# (text, persons, first frame, last frame or None for the end, contact kind)
CASES = [
    ("the second person pushes the first", "both", 30, None, "push"),
    ("the second person pushes the first", "second", 30, None, "push"),
    ("the second person pushes the first", "second", 0, None, "push"),
    ("the second person pushes the first", "second", 30, 70, "push"),
    ("two people shake hands", "both", 30, None, "handshake"),
    ("two people hug", "both", 60, None, "hug"),
]
TOUCH = {"push": 0.20, "handshake": 0.05, "hug": 0.46}


def contact_distance(j, kind, a, b):
    """The closest the kind's joints come inside frames [a, b) of joints [2, T, 22, 3]."""
    if kind == "push":
        return min(np.linalg.norm(j[1, a:b, w] - j[0, a:b, SPINE3], axis=-1).min() for w in (L_WRIST, R_WRIST))
    if kind == "handshake":
        return min(np.linalg.norm(j[0, a:b, x] - j[1, a:b, y], axis=-1).min()
                   for x in (L_WRIST, R_WRIST) for y in (L_WRIST, R_WRIST))
    return np.linalg.norm(j[0, a:b, SPINE3] - j[1, a:b, SPINE3], axis=-1).min()


def slide(j, contacts, p, a, b):
    """Person p's feet in [a, b): the mean horizontal speed (cm/frame) of l_ankle, l_foot, r_ankle,
    r_foot on frames their contact flag is set (as hitmm eval's foot sliding), and the pelvis travel (m)."""
    speeds = []
    for flag, joint in enumerate(FEET):
        for t in range(a, b - 1):
            if contacts[p, t, flag]:
                d = j[p, t + 1, joint] - j[p, t, joint]
                speeds.append(100.0 * float(np.hypot(d[0], d[2])))
    d = j[p, b - 1, 0] - j[p, a, 0]
    return (statistics.fmean(speeds) if speeds else 0.0), float(np.hypot(d[0], d[2]))


def main():
    model = hitmm.load()
    source = model.generate("one person waves, the other waves back", seed=0)
    src = np.asarray(source.joints)
    T = src.shape[1]
    rows = []
    for text, persons, a, end, kind in CASES:
        b = T if end is None else end
        for approach in (True, False):
            dist, slid, travel, notes, seconds = [], [], [], 0, []
            for seed in SEEDS:
                with warnings.catch_warnings(record=True) as caught:
                    warnings.simplefilter("always")
                    start = time.perf_counter()
                    e = model.edit(source, text, a, b, persons=persons, seed=seed, approach=approach)
                    seconds.append(time.perf_counter() - start)
                notes += sum("walking up" in str(w.message) or "too short" in str(w.message) for w in caught)
                j, c = np.asarray(e.joints), np.asarray(e.contacts)
                dist.append(float(contact_distance(j, kind, a, b)))
                s, tr = slide(j, c, 1, a, b)
                slid.append(s)
                travel.append(tr)
            rows.append({"text": text, "persons": persons, "frames": [a, b], "approach": approach,
                         "contact_m_median": statistics.median(dist), "touching": sum(d <= TOUCH[kind] for d in dist),
                         "seeds": len(SEEDS), "foot_slide_cm_median": statistics.median(slid),
                         "travel_m_median": statistics.median(travel), "warnings": notes,
                         "seconds_median": statistics.median(seconds),
                         "source_contact_m": float(contact_distance(src, kind, a, b))})
    lines = ["| edit of the main job's wave | frames | approach | contact, closest (median; source) | touching (seeds) "
             "| person 2: foot sliding (cm/frame) / pelvis travel (m) | warnings | s per edit |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| \"{r['text']}\", {r['persons']} | {r['frames'][0]}-{r['frames'][1]} | "
                     f"{'on' if r['approach'] else 'off'} | {r['contact_m_median']:.2f} m ({r['source_contact_m']:.2f}) | "
                     f"{r['touching']}/{r['seeds']} | {r['foot_slide_cm_median']:.3f} / {r['travel_m_median']:.2f} | "
                     f"{r['warnings']} | {r['seconds_median']:.2f} |")
    table = "\n".join(lines)
    print(table)
    out = os.path.join(ROOT, "bench", "results")
    with open(os.path.join(out, "edit_approach.json.tmp"), "w") as f:
        json.dump({"frames": T, "rows": rows}, f, indent=1)
    os.replace(os.path.join(out, "edit_approach.json.tmp"), os.path.join(out, "edit_approach.json"))
    with open(os.path.join(out, "edit_approach.md.tmp"), "w") as f:
        f.write("# Edits that walk up first\n\n`PYTHONPATH=build/python /usr/bin/python3 bench/edit_approach.py` "
                f"(bundled model, the main job's wave: {T} frames, seeds 0-5; this 2-core CPU).\n\n" + table + "\n")
    os.replace(os.path.join(out, "edit_approach.md.tmp"), os.path.join(out, "edit_approach.md"))


if __name__ == "__main__":
    main()
