"""Modal analysis, Campbell diagram, critical speeds and unbalance response against closed forms,
an independent calculation, and the paper's Table 2."""
import numpy as np
import pytest
import sympy as sp
from scipy import linalg

import rotorlab as rl
from rotorlab.beam_derivation import element_matrices_symbolic

E = 209e9
L = 0.6
RO = 0.02
I_AREA = np.pi * RO**4 / 4


def _disc_on_light_shaft(mass=10.0, jd=0.05, jp=0.08, eccentricity=0.0):
    """A disc at mid-span of a (nearly) massless, simply supported shaft: the Jeffcott-Stodola rotor."""
    el = rl.ShaftElement(L / 2, RO, density=1e-3)
    return rl.Rotor(elements=(el, el),
                    discs=(rl.Disc(2, mass, jd, jp, eccentricity=eccentricity),),
                    linear_bearings=(rl.LinearBearing(1, 1e13), rl.LinearBearing(3, 1e13)),
                    damping_ratios=(0.0, 0.0))


def _nearest(freqs, target):
    return freqs[np.argmin(np.abs(freqs - target))]


@pytest.mark.parametrize("speed", [0.0, 300.0, 1500.0])
def test_disc_on_massless_shaft_matches_closed_form(speed):
    m, jd, jp = 10.0, 0.05, 0.08
    rotor = _disc_on_light_shaft(m, jd, jp)
    k_lat = 48 * E * I_AREA / L**3     # central load on a pinned-pinned span
    k_tilt = 12 * E * I_AREA / L       # central moment on a pinned-pinned span
    w_lat = np.sqrt(k_lat / m)
    root = np.sqrt((jp * speed) ** 2 + 4 * jd * k_tilt)
    w_fw = (jp * speed + root) / (2 * jd)
    w_bw = (-jp * speed + root) / (2 * jd)
    res = rl.modal(rotor, speed)
    w = res.frequencies_hz * 2 * np.pi
    for target in (w_lat, w_fw, w_bw):
        assert np.isclose(_nearest(w, target), target, rtol=1e-5)
    if speed > 0:
        assert res.whirl[np.argmin(np.abs(w - w_fw))] == "FW"
        assert res.whirl[np.argmin(np.abs(w - w_bw))] == "BW"


def test_jeffcott_unbalance_response_matches_closed_form():
    m, e = 10.0, 2e-5
    rotor = _disc_on_light_shaft(m, eccentricity=e)
    k_lat = 48 * E * I_AREA / L**3
    speeds = np.sqrt(k_lat / m) * np.array([0.3, 0.8, 1.3, 3.0])
    r = rl.unbalance_response(rotor, speeds)
    exact = m * e * speeds**2 / np.abs(k_lat - m * speeds**2)
    np.testing.assert_allclose(r.amplitude("disc1", "x"), exact, rtol=1e-5)
    np.testing.assert_allclose(r.amplitude("disc1", "y"), exact, rtol=1e-5)
    np.testing.assert_allclose(r.major_axis("disc1"), exact, rtol=1e-5)  # circular orbit


def test_forward_whirl_rises_and_backward_falls_with_speed():
    c = rl.campbell(rl.paper_rotor("table1"), np.linspace(0.0, 2000.0, 41), n_modes=6)
    for k in range(6):
        whirl = c.whirl[1:, k]
        assert len(set(whirl)) == 1, "a tracked mode kept its whirl direction"
        trend = c.frequencies_hz[-1, k] - c.frequencies_hz[1, k]
        assert trend > 0 if whirl[0] == "FW" else trend < 0


def _independent_frequencies(support_stiffness, speed_rpm, support_damping=1050.0):
    """Table-1 rotor built from the sympy element matrices with a separate assembly and a
    symmetric generalized eigenproblem, as an independent check of rotorlab's path."""
    mats = element_matrices_symbolic()
    syms = {s.name: s for s in set().union(*(m.free_symbols for m in mats.values()))}
    lengths = (0.1, 0.2, 0.15, 0.05, 0.1)
    area, second = np.pi * RO**2, np.pi * RO**4 / 4
    n = 24
    M, K, G, Ks = (np.zeros((n, n)) for _ in range(4))
    for k, le in enumerate(lengths):
        vals = {syms["l"]: le, syms["A"]: area, syms["I"]: second, syms["I_p"]: 2 * second,
                syms["rho"]: 7850.0, syms["E"]: E}
        idx = np.arange(4 * k, 4 * k + 8)
        M[np.ix_(idx, idx)] += np.array((mats["M_T"] + mats["M_R"]).subs(vals), dtype=float)
        Ks[np.ix_(idx, idx)] += np.array(mats["K"].subs(vals), dtype=float)
        G[np.ix_(idx, idx)] += np.array(mats["G"].subs(vals), dtype=float)
    for node, m, jd in ((2, 15.0, 0.0375), (5, 20.0, 0.2)):
        b = 4 * (node - 1)
        M[b, b] += m
        M[b + 1, b + 1] += m
        M[b + 2, b + 2] += jd
        M[b + 3, b + 3] += jd
        G[b + 2, b + 3] -= 2 * jd
        G[b + 3, b + 2] += 2 * jd
    K[:] = Ks
    Cb = np.zeros((n, n))
    for node in (1, 6):
        for d in (0, 1):
            i = 4 * (node - 1) + d
            K[i, i] += support_stiffness
            Cb[i, i] += support_damping
    w_fit = np.unique(np.round(np.sqrt(linalg.eigh(K, M, eigvals_only=True)), 6))[:2]
    (w1, w2), (x1, x2) = w_fit, (0.02, 0.04)
    beta = 2 * (x2 * w2 - x1 * w1) / (w2**2 - w1**2)
    alpha = 2 * (x2 / w2 - x1 / w1) / (1 / w2**2 - 1 / w1**2)   # the paper's eq. (10)
    omega = speed_rpm * 2 * np.pi / 60
    C = alpha * M + beta * Ks + Cb - omega * G
    # quadratic eigenproblem as the symmetric-pencil linearisation  [[C, M],[M, 0]] z' + [[K, 0],[0, -M]] z = 0
    A = np.block([[C, M], [M, np.zeros((n, n))]])
    B = np.block([[K, np.zeros((n, n))], [np.zeros((n, n)), -M]])
    lam = linalg.eigvals(-B, A)
    lam = lam[(lam.imag > 1e-6) & (-lam.real < 0.95 * np.abs(lam))]
    return np.sort(lam.imag) / (2 * np.pi)


# The paper's Table 2 (Hz): ANSYS and "present model", modes 1-3, each a BW/FW pair.
PAPER_TABLE2 = {
    "ansys_0": [96.384, 96.386, 182.02, 182.04, 294.49, 294.6],
    "ansys_2000": [94.88, 97.682, 173.08, 190.2, 277.64, 315.4],
    "present_0": [96.03, 96.04, 182.15, 182.15, 295.36, 295.36],
    "present_2000": [94.22, 97.89, 179.56, 184.78, 291.20, 299.59],
}


@pytest.mark.parametrize("speed_rpm", [0.0, 2000.0])
def test_table2_rotor_matches_independent_calculation(speed_rpm, capsys):
    rotor = rl.paper_rotor("table1")
    ours = rl.modal(rotor, speed_rpm * 2 * np.pi / 60).frequencies_hz[:6]
    independent = _independent_frequencies(2.5e6, speed_rpm)[:6]
    np.testing.assert_allclose(ours, independent, rtol=1e-9)
    key = "0" if speed_rpm == 0 else "2000"
    with capsys.disabled():
        print(f"\nTable 2 at {speed_rpm:.0f} r/min   ANSYS   paper   rotorlab (Hz)")
        for a, p, o in zip(PAPER_TABLE2["ansys_" + key], PAPER_TABLE2["present_" + key], ours):
            print(f"{'':22}{a:8.2f}{p:8.2f}{o:10.2f}")


def test_table1_model_does_not_reproduce_paper_table2():
    """NOTES item 3: the stated model gives ~49/77/169 Hz (2.5e6 N/m) and ~85/195/252 Hz (2.5e7 N/m)
    undamped at rest, not the paper's 96/182/295 Hz. We report, not tune."""
    for k, expected in ((2.5e6, (49, 77, 169)), (2.5e7, (85, 195, 252))):
        rotor = rl.paper_rotor("table1", support_stiffness=k)
        w = np.sqrt(linalg.eigh(rotor.K, rotor.M, eigvals_only=True))
        f = rl.assembly.distinct_frequencies(w)[:3] / (2 * np.pi)
        np.testing.assert_allclose(f, expected, rtol=0.01)
        assert abs(f[0] - 96.03) / 96.03 > 0.1


def test_rayleigh_coefficients_reproduce_the_target_damping_ratios():
    rotor = rl.paper_rotor("table1", support_damping=0.0)
    a, b = rotor.rayleigh_alpha, rotor.rayleigh_beta
    w1, w2 = rotor.damping_fit_frequencies
    # a proportional system C = a M + b K has modal damping a/(2w) + b w/2
    C = a * rotor.M + b * rotor.K
    A = np.block([[np.zeros((24, 24)), np.eye(24)],
                  [-linalg.solve(rotor.M, rotor.K), -linalg.solve(rotor.M, C)]])
    lam = linalg.eigvals(A)
    lam = lam[lam.imag > 0]
    for w, xi in ((w1, 0.02), (w2, 0.04)):
        j = np.argmin(np.abs(np.abs(lam) - w))
        assert np.isclose(-lam[j].real / abs(lam[j]), xi, rtol=1e-6)
    assert np.isclose(w1, 2 * np.pi * 49.44, rtol=1e-3)


def test_critical_speeds_are_crossings_and_match_unbalance_peak():
    rotor = rl.paper_rotor("table1")
    cs = rl.critical_speeds(rotor, (50.0, 1000.0), n_modes=4)
    assert [c["whirl"] for c in cs[:2]] == ["BW", "FW"]
    for c in cs:
        m = rl.modal(rotor, c["speed"])
        assert np.min(np.abs(m.frequencies_hz - c["speed"] / (2 * np.pi))) < 1e-6 * c["speed"]
    first_fw = next(c for c in cs if c["whirl"] == "FW")["speed"]
    speeds = np.linspace(100.0, 600.0, 501)
    resp = rl.unbalance_response(rotor, speeds)
    peak = speeds[np.argmax(resp.major_axis("disc1"))]
    # an isotropic rotor's unbalance excites forward whirl only; damping shifts the peak a little
    assert abs(peak - first_fw) / first_fw < 0.05


def test_modal_bad_input():
    rotor = rl.paper_rotor("table1")
    with pytest.raises(ValueError, match="speed"):
        rl.modal(rotor, speed=-1.0)
    with pytest.raises(ValueError, match="speed"):
        rl.modal(rotor, speed=float("nan"))
    with pytest.raises(ValueError, match="speeds"):
        rl.campbell(rotor, [0.0, 10.0, 5.0])
    with pytest.raises(ValueError, match="speeds"):
        rl.unbalance_response(rotor, [0.0, 10.0])
    with pytest.raises(ValueError, match="n_modes"):
        rl.modal(rotor, 100.0, n_modes=0)


def test_contact_linearization_is_the_tangent_of_the_static_load_path():
    """Adding a little gravity moves the equilibrium by (K + K_c)^-1 df: the linearised stiffness
    is the derivative of the nonlinear static solution (one cage angle, so nothing is averaged)."""
    from rotorlab.equilibrium import static_equilibrium
    from rotorlab.modal import contact_linearization

    rotor = rl.paper_rotor("table3")
    K_c = contact_linearization(rotor, n_angles=1)
    g, dg = rotor.gravity, 1e-3
    q0 = static_equilibrium(rotor).q
    q1 = static_equilibrium(rotor.with_parameter("gravity", g + dg)).q
    df = rotor.gravity_vector() * dg / g
    predicted = linalg.solve(rotor.K + K_c, df)
    np.testing.assert_allclose(q1 - q0, predicted, rtol=1e-3, atol=1e-6 * np.abs(predicted).max())


def test_loaded_bearings_are_stiffer_vertically_and_lift_the_first_mode():
    from rotorlab.modal import contact_linearization

    rotor = rl.paper_rotor("table3")
    K_c = contact_linearization(rotor)
    i, j = rotor.dofs.index("bearing1", "x"), rotor.dofs.index("bearing1", "y")
    assert K_c[j, j] > K_c[i, i] > 0
    # the contact is in series with the ring support, so the rotor is softer than on rigid contacts
    f_contact = rl.modal(rotor, 0.0).frequencies_hz[0]
    f_rigid = rl.modal(rl.paper_rotor("table1", support_stiffness=2.5e7), 0.0).frequencies_hz[0]
    assert f_contact < f_rigid
