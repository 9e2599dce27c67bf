"""Motion classification on systems whose answer is known.

Oracles (the forced oscillators of rotorlab.oracles, integrated with scipy's solve_ivp, DOP853, rtol 1e-10: not the code under test):

* Ueda's oscillator ``x'' + 0.05 x' + x^3 = B cos t``: chaotic at B = 7.5 (Ueda's attractor);
  period-1 at B = 0.5. Started from rest at B = 4.7 it settles on a period-1 orbit with
  strobe point x = 2.708; continued to B = 4.8 it is period-2 (x = 2.652 and 2.731, on
  either side): a period doubling near B = 4.75, which we located by continuation in B
  in steps of 0.05 (the other period-1 branch, reached by continuation from B = 4.5,
  doubles near 4.75 too).
* A two-frequency signal ``cos t + 0.5 cos(sqrt(2) t)`` sampled at its period 2 pi, and a
  Duffing oscillator forced at 1 and sqrt(2) (a forced torus): quasi-periodic.
* A linear forced oscillator: period-1, exactly (closed form), and while its transient dies out.
* A parametrically excited oscillator whose stiffness varies at 2.8266 times the forcing
  frequency (the paper's VC ratio N_b R_i/(R_i + R_o)): a VC torus; a forced van der Pol
  oscillator (self-excited second frequency): quasi-periodic but not VC.
"""
from __future__ import annotations

import functools
import math

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.classify import MotionClass, classify_motion, count_clusters
from rotorlab.classify_rotor import classify_response, classify_strobe, phase_residual
from rotorlab.oracles import Duffing, TwoTone, Ueda, strobe
from rotorlab.simulate import simulate
from rotorlab.spectrum import combination_orders

TWO_PI = 2 * math.pi
VC_RATIO = 9 * 0.0201 / (0.0201 + 0.0439)


def integrate(rhs, z0, period, n, discard, per_period=1):
    """Samples ``per_period`` times a period, after ``discard`` periods: (t, x, v)."""
    return strobe(rhs, z0, n, discard, per_period=per_period, period=period, rtol=1e-10)


ueda = Ueda                                   # Ueda(B): the book's oracle (rotorlab.oracles)


@functools.lru_cache(maxsize=None)
def ueda_strobe(B, n, discard, z0=(0.0, 0.0)):
    _, x, v = integrate(ueda(B), z0, TWO_PI, n, discard)
    return np.c_[x, v]


class FakeBearing:
    def vc_ratio(self):
        return VC_RATIO


class FakeRotor:
    ball_bearings = (FakeBearing(), FakeBearing())
    n_dof = 1


class SampledResponse:
    """A response with the interface classify_response uses, from a densely sampled record."""

    def __init__(self, x, v, speed, per_rev, rotor=FakeRotor()):
        self.x, self.v, self.speed, self.per_rev, self.rotor = x, v, speed, per_rev, rotor

    def displacement(self, part, direction="x"):
        return self.x if direction == "x" else self.v / self.speed

    def poincare(self, part, directions=("x", "y"), quantity="displacement"):
        data = {"x": self.x, "y": self.v / self.speed}
        if quantity == "velocity":
            data = {"x": self.v, "y": np.gradient(self.v, TWO_PI / self.speed / self.per_rev) / self.speed}
        return np.stack([data[d][::self.per_rev] for d in directions], axis=1)


# ----------------------------------------------------------------- Duffing (Ueda)
def test_ueda_attractor_at_B_7_5_is_chaotic():
    m = classify_motion(ueda_strobe(7.5, 150, 100))
    assert m.kind == "chaotic" and m.period is None
    assert m.zero_one > 0.9
    assert m.neighbour_rank > 5 and m.divergence > 0.2         # neighbours separate
    assert m.cluster_counts[0] < m.cluster_counts[1] < m.cluster_counts[2]


def test_ueda_small_forcing_is_period_1():
    m = classify_motion(ueda_strobe(0.5, 60, 150))
    assert m.label == "period-1" and m.n_clusters == 1 and not m.settling


def test_ueda_period_doubling_between_B_4_7_and_4_8():
    before = ueda_strobe(4.7, 40, 160)
    z0 = (float(before[-1, 0]), float(before[-1, 1]))
    # continue from the last B = 4.7 sample (a whole number of periods: same forcing phase)
    _, x, v = integrate(ueda(4.8), z0, TWO_PI, 40, 100)
    after = np.c_[x, v]
    m1, m2 = classify_motion(before), classify_motion(after)
    assert m1.label == "period-1" and before[-1, 0] == pytest.approx(2.708, abs=1e-3)
    assert m2.label == "period-2" and m2.n_clusters == 2 and m2.cluster_counts == (2, 2, 2)
    assert min(after[:2, 0]) < before[-1, 0] < max(after[:2, 0])      # the fixed point splits in two
    assert classify_motion(after[::2]).label == "period-1"            # strobed every 2 periods


# ----------------------------------------------------------------- quasi-periodic
def test_two_frequency_signal_sampled_at_one_period_is_quasi_periodic():
    t = TWO_PI * np.arange(200)
    s = np.c_[np.cos(t) + 0.5 * np.cos(math.sqrt(2) * t),
              -np.sin(t) - 0.5 * math.sqrt(2) * np.sin(math.sqrt(2) * t)]
    m = classify_motion(s)
    assert m.kind == "quasi-periodic"
    assert m.neighbour_rank <= 1 and abs(m.divergence) < 0.02 and m.zero_one < 0.3
    assert m.cluster_counts == (50, 100, 200)                          # grows with the sample


def test_three_frequency_signal_is_not_called_chaotic():
    t = TWO_PI * np.arange(400)                     # a 2-torus section: neighbours mix, never separate
    r2, r3 = math.sqrt(2), math.sqrt(3)
    s = np.c_[np.cos(t) + 0.5 * np.cos(r2 * t) + 0.3 * np.cos(r3 * t),
              -np.sin(t) - 0.5 * r2 * np.sin(r2 * t) - 0.3 * r3 * np.sin(r3 * t)]
    m = classify_motion(s)
    assert m.kind == "indeterminate" and m.neighbour_rank > 2      # not an invariant circle ...
    assert abs(m.divergence) < 0.1 and m.zero_one < 0.5           # ... but nothing separates


def test_forced_torus_is_quasi_periodic_even_where_the_0_1_test_alone_fails():
    _, x, v = integrate(TwoTone(), (0.0, 0.0), TWO_PI, 100, 150)        # forced at 1 and sqrt 2
    s = np.c_[x, v]
    assert rl.zero_one_test(x).K > 0.5           # 100 samples: the 0-1 test alone says "chaos"
    m = classify_motion(s)
    assert m.kind == "quasi-periodic" and m.neighbour_rank == 0
    assert classify_motion(s, zero_one_min_samples=100).kind == "indeterminate"


# ----------------------------------------------------------------- linear oscillator
def test_linear_forced_oscillator_is_period_1_and_settling_is_recognised():
    w, zeta = 0.7, 0.05

    rhs = Duffing(damping=2 * zeta, stiffness=1.0, cubic=0.0, force=1.0, frequency=w)

    _, x, v = integrate(rhs, (0.0, 0.0), TWO_PI / w, 60, 60)
    m = classify_motion(np.c_[x, v])
    assert m.label == "period-1" and not m.settling
    # closed-form steady state: amplitude 1/sqrt((1-w^2)^2 + (2 zeta w)^2), phase lag
    amp = 1 / math.hypot(1 - w * w, 2 * zeta * w)
    phase = math.atan2(2 * zeta * w, 1 - w * w)
    assert x[-1] == pytest.approx(amp * math.cos(-phase), rel=1e-6)
    # early on the transient is still there: settling onto period-1
    _, x, v = integrate(rhs, (0.0, 0.0), TWO_PI / w, 60, 3)
    early = classify_motion(np.c_[x, v])
    assert early.label == "period-1" and early.settling


# ----------------------------------------------------------------- tolerance and scale
def test_tolerance_is_relative_to_the_size_of_the_motion_not_the_spread():
    rng = np.random.default_rng(1)
    point = np.array([3e-5, -7e-5])
    tiny = point + 1e-10 * rng.standard_normal((50, 2))    # 1e-5 of the motion's size
    assert classify_motion(tiny).label == "period-1"
    assert classify_motion(tiny, scale=1e-8).label != "period-1"      # a tiny orbit: now distinct
    cloud = point + 1e-6 * rng.standard_normal((50, 2))    # 1e-2 of the size: distinct points
    assert classify_motion(cloud).kind != "periodic"
    assert classify_motion(cloud, rtol=0.2).label == "period-1"


def test_cluster_count_must_be_stable_as_the_sample_grows():
    drift = np.c_[np.linspace(1.0, 1.02, 200), np.zeros(200)]     # each step < tolerance, drifting
    m = classify_motion(drift)
    assert m.kind != "periodic"
    assert m.cluster_counts[0] < m.cluster_counts[1] < m.cluster_counts[2]
    assert count_clusters(np.tile([[1.0, 0], [0, 1.0], [-1.0, 0]], (10, 1)), 1e-3) == 3


def test_period_3_and_short_or_bad_input():
    s = np.tile([[1.0, 0.0], [0.3, 0.2], [-0.4, 0.9]], (20, 1))
    assert classify_motion(s).label == "period-3"
    assert classify_motion(s[:10]).kind == "indeterminate"
    assert classify_motion(np.zeros((30, 2))).label == "period-1"
    with pytest.raises(ValueError, match="samples"):
        classify_motion(np.array([[np.nan, 0.0]] * 30))
    with pytest.raises(ValueError, match="scale"):
        classify_motion(s, scale=-1.0)
    with pytest.raises(ValueError, match="rtol"):
        classify_motion(s, rtol=2.0)


def test_motion_class_round_trips_through_json():
    m = classify_motion(ueda_strobe(0.5, 60, 150))
    assert MotionClass.from_dict(m.to_dict()) == m


# ----------------------------------------------------------------- VC quasi-periodicity
@functools.lru_cache(maxsize=None)
def vc_torus():
    def rhs(t, z):     # stiffness varying at the VC ratio, forced at the rotation frequency
        return (z[1], -0.1 * z[1] - (1 + 0.3 * math.cos(VC_RATIO * t)) * z[0] - 0.1 * z[0] ** 3 + 0.5 * math.cos(t))

    _, x, v = integrate(rhs, (0.1, 0.0), TWO_PI, 100, 100, per_period=32)
    return SampledResponse(x, v, 1.0, 32)


def test_vc_forced_torus_is_reported_as_vc_quasi_periodic():
    resp = vc_torus()
    generic = classify_motion(resp.poincare("disc1"))
    assert generic.kind == "quasi-periodic"
    m = classify_response(resp, "disc1")
    assert m.kind == "vc-quasi-periodic" and m.label == "vc-quasi-periodic" and m.period == 1
    assert m.vc_ratio == pytest.approx(VC_RATIO) and m.phase_residual < 0.01
    # its spectrum holds only lines m f_r + n f_vc with small integers
    spec = rl.amplitude_spectrum(resp.x, TWO_PI / 32, 1 / TWO_PI)
    combos = combination_orders([VC_RATIO], 2, 16.0)
    peaks = spec.peaks(threshold=0.01)
    found = np.array([p.order for p in peaks])
    for line in (1.0, VC_RATIO - 1.0, 3.0 - VC_RATIO):                  # f_r, f_vc - f_r, 3 f_r - f_vc
        assert np.min(np.abs(found - line)) < 0.005
    assert all(np.min(np.abs(combos - p.order)) < 0.01 for p in peaks)
    assert spec.line_fraction(combos) > 0.999


def test_self_excited_torus_is_quasi_periodic_not_vc():
    w = 1.7

    def vdp(t, z):
        return (z[1], 0.2 * (1 - z[0] ** 2) * z[1] - z[0] + 0.2 * math.cos(w * t))

    _, x, v = integrate(vdp, (0.5, 0.0), TWO_PI / w, 100, 100, per_period=32)
    m = classify_response(SampledResponse(x, v, w, 32), "disc1")
    assert m.kind == "quasi-periodic" and m.phase_residual > 0.3
    assert phase_residual(vc_torus().poincare("disc1"), VC_RATIO + 0.1) > 0.1


def test_aliased_vc_torus_is_not_a_long_period():
    """23 f_vc / f_r = 65.01: a small VC torus repeats every 23 revolutions within the tolerance."""
    k = np.arange(100)
    torus = np.c_[1 + 4e-3 * np.cos(TWO_PI * VC_RATIO * k), 4e-3 * np.sin(TWO_PI * VC_RATIO * k)]
    generic = classify_motion(torus, scale=1.0)
    assert generic.label == "period-23"                     # the generic test is fooled by the aliasing
    m = classify_strobe(torus, vc_ratio=VC_RATIO, scale=1.0)
    assert m.kind == "vc-quasi-periodic" and m.period == 1 and m.phase_residual < 0.01
    assert "23 f_vc / f_r = 65.01" in m.reason and m.alias_period == 23
    # without the VC reading, or for another VC ratio, the generic verdict stands
    assert classify_strobe(torus, vc_ratio=VC_RATIO, scale=1.0, vc=False).label == "period-23"
    assert classify_strobe(torus, vc_ratio=2.7, scale=1.0).label == "period-23"


def test_aliased_period_that_is_not_a_smooth_vc_torus_is_indeterminate():
    rng = np.random.default_rng(3)
    cycle = 1 + 3e-3 * rng.standard_normal((23, 2))         # exactly 23-periodic, rough in the VC phase
    samples = np.tile(cycle, (5, 1))
    assert classify_motion(samples, scale=1.0).label == "period-23"
    m = classify_strobe(samples, vc_ratio=VC_RATIO, scale=1.0)
    assert m.kind == "indeterminate" and m.period is None and m.alias_period == 23 and m.phase_residual > 0.05
    assert "every 23 revolutions" in m.reason
    # a period that the aliasing cannot explain (7 f_vc / f_r = 19.79) stays periodic
    seven = np.tile(1 + 1e-2 * rng.standard_normal((7, 2)), (15, 1))
    assert classify_strobe(seven, vc_ratio=VC_RATIO, scale=1.0).label == "period-7"
    with pytest.raises(ValueError, match="vc_ratio"):
        classify_strobe(samples, vc_ratio=np.nan, scale=1.0)


def test_lyapunov_exponent_settles_the_verdict(monkeypatch):
    import rotorlab.classify_rotor as classify_rotor

    t = TWO_PI * np.arange(400)                     # a 2-torus section, not a VC torus
    r2, r3 = math.sqrt(2), math.sqrt(3)
    x = np.cos(t) + 0.5 * np.cos(r2 * t) + 0.3 * np.cos(r3 * t)
    v = -np.sin(t) - 0.5 * r2 * np.sin(r2 * t) - 0.3 * r3 * np.sin(r3 * t)
    resp = SampledResponse(x, v, 1.0, 1)
    resp.H, resp.solver, resp.yaw_rate, resp.steps_per_rev, resp.final_state = 0.0, "fast", 0.05, 1, None
    by_data = classify_response(resp, "disc1").kind
    assert by_data in ("quasi-periodic", "indeterminate")
    seen = {}
    n = 100
    # (exponent per revolution, oscillation of the log growth): the oscillation 0.5 cos(2 pi 0.37 j)
    # makes the standard error about 0.5 / (pi 0.37) / n ~ 0.004 per revolution
    for per_rev, wobble, kind in ((0.05, 0.0, "chaotic"), (-0.05, 0.0, "unsettled"),
                                  (0.001, 0.5, "indeterminate"),      # zero, but no free line
                                  (-0.011, 0.5, "indeterminate")):    # straddles the margin
        def fake(rotor, speed, **kw):
            seen.update(kw)
            g = per_rev + wobble * np.cos(TWO_PI * 0.37 * np.arange(n))
            return rl.chaos.LyapunovEstimate(float(np.mean(g)) / TWO_PI, np.cumsum(g) / np.arange(1, n + 1) / TWO_PI,
                                             TWO_PI)

        monkeypatch.setattr(classify_rotor, "rotor_lyapunov", fake)
        m = classify_response(resp, "disc1", lyapunov=True)
        est = fake(None, 1.0)
        assert m.kind == kind and m.lyapunov == pytest.approx(per_rev, abs=wobble / n + 1e-12)
        assert m.lyapunov_error == pytest.approx(est.uncertainty() * TWO_PI)
        assert m.free_line is None                  # one sample per revolution: no spectrum to read
        assert m.transient == (kind == "unsettled" or per_rev < 0)
    assert seen["initial_state"] is None and seen["steps_per_rev"] == 1
    assert seen["align"] == classify_rotor.LYAPUNOV_ALIGN


def test_linear_rotor_response_is_period_1():
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    resp = simulate(rotor, 1000.0, revolutions=300, discard=200, record=["disc1"])
    m = classify_response(resp, "disc1")
    assert m.label == "period-1" and m.vc_ratio is None
    assert m.scale == pytest.approx(rl.orbit(resp, "disc1").radius)


# ------------------------------------------------------------------ the kinds, one enumeration
def test_kinds_are_the_motion_enumeration_and_equal_their_strings():
    import json
    from rotorlab.classify import KINDS, Motion
    assert KINDS == ("periodic", "quasi-periodic", "vc-quasi-periodic", "chaotic", "indeterminate", "unsettled")
    assert tuple(Motion) == KINDS and all(Motion(k) == k and hash(Motion(k)) == hash(k) for k in KINDS)
    m = MotionClass(Motion.CHAOTIC)
    assert type(m.kind) is str and m.kind == "chaotic" == Motion.CHAOTIC
    back = MotionClass.from_dict(json.loads(json.dumps(m.to_dict())))   # as the sweep cache stores it
    assert back == m and back.kind == Motion.CHAOTIC
    assert MotionClass("vc-quasi-periodic", period=2).label == "vc-quasi-periodic, period-2"


@pytest.mark.parametrize("kind", ["period-1", "Chaotic", "", None])
def test_unknown_kind_raises_value_error_naming_it(kind):
    with pytest.raises(ValueError, match="kind"):
        MotionClass(kind)


def test_fewer_than_min_samples_are_indeterminate():
    from rotorlab.classify import MIN_SAMPLES, Motion
    k = np.arange(MIN_SAMPLES)
    circle = np.c_[np.cos(2.4 * k), np.sin(2.4 * k)]
    assert classify_motion(circle[:-1]).kind == Motion.INDETERMINATE
    assert "too few samples" in classify_motion(circle[:-1]).reason
    assert classify_motion(np.tile([[1.0, 0.0], [0.0, 1.0]], (MIN_SAMPLES // 2, 1))).label == "period-2"
