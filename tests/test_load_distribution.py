"""rotorlab.load_distribution: ball loads at a state, and how unevenly the balls share a load."""
import dataclasses
import math

import numpy as np
import pytest
from scipy import integrate

import rotorlab as rl
from rotorlab import load_distribution as ld


@pytest.mark.parametrize("H", [0.0, 1.0])
def test_the_ball_loads_at_an_equilibrium_sum_to_its_contact_forces(H):
    rotor = rl.paper_rotor("table3")
    eq = rl.static_equilibrium(rotor, H=H, speed=1500.0)
    for b in rotor.ball_bearings:
        theta, Q = ld.ball_loads_at(eq, b)
        F = -np.array([np.sum(Q * np.cos(theta)), np.sum(Q * np.sin(theta))])
        assert np.allclose(F, eq.contact_forces[b.name], rtol=1e-9, atol=1e-9)
        x, y = ld.relative_displacement(eq, b)
        assert np.isclose(x, eq.q[rotor.dofs.index(b.name, "x")] - eq.q[rotor.dofs.index(b.ring, "x")])


def test_stribeck_ratio_is_two_pi_over_the_integral_of_cos_to_the_five_halves():
    integral, _ = integrate.quad(lambda psi: max(np.cos(psi), 0.0) ** 2.5, -np.pi / 2, np.pi / 2, epsabs=1e-14)
    assert math.isclose(ld.stribeck_load_share(), 2 * np.pi / integral, rel_tol=1e-9)


def test_without_clearance_the_share_tends_to_stribeck_as_the_balls_multiply():
    b = rl.paper_rotor("table3").ball_bearings[0]
    gaps = [abs(ld.load_share(dataclasses.replace(b, n_balls=n, clearance=0.0), 300.0)[0] - ld.stribeck_load_share())
            for n in (9, 30, 120, 480)]
    assert all(a > c for a, c in zip(gaps, gaps[1:])) and gaps[-1] < 0.01 * ld.stribeck_load_share()


def test_without_clearance_the_share_does_not_depend_on_the_load():
    b = dataclasses.replace(rl.paper_rotor("table3").ball_bearings[0], clearance=0.0)     # homogeneous of degree 3/2
    assert math.isclose(ld.load_share(b, 50.0)[0], ld.load_share(b, 5000.0)[0], rel_tol=1e-9)


def test_one_loaded_ball_carries_everything():
    b = rl.paper_rotor("table3").ball_bearings[0]          # 50 um: a light load touches one ball only
    share, n_loaded = ld.load_share(b, 5.0)
    assert n_loaded == 1 and math.isclose(share, b.n_balls, rel_tol=1e-9)


@pytest.mark.parametrize("call, name", [
    (lambda: ld.load_share("bearing1", 100.0), "bearing"),
    (lambda: ld.load_share(rl.paper_rotor("table3").ball_bearings[0], -1.0), "radial_load"),
    (lambda: ld.load_share(rl.paper_rotor("table3").ball_bearings[0], float("nan")), "radial_load"),
    (lambda: ld.relative_displacement(object(), rl.paper_rotor("table3").ball_bearings[0]), "state"),
    (lambda: ld.ball_loads_at(rl.static_equilibrium(rl.paper_rotor("table3")), None), "bearing"),
])
def test_hostile_inputs_are_refused_by_name(call, name):
    with pytest.raises(ValueError, match=name):
        call()
