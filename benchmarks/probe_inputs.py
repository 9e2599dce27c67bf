"""Probe of issue 14: run the hostile inputs and cache faults, and count how each one ends.

Each case ends as one of

* ``clear``  - the expected error (a ``ValueError``, or a ``ConvergenceError`` for solver
  failures) whose message names the expected parameter; or a correct result where the
  case is a legitimate request (a sweep over ``damping_ratios``, a classification);
  or, for a cache fault, the correct arrays (recomputed or loaded) with at most a warning;
* ``unclear`` - an error whose message does not name the parameter, or of another type;
* ``silent`` - a result returned for a bad input, or a wrong result;
* ``crash``  - a cache fault that raised;
* ``hang``   - no answer within the time limit (``--timeout``, default 30 s).

It is not a test (the tests are in ``tests/test_reliability.py``); it prints the counts
before and after a change. Usage::

    python benchmarks/probe_inputs.py            # table and counts
    python benchmarks/probe_inputs.py --json     # counts as one JSON line
"""
from __future__ import annotations

import argparse
import json
import multiprocessing as mp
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
from rotorlab import cache as cache_module   # noqa: E402
from rotorlab.equilibrium import ConvergenceError   # noqa: E402

SHORT = dict(revolutions=20, discard=10)


class Timeout(Exception):
    pass


def _alarm(signum, frame):
    raise Timeout()


def t3(**kw):
    return rl.paper_rotor("table3", **kw)


def sim(rotor=None, speed=1000.0, **kw):
    kw = {**SHORT, **kw}
    return rl.simulate(t3() if rotor is None else rotor, speed, **kw)


def circle(n=200, scale=1.0):
    k = np.arange(n)
    return scale * np.c_[np.cos(2.4 * k), np.sin(2.4 * k)]


def _sweep(**kw):
    args = dict(revolutions=40, discard=20, cache=False, n_jobs=1, progress=False)
    args.update(kw)
    return rl.bifurcation(args.pop("rotor", t3()), args.pop("parameter"), args.pop("values"), **args)


def _is_quasi(m):
    return m.kind == "quasi-periodic"


# (case, call, parameter the message must name, check of a returned result or None = any result is silent)
INPUTS = [
    # booleans where numbers are expected
    ("clearance=True", lambda: t3(clearance=True), "clearance", None),
    ("ring_mass=True", lambda: t3(ring_mass=True), "ring_mass", None),
    ("support_stiffness=True", lambda: t3(support_stiffness=True), "support_stiffness", None),
    ("contact_stiffness=True", lambda: t3(contact_stiffness=True), "contact_stiffness", None),
    ("eccentricity=True", lambda: t3(eccentricity=True), "eccentricity", None),
    ("gravity=True", lambda: t3(gravity=True), "gravity", None),
    ("density=True", lambda: t3(density=True), "density", None),
    ("n_balls=True", lambda: t3(n_balls=True), "n_balls", None),
    ("simulate speed=True", lambda: sim(speed=True), "speed", None),
    ("simulate H=True", lambda: sim(H=True), "H", None),
    ("simulate revolutions=True", lambda: sim(revolutions=True), "revolutions", None),
    ("Disc(mass=True)", lambda: rl.Disc(2, True, 0.1), "mass", None),
    # flags
    ('shaft_weight="no"', lambda: t3(shaft_weight="no"), "shaft_weight", None),
    ("shaft_weight=None", lambda: t3(shaft_weight=None), "shaft_weight", None),
    ("shaft_weight=nan", lambda: t3(shaft_weight=float("nan")), "shaft_weight", None),
    ("shaft_weight=inf", lambda: t3(shaft_weight=float("inf")), "shaft_weight", None),
    ("shaft_weight=1", lambda: t3(shaft_weight=1), "shaft_weight", None),
    ('maneuver_on_shaft="no"', lambda: sim(maneuver_on_shaft="no"), "maneuver_on_shaft", None),
    ('bifurcation lyapunov="no"', lambda: _sweep(parameter="speed", values=[900.0, 1000.0],
                                                 lyapunov="no"), "lyapunov", None),
    ('bifurcation progress="no"', lambda: _sweep(parameter="speed", values=[900.0, 1000.0],
                                                 progress="no"), "progress", None),
    # integer-valued floats, odd shapes, None, wrong types
    ("disc_nodes=(2.0, 5.0)", lambda: sim(t3(disc_nodes=(2.0, 5.0))), "disc_nodes", None),
    ("bearing_nodes=(1.0, 6.0)", lambda: sim(t3(bearing_nodes=(1.0, 6.0))), "bearing_nodes", None),
    ("bearing_nodes=(1, 1)", lambda: sim(t3(bearing_nodes=(1, 1))), "bearing_nodes", None),
    ("disc_nodes=(2, 9)", lambda: t3(disc_nodes=(2, 9)), "disc_nodes", None),
    ('disc_nodes="25"', lambda: t3(disc_nodes="25"), "disc_nodes", None),
    ("element_lengths=None", lambda: t3(element_lengths=None), "element_lengths", None),
    ("element_lengths=0.5", lambda: t3(element_lengths=0.5), "element_lengths", None),
    ('element_lengths=(0.1, "a")', lambda: t3(element_lengths=(0.1, "a", 0.1, 0.1, 0.1)),
     "element_lengths", None),
    ("damping_ratios=None", lambda: t3(damping_ratios=None), "damping_ratios", None),
    ("damping_ratios=0.02", lambda: t3(damping_ratios=0.02), "damping_ratios", None),
    ("eccentricity=(1e-5,)", lambda: t3(eccentricity=(1e-5,)), "eccentricity", None),
    ("record=123", lambda: sim(record=123), "record", None),
    ('record="nothing"', lambda: sim(record="nothing"), "record", None),
    ("critical_speeds(speed_range=500)", lambda: rl.critical_speeds(rl.paper_rotor("table1"), 500),
     "speed_range", None),
    ("critical_speeds(speed_range=(900, 100))",
     lambda: rl.critical_speeds(rl.paper_rotor("table1"), (900.0, 100.0)), "speed_range", None),
    ('simulate("rotor")', lambda: rl.simulate("rotor", 1000.0), "rotor", None),
    ("simulate(None)", lambda: rl.simulate(None, 1000.0), "rotor", None),
    ('modal("rotor")', lambda: rl.modal("rotor"), "rotor", None),
    ("modal(None)", lambda: rl.modal(None), "rotor", None),
    ("static_equilibrium(None)", lambda: rl.static_equilibrium(None), "rotor", None),
    ('static_equilibrium("x")', lambda: rl.static_equilibrium("x"), "rotor", None),
    ('bifurcation("rotor")', lambda: rl.bifurcation("rotor", "speed", [1.0, 2.0]), "rotor", None),
    ("bifurcation(None)", lambda: rl.bifurcation(None, "speed", [1.0, 2.0]), "rotor", None),
    ('simulate(initial_state="x")', lambda: sim(initial_state="x"), "initial_state", None),
    # huge finite values
    ("support_stiffness=1e300", lambda: rl.modal(t3(support_stiffness=1e300)), "support_stiffness", None),
    ("table1 support_stiffness=1e300", lambda: rl.modal(rl.paper_rotor("table1", support_stiffness=1e300)),
     "support_stiffness", None),
    ("density=1e300", lambda: t3(density=1e300), "density", None),
    ("youngs_modulus=1e300", lambda: t3(youngs_modulus=1e300), "youngs_modulus", None),
    ("element_lengths[0]=1e300", lambda: t3(element_lengths=(1e300, 0.2, 0.15, 0.05, 0.1)),
     "element_lengths", None),
    ("shaft_radius=1e300", lambda: t3(shaft_radius=1e300), "shaft_radius", None),
    ("disc_masses[0]=1e300", lambda: sim(t3(disc_masses=(1e300, 20.0))), "disc_masses", None),
    ("ring_mass=1e300", lambda: sim(t3(ring_mass=1e300)), "ring_mass", None),
    ("gravity=1e300", lambda: sim(t3(gravity=1e300)), "gravity", None),
    ("contact_stiffness=1e300", lambda: sim(t3(contact_stiffness=1e300)), "contact_stiffness", None),
    ("clearance=1.0", lambda: t3(clearance=1.0), "clearance", None),
    ("n_balls=10**6", lambda: t3(n_balls=10**6), "n_balls", None),
    ("support_damping=1e300", lambda: sim(t3(support_damping=1e300)), "support_damping", None),
    ("diametral_inertias[0]=1e300", lambda: sim(t3(diametral_inertias=(1e300, 0.2))), "diametral_inertias",
     None),
    ("yaw_rate=1e300", lambda: sim(t3(yaw_rate=1e300), H=0.4), "yaw_rate", None),
    # physically absurd results
    ("eccentricity=1.0", lambda: sim(t3(eccentricity=1.0)), "eccentricity", None),
    ("H=1e6", lambda: sim(H=1e6), "H", None),
    ("gravity=1e6", lambda: sim(t3(gravity=1e6)), "gravity", None),
    ("speed=1e7", lambda: sim(speed=1e7), "speed", None),
    ("eccentricity=1e-2 at 2e4 rad/s", lambda: sim(t3(eccentricity=1e-2), speed=2e4), "eccentricity", None),
    ("H=100 on soft supports", lambda: sim(t3(support_stiffness=1e4), H=100.0), "H", None),
    ("gravity=1000 on soft supports", lambda: sim(t3(support_stiffness=1e4, gravity=1000.0)), "gravity", None),
    ("table1 eccentricity=1e-2 at 2e4 rad/s", lambda: sim(rl.paper_rotor("table1", eccentricity=1e-2),
                                                           speed=2e4), "eccentricity", None),
    # classify_motion
    ("classify_motion x 1e160", lambda: rl.classify_motion(circle(scale=1e160)), "samples", _is_quasi),
    ("classify_motion x 1e-170", lambda: rl.classify_motion(circle(scale=1e-170)), "samples", _is_quasi),
    ("classify_motion complex", lambda: rl.classify_motion(circle() * (1 + 1j)), "samples", None),
    ("classify_motion 3-D", lambda: rl.classify_motion(np.zeros((50, 2, 2))), "samples", None),
    ("classify_motion n = 1e5", lambda: rl.classify_motion(
        np.random.default_rng(1).standard_normal((100_000, 2))), "samples", lambda m: m.kind != "periodic"),
    # low speed, divergence, sweeps
    ("simulate at 1.5 rad/s", lambda: sim(speed=1.5, revolutions=3, discard=1), "steps_per_rev",
     lambda r: True),
    ("diverging sweep point", lambda: _sweep(parameter="speed", values=[1.5, 2.0], revolutions=20, discard=4),
     "speed = 1.5", lambda r: True),
    ("sweep damping_ratios", lambda: _sweep(parameter="damping_ratios", values=[0.02, 0.05], speed=1000.0),
     "damping_ratios", lambda b: len(b.values) == 2),
    ("simulate revolutions=10**6", lambda: sim(revolutions=10**6), "revolutions", None),
    ("n_jobs=0", lambda: _sweep(parameter="speed", values=[900.0, 1000.0], n_jobs=0), "n_jobs", None),
]


# ----------------------------------------------------------------- cache faults
MOTIONS = [{"kind": "quasi-periodic", "period": None, "scale": 1.25e-4}]
ARRAYS = {"x": np.linspace(0.0, 1.0, 1000)}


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
    _edit_meta(c, key, lambda r: r["meta"]["motions"][0].update(kind="periodic"))
    return _load_ok(c, key, True)


def fault_scale(tmp):
    c, key = _entry(tmp)
    _edit_meta(c, key, lambda r: r["meta"]["motions"][0].update(scale=1.35e-4))
    return _load_ok(c, key, True)


def fault_null_payload(tmp):
    c, key = _entry(tmp)
    _edit_meta(c, key, lambda r: r.update(payload=None))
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


def _writer(directory, tag, stop_at):
    c = rl.Cache(directory, namespace="stress")
    key = c.key({"x": 1})
    arrays = {"x": np.full(20000, float(tag))}
    while time.time() < stop_at:
        c.save(key, arrays, {"tag": tag}, inputs={"x": 1})


def fault_torn_reads(tmp, seconds=3.0):
    """Two writers of different content and one reader on one key: a torn read is a load whose
    arrays belong to one writer and metadata to the other."""
    c = rl.Cache(tmp, namespace="stress")
    key = c.key({"x": 1})
    stop_at = time.time() + seconds
    ctx = mp.get_context("fork")
    writers = [ctx.Process(target=_writer, args=(tmp, tag, stop_at)) for tag in (1, 2)]
    for w in writers:
        w.start()
    loads = torn = 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        while time.time() < stop_at:
            hit = c.load(key)
            if hit is None:
                continue
            loads += 1
            arrays, meta = hit
            if not np.all(arrays["x"] == meta["tag"]):
                torn += 1
    for w in writers:
        w.join()
    crashed = any(w.exitcode != 0 for w in writers)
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


def run_input(call, name, check, timeout):
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(timeout)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = call()
    except Timeout:
        return "hang", "no answer"
    except (ValueError, ConvergenceError) as exc:
        msg = str(exc)
        return ("clear" if name in msg else "unclear"), f"{type(exc).__name__}: {msg[:150]}"
    except BaseException as exc:  # noqa: BLE001
        return "unclear", f"{type(exc).__name__}: {str(exc)[:150]}"
    finally:
        signal.alarm(0)
    named = [str(w.message) for w in caught if name in str(w.message)]
    if named:
        return "clear", f"warning: {named[0][:150]}"
    if check is not None and check(result):
        return "clear", "correct result"
    return "silent", f"returned {type(result).__name__}" + (f" {getattr(result, 'label', '')}")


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
    for case, call, name, check in INPUTS:
        t = time.perf_counter()
        outcome, detail = run_input(call, name, check, args.timeout)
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
