"""Motion classification of a rotor response: the varying-compliance (VC) torus and the Lyapunov rule.

:func:`classify_response` is the rotor-level version of
:func:`rotorlab.classify.classify_motion`. It sets ``scale`` to the orbit's radius and
adds the kinds ``"vc-quasi-periodic"`` and ``"unsettled"``. A ball bearing's stiffness varies at the VC
frequency ``f_vc = N_b f_cage``, which is in general incommensurate with the
rotation ``f_r`` (``f_vc / f_r = N_b R_i / (R_i + R_o)`` = 2.8266 for the paper's
bearing). A response entrained by both forcing phases is a function of those two
phases only, so under once-per-revolution sampling it is a two-frequency torus
whose Poincare points are a smooth function of the VC phase
``2 pi frac(k f_vc / f_r)`` at revolution ``k`` (equivalently, its spectrum holds
only lines ``m f_r + n f_vc``). A self-excited quasi-periodic or chaotic response
is not; :func:`phase_residual` measures the difference. ``period = p > 1`` marks a
torus whose points are functions of the VC phase on each of ``p`` interleaved
branches (a period-p response modulated by the VC).

**Aliasing.** When ``p f_vc / f_r`` is close to an integer, a VC torus nearly
repeats every ``p`` revolutions: 23 x 2.8266 = 65.01 for the paper's bearing, so
its strobe can pass the periodicity test as "period-23". Since the two forcing
frequencies are incommensurate, the rotor has no exactly periodic response of
such a period. :func:`classify_strobe` therefore turns a long period ``p`` that the
aliasing explains into ``"vc-quasi-periodic"`` when the points are a smooth
function of the VC phase, and into ``"indeterminate"`` when they are not (yet):
typically a torus still settling, for which a longer transient is the cure.

**The rule for the rest.** Motion that the samples find neither periodic nor a VC
torus is read with the largest Lyapunov exponent ``lambda`` and its standard error
(``lyapunov=True``; :func:`lyapunov_verdict`), and with the strongest spectral line
that is no combination ``m f_r + n f_vc`` (:func:`free_line`). The rotor is driven by
two clocks, so ``lambda`` clearly below 0 means the motion is locked to them: it is
a forced torus (periodic or VC) or on its way to one, never quasi-periodic; since
the samples did not confirm a torus, it is ``"unsettled"``. A quasi-periodic motion
with a frequency of its own has ``lambda`` = 0 and a steady free line; chaos has
``lambda`` > 0; an exponent that straddles the margin is ``"indeterminate"``. A
decaying free line (a damped free mode) or a drifting exponent marks the verdict
``transient``, and :func:`rotorlab.bifurcation` runs such values longer.

Examples
--------
>>> import numpy as np
>>> k = np.arange(100)
>>> ratio = 2.8266                                   # f_vc / f_r of the paper's bearing
>>> torus = np.c_[1 + 4e-3 * np.cos(2 * np.pi * ratio * k), 4e-3 * np.sin(2 * np.pi * ratio * k)]
>>> from rotorlab.classify import classify_motion
>>> classify_motion(torus, scale=1.0).label          # the strobe nearly repeats every 23 revolutions
'period-23'
>>> classify_strobe(torus, vc_ratio=ratio, scale=1.0).label
'vc-quasi-periodic'
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from . import _checks
from .cache import cached
from .chaos import LyapunovEstimate, combined_exponent, rotor_lyapunov
from .classify import MIN_SAMPLES, Motion, MotionClass, classify_motion
from .spectrum import amplitude_spectrum, combination_orders

#: A period ``p`` counts as explained by aliasing when a VC torus of the samples'
#: spread drifts by less than this many clustering tolerances over ``p`` revolutions.
ALIAS_TOLERANCES = 2.0
#: Spectral lines below this share of the largest line are not candidate free lines (:func:`free_line`).
FREE_LINE_THRESHOLD = 0.01
#: A free line whose amplitude in the second half of the record is below this share of its
#: amplitude in the first half is decaying: a damped free mode, 20 % or more weaker after half
#: the record (a steady line keeps its amplitude; see :func:`free_line`).
FREE_LINE_DECAY = 0.8
#: ``(z, c)`` of :func:`lyapunov_verdict`: a Lyapunov exponent within ``z`` standard errors of 0 is
#: consistent with 0; beyond ``c`` standard errors (the margin) it is clearly signed.
LYAPUNOV_SIGMAS = (2.0, 3.0)
#: Revolutions of renormalisation before the Lyapunov average starts. The separation turns
#: into the least stable direction at the rate of the gap to the next exponent, which is small
#: on the paper's rotor: at 2200 rad/s (clearance 5 um, H = 0) 20, 100 and 200 revolutions of
#: alignment give -0.0092, -0.0068 and -0.0062 per revolution.
LYAPUNOV_ALIGN = 200


def _spread(points) -> float:
    """Largest distance of the rows of ``points`` (shape ``(n, d)``) from their centroid."""
    return float(np.max(np.linalg.norm(points - np.mean(points, axis=0), axis=1)))


def phase_residual(samples, ratio: float, period: int = 1) -> float:
    """How far the samples are from a smooth function of the phase ``frac(ratio * k)``.

    Sample ``k`` of ``period`` interleaved branches is put at phase ``frac(ratio * k)``;
    within each branch the points are sorted by phase and each is predicted by
    linear interpolation between its two neighbours in phase. The result is the
    median prediction error over the largest distance of a sample from the mean:
    ~0 when the samples are a smooth function of the phase (a torus forced at the
    two frequencies), of order 0.3 for a cloud (self-excited or chaotic motion).

    Examples
    --------
    >>> k = np.arange(200)
    >>> torus = np.c_[np.cos(2 * np.pi * 2.8266 * k), 0.3 * np.sin(4 * np.pi * 2.8266 * k)]
    >>> phase_residual(torus, 2.8266) < 0.01, phase_residual(torus, 2.7) > 0.1
    (True, True)
    """
    s = _checks.finite_array("samples", samples)
    s = s[:, None] if s.ndim == 1 else s
    ratio = _checks.finite("ratio", ratio)
    period = _checks.integer("period", period, minimum=1)
    spread = _spread(s)
    if spread == 0.0:
        return 0.0
    errors = []
    for r in range(period):
        k = np.arange(r, s.shape[0], period)
        if k.size < 5:
            raise ValueError(f"samples must hold at least 5 points per branch, got {k.size}")
        phase = np.mod(ratio * k, 1.0)
        order = np.argsort(phase, kind="stable")
        ph, x = phase[order], s[k[order]]
        ph_prev, ph_next = np.roll(ph, 1), np.roll(ph, -1)
        ph_prev[0] -= 1.0
        ph_next[-1] += 1.0
        span = ph_next - ph_prev
        w = np.where(span > 0.0, (ph - ph_prev) / np.where(span > 0.0, span, 1.0), 0.5)
        predicted = np.roll(x, 1, axis=0) * (1.0 - w)[:, None] + np.roll(x, -1, axis=0) * w[:, None]
        errors.append(np.linalg.norm(x - predicted, axis=1))
    return float(np.median(np.concatenate(errors)) / spread)


def vc_ratios(rotor) -> list:
    """Distinct VC frequencies of the rotor's ball bearings, in orders of ``f_r``."""
    ratios = sorted({round(float(b.vc_ratio()), 12) for b in getattr(rotor, "ball_bearings", ())})
    return ratios


def orbit_radius(resp, part: str, directions=("x", "y")) -> float:
    """Largest distance of the continuous record of ``part`` from its mean, m."""
    r = np.stack([np.asarray(resp.displacement(part, d)) for d in directions], axis=1)
    return _spread(r)


def response_samples(resp, part: str, directions=("x", "y"), velocities: bool = True) -> np.ndarray:
    """Once-per-revolution samples of ``part``: displacements, then velocities / speed (m).

    With velocities the section is a state-space section of the part (4-D for
    ``x, y``), so that nearest neighbours are true neighbours more often than in
    the 2-D displacement projection.
    """
    q = resp.poincare(part, directions=tuple(directions))
    if not velocities:
        return q
    v = resp.poincare(part, directions=tuple(directions), quantity="velocity") / resp.speed
    return np.hstack([q, v])


def classify_strobe(samples, vc_ratio: float = None, scale: float = None, rtol: float = 1e-3, vc: bool = True,
                    max_vc_period: int = 2, vc_tolerance: float = 0.05, **kw) -> MotionClass:
    """Classify once-per-revolution samples of a rotor whose bearings vary their compliance at ``vc_ratio f_r``.

    :func:`rotorlab.classify.classify_motion`, then two rotor-specific readings:
    a non-periodic sample that is a smooth function of the VC phase (on at most
    ``max_vc_period`` branches) is ``"vc-quasi-periodic"``; a period longer than
    ``max_vc_period`` that the VC aliasing explains (``p vc_ratio`` within
    ``ALIAS_TOLERANCES`` tolerances of an integer, for a torus of the samples'
    spread) is ``"vc-quasi-periodic"`` if the points are such a smooth function, and
    ``"indeterminate"`` if not (module docstring).

    Parameters
    ----------
    samples : array_like, shape (n, d)
        Poincare points (see :func:`response_samples`).
    vc_ratio : float, optional
        ``f_vc / f_r``; None (no ball bearing, or bearings with different VC
        frequencies) skips the VC readings.
    scale, rtol, **kw
        As :func:`rotorlab.classify.classify_motion`.
    vc, max_vc_period, vc_tolerance
        As :func:`classify_response`.

    Returns
    -------
    MotionClass

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(1)
    >>> cycle = 1 + 3e-3 * rng.standard_normal((23, 2))     # repeats every 23 samples, no smooth VC phase
    >>> m = classify_strobe(np.tile(cycle, (5, 1)), vc_ratio=2.8266, scale=1.0)
    >>> m.kind, "every 23 revolutions" in m.reason
    ('indeterminate', True)
    """
    vc = _checks.flag("vc", vc)
    max_vc_period = _checks.integer("max_vc_period", max_vc_period, minimum=1)
    vc_tolerance = _checks.in_range("vc_tolerance", vc_tolerance, 0.0, 1.0, low_open=True)
    if vc_ratio is not None:
        vc_ratio = _checks.positive("vc_ratio", vc_ratio)
    motion = classify_motion(samples, scale=scale, rtol=rtol, **kw)
    if not vc or vc_ratio is None:
        return motion
    s = np.asarray(samples, dtype=float)
    s = s[:, None] if s.ndim == 1 else s
    if motion.kind == Motion.PERIODIC and motion.period > max_vc_period:
        p = motion.period
        drift = abs(p * vc_ratio - round(p * vc_ratio))           # VC phase drift over p revolutions, cycles
        spread = _spread(s)
        if 2.0 * np.pi * drift * spread > ALIAS_TOLERANCES * motion.tolerance:
            return motion                                          # not explained by the aliasing
        alias = (f"it nearly repeats every {p} revolutions only because {p} f_vc / f_r = "
                 f"{p * vc_ratio:.3f} is close to an integer")
        torus = _vc_torus(motion, s, vc_ratio, max_vc_period, vc_tolerance)
        if torus.kind == Motion.VC_QUASI_PERIODIC:
            return replace(torus, alias_period=p, reason=torus.reason + "; " + alias)
        return replace(torus, kind=Motion.INDETERMINATE, period=None, alias_period=p,
                       reason=f"{alias}, but the points are not (yet) a smooth function of the VC phase "
                              f"(residual {torus.phase_residual:.3f}): a VC torus still settling, or a more "
                              "complex torus; the rotor has no exactly periodic response of this period, "
                              "as its two forcing frequencies are incommensurate (lengthen the transient)")
    if motion.kind == Motion.PERIODIC or motion.n_samples < MIN_SAMPLES:
        return motion
    return _vc_torus(motion, s, vc_ratio, max_vc_period, vc_tolerance)


def free_line(resp, part: str, directions=("x", "y"), ratios=(), max_combination: int = 2,
              max_order: float = 5.0, threshold: float = FREE_LINE_THRESHOLD) -> tuple:
    """The strongest spectral line of ``part`` that is no combination ``m f_r + n f_vc``, and its decay.

    The continuous record (its last whole revolutions, one per Poincare point) is
    analysed with a Hann window. Lines (:meth:`rotorlab.Spectrum.peaks`, at least
    ``threshold`` of the largest, up to ``max_order``) farther than 1.5 bins from every
    order ``|m + n_1 r_1 + ...|`` with ``|n_k| <= max_combination``
    (:func:`rotorlab.spectrum.combination_orders`) are free: a frequency of the
    rotor's own. For the strongest, over ``directions``, the record is cut in two
    halves, and the decay is its amplitude in the second half over the first (the
    two halves share their bin grid, so a steady line gives 1 whatever its
    frequency; a damped free mode gives ``exp(lambda n / 2)`` over ``n`` revolutions).

    Parameters
    ----------
    resp : TimeResponse
    part : str
    directions : sequence of str
    ratios : sequence of float
        Frequencies of the other forcing clocks in orders of ``f_r`` (the VC ratios,
        :func:`vc_ratios`); empty: only the harmonics of ``f_r`` are forced.
    max_combination : int
        Largest ``|n_k|``.
    max_order, threshold : float
        Lines considered.

    Returns
    -------
    (float or None, float or None)
        ``(order, decay)`` of the strongest free line, or ``(None, None)`` if there is none
        (or the record holds fewer than 8 samples per revolution or 8 revolutions).

    Examples
    --------
    >>> class Record:                 # f_r = 1 Hz, a steady line at 0.3 f_r and a decaying one at 0.61 f_r
    ...     speed = 2 * np.pi
    ...     t = np.arange(64 * 32) / 32.0
    ...     def displacement(self, part, direction="x"):
    ...         return np.cos(2 * np.pi * self.t) + (0.2 * np.cos(0.6 * np.pi * self.t) if direction == "x"
    ...                                               else 0.5 * np.exp(-0.03 * self.t) * np.cos(1.22 * np.pi * self.t))
    ...     def poincare(self, part, directions=("x", "y")):
    ...         return np.zeros((64, len(directions)))
    >>> order, decay = free_line(Record(), "disc1")
    >>> round(order, 2), round(decay, 2), round(float(np.exp(-0.03 * 32)), 2)
    (0.61, 0.38, 0.38)
    """
    threshold = _checks.in_range("threshold", threshold, 0.0, 1.0, low_open=True)
    max_order = _checks.positive("max_order", max_order)
    combos = combination_orders(list(ratios), max_combination, max_order + 1.0)
    best = (None, None, 0.0)
    for d in directions:
        x = np.asarray(resp.displacement(part, d), dtype=float)
        n_rev = resp.poincare(part, (d,)).shape[0]
        per_rev = x.size // n_rev if n_rev else 0
        if per_rev < 8 or n_rev < 8:
            continue
        x = x[x.size - n_rev * per_rev:]
        dt, f_r = 2.0 * np.pi / resp.speed / per_rev, resp.speed / (2.0 * np.pi)
        lines = [pk for pk in amplitude_spectrum(x, dt, f_r).peaks(threshold, max_order=max_order)
                 if np.min(np.abs(combos - pk.order)) > 1.5 / n_rev]
        if not lines:
            continue
        line = max(lines, key=lambda pk: pk.amplitude)
        if line.amplitude <= best[2]:
            continue
        half = n_rev // 2 * per_rev
        amps = []
        for seg in (x[:half], x[-half:]):
            sp = amplitude_spectrum(seg, dt, f_r)
            near = np.abs(sp.order - line.order) <= 1.5 * 2.0 / n_rev
            amps.append(float(np.max(sp.amplitude[near])))
        best = (line.order, amps[1] / amps[0] if amps[0] > 0.0 else 1.0, line.amplitude)
    return best[0], best[1]


def lyapunov_verdict(exponent: float, error: float, sigmas=LYAPUNOV_SIGMAS) -> str:
    """Sign of a Lyapunov exponent known to a standard error: ``"negative"``, ``"zero"``, ``"positive"`` or ``"straddles"``.

    With ``(z, c) = sigmas``: within ``z`` standard errors of 0 the exponent is
    consistent with zero; beyond the margin ``c`` standard errors it is clearly
    signed; in between, its ``z``-sigma interval excludes 0 but its ``c``-sigma
    interval does not: it straddles the margin.

    Examples
    --------
    >>> [lyapunov_verdict(lam, 0.001) for lam in (-0.009, -0.0025, 0.0015, 0.004)]
    ['negative', 'straddles', 'zero', 'positive']
    """
    exponent = _checks.finite("exponent", exponent)
    error = _checks.non_negative("error", error)
    z, c = (_checks.positive("sigmas", v) for v in sigmas)
    if not z < c:
        raise ValueError(f"sigmas must be (zero, clear) standard errors with zero < clear, got {tuple(sigmas)}")
    if abs(exponent) <= z * error:
        return "zero"
    if abs(exponent) > c * error:
        return "negative" if exponent < 0.0 else "positive"
    return "straddles"


def classify_response(resp, part: str, directions=("x", "y"), scale: float = None, rtol: float = 1e-3,
                      velocities: bool = True, vc: bool = True, max_vc_period: int = 2,
                      vc_tolerance: float = 0.05, lyapunov: bool = False, lyapunov_revolutions: int = 100,
                      lyapunov_align: int = LYAPUNOV_ALIGN, lyapunov_sigmas=LYAPUNOV_SIGMAS, *,
                      settling_only: bool = False, cache: bool = False, **kw) -> MotionClass:
    """Classify the motion of one part of a rotor response, VC quasi-periodicity included.

    The samples decide first (:func:`classify_strobe`): periodic motion and a VC torus
    are locked to the forcing, and their verdict stands. Other motion is read with
    the strongest free line of the spectrum (:func:`free_line`; the subharmonics
    ``m f_r / p + n f_vc`` of a period-``p`` response, ``p <= max_vc_period``, count as
    locked lines, not free ones) and, with
    ``lyapunov=True``, the largest Lyapunov exponent ``lambda`` with its standard
    error ``sigma`` (:func:`lyapunov_verdict`):

    ========================  ===================================================
    ``lambda``                verdict
    ========================  ===================================================
    clearly < 0               locked to the forcing, yet neither periodic nor a VC
                              torus: ``"unsettled"`` (a transient still dying out);
                              ``"indeterminate"`` if a free line keeps an amplitude
                              that a locked motion would have lost (its free modes
                              decay at least as fast as ``exp(lambda t)``)
    consistent with 0         ``"quasi-periodic"`` if a free line is present and
                              steady (``"indeterminate"`` if the samples say
                              chaotic); ``"unsettled"`` if it decays;
                              ``"indeterminate"`` if there is none
    clearly > 0               ``"chaotic"``
    straddles the margin      ``"indeterminate"``
    ========================  ===================================================

    Without the exponent, a decaying free line makes the verdict ``"unsettled"``
    unless the samples say chaotic; otherwise the sample-based verdict stands. ``transient`` is set when a longer
    run may change the verdict: ``"unsettled"``, a drifting exponent
    (:meth:`rotorlab.chaos.LyapunovEstimate.drift` beyond ``c`` standard errors), or
    an aliased period that is not (yet) a VC torus. :func:`rotorlab.bifurcation`
    runs such values longer (``max_extension``).

    Parameters
    ----------
    resp : TimeResponse
        From :func:`rotorlab.simulate` (transient already discarded).
    part : str
        A recorded part.
    directions : sequence of str
        Coordinates of the Poincare points.
    velocities : bool
        Add the velocities (divided by the speed) to the samples (:func:`response_samples`).
    scale : float, optional
        Size of the motion; default the orbit radius of the continuous record
        (:func:`orbit_radius`).
    rtol : float
        As :func:`rotorlab.classify.classify_motion`.
    vc : bool
        Test non-periodic motion for a torus forced by the rotation and the VC.
    max_vc_period : int
        Largest number of interleaved branches of such a torus (>= 1).
    vc_tolerance : float
        Largest :func:`phase_residual` of a VC torus.
    lyapunov : bool or callable
        For motion that is neither periodic nor a VC torus, also compute the largest
        Lyapunov exponent from ``resp.final_state`` (:func:`rotorlab.rotor_lyapunov`,
        ``lyapunov_revolutions`` revolutions, >= 10; about as costly as the response
        itself, twice: the separation starts along ``(1, 1, ...)`` and along
        ``(1, -1, 1, ...)``), and its standard error from the two
        (:func:`rotorlab.chaos.combined_exponent`). A callable
        ``lyapunov(resp) -> LyapunovEstimate`` (or a list of them; time in seconds, or in
        the units of ``2 pi / resp.speed``) replaces :func:`rotorlab.rotor_lyapunov`: the
        same rule for any model and integrator (see :func:`rotorlab.largest_lyapunov`).
    lyapunov_align : int
        Revolutions with renormalisation before the averaging starts (``align`` of
        :func:`rotorlab.rotor_lyapunov`; default :data:`LYAPUNOV_ALIGN`).
    lyapunov_sigmas : (float, float)
        ``(z, c)`` of :func:`lyapunov_verdict`: the band of zero and the margin, in
        standard errors (default :data:`LYAPUNOV_SIGMAS`).
    settling_only : bool
        Only the question "is it still settling?" is asked (a sweep that will run a transient
        value on): when the samples and the spectrum already mark the motion ``transient``,
        return that verdict without the Lyapunov exponent, which cannot clear the mark (every
        reading below keeps it). Default False: the full verdict.
    cache : bool
        Keep the Lyapunov estimates of ``lyapunov=True`` (the costly part: two runs as long as
        ``lyapunov_revolutions``) in rotorlab's on-disk cache (:mod:`rotorlab.cache`, namespace
        ``"lyapunov"``), keyed by the run's operating point, its final state and the settings
        of the estimate; a second call returns the same verdict without running them. Default off.
    **kw
        Passed to :func:`rotorlab.classify.classify_motion`.

    Returns
    -------
    MotionClass

    Examples
    --------
    >>> import rotorlab as rl
    >>> resp = rl.simulate(rl.paper_rotor("table1", eccentricity=2e-5), 800.0, revolutions=80,
    ...                    discard=40, record=["disc1"])
    >>> rl.classify_response(resp, "disc1").label
    'period-1'
    """
    samples = response_samples(resp, part, directions, velocities)
    if scale is None:
        scale = orbit_radius(resp, part, directions) or None
    ratios = vc_ratios(resp.rotor)
    motion = classify_strobe(samples, ratios[0] if len(ratios) == 1 else None, scale=scale, rtol=rtol, vc=vc,
                             max_vc_period=max_vc_period, vc_tolerance=vc_tolerance, **kw)
    if motion.kind in (Motion.PERIODIC, Motion.VC_QUASI_PERIODIC) or motion.n_samples < MIN_SAMPLES:
        return motion
    # subharmonics m f_r / p of a period-p response (p <= max_vc_period) are locked to the forcing too
    locked = list(ratios) + [1.0 / p for p in range(2, _checks.integer("max_vc_period", max_vc_period, minimum=1) + 1)]
    order, decay = free_line(resp, part, directions, locked)
    decaying = decay is not None and decay < FREE_LINE_DECAY
    line = "no free line" if order is None else \
        f"a free line at {order:.3f} f_r ({'decaying' if decaying else 'steady'}: x{decay:.2f} from the first " \
        "half of the record to the second)"
    motion = replace(motion, free_line=order, free_line_decay=decay,
                     transient=motion.kind == Motion.INDETERMINATE and motion.alias_period is not None)
    if not lyapunov:
        if decaying and motion.kind != Motion.CHAOTIC:   # a broadband spectrum's lines come and go
            return replace(motion, kind=Motion.UNSETTLED, period=None, transient=True,
                           reason=f"{line}: a damped free mode, still dying out ({motion.kind} by the samples)")
        return motion
    n_rev = _checks.integer("lyapunov_revolutions", lyapunov_revolutions, minimum=10)
    if _checks.flag("settling_only", settling_only) and motion.transient:
        return replace(motion, reason=f"{motion.reason}; {line}; still settling (exponent not computed)")
    if callable(lyapunov):
        estimates = lyapunov(resp)
    else:
        align = _checks.integer("lyapunov_align", lyapunov_align, minimum=0)
        n2 = 2 * resp.rotor.n_dof
        # two starting directions, advanced with one shared reference trajectory
        directions_ = np.stack([np.ones(n2), np.where(np.arange(n2) % 2 == 0, 1.0, -1.0)])
        point = getattr(resp, "operating_point", None)     # the run's every setting, nothing dropped
        if point is not None:
            point = point.at(float("inf"))                  # a ramp's final, steady maneuver
            estimates = _rotor_estimates(point, n_rev, resp.final_state, align, directions_, cache)
        else:                                               # a response-like object without a point
            estimates = rotor_lyapunov(resp.rotor, resp.speed, H=resp.H, yaw_rate=resp.yaw_rate,
                                       revolutions=n_rev, discard=1, steps_per_rev=resp.steps_per_rev,
                                       initial_state=resp.final_state, solver=resp.solver, align=align,
                                       direction=directions_)
    estimates = [estimates] if isinstance(estimates, LyapunovEstimate) else list(estimates)
    per_rev = 2.0 * np.pi / resp.speed
    lam, err = (v * per_rev for v in combined_exponent(estimates))
    drifts = [e.drift() for e in estimates]
    change, change_err = (per_rev * float(np.mean([d[i] for d in drifts])) for i in (0, 1))
    sign = lyapunov_verdict(lam, err, lyapunov_sigmas)
    drifting = abs(change) > lyapunov_sigmas[1] * change_err
    text = (f"largest Lyapunov exponent {lam:.4f} +- {err:.4f} per revolution"
            + (f", drifting by {change:+.4f} over the record" if drifting else ""))
    motion = replace(motion, lyapunov=lam, lyapunov_error=err, transient=motion.transient or drifting)
    if sign == "positive":
        return replace(motion, kind=Motion.CHAOTIC, period=None, reason=f"{text}: clearly positive")
    if sign == "negative" and decay is not None and not decaying and \
            np.exp(lam * motion.n_samples / 2.0) < FREE_LINE_DECAY:
        # a locked motion's free modes decay at least at the exponent's rate: this line does not
        return replace(motion, kind=Motion.INDETERMINATE, period=None, transient=True,
                       reason=f"{text}, which says locked, but {line}, where a locked motion would keep "
                              f"x{np.exp(lam * motion.n_samples / 2.0):.2f} of it: the readings disagree")
    if sign == "negative":
        return replace(motion, kind=Motion.UNSETTLED, period=None, transient=True,
                       reason=f"{text}: locked to its forcing, but not yet periodic or a VC torus; {line}")
    if sign == "straddles":     # leaning locked: a longer run may settle it
        return replace(motion, kind=Motion.INDETERMINATE, period=None, transient=motion.transient or lam < 0.0,
                       reason=f"{text}: neither consistent with 0 nor beyond the margin; {line}")
    if order is None:
        return replace(motion, kind=Motion.INDETERMINATE, period=None,
                       reason=f"{text}: consistent with 0, but {line}, and the points are no VC torus")
    if decaying:
        return replace(motion, kind=Motion.UNSETTLED, period=None, transient=True,
                       reason=f"{text}: consistent with 0; {line}: a free mode still dying out")
    if motion.kind == Motion.CHAOTIC:    # an exponent that cannot tell 0 from chaos does not overrule the samples
        return replace(motion, kind=Motion.INDETERMINATE, period=None,
                       reason=f"{text}: consistent with 0, but the samples say chaotic ({motion.reason})")
    return replace(motion, kind=Motion.QUASI_PERIODIC, period=None,
                   reason=f"{text}: consistent with 0; {line}: a frequency of the rotor's own")


def _rotor_estimates(point, revolutions, initial_state, align, direction, cache):
    """The :func:`rotorlab.rotor_lyapunov` estimates of :func:`classify_response`, through the cache if ``cache``."""
    def run():
        est = rotor_lyapunov(point, revolutions=revolutions, discard=1, initial_state=initial_state, align=align,
                             direction=direction)
        return [est] if isinstance(est, LyapunovEstimate) else list(est)

    if not cache:
        return run()

    def compute():
        est = run()
        return {"exponent": np.array([e.exponent for e in est], dtype=float),
                "running": np.array([np.asarray(e.running, dtype=float) for e in est]),
                "interval": np.array([e.interval for e in est], dtype=float)}

    inputs = {"function": rotor_lyapunov, "point": point, "revolutions": revolutions, "discard": 1,
              "initial_state": initial_state, "align": align, "direction": direction}
    k = len(direction)
    a = cached("lyapunov", inputs, compute, expect={"exponent": (k,), "running": (k, None), "interval": (k,)})
    return [LyapunovEstimate(float(x), r, float(i)) for x, r, i in zip(a["exponent"], a["running"], a["interval"])]


def _vc_torus(motion, samples, ratio, max_vc_period, vc_tolerance):
    """``motion`` turned VC quasi-periodic if the samples are a smooth function of the VC phase."""
    max_vc_period = _checks.integer("max_vc_period", max_vc_period, minimum=1)
    best = None
    for p in range(1, max_vc_period + 1):
        if samples.shape[0] < 5 * p:
            break
        res = phase_residual(samples, ratio, p)
        best = res if best is None else min(best, res)
        if res <= vc_tolerance:
            return replace(motion, kind=Motion.VC_QUASI_PERIODIC, period=p, vc_ratio=ratio, phase_residual=res,
                           reason=f"a smooth function of the VC phase (residual {res:.3f}) on {p} "
                                  f"branch{'es' if p > 1 else ''}: a torus forced at f_r and "
                                  f"f_vc = {ratio:.4f} f_r")
    return replace(motion, vc_ratio=ratio, phase_residual=best)
