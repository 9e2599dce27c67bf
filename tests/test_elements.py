"""Shaft element, discs and supports against the sympy derivation, element theory and closed forms."""
import numpy as np
import pytest
from scipy import linalg

import rotorlab as rl
from rotorlab.beam_derivation import element_matrices_numeric, rigid_disc_gyroscopic_symbolic
from rotorlab.elements import XZ

E, RHO = 209e9, 7850.0


@pytest.mark.parametrize("length,ro,ri", [(0.1, 0.02, 0.0), (0.05, 0.02, 0.0), (0.3, 0.03, 0.015)])
def test_element_matrices_equal_sympy_derivation(length, ro, ri):
    el = rl.ShaftElement(length, ro, ri, RHO, E)
    ref = element_matrices_numeric(el.length, el.area, el.second_moment, el.polar_moment, RHO, E)
    for key, mat in (("M_T", el.M_T()), ("M_R", el.M_R()), ("K", el.K()), ("G", el.G())):
        np.testing.assert_allclose(mat, ref[key], rtol=1e-12, atol=1e-12 * np.abs(ref[key]).max(), err_msg=key)


def test_element_matrix_properties():
    el = rl.ShaftElement(0.15, 0.02, 0.005)
    M, K, G = el.M(), el.K(), el.G()
    np.testing.assert_allclose(M, M.T, atol=0)
    np.testing.assert_allclose(K, K.T, atol=0)
    np.testing.assert_allclose(G, -G.T, atol=0)
    assert np.all(np.diag(G) == 0)
    assert np.all(linalg.eigvalsh(M) > 0)
    k_eig = linalg.eigvalsh(K)
    assert np.all(k_eig > -1e-9 * k_eig.max())
    # a free element has 4 rigid-body modes: 2 translations and 2 rotations
    assert np.sum(k_eig < 1e-9 * k_eig.max()) == 4
    # total translational mass of the element is rho A l in each direction
    ones_x = np.zeros(8)
    ones_x[[0, 4]] = 1.0
    assert np.isclose(ones_x @ el.M_T() @ ones_x, el.mass, rtol=1e-12)


def test_disc_gyroscopic_matches_energy_derivation():
    d = rl.Disc(node=2, mass=15.0, diametral_inertia=0.0375)
    sym = rigid_disc_gyroscopic_symbolic()
    jp = list(sym.free_symbols)[0]
    np.testing.assert_allclose(d.G()[2:, 2:], np.array(sym.subs(jp, d.polar_inertia), dtype=float))
    assert d.polar_inertia == 2 * d.diametral_inertia


def _planar_beam(n, L, ro, rotary):
    """Global x-z plane matrices of a uniform beam of n elements (DOFs x, theta_y per node)."""
    el = rl.ShaftElement(L / n, ro)
    Me = (el.M() if rotary else el.M_T())[np.ix_(XZ, XZ)]
    Ke = el.K()[np.ix_(XZ, XZ)]
    N = 2 * (n + 1)
    M, K = np.zeros((N, N)), np.zeros((N, N))
    for k in range(n):
        idx = np.arange(2 * k, 2 * k + 4)
        M[np.ix_(idx, idx)] += Me
        K[np.ix_(idx, idx)] += Ke
    return el, M, K


def _pinned_frequencies(n, L, ro, rotary, n_modes=3):
    el, M, K = _planar_beam(n, L, ro, rotary)
    free = [i for i in range(M.shape[0]) if i not in (0, 2 * n)]  # x = 0 at both ends
    w2 = linalg.eigh(K[np.ix_(free, free)], M[np.ix_(free, free)], eigvals_only=True)
    return np.sqrt(w2[:n_modes]), el


def _free_frequencies(n, L, ro, n_modes=3):
    el, M, K = _planar_beam(n, L, ro, rotary=False)
    w2 = linalg.eigh(K, M, eigvals_only=True)
    return np.sqrt(np.clip(w2[2:2 + n_modes], 0, None)), el


def test_pinned_beam_converges_to_euler_bernoulli_at_fourth_order():
    L, ro = 1.0, 0.02
    errors = []
    for n in (4, 8, 16):
        w, el = _pinned_frequencies(n, L, ro, rotary=False)
        k = np.arange(1, 4) * np.pi / L
        exact = k**2 * np.sqrt(E * el.second_moment / (RHO * el.area))
        errors.append(np.abs(w - exact) / exact)
    errors = np.array(errors)
    assert np.all(errors[-1] < 1e-4)
    rates = np.log2(errors[:-1] / errors[1:])
    # cubic Hermite elements: frequency error O(h^4)
    assert np.all((rates > 3.7) & (rates < 4.3)), rates


def test_pinned_rayleigh_beam_converges_to_rayleigh_closed_form():
    L, ro = 0.6, 0.04  # stocky, so rotary inertia matters
    w, el = _pinned_frequencies(32, L, ro, rotary=True)
    k = np.arange(1, 4) * np.pi / L
    r2 = el.second_moment / el.area
    exact = np.sqrt(E * el.second_moment * k**4 / (RHO * el.area * (1 + r2 * k**2)))
    np.testing.assert_allclose(w, exact, rtol=2e-5)
    w_eb, _ = _pinned_frequencies(32, L, ro, rotary=False)
    assert np.all(w < w_eb)  # rotary inertia lowers every frequency


def test_free_free_beam_converges_to_closed_form():
    L, ro = 1.0, 0.02
    beta_L = np.array([4.730040745, 7.853204624, 10.99560784])
    errs = []
    for n in (10, 20, 40):
        w, el = _free_frequencies(n, L, ro)
        exact = beta_L**2 * np.sqrt(E * el.second_moment / (RHO * el.area * L**4))
        errs.append(np.abs(w - exact) / exact)
    assert np.all(errs[-1] < 1e-5)
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all((rates > 3.6) & (rates < 4.4)), rates


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="length"):
        rl.ShaftElement(-0.1, 0.02)
    with pytest.raises(ValueError, match="outer_radius"):
        rl.ShaftElement(0.1, 0.0)
    with pytest.raises(ValueError, match="inner_radius"):
        rl.ShaftElement(0.1, 0.02, inner_radius=0.02)
    with pytest.raises(ValueError, match="density"):
        rl.ShaftElement(0.1, 0.02, density=float("nan"))
    with pytest.raises(ValueError, match="youngs_modulus"):
        rl.ShaftElement(0.1, 0.02, youngs_modulus=float("inf"))
    with pytest.raises(ValueError, match="mass"):
        rl.Disc(node=2, mass=0.0, diametral_inertia=0.1)
    with pytest.raises(ValueError, match="diametral_inertia"):
        rl.Disc(node=2, mass=1.0, diametral_inertia=-1)
    with pytest.raises(ValueError, match="eccentricity"):
        rl.Disc(node=2, mass=1.0, diametral_inertia=0.1, eccentricity=-1e-5)
    with pytest.raises(ValueError, match="stiffness"):
        rl.LinearBearing(node=1, stiffness=0.0)
    with pytest.raises(ValueError, match="support_stiffness"):
        rl.BearingRing(node=1, mass=2.0, support_stiffness=-1.0)
    with pytest.raises(ValueError, match="inner_race_radius"):
        rl.BallBearing(1, "ring1", 9, 5e9, 5e-5, inner_race_radius=0.05, outer_race_radius=0.04)
    with pytest.raises(ValueError, match="n_balls"):
        rl.BallBearing(1, "ring1", 0, 5e9, 5e-5, 0.02, 0.04)
    with pytest.raises(ValueError, match="clearance"):
        rl.BallBearing(1, "ring1", 9, 5e9, -1e-6, 0.02, 0.04)
    with pytest.raises(ValueError, match="contact_stiffness"):
        rl.BallBearing(1, "ring1", 9, 0.0, 1e-6, 0.02, 0.04)
