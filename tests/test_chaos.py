"""The 0-1 test, nearest-neighbour divergence and the two-trajectory Lyapunov exponent.

Oracles: closed forms (x' = a x; the logistic map at r = 4, whose Lyapunov exponent is
ln 2; a damped linear oscillator, whose exponent is -zeta omega_n; the linear rotor,
whose exponent is the largest real part of its eigenvalues), and the published value
for Ueda's attractor x'' + 0.05 x' + x^3 = 7.5 cos t, about 0.1 per unit time, with
the trajectories integrated by scipy's solve_ivp (DOP853, rtol 1e-9).
"""
from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from scipy import linalg
import rotorlab as rl
from rotorlab.chaos import largest_lyapunov, neighbour_divergence, zero_one_test
from rotorlab.oracles import Ueda, advance, section

TWO_PI = 2 * math.pi


ueda_advance = advance(Ueda(7.5), rtol=1e-9, atol=1e-11)


@functools.lru_cache(maxsize=None)
def ueda_strobe(n=300, discard=50):
    return section(Ueda(7.5), (0.0, 0.0), n, discard, rtol=1e-9)      # the book's oracle (rotorlab.oracles)


def logistic(n, x0=0.3):
    x = [x0]
    for _ in range(n - 1):
        x.append(4 * x[-1] * (1 - x[-1]))
    return np.array(x)


# ----------------------------------------------------------------- Lyapunov exponent
def test_lyapunov_of_exponential_growth_and_decay():
    for a in (0.3, -0.7):
        est = largest_lyapunov(lambda x, ta, tb: x * math.exp(a * (tb - ta)), [1.0], 0.5, 20)
        assert est.exponent == pytest.approx(a, abs=1e-6)
        assert est.running.shape == (20,)


def test_lyapunov_of_logistic_map_is_ln_2():
    est = largest_lyapunov(lambda x, ta, tb: 4 * x * (1 - x), [0.3], 1.0, 4000, separation=1e-10,
                           align=10)
    assert est.exponent == pytest.approx(math.log(2), rel=0.03)


def test_lyapunov_of_damped_oscillator_is_minus_zeta_omega():
    zeta, wn = 0.1, 2.0
    A = np.array([[0.0, 1.0], [-wn * wn, -2 * zeta * wn]])
    step = linalg.expm(A * 0.25)                               # exact flow over one interval
    est = largest_lyapunov(lambda x, ta, tb: step @ x, [1.0, 0.0], 0.25, 400, separation=1e-6)
    assert est.exponent == pytest.approx(-zeta * wn, rel=0.01)


def test_ueda_attractor_lyapunov_exponent_near_published_value():
    z0 = ueda_strobe()[-1]
    est = largest_lyapunov(ueda_advance, z0, TWO_PI, 120, separation=1e-8, t0=0.0, align=5)
    assert 0.07 < est.exponent < 0.15                          # published ~0.1 per unit time
    assert np.all(np.isfinite(est.running))


def test_linear_rotor_lyapunov_equals_its_least_damped_eigenvalue():
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    speed = 1000.0
    n = rotor.n_dof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-linalg.solve(rotor.M, rotor.K), -linalg.solve(rotor.M, rotor.damping_matrix(speed))]])
    expected = np.max(linalg.eigvals(A).real)
    est = rl.rotor_lyapunov(rotor, speed, revolutions=150, discard=20, align=60)
    assert est.exponent == pytest.approx(expected, rel=0.03)


def test_lyapunov_input_errors():
    adv = lambda x, ta, tb: x                                  # noqa: E731
    with pytest.raises(ValueError, match="advance"):
        largest_lyapunov("not callable", [1.0], 1.0, 10)
    with pytest.raises(ValueError, match="interval"):
        largest_lyapunov(adv, [1.0], 0.0, 10)
    with pytest.raises(ValueError, match="separation"):
        largest_lyapunov(adv, [1.0], 1.0, 10, separation=-1.0)
    with pytest.raises(ValueError, match="direction"):
        largest_lyapunov(adv, [1.0, 2.0], 1.0, 10, direction=[0.0, 0.0])
    with pytest.raises(ValueError, match="identical"):
        largest_lyapunov(lambda x, ta, tb: 0 * x, [1.0], 1.0, 10)


# ----------------------------------------------------------------- 0-1 test
def test_zero_one_separates_chaotic_from_regular_series():
    assert zero_one_test(logistic(2000)).K > 0.95
    assert zero_one_test(ueda_strobe()[:, 0]).K > 0.9
    k = np.arange(2000)
    golden = np.cos(TWO_PI * 0.5 * (math.sqrt(5) - 1) * k)     # a circle rotation
    assert abs(zero_one_test(golden).K) < 0.1
    two_tone = np.cos(TWO_PI * k) + 0.5 * np.cos(math.sqrt(2) * TWO_PI * k)   # sampled at one period
    assert abs(zero_one_test(two_tone).K) < 0.1
    assert abs(zero_one_test(np.tile([1.0, -0.4], 500)).K) < 0.1               # period-2
    assert zero_one_test(np.ones(100)).K == 0.0


def test_zero_one_is_reproducible_and_validates_input():
    x = logistic(500)
    a, b = zero_one_test(x), zero_one_test(x)
    assert a.K == b.K and np.array_equal(a.c, b.c) and a.K_c.shape == (100,)
    assert np.all((a.c > math.pi / 5) & (a.c < 4 * math.pi / 5))
    with pytest.raises(ValueError, match="at least 20"):
        zero_one_test(np.ones(10))
    with pytest.raises(ValueError, match="series"):
        zero_one_test([1.0, np.inf] * 20)


# ----------------------------------------------------------------- neighbour divergence
def test_neighbour_divergence_of_circle_and_of_chaos():
    k = np.arange(300)
    circle = neighbour_divergence(np.c_[np.cos(2.4 * k), np.sin(2.4 * k)])
    assert circle.rank == 0.0 and abs(circle.rate) < 1e-3
    log_map = neighbour_divergence(logistic(300))
    assert log_map.rank > 5 and log_map.rate > 0.3
    ueda = neighbour_divergence(ueda_strobe())
    assert ueda.rank > 5 and ueda.rate > 0.2 and ueda.n_pairs > 250
    with pytest.raises(ValueError, match="horizon"):
        neighbour_divergence(np.ones((5, 2)))
    with pytest.raises(ValueError, match="pairs"):
        neighbour_divergence(np.tile([[1.0, 0.0], [0.0, 1.0]], (20, 1)))     # all duplicates


def test_combined_exponent_of_two_directions():
    from rotorlab.chaos import LyapunovEstimate, combined_exponent

    def exact(lam, n=10):           # a constant growth: no spread, uncertainty 0
        return LyapunovEstimate(lam, np.full(n, lam), 1.0)

    assert exact(-0.3).uncertainty() == pytest.approx(0.0, abs=1e-12)
    lam, err = combined_exponent([exact(-0.30), exact(-0.26)])
    assert lam == pytest.approx(-0.28) and err == pytest.approx(0.02)       # half the spread
    assert combined_exponent(exact(0.1)) == (pytest.approx(0.1), pytest.approx(0.0, abs=1e-12))
    with pytest.raises(ValueError, match="estimates"):
        combined_exponent([])


def test_rotor_lyapunov_direction_is_checked_before_any_run():
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    with pytest.raises(ValueError, match="direction"):
        rl.rotor_lyapunov(rotor, 800.0, revolutions=10, direction=[1.0, 2.0])
    with pytest.raises(ValueError, match="direction"):
        rl.rotor_lyapunov(rotor, 800.0, revolutions=10, direction=np.zeros(2 * rotor.n_dof))


# ------------------------------------------------ the compiled estimate against the readable reference
#: (rotor clearance m, speed rad/s): the chaotic point of the issue (Table 3's 0.05 mm, 1500 rad/s) and the
#: three speeds of the classifier issue that lock (5 um, H = 0).
LYAPUNOV_POINTS = [(5e-5, 1500.0), (5e-6, 2200.0), (5e-6, 2350.0), (5e-6, 2450.0)]


@functools.lru_cache(maxsize=None)
def _settled(clearance, speed):
    return rl.simulate(rl.paper_rotor("table3", clearance=clearance), speed, revolutions=300, discard=200)


@pytest.mark.parametrize("clearance, speed", LYAPUNOV_POINTS)
def test_compiled_lyapunov_agrees_with_the_reference_estimator(clearance, speed):
    """The compiled estimator (tangent vectors advanced with the run, no Python per revolution) and
    the readable one (two trajectories, largest_lyapunov over one simulate call per revolution each):
    their exponents agree far inside the stated uncertainty, for both starting directions, at the
    chaotic point and at the three locked speeds."""
    resp = _settled(clearance, speed)
    n2 = 2 * resp.rotor.n_dof
    directions = np.stack([np.ones(n2), np.where(np.arange(n2) % 2 == 0, 1.0, -1.0)])
    kw = dict(revolutions=100, discard=1, initial_state=resp.final_state, align=20, direction=directions)
    fast = rl.rotor_lyapunov(resp.operating_point, estimator="compiled", **kw)
    slow = rl.rotor_lyapunov(resp.operating_point, estimator="reference", **kw)
    for f, s in zip(fast, slow):
        assert abs(f.exponent - s.exponent) <= 0.01 * s.uncertainty()
        assert f.uncertainty() == pytest.approx(s.uncertainty(), rel=0.02)
    per_rev = TWO_PI / speed
    lam = np.mean([f.exponent for f in fast]) * per_rev
    if speed == 1500.0:
        assert lam > 0.05                       # chaotic: clearly positive per revolution
    else:
        assert lam < 0.0                        # locked: the largest exponent is negative


def test_compiled_lyapunov_of_a_damped_oscillator_is_minus_zeta_omega():
    """Closed form: every perturbation of m x'' + c x' + k x = 0 decays as exp(-zeta omega_n t)."""
    from rotorlab.newmark import oscillator_equations
    from rotorlab.newmark_fast import lyapunov_growth

    zeta, omega_n = 0.05, 1.0
    eom = oscillator_equations(mass=1.0, damping=2 * zeta * omega_n, stiffness=omega_n ** 2, frequency=1.0)
    growth, _ = lyapunov_growth(eom, np.array([1.0]), np.array([0.0]), 0.0, TWO_PI / 128, 128,
                                np.array([[1.0, 0.0], [0.0, 1.0]]), 200)
    for g in growth:
        assert np.mean(g[20:]) / TWO_PI == pytest.approx(-zeta * omega_n, rel=2e-3)


def test_compiled_lyapunov_does_not_depend_on_its_chunks():
    """Ctrl-C acts between kernel calls; where the run is cut changes nothing (bitwise), and the
    reference run is bitwise the run simulate continues (the tangent vectors do not touch it)."""
    from rotorlab.loads import equations_at
    from rotorlab.newmark_fast import lyapunov_growth

    resp = _settled(5e-6, 2200.0)
    eom, st = equations_at(resp.operating_point), resp.final_state
    args = (eom, st.q, st.v, st.cage_angles(len(eom.contacts)), TWO_PI / 2200.0 / 256, 256,
            np.ones((2, 2 * eom.n_dof)), 12)
    whole, _ = lyapunov_growth(*args)
    cut, (q, v) = lyapunov_growth(*args, chunk_steps=5 * 256 + 37)   # chunks that end inside a revolution
    assert np.array_equal(whole, cut)
    on = rl.simulate(resp.operating_point, revolutions=12, discard=0, initial_state=st)
    assert np.array_equal(q, on.final_state.q) and np.array_equal(v, on.final_state.v)


def test_rotor_lyapunov_names_an_unknown_estimator():
    with pytest.raises(ValueError, match="estimator"):
        rl.rotor_lyapunov(rl.paper_rotor("table1"), 800.0, revolutions=10, estimator="magic")


@pytest.mark.parametrize("bearing_nodes", [None, (1, 4, 6)])
def test_tangent_growth_of_one_revolution_is_the_finite_difference_of_the_run(bearing_nodes):
    """The tangent vector follows the derivative of the Newmark map: over one revolution its log
    growth equals that of two nonlinear runs 1e-9 m apart (the finite difference), to 1e-4. With the
    paper's two bearings the kernel solves the contact part in scalars; with three, in its generic loops."""
    from rotorlab.newmark_fast import lyapunov_growth

    if bearing_nodes is None:
        resp = _settled(5e-6, 2200.0)
    else:
        rotor = rl.paper_rotor("table3", clearance=5e-6, bearing_nodes=bearing_nodes)
        resp = rl.simulate(rotor, 2200.0, revolutions=60, discard=59)
    point, st = resp.operating_point, resp.final_state
    eom = point.rotor.equations_at(point)
    n = eom.n_dof
    rng = np.random.default_rng(1)
    for e in (np.ones(2 * n), rng.standard_normal(2 * n)):
        g, _ = lyapunov_growth(eom, st.q, st.v, st.cage_angles(len(eom.contacts)), TWO_PI / 2200.0 / 256, 256,
                               e[None, :], 1)
        e = e / np.linalg.norm(e)
        eps = 1e-9
        moved = rl.State(st.q + eps * e[:n], st.v + eps * e[n:] * 2200.0, st.cage_angle)
        x = rl.simulate(point, revolutions=1, discard=0, initial_state=st).final_state
        y = rl.simulate(point, revolutions=1, discard=0, initial_state=moved).final_state
        d = np.linalg.norm(np.concatenate([y.q - x.q, (y.v - x.v) / 2200.0])) / eps
        assert g[0, 0] == pytest.approx(np.log(d), abs=1e-4)
