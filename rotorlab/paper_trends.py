"""The paper's trend claims, each checked across several sweeps by the quantity its sentence names.

Trend claims (``how="trend"``: "the amplitude becomes smaller as H grows") compare several
sweeps, and :func:`rotorlab.paper_rule.compare` refuses them. :func:`check_trend` decides those
of :data:`TREND_CHECKS`, each by the quantity the paper's sentence names (the x displacement for
Fig. 13, the y displacement for Fig. 19, sub-harmonic lines only for Figs. 12, 15 and 18, the
first band as Fig. 9's quasi-periodic onset, the resonance at all four loads within a grid step,
an orbit's axis ratio for Fig. 19's "approximately circular", ...); the others keep the checks of
:mod:`rotorlab.figures.booktables`. A check that judges value by value grades its share like a
region claim's core (:data:`rotorlab.paper_rule.AGREE_SHARE`, :data:`rotorlab.paper_rule.PARTLY_SHARE`).

Examples
--------
>>> from rotorlab.paper_trends import axis_ratio
>>> t = np.linspace(0.0, 2 * np.pi, 400, endpoint=False)
>>> round(axis_ratio(2e-6 * np.cos(t), 1e-6 * np.sin(t)), 3)
0.5
"""
from __future__ import annotations

import numpy as np

from .paper_claims import (ELLIPSE_POWER, FIRST_CRITICAL, LOW_POWER, MATCHES, ROUND_RATIO, Claim, change_class,
                           claim, paper_word)
from .paper_rule import AGREE_SHARE, CREDIT, Verdict, _grade, _step, line_tolerance, sub_lines

def _trend_verdict(claim, verdict, reason, n_values, share=None):
    return Verdict(claim, verdict, reason, {"share": CREDIT[verdict] if share is None else share,
                                            "n_values": int(n_values)})


def _share_verdict(claim, hits, reason):
    """A trend judged value by value: the share of ``hits`` graded like a region claim's core."""
    hits = np.asarray(hits, bool)
    if hits.size == 0:
        return Verdict(claim, "under-resolved", reason + "; no value to judge", {"share": None, "n_values": 0})
    s = float(hits.mean())
    return _trend_verdict(claim, _grade(s, hits.size), f"{reason}: {int(hits.sum())} of {hits.size} "
                          f"({100 * s:.0f} %)", hits.size, s)


def _rises(xs, tol):
    """``"agrees"`` when ``xs`` rises by more than ``tol`` from first to last and never falls by more than
    ``tol``; ``"partly"`` when it rises by more than ``tol`` from first to last only; else ``"disagrees"``
    (a rise within the tolerance is no rise)."""
    xs = np.asarray(xs, float)
    if xs[-1] <= xs[0] + tol:
        return "disagrees"
    return "agrees" if np.all(np.diff(xs) >= -tol) else "partly"


def _words(bif):
    return [paper_word(m) for m in bif.motion]


def _part0(bif):
    """The sweep's first part (the one its ``motion`` and ``radius`` describe first)."""
    return bif.parts[0] if hasattr(bif, "parts") else next(iter(bif.radius))


def _power(bif, direction="x", part=None):
    """Power per order of each value (the mean, orders up to 0.05, left out): ``(orders, power)``."""
    p = part or _part0(bif)
    keep = bif.orders > 0.05
    return bif.orders[keep], np.asarray(bif.spectra[p][direction])[:, keep] ** 2


def rms(bif, direction: str = "x") -> np.ndarray:
    """RMS (m) of the first part's motion in ``direction`` about its mean, per value, from the sweep's spectra.

    An amplitude spectrum of lines ``A_k`` gives ``sqrt(sum A_k**2 / 2)``; the mean (orders up to
    0.05) is left out.
    """
    return np.sqrt(_power(bif, direction)[1].sum(axis=1) / 2)


def _step_at(values):
    v = np.sort(np.asarray(values, float))
    return float(np.min(np.diff(v))) if v.size > 1 else 0.0


def _onset_band(bif):
    w = _words(bif)
    for v, x in zip(bif.values, w):
        if MATCHES["quasi-periodic"](x):
            return float(v)
    return None


def _check_qp_onset(claim, sweeps):
    loads = sorted(sweeps)
    step = _step_at(sweeps[loads[0]].values)
    top = float(np.max(sweeps[loads[0]].values)) + step
    found = [_onset_band(sweeps[H]) for H in loads]
    xs = [top if f is None else f for f in found]
    text = " → ".join("none" if f is None else f"{f:.0f}" for f in found)
    return _trend_verdict(claim, _rises(xs, step), f"first speed with a band (quasi-periodic or chaotic) at H = "
                          + ", ".join(f"{H:g}" for H in loads) + f": {text} rad/s (grid step {step:g}; a 1/3 line "
                          "is no onset)", sum(len(b.values) for b in sweeps.values()))


def _check_resonance(claim, sweeps):
    loads = sorted(sweeps)
    peaks, steps = [], []
    for H in loads:
        b = sweeps[H]
        low = np.asarray(b.values) < 1000.0
        peaks.append(float(np.asarray(b.values)[low][np.argmax(np.asarray(b.radius[_part0(b)])[low])]))
        steps.append(_step_at(b.values))
    tol = max(steps)
    return _trend_verdict(claim, _rises(peaks, tol), "largest orbit below 1000 rad/s at H = "
                          + ", ".join(f"{H:g}" for H in loads) + ": " + " → ".join(f"{p:.0f}" for p in peaks)
                          + f" rad/s (tolerance one grid step, {tol:g} rad/s)", len(loads))


def _check_half(claim, sweeps):
    b = sweeps[0.0]
    values = np.asarray(b.values, float)
    x = 2 * FIRST_CRITICAL
    tol = line_tolerance(b)
    has = np.array([any(abs(o - 0.5) <= tol for o in sub_lines(b, i)) for i in range(values.size)])
    step = _step(np.sort(values), x)
    near = int(np.argmin(np.abs(values - x)))
    if abs(values[near] - x) > step / 2 + 1e-9:
        return Verdict(claim, "under-resolved", f"no speed within half a grid step of {x:g} rad/s",
                       {"share": None, "n_values": 0})
    around = np.flatnonzero(np.abs(values - x) <= step + 1e-9)
    verdict = "agrees" if has[near] else "partly" if has[around].any() else "disagrees"
    above = values >= x
    return _trend_verdict(claim, verdict, f"a 1/2 line at {values[near]:g} rad/s: {'yes' if has[near] else 'no'}; "
                          "within one step: " + ", ".join(f"{values[i]:g} {'yes' if has[i] else 'no'}" for i in around
                                                          if i != near)
                          + f" (at H = 0 a 1/2 line at {int(has[above].sum())} of {int(above.sum())} speeds from "
                          f"{x:g} rad/s)", around.size)


def _n_sub(bif):
    return np.array([len(sub_lines(bif, i)) for i in range(len(bif.values))])


def _check_fewer_lines(claim, sweeps):
    H0, H1 = sorted(sweeps)
    n0, n1 = _n_sub(sweeps[H0]).mean(), _n_sub(sweeps[H1]).mean()
    return _trend_verdict(claim, "agrees" if n1 < n0 else "disagrees",
                          f"sub-harmonic lines per value (f_r, harmonics and VC lines left out): {n0:.2f} at H = "
                          f"{H0:g}, {n1:.2f} at H = {H1:g}", len(sweeps[H0].values) + len(sweeps[H1].values))


def _check_few_balls(claim, sweeps):
    ok, parts = [], []
    for H in sorted(sweeps):
        n = _n_sub(sweeps[H])
        half = n.size // 2
        low, high = n[:half].mean(), n[-half:].mean()
        ok.append(low > high)
        parts.append(f"H = {H:g}: {low:.2f} (fewest balls) against {high:.2f} (most)")
    verdict = "agrees" if all(ok) else "partly" if any(ok) else "disagrees"
    return _trend_verdict(claim, verdict, "sub-harmonic lines per value, lower against upper half of the ball "
                          "numbers: " + "; ".join(parts), sum(len(b.values) for b in sweeps.values()))


def _displacement_check(direction):
    def check(claim, sweeps):
        H0, H1 = sorted(sweeps)
        r0, r1 = rms(sweeps[H0], direction), rms(sweeps[H1], direction)
        return _share_verdict(claim, r1 < r0, f"{direction} RMS smaller at H = {H1:g} than at H = {H0:g} (median "
                              f"{1e6 * np.median(r0):.1f} → {1e6 * np.median(r1):.1f} µm)")
    return check


def _periodic(word):
    return word.startswith("period-")


def _check_stable_high(claim, sweeps):
    H0, H1 = sorted(sweeps)
    b0, b1 = sweeps[H0], sweeps[H1]
    high = np.asarray(b0.values) > 3 * FIRST_CRITICAL
    r0, r1 = np.asarray(b0.radius[_part0(b0)])[high], np.asarray(b1.radius[_part0(b1)])[high]
    small = float(np.mean(r1 < r0))
    p0 = sum(_periodic(w) for w, h in zip(_words(b0), high) if h)
    p1 = sum(_periodic(w) for w, h in zip(_words(b1), high) if h)
    ok = [small >= AGREE_SHARE, p1 > p0]
    verdict = "agrees" if all(ok) else "partly" if any(ok) else "disagrees"
    return _trend_verdict(claim, verdict, f"above {3 * FIRST_CRITICAL:g} rad/s ({int(high.sum())} speeds): periodic "
                          f"{p0} at H = {H0:g}, {p1} at H = {H1:g}; orbit smaller with the maneuver at "
                          f"{100 * small:.0f} % of them", int(high.sum()))


def _counts(bif, match):
    return sum(1 for w in _words(bif) if match(w))


def _undecided(w):
    return not (_periodic(w) or MATCHES["quasi-periodic"](w))


def _check_multi_share(claim, sweeps):
    loads = sorted(sweeps)
    multi = [_counts(sweeps[H], MATCHES["multi-period"]) for H in loads]
    und = [_counts(sweeps[H], _undecided) for H in loads]
    best = [m + u for m, u in zip(multi, und)]          # the worst case: undecided speeds count against
    ends = best[0] < multi[-1]
    steps = all(b <= m for b, m in zip(best[:-1], multi[1:]))
    verdict = "agrees" if ends and steps else "partly" if ends else "disagrees"
    return _trend_verdict(claim, verdict, "multi-periodic speeds at H = " + ", ".join(f"{H:g}" for H in loads) + ": "
                          + " → ".join(str(m) for m in multi) + " (undecided: " + ", ".join(str(u) for u in und)
                          + ")", sum(len(sweeps[H].values) for H in loads))


def _check_mainly_low(claim, sweeps):
    hits = []
    for H in sorted(sweeps):
        o, P = _power(sweeps[H])
        tol = line_tolerance(sweeps[H])
        hits += list(P[:, o <= 1 + tol].sum(axis=1) >= LOW_POWER * P.sum(axis=1))
    return _share_verdict(claim, hits, f"speeds (all loads) with at least {LOW_POWER:.0%} of the x power at or "
                          "below f_r")


def _check_freq_rises(claim, sweeps):
    loads = sorted(sweeps)
    means = []
    for H in loads:
        o, P = _power(sweeps[H])
        means.append(float(np.median((P * o).sum(axis=1) / P.sum(axis=1))))
    xs = np.asarray(means)
    verdict = "agrees" if np.all(np.diff(xs) >= 0) and xs[-1] > xs[0] else "partly" if xs[-1] > xs[0] else "disagrees"
    return _trend_verdict(claim, verdict, "median power-weighted mean order of the x spectrum at H = "
                          + ", ".join(f"{H:g}" for H in loads) + ": " + " → ".join(f"{m:.2f}" for m in means),
                          sum(len(sweeps[H].values) for H in loads))


def _check_falls_p1(claim, sweeps):
    b = sweeps[claim.H]
    w = _words(b)
    r = np.asarray(b.radius[_part0(b)])
    hits = [r[i + 1] < r[i] for i in range(len(w) - 1) if w[i] == w[i + 1] == "period-1"]
    return _share_verdict(claim, hits, f"neighbouring period-1 values at H = {claim.H:g} where the orbit shrinks "
                          "as the stiffness grows")


def _check_elliptical(claim, sweeps):
    b = sweeps[claim.H]
    tol = line_tolerance(b)
    hits = np.ones(len(b.values), bool)
    for d in ("x", "y"):
        o, P = _power(b, d)
        hits &= P[:, np.abs(o - 1) <= tol].sum(axis=1) >= ELLIPSE_POWER * P.sum(axis=1)
    return _share_verdict(claim, hits, f"values at H = {claim.H:g} whose x and y motions each put at least "
                          f"{ELLIPSE_POWER:.0%} of their power in the line at f_r (an ellipse)")


def _types(bif):
    cls = [change_class(w) for w in _words(bif)]
    return sorted({a for a, b in zip(cls[:-1], cls[1:]) if a is not None and a == b})


def _check_fewer_types(claim, sweeps):
    H0, H1 = sorted(sweeps)
    t0, t1 = _types(sweeps[H0]), _types(sweeps[H1])
    return _trend_verdict(claim, "agrees" if len(t1) < len(t0) else "disagrees",
                          f"types filling two neighbouring values: H = {H0:g}: {', '.join(t0) or 'none'}; "
                          f"H = {H1:g}: {', '.join(t1) or 'none'}", len(sweeps[H0].values) + len(sweeps[H1].values))


def _check_p1_to_qp(claim, sweeps):
    ok, parts = [], []
    for H in sorted(sweeps):
        w = _words(sweeps[H])
        q = max(1, len(w) // 4)
        p1 = np.mean([x == "period-1" for x in w[:q]])
        band = np.mean([MATCHES["quasi-periodic"](x) for x in w[-q:]])
        ok.append(p1 >= 0.5 and band >= 0.5)
        parts.append(f"H = {H:g}: period-1 {100 * p1:.0f} % of the lowest quarter, a band {100 * band:.0f} % of "
                     "the highest")
    verdict = "agrees" if all(ok) else "partly" if any(ok) else "disagrees"
    return _trend_verdict(claim, verdict, "; ".join(parts), sum(len(b.values) for b in sweeps.values()))


def _check_regular(claim, sweeps):
    H0, H1 = sorted(sweeps)
    p0, p1 = _counts(sweeps[H0], _periodic), _counts(sweeps[H1], _periodic)
    n = len(sweeps[H0].values)
    return _trend_verdict(claim, "agrees" if p1 > p0 else "disagrees",
                          f"periodic values (period-p or a VC torus): {p0} of {n} at H = {H0:g}, {p1} of "
                          f"{len(sweeps[H1].values)} at H = {H1:g}", n + len(sweeps[H1].values))


def axis_ratio(x, y) -> float:
    """Ratio of the minor to the major principal axis of an orbit ``(x, y)`` (1 for a circle, 0 for a line).

    >>> t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    >>> round(axis_ratio(np.cos(t), 0.5 * np.sin(t)), 6), round(axis_ratio(np.cos(t), np.cos(t)), 6)
    (0.5, 0.0)
    """
    xy = np.vstack([np.asarray(x, float), np.asarray(y, float)])
    lam = np.linalg.eigvalsh(np.cov(xy))
    return float(np.sqrt(max(lam[0], 0.0) / lam[1])) if lam[1] > 0 else 1.0


def _check_round(claim, orbits):
    hits, parts = [], []
    for (n, H), (x, y) in sorted(orbits.items()):
        r = axis_ratio(x, y)
        hits.append(r >= ROUND_RATIO)
        parts.append(f"{n:g} balls, H = {H:g}: {r:.2f}")
    return _share_verdict(claim, hits, f"axis ratio (minor/major; round from {ROUND_RATIO:g}) " + ", ".join(parts)
                          + "; runs round")


#: The trend claims that :func:`check_trend` decides, and what each takes: ``"sweeps"`` (``{H: Bifurcation}``
#: of one study) or ``"orbits"`` (``{(value, H): (x, y)}``). The other trend claims keep the checks of
#: :mod:`rotorlab.figures.booktables`.
TREND_CHECKS = {
    "F8-stable-high": _check_stable_high, "F9-qp-onset": _check_qp_onset, "F9-resonance": _check_resonance,
    "F9-multi-share": _check_multi_share, "F10-half": _check_half, "F10-mainly-low": _check_mainly_low,
    "F10-freq-rises": _check_freq_rises, "F11-x-falls-p1": _check_falls_p1, "F12-fewer-lines": _check_fewer_lines,
    "F13-x-smaller": _displacement_check("x"), "F13-elliptical": _check_elliptical,
    "F14-fewer-types": _check_fewer_types, "F15-fewer-lines": _check_fewer_lines, "F16-p1-to-qp": _check_p1_to_qp,
    "F18-lines": _check_few_balls, "F19-y-smaller": _displacement_check("y"), "F19-round": _check_round,
    "F19-regular": _check_regular,
}


def check_trend(claim: Claim, sweeps: dict) -> Verdict:
    """Judge a trend claim of :data:`TREND_CHECKS` on sweeps ``{H: Bifurcation}`` (for ``"F19-round"``:
    orbits ``{(n_balls, H): (x, y)}``).

    Each check tests the paper's sentence (its claim's ``note`` says how it was read): trends over
    ``H`` rise or fall at every step (within one grid step where the quantity is a grid value) to
    agree, from first to last only for partly; value-by-value checks grade their share like a
    region claim's core (:data:`~rotorlab.paper_rule.AGREE_SHARE`, :data:`~rotorlab.paper_rule.PARTLY_SHARE`).
    Returns a :class:`~rotorlab.paper_rule.Verdict`
    with ``found["share"]`` and ``found["n_values"]``.

    Raises
    ------
    ValueError
        For a claim that is not a trend claim of :data:`TREND_CHECKS`, or empty ``sweeps``.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> from rotorlab import MotionClass
    >>> def sweep(periods):
    ...     return SimpleNamespace(values=np.arange(len(periods), dtype=float), parts=["disc1"],
    ...                            motion=[MotionClass("periodic", period=p) for p in periods])
    >>> check_trend(claim("F19-regular"), {0.0: sweep([1, 1]), 1.5: sweep([1, 1])}).verdict
    'disagrees'
    """
    if not isinstance(claim, Claim) or claim.key not in TREND_CHECKS:
        raise ValueError(f"claim must be one of the trend claims {sorted(TREND_CHECKS)}, got "
                         f"{getattr(claim, 'key', claim)!r}")
    if not sweeps:
        raise ValueError("sweeps must hold at least one sweep (or orbit), got none")
    return TREND_CHECKS[claim.key](claim, sweeps)
