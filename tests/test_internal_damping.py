"""Rotating (internal) damping on the Jeffcott rotor: the threshold omega_n (1 + c_n/c_r) from the
eigenvalues and from time runs on each side of it."""
import math

import numpy as np
import pytest
from scipy import optimize

import rotorlab as rl
from rotorlab.jeffcott import JeffcottRotor


def rotor(c_r=100.0, zeta=0.01):
    return JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=zeta, eccentricity=0.0, rotating_damping=c_r)


def growth(r, speed):
    return float(r.eigenvalues(speed)[0].real)


@pytest.mark.parametrize("c_r,zeta", [(100.0, 0.01), (20.0, 0.02), (300.0, 0.005)])
def test_threshold_from_the_eigenvalues_is_the_closed_form(c_r, zeta):
    r = rotor(c_r, zeta)
    closed = r.stability_threshold()
    c_n = 2 * zeta * math.sqrt(1e6 * 10.0)
    assert closed == pytest.approx(math.sqrt(1e5) * (1 + c_n / c_r), rel=1e-12)
    found = optimize.brentq(lambda w: growth(r, w), 0.5 * closed, 2.0 * closed, xtol=1e-10)
    assert found == pytest.approx(closed, rel=1e-8)
    # at the threshold the unstable mode whirls forward at omega_n
    lam = r.eigenvalues(closed)[0]
    assert abs(lam.imag) == pytest.approx(math.sqrt(1e5), rel=1e-8)


def test_without_rotating_damping_the_rotor_is_stable_at_every_speed():
    r = rotor(0.0)
    assert math.isinf(r.stability_threshold())
    assert all(growth(r, w) < 0 for w in (100.0, 1e3, 1e4))
    # and the old equations are unchanged
    old = JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.01, eccentricity=0.0)
    e_new, e_old = r.equations(800.0), old.equations(800.0)
    assert np.array_equal(e_new.K, e_old.K) and np.array_equal(e_new.C, e_old.C)


def test_the_synchronous_response_does_not_feel_the_rotating_damper():
    # a circular synchronous orbit does not move relative to the shaft's frame: c_r does nothing
    r = JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.05, eccentricity=1e-5, rotating_damping=200.0)
    speed = 400.0
    resp = rl.simulate(r, speed, revolutions=200, discard=190, steps_per_rev=256)
    x = resp.displacement("disc", "x")
    X = r.unbalance_response(speed)[0]
    assert np.max(np.abs(x)) == pytest.approx(abs(X), rel=2e-3)


def log_slope(resp):
    radius = np.hypot(resp.displacement("disc", "x"), resp.displacement("disc", "y"))
    t = resp.t
    late = t > t[0] + 0.5 * (t[-1] - t[0])
    return np.polyfit(t[late], np.log(radius[late]), 1)[0]


@pytest.mark.parametrize("factor", [0.8, 1.2])
def test_growth_rate_of_a_time_run_matches_the_eigenvalue(factor):
    r = rotor(100.0, 0.01)
    speed = factor * r.stability_threshold()
    start = rl.State(np.array([1e-5, 0.0]), np.zeros(2))
    resp = rl.simulate(r, speed, revolutions=160, discard=0, steps_per_rev=128, initial_state=start)
    slope = log_slope(resp)
    expected = growth(r, speed)
    assert np.sign(slope) == np.sign(expected) == (1 if factor > 1 else -1)
    assert slope == pytest.approx(expected, rel=0.03)


def test_bad_input():
    with pytest.raises(ValueError, match="rotating_damping"):
        JeffcottRotor(mass=1.0, stiffness=1.0, rotating_damping=-1.0)
    with pytest.raises(ValueError, match="isotropic"):
        JeffcottRotor(mass=1.0, stiffness=1.0, stiffness_y=2.0, rotating_damping=1.0).stability_threshold()
    with pytest.raises(ValueError, match="rotating_damping"):
        JeffcottRotor(mass=1.0, stiffness=1.0, stiffness_y=2.0, rotating_damping=1.0).unbalance_response(1.0)
    with pytest.raises(ValueError, match="linear rotor"):
        rl.paper_jeffcott(rotating_damping=1.0).eigenvalues(100.0)


@pytest.mark.parametrize("factor", [0.5, 1.0, 1.5])
def test_growth_rate_is_the_real_part_of_the_forward_root(factor):
    # the forward root of m s^2 + (c_n + c_r) s + k - i c_r Omega = 0, by the quadratic formula
    r = JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.01, eccentricity=0.0, rotating_damping=100.0)
    w = factor * r.stability_threshold()
    m, k, c_r = r.mass, r.stiffness, r.rotating_damping
    c = r.shaft_damping()[0] + c_r
    roots = (-c + np.array([1, -1]) * np.sqrt(complex(c * c - 4 * m * (k - 1j * c_r * w)))) / (2 * m)
    forward = roots[np.argmax(roots.imag)]
    assert r.growth_rate(w) == pytest.approx(forward.real, abs=1e-9 * abs(forward))
    if factor == 1.0:                            # zero at the closed-form threshold
        assert abs(r.growth_rate(w)) < 1e-9
    else:
        assert np.sign(r.growth_rate(w)) == np.sign(factor - 1.0)
    with pytest.raises(ValueError, match="speed"):
        r.growth_rate(-1.0)
