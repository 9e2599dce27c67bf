"""Issue 14: every bad input gets a clear error, the cache keeps its promise under faults, long runs stay bounded.

* ``BAD_INPUTS``: (case, call, parameter the message must name, expected error) - each call
  must raise that error, naming the parameter (``benchmarks/probe_inputs.py`` counts the
  same table before and after a change, so this module imports only names that existed
  before issue 14 at its top);
* cache faults as fixtures: an entry edited as a forger would (valid zip and JSON, our
  checksum untouched), a directory where the file should be, a cache that refuses writes;
  and two writers with one reader on one key (0 torn reads);
* long runs: the kernel in chunks (bitwise the same run, Ctrl-C between chunks), the
  record size refused before allocation, ``classify_motion`` on 10^5 samples, ``n_jobs``
  capped, workers that end with a killed parent.
"""
from __future__ import annotations

import io
import json
import multiprocessing as mp
import os
import signal
import subprocess
import sys
import threading
import time
import tracemalloc
import warnings
import zipfile

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import cache as cache_module
from rotorlab import sweeps
from rotorlab.cache import Cache, CacheWarning
from rotorlab.equilibrium import ConvergenceError
from rotorlab.loads import equations_of_motion
from rotorlab.newmark import RecordPlan
from rotorlab.newmark_fast import newmark_fast

SHORT = dict(revolutions=20, discard=10)


def t3(**kw):
    return rl.paper_rotor("table3", **kw)


def sim(rotor=None, speed=1000.0, **kw):
    return rl.simulate(t3() if rotor is None else rotor, speed, **{**SHORT, **kw})


def sweep(**kw):
    args = dict(revolutions=40, discard=20, cache=False, n_jobs=1, progress=False)
    args.update(kw)
    return rl.bifurcation(args.pop("rotor", t3()), args.pop("parameter"), args.pop("values"), **args)


def circle(n=200, scale=1.0):
    k = np.arange(n)
    return scale * np.c_[np.cos(2.4 * k), np.sin(2.4 * k)]


V = ValueError
BAD_INPUTS = [
    # booleans where numbers are expected
    ("clearance=True", lambda: t3(clearance=True), "clearance", V),
    ("ring_mass=True", lambda: t3(ring_mass=True), "ring_mass", V),
    ("support_stiffness=True", lambda: t3(support_stiffness=True), "support_stiffness", V),
    ("contact_stiffness=True", lambda: t3(contact_stiffness=True), "contact_stiffness", V),
    ("eccentricity=True", lambda: t3(eccentricity=True), "eccentricity", V),
    ("gravity=True", lambda: t3(gravity=True), "gravity", V),
    ("density=True", lambda: t3(density=True), "density", V),
    ("n_balls=True", lambda: t3(n_balls=True), "n_balls", V),
    ("simulate speed=True", lambda: sim(speed=True), "speed", V),
    ("simulate H=True", lambda: sim(H=True), "H", V),
    ("simulate revolutions=True", lambda: sim(revolutions=True), "revolutions", V),
    ("Disc(mass=True)", lambda: rl.Disc(2, True, 0.1), "mass", V),
    # flags accept real bools only
    ('shaft_weight="no"', lambda: t3(shaft_weight="no"), "shaft_weight", V),
    ("shaft_weight=None", lambda: t3(shaft_weight=None), "shaft_weight", V),
    ("shaft_weight=nan", lambda: t3(shaft_weight=float("nan")), "shaft_weight", V),
    ("shaft_weight=inf", lambda: t3(shaft_weight=float("inf")), "shaft_weight", V),
    ("shaft_weight=1", lambda: t3(shaft_weight=1), "shaft_weight", V),
    ('maneuver_on_shaft="no"', lambda: sim(maneuver_on_shaft="no"), "maneuver_on_shaft", V),
    ('bifurcation lyapunov="no"', lambda: sweep(parameter="speed", values=[900.0, 1000.0], lyapunov="no"),
     "lyapunov", V),
    ('bifurcation progress="no"', lambda: sweep(parameter="speed", values=[900.0, 1000.0], progress="no"),
     "progress", V),
    # integer-valued floats, odd shapes, None, wrong types: rejected before anything is built
    ("disc_nodes=(2.0, 5.0)", lambda: sim(t3(disc_nodes=(2.0, 5.0))), "disc_nodes", V),
    ("bearing_nodes=(1.0, 6.0)", lambda: sim(t3(bearing_nodes=(1.0, 6.0))), "bearing_nodes", V),
    ("bearing_nodes=(1, 1)", lambda: sim(t3(bearing_nodes=(1, 1))), "bearing_nodes", V),
    ("disc_nodes=(2, 9)", lambda: t3(disc_nodes=(2, 9)), "disc_nodes", V),
    ('disc_nodes="25"', lambda: t3(disc_nodes="25"), "disc_nodes", V),
    ("element_lengths=None", lambda: t3(element_lengths=None), "element_lengths", V),
    ("element_lengths=0.5", lambda: t3(element_lengths=0.5), "element_lengths", V),
    ('element_lengths=(0.1, "a")', lambda: t3(element_lengths=(0.1, "a", 0.1, 0.1, 0.1)), "element_lengths", V),
    ("damping_ratios=None", lambda: t3(damping_ratios=None), "damping_ratios", V),
    ("damping_ratios=0.02", lambda: t3(damping_ratios=0.02), "damping_ratios", V),
    ("eccentricity=(1e-5,)", lambda: t3(eccentricity=(1e-5,)), "eccentricity", V),
    ("record=123", lambda: sim(record=123), "record", V),
    ('record="nothing"', lambda: sim(record="nothing"), "record", V),
    ("critical_speeds(speed_range=500)", lambda: rl.critical_speeds(rl.paper_rotor("table1"), 500),
     "speed_range", V),
    ("critical_speeds(speed_range=(900, 100))",
     lambda: rl.critical_speeds(rl.paper_rotor("table1"), (900.0, 100.0)), "speed_range", V),
    ('simulate("rotor")', lambda: rl.simulate("rotor", 1000.0), "rotor", V),
    ("simulate(None)", lambda: rl.simulate(None, 1000.0), "rotor", V),
    ('modal("rotor")', lambda: rl.modal("rotor"), "rotor", V),
    ("modal(None)", lambda: rl.modal(None), "rotor", V),
    ("static_equilibrium(None)", lambda: rl.static_equilibrium(None), "rotor", V),
    ('static_equilibrium("x")', lambda: rl.static_equilibrium("x"), "rotor", V),
    ('bifurcation("rotor")', lambda: rl.bifurcation("rotor", "speed", [1.0, 2.0]), "rotor", V),
    ("bifurcation(None)", lambda: rl.bifurcation(None, "speed", [1.0, 2.0]), "rotor", V),
    ('simulate(initial_state="x")', lambda: sim(initial_state="x"), "initial_state", V),
    # huge finite values: outside the plausible range, checked when the rotor is built
    ("support_stiffness=1e300", lambda: rl.modal(t3(support_stiffness=1e300)), "support_stiffness", V),
    ("table1 support_stiffness=1e300", lambda: rl.modal(rl.paper_rotor("table1", support_stiffness=1e300)),
     "support_stiffness", V),
    ("density=1e300", lambda: t3(density=1e300), "density", V),
    ("youngs_modulus=1e300", lambda: t3(youngs_modulus=1e300), "youngs_modulus", V),
    ("element_lengths[0]=1e300", lambda: t3(element_lengths=(1e300, 0.2, 0.15, 0.05, 0.1)), "element_lengths", V),
    ("shaft_radius=1e300", lambda: t3(shaft_radius=1e300), "shaft_radius", V),
    ("disc_masses[0]=1e300", lambda: sim(t3(disc_masses=(1e300, 20.0))), "disc_masses", V),
    ("ring_mass=1e300", lambda: sim(t3(ring_mass=1e300)), "ring_mass", V),
    ("gravity=1e300", lambda: sim(t3(gravity=1e300)), "gravity", V),
    ("contact_stiffness=1e300", lambda: sim(t3(contact_stiffness=1e300)), "contact_stiffness", V),
    ("clearance=1.0", lambda: t3(clearance=1.0), "clearance", V),
    ("n_balls=10**6", lambda: t3(n_balls=10**6), "n_balls", V),
    ("support_damping=1e300", lambda: sim(t3(support_damping=1e300)), "support_damping", V),
    ("diametral_inertias[0]=1e300", lambda: sim(t3(diametral_inertias=(1e300, 0.2))), "diametral_inertias", V),
    ("yaw_rate=1e300", lambda: sim(H=0.4, yaw_rate=1e300), "yaw_rate", V),
    ("paper_rotor(yaw_rate=...)", lambda: t3(yaw_rate=0.05), "maneuver", V),      # it moved: say where
    ("Rotor(yaw_rate=...)", lambda: rl.Rotor(elements=(rl.ShaftElement(0.1, 0.02),), yaw_rate=0.05),
     "level_turn", TypeError),
    ("Rotor(elements=[disc])", lambda: rl.Rotor(elements=(rl.Disc(1, 1.0, 0.1),)), "elements", V),
    ("Rotor(ShaftElement(density=1e300))", lambda: rl.Rotor(elements=(rl.ShaftElement(0.1, 0.02, density=1e300),),
                                                            linear_bearings=(rl.LinearBearing(1, 1e6),)),
     "density", V),
    # physically absurd results: out of range, or a displacement beyond the race gap naming its load
    ("eccentricity=1.0", lambda: sim(t3(eccentricity=1.0)), "eccentricity", V),
    ("H=1e6", lambda: sim(H=1e6), "H", V),
    ("gravity=1e6", lambda: sim(t3(gravity=1e6)), "gravity", V),
    ("speed=1e7", lambda: sim(speed=1e7), "speed", V),
    ("eccentricity=1e-2 at 2e4 rad/s", lambda: sim(t3(eccentricity=1e-2), speed=2e4), "eccentricity", V),
    ("H=100 on soft supports", lambda: sim(t3(support_stiffness=1e4), H=100.0), "H", V),
    ("gravity=1000 on soft supports", lambda: sim(t3(support_stiffness=1e4, gravity=1000.0)), "gravity", V),
    ("table1 eccentricity=1e-2 at 2e4 rad/s", lambda: sim(rl.paper_rotor("table1", eccentricity=1e-2), speed=2e4),
     "eccentricity", V),
    # classify_motion
    ("classify_motion complex", lambda: rl.classify_motion(circle() * (1 + 1j)), "samples", V),
    ("classify_motion 3-D", lambda: rl.classify_motion(np.zeros((50, 2, 2))), "samples", V),
    # low speed, divergence, memory, processes
    ("simulate at 1.5 rad/s", lambda: sim(speed=1.5, revolutions=3, discard=1), "steps_per_rev",
     ConvergenceError),
    ("diverging sweep point", lambda: sweep(parameter="speed", values=[1.5, 2.0], revolutions=20, discard=4),
     "speed = 1.5", ConvergenceError),
    ("simulate revolutions=10**6", lambda: sim(revolutions=10**6), "revolutions", V),
    ("n_jobs=0", lambda: sweep(parameter="speed", values=[900.0, 1000.0], n_jobs=0), "n_jobs", V),
    ("sweep clearance to 1 m", lambda: sweep(parameter="clearance", values=[1e-5, 1.0], speed=1000.0),
     "clearance = 1.0", V),
    ("sweep speed to 1e6", lambda: sweep(parameter="speed", values=[1e3, 1e6]), "speed = 1000000.0", V),
]


def input_outcome(call, name, error, check=None, warning_names=False):
    """How one case of ``BAD_INPUTS`` (or a request) ends: ``(outcome, message)``, as the probe counts it.

    ``"clear"``: ``call`` raised ``error`` naming ``name``; or, with ``warning_names``, a
    warning named it; or the result passes ``check``. ``"unclear"``: another error, or one
    that does not name ``name``. ``"silent"``: a result came back. Exceptions that are not
    an ``Exception`` (a probe's timeout, Ctrl-C) pass through.
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            result = call()
        except Exception as exc:  # noqa: BLE001
            message = f"{type(exc).__name__}: {exc}"
            named = error is not None and isinstance(exc, error) and name in str(exc)
            return ("clear" if named else "unclear"), message
    named = [str(w.message) for w in caught if name in str(w.message)]
    if warning_names and named:
        return "clear", f"warning: {named[0]}"
    if check is not None and check(result):
        return "clear", "correct result"
    return "silent", f"returned {type(result).__name__}" + (f" {getattr(result, 'label', '')}")


@pytest.mark.parametrize("call,name,error", [c[1:] for c in BAD_INPUTS], ids=[c[0] for c in BAD_INPUTS])
def test_bad_input_gets_an_error_naming_the_parameter(call, name, error):
    outcome, message = input_outcome(call, name, error)
    assert outcome == "clear", message
    if error is ValueError and "plausible range" in message:
        assert " must lie in [" in message                    # ... and its allowed range


def test_displacement_error_names_the_driving_load_and_the_race_gap():
    with pytest.raises(ValueError, match=r"race gap .* of 0\.0238 m.*maneuver load \(H = 100"):
        sim(t3(support_stiffness=1e4), H=100.0)


def test_record_limit_names_revolutions_and_record_and_its_formula_is_the_allocation():
    with pytest.raises(ValueError, match=r"revolutions.*record=") as info:
        sim(revolutions=10**6)
    assert "GiB" in str(info.value)
    resp = sim(revolutions=12, discard=4, decimate=3, record=["disc1", "ring2"])
    stored = sum(a.nbytes for a in (resp.q_record, resp.v_record, resp.q_per_rev, resp.v_per_rev))
    n_dofs, spr = 6, resp.steps_per_rev
    assert stored == 16 * n_dofs * (-(-8 * spr // 3) + 8)      # the size the check predicts


def test_low_speed_runs_with_the_suggested_steps_per_rev():
    with pytest.raises(ConvergenceError, match=r"try 1024"):
        sim(speed=1.5, revolutions=3, discard=1)
    resp = sim(speed=1.5, revolutions=3, discard=1, steps_per_rev=1024)
    assert np.all(np.isfinite(resp.q_record))


# ----------------------------------------------------------------- classify_motion
@pytest.mark.parametrize("factor", [2.0 ** -565, 2.0 ** 531, 1e160, 1e-170])
def test_classification_does_not_depend_on_the_units(factor):
    for samples in (circle(), np.tile([[1.0, 0.0], [0.5, 0.2], [0.2, -0.3]], (40, 1))):
        ref = rl.classify_motion(samples).to_dict()
        got = rl.classify_motion(samples * factor).to_dict()
        assert got.pop("scale") == pytest.approx(ref.pop("scale") * factor, rel=1e-12)
        assert got.pop("tolerance") == pytest.approx(ref.pop("tolerance") * factor, rel=1e-12)
        if factor in (2.0 ** -565, 2.0 ** 531):             # exact rescaling: the same verdict, bit for bit
            assert got == ref
        else:
            assert (got["kind"], got["period"], got["n_clusters"]) == (ref["kind"], ref["period"], ref["n_clusters"])


@pytest.mark.parametrize("dims", [1, 2, 5])
@pytest.mark.parametrize("tol", [1e-3, 0.05, 0.7])
def test_grid_clusters_agree_with_the_reference(dims, tol):
    from rotorlab.classify import _cluster_births, cluster_births_reference

    s = np.random.default_rng(dims).standard_normal((1500, dims))
    s[::3] = s[0]                                               # repeated points too
    assert np.array_equal(_cluster_births(s, tol), cluster_births_reference(s, tol))


def _logistic(n):
    x, out = 0.3, np.empty(n + 1)
    for i in range(n + 1):
        out[i] = x
        x = 3.9 * x * (1.0 - x)
    return np.c_[out[:-1], out[1:]]


@pytest.mark.parametrize("kind", ["chaotic", "period-3", "quasi-periodic"])
def test_classify_motion_on_1e5_samples_in_linear_memory(kind, capsys):
    n = 100_000
    samples = {"chaotic": _logistic(n), "period-3": np.tile([[1.0, 0.0], [0.5, 0.2], [0.2, -0.3]], (n // 3 + 1, 1))[:n],
               "quasi-periodic": circle(n)}[kind]
    tracemalloc.start()
    tic = time.perf_counter()
    motion = rl.classify_motion(samples)
    seconds = time.perf_counter() - tic
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    with capsys.disabled():
        print(f"\n  classify_motion, n = 1e5, {kind}: {seconds:.2f} s, peak {peak / 2**20:.0f} MiB")
    assert motion.label == kind and motion.n_samples == n
    assert peak < 2**30           # O(n) plus the fixed window of the quadratic tests; (n, n, d) would be 160 GB


# ----------------------------------------------------------------- chunks, interrupts, processes
def _run(chunk, n_revs=30, monitor=None):
    rotor = t3()
    eom = equations_of_motion(rotor, 1000.0, H=0.4)
    q0 = rl.static_equilibrium(rotor, 1000.0, H=0.4).q
    plan = RecordPlan(n_steps=n_revs * 64, start=5 * 64 + 3, decimate=3, steps_per_rev=64, first_rev=5,
                      dofs=tuple(range(28)))
    return newmark_fast(eom, q0, np.zeros(28), 0.0, 2 * np.pi / 1000.0 / 64, plan, chunk_steps=chunk,
                        monitor=monitor)


def test_chunked_kernel_gives_bitwise_the_same_run():
    runs = [_run(c) for c in (None, 1, 64, 7 * 64, 30 * 64, 100, 1001)]   # whole revolutions or not
    for out in runs[1:]:
        for name in ("q", "v", "q_record", "v_record", "q_per_rev", "v_per_rev"):
            assert np.array_equal(getattr(out, name), getattr(runs[0], name))
        assert (out.newton_max, out.newton_mean) == (runs[0].newton_max, runs[0].newton_mean)


def test_monitor_sees_every_chunk_and_can_stop_the_run():
    steps = []
    _run(7 * 64 + 5, monitor=lambda q, step: steps.append(step))
    assert steps == [453, 906, 1359, 1812, 30 * 64]

    def stop(q, step):
        raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        _run(7 * 64, monitor=stop)


def test_chunks_end_inside_a_revolution_whatever_steps_per_rev():
    """With 2^17 steps per revolution a chunk is half a revolution: Python regains control (and Ctrl-C
    acts) twice per revolution, and the run is bitwise the one in a single chunk."""
    from rotorlab.newmark_fast import CHUNK_STEPS
    spr = 2 * CHUNK_STEPS
    rotor = t3()
    eom = equations_of_motion(rotor, 1000.0, H=0.4)
    q0 = rl.static_equilibrium(rotor, 1000.0, H=0.4).q
    plan = RecordPlan(n_steps=2 * spr, start=spr, decimate=4096, steps_per_rev=spr, first_rev=1, dofs=(4, 5))
    seen = []
    cut = newmark_fast(eom, q0, np.zeros(28), 0.0, 2 * np.pi / 1000.0 / spr, plan,
                       monitor=lambda q, step: seen.append(step))
    whole = newmark_fast(eom, q0, np.zeros(28), 0.0, 2 * np.pi / 1000.0 / spr, plan, chunk_steps=plan.n_steps)
    assert seen == [CHUNK_STEPS * k for k in (1, 2, 3, 4)]
    for name in ("q", "v", "q_record", "q_per_rev"):
        assert np.array_equal(getattr(cut, name), getattr(whole, name))


def test_ctrl_c_stops_a_long_run_between_chunks(monkeypatch):
    """A SIGINT that arrives while the compiled kernel runs a chunk takes effect when the chunk
    returns, long before the end. The signal is sent during the third chunk (not after a delay:
    how long a chunk takes depends on the machine, and no test may depend on a time)."""
    from rotorlab import newmark_fast as nf

    chunks = []
    real = nf.newmark_kernel

    def counted(**kw):                                # newmark_fast calls the kernel by name only
        chunks.append(kw["step0"])                    # step0 of each chunk
        if armed and len(chunks) == 3:
            os.kill(os.getpid(), signal.SIGINT)       # Ctrl-C while the kernel is about to run
        return real(**kw)
    armed = False
    monkeypatch.setattr(nf, "newmark_kernel", counted)
    sim(revolutions=3, discard=0)                     # compiled and warm
    chunks.clear()
    armed = True
    # Python's own Ctrl-C handler (an earlier test's library, e.g. a Dask cluster, may have replaced it)
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with pytest.raises(KeyboardInterrupt):
            sim(revolutions=40000, discard=39990)     # 157 chunks of 256 revolutions
    finally:
        signal.signal(signal.SIGINT, previous)
    assert 3 <= len(chunks) <= 4                      # stopped at the first return to Python after the signal


def test_n_jobs_is_capped_at_chunks_and_cores():
    cores = os.cpu_count() or 1
    assert sweeps.effective_n_jobs(6, 2) == min(2, cores)
    assert sweeps.effective_n_jobs(-1, 100) == cores
    assert sweeps.effective_n_jobs(1, 100) == 1
    assert sweeps.effective_n_jobs(-2, 100) == max(1, cores - 1)
    assert sweeps.effective_n_jobs(64, 10, local=False) == 10          # a Dask cluster: not capped at our cores
    assert sweeps.effective_n_jobs(-1, 10, local=False) == -1
    with pytest.raises(ValueError, match="n_jobs"):
        sweeps.effective_n_jobs(0, 3)


_ORPHAN = """
import multiprocessing as mp, os, sys, time
sys.path.insert(0, {root!r})
from rotorlab import sweeps
def child(parent):
    sweeps._die_with_parent(parent)
    time.sleep(600)
if __name__ == "__main__":
    p = mp.get_context("fork").Process(target=child, args=(os.getpid(),), name="LokyProcess-1")
    p.start()
    print(p.pid, flush=True)
    time.sleep(600)
"""


def test_worker_ends_when_its_parent_is_killed():
    """The mechanism, on a child named as a loky worker (the full loky case: see the report of issue 14)."""
    if not sys.platform.startswith("linux"):
        pytest.skip("PR_SET_PDEATHSIG is Linux only")
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parent = subprocess.Popen([sys.executable, "-c", _ORPHAN.format(root=root)], stdout=subprocess.PIPE, text=True)
    child = int(parent.stdout.readline())
    time.sleep(0.5)                                   # the child has asked for its death signal
    parent.kill()
    parent.wait()
    for _ in range(200):                              # bounded wait, not a timing assertion
        try:
            os.kill(child, 0)
            with open(f"/proc/{child}/stat") as f:
                if f.read().rsplit(")", 1)[1].split()[0] == "Z":
                    break                             # dead, not yet reaped (by init)
        except (ProcessLookupError, FileNotFoundError):
            break
        time.sleep(0.05)
    else:
        os.kill(child, signal.SIGKILL)
        pytest.fail("the worker outlived its killed parent")


def test_damping_ratios_can_be_swept():
    r = t3().with_parameter("damping_ratios", 0.05)
    assert r.damping_ratios == (0.05, 0.05)
    w1, w2 = r.damping_fit_frequencies                 # the Rayleigh fit gives 0.05 at both frequencies
    for w in (w1, w2):
        assert r.rayleigh_alpha / (2 * w) + r.rayleigh_beta * w / 2 == pytest.approx(0.05, rel=1e-12)
    bif = sweep(parameter="damping_ratios", values=[0.02, 0.05], speed=1000.0, chunk_size=1)
    direct = sim(t3().with_parameter("damping_ratios", 0.05), revolutions=40, discard=20, record=["disc1"])
    assert np.array_equal(bif.points["disc1"]["x"][1], direct.poincare("disc1", ("x",))[:, 0])


# ----------------------------------------------------------------- the cache
MOTIONS = [{"kind": "quasi-periodic", "period": None, "scale": 1.25e-4}]
ARRAYS = {"x": np.linspace(0.0, 1.0, 1000)}


@pytest.fixture
def entry(tmp_path):
    c = Cache(tmp_path, namespace="faults")
    key = c.key({"x": 1})
    c.save(key, ARRAYS, {"motions": MOTIONS}, inputs={"x": 1})
    return c, key


def forge(c, key, edit):
    """Edit an entry's record as a forger would: valid JSON and zip, but not our checksum."""
    npz = c.path(key)
    with zipfile.ZipFile(npz) as z:
        members = {n: z.read(n) for n in z.namelist()}
    name = cache_module.RECORD + ".npy"
    record = json.loads(bytes(np.load(io.BytesIO(members[name]))).decode())
    edit(record)
    buf = io.BytesIO()
    np.save(buf, np.frombuffer(json.dumps(record).encode(), dtype=np.uint8))
    members[name] = buf.getvalue()
    with zipfile.ZipFile(npz, "w") as z:
        for n, data in members.items():
            z.writestr(n, data)


FORGERIES = {
    "motion label edited": lambda r: r["meta"]["motions"][0].update(kind="periodic"),
    "a digit of scale changed": lambda r: r["meta"]["motions"][0].update(scale=1.35e-4),
    "null payload": lambda r: r.update(payload=None),
    "motions removed": lambda r: r["meta"].pop("motions"),
    "array shape edited": lambda r: r["arrays"].update(x=["<f8", [10, 100]]),
    "checksum replaced": lambda r: r.update(checksum="0" * 64),
}


@pytest.mark.parametrize("edit", list(FORGERIES.values()), ids=list(FORGERIES))
def test_forged_entry_is_recomputed(entry, edit):
    c, key = entry
    forge(c, key, edit)
    with pytest.warns(CacheWarning, match="recomputing"):
        assert c.load(key) is None
    assert key not in c


def test_untouched_entry_loads_exactly(entry):
    c, key = entry
    arrays, meta = c.load(key)
    assert np.array_equal(arrays["x"], ARRAYS["x"]) and meta == {"motions": MOTIONS}


def _sweep_twice(tmp_path, edit_meta):
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    kw = dict(revolutions=40, discard=20, n_jobs=1, progress=False, cache=tmp_path)
    first = rl.bifurcation(rotor, "speed", [400.0, 600.0], **kw)
    store = Cache(tmp_path)
    for p in store.directory.glob("*.npz"):             # a consistent entry (checksum updated) ...
        arrays, meta = store.load(p.stem)
        edit_meta(meta)
        store.save(p.stem, arrays, meta)
    with pytest.warns(CacheWarning, match="does not hold this chunk"):
        again = rl.bifurcation(rotor, "speed", [400.0, 600.0], **kw)    # ... that this sweep cannot use
    assert [m.to_dict() for m in again.motion] == [m.to_dict() for m in first.motion]
    assert again.n_computed == 1


@pytest.mark.parametrize("edit_meta", [lambda m: m.pop("motions"), lambda m: m.update(motions={"disc1": []}),
                                       lambda m: m.update(motions={"disc2": m["motions"]["disc1"]}),
                                       lambda m: m["motions"]["disc1"][0].update(kind=None, bogus=1)],
                         ids=["missing motions", "empty list", "wrong part", "not a MotionClass"])
def test_sweep_recomputes_a_chunk_it_cannot_read(tmp_path, edit_meta):
    _sweep_twice(tmp_path, edit_meta)


def _refuse(*args, **kwargs):
    raise PermissionError(13, "Permission denied", str(args[0]))


@pytest.fixture(params=["replace", "unlink"])
def refusing_disk(request, monkeypatch):
    """A cache directory that refuses renames or deletes (we may run as root, so chmod is not enough)."""
    if request.param == "replace":
        monkeypatch.setattr(cache_module.os, "replace", _refuse)
    else:
        monkeypatch.setattr(cache_module.Path, "unlink", _refuse)
    return request.param


def test_unwritable_cache_warns_once_and_the_sweep_returns(tmp_path, refusing_disk, monkeypatch):
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    kw = dict(revolutions=40, discard=20, n_jobs=1, progress=False, chunk_size=1)
    reference = rl.bifurcation(rotor, "speed", [400.0, 600.0], cache=False, **kw)
    store = Cache(tmp_path)
    if refusing_disk == "unlink":                         # bad entries that cannot be deleted
        monkeypatch.undo()
        rl.bifurcation(rotor, "speed", [400.0, 600.0], cache=store, **kw)
        for p in store.directory.glob("*.npz"):
            p.write_bytes(b"not a zip file")
        monkeypatch.setattr(cache_module.Path, "unlink", _refuse)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        bif = rl.bifurcation(rotor, "speed", [400.0, 600.0], cache=store, **kw)
    assert np.array_equal(bif.points["disc1"]["x"], reference.points["disc1"]["x"])
    assert sum("cannot be written" in str(w.message) for w in caught) == 1
    if refusing_disk == "replace":
        assert not list(store.directory.glob("*.npz"))


def test_unwritable_delete_of_a_bad_entry_warns_and_returns_none(entry, monkeypatch):
    c, key = entry
    c.path(key).write_bytes(b"not a zip file")
    monkeypatch.setattr(cache_module.Path, "unlink", _refuse)
    with pytest.warns(CacheWarning) as caught:
        assert c.load(key) is None
        assert c.load(key) is None
    messages = [str(w.message) for w in caught]
    assert sum("cannot be written" in m for m in messages) == 1 and sum("unusable" in m for m in messages) == 2


@pytest.mark.parametrize("suffix", [".npz", ".json"])
def test_directory_in_place_of_the_entry(entry, suffix):
    c, key = entry
    c.path(key).unlink()
    (c.directory / f"{key}{suffix}").mkdir()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CacheWarning)
        assert c.load(key) is None
        c.save(key, ARRAYS, {"motions": MOTIONS}, inputs={"x": 1})
    assert np.array_equal(c.load(key)[0]["x"], ARRAYS["x"])


def test_stale_tmp_files_are_removed_fresh_ones_kept(entry):
    c, key = entry
    stale, fresh = c.directory / f"{key}.npz.a.tmp", c.directory / f"{key}.npz.b.tmp"
    stale.write_bytes(b"partial")
    fresh.write_bytes(b"being written")
    old = time.time() - 2 * cache_module.STALE_TMP_SECONDS
    os.utime(stale, (old, old))
    c.save(c.key({"x": 2}), ARRAYS, inputs={"x": 2})
    assert not stale.exists() and fresh.exists()


def test_key_includes_numpy_and_numba_versions(entry, monkeypatch):
    import numba

    c, key = entry
    monkeypatch.setattr(np, "__version__", "0.0.1")
    assert c.key({"x": 1}) != key
    monkeypatch.undo()
    monkeypatch.setattr(numba, "__version__", "0.0.1")
    assert c.key({"x": 1}) != key


def _writer(directory, tag, stop_at):
    c = Cache(directory, namespace="stress")
    key = c.key({"x": 1})
    arrays = {"x": np.full(20000, float(tag)), "y": np.full(3, -float(tag))}
    while time.time() < stop_at:
        c.save(key, arrays, {"tag": tag}, inputs={"x": 1})


def stress_cache(directory, seconds):
    """Two writers of different content and one reader on one key for ``seconds``.

    Returns ``(loads, torn, exit codes of the writers, cache warnings)``; a torn read is a
    load whose arrays belong to one writer and its record to the other.
    """
    c = Cache(directory, namespace="stress")
    key = c.key({"x": 1})
    stop_at = time.time() + seconds
    writers = [mp.get_context("fork").Process(target=_writer, args=(directory, tag, stop_at)) for tag in (1, 2)]
    for w in writers:
        w.start()
    loads = torn = 0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        while time.time() < stop_at:
            hit = c.load(key)
            if hit is not None:
                loads += 1
                arrays, meta = hit
                torn += not (np.all(arrays["x"] == meta["tag"]) and np.all(arrays["y"] == -meta["tag"]))
    for w in writers:
        w.join(timeout=30)
    return loads, torn, [w.exitcode for w in writers], [w for w in caught if issubclass(w.category, CacheWarning)]


def test_two_writers_one_reader_never_tear_an_entry(tmp_path):
    loads, torn, exit_codes, cache_warnings = stress_cache(tmp_path, 2.0)
    print(f"\n  stress: {loads} loads, {torn} torn")
    assert exit_codes == [0, 0]
    assert loads > 0 and torn == 0
    assert not cache_warnings                                 # no entry was ever bad
