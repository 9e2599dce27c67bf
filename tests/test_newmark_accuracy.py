"""rotorlab.newmark_accuracy: the closed forms of the Newmark step against the solvers' own steps."""
import math

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import newmark_accuracy as na
from rotorlab.newmark import RecordPlan, newmark_reference, oscillator_equations

RULES = [(0.25, 0.5), (1 / 6, 0.5), (1 / 12, 0.5), (0.3025, 0.6)]


def step_matrix(beta, gamma, omega_dt):
    """The amplification matrix on (u, dt v), built column by column from one step of the reference solver."""
    omega = 2 * math.pi
    dt = omega_dt / omega
    eom = oscillator_equations(1.0, 0.0, omega**2)
    plan = RecordPlan(n_steps=1, start=0, decimate=1, steps_per_rev=1, first_rev=0)
    columns = []
    for u0, s0 in ((1.0, 0.0), (0.0, 1.0)):
        out = newmark_reference(eom, np.array([u0]), np.array([s0 / dt]), 0.0, dt, plan, beta, gamma)
        columns.append([out.q[0], dt * out.v[0]])
    return np.array(columns).T


@pytest.mark.parametrize("beta, gamma", RULES)
@pytest.mark.parametrize("omega_dt", [0.05, 0.7, 2.0, 3.3, 8.0, 50.0])
def test_invariants_and_radius_are_those_of_the_solvers_step(beta, gamma, omega_dt):
    A = step_matrix(beta, gamma, omega_dt)
    a1, a2 = na.amplification_invariants(beta, gamma, omega_dt)
    assert np.isclose(a1, np.trace(A) / 2, rtol=1e-12, atol=1e-14)
    assert np.isclose(a2, np.linalg.det(A), rtol=1e-12, atol=1e-14)
    assert np.isclose(na.spectral_radius(beta, gamma, omega_dt), np.abs(np.linalg.eigvals(A)).max(), rtol=1e-10)


def test_stability_limits_of_the_conditional_rules():
    for beta in (1 / 6, 1 / 12):                 # Omega_crit = 1 / sqrt(gamma / 2 - beta)
        crit = 1 / math.sqrt(0.25 - beta)
        assert na.spectral_radius(beta, 0.5, 0.999 * crit) <= 1 + 1e-12
        assert na.spectral_radius(beta, 0.5, 1.001 * crit) > 1
    assert np.all(na.spectral_radius(0.25, 0.5, np.logspace(-2, 4, 50)) <= 1 + 1e-12)   # unconditional


def test_average_acceleration_turns_by_twice_the_arctangent_of_half_the_step():
    omega_dt = np.array([0.1, 0.5, 1.0, 2.0])
    ratio, decay = na.period_ratio_and_decay(0.25, 0.5, omega_dt)
    assert np.allclose(ratio, omega_dt / (2 * np.arctan(omega_dt / 2)), rtol=1e-13)
    assert np.allclose(decay, 1.0, rtol=1e-13)
    small = 1e-2                                    # period error Omega^2 / 12 at small steps
    assert np.isclose(na.period_ratio_and_decay(0.25, 0.5, small)[0] - 1, small**2 / 12, rtol=1e-3)


@pytest.mark.parametrize("beta, gamma", RULES)
def test_measured_period_and_decay_follow_the_closed_form(beta, gamma):
    t, u, v = na.oscillator_run(beta, gamma, 16, 50, solver="reference")
    measured = na.measured_period_and_decay(t, u, v)
    closed = na.period_ratio_and_decay(beta, gamma, 2 * np.pi / 16)
    assert abs(measured[0] - closed[0]) < 1e-4
    assert abs(measured[1] - closed[1]) < 1e-3


def test_fast_and_reference_runs_agree():
    fast = na.oscillator_run(0.25, 0.5, 32, 8, damping=0.6, force=1.0, frequency=5.0, u0=0.0)
    ref = na.oscillator_run(0.25, 0.5, 32, 8, damping=0.6, force=1.0, frequency=5.0, u0=0.0, solver="reference")
    assert np.allclose(fast[1], ref[1], rtol=0, atol=1e-12 * np.abs(ref[1]).max())


def test_measured_growth_tends_to_the_spectral_radius():
    beta, gamma, omega_dt = 1 / 6, 0.5, 3.6          # just beyond 2 sqrt 3: a growth the run can hold
    errors = [abs(na.measured_growth(beta, gamma, omega_dt, n_steps=n) / na.spectral_radius(beta, gamma, omega_dt) - 1)
              for n in (10, 100, 1000)]
    assert errors[0] > errors[1] > errors[2] and errors[2] < 5e-3        # the start's share fades as 1/n


def test_forced_exact_solves_the_equation_from_rest():
    omega, zeta, w, F = 2 * math.pi, 0.05, 0.8 * 2 * math.pi, 1.0
    h = 1e-4
    t = np.linspace(0.1, 5.0, 50)
    u = lambda s: na.forced_oscillator_exact(s, damping_ratio=zeta, force=F, frequency=w)
    ddu = (u(t + h) - 2 * u(t) + u(t - h)) / h**2
    du = (u(t + h) - u(t - h)) / (2 * h)
    residual = ddu + 2 * zeta * omega * du + omega**2 * u(t) - F * np.cos(w * t)
    assert np.max(np.abs(residual)) < 1e-5 * F
    assert abs(u(np.array([0.0]))[0]) < 1e-15 and abs((u(np.array([h])) - u(np.array([-h])))[0] / (2 * h)) < 1e-8


def test_forced_runs_converge_at_second_order():
    omega, zeta, w = 2 * math.pi, 0.05, 0.8 * 2 * math.pi
    errors = []
    for n in (64, 128, 256):
        t, u, _ = na.oscillator_run(0.25, 0.5, n, 8, damping=2 * zeta * omega, force=1.0, frequency=w, u0=0.0)
        exact = na.forced_oscillator_exact(t, damping_ratio=zeta, force=1.0, frequency=w)
        errors.append(np.max(np.abs(u - exact)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - 2) < 0.1)


def test_orbit_convergence_is_second_order_on_a_regular_point(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    e = na.orbit_convergence(rl.paper_rotor("table3", clearance=5e-6), 1000.0, revolutions=12, steps=[64, 128],
                             reference_steps=1024, compared_revolutions=2)
    assert 3.2 < e[0] / e[1] < 4.8
    again = na.orbit_convergence(rl.paper_rotor("table3", clearance=5e-6), 1000.0, revolutions=12, steps=[64, 128],
                                 reference_steps=1024, compared_revolutions=2)
    assert np.array_equal(e, again) and len(list((tmp_path / "simulate").glob("*.npz"))) == 3


@pytest.mark.parametrize("call, name", [
    (lambda: na.spectral_radius(0.0, 0.5, 1.0), "beta"),
    (lambda: na.spectral_radius(0.25, 0.4, 1.0), "gamma"),
    (lambda: na.spectral_radius(0.25, 0.5, -1.0), "omega_dt"),
    (lambda: na.spectral_radius(0.25, 0.5, float("nan")), "omega_dt"),
    (lambda: na.period_ratio_and_decay(1 / 6, 0.5, 10.0), "omega_dt"),
    (lambda: na.oscillator_run(0.25, 0.5, 1, 5), "steps_per_period"),
    (lambda: na.oscillator_run(0.25, 0.5, 16, 0), "n_periods"),
    (lambda: na.oscillator_run(0.25, 0.5, 16, 2, force=1.0), "frequency"),
    (lambda: na.oscillator_run(0.25, 0.5, 16, 2, damping=-1.0), "damping"),
    (lambda: na.oscillator_run(0.25, 0.5, 16, 2, solver="rk4"), "solver"),
    (lambda: na.measured_period_and_decay([0.0, 1.0], [1.0, 1.0], [0.0, 0.0]), "u"),
    (lambda: na.measured_growth(0.25, 0.5, 1.0, n_steps=0), "n_steps"),
    (lambda: na.forced_oscillator_exact([0.0], damping_ratio=1.0, force=1.0, frequency=1.0), "damping_ratio"),
    (lambda: na.forced_oscillator_exact([0.0], damping_ratio=0.1, force=1.0, frequency=0.0), "frequency"),
    (lambda: na.orbit_convergence(rl.paper_rotor("table3"), 1000.0, revolutions=5, steps=[48], samples_per_rev=32,
                                         compared_revolutions=2), "steps"),
    (lambda: na.orbit_convergence(rl.paper_rotor("table3"), 1000.0, revolutions=5, steps=[64], compared_revolutions=6),
     "compared_revolutions"),
])
def test_hostile_inputs_are_refused_by_name(call, name):
    with pytest.raises(ValueError, match=name):
        call()
