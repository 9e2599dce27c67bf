"""Motion classification from strobe (Poincare) samples of any sampled flow.

:func:`classify_motion` is generic: it takes ``(n, d)`` samples of any sampled flow
and returns a :class:`MotionClass` whose ``kind`` is one of

``"periodic"``
    the samples repeat with a period of ``period`` samples, within a tolerance
    ``rtol * scale`` where ``scale`` is the size of the motion (not the spread of
    the samples, which is zero for period-1 motion). The number of distinct points
    (clusters at the same tolerance) must not grow as the sample grows. A sample
    still settling onto a periodic orbit (the maxima of the recurrence error over
    eight consecutive groups of samples decrease strictly, at least twofold, to
    within ten tolerances) is periodic with ``settling=True``; one whose error is
    still larger is ``"indeterminate"``: lengthen ``discard``.
``"quasi-periodic"``
    no period, and the points behave like an invariant circle: nearest neighbours
    stay nearest neighbours and do not separate (see
    :func:`rotorlab.chaos.neighbour_divergence`).
``"chaotic"``
    nearest neighbours do not stay nearest neighbours (they separate, or the
    projection of a high-dimensional attractor mixes them) *and* the 0-1 test
    agrees (K > 0.5).
``"indeterminate"``
    too few samples, still settling, or the tests disagree: neighbours mix while
    the 0-1 test says regular (a torus of higher dimension, or weak chaos), or a
    long series whose 0-1 test says chaos while the neighbours stay together.

These verdicts read a sample of, typically, 100 points. For the rotor, whose
state has 56 dimensions, a projection can mislead (a 2-torus may look chaotic,
weak chaos quasi-periodic); ``classify_response(..., lyapunov=True)`` settles
non-periodic verdicts with the largest Lyapunov exponent
(:mod:`rotorlab.classify_rotor`).

The 0-1 test alone is not trusted on short series: with 100 samples a smooth
quasi-periodic section can score K near 1. Below ``zero_one_min_samples`` samples
it can only confirm chaos, not overrule a regular neighbour test.

The rotor-level version, with the varying-compliance torus, is
:func:`rotorlab.classify_rotor.classify_response`.

Examples
--------
>>> import numpy as np
>>> k = np.arange(120)
>>> classify_motion(np.c_[np.cos(np.pi * k), 0 * k]).label       # alternates: period 2
'period-2'
>>> classify_motion(np.c_[np.cos(2.4 * k), np.sin(2.4 * k)]).kind
'quasi-periodic'
"""
from __future__ import annotations

import enum
from dataclasses import asdict, dataclass

import numpy as np
from numba import int64, njit
from numba.typed import Dict
from numba.types import UniTuple

from . import _checks
from .chaos import neighbour_divergence, zero_one_test

class Motion(enum.StrEnum):
    """Every kind of motion a verdict can name, defined here only.

    A member is its string (``Motion.CHAOTIC == "chaotic"``, same hash), so verdicts
    read back from a cache as plain strings compare and count with the members.
    ``UNSETTLED`` comes from the rotor-level rule only
    (:func:`rotorlab.classify_rotor.classify_response`): motion locked to its forcing
    (or with a decaying free line) that has not yet reached its steady state.

    Examples
    --------
    >>> Motion.VC_QUASI_PERIODIC == "vc-quasi-periodic", f"{Motion.CHAOTIC}"
    (True, 'chaotic')
    """

    PERIODIC = "periodic"
    QUASI_PERIODIC = "quasi-periodic"
    VC_QUASI_PERIODIC = "vc-quasi-periodic"
    CHAOTIC = "chaotic"
    INDETERMINATE = "indeterminate"
    UNSETTLED = "unsettled"


# The kinds' strings, in the order of :class:`Motion` (documented in the API page by autodata).
KINDS = tuple(kind.value for kind in Motion)

#: Fewest strobe samples a verdict reads. With fewer, :func:`classify_motion` says
#: ``"indeterminate"``, the rotor-level tests (VC torus, free lines) are skipped, and a
#: sweep refuses a ``discard`` that leaves fewer.
MIN_SAMPLES = 16


@dataclass(frozen=True)
class MotionClass:
    """The verdict of :func:`classify_motion` or :func:`rotorlab.classify_rotor.classify_response`, with its evidence.

    Attributes
    ----------
    kind : str
        One of :data:`KINDS` (a :class:`Motion` member given here is stored as its string).
    period : int or None
        Period in samples (revolutions) for periodic motion; branches of a VC torus.
    n_samples : int
    scale, tolerance : float
        Size of the motion used, and the clustering tolerance ``rtol * scale``.
    n_clusters : int
        Distinct points at that tolerance.
    cluster_counts : tuple of int
        Distinct points in the first quarter, first half and all of the sample.
    zero_one : float or None
        K of the 0-1 test (non-periodic samples only).
    divergence, neighbour_rank : float or None
        Nearest-neighbour separation rate per sample and neighbour rank after the
        horizon (non-periodic samples only).
    vc_ratio, phase_residual : float or None
        VC frequency in orders of ``f_r`` and the phase-function residual (rotor only).
    lyapunov : float or None
        Largest Lyapunov exponent per revolution, when computed (rotor only).
    lyapunov_error : float or None
        Its standard error per revolution
        (:meth:`rotorlab.chaos.LyapunovEstimate.uncertainty`; rotor only).
    free_line, free_line_decay : float or None
        Order of the strongest spectral line that is no combination ``m f_r + n f_vc``,
        and its amplitude in the second half of the record over the first (rotor only).
    transient : bool
        The evidence says the response is still changing (a decaying free line, a
        drifting exponent, motion locked to its forcing but not yet periodic or a VC
        torus): a longer run may change the verdict (rotor only).
    extension : int
        Revolutions a sweep ran beyond its ``revolutions`` before this verdict
        (:func:`rotorlab.bifurcation`, ``max_extension``).
    settling : bool
        Periodic, but still converging: the recurrence error decays over the sample.
    alias_period : int or None
        The period ``p`` the generic test found when the rotor-level reading explained
        it as VC aliasing (``p f_vc / f_r`` nearly an integer; rotor only).
    reason : str
        One sentence on why.
    """

    kind: str
    period: int = None
    n_samples: int = 0
    scale: float = 0.0
    tolerance: float = 0.0
    n_clusters: int = 0
    cluster_counts: tuple = ()
    zero_one: float = None
    divergence: float = None
    neighbour_rank: float = None
    vc_ratio: float = None
    phase_residual: float = None
    lyapunov: float = None
    settling: bool = False
    alias_period: int = None
    reason: str = ""
    lyapunov_error: float = None
    free_line: float = None
    free_line_decay: float = None
    transient: bool = False
    extension: int = 0

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {', '.join(KINDS)}, got {self.kind!r}")
        object.__setattr__(self, "kind", str(Motion(self.kind)))

    @property
    def label(self) -> str:
        """Short name: ``"period-2"``, ``"quasi-periodic"``, ``"vc-quasi-periodic"``, ..."""
        if self.kind == Motion.PERIODIC:
            return f"period-{self.period}"
        if self.kind == Motion.VC_QUASI_PERIODIC and self.period and self.period > 1:
            return f"vc-quasi-periodic, period-{self.period}"
        return self.kind

    def to_dict(self) -> dict:
        """Plain-JSON form (for the sweep cache)."""
        d = asdict(self)
        d["cluster_counts"] = list(self.cluster_counts)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "MotionClass":
        d = dict(d)
        d["cluster_counts"] = tuple(d.get("cluster_counts", ()))
        return cls(**d)


def cluster_births_reference(s, tol):
    """Indices of the samples that open a new greedy cluster of radius ``tol``, in order.

    A sample opens a cluster when it is farther than ``tol`` from every earlier
    representative (plain numpy, O(n k) time for k clusters: the reference of
    ``_cluster_births``).
    """
    reps = np.empty_like(s)
    births = []
    for i, point in enumerate(s):
        if not births or np.min(np.sum((reps[:len(births)] - point) ** 2, axis=1)) > tol * tol:
            reps[len(births)] = point
            births.append(i)
    return np.array(births, dtype=np.int64)


_CELL = UniTuple(int64, 2)


@njit(cache=True)
def _births_kernel(s, keys, tol2):
    """Greedy clustering with the representatives filed by grid cell (a linked list per cell)."""
    n, d = s.shape
    head = Dict.empty(key_type=_CELL, value_type=int64)
    nxt = np.full(n, -1, dtype=np.int64)
    births = np.empty(n, dtype=np.int64)
    n_births = 0
    for i in range(n):
        found = False
        for dx in range(-1, 2):
            for dy in range(-1, 2):
                cell = (keys[i, 0] + dx, keys[i, 1] + dy)
                r = head[cell] if cell in head else -1
                while r >= 0 and not found:
                    dist2 = 0.0
                    for c in range(d):
                        dist2 += (s[r, c] - s[i, c]) ** 2
                    found = dist2 <= tol2
                    r = nxt[r]
        if not found:
            key = (keys[i, 0], keys[i, 1])
            nxt[i] = head[key] if key in head else -1
            head[key] = i
            births[n_births] = i
            n_births += 1
    return births[:n_births]


def _cluster_births(s, tol):
    """:func:`cluster_births_reference`, in O(n) memory and near-linear time.

    Representatives are filed in a grid of cells of side ``tol`` on the first (up to
    two) coordinates, so each sample is compared only with those in the 3 x 3 cells
    around it, which hold every representative within ``tol``: the same answer.
    """
    n = s.shape[0]
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    dims = min(s.shape[1], 2)
    cell = tol * (1.0 + 1e-9)
    keys = np.zeros((n, 2), dtype=np.int64)
    span = float(np.max(np.abs(s[:, :dims])))
    if cell > 0 and span / cell < 1e15:
        keys[:, :dims] = np.floor(s[:, :dims] / cell)
    # else: cells too fine for int64, one cell: every sample is compared with every representative
    return _births_kernel(np.ascontiguousarray(s, dtype=float), keys, tol * tol)


def count_clusters(samples, tolerance: float) -> int:
    """Number of distinct points: greedy clusters of radius ``tolerance`` (Euclidean).

    Greedy clustering in sample order, so the count of any first ``k`` samples is the
    number of clusters opened among them.
    """
    return int(_cluster_births(np.asarray(samples, dtype=float), tolerance).size)


def _decays(err):
    """The recurrence error dies out: its maxima over eight (four for short samples)
    consecutive groups decrease strictly, by at least 2x (3x) overall."""
    groups, ratio = (8, 2.0) if err.size >= 32 else (4, 3.0)
    if err.size < 2 * groups:
        return False
    # the maxima of np.array_split(err, groups): the first n % groups groups are one longer
    size, longer = divmod(err.size, groups)
    starts = np.arange(groups) * size + np.minimum(np.arange(groups), longer)
    top = np.maximum.reduceat(err, starts)
    return bool(np.all(top[:-1] > top[1:]) and top[0] > ratio * top[-1])


def _periodicity(s, tol, max_period):
    """``(p, status)`` for the smallest p whose recurrence error ``e_i = |s[i + p] - s[i]|``
    is within ``tol`` with a stable count of distinct points (``"settled"``), or decays
    to within ``10 tol`` (``"settling"``), or decays but is still large (``"unsettled"``);
    ``(None, "")`` if there is no such p."""
    n = s.shape[0]
    for p in range(1, max_period + 1):
        diff = s[p:] - s[:-p]
        err = np.sqrt(np.einsum("ij,ij->i", diff, diff))
        if np.max(err) <= tol and not np.any(_cluster_births(s, tol) >= n // 2):
            return p, "settled"
        if _decays(err):
            return p, "settling" if np.max(err[-max(err.size // 8, 1):]) <= 10.0 * tol else "unsettled"
    return None, ""


def principal_series(s):
    """The scalar series that the 0-1 test of :func:`classify_motion` reads from ``(n, d)`` samples.

    The samples less their mean, projected on the direction along which they spread
    most (their first principal component); a 1-D series is only centred.

    Examples
    --------
    >>> t = np.arange(6.0)
    >>> np.round(np.abs(principal_series(np.c_[t, 2 * t])), 3).tolist()    # along (1, 2)/sqrt(5)
    [5.59, 3.354, 1.118, 1.118, 3.354, 5.59]
    """
    s = np.asarray(s, dtype=float)
    s = s[:, None] if s.ndim == 1 else s
    c = s - np.mean(s, axis=0)
    if s.shape[1] == 1:
        return c[:, 0]
    _, _, vt = np.linalg.svd(c, full_matrices=False)
    return c @ vt[0]


#: Longest period searched by default (and at most ``n // 3``): the search costs O(n) per period.
DEFAULT_MAX_PERIOD = 200
#: The neighbour and 0-1 tests read at most the last this many samples (their cost grows as n^2).
LONG_SERIES_WINDOW = 2000


def _window(s, d):
    """The last samples the quadratic tests read: at most :data:`LONG_SERIES_WINDOW`, and at most
    2^23 / d for the (w, w, d) distance array of the neighbour test (64 MiB)."""
    w = min(LONG_SERIES_WINDOW, max(64, int((2 ** 23 / max(d, 1)) ** 0.5)))
    return s[-w:]


def classify_motion(samples, scale: float = None, rtol: float = 1e-3, max_period: int = None,
                    min_samples: int = MIN_SAMPLES, horizon: int = 4, zero_one_min_samples: int = 500) -> MotionClass:
    """Classify strobe samples as periodic (with period n), quasi-periodic, chaotic or indeterminate.

    Parameters
    ----------
    samples : array_like, shape (n, d) or (n,)
        Consecutive strobe points (e.g. ``resp.poincare("disc1")``), transient removed.
    scale : float, optional
        Size of the motion (e.g. the orbit radius), > 0. Default: inferred from the
        samples as the largest of their norms and their distances from their mean,
        so that a period-1 sample (zero spread) still has a size.
    rtol : float
        Tolerance relative to ``scale`` for "the same point" (default 1e-3), in (0, 1).
    max_period : int, optional
        Longest period searched; default ``min(n // 3, DEFAULT_MAX_PERIOD)`` (a period must
        repeat three times; 200).
    min_samples : int
        Fewer samples give ``"indeterminate"`` (>= horizon + 8; default :data:`MIN_SAMPLES`).
    horizon : int
        Samples over which neighbour pairs are followed (see
        :func:`rotorlab.chaos.neighbour_divergence`).
    zero_one_min_samples : int
        From this many samples on, a 0-1 test saying chaos (K > 0.5) overrules a
        regular neighbour test (the verdict becomes indeterminate).

    Returns
    -------
    MotionClass

    Notes
    -----
    The verdict does not depend on the units: the samples are rescaled by a power of
    two (exactly) before any distance is computed, so samples of size 1e160 or 1e-170
    are read as samples of size 1. Memory is O(n) and time near-linear in ``n``: the
    cluster count uses a grid, the period search stops at ``DEFAULT_MAX_PERIOD``, and
    the neighbour and 0-1 tests read the last :data:`LONG_SERIES_WINDOW` samples (all
    of them below that).

    Examples
    --------
    >>> m = classify_motion(np.tile([[1.0, 0.0], [0.5, 0.2], [0.2, -0.3]], (40, 1)))
    >>> m.kind, m.period, m.n_clusters
    ('periodic', 3, 3)
    """
    s = _checks.finite_array("samples", samples)
    s = s[:, None] if s.ndim == 1 else s
    if s.ndim != 2 or s.shape[1] < 1:
        raise ValueError(f"samples must be an (n, d) array, got shape {s.shape}")
    rtol = _checks.in_range("rtol", rtol, 0.0, 1.0, low_open=True, high_open=True)
    horizon = _checks.integer("horizon", horizon, minimum=2)
    min_samples = _checks.integer("min_samples", min_samples, minimum=horizon + 8)
    n = s.shape[0]
    # exact rescaling by a power of two: no overflow or underflow in the distances below
    exponent = int(np.frexp(np.max(np.abs(s), initial=0.0))[1])
    s = np.ldexp(s, -exponent)
    centred = np.linalg.norm(s - np.mean(s, axis=0), axis=1) if n else np.zeros(0)
    if scale is None:
        scale_s = float(max(np.max(np.linalg.norm(s, axis=1), initial=0.0), np.max(centred, initial=0.0)))
        scale = float(np.ldexp(scale_s, exponent))
    else:
        scale = _checks.positive("scale", scale)
        scale_s = float(np.ldexp(scale, -exponent))
    tol = rtol * scale_s
    base = dict(n_samples=n, scale=scale, tolerance=rtol * scale)
    if n < min_samples:
        return MotionClass(Motion.INDETERMINATE, reason=f"too few samples ({n} < {min_samples})", **base)
    if scale_s == 0.0:
        return MotionClass(Motion.PERIODIC, 1, n_clusters=1, cluster_counts=(1, 1, 1),
                           reason="all samples are zero", **base)
    max_period = min(n // 3, DEFAULT_MAX_PERIOD) if max_period is None else \
        _checks.integer("max_period", max_period, 1, n // 2)

    period, status = _periodicity(s, tol, max_period)
    births = _cluster_births(s, tol)
    counts = tuple(int(np.sum(births < k)) for k in (max(n // 4, 1), max(n // 2, 1), n))
    base.update(n_clusters=counts[-1], cluster_counts=counts)
    if status == "settled":
        return MotionClass(Motion.PERIODIC, period, reason=f"samples repeat every {period} within {rtol:g} "
                           "of the motion's size; the count of distinct points is stable", **base)
    if status == "settling":
        return MotionClass(Motion.PERIODIC, period, settling=True, reason=f"the samples settle onto a period-{period} "
                           "orbit (the recurrence error decays to within 10 tolerances)", **base)
    if status == "unsettled":
        return MotionClass(Motion.INDETERMINATE, reason=f"still settling: the recurrence error at {period} decays "
                           "but is large at the end of the sample; lengthen discard", **base)

    recent = _window(s, s.shape[1])
    K = zero_one_test(principal_series(recent)).K
    try:
        nd = neighbour_divergence(recent, horizon=horizon, floor=1e-9 * scale_s)
    except ValueError:
        return MotionClass(Motion.INDETERMINATE, zero_one=K, reason="too few distinct neighbour pairs", **base)
    base.update(zero_one=K, divergence=nd.rate, neighbour_rank=nd.rank)
    regular = nd.rank <= 2 and abs(nd.rate) < 0.1
    if regular:
        if K > 0.5 and n >= zero_one_min_samples:
            return MotionClass(Motion.INDETERMINATE, reason=f"neighbours stay together but the 0-1 test gives "
                               f"K = {K:.2f} on {n} samples", **base)
        return MotionClass(Motion.QUASI_PERIODIC, reason="no period; neighbours stay together (invariant circle)",
                           **base)
    if K > 0.5:
        return MotionClass(Motion.CHAOTIC, reason=f"neighbours do not stay together (rank {nd.rank:g}, "
                           f"separation rate {nd.rate:.2f} per sample); 0-1 test K = {K:.2f}", **base)
    return MotionClass(Motion.INDETERMINATE, reason=f"neighbours mix (rank {nd.rank:g}, separation rate "
                       f"{nd.rate:.2f} per sample) but the 0-1 test gives K = {K:.2f}: a torus of higher "
                       "dimension, or weak chaos", **base)
