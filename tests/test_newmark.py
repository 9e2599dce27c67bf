"""Newmark-beta on oscillators: closed forms, second-order convergence, energy conservation,
and the reference and fast solvers agreeing."""
import dataclasses

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.newmark import RecordPlan, newmark_reference, oscillator_equations
from rotorlab.newmark_fast import newmark_fast

SOLVERS = {"reference": newmark_reference, "fast": newmark_fast}


def run(solver, eom, q0, v0, dt, n_steps, steps_per_rev=None, beta=0.25, gamma=0.5):
    spr = steps_per_rev or n_steps
    plan = RecordPlan(n_steps=n_steps, start=0, decimate=1, steps_per_rev=spr, first_rev=0)
    return SOLVERS[solver](eom, np.atleast_1d(q0).astype(float), np.atleast_1d(v0).astype(float), 0.0, dt,
                           plan, beta, gamma)


@pytest.mark.parametrize("solver", SOLVERS)
def test_undamped_free_oscillation_matches_the_discrete_closed_form(solver):
    """Average acceleration = trapezoidal rule: q_n = cos(n theta), tan(theta / 2) = omega dt / 2."""
    omega, dt, n = 3.0, 0.05, 400
    out = run(solver, oscillator_equations(1.0, 0.0, omega**2), 1.0, 0.0, dt, n)
    theta = 2.0 * np.arctan(omega * dt / 2.0)
    q = np.append(out.q_record[:, 0], out.q[0])
    assert np.allclose(q, np.cos(theta * np.arange(n + 1)), rtol=0, atol=1e-12)
    # and it approaches the exact cos(omega t): the period error is (omega dt)^2 / 12
    assert abs(theta / dt - omega) / omega == pytest.approx((omega * dt)**2 / 12, rel=0.01)


@pytest.mark.parametrize("solver", SOLVERS)
def test_damped_free_oscillation_against_closed_form(solver):
    m, c, k = 2.0, 0.4, 50.0
    wn, zeta = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
    wd = wn * np.sqrt(1 - zeta**2)
    dt, n = 2e-3, 3000
    out = run(solver, oscillator_equations(m, c, k), 1.0, 0.0, dt, n)
    t = dt * np.arange(n)
    exact = np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta * wn / wd * np.sin(wd * t))
    assert np.max(np.abs(out.q_record[:, 0] - exact)) < 5e-4


@pytest.mark.parametrize("solver", SOLVERS)
def test_forced_steady_state_against_closed_form(solver):
    m, c, k, F, w = 1.0, 1.2, 100.0, 3.0, 7.0
    spr = 256
    dt = 2 * np.pi / w / spr
    revolutions = 40                  # transient decays as exp(-0.6 t): e^-21 after 40 periods
    out = run(solver, oscillator_equations(m, c, k, force=F, frequency=w), 0.0, 0.0, dt, revolutions * spr,
              steps_per_rev=spr)
    X = F / (k - m * w**2 + 1j * c * w)
    t = dt * np.arange(revolutions * spr)
    exact = np.real(X * np.exp(1j * w * t))
    last = slice(-spr, None)
    assert np.max(np.abs(out.q_record[last, 0] - exact[last])) < 2e-3 * abs(X)


def test_second_order_convergence_in_dt():
    m, c, k = 1.0, 0.3, 40.0
    wn, zeta = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
    wd = wn * np.sqrt(1 - zeta**2)
    T = 3.0
    exact = np.exp(-zeta * wn * T) * (np.cos(wd * T) + zeta * wn / wd * np.sin(wd * T))
    errors = []
    for n in (300, 600, 1200, 2400):
        out = run("fast", oscillator_equations(m, c, k), 1.0, 0.0, T / n, n)
        errors.append(abs(out.q[0] - exact))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all(ratios > 3.8) and np.all(ratios < 4.2), ratios


def test_first_order_with_numerical_damping_when_gamma_exceeds_half():
    """gamma > 1/2 damps numerically and drops to first order: a real check that gamma is used."""
    m, k = 1.0, 40.0
    T = 3.0
    errs = []
    for n in (600, 1200, 2400):
        out = run("fast", oscillator_equations(m, 0.0, k), 1.0, 0.0, T / n, n, beta=0.3025, gamma=0.6)
        errs.append(abs(out.q[0] - np.cos(np.sqrt(k) * T)))
    assert 1.7 < errs[0] / errs[1] < 2.3 and 1.7 < errs[1] / errs[2] < 2.3


def _undamped_rotor_equations(speed):
    rotor = rl.paper_rotor("table1", damping_ratios=(0.0, 0.0), support_damping=0.0, gravity=0.0)
    eom = rl.equations_of_motion(rotor, speed, H=0.0, yaw_rate=0.0)
    return dataclasses.replace(eom, f_static=np.zeros(rotor.n_dof))


@pytest.mark.parametrize("solver", SOLVERS)
def test_average_acceleration_conserves_energy_of_undamped_gyroscopic_rotor(solver):
    speed = 1500.0
    eom = _undamped_rotor_equations(speed)
    assert np.allclose(eom.C, -eom.C.T) and np.abs(eom.C).max() > 0     # pure gyroscopics
    rng = np.random.default_rng(4)
    q0 = rng.normal(0, 1e-5, eom.n_dof)
    v0 = rng.normal(0, 1e-3, eom.n_dof)
    spr = 64
    out = run(solver, eom, q0, v0, 2 * np.pi / speed / spr, 20 * spr, steps_per_rev=spr)

    def energy(q, v):
        return 0.5 * v @ eom.M @ v + 0.5 * q @ eom.K @ q

    E = np.array([energy(q, v) for q, v in zip(out.q_record, out.v_record)])
    assert np.max(np.abs(E - E[0])) < 1e-10 * E[0]
    # the same run with gamma > 1/2 loses energy: the check can fail
    lossy = run(solver, eom, q0, v0, 2 * np.pi / speed / spr, 20 * spr, spr, beta=0.36, gamma=0.7)
    assert energy(lossy.q, lossy.v) < 0.99 * E[0]


def test_reference_and_fast_agree_on_oscillators():
    eom = oscillator_equations(1.5, 0.2, 30.0, force=2.0, frequency=4.0)
    spr = 100
    dt = 2 * np.pi / 4.0 / spr
    a = run("reference", eom, 0.1, -0.2, dt, 10 * spr, spr)
    b = run("fast", eom, 0.1, -0.2, dt, 10 * spr, spr)
    assert np.allclose(a.q_record, b.q_record, rtol=0, atol=1e-13)
    assert np.allclose(a.v_record, b.v_record, rtol=0, atol=1e-12)


def test_record_plan_counts():
    plan = RecordPlan(n_steps=10 * 8, start=3 * 8, decimate=3, steps_per_rev=8, first_rev=3)
    kept = [k for k in range(plan.n_steps) if k >= plan.start and (k - plan.start) % plan.decimate == 0]
    assert plan.n_record == len(kept)
    assert plan.n_per_rev == 7
    eom = oscillator_equations(1.0, 0.1, 4.0)
    a = newmark_fast(eom, np.ones(1), np.zeros(1), 0.0, 0.01, plan)
    b = newmark_reference(eom, np.ones(1), np.zeros(1), 0.0, 0.01, plan)
    full = run("fast", eom, 1.0, 0.0, 0.01, plan.n_steps)
    assert np.allclose(a.q_record[:, 0], full.q_record[kept, 0], rtol=0, atol=1e-15)
    assert np.allclose(b.q_record[:, 0], full.q_record[kept, 0], rtol=0, atol=1e-12)
    assert np.allclose(a.q_per_rev[:, 0], full.q_record[24::8, 0], rtol=0, atol=1e-15)


@pytest.mark.parametrize("beta, gamma, name", [(0.0, 0.5, "beta"), (0.6, 0.5, "beta"), (0.25, 0.4, "gamma"),
                                               (0.25, float("nan"), "gamma")])
def test_bad_newmark_parameters(beta, gamma, name):
    with pytest.raises(ValueError, match=name):
        run("fast", oscillator_equations(1.0, 0.0, 1.0), 1.0, 0.0, 0.1, 10, beta=beta, gamma=gamma)


def test_fast_solver_passes_every_kernel_argument_by_name(monkeypatch):
    """No argument of the 38-parameter kernel travels by position, so two cannot swap silently;
    and the by-name call still gives the reference solver's run on the nonlinear rotor."""
    import inspect

    from rotorlab import newmark_fast as nf

    params = set(inspect.signature(nf.newmark_kernel.py_func).parameters)
    calls = []
    real = nf.newmark_kernel

    def by_name_only(**kw):               # a positional argument would raise TypeError here
        calls.append(set(kw))
        return real(**kw)

    monkeypatch.setattr(nf, "newmark_kernel", by_name_only)
    rotor = rl.paper_rotor("table3")
    point = rl.OperatingPoint(rotor, 1000.0, rl.pull_up(1.0), steps_per_rev=64, beta=0.3, gamma=0.6)
    fast = rl.simulate(point, revolutions=3, discard=0)
    assert calls and all(c == params for c in calls)
    ref = rl.simulate(dataclasses.replace(point, solver="reference"), revolutions=3, discard=0)
    assert np.allclose(fast.q_record, ref.q_record, rtol=1e-9, atol=1e-13)
