"""Tests for chaos: the 0-1 test, nearest-neighbour divergence and the largest Lyapunov exponent.

Three instruments, from the cheapest to the most expensive:

:func:`zero_one_test`
    The 0-1 test of Gottwald and Melbourne (correlation method, 2009) on a scalar
    series, e.g. one coordinate of a Poincare section. ``K`` near 0 means regular
    motion, near 1 chaotic. It needs long series: with ~100 samples a quasi-periodic
    series can score ``K`` near 1 (see the tests), which is why
    :func:`rotorlab.classify_motion` does not rely on it alone.
:func:`neighbour_divergence`
    How fast nearest neighbours of a sampled map move apart, from the samples alone
    (a short-horizon Rosenstein-type estimate), together with whether the neighbour
    relation survives the map (it always does on an invariant circle, whose
    dynamics preserves the cyclic order of points; it does not under chaos).
:func:`largest_lyapunov`
    The largest Lyapunov exponent by the two-trajectory (Benettin) method, for any
    integrator given as a callback ``advance(state, t0, t1) -> state``, with its
    standard error (:meth:`LyapunovEstimate.uncertainty`) and its drift over the
    record (:meth:`LyapunovEstimate.drift`).

Examples
--------
>>> import numpy as np
>>> k = np.arange(400)
>>> regular = np.cos(2 * np.pi * 0.3819660 * k)          # a circle rotation
>>> round(zero_one_test(regular).K, 1) <= 0.1
True
>>> x = [0.3]
>>> for _ in range(399): x.append(4 * x[-1] * (1 - x[-1]))   # logistic map, r = 4
>>> zero_one_test(x).K > 0.9
True
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _checks
from ._errors import renamed_options
from .newmark_fast import lyapunov_growth
from .operating_point import resolve
from .response import State
from .runner import simulate_at


@dataclass(frozen=True)
class ZeroOneResult:
    """Outcome of :func:`zero_one_test`: ``K`` is the median of ``K_c`` over the ``c`` values."""

    K: float
    K_c: np.ndarray
    c: np.ndarray


def zero_one_test(series, n_c: int = 100, seed: int = 0, c_range=(math.pi / 5, 4 * math.pi / 5),
                  n_cut: int = None) -> ZeroOneResult:
    """The 0-1 test for chaos (Gottwald and Melbourne 2009, correlation method).

    For each frequency ``c`` the series ``phi_j`` drives the translation variables
    ``p_c(n) = sum_j phi_j cos(j c)``, ``q_c(n) = sum_j phi_j sin(j c)``; their
    mean-square displacement ``M_c(n)``, less the oscillatory term
    ``(E phi)^2 (1 - cos n c) / (1 - cos c)``, grows linearly in ``n`` for chaotic
    and stays bounded for regular dynamics. ``K_c`` is the correlation of that
    displacement with ``n`` for ``n = 1 ... n_cut``; ``K`` is the median over
    ``n_c`` random ``c`` in ``c_range`` (fixed ``seed``: the result is reproducible).

    Parameters
    ----------
    series : array_like, shape (N,)
        Scalar observable, N >= 20; long series (N >= 1000) give reliable verdicts.
    n_c : int
        Number of frequencies ``c`` (>= 1).
    seed : int
        Seed of the random ``c`` values.
    c_range : (float, float)
        Interval of ``c``, inside ``(0, pi)``; the default avoids the resonances at 0 and pi.
    n_cut : int, optional
        Largest lag; default ``N // 10``.

    Returns
    -------
    ZeroOneResult

    Examples
    --------
    >>> round(zero_one_test(np.sin(0.7 * np.arange(500))).K, 1) <= 0.1
    True
    """
    phi = _checks.finite_array("series", series, ndim=1)
    N = phi.size
    if N < 20:
        raise ValueError(f"series must hold at least 20 samples, got {N}")
    n_c = _checks.integer("n_c", n_c, minimum=1)
    lo = _checks.in_range("c_range[0]", c_range[0], 0.0, math.pi, low_open=True, high_open=True)
    hi = _checks.in_range("c_range[1]", c_range[1], lo, math.pi, low_open=True, high_open=True)
    n_cut = max(N // 10, 3) if n_cut is None else _checks.integer("n_cut", n_cut, minimum=3, maximum=N // 2)
    if np.ptp(phi) == 0.0:
        return ZeroOneResult(0.0, np.zeros(n_c), np.zeros(n_c))
    rng = np.random.default_rng(seed)
    cs = np.sort(rng.uniform(lo, hi, n_c))
    jc = np.arange(1, N + 1)[:, None] * cs[None, :]
    p = np.cumsum(phi[:, None] * np.cos(jc), axis=0)          # (N, n_c) translation variables
    q = np.cumsum(phi[:, None] * np.sin(jc), axis=0)
    lags = np.arange(1, n_cut + 1)
    M = np.array([np.mean((p[n:] - p[:-n]) ** 2 + (q[n:] - q[:-n]) ** 2, axis=0) for n in lags])
    D = M - np.mean(phi) ** 2 * (1.0 - np.cos(lags[:, None] * cs)) / (1.0 - np.cos(cs))
    xi = lags - lags.mean()
    Dc = D - D.mean(axis=0)
    den = np.sqrt(np.sum(xi ** 2) * np.sum(Dc ** 2, axis=0))
    K_c = np.where(den > 0.0, (xi @ Dc) / np.where(den > 0.0, den, 1.0), 0.0)
    return ZeroOneResult(float(np.median(K_c)), K_c, cs)


@dataclass(frozen=True)
class NeighbourDivergence:
    """Outcome of :func:`neighbour_divergence`.

    Attributes
    ----------
    rate : float
        Growth of the mean log distance of neighbour pairs per sample, between one and
        ``horizon`` samples after the pairing (the pairing step itself is left out: it
        is biased, pairs being chosen where points crowd).
    rank : float
        Median, after ``horizon`` samples, of the number of points closer to ``i + k``
        than its paired point ``j + k``: 0 or 1 on an invariant circle, large under chaos.
    log_distance : ndarray
        Mean log distance for ``k = 0 ... horizon``.
    n_pairs : int
        Pairs used (pairs closer than the noise floor are dropped; fewer than 4 raise
        ValueError).
    """

    rate: float
    rank: float
    log_distance: np.ndarray
    n_pairs: int


def neighbour_divergence(samples, horizon: int = 4, floor: float = None) -> NeighbourDivergence:
    """Divergence of nearest-neighbour pairs of a sampled map, from the samples alone.

    Each sample ``i`` is paired with its nearest other sample ``j``; both are then
    followed ``k = 1 ... horizon`` samples on. On a quasi-periodic (invariant circle)
    section the pair stays together and ``j + k`` remains the nearest neighbour of
    ``i + k``; under chaos the pair separates at the rate of the largest Lyapunov
    exponent (per sample), until the distance saturates at the size of the attractor.

    Parameters
    ----------
    samples : array_like, shape (n, d) or (n,)
        Consecutive samples of the map (e.g. Poincare points), n >= horizon + 8.
    horizon : int
        Samples to follow each pair (>= 2).
    floor : float, optional
        Pairs closer than this are numerical duplicates and are dropped; default
        ``1e-9`` times the largest sample norm.

    Returns
    -------
    NeighbourDivergence

    Examples
    --------
    >>> k = np.arange(200)
    >>> circle = np.c_[np.cos(2.4 * k), np.sin(2.4 * k)]
    >>> d = neighbour_divergence(circle)
    >>> abs(d.rate) < 0.01, d.rank
    (True, 0.0)
    """
    s = _checks.finite_array("samples", samples)
    s = s[:, None] if s.ndim == 1 else s
    if s.ndim != 2:
        raise ValueError(f"samples must be a 1-D or 2-D array, got shape {s.shape}")
    horizon = _checks.integer("horizon", horizon, minimum=2)
    if s.shape[0] < horizon + 8:
        raise ValueError(f"samples must hold at least horizon + 8 = {horizon + 8} rows, got {s.shape[0]}")
    if floor is None:
        floor = 1e-9 * max(float(np.max(np.linalg.norm(s, axis=1))), np.finfo(float).tiny)
    n = s.shape[0] - horizon
    dist = np.linalg.norm(s[:, None, :] - s[None, :, :], axis=2)
    d0 = dist[:n, :n].copy()
    np.fill_diagonal(d0, np.inf)
    j = np.argmin(d0, axis=1)
    i = np.arange(n)
    keep = d0[i, j] > floor
    i, j = i[keep], j[keep]
    if i.size < 4:
        raise ValueError(f"samples must hold at least 4 distinct nearest-neighbour pairs (farther apart "
                         f"than floor = {floor:g}), got {i.size}")
    logd = np.array([np.mean(np.log(np.maximum(dist[i + k, j + k], floor))) for k in range(horizon + 1)])
    rate = (logd[horizon] - logd[1]) / (horizon - 1)
    dk = dist[i + horizon].copy()
    dk[np.arange(i.size), i + horizon] = np.inf
    closer = np.sum(dk < dist[i + horizon, j + horizon][:, None], axis=1)
    return NeighbourDivergence(float(rate), float(np.median(closer)), logd, int(i.size))


@dataclass(frozen=True)
class LyapunovEstimate:
    """Outcome of :func:`largest_lyapunov`, with the exponent's uncertainty.

    Attributes
    ----------
    exponent : float
        Largest Lyapunov exponent, per unit of the callback's time.
    running : ndarray
        The estimate after each renormalisation interval (to judge convergence).
    interval : float
        Time between renormalisations.

    Notes
    -----
    The log growth of each interval, ``g_j = ln(d_j / d_0)``, follows from ``running``,
    and the estimate is ``S_N / (N T)`` with ``S_k = g_1 + ... + g_k``. Write
    ``S_k = lambda k T + R_k``. When the growth oscillates (a rotating separation in
    the plane of a complex pair of exponents, or motion on a torus), ``R_k`` stays
    bounded and the error of the estimate is at most ``max |R_k| / (N T)``; when it
    fluctuates at random, ``R_k`` is a random walk whose largest excursion from the
    straight line through its ends is about ``sigma_g sqrt(N)`` (a Brownian bridge),
    and the same ratio is about the standard error ``sigma_g / sqrt(N)``. So
    :meth:`uncertainty` is ``max_k |S_k - (k / N) S_N| / (N T)``, read as one standard
    error in both cases (a spread over independent segments would overstate a bounded
    oscillation by ``sqrt`` of the number of segments, and say nothing of its phase).
    :meth:`drift` compares the exponents of the two halves of the record.

    Examples
    --------
    >>> growth = np.r_[np.full(10, -0.2), np.full(10, -0.1)]       # ln(d_j / d_0), interval 1
    >>> est = LyapunovEstimate(-0.15, np.cumsum(growth) / np.arange(1, 21), 1.0)
    >>> round(est.uncertainty(), 6)                                  # |S_10 - S_20 / 2| / 20
    0.025
    >>> [round(v, 6) for v in est.drift()]
    [0.1, 0.0]
    """

    exponent: float
    running: np.ndarray
    interval: float

    @property
    def growth(self) -> np.ndarray:
        """Log growth ``ln(d_j / d_0)`` of each averaged interval."""
        total = np.asarray(self.running, dtype=float) * np.arange(1, len(self.running) + 1) * self.interval
        return np.diff(np.r_[0.0, total])

    def uncertainty(self) -> float:
        """Standard error of ``exponent``: the largest departure of the accumulated log growth
        from its straight line, over the averaged time (see the notes)."""
        return _bridge_error(self.growth, self.interval)

    def drift(self) -> tuple:
        """``(change, standard_error)``: the exponent of the second half of the record less that
        of the first, and the combined :meth:`uncertainty` of the two (infinite below 8 intervals)."""
        g = self.growth
        if g.size < 8:
            return 0.0, math.inf
        first, second = g[:g.size // 2], g[g.size - g.size // 2:]
        change = (np.mean(second) - np.mean(first)) / self.interval
        return float(change), math.hypot(_bridge_error(first, self.interval), _bridge_error(second, self.interval))


def _bridge_error(growth, interval):
    """``max_k |S_k - (k / N) S_N| / (N T)`` for the log growths ``growth`` (see :class:`LyapunovEstimate`)."""
    S = np.cumsum(growth)
    k = np.arange(1, S.size + 1)
    return float(np.max(np.abs(S - k / S.size * S[-1])) / (S.size * interval))


def combined_exponent(estimates) -> tuple:
    """``(exponent, standard_error)`` from estimates of one exponent started along different directions.

    The exponent is their mean. They share the reference trajectory, so their
    :meth:`LyapunovEstimate.uncertainty` values are not averaged down: the error is
    the root mean square of those, combined with half the spread of the estimates,
    which measures what the start of the separation (its alignment with the least
    stable direction) leaves in them.

    Examples
    --------
    >>> grow = lambda lam: LyapunovEstimate(lam, np.full(10, lam), 1.0)      # exact, no spread
    >>> [round(v, 6) for v in combined_exponent([grow(-0.0062), grow(-0.0070)])]
    [-0.0066, 0.0004]
    """
    est = list(estimates) if not isinstance(estimates, LyapunovEstimate) else [estimates]
    if not est:
        raise ValueError("estimates must hold at least one LyapunovEstimate")
    lams = np.array([e.exponent for e in est], dtype=float)
    errs = np.array([e.uncertainty() for e in est], dtype=float)
    return float(np.mean(lams)), float(math.sqrt(np.mean(errs ** 2) + (0.5 * np.ptp(lams)) ** 2))


@renamed_options(transient_intervals="align")
def largest_lyapunov(advance, state, interval: float, n_intervals: int, separation: float = 1e-8,
                     t0: float = 0.0, align: int = 0, norm=None,
                     direction=None) -> LyapunovEstimate:
    """Largest Lyapunov exponent by the two-trajectory method (Benettin et al. 1980).

    A reference trajectory and a companion started ``separation`` away are advanced
    over ``interval``; the log of their distance growth is accumulated and the
    companion is pulled back to ``separation`` along the current difference. The
    exponent is the accumulated log growth divided by the elapsed time.

    Parameters
    ----------
    advance : callable
        ``advance(state, t_start, t_end) -> state``: integrates the system from
        ``t_start`` to ``t_end`` (states are 1-D float arrays).
    state : array_like
        Initial state of the reference trajectory (ideally on the attractor).
    interval : float
        Renormalisation interval (> 0), e.g. one forcing period.
    n_intervals : int
        Intervals averaged (>= 1).
    separation : float
        Distance between the trajectories after each renormalisation (> 0), in the
        metric of ``norm``; small against the attractor, large against round-off.
    t0 : float
        Start time (the systems may be non-autonomous).
    align : int
        Intervals run first with renormalisation but without accumulating (>= 0),
        so that the reference reaches the attractor and the separation turns into
        the most unstable direction.
    norm : callable, optional
        ``norm(difference) -> float``; default Euclidean. Use a weighted norm when
        the state mixes units.
    direction : array_like, optional
        Initial separation direction; default ``(1, 1, ...)``.

    Returns
    -------
    LyapunovEstimate

    Examples
    --------
    >>> adv = lambda x, ta, tb: x * np.exp(0.3 * (tb - ta))      # x' = 0.3 x
    >>> round(largest_lyapunov(adv, [1.0], 1.0, 10).exponent, 6)
    0.3
    """
    if not callable(advance):
        raise ValueError("advance must be a callable advance(state, t_start, t_end) -> state")
    x = _checks.finite_array("state", state, ndim=1).copy()
    interval = _checks.positive("interval", interval)
    n_intervals = _checks.integer("n_intervals", n_intervals, minimum=1)
    separation = _checks.positive("separation", separation)
    t = _checks.finite("t0", t0)
    align = _checks.integer("align", align, minimum=0)
    norm = np.linalg.norm if norm is None else norm
    e = np.ones_like(x) if direction is None else _checks.finite_array("direction", direction, ndim=1)
    if e.shape != x.shape or norm(e) == 0.0:
        raise ValueError("direction must be a non-zero vector of the state's shape")
    y = x + e * (separation / norm(e))
    total = 0.0
    running = np.empty(n_intervals)
    for k in range(align + n_intervals):
        x = np.asarray(advance(x, t, t + interval), dtype=float)
        y = np.asarray(advance(y, t, t + interval), dtype=float)
        t += interval
        d = norm(y - x)
        if not np.isfinite(d) or d == 0.0:
            raise ValueError(f"the trajectories became {'identical' if d == 0.0 else 'non-finite'} "
                             f"after {k + 1} intervals; change separation (now {separation:g})")
        if k >= align:
            total += math.log(d / separation)
            running[k - align] = total / ((k - align + 1) * interval)
        y = x + (y - x) * (separation / d)
    return LyapunovEstimate(float(running[-1]), running, interval)


#: How :func:`rotor_lyapunov` follows the separation: ``"compiled"`` advances tangent vectors with the
#: run in the compiled loop (:func:`rotorlab.newmark_fast.lyapunov_growth`); ``"reference"`` is the
#: readable estimator, :func:`largest_lyapunov` over one :func:`rotorlab.simulate` call per revolution.
#: The two agree within the estimate's uncertainty (``tests/test_chaos.py`` compares them).
ESTIMATORS = ("compiled", "reference")


def rotor_lyapunov(rotor, speed: float = None, H: float = 0.0, revolutions: int = 200, discard: int = 200,
                   steps_per_rev: int = None, separation: float = 1e-9, initial_state=None,
                   align: int = 20, direction=None, estimator: str = "compiled", **simulate_kw):
    """Largest Lyapunov exponent of the rotor's response, per second (two-trajectory method).

    The state is ``(q, v / speed)``, so that both halves are lengths; the cage angle
    is a forcing phase, shared by both trajectories. Renormalisation is once per
    revolution; each revolution's run starts at its own ``t = 0``, which keeps the
    unbalance phase.

    Parameters
    ----------
    rotor : Rotor or OperatingPoint
        The rotor (with ``speed``, ``H``, ``steps_per_rev`` and ``simulate_kw``), or a
        whole :class:`rotorlab.OperatingPoint`, whose every setting the runs keep (then
        give none of those).
    speed, H, steps_per_rev
        As :func:`rotorlab.simulate`.
    revolutions : int
        Revolutions averaged.
    discard : int
        Revolutions run first as transient.
    separation : float
        Separation of the reference estimator's two trajectories, m (default 1 nm).
    align : int
        Revolutions with renormalisation before averaging (``align`` of :func:`largest_lyapunov`).
    initial_state : State, optional
        Start (default static equilibrium).
    direction : array_like, optional
        Initial separation of ``(q, v / speed)``, shape ``(2 n_dof,)``; default all ones. A
        2-D array ``(k, 2 n_dof)`` gives ``k`` estimates that share one reference trajectory.
    estimator : {"compiled", "reference"}
        ``"compiled"`` (default, fast Newmark solver) advances tangent vectors with the run itself
        in the compiled loop (:func:`rotorlab.newmark_fast.lyapunov_growth`): the linearised step,
        the limit of an infinitesimal ``separation``, which it does not use. ``"reference"`` is the
        readable estimator: :func:`largest_lyapunov` with one :func:`rotorlab.simulate` call per
        revolution for each trajectory. They agree within the estimate's uncertainty (closely
        where the motion is locked, where the two trajectories stay together).
    **simulate_kw
        The rest of the operating point, as :func:`rotorlab.simulate` takes it (``solver``,
        ``yaw_rate``, ``maneuver``, ``beta``, ``gamma``, ``maneuver_on_shaft``).

    Returns
    -------
    LyapunovEstimate or list of LyapunovEstimate
        ``exponent`` in 1/s; multiply by ``2 pi / speed`` for the exponent per revolution. A
        list, one per row, when ``direction`` is 2-D.

    Examples
    --------
    >>> import rotorlab as rl
    >>> est = rl.rotor_lyapunov(rl.paper_rotor("table1"), 800.0, revolutions=30, discard=5, align=10)
    >>> bool(est.exponent < 0)                       # a linear damped rotor: every exponent is negative
    True
    """
    point = resolve(rotor, speed, H=H, steps_per_rev=steps_per_rev, **simulate_kw)   # the point, built once
    if not point.maneuver.is_steady:
        raise ValueError("the Lyapunov estimate needs a steady maneuver (point.at(t) freezes a ramp)")
    if estimator not in ESTIMATORS:
        raise ValueError(f"estimator must be one of {ESTIMATORS}, got {estimator!r}")
    rotor, speed = point.rotor, point.speed
    if speed == 0.0:
        raise ValueError("speed must be > 0 rad/s to integrate in time (in (0, 2e4])")
    revolutions = _checks.integer("revolutions", revolutions, minimum=1)
    align = _checks.integer("align", align, minimum=0)
    record = [rotor.dofs.parts[0]]
    n = rotor.n_dof
    E = np.ones((1, 2 * n)) if direction is None else _checks.finite_array("direction", direction)
    single = E.ndim == 1
    E = E[None, :] if single else E
    if E.ndim != 2 or E.shape[1] != 2 * n or not np.all(np.any(E, axis=1)):
        raise ValueError(f"direction must be a non-zero vector of 2 n_dof = {2 * n} entries (or a 2-D array of "
                         f"such rows), got shape {np.shape(direction)}")
    single = single or direction is None
    compiled = estimator == "compiled" and point.solver == "fast"
    eom = rotor.equations_at(point) if compiled else None     # the model contract (rotorlab.model.Model), once
    start = simulate_at(point, revolutions=max(discard, 1), discard=0, initial_state=initial_state,
                        record=record, equations=eom).final_state
    interval = 2 * math.pi / speed
    if compiled:
        nb = len(eom.contacts)
        growth, (q, _) = lyapunov_growth(eom, start.q, start.v, start.cage_angles(nb),
                                         interval / point.steps_per_rev, point.steps_per_rev, E,
                                         align + revolutions, beta=point.beta, gamma=point.gamma)
        rotor.check_displacement(eom, q, "at the end of the Lyapunov run")
        estimates = []
        for g in growth[:, align:]:
            running = np.cumsum(g) / (np.arange(1, g.size + 1) * interval)
            estimates.append(LyapunovEstimate(float(running[-1]), running, interval))
        return estimates[0] if single else estimates

    def run(st, revs):
        return simulate_at(point, revolutions=revs, discard=0, initial_state=st, record=record).final_state

    def pack(st):    # the cage angle rides along as the last entry; the norm ignores it
        return np.concatenate([st.q, st.v / speed, np.atleast_1d(st.cage_angle)])

    z0 = pack(start)
    n_cage = z0.size - 2 * n

    def advance(z, t_start, t_end):
        cage = z[2 * n:] if n_cage > 1 else float(z[2 * n])
        return pack(run(State(z[:n], z[n:2 * n] * speed, cage), 1))

    estimates = [largest_lyapunov(advance, z0, interval, revolutions, separation=separation,
                                  align=align, norm=lambda d: float(np.linalg.norm(d[:2 * n])),
                                  direction=np.concatenate([e, np.zeros(n_cage)])) for e in E]
    return estimates[0] if single else estimates
