"""Influence-coefficient balancing on the paper's rotor: exact cancellation, recovery of a known unbalance,
least squares over more speeds than planes."""
import numpy as np
import pytest

import rotorlab as rl
from rotorlab.balancing import (as_mass_and_angle, correction_masses, influence_coefficients, readings,
                                residual, unbalances, with_unbalance)

PLANES = ("disc1", "disc2")
SENSORS = ("bearing1", "bearing2")
IMPOSED = {"disc1": 4e-4 * np.exp(0.7j), "disc2": 2.5e-4 * np.exp(-2.1j)}


@pytest.fixture(scope="module")
def rotor():
    return with_unbalance(rl.paper_rotor("table1"), IMPOSED)


def test_two_planes_recover_the_imposed_unbalance(rotor):
    speeds = [250.0, 450.0]
    A = influence_coefficients(rotor, speeds, planes=PLANES, sensors=("bearing1",))
    U = correction_masses(A, readings(rotor, speeds, sensors=("bearing1",)))
    assert np.allclose(U, [-IMPOSED["disc1"], -IMPOSED["disc2"]], rtol=1e-9, atol=0)
    mass, angle = as_mass_and_angle(U, 0.05)
    assert mass[0] == pytest.approx(abs(IMPOSED["disc1"]) / 0.05, rel=1e-9)
    assert angle[0] == pytest.approx(np.degrees(0.7) + 180.0, abs=1e-6)


def test_one_plane_cancels_at_its_speed_only(rotor):
    speed = [300.0]
    A = influence_coefficients(rotor, speed, planes=("disc2",), sensors=("bearing2",))
    V0 = readings(rotor, speed, sensors=("bearing2",))
    U = correction_masses(A, V0)
    left = residual(rotor, U, speed, planes=("disc2",), sensors=("bearing2",))
    assert abs(left[0]) < 1e-12 * abs(V0[0])
    # at another speed the single plane leaves vibration (the unbalance sits in two planes)
    other = [600.0]
    before = readings(rotor, other, sensors=("bearing2",))
    after = residual(rotor, U, other, planes=("disc2",), sensors=("bearing2",))
    assert abs(after[0]) > 1e-3 * abs(before[0])


def test_trial_size_does_not_matter_in_a_linear_model(rotor):
    a = influence_coefficients(rotor, [350.0], planes=PLANES, sensors=SENSORS, trial_unbalance=1e-4)
    b = influence_coefficients(rotor, [350.0], planes=PLANES, sensors=SENSORS, trial_unbalance=3e-3j)
    assert np.allclose(a, b, rtol=1e-8)


def test_least_squares_with_more_speeds_than_planes(rotor):
    speeds = [200.0, 320.0, 500.0, 700.0]
    A = influence_coefficients(rotor, speeds, planes=PLANES, sensors=SENSORS)
    V0 = readings(rotor, speeds, sensors=SENSORS)
    U = correction_masses(A, V0)
    assert np.allclose(U, [-IMPOSED["disc1"], -IMPOSED["disc2"]], rtol=1e-8)      # consistent: exact
    left = residual(rotor, U, speeds, planes=PLANES, sensors=SENSORS)
    assert np.linalg.norm(left) < 1e-10 * np.linalg.norm(V0)
    # with noisy readings the least-squares residual is orthogonal to the columns of A
    rng = np.random.default_rng(4)
    noisy = V0 + 0.05 * np.abs(V0).mean() * (rng.standard_normal(V0.size) + 1j * rng.standard_normal(V0.size))
    Un = correction_masses(A, noisy)
    r = noisy + A @ Un
    assert np.allclose(A.conj().T @ r, 0.0, atol=1e-12 * np.linalg.norm(A) * np.linalg.norm(noisy))
    assert np.linalg.norm(r) < np.linalg.norm(noisy)


def test_unbalances_round_trip(rotor):
    u = unbalances(rotor)
    assert u["disc1"] == pytest.approx(IMPOSED["disc1"]) and u["disc2"] == pytest.approx(IMPOSED["disc2"])
    assert np.allclose(readings(with_unbalance(rotor, {"disc1": 0.0, "disc2": 0.0}), [300.0], sensors=SENSORS), 0)


def test_bad_input(rotor):
    with pytest.raises(ValueError, match="plane"):
        with_unbalance(rotor, {"disc9": 1e-4})
    with pytest.raises(ValueError, match="at least as many readings"):
        correction_masses(np.ones((1, 2)), np.ones(1))
    with pytest.raises(ValueError, match="trial_unbalance"):
        influence_coefficients(rotor, [300.0], planes=PLANES, sensors=SENSORS, trial_unbalance=0.0)
    with pytest.raises(ValueError, match="rank deficient"):
        correction_masses(np.ones((2, 2)), np.ones(2))
