"""Spectra, peak lists, cascades and orbits.

Oracles: sinusoids of known frequency and amplitude; Parseval's theorem; and, for the
linear rotor, the steady-state unbalance response of :func:`rotorlab.unbalance_response`
(a direct complex frequency-domain solve, independent of the time integration): its 1x
amplitude and its orbit's semi-major axis.
"""
from __future__ import annotations

import functools
import math

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.simulate import simulate
from rotorlab.spectrum import Cascade, amplitude_spectrum, combination_orders, orbit, waterfall

TWO_PI = 2 * math.pi
PER_REV = 64
F_R = 1 / TWO_PI                      # rotation frequency 1 rad per unit time


def record(n_rev, *tones):
    """Sum of ``a cos(order t + phase)``, n_rev revolutions, PER_REV samples each."""
    t = np.arange(n_rev * PER_REV) * TWO_PI / PER_REV
    return t, sum(a * np.cos(o * t + ph) for a, o, ph in tones)


def test_on_bin_tones_have_exact_amplitudes_and_orders():
    t, x = record(100, (2e-5, 1.0, 0.3), (5e-6, 0.5, 1.0), (1e-6, 2.83, 0.0), (3e-7, 3.0, 2.0))
    s = amplitude_spectrum(x + 7e-5, TWO_PI / PER_REV, F_R)
    assert s.resolution == pytest.approx(F_R / 100)
    k = {o: int(round(o * 100)) for o in (0.5, 1.0, 2.83, 3.0)}
    for a, o in ((2e-5, 1.0), (5e-6, 0.5), (1e-6, 2.83), (3e-7, 3.0)):
        assert s.order[k[o]] == pytest.approx(o)
        assert s.amplitude[k[o]] == pytest.approx(a, rel=1e-9)
    assert s.amplitude[0] < 1e-18                                # the mean is removed
    orders = [round(p.order, 6) for p in s.peaks(threshold=0.01)]
    assert orders == [0.5, 1.0, 2.83, 3.0]
    assert [round(p.order, 6) for p in s.peaks(threshold=0.2)] == [0.5, 1.0]
    assert [round(p.order, 6) for p in s.peaks(max_peaks=1)] == [1.0]


def test_off_bin_tone_is_located_by_interpolation():
    t, x = record(50, (1.0, 1.0, 0.0), (0.2, 0.4837, 0.5))       # 0.4837 lies between bins
    peaks = amplitude_spectrum(x, TWO_PI / PER_REV, F_R).peaks()
    half = [p for p in peaks if p.order < 0.9][0]
    assert half.order == pytest.approx(0.4837, abs=0.05 / 50)   # within 1/20 of a bin
    assert half.amplitude == pytest.approx(0.2, rel=0.03)       # Hann scalloping corrected


def test_parseval_with_the_rectangular_window():
    rng = np.random.default_rng(0)
    x = rng.standard_normal(1024)
    s = amplitude_spectrum(x, 1e-3, 10.0, window="rect")
    a = s.amplitude
    power = np.sum(a[1:-1] ** 2) / 2 + a[-1] ** 2
    assert power == pytest.approx(np.var(x), rel=1e-12)


def test_line_fraction_and_combination_orders():
    t, x = record(100, (1.0, 1.0, 0.0), (0.1, 2.8266 - 1, 0.0))
    s = amplitude_spectrum(x, TWO_PI / PER_REV, F_R)
    assert s.line_fraction([1.0, 1.8266]) == pytest.approx(1.0, abs=1e-4)
    assert s.line_fraction([1.0]) == pytest.approx(1 / 1.01, abs=1e-4)     # power shares 1 : 0.01
    o = combination_orders([2.8266], 1, 4.0)
    expected = sorted({abs(m + n * 2.8266) for m in range(-8, 9) for n in (-1, 0, 1)
                       if abs(m + n * 2.8266) <= 4.0})
    assert np.allclose(o, expected)
    assert np.allclose(combination_orders([], 0, 3.0), [0.0, 1.0, 2.0, 3.0])


def test_input_errors():
    with pytest.raises(ValueError, match="dt"):
        amplitude_spectrum(np.ones(64), 0.0, 1.0)
    with pytest.raises(ValueError, match="rotation_frequency"):
        amplitude_spectrum(np.ones(64), 1.0, -1.0)
    with pytest.raises(ValueError, match="window"):
        amplitude_spectrum(np.ones(64), 1.0, 1.0, window="kaiser")
    with pytest.raises(ValueError, match="signal"):
        amplitude_spectrum(np.ones(4), 1.0, 1.0)
    with pytest.raises(ValueError, match="threshold"):
        amplitude_spectrum(np.ones(64), 1.0, 1.0).peaks(threshold=0.0)


# ----------------------------------------------------------------- the linear rotor
@functools.lru_cache(maxsize=None)
def linear_responses():
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    return rotor, [simulate(rotor, w, revolutions=300, discard=200, record=["disc1"]) for w in (600.0, 900.0)]


def test_rotor_spectrum_and_orbit_match_the_unbalance_response():
    rotor, responses = linear_responses()
    ref = rl.unbalance_response(rotor, [r.speed for r in responses])
    for i, resp in enumerate(responses):
        for d in ("x", "y"):
            s = rl.spectrum(resp, "disc1", d)
            k1 = int(np.argmin(np.abs(s.order - 1.0)))
            assert s.order[k1] == pytest.approx(1.0, abs=1e-12)          # 100 whole revolutions
            assert s.amplitude[k1] == pytest.approx(ref.amplitude("disc1", d)[i], rel=0.01)
            assert s.peaks(threshold=0.01)[0].order == pytest.approx(1.0, abs=1e-6)
        o = orbit(resp, "disc1", revolutions=5)
        assert o.x.size == 5 * resp.steps_per_rev
        assert o.radius == pytest.approx(ref.major_axis("disc1")[i], rel=0.01)
        assert o.centre[1] < 0                                             # sags under gravity


def test_waterfall_from_responses_and_plots():
    import matplotlib

    matplotlib.use("Agg")
    rotor, responses = linear_responses()
    c = waterfall(responses, part="disc1", direction="y", max_order=3.0)
    assert isinstance(c, Cascade) and c.amplitude.shape == (2, c.orders.size)
    assert c.orders[-1] <= 3.0 and np.allclose(c.values, [600.0, 900.0])
    assert np.allclose(c.orders[np.argmax(c.amplitude, axis=1)], 1.0)
    ax = c.plot()
    assert len(ax.get_lines()) == 2
    ax = rl.spectrum(responses[0], "disc1", "x").plot(peaks=2)
    assert ax.get_lines()[0].get_xdata().max() <= 5.0
    ax = orbit(responses[0], "disc1").plot()
    assert ax.get_lines()[0].get_xdata().size == responses[0].t.size
    with pytest.raises(ValueError, match="part"):
        waterfall(responses)


# --- the full (directional) spectrum ------------------------------------------------------------
def _revolutions(n_rev=64, per_rev=64):
    dt = 2 * np.pi / per_rev
    return np.arange(n_rev * per_rev) * dt, dt


def test_directional_circles_and_ellipse_split():
    """A forward circle shows only forward, a backward circle only backward, an ellipse (a+b)/2 and (a-b)/2."""
    from rotorlab.spectrum import directional_spectrum
    t, dt = _revolutions()
    f_r = 1 / (2 * np.pi)
    for sense in (+1, -1):
        d = directional_spectrum(3e-6 * np.cos(2 * t), sense * 3e-6 * np.sin(2 * t), dt, f_r)
        k = int(np.argmin(abs(d.forward.order - 2.0)))
        main, other = (d.forward, d.backward) if sense > 0 else (d.backward, d.forward)
        assert main.amplitude[k] == pytest.approx(3e-6, rel=1e-12)
        assert other.amplitude.max() < 1e-18
        assert d.whirl(2.0) == ("forward" if sense > 0 else "backward")
    a, b = 5e-6, 2e-6
    d = directional_spectrum(a * np.cos(0.5 * t), b * np.sin(0.5 * t), dt, f_r, window="rect")
    k = int(np.argmin(abs(d.forward.order - 0.5)))
    assert d.forward.amplitude[k] == pytest.approx((a + b) / 2, rel=1e-12)
    assert d.backward.amplitude[k] == pytest.approx((a - b) / 2, rel=1e-12)


def test_directional_sums_to_the_single_sided_spectrum_of_x():
    """Parseval per line: for y = 0 each circle is half the x amplitude (independent check via rfft)."""
    from rotorlab.spectrum import amplitude_spectrum, directional_spectrum
    t, dt = _revolutions()
    rng = np.random.default_rng(3)
    x = sum(rng.uniform(1, 3) * 1e-6 * np.cos(o * t + rng.uniform(0, 6)) for o in (0.25, 1.0, 2.83))
    d = directional_spectrum(x, np.zeros_like(x), dt, 1 / (2 * np.pi))
    s = amplitude_spectrum(x, dt, 1 / (2 * np.pi))
    assert np.allclose(d.forward.amplitude[1:-1] + d.backward.amplitude[1:-1], s.amplitude[1:-1], atol=1e-15)


def test_directional_bad_input():
    from rotorlab.spectrum import directional_spectrum
    with pytest.raises(ValueError, match="same length"):
        directional_spectrum(np.ones(16), np.ones(15), 0.1, 1.0)
    with pytest.raises(ValueError, match="dt"):
        directional_spectrum(np.ones(16), np.ones(16), 0.0, 1.0)
    with pytest.raises(ValueError, match="y"):
        directional_spectrum(np.ones(16), np.full(16, np.nan), 0.1, 1.0)


def test_whirl_radii_are_the_lines_of_the_directional_spectrum():
    """The closed-form split of X, Y against the FFT of x + i y of the same ellipse (rect window, on a bin)."""
    from rotorlab.spectrum import directional_spectrum, whirl_radii
    t, dt = _revolutions()
    rng = np.random.default_rng(7)
    for _ in range(5):
        X, Y = complex(*rng.normal(size=2)) * 1e-6, complex(*rng.normal(size=2)) * 1e-6
        x, y = (X * np.exp(1j * t)).real, (Y * np.exp(1j * t)).real
        d = directional_spectrum(x, y, dt, 1 / (2 * np.pi), window="rect")
        split, line = whirl_radii(X, Y), d.radii(1.0)
        assert split.forward == pytest.approx(line.forward, rel=1e-10)
        assert split.backward == pytest.approx(line.backward, rel=1e-10)
        assert split.whirl == line.whirl == d.whirl(1.0)
        # the band holds the whole line: with the rectangular window on a bin, the line itself
        band = d.band_radii(1.0, relative_width=0.05)
        assert band.forward == pytest.approx(line.forward, rel=1e-10)
        # the signed area swept, mean(x y' - y x'), has the sign of the whirl (an independent reading)
        assert (np.mean(x * np.gradient(y, dt) - y * np.gradient(x, dt)) > 0) == (split.whirl == "forward")
    arrays = whirl_radii(np.array([1.0, 1.0]), np.array([-1j, 1j]))
    assert np.allclose(arrays.forward, [1.0, 0.0]) and np.allclose(arrays.backward, [0.0, 1.0])
    with pytest.raises(ValueError, match="scalar"):
        arrays.whirl
    with pytest.raises(ValueError, match="same shape"):
        whirl_radii(np.ones(2), np.ones(3))
    with pytest.raises(ValueError, match="X"):
        whirl_radii(np.nan, 1.0)
    with pytest.raises(ValueError, match="relative_width"):
        d.band_radii(1.0, relative_width=1.5)
    with pytest.raises(ValueError, match="order"):
        d.radii(-1.0)


def test_synchronous_amplitude_is_the_closed_form_unbalance_response():
    from rotorlab.spectrum import synchronous_amplitude
    rotor = rl.paper_jeffcott(bearing=None, gravity=0.0)
    wn = rotor.critical_speeds()[0]
    errors = {}
    for n in (128, 256):
        resp = simulate(rotor, 1.3 * wn, revolutions=200, discard=190, steps_per_rev=n)
        X = synchronous_amplitude(resp, "disc")
        Y = synchronous_amplitude(resp, "disc", "y")
        X0, Y0 = rotor.unbalance_response(1.3 * wn)
        errors[n] = max(abs(X / X0 - 1), abs(Y / Y0 - 1))
    assert errors[256] < 2e-3 and 3.0 < errors[128] / errors[256] < 5.0     # Newmark's O(dt^2), towards it
    with pytest.raises(ValueError, match="direction"):
        synchronous_amplitude(resp, "disc", "z")
