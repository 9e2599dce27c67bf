"""The Timoshenko option of the shaft element: against its sympy derivation, the Rayleigh
element it extends, Cowper's shear coefficient, and the closed-form frequencies of a
pinned-pinned Timoshenko beam."""
import numpy as np
import pytest
from scipy import linalg

import rotorlab as rl
from rotorlab import beam_derivation as bd
from rotorlab.elements import XZ, cowper_shear_coefficient

E, RHO, NU = 209e9, 7850.0, 0.3


@pytest.mark.parametrize("length,ro,ri", [(0.1, 0.02, 0.0), (0.05, 0.02, 0.0), (0.3, 0.03, 0.015)])
def test_timoshenko_matrices_equal_sympy_derivation(length, ro, ri):
    el = rl.ShaftElement(length, ro, ri, RHO, E, shear=True)
    assert el.shear_parameter > 0
    ref = bd.timoshenko_matrices_numeric(el.length, el.area, el.second_moment, el.polar_moment, RHO, E,
                                         el.shear_parameter)
    for key, mat in (("M_T", el.M_T()), ("M_R", el.M_R()), ("K", el.K()), ("G", el.G())):
        np.testing.assert_allclose(mat, ref[key], rtol=1e-12, atol=1e-12 * np.abs(ref[key]).max(), err_msg=key)


def test_shape_functions_solve_the_static_timoshenko_equations():
    """EI psi'' + kGA (w' - psi) = 0 and (w' - psi)' = 0 hold exactly for every shape function."""
    N_w, N_psi = bd.timoshenko_shape_functions()
    for k in range(4):
        gamma = N_w[k].diff(bd.z) - N_psi[k]
        assert bd.sp.simplify(gamma.diff(bd.z)) == 0
        # kGA / EI = 12 / (Phi l^2)
        assert bd.sp.simplify(N_psi[k].diff(bd.z, 2) + 12 * gamma / (bd.Phi * bd.l**2)) == 0


def test_without_shear_the_element_is_the_rayleigh_element():
    plain, off = rl.ShaftElement(0.15, 0.02, 0.005), rl.ShaftElement(0.15, 0.02, 0.005, shear=False)
    assert off.shear_parameter == 0.0
    for name in ("M_T", "M_R", "K", "G"):
        np.testing.assert_array_equal(getattr(plain, name)(), getattr(off, name)())
    sym = bd.timoshenko_planar_symbolic()
    nn, dd, cc = rl.elements._planar(0.15)
    for key, mat in (("nn", nn), ("dd", dd), ("cc", cc)):
        np.testing.assert_allclose(np.array(sym[key].subs({bd.Phi: 0, bd.l: 0.15}), dtype=float), mat, rtol=1e-13)


def test_timoshenko_element_properties():
    el = rl.ShaftElement(0.05, 0.03, shear=True)
    M, K = el.M(), el.K()
    np.testing.assert_allclose(M, M.T, atol=0)
    np.testing.assert_allclose(K, K.T, atol=0)
    k_eig = linalg.eigvalsh(K)
    assert np.sum(k_eig < 1e-9 * k_eig.max()) == 4          # still 4 rigid-body modes
    ones_x = np.zeros(8)
    ones_x[[0, 4]] = 1.0
    assert np.isclose(ones_x @ el.M_T() @ ones_x, el.mass, rtol=1e-12)
    # a cantilever tip load: the element is exact, deflection P l^3/(3EI) + P l/(kGA)
    P = 1.0
    u = linalg.solve(K[np.ix_(XZ, XZ)][2:, 2:], [P, 0.0])
    exact = P * el.length**3 / (3 * E * el.second_moment) + P * el.length / (
        el.shear_coefficient * el.shear_modulus * el.area)
    assert np.isclose(u[0], exact, rtol=1e-12)


def test_cowper_coefficient():
    assert np.isclose(cowper_shear_coefficient(0.02), 6 * 1.3 / 8.8, rtol=1e-15)
    thin = cowper_shear_coefficient(1.0, 1.0 - 1e-9)
    assert np.isclose(thin, 2 * 1.3 / (4 + 3 * 0.3), rtol=1e-8)
    with pytest.raises(ValueError, match="poissons_ratio"):
        rl.ShaftElement(0.1, 0.02, shear=True, poissons_ratio=0.5)
    with pytest.raises(ValueError, match="shear"):
        rl.ShaftElement(0.1, 0.02, shear="yes")


def timoshenko_pinned_frequencies(L, el, n_modes):
    """Closed form: w = W sin(kz), psi = Psi cos(kz), k = n pi / L, in the two Timoshenko equations.

    (kGA k^2 - rho A w^2)(E I k^2 + kGA - rho I w^2) = (kGA k)^2; the lower root is the bending mode.
    """
    kGA = el.shear_coefficient * el.shear_modulus * el.area
    rA, rI, EI = RHO * el.area, RHO * el.second_moment, E * el.second_moment
    out = []
    for n in range(1, n_modes + 1):
        k = n * np.pi / L
        a = rA * rI
        b = -(rA * (EI * k**2 + kGA) + rI * kGA * k**2)
        c = kGA * k**2 * (EI * k**2 + kGA) - (kGA * k) ** 2
        out.append(np.sqrt(min(np.roots([a, b, c]).real)))
    return np.array(out)


def _pinned_fe(n, L, ro, shear):
    el = rl.ShaftElement(L / n, ro, shear=shear)
    Me, Ke = el.M()[np.ix_(XZ, XZ)], el.K()[np.ix_(XZ, XZ)]
    N = 2 * (n + 1)
    M, K = np.zeros((N, N)), np.zeros((N, N))
    for k in range(n):
        idx = np.arange(2 * k, 2 * k + 4)
        M[np.ix_(idx, idx)] += Me
        K[np.ix_(idx, idx)] += Ke
    free = [i for i in range(N) if i not in (0, 2 * n)]
    return np.sqrt(linalg.eigh(K[np.ix_(free, free)], M[np.ix_(free, free)], eigvals_only=True)[:3]), el


def test_pinned_pinned_stubby_beam_converges_to_timoshenko_frequencies():
    """Converged FE equals the Timoshenko frequency equation.

    The element's shear strain ``w' - psi`` is constant over each element (exact in
    statics), so the frequencies converge at second order, not the fourth of the
    Rayleigh element; a Richardson step on that order must land on the closed form.
    """
    L, ro = 0.4, 0.04                                        # L / d = 5: shear matters
    meshes = (10, 20, 40, 80)
    w = [_pinned_fe(n, L, ro, shear=True) for n in meshes]
    exact = timoshenko_pinned_frequencies(L, w[0][1], 3)
    errors = np.array([np.abs(wn / exact - 1) for wn, _ in w])
    order = np.log2(errors[:-1] / errors[1:])
    assert np.all(np.abs(order - 2.0) < 0.05)
    richardson = (4 * w[-1][0] - w[-2][0]) / 3
    assert np.all(np.abs(richardson / exact - 1) < 2e-6)
    # and the closed form is not the Rayleigh one: shear lowers the modes by percent
    w_rayleigh, _ = _pinned_fe(80, L, ro, shear=False)
    assert np.all(w_rayleigh / exact - 1 > 0.01)
