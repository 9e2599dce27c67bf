"""Probe of issue 14: run the hostile inputs and cache faults, and count how each one ends.

Each case ends as one of

* ``clear``  - the expected error (a ``ValueError``, or a ``ConvergenceError`` for solver
  failures) whose message names the expected parameter, or a warning that names it; or a correct result where the
  case is a legitimate request (a sweep over ``damping_ratios``, a classification);
  or, for a cache fault, the correct arrays (recomputed or loaded) with at most a warning;
* ``unclear`` - an error whose message does not name the parameter, or of another type;
* ``silent`` - a result returned for a bad input, or a wrong result;
* ``crash``  - a cache fault that raised;
* ``hang``   - no answer within the time limit (``--timeout``, default 30 s).

It is not a test, but it reads the tests' cases and runs them with the tests' runners: the bad
inputs are the table ``BAD_INPUTS`` of ``tests/test_reliability.py`` (which asserts each of them),
each ended by its ``input_outcome``, plus four requests that must succeed; the cache faults below
use its ``FORGERIES`` and its two-writer ``stress_cache``. (The package never imports test code.)
It prints the counts, and runs on older code too (``PYTHONPATH=/path/to/old/checkout``), which
is how the "before" counts are measured. Usage::

    python benchmarks/probe_inputs.py            # table and counts
    python benchmarks/probe_inputs.py --json     # counts as one JSON line
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import sys
import tempfile
import time
import warnings
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
os.environ.setdefault("MPLBACKEND", "Agg")

import numpy as np          # noqa: E402

import rotorlab as rl       # noqa: E402

sys.path.insert(0, str(ROOT / "tests"))
from test_reliability import (ARRAYS, BAD_INPUTS, FORGERIES, MOTIONS, circle, input_outcome,  # noqa: E402
                              stress_cache, sweep, t3)


def _is_quasi(m):
    return m.kind == "quasi-periodic"


class Timeout(BaseException):
    """Not an ``Exception``, so that ``input_outcome`` lets it through."""


def _alarm(signum, frame):
    raise Timeout()


# (case, call, parameter the message must name, expected error or None, check of a returned result):
# the bad inputs of tests/test_reliability.py, where any returned result is silent, and requests
# that must give a correct result
INPUTS = [(case, call, name, error, None) for case, call, name, error in BAD_INPUTS] + [
    ("classify_motion x 1e160", lambda: rl.classify_motion(circle(scale=1e160)), "samples", None, _is_quasi),
    ("classify_motion x 1e-170", lambda: rl.classify_motion(circle(scale=1e-170)), "samples", None, _is_quasi),
    ("classify_motion n = 1e5", lambda: rl.classify_motion(
        np.random.default_rng(1).standard_normal((100_000, 2))), "samples", None, lambda m: m.kind != "periodic"),
    ("sweep damping_ratios", lambda: sweep(parameter="damping_ratios", values=[0.02, 0.05], speed=1000.0),
     "damping_ratios", None, lambda b: len(b.values) == 2),
]


# ----------------------------------------------------------------- cache faults
def _entry(tmp):
    c = rl.Cache(tmp, namespace="probe")
    key = c.key({"x": 1})
    c.save(key, ARRAYS, {"motions": MOTIONS}, inputs={"x": 1})
    return c, key


def _files(c, key):
    return sorted(c.directory.glob(key + ".*"))


def _edit_meta(c, key, edit):
    """Change the stored metadata as a forger would (valid JSON and zip, but not our checksum)."""
    js = c.directory / f"{key}.json"
    if js.exists():                                    # the layout before issue 14
        record = json.loads(js.read_text())
        edit(record)
        js.write_text(json.dumps(record))
        return
    npz = c.directory / f"{key}.npz"
    with zipfile.ZipFile(npz) as z:
        members = {n: z.read(n) for n in z.namelist()}
    name = [n for n in members if n.startswith("__entry__")][0]
    import io
    arr = np.load(io.BytesIO(members[name]))
    record = json.loads(bytes(arr).decode())
    edit(record)
    buf = io.BytesIO()
    np.save(buf, np.frombuffer(json.dumps(record).encode(), dtype=np.uint8))
    members[name] = buf.getvalue()
    with zipfile.ZipFile(npz, "w") as z:
        for n, data in members.items():
            z.writestr(n, data)


def _load_ok(c, key, expect_recompute):
    """clear if the load gives the right arrays and metadata, or None (recompute) when that is due."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        hit = c.load(key)
    if hit is None:
        return "clear" if expect_recompute else "silent"
    arrays, meta = hit
    good = np.array_equal(arrays.get("x"), ARRAYS["x"]) and meta == {"motions": MOTIONS}
    return "clear" if good else "silent"


def fault_label(tmp):
    c, key = _entry(tmp)
    _edit_meta(c, key, FORGERIES["motion label edited"])
    return _load_ok(c, key, True)


def fault_scale(tmp):
    c, key = _entry(tmp)
    _edit_meta(c, key, FORGERIES["a digit of scale changed"])
    return _load_ok(c, key, True)


def fault_null_payload(tmp):
    c, key = _entry(tmp)
    _edit_meta(c, key, FORGERIES["null payload"])
    return _load_ok(c, key, True)


class _FakeRotor:
    PARAMETERS = {}


def _sweep_fault(tmp, edit):
    """A real sweep over two speeds, its entry edited, then rerun: must recompute, not crash."""
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    kw = dict(revolutions=40, discard=20, n_jobs=1, progress=False, cache=tmp)
    first = rl.bifurcation(rotor, "speed", [400.0, 600.0], **kw)
    c = rl.Cache(tmp)
    keys = {p.name.split(".")[0] for p in c.directory.iterdir()}
    for key in keys:
        _edit_meta(c, key, lambda r: edit(r["meta"]))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        again = rl.bifurcation(rotor, "speed", [400.0, 600.0], **kw)
    same = [m.to_dict() for m in first.motion] == [m.to_dict() for m in again.motion]
    return "clear" if same else "silent"


def fault_missing_motions(tmp):
    return _sweep_fault(tmp, lambda m: m.pop("motions"))


def fault_empty_motions(tmp):
    return _sweep_fault(tmp, lambda m: m.update(motions={"disc1": []}))


def fault_wrong_part(tmp):
    return _sweep_fault(tmp, lambda m: m.update(motions={"disc2": m["motions"]["disc1"]}))


def fault_readonly_delete(tmp):
    c, key = _entry(tmp)
    for p in _files(c, key):                           # a bad entry ...
        b = bytearray(p.read_bytes())
        b[len(b) // 2] ^= 0xFF
        p.write_bytes(bytes(b))
    real = Path.unlink

    def refuse(self, *a, **k):                        # ... in a cache that refuses deletes (we run as root)
        raise PermissionError(13, "Permission denied", str(self))
    Path.unlink = refuse
    real_remove, real_os_unlink = os.remove, os.unlink
    os.remove = os.unlink = lambda *a, **k: refuse(Path(a[0]))
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return "clear" if c.load(key) is None else "silent"
    finally:
        Path.unlink, os.remove, os.unlink = real, real_remove, real_os_unlink


def fault_readonly_sweep(tmp):
    """A sweep whose cache directory cannot be written returns its result."""
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    real = os.replace

    def refuse(*a, **k):
        raise PermissionError(13, "Permission denied", str(a[0]))
    os.replace = refuse
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            b = rl.bifurcation(rotor, "speed", [400.0, 600.0], revolutions=40, discard=20, n_jobs=1,
                               progress=False, cache=tmp)
        return "clear" if len(b.values) == 2 else "silent"
    finally:
        os.replace = real


def _dir_fault(tmp, suffix):
    c, key = _entry(tmp)
    for p in _files(c, key):
        p.unlink()
    (c.directory / f"{key}{suffix}").mkdir()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if c.load(key) is not None:
            return "silent"
        c.save(key, ARRAYS, {"motions": MOTIONS}, inputs={"x": 1})   # must not raise either
    return "clear"


def fault_json_is_directory(tmp):
    return _dir_fault(tmp, ".json")


def fault_npz_is_directory(tmp):
    return _dir_fault(tmp, ".npz")


def fault_torn_reads(tmp, seconds=3.0):
    """Two writers of different content and one reader on one key (``stress_cache`` of the tests)."""
    loads, torn, exit_codes, _ = stress_cache(tmp, seconds)
    crashed = exit_codes != [0, 0]
    print(f"    torn reads: {torn} of {loads} loads; writer crashed: {crashed}")
    return "crash" if crashed else "silent" if torn else "clear"


def fault_stale_tmp(tmp):
    c, key = _entry(tmp)
    stale = c.directory / f"{key}.npz.abc.tmp"
    stale.write_bytes(b"partial")
    old = time.time() - 2 * 86400
    os.utime(stale, (old, old))
    c2 = rl.Cache(tmp, namespace="probe")
    c2.save(c2.key({"x": 2}), ARRAYS, inputs={"x": 2})
    return "silent" if stale.exists() else "clear"


def fault_versions_in_key(tmp):
    c = rl.Cache(tmp)
    key = c.key({"x": 1})
    real = np.__version__
    np.__version__ = "0.0.1"
    try:
        other = c.key({"x": 1})
    finally:
        np.__version__ = real
    return "clear" if other != key else "silent"


FAULTS = [(f.__name__[6:], f) for f in (
    fault_label, fault_scale, fault_null_payload, fault_missing_motions, fault_empty_motions,
    fault_wrong_part, fault_readonly_delete, fault_readonly_sweep, fault_json_is_directory,
    fault_npz_is_directory, fault_torn_reads, fault_stale_tmp, fault_versions_in_key)]


def run_input(call, name, error, check, timeout):
    """``input_outcome`` of the tests (a warning naming the parameter counts as clear), with a time limit."""
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(timeout)
    try:
        outcome, message = input_outcome(call, name, error, check, warning_names=True)
    except Timeout:
        return "hang", "no answer"
    finally:
        signal.alarm(0)
    return outcome, message[:170]


def run_fault(fn, timeout):
    tmp = tempfile.mkdtemp(prefix="probe-")
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(timeout)
    try:
        return fn(tmp), ""
    except Timeout:
        return "hang", "no answer"
    except BaseException as exc:  # noqa: BLE001
        return "crash", f"{type(exc).__name__}: {str(exc)[:150]}"
    finally:
        signal.alarm(0)
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--timeout", type=int, default=30)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    kinds = ("clear", "unclear", "silent", "crash", "hang")
    counts = {"inputs": dict.fromkeys(kinds, 0), "faults": dict.fromkeys(kinds, 0)}
    tic = time.perf_counter()
    for case, call, name, error, check in INPUTS:
        t = time.perf_counter()
        outcome, detail = run_input(call, name, error, check, args.timeout)
        counts["inputs"][outcome] += 1
        if not args.json:
            print(f"{outcome:8s} {time.perf_counter() - t:6.2f} s  {case:40s} {detail}", flush=True)
    for case, fn in FAULTS:
        t = time.perf_counter()
        outcome, detail = run_fault(fn, args.timeout)
        counts["faults"][outcome] += 1
        if not args.json:
            print(f"{outcome:8s} {time.perf_counter() - t:6.2f} s  fault {case:34s} {detail}", flush=True)
    counts["n_inputs"], counts["n_faults"] = len(INPUTS), len(FAULTS)
    counts["seconds"] = round(time.perf_counter() - tic, 1)
    print(json.dumps(counts))


if __name__ == "__main__":
    sys.exit(main())
