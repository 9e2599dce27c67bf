"""Benchmark of the Newmark solvers on the paper's 28-DOF rotor, against two baselines, in one run.

Measures, as medians of repeats on this machine:

* ``us_per_step_fast``       - :mod:`rotorlab.newmark_fast` (one core, 256 steps per revolution;
  ``us_per_step_fast_best``: the best repeat, less sensitive to other users of the machine);
* ``us_per_step_reference``  - :mod:`rotorlab.newmark` (plain numpy, the textbook algorithm);
* ``us_per_step_dense_numba``- a straightforward numba Newmark that solves the full 28 x 28
  Newton system at every iteration (the baseline of issue 4, defined below);
* ``ms_per_rev_lsoda``       - scipy's ``solve_ivp(method="LSODA")`` on the same first-order
  equations, with the analytic Jacobian;
* ``sweep_seconds``          - a bifurcation diagram, 81 speeds x 300 revolutions x 256 steps, on
  2 cores (:func:`rotorlab.bifurcation`, no cache; ``--quick`` runs 41 speeds and scales by 81/41);
* ``slider_seconds``         - one slider update after the first call: a parameter changed, 100
  revolutions, then the orbit, the Poincare section and the spectrum;
* ``chunk_overhead_percent`` - the cost of running the kernel in chunks of revolutions (issue 14): the
  fixed cost of one chunk (``us_per_chunk``: a kernel call that runs no step, best of 5 x 2000) over
  the time of one default chunk (``chunk_seconds``, ``CHUNK_STEPS`` steps); and, directly, a run of
  ``chunk_run_revolutions`` in default chunks against the same run unbroken, medians of interleaved
  repeats (``chunk_overhead_direct_percent``: noisier on a shared machine);
* ``interrupt_latency_seconds`` - SIGINT sent to ``simulate(revolutions=40000)`` in a subprocess, until
  the KeyboardInterrupt reaches the caller of ``simulate`` (in that process);
* ``first_call_seconds``     - the first ``simulate`` in a fresh Python process, with the compiled
  kernels in the project's numba cache (``first_call_cold_seconds``: with an empty cache, i.e. the
  one-time compilation, full mode only).

It is not a test and has no thresholds. Usage::

    python benchmarks/newmark.py            # full (about 2-3 minutes)
    python benchmarks/newmark.py --quick    # within 45 s
    python benchmarks/newmark.py --json     # one JSON line
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
os.environ.setdefault("MPLBACKEND", "Agg")

import numpy as np                      # noqa: E402
from numba import njit                  # noqa: E402
from scipy.integrate import solve_ivp   # noqa: E402

import rotorlab as rl                   # noqa: E402
from rotorlab.newmark import RecordPlan, initial_acceleration, newmark_reference   # noqa: E402
from rotorlab.newmark_fast import CHUNK_STEPS, newmark_fast                       # noqa: E402

SPEED, H, SPR = 1000.0, 0.4, 256


def timings(fn, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return times


def median_time(fn, repeats):
    return statistics.median(timings(fn, repeats))


# ---------------------------------------------------------------- the baseline of issue 4
@njit(cache=True)
def dense_newmark(q, v, a, M, C, K, f_static, uc, us, shaft, ring, n_balls, stiffness, clearance,
                  cage_speed, speed, dt, beta, gamma, n_steps, tol):
    """Straightforward Newmark: full Newton on all DOFs, a dense solve per iteration."""
    n = q.shape[0]
    K_lin = M / (beta * dt * dt) + gamma / (beta * dt) * C + K
    iterations = 0
    for step in range(n_steps):
        t = (step + 1) * dt
        q_pred = q + dt * v + dt * dt * (0.5 - beta) * a
        v_pred = v + dt * (1.0 - gamma) * a
        f = f_static + np.cos(speed * t) * uc + np.sin(speed * t) * us
        q_new = q_pred + beta * dt * dt * a
        for it in range(50):
            iterations += 1
            a_new = (q_new - q_pred) / (beta * dt * dt)
            v_new = v_pred + gamma * dt * a_new
            r = M @ a_new + C @ v_new + K @ q_new - f
            KT = K_lin.copy()
            for k in range(n_balls.shape[0]):
                x = q_new[shaft[k, 0]] - q_new[ring[k, 0]]
                y = q_new[shaft[k, 1]] - q_new[ring[k, 1]]
                fx = fy = kxx = kxy = kyy = 0.0
                for j in range(n_balls[k]):
                    th = cage_speed[k] * t + 2.0 * np.pi * j / n_balls[k]
                    c, s = np.cos(th), np.sin(th)
                    d = x * c + y * s - clearance[k]
                    if d > 0.0:
                        fx -= stiffness[k] * d**1.5 * c
                        fy -= stiffness[k] * d**1.5 * s
                        kk = 1.5 * stiffness[k] * d**0.5
                        kxx += kk * c * c
                        kxy += kk * c * s
                        kyy += kk * s * s
                idx = (shaft[k, 0], shaft[k, 1], ring[k, 0], ring[k, 1])
                fb = (fx, fy, -fx, -fy)
                kt = ((kxx, kxy), (kxy, kyy))
                for p in range(4):
                    r[idx[p]] -= fb[p]
                    for s_ in range(4):
                        sign = 1.0 if (p < 2) == (s_ < 2) else -1.0
                        KT[idx[p], idx[s_]] += sign * kt[p % 2][s_ % 2]
            dq = np.linalg.solve(KT, -r)
            q_new += dq
            if np.max(np.abs(dq)) <= tol:
                break
        a = (q_new - q_pred) / (beta * dt * dt)
        v = v_pred + gamma * dt * a
        q = q_new
    return q, iterations


def setup():
    rotor = rl.paper_rotor("table3")
    eom = rl.equations_of_motion(rotor, SPEED, H=H)
    eq = rl.static_equilibrium(rotor, H=H, speed=SPEED)
    return rotor, eom, eq.q.copy(), np.zeros(rotor.n_dof), 2 * np.pi / SPEED / SPR


def per_step(solver, eom, q0, v0, dt, revolutions, repeats, *, warmup=True):
    """Median and best time per step, us. ``warmup`` runs the solver once untimed first (a compiled
    solver compiles or loads its kernel then); a plain-numpy solver needs none."""
    plan = RecordPlan(n_steps=revolutions * SPR, start=0, decimate=1, steps_per_rev=SPR, first_rev=0,
                      dofs=(4, 5))
    run = lambda: solver(eom, q0, v0, 0.0, dt, plan)     # noqa: E731
    if warmup:
        run()                                             # compile / warm up
    times = np.array(timings(run, repeats)) / plan.n_steps * 1e6
    return float(np.median(times)), float(times.min())


def dense_per_step(eom, q0, v0, dt, revolutions, repeats):
    c = eom.contacts
    args = (eom.M, eom.C, eom.K, eom.f_static, eom.unbalance_cos, eom.unbalance_sin,
            np.array([b.shaft for b in c]), np.array([b.ring for b in c]), np.array([b.n_balls for b in c]),
            np.array([b.contact_stiffness for b in c]), np.array([b.clearance for b in c]),
            np.array([b.cage_speed for b in c]), SPEED, dt, 0.25, 0.5)
    a0 = initial_acceleration(eom, q0, v0, 0.0)
    n = revolutions * SPR
    dense_newmark(q0.copy(), v0.copy(), a0, *args, 10, 1e-17)
    return median_time(lambda: dense_newmark(q0.copy(), v0.copy(), a0, *args, n, 1e-17), repeats) / n * 1e6


def lsoda_ms_per_rev(eom, q0, v0, revolutions):
    n = eom.n_dof
    M_inv = np.linalg.inv(eom.M)

    def rhs(t, y):
        q, v = y[:n], y[n:]
        f = eom.external_force(t) + eom.contact_force(q, t) - eom.C @ v - eom.K @ q
        return np.concatenate([v, M_inv @ f])

    def jac(t, y):
        K_c = eom.contact_tangent(y[:n], t)
        return np.block([[np.zeros((n, n)), np.eye(n)], [-M_inv @ (eom.K + K_c), -M_inv @ eom.C]])

    T = 2 * np.pi / SPEED
    atol = np.concatenate([np.full(n, 1e-11), np.full(n, 1e-11 * SPEED)])
    t = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, revolutions * T), np.concatenate([q0, v0]), method="LSODA", jac=jac,
                    rtol=1e-6, atol=atol)
    elapsed = time.perf_counter() - t
    if not sol.success:
        raise RuntimeError(f"LSODA failed: {sol.message}")
    return elapsed / revolutions * 1e3, sol.nfev


def sweep_seconds(rotor, n_speeds, revolutions, discard):
    speeds = np.linspace(500.0, 2500.0, n_speeds)
    run = lambda: rl.bifurcation(rotor, "speed", speeds, H=0.0, revolutions=revolutions,  # noqa: E731
                                 discard=discard, cache=False, progress=False, n_jobs=2)
    t = time.perf_counter()
    run()
    return time.perf_counter() - t


def slider_seconds(rotor, repeats):
    values = iter(np.linspace(2e-5, 6e-5, repeats + 1))

    def update():
        r = rotor.with_parameter("clearance", next(values))
        resp = rl.simulate(r, SPEED, H=H, revolutions=100, discard=50, record=["disc1"])
        rl.orbit(resp, "disc1")
        resp.poincare("disc1")
        rl.spectrum(resp, "disc1", "x")

    update()                            # the first call (kernels loaded) is not a slider update
    return median_time(update, repeats)


def empty_chunk_us(eom, q0, v0, dt, calls=2000):
    """Fixed cost of one chunk, us: a call of the compiled kernel that runs no step (dispatch of its
    arguments, its work arrays, the ball-angle reset), plus the Python loop of ``newmark_fast``."""
    from rotorlab.newmark import NEWTON_MAX_ITER, NEWTON_RTOL
    from rotorlab.newmark_fast import _ball_angles, newmark_kernel, prepare

    p = prepare(eom, dt, 0.25, 0.5, SPR)
    nb = len(eom.contacts)
    q, v = q0.copy(), v0.copy()
    a = initial_acceleration(eom, q, v, np.zeros(nb))
    rec = np.empty((1, 2))
    F = [np.zeros(2 * nb) for _ in range(3)]
    counters = np.zeros(2, dtype=np.int64)
    dofs = np.array([4, 5], dtype=np.int64)
    no_tangents, no_growth = np.zeros((0, 2 * eom.n_dof)), np.zeros((0, 0))
    cos_b, sin_b = _ball_angles(eom)

    def call():
        for _ in range(calls):
            out = newmark_kernel(q=q, v=v, a=a, **p, cage0=np.zeros(nb), dt=dt, beta=0.25, gamma=0.5,
                                 step0=SPR, n_end=SPR, steps_per_rev=SPR, rec_dofs=dofs, start=0, decimate=1,
                                 first_rev=0, q_rec=rec, v_rec=rec, q_rev=rec, v_rev=rec, newton_rtol=NEWTON_RTOL,
                                 max_iter=NEWTON_MAX_ITER, F=F[0], F_old=F[1], F_old2=F[2], counters=counters,
                                 T=no_tangents, Ta=no_tangents[:, :0], growth=no_growth, cos_b=cos_b, sin_b=sin_b)
            min(out[1], 10 ** 9)
    call()
    return min(timings(call, 5)) / calls * 1e6


def chunk_overhead(eom, q0, v0, dt, revolutions, repeats):
    """Fixed cost per chunk (us) and the overhead of the default chunks, derived and direct (%)."""
    plan = RecordPlan(n_steps=revolutions * SPR, start=0, decimate=1, steps_per_rev=SPR, first_rev=0,
                      dofs=(4, 5))

    def run(chunk):
        return lambda: newmark_fast(eom, q0, v0, 0.0, dt, plan, chunk_steps=chunk)

    unbroken, default = [], []
    run(None)()
    for _ in range(repeats):              # interleaved, so that a change of machine load hits both
        unbroken += timings(run(plan.n_steps), 1)
        default += timings(run(None), 1)
    t_unbroken, t_default = statistics.median(unbroken), statistics.median(default)
    us_per_chunk = empty_chunk_us(eom, q0, v0, dt)
    chunk_seconds = min(unbroken) / plan.n_steps * CHUNK_STEPS
    return {"us_per_chunk": us_per_chunk, "chunk_seconds": chunk_seconds,
            "chunk_overhead_percent": 100 * us_per_chunk * 1e-6 / chunk_seconds,
            "chunk_overhead_direct_percent": 100 * (t_default / t_unbroken - 1.0),
            "chunk_run_revolutions": revolutions, "chunk_steps_default": CHUNK_STEPS}


def interrupt_latency_seconds(cache_dir):
    """Seconds from SIGINT to the end of a process busy in ``simulate(revolutions=40000)``."""
    import signal

    code = ("import time, rotorlab as rl; r = rl.paper_rotor('table3'); "
            "rl.simulate(r, 1000.0, revolutions=3, discard=0); print('ready', flush=True)\n"
            "try:\n    rl.simulate(r, 1000.0, H=0.4, revolutions=40000, discard=39990)\n"
            "except KeyboardInterrupt:\n    print(repr(time.time()), flush=True); raise")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache_dir))
    proc = subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    proc.stdout.readline()
    time.sleep(2.0)                       # well inside the run (about 10 s of work)
    t = time.time()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    if "KeyboardInterrupt" not in err or not out.strip():
        raise RuntimeError(f"the run did not stop with KeyboardInterrupt: {err[-300:]}")
    return float(out.strip().splitlines()[-1]) - t


def first_call_seconds(cache_dir):
    code = ("import time, json; t0 = time.perf_counter(); import rotorlab as rl; t1 = time.perf_counter(); "
            "rl.simulate(rl.paper_rotor('table3'), 1000.0, revolutions=2, discard=0); "
            "t2 = time.perf_counter(); print(json.dumps({'import': t1 - t0, 'first_call': t2 - t1}))")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache_dir))
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats, within 45 s")
    parser.add_argument("--json", action="store_true", help="print one JSON line")
    args = parser.parse_args(argv)
    quick = args.quick

    rotor, eom, q0, v0, dt = setup()
    res = {"load_average_1min": os.getloadavg()[0]}   # other users of this machine's cores
    res["us_per_step_fast"], res["us_per_step_fast_best"] = per_step(
        newmark_fast, eom, q0, v0, dt, 40 if quick else 100, 5 if quick else 9)
    res["us_per_step_reference"], _ = per_step(newmark_reference, eom, q0, v0, dt, 2 if quick else 5,
                                               1 if quick else 3)
    res["us_per_step_dense_numba"] = dense_per_step(eom, q0, v0, dt, 10 if quick else 40, 3 if quick else 5)
    ms_rev, nfev = lsoda_ms_per_rev(eom, q0, v0, 1 if quick else 3)
    res["ms_per_rev_lsoda"] = ms_rev
    res["lsoda_rhs_calls_per_rev"] = nfev / (1 if quick else 3)
    fast_ms_rev = res["us_per_step_fast"] * SPR / 1e3
    res["speedup_vs_reference"] = res["us_per_step_reference"] / res["us_per_step_fast"]
    res["speedup_vs_dense_numba"] = res["us_per_step_dense_numba"] / res["us_per_step_fast"]
    res["speedup_vs_lsoda"] = res["ms_per_rev_lsoda"] / fast_ms_rev
    # --quick sweeps 41 of the 81 speeds and scales up (conservative: the pool start-up is scaled too)
    n_sweep = 41 if quick else 81
    res["sweep_seconds"] = sweep_seconds(rotor, n_sweep, 300, 200) * 81 / n_sweep
    res["sweep_speeds_measured"] = n_sweep
    res["slider_seconds"] = slider_seconds(rotor, 3 if quick else 7)
    res.update(chunk_overhead(eom, q0, v0, dt, 400 if quick else 2000, 3 if quick else 5))
    res["interrupt_latency_seconds"] = interrupt_latency_seconds(os.environ["NUMBA_CACHE_DIR"])
    warm = first_call_seconds(os.environ["NUMBA_CACHE_DIR"])
    res["import_seconds"] = warm["import"]
    res["first_call_seconds"] = warm["first_call"]
    if not quick:
        with tempfile.TemporaryDirectory() as empty:
            res["first_call_cold_seconds"] = first_call_seconds(empty)["first_call"]
    res["steps_per_rev"] = SPR
    res["speed_rad_s"] = SPEED
    res["H"] = H
    res["quick"] = quick

    if args.json:
        print(json.dumps({k: (round(v, 4) if isinstance(v, float) else v) for k, v in res.items()}))
        return
    print(f"Newmark benchmark, table3 rotor (28 DOF), {SPEED:g} rad/s, H = {H}, {SPR} steps/rev"
          f"{' (quick)' if quick else ''}")
    print(f"  fast                 {res['us_per_step_fast']:10.3f} us/step   "
          f"(best {res['us_per_step_fast_best']:.3f}; load average {res['load_average_1min']:.2f} "
          f"on {os.cpu_count()} cores)")
    print(f"  reference (numpy)    {res['us_per_step_reference']:10.1f} us/step   "
          f"x{res['speedup_vs_reference']:.0f}")
    print(f"  dense numba Newton   {res['us_per_step_dense_numba']:10.2f} us/step   "
          f"x{res['speedup_vs_dense_numba']:.1f}")
    print(f"  scipy LSODA          {res['ms_per_rev_lsoda']:10.1f} ms/rev    x{res['speedup_vs_lsoda']:.0f}"
          f"   ({res['lsoda_rhs_calls_per_rev']:.0f} rhs calls/rev)")
    print(f"  sweep 81 x 300 rev   {res['sweep_seconds']:10.2f} s (2 cores"
          f"{'; 41 speeds measured, scaled' if quick else ''})")
    print(f"  slider update        {res['slider_seconds']:10.3f} s")
    print(f"  chunks               {res['chunk_overhead_percent']:10.3f} % overhead "
          f"({res['us_per_chunk']:.1f} us per chunk of {res['chunk_steps_default']} steps, "
          f"{res['chunk_seconds']:.3f} s; direct comparison {res['chunk_overhead_direct_percent']:+.2f} %)")
    print(f"  Ctrl-C latency       {res['interrupt_latency_seconds']:10.3f} s")
    print(f"  first call           {res['first_call_seconds']:10.2f} s (warm cache; import "
          f"{res['import_seconds']:.2f} s)")
    if "first_call_cold_seconds" in res:
        print(f"  first call, no cache {res['first_call_cold_seconds']:10.2f} s")


if __name__ == "__main__":
    main()
