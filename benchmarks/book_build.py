"""The book's own work, timed: every study sweep from an empty cache, the Lyapunov verdict, the step.

Reports, in one run on this machine:

* ``sweeps``: for every sweep the study chapters run (:mod:`rotorlab.figures.booktables`:
  Study 1's four, Study 2's eight, the six of Studies 3-5 and Study 5's three extra), the
  wall time from an empty cache (a temporary ``ROTORLAB_CACHE_DIR``; both cores, as the book's
  build runs them), the sum of the per-value compute times (one core each,
  ``Bifurcation.compute_seconds``), the values and how many were extended (run on because
  still settling) and by how many revolutions in all;
* ``lyapunov``: at a chaotic point (Table 3's rotor, 1500 rad/s, H = 0; 300 revolutions, 200
  discarded) the time of ``simulate`` and of ``classify_response(..., lyapunov=True)`` on its
  response, as medians of interleaved repeats, and their ratio (the target is at most 1.5), in wall
  time and in the process's CPU time (the CPU ratio holds on a busy machine, the wall ratio does not);
  and the same verdict with the readable reference estimator (``estimator="reference"``),
  one revolution per ``simulate`` call, as the baseline of that ratio;
* ``step``: microseconds per Newmark step of the compiled kernel, and its speed-up over the
  dense-numba baseline of ``benchmarks/newmark.py``, measured in the same run.

It is not a test and has no thresholds. Usage::

    python benchmarks/book_build.py [--only study1,study2,study3,study5] [--no-sweeps] [--json out.json]

The sweeps take minutes (all of them: about the cold cost of ``make test``'s study chapters).
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
sys.path.insert(0, str(ROOT / "benchmarks"))

import numpy as np  # noqa: E402

import rotorlab as rl  # noqa: E402
import rotorlab.chaos as chaos  # noqa: E402
from rotorlab.figures import booktables as bt  # noqa: E402

STUDIES = {"study1": bt.study1_sweeps, "study2": bt.study2_sweeps, "study3": bt.study3_sweeps,
           "study5": bt.study5_extra_sweeps}


def _rows(name, sweeps, seconds):
    rows = []
    for key, bif in sweeps.items():
        counts = bif.settling_counts()
        rows.append({"study": name, "sweep": str(key), "values": int(bif.values.size),
                     "wall_seconds": None if seconds is None else round(seconds[key], 2),
                     "compute_seconds": round(float(np.sum(bif.compute_seconds)), 2),
                     "extended": counts["extended"],
                     "extra_revolutions": int(sum(m.extension for m in bif.motions[bif.parts[0]]))})
    return rows


def sweep_report(names):
    rows = []
    with tempfile.TemporaryDirectory(prefix="rotorlab-cold-") as empty:
        old = os.environ.get("ROTORLAB_CACHE_DIR")
        os.environ["ROTORLAB_CACHE_DIR"] = empty          # an empty cache: every sweep is computed
        try:
            for name in names:
                tic = time.perf_counter()
                out = STUDIES[name]()
                if name == "study5":                       # ({H: Bifurcation}, Bifurcation): no per-sweep times
                    alt, stated = out
                    sweeps = {**{("n_balls 1000 rad/s", H): b for H, b in alt.items()},
                              ("n_balls 50 um", 0.0): stated}
                    rows += _rows(name, sweeps, None)
                else:
                    rows += _rows(name, *out)
                print(f"{name}: {time.perf_counter() - tic:.1f} s", flush=True)
        finally:
            if old is None:
                os.environ.pop("ROTORLAB_CACHE_DIR")
            else:
                os.environ["ROTORLAB_CACHE_DIR"] = old
    return rows


def lyapunov_report(repeats=15):
    rotor = rl.paper_rotor("table3")
    kw = dict(revolutions=300, discard=200)
    resp = rl.simulate(rotor, 1500.0, H=0.0, **kw)
    rl.classify_response(resp, "disc1", lyapunov=True)                 # compile, warm up
    sim, cls, ref, sim_cpu, cls_cpu = [], [], [], [], []
    for _ in range(repeats):                                             # interleaved
        tic, cpu = time.perf_counter(), time.process_time()
        resp = rl.simulate(rotor, 1500.0, H=0.0, **kw)
        sim.append(time.perf_counter() - tic)
        sim_cpu.append(time.process_time() - cpu)
        tic, cpu = time.perf_counter(), time.process_time()
        motion = rl.classify_response(resp, "disc1", lyapunov=True)
        cls.append(time.perf_counter() - tic)
        cls_cpu.append(time.process_time() - cpu)

    def reference(resp_):
        n2 = 2 * resp_.rotor.n_dof
        e = np.stack([np.ones(n2), np.where(np.arange(n2) % 2 == 0, 1.0, -1.0)])
        return rl.rotor_lyapunov(resp_.operating_point, revolutions=100, discard=1, initial_state=resp_.final_state,
                                 align=rl.classify_rotor.LYAPUNOV_ALIGN, direction=e, estimator="reference")

    for _ in range(max(1, repeats // 2)):
        tic = time.perf_counter()
        slow = rl.classify_response(resp, "disc1", lyapunov=reference)
        ref.append(time.perf_counter() - tic)
    s, c, r = statistics.median(sim), statistics.median(cls), statistics.median(ref)
    s_cpu, c_cpu = statistics.median(sim_cpu), statistics.median(cls_cpu)
    return {"simulate_seconds": round(s, 4), "classify_lyapunov_seconds": round(c, 4),
            "ratio_classify_to_simulate": round(c / s, 2),
            # the same ratio in CPU time of this process, which other work on the machine barely moves
            "ratio_classify_to_simulate_cpu": round(c_cpu / s_cpu, 2), "reference_classify_seconds": round(r, 4),
            "reference_ratio_to_simulate": round(r / s, 2), "kind": str(motion.kind),
            "exponent_per_rev": round(motion.lyapunov, 5), "error_per_rev": round(motion.lyapunov_error, 5),
            "reference_exponent_per_rev": round(slow.lyapunov, 5)}


def step_report():
    import newmark as bench                      # benchmarks/newmark.py
    from rotorlab.newmark_fast import newmark_fast

    rotor, eom, q0, v0, dt = bench.setup()
    fast, best = bench.per_step(newmark_fast, eom, q0, v0, dt, 100, 7)
    dense = bench.dense_per_step(eom, q0, v0, dt, 20, 3)
    return {"us_per_step_fast": round(fast, 4), "us_per_step_fast_best": round(best, 4),
            "us_per_step_dense_numba": round(dense, 4), "speedup_vs_dense_numba": round(dense / fast, 1)}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", default=",".join(STUDIES), help="comma-separated: " + ",".join(STUDIES))
    parser.add_argument("--no-sweeps", action="store_true", help="skip the cold sweeps")
    parser.add_argument("--json", help="write the report here")
    args = parser.parse_args(argv)
    report = {"load_average_1min": os.getloadavg()[0], "cores": os.cpu_count()}
    report["step"] = step_report()
    print("step:", report["step"], flush=True)
    report["lyapunov"] = lyapunov_report()
    print("lyapunov:", report["lyapunov"], flush=True)
    if not args.no_sweeps:
        names = [n for n in args.only.split(",") if n]
        unknown = set(names) - set(STUDIES)
        if unknown:
            parser.error(f"--only takes {', '.join(STUDIES)}; got {sorted(unknown)}")
        report["sweeps"] = sweep_report(names)
        for row in report["sweeps"]:
            print(row)
        total = sum(r["compute_seconds"] for r in report["sweeps"])
        report["sweeps_compute_seconds_total"] = round(total, 1)
        print(f"all sweeps: {total:.0f} s of compute (one core each)")
    report["load_average_1min_end"] = os.getloadavg()[0]
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
