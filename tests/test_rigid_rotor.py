"""The rigid rotor: closed-form whirl frequencies and critical speeds against its own state-space
eigenvalues and against the finite-element rotor with a stiff shaft."""
import math

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.rigid_rotor import RigidRotor


def stiff_rotor():
    """paper_rotor('table1') with a shaft 1e4 times stiffer and no damping: it moves as a rigid body."""
    return rl.paper_rotor("table1", youngs_modulus=209e9 * 1e4, support_damping=0.0, damping_ratios=(0.0, 0.0))


def test_from_rotor_mass_and_inertias_match_the_parts():
    fe = rl.paper_rotor("table1")
    r = RigidRotor.from_rotor(fe)
    shaft_mass = sum(el.mass for el in fe.elements)
    assert r.mass == pytest.approx(shaft_mass + sum(d.mass for d in fe.discs), rel=1e-12)
    # the shaft's polar inertia is m r^2 / 2
    jp_shaft = sum(el.mass * el.outer_radius**2 / 2 for el in fe.elements)
    assert r.polar_inertia == pytest.approx(jp_shaft + sum(d.polar_inertia for d in fe.discs), rel=1e-9)
    # the centre of mass: sum m_i z_i / m over the discs and the (uniform) elements
    z = fe.node_positions
    moment = sum(d.mass * z[d.node - 1] for d in fe.discs)
    moment += sum(el.mass * (z[i] + el.length / 2) for i, el in enumerate(fe.elements))
    z_c = moment / r.mass
    assert r.support_positions[0] == pytest.approx(z[0] - z_c, rel=1e-9)


@pytest.mark.parametrize("speed", [300.0, 700.0, 2000.0])
def test_closed_form_against_the_finite_element_rotor_with_a_stiff_shaft(speed):
    fe = stiff_rotor()
    rigid = RigidRotor.from_rotor(fe)
    modes = rl.modal(fe, speed, n_modes=4)
    closed = rigid.whirl_frequencies(speed)
    fe_signed = sorted(w * (1 if s == "FW" else -1) for w, s in zip(modes.frequencies_hz * 2 * np.pi, modes.whirl))
    assert np.allclose(sorted(closed), fe_signed, rtol=1e-4)


def test_at_rest_the_frequencies_match_the_finite_element_rotor():
    fe = stiff_rotor()                                   # at rest FW and BW coincide: compare |omega|
    closed = RigidRotor.from_rotor(fe).natural_frequencies(0.0)
    assert np.allclose(closed, rl.modal(fe, 0.0, n_modes=4).frequencies_hz * 2 * np.pi, rtol=1e-4)


def test_critical_speeds_against_the_finite_element_rotor():
    fe = stiff_rotor()
    rigid = RigidRotor.from_rotor(fe)
    found = rl.critical_speeds(fe, (10.0, 1500.0), n_modes=4)
    fw = [c["speed"] for c in found if c["whirl"] == "FW"]
    bw = [c["speed"] for c in found if c["whirl"] == "BW"]
    assert np.allclose(fw, rigid.critical_speeds("forward"), rtol=1e-4)
    assert np.allclose(bw, rigid.critical_speeds("backward"), rtol=1e-4)


@pytest.mark.parametrize("polar", [0.0, 0.3, 0.5, 0.9])
@pytest.mark.parametrize("speed", [0.0, 250.0, 1300.0])
def test_quartic_roots_are_the_state_space_eigenvalues(polar, speed):
    r = RigidRotor(12.0, 0.5, polar, (1e6, 3e6), (-0.3, 0.15))      # coupled: k_C != 0
    lam = r.eigenvalues(speed)
    assert np.max(np.abs(lam.real)) < 1e-6 * np.max(np.abs(lam.imag))
    assert np.allclose(np.sort(np.abs(r.whirl_frequencies(speed))), np.sort(lam.imag[lam.imag > 0]), rtol=1e-9)


def test_critical_speeds_lie_on_the_campbell_diagram():
    r = RigidRotor(12.0, 0.5, 0.3, (1e6, 3e6), (-0.3, 0.15))
    for whirl, sign in (("forward", 1), ("backward", -1)):
        for w in r.critical_speeds(whirl):
            assert min(abs(f - sign * w) for f in r.whirl_frequencies(w)) < 1e-6 * w


def test_decoupled_closed_forms_and_the_inertia_ratio():
    k, a, m, jd = 1e6, 0.2, 10.0, 0.5
    kR = 2 * k * a * a
    for jp in (0.2, 0.5, 0.8):
        r = RigidRotor(m, jd, jp, (k, k), (-a, a))
        assert r.inertia_ratio == pytest.approx(jp / jd)
        fw = r.critical_speeds("forward")
        bw = r.critical_speeds("backward")
        assert bw == pytest.approx(sorted([math.sqrt(kR / (jd + jp)), math.sqrt(2 * k / m)]))
        if jp < jd:
            assert fw == pytest.approx(sorted([math.sqrt(2 * k / m), math.sqrt(kR / (jd - jp))]))
        else:
            assert fw == pytest.approx([math.sqrt(2 * k / m)])     # no conical forward critical speed
        # the conical forward branch: (J_p W + sqrt(J_p^2 W^2 + 4 J_d k_R)) / (2 J_d)
        W = 900.0
        conical = (jp * W + math.sqrt((jp * W) ** 2 + 4 * jd * kR)) / (2 * jd)
        assert min(abs(f - conical) for f in r.whirl_frequencies(W)) < 1e-8 * conical


def test_bad_input():
    with pytest.raises(ValueError, match="support_positions"):
        RigidRotor(1.0, 1.0, 1.0, (1.0, 1.0), (0.1, 0.1))
    with pytest.raises(ValueError, match="mass"):
        RigidRotor(-1.0, 1.0, 1.0, (1.0, 1.0), (0.0, 0.1))
    with pytest.raises(ValueError, match="whirl"):
        RigidRotor(1.0, 1.0, 1.0, (1.0, 1.0), (0.0, 0.1)).critical_speeds("sideways")
    with pytest.raises(ValueError, match="linear bearings"):
        RigidRotor.from_rotor(rl.paper_rotor("table3"))
