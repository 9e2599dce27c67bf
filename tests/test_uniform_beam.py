"""rotorlab.uniform_beam: the uniform shaft's closed-form frequencies and rotorlab's elements converging to them."""
import numpy as np
import pytest

from rotorlab import uniform_beam as ub

MESHES = np.array([4, 6, 8, 12, 16])


def test_free_free_roots_are_the_published_ones():
    # Blevins, Formulas for natural frequency and mode shape, Table 8-1: 4.73004074, 7.85320462, 10.9956078
    assert np.allclose(ub.free_free_roots(3), [4.73004074, 7.85320462, 10.9956078], atol=1e-7)
    roots = ub.free_free_roots(8)
    assert np.allclose(np.cos(roots) * np.cosh(roots), 1.0, rtol=0, atol=1e-6 * np.cosh(roots))
    assert np.allclose(roots[4:], (2 * np.arange(5, 9) + 1) * np.pi / 2, atol=1e-5)     # the asymptote


@pytest.mark.parametrize("ends, rotary", [("pinned", False), ("pinned", True), ("free", False)])
def test_the_elements_converge_at_fourth_order(ends, rotary):
    exact = ub.uniform_beam_frequencies(0.6, 0.02, ends=ends, rotary_inertia=rotary)
    err = np.array([np.abs(ub.planar_beam_frequencies(m, length=0.6, outer_radius=0.02, ends=ends,
                                                      rotary_inertia=rotary) / exact - 1) for m in MESHES])
    order = -np.polyfit(np.log(MESHES), np.log(err[:, 0]), 1)[0]
    assert 3.7 < order < 4.3


def test_rotary_inertia_lowers_the_pinned_frequencies_by_the_rayleigh_factor():
    eb = ub.uniform_beam_frequencies(0.3, 0.03, ends="pinned", rotary_inertia=False, n_modes=4)
    ra = ub.uniform_beam_frequencies(0.3, 0.03, ends="pinned", rotary_inertia=True, n_modes=4)
    n, r_g = np.arange(1, 5), 0.03 / 2
    assert np.allclose(ra / eb, 1 / np.sqrt(1 + (n * np.pi * r_g / 0.3) ** 2), rtol=1e-13)
    fe = ub.planar_beam_frequencies(64, length=0.3, outer_radius=0.03, ends="pinned", rotary_inertia=True, n_modes=4)
    assert np.allclose(fe, ra, rtol=1e-5)                 # the elements' M_R is that rotary inertia


@pytest.mark.parametrize("call, name", [
    (lambda: ub.free_free_roots(0), "n_modes"),
    (lambda: ub.uniform_beam_frequencies(0.6, 0.02, ends="clamped", rotary_inertia=False), "ends"),
    (lambda: ub.uniform_beam_frequencies(0.6, 0.02, ends="free", rotary_inertia=True), "rotary_inertia"),
    (lambda: ub.uniform_beam_frequencies(0.6, 0.02, ends="pinned", rotary_inertia="yes"), "rotary_inertia"),
    (lambda: ub.uniform_beam_frequencies(-0.6, 0.02, ends="pinned", rotary_inertia=False), "length"),
    (lambda: ub.planar_beam_frequencies(0, length=0.6, outer_radius=0.02, ends="pinned", rotary_inertia=False),
     "n_elements"),
    (lambda: ub.planar_beam_frequencies(1, length=0.6, outer_radius=0.02, ends="pinned", rotary_inertia=False,
                                        n_modes=3), "n_modes"),
])
def test_hostile_inputs_are_refused_by_name(call, name):
    with pytest.raises(ValueError, match=name):
        call()
