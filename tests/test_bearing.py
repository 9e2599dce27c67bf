"""Hertzian ball bearing: the force law, its analytic tangent, the compiled kernel, and bad input."""
import math

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.bearing import (BallBearing, contact_kernel, hertz_contact, hertz_contact_force,
                              hertz_contact_tangent)

K_B, CLEARANCE = 5e9, 5e-5


def paper_bearing(**changes):
    p = dict(node=1, ring="ring1", n_balls=9, contact_stiffness=K_B, clearance=CLEARANCE,
             inner_race_radius=0.0201, outer_race_radius=0.0439)
    p.update(changes)
    return BallBearing(**p)


def kernel(x, y, angles, k=K_B, c=CLEARANCE):
    angles = np.asarray(angles, dtype=float)
    fx, fy, kxx, kxy, kyy = contact_kernel(x, y, np.cos(angles), np.sin(angles), len(angles), k, c)
    return np.array([fx, fy]), np.array([[kxx, kxy], [kxy, kyy]])


def test_zero_force_inside_clearance():
    rng = np.random.default_rng(1)
    angles = 2 * np.pi * np.arange(9) / 9 + 0.3
    for _ in range(200):
        r = CLEARANCE * rng.uniform(0, 0.999)
        phi = rng.uniform(0, 2 * np.pi)
        x, y = r * np.cos(phi), r * np.sin(phi)
        assert np.all(hertz_contact_force(x, y, angles, K_B, CLEARANCE) == 0.0)
        assert np.all(hertz_contact_tangent(x, y, angles, K_B, CLEARANCE) == 0.0)
        f, kt = kernel(x, y, angles)
        assert np.all(f == 0.0) and np.all(kt == 0.0)


def test_radial_displacement_against_hand_worked_sum():
    # shaft pushed d = 20 um beyond the clearance towards ball 1 (at 0 rad), 9 balls 40 deg apart:
    # ball 1 is compressed by d; the balls at +-40 deg by (c + d) cos 40deg - c = 3.623 um; no other.
    d = 2e-5
    angles = 2 * np.pi * np.arange(9) / 9
    delta_side = (CLEARANCE + d) * math.cos(math.radians(40)) - CLEARANCE
    assert 3.6e-6 < delta_side < 3.7e-6
    expected_fx = -K_B * (d**1.5 + 2 * delta_side**1.5 * math.cos(math.radians(40)))
    f = hertz_contact_force(CLEARANCE + d, 0.0, angles, K_B, CLEARANCE)
    assert f[0] == pytest.approx(expected_fx, rel=1e-12)
    assert f[0] == pytest.approx(-500.04, abs=0.01)     # 447.21 N + 2 x 34.48 N x cos 40deg
    assert abs(f[1]) < 1e-9 * abs(f[0])                 # symmetric pair: no y force
    expected_kxx = 1.5 * K_B * (d**0.5 + 2 * delta_side**0.5 * math.cos(math.radians(40))**2)
    assert hertz_contact_tangent(CLEARANCE + d, 0.0, angles, K_B, CLEARANCE)[0, 0] == \
        pytest.approx(expected_kxx, rel=1e-12)


def test_tangent_matches_central_finite_differences():
    rng = np.random.default_rng(2)
    for _ in range(50):
        angles = rng.uniform(0, 2 * np.pi) + 2 * np.pi * np.arange(9) / 9
        r = CLEARANCE * rng.uniform(1.05, 2.0)
        phi = rng.uniform(0, 2 * np.pi)
        x, y = r * np.cos(phi), r * np.sin(phi)
        h = 1e-10
        fd = np.empty((2, 2))
        for j, (dx, dy) in enumerate(((h, 0.0), (0.0, h))):
            fp = hertz_contact_force(x + dx, y + dy, angles, K_B, CLEARANCE)
            fm = hertz_contact_force(x - dx, y - dy, angles, K_B, CLEARANCE)
            fd[:, j] = -(fp - fm) / (2 * h)                 # tangent stiffness is -dF/du
        kt = hertz_contact_tangent(x, y, angles, K_B, CLEARANCE)
        assert np.allclose(kt, fd, rtol=1e-5, atol=1e-6 * np.abs(kt).max())
        assert np.allclose(kt, kt.T)
        assert np.all(np.linalg.eigvalsh(kt) >= -1e-9 * np.abs(kt).max())


def test_kernel_and_combined_function_agree_with_reference():
    rng = np.random.default_rng(3)
    for n_balls in (1, 4, 9, 30):
        for _ in range(30):
            angles = rng.uniform(0, 2 * np.pi) + 2 * np.pi * np.arange(n_balls) / n_balls
            x, y = rng.normal(0, 1.5 * CLEARANCE, 2)
            f_ref = hertz_contact_force(x, y, angles, K_B, CLEARANCE)
            k_ref = hertz_contact_tangent(x, y, angles, K_B, CLEARANCE)
            f, kt = kernel(x, y, angles)
            scale = max(np.abs(f_ref).max(), 1e-30)
            assert np.allclose(f, f_ref, rtol=1e-12, atol=1e-12 * scale)
            assert np.allclose(kt, k_ref, rtol=1e-12, atol=1e-12 * max(np.abs(k_ref).max(), 1e-30))
            f2, k2 = hertz_contact(x, y, angles, K_B, CLEARANCE)
            assert np.allclose(f2, f_ref, rtol=1e-12, atol=1e-12 * scale)
            assert np.allclose(k2, k_ref, rtol=1e-12, atol=1e-12 * max(np.abs(k_ref).max(), 1e-30))


def test_force_repeats_with_the_varying_compliance_period():
    b = paper_bearing()
    speed = 1000.0
    period = 2 * np.pi / (b.n_balls * b.cage_speed(speed))
    assert period == pytest.approx(2 * np.pi / b.vc_frequency(speed))
    x, y = 1.2e-5, -6.5e-5
    ts = np.linspace(0, 3 * period, 17)
    for t in ts:
        assert np.allclose(b.force(x, y, t, speed), b.force(x, y, t + period, speed), rtol=1e-9, atol=1e-9)
    # ... and not with a shorter shift: the force does vary within one period
    f = np.array([b.force(x, y, t, speed) for t in np.linspace(0, period, 8, endpoint=False)])
    assert np.ptp(f[:, 0]) > 1.0


def test_cage_speed_is_the_pure_rolling_ratio():
    b = paper_bearing()
    assert b.cage_speed(1000.0) == pytest.approx(1000.0 * 20.1 / (20.1 + 43.9))
    assert b.vc_ratio() == pytest.approx(9 * 20.1 / 64.0)
    angles = b.ball_angles(0.01, 1000.0, cage_angle=0.2)
    assert angles[0] == pytest.approx(0.2 + b.cage_speed(1000.0) * 0.01)
    assert np.allclose(np.diff(angles), 2 * np.pi / 9)


@pytest.mark.parametrize("changes, name", [
    (dict(clearance=-1e-6), "clearance"),
    (dict(n_balls=0), "n_balls"),
    (dict(n_balls=2.5), "n_balls"),
    (dict(inner_race_radius=0.05), "inner_race_radius"),
    (dict(inner_race_radius=0.0439), "inner_race_radius"),
    (dict(contact_stiffness=0.0), "contact_stiffness"),
    (dict(contact_stiffness=-5e9), "contact_stiffness"),
    (dict(contact_stiffness=float("nan")), "contact_stiffness"),
    (dict(clearance=float("inf")), "clearance"),
    (dict(outer_race_radius=float("nan")), "outer_race_radius"),
])
def test_bad_bearing_parameters_raise_value_error_naming_them(changes, name):
    with pytest.raises(ValueError, match=name):
        paper_bearing(**changes)


def test_bad_preset_parameters_raise_value_error():
    with pytest.raises(ValueError, match="clearance"):
        rl.paper_rotor("table3", clearance=-1e-5)
    with pytest.raises(ValueError, match="n_balls"):
        rl.paper_rotor("table3", n_balls=0)


# ------------------------------------------------------------------ the law of one contact
from rotorlab.bearing import HERTZ_EXPONENT, hertz_load, hertz_load_kernel, hertz_load_slope  # noqa: E402


def test_ball_exponent_is_hertz_point_contact():
    assert HERTZ_EXPONENT == 1.5


@pytest.mark.parametrize("exponent", [1.0, 10.0 / 9.0, 1.5, 2.0, 2.5])
def test_compiled_law_agrees_with_readable_law(exponent):
    rng = np.random.default_rng(11)
    delta = np.concatenate([rng.normal(0.0, 2e-5, 300), [0.0, -0.0, 1e-300, 1e-3]])
    load, slope = hertz_load(delta, K_B, exponent), hertz_load_slope(delta, K_B, exponent)
    compiled = np.array([hertz_load_kernel(d, K_B, exponent) for d in delta])
    if exponent == HERTZ_EXPONENT:          # the integrator's law: the same operations, bit for bit
        assert np.array_equal(compiled[:, 0], load) and np.array_equal(compiled[:, 1], slope)
    assert np.allclose(compiled[:, 0], load, rtol=1e-14, atol=0.0)
    assert np.allclose(compiled[:, 1], slope, rtol=1e-14, atol=0.0)
    assert np.all(load[delta <= 0.0] == 0.0) and np.all(slope[delta <= 0.0] == 0.0)


@pytest.mark.parametrize("exponent", [1.0, 10.0 / 9.0, 1.5, 2.0])
def test_readable_law_closed_form_and_its_slope(exponent):
    delta = np.linspace(1e-7, 5e-5, 40)
    assert np.allclose(hertz_load(delta, K_B, exponent), K_B * delta**exponent, rtol=1e-14, atol=0.0)
    h = 1e-12                                   # slope = derivative of the load (central differences)
    fd = (hertz_load(delta + h, K_B, exponent) - hertz_load(delta - h, K_B, exponent)) / (2 * h)
    assert np.allclose(hertz_load_slope(delta, K_B, exponent), fd, rtol=1e-6)


def test_contact_sums_use_the_law_of_one_contact():
    # the bearing functions are hertz_load/hertz_load_slope summed over the balls
    angles = 2 * np.pi * np.arange(9) / 9 + 0.1
    x, y = 3e-5, -6e-5
    delta = x * np.cos(angles) + y * np.sin(angles) - CLEARANCE
    q, k = hertz_load(delta, K_B), hertz_load_slope(delta, K_B)
    assert np.count_nonzero(q) >= 2
    f = hertz_contact_force(x, y, angles, K_B, CLEARANCE)
    assert np.allclose(f, -np.array([q @ np.cos(angles), q @ np.sin(angles)]), rtol=1e-14)
    kt = hertz_contact_tangent(x, y, angles, K_B, CLEARANCE)
    assert kt[0, 0] == pytest.approx(k @ np.cos(angles)**2, rel=1e-14)
    assert kt[1, 1] == pytest.approx(k @ np.sin(angles)**2, rel=1e-14)


@pytest.mark.parametrize("exponent", [0.5, 0.0, -1.0, float("nan"), True])
def test_bad_exponent_raises_value_error_naming_it(exponent):
    for law in (hertz_load, hertz_load_slope):
        with pytest.raises(ValueError, match="exponent"):
            law(1e-6, K_B, exponent)


def test_vertical_curves_are_the_force_and_tangent_at_each_point():
    """The whole-grid curves equal BallBearing.force and .tangent_stiffness point by point."""
    b = BallBearing(1, "ring1", 9, 5e9, 5e-5, 0.0201, 0.0439)
    displacements = np.linspace(0.0, 1.5e-4, 7)
    cages = np.array([0.0, 0.2, 0.5])
    force, k_yy = b.vertical_curves(displacements, cages)
    assert force.shape == k_yy.shape == (3, 7)
    for i, c in enumerate(cages):
        for j, d in enumerate(displacements):
            np.testing.assert_allclose(force[i, j], b.force(0.0, -d, cage_angle=c)[1], rtol=1e-12, atol=1e-9)
            np.testing.assert_allclose(k_yy[i, j], b.tangent_stiffness(0.0, -d, cage_angle=c)[1, 1],
                                       rtol=1e-12, atol=1e-6)
    assert force[:, -1].min() > 0 and force[:, 0].max() == 0   # pushes up once the clearance is closed
