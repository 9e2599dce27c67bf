"""The oracles of rotorlab.oracles against closed forms, and their cached results against fresh ones."""
from __future__ import annotations

import math

import numpy as np
import pytest

from rotorlab.oracles import (UEDA_DAMPING, Duffing, TwoTone, Ueda, lyapunov, periodic_orbit, section, strobe,
                              ueda_sweep)


def test_linear_duffing_reaches_its_closed_form_steady_state():
    d, k, w = 0.1, 1.0, 0.7
    osc = Duffing(damping=d, stiffness=k, cubic=0.0, force=1.0, frequency=w)
    t, x, v = strobe(osc, (0.0, 0.0), 40, 60, per_period=8, period=2 * math.pi / w, rtol=1e-10)
    amp, lag = 1 / math.hypot(k - w * w, d * w), math.atan2(d * w, k - w * w)
    assert np.allclose(x, amp * np.cos(w * t - lag), rtol=0, atol=1e-7 * amp)
    assert np.allclose(v, -amp * w * np.sin(w * t - lag), rtol=0, atol=1e-7 * amp)


def test_linear_two_tone_is_the_sum_of_two_closed_forms():
    zeta, r = 0.1, math.sqrt(2)
    osc = TwoTone(damping=2 * zeta, cubic=0.0)
    t, x, _ = strobe(osc, (0.0, 0.0), 10, 100, per_period=16, rtol=1e-10)
    expect = sum(f / math.hypot(1 - w * w, 2 * zeta * w) * np.cos(w * t - math.atan2(2 * zeta * w, 1 - w * w))
                 for f, w in ((1.0, 1.0), (0.5, r)))
    assert np.allclose(x, expect, rtol=0, atol=1e-7)


def test_ueda_is_the_published_oscillator():
    assert UEDA_DAMPING == 0.05
    assert Ueda(7.5)(0.0, (2.0, 1.0)) == (1.0, -0.05 - 8.0 + 7.5)
    x, v = 0.3, -0.2
    assert Ueda(7.5)(1.0, (x, v))[1] == -0.05 * v - x ** 3 + 7.5 * math.cos(1.0)
    assert section(Ueda(0.5), (0.0, 0.0), 5, 150).shape == (5, 2)


def test_periodic_orbit_multipliers_obey_liouville_and_the_linear_case():
    osc = Duffing(0.3, -1.0, 1.0, 0.2, 1.2)                 # the Floquet chapter's oscillator
    z, mu = periodic_orbit(osc, (0.57, 0.41))
    T = 2 * math.pi / 1.2
    assert abs(np.prod(mu).real - math.exp(-0.3 * T)) < 1e-9      # det of the monodromy matrix
    assert np.allclose(section(osc, tuple(z), 1, 1, rtol=1e-11, period=T)[0], z, atol=1e-8)   # it is periodic
    lin = Duffing(0.2, 1.0, 0.0, 1.0, 1.0)
    _, mu = periodic_orbit(lin, (0.0, 0.0))
    lam = -0.1 + 1j * math.sqrt(1 - 0.01)                    # exp(lambda T), lambda the eigenvalues
    assert np.allclose(sorted(mu, key=lambda m: m.imag), sorted([np.exp(lam * 2 * math.pi),
                                                                 np.exp(np.conj(lam) * 2 * math.pi)],
                                                                key=lambda m: m.imag), atol=1e-9)


def test_lyapunov_of_a_damped_oscillator_is_minus_half_the_damping():
    est = lyapunov(Duffing(0.2, 1.0, 0.0, 0.0), (1.0, 0.0), 60, period=1.0, align=0)
    assert est.exponent == pytest.approx(-0.1, abs=0.01)


def test_cached_results_equal_fresh_ones(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    fresh = strobe(Ueda(4.8), (0.1, 0.0), 6, 3, per_period=4)
    for _ in range(2):                                   # a miss, then a hit
        hit = strobe(Ueda(4.8), (0.1, 0.0), 6, 3, per_period=4, cache=True)
        assert all(np.array_equal(a, b) for a, b in zip(fresh, hit))
    assert len(list((tmp_path / "oracles").glob("*.npz"))) == 1
    strobe(Ueda(4.9), (0.1, 0.0), 6, 3, per_period=4, cache=True)          # another oracle: another entry
    assert len(list((tmp_path / "oracles").glob("*.npz"))) == 2
    est = lyapunov(Ueda(7.5), (1.0, 0.0), 8, align=1)
    for _ in range(2):
        hit = lyapunov(Ueda(7.5), (1.0, 0.0), 8, align=1, cache=True)
        assert hit.exponent == est.exponent and np.array_equal(hit.running, est.running)
    sweep = ueda_sweep([3.0, 4.8], transient=2, points=3)
    for _ in range(2):
        hit = ueda_sweep([3.0, 4.8], transient=2, points=3, cache=True)
        assert all(np.array_equal(a, b) for a, b in zip(sweep, hit))
    orbit = periodic_orbit(Duffing(0.3, -1.0, 1.0, 0.2, 1.2), (0.57, 0.41))
    for _ in range(2):
        hit = periodic_orbit(Duffing(0.3, -1.0, 1.0, 0.2, 1.2), (0.57, 0.41), cache=True)
        assert np.array_equal(hit[0], orbit[0]) and np.array_equal(hit[1], orbit[1])


def test_cache_needs_an_oracle_it_can_describe():
    with pytest.raises(ValueError, match="oracle"):
        strobe(lambda t, z: (z[1], -z[0]), (1.0, 0.0), 3, cache=True)
    with pytest.raises(ValueError, match="Duffing"):
        periodic_orbit(Ueda(7.5), (0.0, 0.0))
