"""Live explorer latency in JupyterLab: medians against the targets, and as ratios to a baseline round trip.

Runs the live-notebook browser test (``browser_tests/test_browser.py``, which asserts no time) and
reads the timings it writes: for each of the book's live explorers, the median seconds from a
slider's release to the new figure (6 moves), the load average per core when it was measured,
and the ratio to the median of the *baseline* measured in the same run: a slider whose move sets
a label through the same widget comm and kernel, with no computation. The ratio is what the
explorer's own work (compute, data, BokehJS redraw) adds to the round trip; the seconds depend on
the machine's load as well.

Targets (release to new figure, median): 0.3 s for the model explorers, 0.5 s for the study
explorer. They are reported, never asserted: this is a benchmark, not a test. Usage::

    python benchmarks/live_latency.py [--json out.json] [--reuse]

``--reuse`` reads the last ``_build/browser_screens/live_update_seconds.json`` instead of running
the browser again (for example after ``make browser-test``).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "_build" / "browser_screens" / "live_update_seconds.json"
#: Release-to-new-figure targets, s: the model explorers, and the study explorer of Studies 1-5.
TARGET = {"model": 0.3, "study": 0.5}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="write the report here as JSON")
    parser.add_argument("--reuse", action="store_true", help="read the last browser-test timings, do not run")
    args = parser.parse_args(argv)
    if not args.reuse:
        subprocess.run([sys.executable, "-m", "pytest", str(ROOT / "browser_tests" / "test_browser.py"), "-q",
                        "-s", "-p", "no:cacheprovider", "-k", "live_explorer_updates"],
                       cwd=ROOT, check=True, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    results = json.loads(RESULTS.read_text())
    base = results["baseline"]["median_s"]
    rows = []
    print(f"{'explorer':28s} {'median s':>9s} {'target s':>9s} {'x baseline':>11s} {'load/core':>10s}  verdict")
    for chapter, r in results.items():
        target = TARGET.get(r["family"])
        verdict = "" if target is None else ("within target" if r["median_s"] <= target else "over target")
        rows.append(dict(r, chapter=chapter, target_s=target, verdict=verdict,
                         ratio_to_baseline=round(r["median_s"] / base, 2)))
        print(f"{chapter:28s} {r['median_s']:9.3f} {target if target else '':>9} {r['median_s'] / base:11.2f} "
              f"{r['load_per_core']:10.2f}  {verdict}")
    if args.json:
        Path(args.json).write_text(json.dumps({"baseline_s": base, "explorers": rows}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
