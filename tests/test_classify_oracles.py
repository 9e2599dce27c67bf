"""The classification rule (negative exponent: locked; zero with a free line: quasi-periodic;
positive: chaotic) on systems whose answer is known, and the sweep's extension of unsettled values.

Oracles, none of them rotorlab's solver or classifier: every trajectory is integrated here
with scipy's solve_ivp (DOP853, rtol 1e-10), and the exponents are checked against
closed forms or published values.

* (a) A linear oscillator ``x'' + 2 zeta x' + x = cos t + 0.5 cos(sqrt(2) t)``, forced at two
  incommensurate frequencies: its steady state is a torus locked to the two forcing phases,
  and its largest exponent is exactly ``-zeta`` per unit time (the eigenvalues are
  ``-zeta +- i sqrt(1 - zeta^2)``; the Euclidean norm of a free oscillation of unit
  natural frequency decays at that rate to within ``zeta``). Locked, never quasi-periodic.
* (b) A forced van der Pol oscillator ``x'' - mu (1 - x^2) x' + x = F cos(w t)``, mu = 0.2,
  F = 0.2, w = 1.7: its limit cycle keeps its own frequency, near 1 for small mu (the
  Lindstedt correction is ``-mu^2 / 16``), so the motion is a two-frequency torus with a
  free line at order ``1 / w`` and a largest exponent of zero.
* (c) Ueda's oscillator ``x'' + 0.05 x' + x^3 = 7.5 cos t``: chaotic, largest exponent about
  0.1 per unit time (Ueda; see tests/test_chaos.py).
* (d) A lightly damped oscillator ``x'' + 2 zeta x' + x = cos(w t)``, zeta = 0.002, started
  far from its forced orbit: the free oscillation decays at ``zeta`` per unit time; the
  steady state is the closed-form period-1 orbit.
* (e) The paper's rotor (Table 3, clearance 5 um, H = 0) at 2200, 2350 and 2450 rad/s, where
  the old rule said "quasi-periodic": a free mode near 0.08 f_r still decays after 200
  revolutions, and the largest exponent is negative.
"""
from __future__ import annotations

import functools
import math
import types

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import rotorlab as rl
from rotorlab.chaos import LyapunovEstimate, largest_lyapunov
from rotorlab.classify import KINDS, MotionClass
from rotorlab.classify_rotor import LYAPUNOV_SIGMAS, classify_response, free_line, lyapunov_verdict
from rotorlab.oracles import TwoTone, Ueda
from rotorlab.sweeps import run_chunk

TWO_PI = 2 * math.pi
PER_PERIOD = 32
RTOL = dict(method="DOP853", rtol=1e-10, atol=1e-12)


class Clock:
    """A bearing-like object whose second clock runs at ``ratio`` times the forcing frequency."""

    def __init__(self, ratio):
        self.ratio = ratio

    def vc_ratio(self):
        return self.ratio


class Model:
    """Stands in for a rotor: its second forcing clocks (none, or one) are its 'ball bearings'."""

    def __init__(self, *ratios):
        self.ball_bearings = tuple(Clock(r) for r in ratios)


class Record:
    """A response with the interface classify_response and run_chunk use, from solve_ivp samples.

    ``speed`` is the angular forcing frequency (one 'revolution' = one forcing period);
    ``y`` is recorded as the velocity over the speed, so that both directions are lengths.
    """

    def __init__(self, rhs, model, speed, z0, periods, discard):
        period = TWO_PI / speed
        t = period * (discard + np.arange(periods * PER_PERIOD + 1) / PER_PERIOD)
        sol = solve_ivp(rhs, (0.0, t[-1]), z0, t_eval=t, **RTOL)
        self.x, self.v = sol.y[0, :-1], sol.y[1, :-1]
        self.final_state = sol.y[:, -1]
        self.rotor, self.speed, self.rhs = model, speed, rhs
        self.steps_per_rev, self.decimate, self.dt = PER_PERIOD, 1, period / PER_PERIOD

    def displacement(self, part, direction="x"):
        return self.x if direction == "x" else self.v / self.speed

    def poincare(self, part, directions=("x", "y"), quantity="displacement"):
        if quantity == "velocity":
            a = np.gradient(self.v, self.dt)
            data = {"x": self.v, "y": a / self.speed}
        else:
            data = {"x": self.x, "y": self.v / self.speed}
        return np.stack([data[d][::PER_PERIOD] for d in directions], axis=1)


def lyapunov_of(rhs, periods=150, align=20):
    """``classify_response``'s ``lyapunov`` callable: the two-trajectory exponent from the
    record's final state, integrated with solve_ivp (phase of the forcing: whole periods)."""

    def estimate(resp):
        def advance(z, t0, t1):
            return solve_ivp(rhs, (t0, t1), z, **RTOL).y[:, -1]

        return largest_lyapunov(advance, resp.final_state, TWO_PI / resp.speed, periods, separation=1e-8,
                                align=align)

    return estimate


def linear_two_tone(zeta):
    return TwoTone(damping=2 * zeta, cubic=0.0)          # x'' + 2 zeta x' + x = cos t + cos(sqrt 2 t) / 2


def vdp(t, z, mu=0.2, force=0.2, w=1.7):
    return (z[1], mu * (1 - z[0] ** 2) * z[1] - z[0] + force * math.cos(w * t))


ueda = Ueda(7.5)                                         # the book's oracle (rotorlab.oracles)


# ----------------------------------------------------------------- the sign rule
def test_lyapunov_verdict_bands():
    z, c = LYAPUNOV_SIGMAS
    err = 1e-3
    assert lyapunov_verdict(0.0, err) == "zero"
    assert lyapunov_verdict(z * err, err) == "zero" and lyapunov_verdict(-z * err, err) == "zero"
    assert lyapunov_verdict(0.5 * (z + c) * err, err) == "straddles"
    assert lyapunov_verdict(-0.5 * (z + c) * err, err) == "straddles"
    assert lyapunov_verdict(1.01 * c * err, err) == "positive"
    assert lyapunov_verdict(-1.01 * c * err, err) == "negative"
    assert lyapunov_verdict(-1e-9, 0.0) == "negative"                 # an exact exponent
    with pytest.raises(ValueError, match="sigmas"):
        lyapunov_verdict(0.1, 0.01, sigmas=(3.0, 2.0))
    with pytest.raises(ValueError, match="error"):
        lyapunov_verdict(0.1, -0.01)


def test_uncertainty_of_an_oscillating_and_of_a_random_growth():
    # bounded oscillation B: error B / (N T); random growth of spread s: about s / sqrt(N)
    n, T = 400, 0.5
    lam = -0.3
    osc = lam * T + 0.2 * np.cos(2 * np.pi * 0.37 * np.arange(n))
    est = LyapunovEstimate(float(np.mean(osc) / T), np.cumsum(osc) / (np.arange(1, n + 1) * T), T)
    assert est.exponent == pytest.approx(lam, abs=2e-3)
    S = np.cumsum(osc - np.mean(osc))
    assert est.uncertainty() == pytest.approx(np.max(np.abs(S)) / (n * T), rel=1e-9)
    assert est.uncertainty() < 0.2 / (n * T) * 2                       # bounded: ~1/N, not 1/sqrt(N)
    rng = np.random.default_rng(7)
    errors = []
    for _ in range(200):
        g = T * (lam + rng.standard_normal(n))
        e = LyapunovEstimate(float(np.mean(g) / T), np.cumsum(g) / (np.arange(1, n + 1) * T), T)
        errors.append((e.exponent - lam, e.uncertainty()))
    err, unc = np.array(errors).T
    # the standard error of the mean is 1 / sqrt(N) per unit time: the estimate is of that size
    assert 0.6 < np.median(unc) / (1 / math.sqrt(n) / T * T) < 1.2
    assert np.mean(np.abs(err) <= 2 * unc) > 0.85                       # a 2-sigma band covers the error
    change, change_err = e.drift()
    assert abs(change) < 4 * change_err


def test_drift_of_a_settling_growth():
    T, n = 1.0, 100
    g = -0.01 - 0.2 * np.linspace(1, 0, n)            # the exponent drifts from -0.21 to -0.01
    est = LyapunovEstimate(float(np.mean(g)), np.cumsum(g) / np.arange(1, n + 1), T)
    change, change_err = est.drift()
    assert change == pytest.approx(0.1, rel=0.02) and change > LYAPUNOV_SIGMAS[1] * change_err


# ----------------------------------------------------------------- (a) locked torus
@functools.lru_cache(maxsize=None)
def linear_torus(zeta=0.1):
    return Record(linear_two_tone(zeta), Model(math.sqrt(2)), 1.0, (0.0, 0.0), 100, 150)


def test_linear_oscillator_forced_at_two_frequencies_is_locked_never_quasi_periodic():
    zeta = 0.1
    resp = linear_torus(zeta)
    lyap = lyapunov_of(linear_two_tone(zeta), periods=60, align=5)
    est = lyap(resp)
    # closed form: the exponent is -zeta per unit time (to within zeta^2 for the Euclidean norm)
    assert est.exponent == pytest.approx(-zeta, abs=zeta ** 2)
    locked = classify_response(resp, "x", lyapunov=lyap)
    assert locked.kind == "vc-quasi-periodic" and locked.period == 1       # a torus of the two clocks
    # blind to the second clock, the samples look quasi-periodic ...
    blind = classify_response(resp, "x", vc=False)
    assert blind.kind == "quasi-periodic"
    # ... but the exponent is clearly negative: locked, not quasi-periodic
    m = classify_response(resp, "x", vc=False, lyapunov=lyap)
    assert m.kind == "unsettled" and m.kind != "quasi-periodic"
    assert lyapunov_verdict(m.lyapunov, m.lyapunov_error) == "negative"
    assert m.lyapunov == pytest.approx(-zeta * TWO_PI, abs=TWO_PI * zeta ** 2)
    assert m.free_line is None                  # every line is m f_1 + n f_2
    # told nothing of the second clock, the sqrt(2) line looks free, yet it is steady where a free
    # mode of a locked motion would lose exp(-zeta 50 T) of its amplitude: the readings disagree,
    # and the verdict is indeterminate, still not quasi-periodic
    other = Record(linear_two_tone(zeta), Model(), 1.0, (0.0, 0.0), 100, 150)
    m2 = classify_response(other, "x", lyapunov=lyap)
    assert m2.free_line == pytest.approx(math.sqrt(2), abs=0.02) and m2.free_line_decay > 0.95
    assert m2.kind == "indeterminate" and "disagree" in m2.reason


# ----------------------------------------------------------------- (b) quasi-periodic
def test_forced_van_der_pol_is_quasi_periodic_with_zero_exponent():
    w = 1.7
    resp = Record(vdp, Model(), w, (0.5, 0.0), 100, 100)
    m = classify_response(resp, "x", lyapunov=lyapunov_of(vdp, periods=200, align=50))
    assert m.kind == "quasi-periodic"
    assert lyapunov_verdict(m.lyapunov, m.lyapunov_error) == "zero"
    assert abs(m.lyapunov) < 0.01                                   # per forcing period
    # the free line is the limit cycle's own frequency, 1 - mu^2/16 (Lindstedt), in orders of w
    assert m.free_line == pytest.approx((1 - 0.2 ** 2 / 16) / w, abs=2.0 / 100)
    assert 0.9 < m.free_line_decay < 1.1


# ----------------------------------------------------------------- (c) chaos
def test_ueda_duffing_is_chaotic_with_positive_exponent():
    resp = Record(ueda, Model(), 1.0, (0.0, 0.0), 100, 100)
    m = classify_response(resp, "x", lyapunov=lyapunov_of(ueda, periods=150, align=5))
    assert m.kind == "chaotic"
    assert lyapunov_verdict(m.lyapunov, m.lyapunov_error) == "positive"
    assert 0.07 * TWO_PI < m.lyapunov < 0.15 * TWO_PI                  # published ~0.1 per unit time


# ----------------------------------------------------------------- (d) transient, extension
def lightly_damped(zeta=0.002, w=0.7):
    return lambda t, z: (z[1], -2 * zeta * z[1] - z[0] + math.cos(w * t))


def test_lightly_damped_oscillator_settles_after_extension_not_quasi_periodic():
    zeta, w = 0.002, 0.7
    rhs = lightly_damped(zeta, w)
    amp = 1 / math.hypot(1 - w * w, 2 * zeta * w)                      # closed-form forced amplitude
    z0 = (10 * amp, 0.0)                                              # far from the forced orbit
    lyap = lyapunov_of(rhs, periods=40, align=5)

    def simulate(point, revolutions=300, discard=200, initial_state=None, record=()):   # a sweep's call
        return Record(rhs, point.rotor, point.speed, z0 if initial_state is None else initial_state,
                      revolutions - discard, discard)

    point = types.SimpleNamespace(rotor=Model(), speed=w)             # what run_chunk hands to simulate

    settings = dict(parts=["x"], directions=["x", "y"], revolutions=150, discard=50, steps_per_rev=PER_PERIOD,
                    solver="", max_order=3.0, lyapunov=lyap, H=0.0, speed=None)
    # the first run: the free oscillation (order 1/w) is still there and decays
    first = classify_response(simulate(point, revolutions=150, discard=50), "x", lyapunov=lyap)
    assert first.kind == "unsettled" and first.transient
    assert first.free_line == pytest.approx(1 / w, abs=0.03)
    # the free line decays as exp(-zeta t) between the two halves of the record (50 periods apart)
    assert first.free_line_decay == pytest.approx(math.exp(-zeta * 50 * TWO_PI / w), rel=0.05)
    assert first.lyapunov == pytest.approx(-zeta * TWO_PI / w, abs=zeta ** 2 * TWO_PI / w)

    # with no extension allowed the sweep keeps "unsettled"; with one it settles
    _, kept = run_chunk(simulate, [point], "speed", [w], dict(settings, max_extension=0))
    assert MotionClass.from_dict(kept["x"][0]).kind == "unsettled"
    arrays, motions = run_chunk(simulate, [point], "speed", [w], dict(settings, max_extension=3000))
    m = MotionClass.from_dict(motions["x"][0])
    assert m.label == "period-1" and m.kind != "quasi-periodic"
    assert 0 < m.extension <= 3000 and m.extension % 150 == 0
    # the settled strobe point is the closed-form steady state, x = A cos(-phase) at t = 0 mod T
    phase = math.atan2(2 * zeta * w, 1 - w * w)
    assert arrays["points__x__x"][0][-1] == pytest.approx(amp * math.cos(-phase), rel=5e-3)


def test_kinds_have_colours_and_one_definition():
    from rotorlab.figures.plotting_nonlinear import KIND_COLORS

    assert set(KIND_COLORS) == set(KINDS) and "unsettled" in KINDS


# ----------------------------------------------------------------- (e) the rotor
def test_rotor_speeds_once_called_quasi_periodic_are_locked_and_settle():
    """Issue 10: at 2200, 2350 and 2450 rad/s (clearance 5 um, H = 0, 300 revolutions, 200
    discarded) the old rule said quasi-periodic, with exponents of -0.007 to -0.012."""
    rotor = rl.paper_rotor("table3", clearance=5e-6)
    speeds = [2200.0, 2350.0, 2450.0]
    for speed in speeds:
        resp = rl.simulate(rotor, speed, revolutions=300, discard=200, record=["disc1"])
        m = rl.classify_response(resp, "disc1", lyapunov=True)
        assert m.kind not in ("quasi-periodic", "chaotic")
        assert m.lyapunov < 0 and m.transient                              # leaning locked, still settling
        # the free line near 28-31 Hz (0.07-0.09 f_r), weaker in the second half of the record
        assert 27.0 < m.free_line * speed / TWO_PI < 32.0 and m.free_line_decay < 0.8
    # each started from the static equilibrium, as above, and run on until settled
    bif = rl.bifurcation(rotor, "speed", speeds, chunk_size=1, lyapunov=True, cache=False, progress=False,
                         n_jobs=1)
    assert all(m.kind not in ("quasi-periodic", "chaotic") for m in bif.motion)
    counts = bif.settling_counts()
    assert counts["extended"] == 3 and counts["max_extension"] == rl.sweeps.MAX_EXTENSION
    assert all(0 < m.extension <= rl.sweeps.MAX_EXTENSION for m in bif.motion)
    table = bif.regions()
    assert table.extended == 3 and f"3 of 3 values" in table.to_markdown()


def test_subharmonic_lines_are_locked_not_free():
    """A period-2 response (a line at f_r / 2) is locked to the forcing: with the subharmonic
    orders among the forced ones, f_r / 2 is not a free line; a line at 0.3 f_r still is."""

    class Signal:
        speed = TWO_PI                            # f_r = 1 Hz, 64 revolutions of 32 samples
        t = np.arange(64 * 32) / 32.0

        def __init__(self, order):
            self.order = order

        def displacement(self, part, direction="x"):
            return np.cos(TWO_PI * self.t) + 0.3 * np.cos(TWO_PI * self.order * self.t)

        def poincare(self, part, directions=("x", "y")):
            return np.zeros((64, len(directions)))

    order, decay = free_line(Signal(0.5), "x", ("x",))
    assert order == pytest.approx(0.5, abs=1e-3) and decay == pytest.approx(1.0, abs=1e-6)
    assert free_line(Signal(0.5), "x", ("x",), ratios=[0.5]) == (None, None)
    assert free_line(Signal(0.3), "x", ("x",), ratios=[0.5])[0] == pytest.approx(0.3, abs=1e-3)
