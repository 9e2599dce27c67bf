"""The Jeffcott rotor against its closed forms, and its ball-bearing steps against force balance and the VC law."""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import rotorlab as rl
from rotorlab.bearing import hertz_contact_force
from rotorlab.jeffcott import JeffcottRotor, jeffcott_bearing, paper_jeffcott, pinned_shaft_frequency

LINEAR = JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.05, eccentricity=1e-5)


def fitted_amplitude(resp, direction="x"):
    """Complex amplitude X of x(t) = Re(X e^{i Omega t}) by least squares over the record."""
    t = resp.t
    x = resp.displacement("disc", direction)
    A = np.column_stack([np.cos(resp.speed * t), -np.sin(resp.speed * t)])
    c, *_ = np.linalg.lstsq(A, x, rcond=None)
    return c[0] + 1j * c[1]


def test_closed_form_amplitude_and_phase():
    wn = math.sqrt(1e6 / 10.0)
    assert LINEAR.critical_speeds()[0] == pytest.approx(wn, rel=1e-15)
    for r in (0.3, 1.0, 1.7):
        X, _ = LINEAR.unbalance_response(r * wn)
        assert abs(X) == pytest.approx(1e-5 * r**2 / math.sqrt((1 - r**2) ** 2 + (0.1 * r) ** 2), rel=1e-12)
        assert -np.angle(X) == pytest.approx(math.atan2(0.1 * r, 1 - r**2), abs=1e-12)


@pytest.mark.parametrize("ratio", [0.5, 1.0, 2.0])
def test_newmark_unbalance_response_converges_to_closed_form(ratio):
    wn = LINEAR.critical_speeds()[0]
    X, _ = LINEAR.unbalance_response(ratio * wn)
    errors = []
    for n in (64, 128, 256):
        resp = rl.simulate(LINEAR, ratio * wn, revolutions=200, discard=190, steps_per_rev=n)
        errors.append(abs(fitted_amplitude(resp) - X) / abs(X))
    assert errors[-1] < 1.5e-3          # at resonance: the 0.06 degree phase error of a 1e-4 period error
    # second order in the step: halving dt divides the error by about 4
    for coarse, fine in zip(errors, errors[1:]):
        assert 3.5 < coarse / fine < 4.5


def test_critical_speed_from_simulated_phase():
    """The simulated phase lag passes 90 degrees at sqrt(k/m) (to the scheme's O(dt^2) period error)."""
    wn = LINEAR.critical_speeds()[0]

    def lag_minus_90(speed):
        resp = rl.simulate(LINEAR, speed, revolutions=200, discard=190, steps_per_rev=256)
        return -np.angle(fitted_amplitude(resp)) - math.pi / 2

    found = brentq(lag_minus_90, 0.9 * wn, 1.1 * wn, xtol=1e-6)
    # Newmark's average acceleration lengthens the period by (w dt)^2 / 12: (2 pi / 256)^2 / 12 = 5.0e-5
    assert abs(found / wn - 1) < 1e-4


def test_backward_whirl_between_the_critical_speeds():
    r = JeffcottRotor(mass=10.0, stiffness=1e6, stiffness_y=1.5e6, damping_ratio=0.02, eccentricity=1e-5)
    wx, wy = r.critical_speeds()
    for speed, expected in ((0.8 * wx, "forward"), (0.5 * (wx + wy), "backward"), (1.5 * wy, "forward")):
        assert r.whirl(speed) == expected
        resp = rl.simulate(r, speed, revolutions=300, discard=280)
        x, y = resp.orbit("disc")
        vx, vy = resp.velocity("disc", "x"), resp.velocity("disc", "y")
        swept = np.mean(x * vy - y * vx)          # > 0: counter-clockwise, with the spin
        assert (swept > 0) == (expected == "forward")


def test_static_equilibrium_on_the_bearing_balances_the_weight():
    rotor = paper_jeffcott()
    state = rotor.static_state()
    q = state.q
    weight = (rotor.mass + rotor.journal_mass + rotor.ring_mass) * rotor.gravity
    angles = rotor.bearing.ball_angles(0.0, 0.0)
    f = hertz_contact_force(q[2] - q[4], q[3] - q[5], angles, rotor.bearing.contact_stiffness,
                            rotor.bearing.clearance)
    assert f[1] == pytest.approx((rotor.mass + rotor.journal_mass) * rotor.gravity, rel=1e-10)
    assert rotor.support_stiffness * -q[5] == pytest.approx(weight, rel=1e-10)
    assert q[3] - q[5] < -rotor.bearing.clearance


def test_varying_compliance_line_at_nb_times_cage_ratio():
    """Without unbalance the only excitation is the rolling balls: lines at multiples of N_b R_i/(R_i+R_o)."""
    rotor = paper_jeffcott(eccentricity=0.0).with_changes(clearance=0.0)
    resp = rl.simulate(rotor, 800.0, revolutions=120, discard=60, steps_per_rev=128)
    peak = rl.spectrum(resp, "disc", "y").peaks(threshold=0.5)[0]
    assert peak.order == pytest.approx(rotor.bearing.vc_ratio(), abs=1.0 / 60)
    frozen = rl.simulate(rotor, 800.0, revolutions=20, discard=10, cage="frozen")
    assert np.ptp(frozen.displacement("disc", "y")) < 1e-12      # frozen cage, no unbalance: at rest


def test_fast_and_reference_solvers_agree_on_the_bearing_model():
    rotor = paper_jeffcott(clearance=5e-6)
    a = rl.simulate(rotor, 900.0, revolutions=6, discard=0, solver="fast")
    b = rl.simulate(rotor, 900.0, revolutions=6, discard=0, solver="reference")
    assert np.max(np.abs(a.q_record - b.q_record)) < 1e-9 * np.max(np.abs(b.q_record))


def test_instruments_read_the_jeffcott_response():
    rotor = paper_jeffcott(clearance=5e-6)
    resp = rl.simulate(rotor, 500.0, revolutions=200, discard=150, cage="frozen")
    assert rl.classify_response(resp, "disc").label == "period-1"
    assert resp.poincare("disc").shape == (50, 2)


def test_pinned_shaft_frequency_is_the_paper_jeffcott_critical_speed():
    w = pinned_shaft_frequency(rl.paper_rotor("table3"))
    assert paper_jeffcott().critical_speeds()[0] == pytest.approx(w, rel=1e-5)
    # a uniform pinned-pinned beam without discs: omega_1 = pi^2 sqrt(E I / (rho A L^4))
    beam = rl.paper_rotor("table1", disc_masses=(1e-6, 1e-6), diametral_inertias=(1e-9, 1e-9),
                          polar_inertias=(2e-9, 2e-9))
    E, r, rho, L = 209e9, 0.02, 7850.0, 0.6
    exact = math.pi**2 * math.sqrt(E * math.pi * r**4 / 4 / (rho * math.pi * r**2 * L**4))
    assert pinned_shaft_frequency(beam) == pytest.approx(exact, rel=1e-3)


@pytest.mark.parametrize("kwargs, name", [
    (dict(mass=0.0, stiffness=1.0), "mass"),
    (dict(mass=1.0, stiffness=-1.0), "stiffness"),
    (dict(mass=1.0, stiffness=1.0, damping_ratio=1.0), "damping_ratio"),
    (dict(mass=1.0, stiffness=1.0, eccentricity=-1e-6), "eccentricity"),
    (dict(mass=1.0, stiffness=1.0, bearing="ball"), "bearing"),
])
def test_bad_input_names_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=name):
        JeffcottRotor(**kwargs)


def test_bad_cage_and_speed():
    with pytest.raises(ValueError, match="cage"):
        paper_jeffcott().equations(100.0, cage="spinning")
    with pytest.raises(ValueError, match="speed"):
        rl.simulate(LINEAR, -1.0)
    with pytest.raises(ValueError, match="clearance"):
        LINEAR.with_changes(clearance=1e-6)
    with pytest.raises(ValueError, match="clearance"):
        jeffcott_bearing(clearance=-1.0)
