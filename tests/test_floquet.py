"""Shooting and Floquet multipliers against finite differences, eigenvalues and an independent ODE continuation."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import rotorlab as rl
from rotorlab.floquet import (duffing_equations, follow, lyapunov_exponents, name_crossing,
                              period_map, shoot)
from rotorlab.jeffcott import JeffcottRotor, paper_jeffcott

# Holmes' double-well Duffing oscillator x'' + 0.3 x' - x + x^3 = gamma cos(1.2 t)
DAMPING, STIFFNESS, CUBIC, FREQUENCY = 0.3, -1.0, 1.0, 1.2


def scaled_fd_jacobian(eom, z, h, **kw):
    """Central differences of the map in the scaled state (q, v / Omega)."""
    n = eom.n_dof
    W = np.concatenate([np.ones(n), np.full(n, 1.0 / eom.speed)])
    cols = []
    for e in np.eye(2 * n):
        plus = period_map(eom, z + h * e / W, jacobian=False, **kw)[0]
        minus = period_map(eom, z - h * e / W, jacobian=False, **kw)[0]
        cols.append(W * (plus - minus) / (2 * h))
    _, Phi = period_map(eom, z, **kw)
    return np.column_stack(cols), W[:, None] * Phi / W[None, :]


def test_monodromy_matches_finite_differences_of_the_map_paper_rotor():
    rotor = rl.paper_rotor("table3", clearance=5e-6)
    eom = rl.equations_of_motion(rotor, 1010.0, cage="frozen")
    st = rl.static_equilibrium(rotor).state
    z, _ = period_map(eom, np.concatenate([st.q, st.v]), periods=100, jacobian=False)
    errors = []
    for h in (1e-8, 1e-9):
        fd, Phi = scaled_fd_jacobian(eom, z, h)
        errors.append(np.max(np.abs(fd - Phi)) / np.max(np.abs(Phi)))
    assert errors[-1] < 1e-6
    assert errors[0] / errors[1] > 50          # the central-difference error falls as h^2: the tangent is exact


def test_monodromy_matches_finite_differences_of_the_map_duffing():
    eom = duffing_equations(DAMPING, STIFFNESS, CUBIC, 0.3, FREQUENCY)
    errors = []
    for h in (1e-3, 1e-4):      # below 1e-5 the Newton tolerance of each step (1e-12) dominates
        fd, Phi = scaled_fd_jacobian(eom, np.array([0.4, 0.3]), h, steps_per_rev=128)
        errors.append(np.max(np.abs(fd - Phi)) / np.max(np.abs(Phi)))
    assert errors[-1] < 1e-7
    assert errors[0] / errors[1] > 50


@pytest.mark.parametrize("steps_per_rev", [64, 128])
def test_linear_rotor_multipliers_are_the_trapezoidal_image_of_its_eigenvalues(steps_per_rev):
    """Average-acceleration Newmark is the trapezoidal rule: mu = ((1 + lam h/2)/(1 - lam h/2))^N exactly."""
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    speed = 800.0
    orbit = shoot(rl.equations_of_motion(rotor, speed), np.zeros(2 * rotor.n_dof), steps_per_rev=steps_per_rev)
    assert orbit.converged and orbit.stable
    lam = rl.modal(rotor, speed).eigenvalues
    h = 2 * math.pi / speed / steps_per_rev
    cayley = ((1 + lam * h / 2) / (1 - lam * h / 2)) ** steps_per_rev
    for mu in np.concatenate([cayley, np.conj(cayley)]):
        assert np.min(np.abs(orbit.multipliers - mu)) < 1e-9


def test_linear_rotor_multipliers_tend_to_exp_lambda_T():
    rotor = rl.paper_rotor("table1")
    speed = 800.0
    T = 2 * math.pi / speed
    lam = rl.modal(rotor, speed, n_modes=4).eigenvalues
    exact = np.exp(lam * T)
    errors = []
    for n in (128, 256, 512):
        orbit = shoot(rl.equations_of_motion(rotor, speed), np.zeros(2 * rotor.n_dof), steps_per_rev=n)
        errors.append(max(np.min(np.abs(orbit.multipliers - mu)) for mu in exact))
    assert errors[-1] < 5e-3
    assert 3.5 < errors[0] / errors[1] < 4.5 and 3.5 < errors[1] / errors[2] < 4.5     # O(dt^2)


def test_shooting_finds_the_jeffcott_unbalance_orbit():
    rotor = JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.05, eccentricity=1e-5)
    speed = 0.9 * rotor.critical_speeds()[0]
    orbit = shoot(rotor.equations(speed), np.zeros(4), steps_per_rev=512)
    X, Y = rotor.unbalance_response(speed)
    assert orbit.converged and orbit.iterations <= 3          # linear: Newton converges in one step
    assert orbit.z[0] == pytest.approx(X.real, rel=1e-4) and orbit.z[1] == pytest.approx(Y.real, abs=1e-4 * abs(X))
    # multipliers of the weightless linear Jeffcott rotor: exp(lambda T), lambda = -zeta wn +- i wd, twice
    wn = rotor.critical_speeds()[0]
    assert np.abs(orbit.multipliers) == pytest.approx(math.exp(-0.05 * wn * 2 * math.pi / speed), rel=1e-4)


def _ode_period_doubling():
    """The Duffing period doubling by an independent route: solve_ivp (DOP853) with its variational equations."""
    def rhs(t, y, force):
        x, v = y[0], y[1]
        P = y[2:].reshape(2, 2)
        J = np.array([[0.0, 1.0], [-STIFFNESS - 3 * CUBIC * x * x, -DAMPING]])
        return np.concatenate([[v, -DAMPING * v - STIFFNESS * x - CUBIC * x**3 + force * np.cos(FREQUENCY * t)],
                               (J @ P).ravel()])

    T = 2 * math.pi / FREQUENCY
    state = {"z": np.array([0.42, 0.33])}

    def multiplier_plus_one(force):
        z = state["z"]
        for _ in range(30):
            sol = solve_ivp(rhs, (0, T), np.concatenate([z, np.eye(2).ravel()]), args=(force,),
                            method="DOP853", rtol=1e-11, atol=1e-12)
            P = sol.y[2:, -1].reshape(2, 2)
            dz = np.linalg.solve(P - np.eye(2), z - sol.y[:2, -1])
            z = z + dz
            if np.max(np.abs(dz)) < 1e-12:
                break
        state["z"] = z
        sol = solve_ivp(rhs, (0, T), np.concatenate([z, np.eye(2).ravel()]), args=(force,), method="DOP853",
                        rtol=1e-11, atol=1e-12)
        return float(np.min(np.linalg.eigvals(sol.y[2:, -1].reshape(2, 2)).real)) + 1.0

    return brentq(multiplier_plus_one, 0.255, 0.27, xtol=1e-10)


def test_duffing_period_doubling_against_an_independent_continuation():
    reference = _ode_period_doubling()            # 0.2655818
    found = []
    for n in (128, 256):
        state = {"z": np.array([0.42, 0.33])}

        def multiplier_plus_one(force):
            orbit = shoot(duffing_equations(DAMPING, STIFFNESS, CUBIC, force, FREQUENCY), state["z"],
                          steps_per_rev=n)
            state["z"] = orbit.z
            return float(np.min(orbit.multipliers.real)) + 1.0

        found.append(brentq(multiplier_plus_one, 0.255, 0.27, xtol=1e-10))
    assert abs(found[-1] - reference) < 3e-5
    assert 3.5 < (found[0] - reference) / (found[1] - reference) < 4.5       # O(dt^2) towards the ODE value
    orbit = shoot(duffing_equations(DAMPING, STIFFNESS, CUBIC, found[-1] + 0.002, FREQUENCY), state["z"],
                  steps_per_rev=256)
    assert name_crossing(orbit.leading) == "period doubling"


def test_continuation_reports_the_first_crossing():
    make = lambda force: duffing_equations(DAMPING, STIFFNESS, CUBIC, force, FREQUENCY)
    branch = follow(make, np.arange(0.25, 0.28, 0.005), np.array([0.44, 0.34]), steps_per_rev=128)
    value, name = branch.first_crossing()
    assert name == "period doubling"
    assert value == pytest.approx(0.26567, abs=3e-4)        # linear interpolation between orbits 0.005 apart


def test_lyapunov_exponents_of_a_linear_rotor_are_the_log_multipliers():
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    eom = rl.equations_of_motion(rotor, 800.0)
    orbit = shoot(eom, np.zeros(2 * rotor.n_dof), steps_per_rev=64)
    spec = lyapunov_exponents(eom, np.zeros(rotor.n_dof), np.zeros(rotor.n_dof), revolutions=300,
                              discard=100, n_exponents=2, steps_per_rev=64)
    expected = np.log(np.abs(orbit.multipliers[:2]))        # one complex pair: the same exponent twice
    assert spec.exponents == pytest.approx(expected, rel=1e-3)


def test_frozen_cage_jeffcott_has_periodic_orbits():
    rotor = paper_jeffcott(clearance=5e-6)
    resp = rl.simulate(rotor, 500.0, revolutions=200, discard=199, cage="frozen")
    z = np.concatenate([resp.final_state.q, resp.final_state.v])
    orbit = shoot(rotor.equations(500.0, cage="frozen"), z, steps_per_rev=128)
    assert orbit.converged and orbit.stable and orbit.residual < 1e-15


def test_bad_input():
    eom = duffing_equations(DAMPING, STIFFNESS, CUBIC, 0.3, FREQUENCY)
    with pytest.raises(ValueError, match="periods"):
        period_map(eom, [0.0, 0.0], periods=0)
    with pytest.raises(ValueError, match="z"):
        period_map(eom, [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="frequency"):
        duffing_equations(DAMPING, STIFFNESS, CUBIC, 0.3, 0.0)
    with pytest.raises(ValueError, match="make_equations"):
        follow(None, [1.0], [0.0, 0.0])
    with pytest.raises(ValueError, match="n_exponents"):
        lyapunov_exponents(eom, [0.0], [0.0], n_exponents=3)


def test_locate_crossing_is_the_continued_bisection_and_agrees_with_the_exact_flow():
    from rotorlab.floquet import locate_crossing
    from rotorlab.oracles import Duffing, periodic_orbit
    make = lambda force: duffing_equations(DAMPING, STIFFNESS, CUBIC, force, FREQUENCY)
    # the same bisection written out by hand: the same trials, so the same root to the last bit
    state = {"z": np.array([0.42, 0.33])}

    def margin(force):
        orbit = shoot(make(force), state["z"], steps_per_rev=256)
        state["z"] = orbit.z
        return float(np.min(orbit.multipliers.real)) + 1.0

    by_hand = brentq(margin, 0.255, 0.27, xtol=1e-10)
    found = locate_crossing(make, 0.255, 0.27, [0.42, 0.33], steps_per_rev=256)
    assert found.value == by_hand and np.array_equal(found.z, state["z"])
    assert abs(np.min(found.multipliers.real) + 1) < 1e-6
    # the exact flow (solve_ivp's period map) puts the doubling within O(dt^2) of Newmark's
    exact = locate_crossing(lambda g: Duffing(DAMPING, STIFFNESS, CUBIC, g, FREQUENCY), 0.255, 0.27, [0.42, 0.33],
                            orbit=periodic_orbit)
    assert abs(exact.value - _ode_period_doubling()) < 1e-8 and abs(found.value - exact.value) < 3e-5
    # a Neimark-Sacker-like crossing: |mu| = 1 of the linear oscillator as its damping changes sign
    from rotorlab.newmark import oscillator_equations
    osc = lambda c: oscillator_equations(1.0, c, 4.0, force=1.0, frequency=1.0)
    circle = locate_crossing(osc, -0.05, 0.1, np.zeros(2), kind="unit circle", steps_per_rev=64, xtol=1e-12)
    assert abs(circle.value) < 1e-10 and name_crossing(circle.multipliers[0]) == "Neimark-Sacker"


@pytest.mark.parametrize("kw, word", [(dict(low=0.27, high=0.255), "low"), (dict(kind="fold"), "kind"),
                                      (dict(low=0.2, high=0.21), "bracket"), (dict(xtol=0.0), "xtol"),
                                      (dict(orbit=3), "orbit")])
def test_locate_crossing_bad_input(kw, word):
    from rotorlab.floquet import locate_crossing
    args = dict(low=0.255, high=0.27, steps_per_rev=64) | kw
    with pytest.raises(ValueError, match=word):
        locate_crossing(lambda g: duffing_equations(DAMPING, STIFFNESS, CUBIC, g, FREQUENCY),
                        args.pop("low"), args.pop("high"), [0.42, 0.33], **args)


def test_monodromy_by_differences_is_the_central_difference_of_the_map(tmp_path, monkeypatch):
    from rotorlab.floquet import monodromy_by_differences
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    eom = duffing_equations(DAMPING, STIFFNESS, CUBIC, 0.3, FREQUENCY)
    z, W = np.array([0.4, 0.3]), np.array([1.0, 1.0 / FREQUENCY])
    errors = []
    for h in (1e-3, 1e-4):
        fd, Phi = scaled_fd_jacobian(eom, z, h, steps_per_rev=128)
        ours = monodromy_by_differences(eom, z, h, scale=W, steps_per_rev=128, cache=True)
        assert np.array_equal(ours, fd)               # the columns written out by hand, to the last bit
        assert np.array_equal(monodromy_by_differences(eom, z, h, scale=W, steps_per_rev=128, cache=True), ours)
        errors.append(np.max(np.abs(ours - Phi)) / np.max(np.abs(Phi)))
    assert errors[-1] < 1e-7 and errors[0] / errors[1] > 50      # O(h^2) towards the tangent's Phi
    for kw, word in ((dict(step=0.0), "step"), (dict(step=1e-4, scale=[1.0, -1.0]), "scale"),
                     (dict(step=1e-4, scale=[1.0]), "scale")):
        with pytest.raises(ValueError, match=word):
            monodromy_by_differences(eom, z, **kw)
