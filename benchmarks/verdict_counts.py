"""Verdict counts of the study chapters' sweeps, for comparing two versions of the classifier.

Runs the sweeps of book/study1_global.ipynb, study2_load_factor.ipynb and
study3_bearing_parameters.ipynb with the settings those chapters use (read from them by
hand; n_jobs is the only change, and it does not change the result), and writes, per
sweep, the count of each motion label, the values that needed a longer run
(``MotionClass.extension > 0``) and those that ended ``"unsettled"``, as JSON.

Usage (for the "before" counts, import an older rotorlab first: the editable install's
finder comes before ``PYTHONPATH``, so remove it from ``sys.meta_path``)::

    python benchmarks/verdict_counts.py OUT.json [--studies 1,2,3,a] [--n-jobs 1]
    python benchmarks/verdict_counts.py --compare BEFORE.json AFTER.json [AFTER2.json ...]

``--studies a`` adds the sweeps only the audit appendix runs (book/audit.ipynb: Studies 3 and 5 at
50 µm, and the resonance sweeps at H = 1 and 1.5), with the settings of
:mod:`rotorlab.figures.booktables`, which defines them.

``--compare`` prints a Markdown table: per sweep, each label's count before -> after, the
values whose label changed, those that ran longer, those that ended unsettled.
"""
from __future__ import annotations

import argparse
import json
import time
from collections import Counter

import numpy as np

import rotorlab as rl

BASE = dict(revolutions=300, discard=200, steps_per_rev=256, parts=("disc1",), cache=True, progress=False)


def study1():
    speeds = np.arange(500.0, 2501.0, 25.0)
    for clearance in (5e-6, 5e-5):           # Study 1's priority: the small clearance first
        for H in (0.0, 0.4):
            yield (f"S1 speed, clearance {clearance * 1e6:g} um, H = {H:g}",
                   (rl.paper_rotor("table3", clearance=clearance), "speed", speeds), dict(H=H, lyapunov=True))
    yield ("S1 clearance 0-50 um, 1000 rad/s, H = 0",
           (rl.paper_rotor("table3"), "clearance", np.round(np.arange(0.0, 5.01e-5, 2.5e-6), 12)),
           dict(speed=1000.0, H=0.0, lyapunov=True))


def study2():
    speeds = np.arange(1000.0, 2001.0, 25.0)
    for clearance in (5e-6, 5e-5):
        for H in (0.0, 0.4, 1.0, 1.5):
            yield (f"S2 speed, clearance {clearance * 1e6:g} um, H = {H:g}",
                   (rl.paper_rotor("table3", clearance=clearance), "speed", speeds),
                   dict(H=H, lyapunov=clearance == 5e-6, chunk_size=21))


def study3():
    rotor = rl.paper_rotor("table3", clearance=5e-6)
    studies = {"contact_stiffness": (np.round(np.r_[0.1e9, np.arange(0.25e9, 8.01e9, 0.25e9)], 3), (0.0, 1.0)),
               "clearance": (np.round(np.arange(0.0, 2.001e-5, 0.625e-6), 12), (0.0, 2.0)),
               "n_balls": (np.arange(4.0, 31.0), (0.0, 1.5))}
    for name, (values, loads) in studies.items():
        for H in loads:
            yield (f"S3 {name}, 1325 rad/s, H = {H:g}", (rotor, name, values), dict(speed=1325.0, H=H, lyapunov=True))


def audit():
    from rotorlab.figures import booktables as bt

    for name, values in bt.STATED_STUDIES.items():
        for H in bt.STUDIES[name]["loads"]:
            yield (f"A {name}, 50 um, {bt.STUDY3_SPEED:g} rad/s, H = {H:g}",
                   (rl.paper_rotor("table3", clearance=bt.STATED), name, values),
                   dict(speed=bt.STUDY3_SPEED, H=H, lyapunov=True))
    for clearance in (bt.STATED, bt.SMALL):
        for H in bt.RESONANCE_LOADS:
            yield (f"A resonance, clearance {clearance * 1e6:g} um, H = {H:g}",
                   (rl.paper_rotor("table3", clearance=clearance), "speed", bt.RESONANCE_SPEEDS), dict(H=H))


LABELS = ("period-1", "period-2", "vc-quasi-periodic", "vc-quasi-periodic, period-2", "quasi-periodic",
          "chaotic", "indeterminate", "unsettled")


def compare(before_path, after_paths):
    before = json.load(open(before_path))
    after = {}
    for path in after_paths:
        after.update(json.load(open(path)))
    print("| sweep | values | labels, before -> after | changed | extended | unsettled |")
    print("|---|---|---|---|---|---|")
    for name, a in after.items():
        b = before[name]
        labels = list(LABELS) + sorted((set(b["labels"]) | set(a["labels"])) - set(LABELS))
        cells = []
        for label in labels:
            x, y = b["labels"].get(label, 0), a["labels"].get(label, 0)
            if x or y:
                cells.append(f"{label} {x} -> {y}" if x != y else f"{label} {x}")
        changed = sum(1 for p, q in zip(b["per_value"], a["per_value"]) if p[1] != q[1])
        print(f"| {name} | {a['values']} | " + "; ".join(cells) + f" | {changed} | {a['extended']} | {a['unsettled']} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out", nargs="?")
    ap.add_argument("--compare", nargs="+", metavar="JSON")
    ap.add_argument("--studies", default="1,2,3")
    ap.add_argument("--n-jobs", type=int, default=1)
    args = ap.parse_args()
    if args.compare:
        return compare(args.compare[0], args.compare[1:])
    makers = {"1": study1, "2": study2, "3": study3, "a": audit}
    out = {}
    for key in args.studies.split(","):
        for name, (rotor, parameter, values), kw in makers[key]():
            tic = time.perf_counter()
            bif = rl.bifurcation(rotor, parameter, values, n_jobs=args.n_jobs, **BASE, **kw)
            ms = bif.motion
            out[name] = {"labels": dict(Counter(m.label for m in ms)), "values": len(ms),
                         "extended": sum(1 for m in ms if getattr(m, "extension", 0) > 0),
                         "unsettled": sum(1 for m in ms if m.kind == "unsettled"),
                         "extension_revolutions": sum(getattr(m, "extension", 0) for m in ms),
                         "per_value": [[float(v), m.label, getattr(m, "extension", 0)] for v, m in zip(bif.values, ms)],
                         "seconds": time.perf_counter() - tic}
            print(name, out[name]["labels"], "extended", out[name]["extended"], "unsettled", out[name]["unsettled"],
                  f"{out[name]['seconds']:.0f} s", flush=True)
            with open(args.out, "w") as f:
                json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
