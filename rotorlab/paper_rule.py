"""One rule that compares a sweep with one of the paper's claims: shares of the claimed interval.

The paper read its intervals off diagrams; a sweep knows each region only to within one
grid step of the swept parameter. :func:`compare` checks one :class:`~rotorlab.paper_claims.Claim`
against one sweep (a :class:`rotorlab.sweeps.Bifurcation`) and returns a :class:`Verdict`. It
judges a claim by the share of grid values that show it, and only by values the claim is about:

- *inside*: the grid values in the claimed interval, its open and closed ends respected
  (``low_closed``, ``high_closed``; a missing end is the end of the sweep). Values outside
  never count, for a claim or against it.
- *core*: the inside values at least one grid step from each stated edge (an edge may be off
  by a step), or all inside values when none is that far in.
- *share*: ``s = matching core values / core values``. A region claim **agrees** when
  ``s >= 0.9`` (:data:`AGREE_SHARE`), or, when the core holds fewer than 10 values
  (:data:`SMALL_CORE`), when all of it matches; **partly** when ``s >= 0.5``
  (:data:`PARTLY_SHARE`); **disagrees** otherwise.
- a *mixed* claim ("quasi-periodic and single-periodic") **agrees** when each of its kinds
  covers at least 20 % of the core (:data:`MIXED_EACH`) and its kinds together (with those
  of ``also``) at least 90 % (all of a core of fewer than 10 values); **partly** when each
  kind occurs in the core and together they cover at least 50 %; **disagrees** otherwise.
  Its share is the together share times ``min(1, smallest kind share / 0.2)``, so that a
  claim one of whose kinds never occurs has share 0.
- a *point* claim (an interval of one value: "period-2 at 1450 rad/s", Table 7's "[5]"; a
  *peak*, the first critical speed; a *change*, "a bifurcation at 1850 rad/s") **agrees** when
  the grid value nearest the stated one lies within half a grid step of it and has the
  property (the kind; the largest orbit within ten steps; a change of class to a neighbour);
  **partly** when only a neighbour within one grid step has it; **disagrees** otherwise. Its
  share is 1, 0.5 or 0.
- a *change* counts only between the three classes a diagram tells apart (:func:`~rotorlab.paper_claims.change_class`):
  period-1, a period of two or more, and a band (quasi-periodic or chaotic). A change to or
  from ``indeterminate`` or ``unsettled``, and a change between quasi-periodic and chaotic, do
  not count.
- an *absent* claim ("no double periodic region") **agrees** when no core value has the kind;
  it **disagrees** when some do and form a region at the table's own resolution: where the
  paper's table reports one-value regions (Table 7's "[4]" and "[5]",
  :data:`~rotorlab.paper_claims.ONE_VALUE_SOURCES`) one value is a region, elsewhere a region is two neighbouring
  grid values; isolated values below that resolution give **partly**. Its share is 1, 0.5 or 0.
- **under-resolved** (the fourth verdict): an interval claim whose interval holds fewer than 3
  grid values, and any claim the sweep does not cover (a stated edge, or a point, farther
  than half a grid step beyond the sweep's range). Its share is None: it is counted apart.
  A whole-number parameter (:data:`DISCRETE`: the number of balls) cannot be refined: there an
  interval is resolved when it holds every whole number in it (Table 7's [4, 5] holds two).
- a *lines* claim (a row of Table 4) is a region claim whose per-value test is the set of
  sub-synchronous spectral lines: the same lines as the paper's, each within
  :func:`line_tolerance` (one frequency bin of the sweep's spectra plus half the last printed
  digit of the paper's orders, 0.005), VC lines left out.

Every :class:`Verdict` carries ``found["share"]`` and ``found["n_values"]``, the number of grid
values that decided it (the core; for a point claim the values within one step of it; for an
under-resolved claim the values inside). A figure or table is judged from its claims' shares
(:func:`figure_verdict`): their mean, with the counts of the four verdicts beside it.

The rule before this one (the book's first audit: "partly" as soon as one value of the
interval widened by a step matched) is kept as ``compare(..., rule="legacy")``, only so that
the audit can print the old totals beside the new ones.

Examples
--------
>>> from rotorlab.paper_rule import figure_verdict, tally
>>> figure_verdict(["agrees", "partly", "disagrees"])["verdict"], tally(["agrees", "agrees"])["agrees"]
('partly', 2)
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from . import _checks
from .paper_claims import MATCHES, ONE_VALUE_SOURCES, Claim, change_class, claim, paper_word  # claim: for the examples

#: The verdicts of :func:`compare`.
VERDICTS = ("agrees", "partly", "disagrees", "under-resolved")
#: The rules :func:`compare` knows: the rule of the module docstring, and the one before it.
RULES = ("share", "legacy")
#: Share of the core a claim needs to agree.
AGREE_SHARE = 0.9
#: Share of the core a claim needs to agree in part.
PARTLY_SHARE = 0.5
#: A core of fewer values than this agrees only when all of it matches.
SMALL_CORE = 10
#: Share of the core each kind of a mixed claim must cover for it to agree.
MIXED_EACH = 0.2
#: Fewest grid values inside an interval for a verdict other than "under-resolved".
FEWEST_INSIDE = 3
#: Parameters that take whole values only; an interval of fewer than FEWEST_INSIDE whole numbers
#: is resolved when the grid holds all of them.
DISCRETE = ("n_balls",)
#: The share of a verdict that has no share of its own (point, absent and trend claims).
CREDIT = {"agrees": 1.0, "partly": 0.5, "disagrees": 0.0}


@dataclass(frozen=True)
class Verdict:
    """The outcome of :func:`compare`: ``verdict`` in :data:`VERDICTS`, and one line of reason."""

    claim: Claim
    verdict: str
    reason: str
    found: dict = field(default_factory=dict)



def line_tolerance(bif) -> float:
    """How far (orders of ``f_r``) a line of a sweep may lie from the paper's and still match.

    One frequency bin of the sweep's spectra, ``1 / (revolutions - discard)``, plus 0.005, half
    the last digit of the paper's orders (printed with two decimals).
    """
    n = bif.settings["revolutions"] - bif.settings["discard"]
    return 1.0 / n + 0.005


def sub_lines(bif, index: int, level: float = 0.1, direction: str = None) -> tuple:
    """Sub-synchronous lines of value ``index`` (orders in (0.05, 0.95)), VC lines left out.

    Lines below ``level`` times the largest line are ignored; a line within
    :func:`line_tolerance` of a VC order ``|m ± f_vc/f_r|`` is the bearing's, not the rotor's.
    ``direction`` picks the spectrum (default the sweep's first direction, ``x``).
    """
    tol = line_tolerance(bif)
    m = bif.motion[index]
    vc = m.vc_ratio
    vc_orders = np.array([abs(k - vc) for k in range(int(vc) + 3)]) if vc else np.array([])
    out = []
    spec = bif.spectrum_at(index) if direction is None else bif.spectrum_at(index, direction=direction)
    for pk in spec.peaks(level):
        if 0.05 < pk.order < 0.95 and (vc_orders.size == 0 or np.min(np.abs(vc_orders - pk.order)) > tol):
            out.append(round(pk.order, 2))
    return tuple(out)


def same_lines(found, paper, tol: float) -> bool:
    """Every line of ``paper`` is in ``found`` and every line found is in ``paper``, within ``tol``."""
    return (all(any(abs(f - p) <= tol for f in found) for p in paper)
            and all(any(abs(f - p) <= tol for p in paper) for f in found))


def _step(values, x):
    """Grid step of the sorted ``values`` at ``x``: the gap between the grid values around it."""
    if values.size < 2:
        return 0.0
    i = int(np.clip(np.searchsorted(values, x), 1, values.size - 1))
    return float(values[i] - values[i - 1])


def _inside(values, low, high, low_closed=True, high_closed=True):
    eps = 1e-9 * max(1.0, float(np.max(np.abs(values))))
    lo = -np.inf if low is None else low
    hi = np.inf if high is None else high
    a = (values > lo + eps) | (low_closed & (np.abs(values - lo) <= eps))
    b = (values < hi - eps) | (high_closed & (np.abs(values - hi) <= eps))
    return a & b


def _text(values, mask, words, scale):
    # Every word with its count; beyond four words, the three commonest and how many values the rest hold.
    w = Counter(x for x, s in zip(words, mask) if s).most_common()
    shown = w if len(w) <= 4 else w[:3]
    rest = sum(n for _, n in w[len(shown):])
    return (", ".join(f"{k} ×{n}" for k, n in shown) + (f", {rest} other" if rest else "")) or "no value"



def _grade(share: float, n_core: int) -> str:
    """The verdict of a share of a core of ``n_core`` values (module docstring)."""
    tiny = 1e-12
    if share >= (AGREE_SHARE if n_core >= SMALL_CORE else 1.0) - tiny:
        return "agrees"
    return "partly" if share >= PARTLY_SHARE - tiny else "disagrees"


def _checked_inputs(bif, claim, scale, rule):
    """Refuse what :func:`compare` cannot judge; return ``(values, order)`` with ``values`` sorted."""
    if isinstance(claim, str):
        raise ValueError(f"claim must be a Claim, not its key string; use paper.claim({claim!r})")
    if not isinstance(claim, Claim):
        raise ValueError(f"claim must be a rotorlab.paper.Claim, got {type(claim).__name__}")
    _checks.finite("scale", scale)
    _checks.choice("rule", rule, RULES)
    if claim.how == "trend":
        raise ValueError(f"claim {claim.key!r} is a trend over several sweeps; compare takes how != 'trend'")
    if getattr(bif, "parameter", claim.parameter) != claim.parameter:
        raise ValueError(f"bif must be a sweep over {claim.parameter!r}, got one over {bif.parameter!r}")
    values = np.asarray(bif.values, dtype=float)
    if values.ndim != 1 or values.size == 0:
        raise ValueError(f"bif.values must be a non-empty 1-D sequence (an empty sweep judges nothing), "
                         f"got shape {values.shape}")
    if len(bif.motion) != values.size:
        raise ValueError(f"bif.motion must hold one motion per value of bif.values, got {len(bif.motion)} "
                         f"motions for {values.size} values")
    if np.isnan(values).any() or not np.isfinite(values).all():
        raise ValueError("bif.values must be finite numbers, got NaN or inf at index "
                         f"{int(np.flatnonzero(~np.isfinite(values))[0])}")
    order = np.argsort(values)
    return values[order], order


def compare(bif, claim: Claim, scale: float = 1.0, rule: str = "share") -> Verdict:
    """Compare a sweep with one of the paper's claims (the rule of the module docstring).

    Parameters
    ----------
    bif : Bifurcation
        A sweep over ``claim.parameter`` (its ``values``, ``motion``, ``radius``, spectra).
    claim : Claim
        Not a trend claim, and not its key (use :func:`~rotorlab.paper_claims.claim`).
    scale : float
        Factor for the values in the reason text (1e6 for µm, 1e-9 for 10⁹ N/m^1.5).
    rule : str
        ``"share"`` (the rule of the module docstring) or ``"legacy"`` (the one before it,
        kept for the audit's old totals).

    Returns
    -------
    Verdict
        ``verdict`` in :data:`VERDICTS`; ``found["share"]`` (None when under-resolved) and
        ``found["n_values"]``, the grid values that decided it.

    Raises
    ------
    ValueError
        For an empty sweep, values and motions of different lengths, NaN values, a claim
        given by its key string, a non-finite ``scale``, a trend claim, or a sweep over
        another parameter.

    Examples
    --------
    A sweep (here a stand-in with the attributes :func:`compare` reads) that is period-1 from
    500 to 1000 rad/s agrees with the claim "period-1 at 700-1025 rad/s": every core value
    (725-1000 rad/s, one grid step inside both edges) is period-1.

    >>> import numpy as np
    >>> from types import SimpleNamespace
    >>> from rotorlab import MotionClass
    >>> values = np.arange(500.0, 1301.0, 25.0)
    >>> motion = [MotionClass("periodic", period=1 if v <= 1000 else 2) for v in values]
    >>> sweep = SimpleNamespace(parameter="speed", values=values, motion=motion)
    >>> v = compare(sweep, claim("F7-p1"))
    >>> v.verdict, v.found["share"], v.found["n_values"]
    ('agrees', 1.0, 12)
    >>> compare(sweep, claim("F7-doubling")).verdict
    'agrees'
    >>> compare(sweep, claim("F8-qp-above")).verdict       # 2250 rad/s and above: not in the sweep
    'under-resolved'
    """
    values, order = _checked_inputs(bif, claim, scale, rule)
    words = [paper_word(bif.motion[i]) for i in order]
    if rule == "legacy":
        return _compare_legacy(bif, claim, scale, values, order, words)
    f = (lambda v: f"{v * scale:.4g}")
    eps = 1e-9 * max(1.0, float(np.max(np.abs(values))))

    if claim.how in ("peak", "change") or (claim.low is not None and claim.low == claim.high):
        return _compare_point(bif, claim, values, order, words, f, eps)

    lo = values[0] if claim.low is None else claim.low
    hi = values[-1] if claim.high is None else claim.high
    s_lo, s_hi = _step(values, lo), _step(values, hi)
    span = f"{f(lo)}-{f(hi)}"
    inside = _inside(values, claim.low, claim.high, claim.low_closed, claim.high_closed)
    n_inside = int(inside.sum())
    covered = (values.size >= 2 and (claim.low is None or values[0] <= lo + s_lo / 2 + eps)
               and (claim.high is None or values[-1] >= hi - s_hi / 2 - eps))
    fewest = FEWEST_INSIDE
    if claim.parameter in DISCRETE:            # every whole number of the interval, at most FEWEST_INSIDE
        whole = np.arange(np.ceil(lo - eps), np.floor(hi + eps) + 1.0)
        fewest = min(FEWEST_INSIDE, int(_inside(whole, claim.low, claim.high, claim.low_closed,
                                                claim.high_closed).sum()) if whole.size else FEWEST_INSIDE)
    if not covered or n_inside < fewest:
        why = (f"the sweep ({f(values[0])}-{f(values[-1])}) does not cover {span}" if not covered else
               f"{n_inside} grid value{'s' if n_inside != 1 else ''} inside {span}, fewer than {fewest}")
        return Verdict(claim, "under-resolved", why, {"share": None, "n_values": n_inside})
    core = inside.copy()
    if claim.low is not None:
        core &= values >= lo + s_lo - eps
    if claim.high is not None:
        core &= values <= hi - s_hi + eps
    is_core = bool(core.any())
    if not is_core:
        core = inside
    n_core = int(core.sum())

    match, labels = _matching(bif, claim, order, words)
    which = "core values" if is_core else "values"

    if claim.how == "absent":
        hit = match & core
        n = int(hit.sum())
        shortest = 1 if claim.source in ONE_VALUE_SOURCES else 2
        runs, run = [], 0
        for h in np.r_[hit, False]:
            if h:
                run += 1
            elif run:
                runs.append(run)
                run = 0
        region = any(r >= shortest for r in runs)
        verdict = "agrees" if n == 0 else "disagrees" if region else "partly"
        where = ", ".join(f(v) for v in values[hit][:6])
        scale_words = ("one value is a region in this table" if shortest == 1 else
                       "none two grid values wide")
        reason = (f"{n} of {n_core} {which} at {span} are {claim.kinds[0]}"
                  + (f" ({where}{', ...' if n > 6 else ''})" if n else "")
                  + (f"; {scale_words}" if n and (shortest == 1 or not region) else ""))
        return Verdict(claim, verdict, reason, {"n": n, "n_values": n_core, "share": CREDIT[verdict]})

    names = {"quasi-periodic": "a band (quasi-periodic or chaotic)", "multi-period": "a period of two or more"}
    n_ok = int((match & core).sum())
    together = n_ok / n_core
    shown = [names.get(k, k) for k in claim.kinds + claim.also]    # every kind that counts as a match
    what = "the paper's lines" if claim.how == "lines" else (
        shown[0] if len(shown) == 1 else ", ".join(shown[:-1]) + " or " + shown[-1])
    reason = (f"{n_ok} of {n_core} {which} at {span} show {what} "
              f"({_text(values, core, labels, scale)})")
    found_ = {"n_ok": n_ok, "n_ref": n_core, "n_values": n_core}
    if claim.how == "mixed":
        each = {k: int(sum(MATCHES[k](w) for w, c in zip(words, core) if c)) / n_core for k in claim.kinds}
        least = min(each.values())
        need = AGREE_SHARE if n_core >= SMALL_CORE else 1.0
        if least >= MIXED_EACH - 1e-12 and together >= need - 1e-12:
            verdict = "agrees"
        elif least > 0 and together >= PARTLY_SHARE - 1e-12:
            verdict = "partly"
        else:
            verdict = "disagrees"
        share = together * min(1.0, least / MIXED_EACH)
        reason += "; each kind: " + ", ".join(f"{k} {100 * x:.0f} %" for k, x in each.items())
        if least == 0:
            reason += " (not every kind occurs)"
        found_["each"] = each
    else:
        share = together
        verdict = _grade(share, n_core)
    found_["share"] = share
    return Verdict(claim, verdict, reason + f"; share {100 * share:.0f} %", found_)


def _compare_point(bif, claim, values, order, words, f, eps):
    """A claim about one value: the nearest grid value within half a step agrees, a neighbour within
    one step gives partly (module docstring)."""
    x = claim.low
    step = _step(values, x)
    near = int(np.argmin(np.abs(values - x)))
    if values.size < 2 or abs(values[near] - x) > step / 2 + eps:
        return Verdict(claim, "under-resolved", f"no grid value within half a grid step of {f(x)} (the sweep "
                       f"covers {f(values[0])}-{f(values[-1])})", {"share": None, "n_values": 0})
    around = np.flatnonzero(np.abs(values - x) <= step + eps)
    if claim.how == "peak":
        radius = np.asarray(bif.radius["disc1"])[order]
        window = _inside(values, x - 10 * step, x + 10 * step)
        peak = int(np.flatnonzero(window)[np.argmax(radius[window])])
        has = np.arange(values.size) == peak
        detail = f"largest orbit at {f(values[peak])} (grid step {f(step)})"
        extra = {"peak": float(values[peak])}
    elif claim.how == "change":
        cls = [change_class(w) for w in words]
        changes = [(i, i + 1) for i in range(values.size - 1)
                   if cls[i] is not None and cls[i + 1] is not None and cls[i] != cls[i + 1]]
        has = np.zeros(values.size, bool)
        for i, j in changes:
            has[i] = has[j] = True
        seen = [(i, j) for i, j in changes if i in around or j in around]
        text = "; ".join(f"{words[i]} at {f(values[i])}, {words[j]} at {f(values[j])}" for i, j in seen)
        detail = (f"a change of class next to {f(values[near])}" if has[near] else
                  f"no change of class next to {f(values[near])} ({words[near]})")
        detail += f" (grid step {f(step)})" + (f": {text}" if text else "")
        extra = {"changes": [float(values[i]) for i, _ in seen]}
    else:
        tests = [MATCHES[k] for k in claim.kinds + claim.also]
        has = np.array([any(t(w) for t in tests) for w in words])
        detail = (f"nearest grid value {f(values[near])}: {words[near]}; within one step (grid step {f(step)}): "
                  + ", ".join(f"{words[i]} at {f(values[i])}" for i in around if i != near))
        extra = {}
    verdict = "agrees" if has[near] else "partly" if has[around].any() else "disagrees"
    return Verdict(claim, verdict, detail, {**extra, "share": CREDIT[verdict], "n_values": int(around.size)})


def _matching(bif, claim, order, words):
    """``(match, labels)`` per grid value (ascending): whether the value has what ``claim`` states
    (its spectral lines for a ``"lines"`` claim, else one of its kinds or ``also`` kinds), and
    what the value has, in words, for the verdict's text."""
    if claim.how == "lines":
        tol = line_tolerance(bif)
        found = [sub_lines(bif, int(i)) for i in order]
        match = np.array([same_lines(x, claim.lines, tol) for x in found])
        labels = [", ".join(f"{o:g}" for o in x) or "f_r alone" if len(x) <= 4 else "more than four lines"
                  for x in found]
        return match, labels
    allowed = [MATCHES[k] for k in claim.kinds] + [MATCHES[k] for k in claim.also]
    return np.array([any(t(w) for t in allowed) for w in words]), words


def _compare_legacy(bif, claim, scale, values, order, words):
    """The rule of the book's first audit (kept only for the audit's old totals): a region claim
    agrees when every core value matches and is partly met by one matching value of the interval
    widened by a grid step."""
    lo = values[0] if claim.low is None else claim.low
    hi = values[-1] if claim.high is None else claim.high
    s_lo, s_hi = _step(values, lo), _step(values, hi)
    f = (lambda v: f"{v * scale:.4g}")
    span = f"{f(lo)}-{f(hi)}" if lo != hi else f(lo)

    if claim.how == "peak":
        radius = np.asarray(bif.radius["disc1"])[order]
        window = _inside(values, lo - 10 * s_lo, hi + 10 * s_hi)
        peak = float(values[window][np.argmax(radius[window])])
        ok = abs(peak - lo) <= s_lo * (1 + 1e-9)
        return Verdict(claim, "agrees" if ok else "disagrees",
                       f"largest orbit at {f(peak)} (grid step {f(s_lo)})", {"peak": peak})

    if claim.how == "change":
        near = np.flatnonzero(np.abs(values - lo) <= s_lo * (1 + 1e-9))
        pairs = [(int(i), int(i) + 1) for i in near[:-1] if int(i) + 1 in near and words[i] != words[i + 1]]
        text = "; ".join(f"{words[i]} at {f(values[i])}, {words[j]} at {f(values[j])}" for i, j in pairs)
        return Verdict(claim, "agrees" if pairs else "disagrees",
                       (f"the kind changes within one grid step of {f(lo)}: {text}" if pairs else
                        f"no change of kind within one grid step of {f(lo)} ({words[near[0]]})"),
                       {"changes": [float(values[i]) for i, _ in pairs]})

    match, labels = _matching(bif, claim, order, words)

    if claim.how == "absent":
        inside = _inside(values, claim.low, claim.high, claim.low_closed, claim.high_closed)
        hit = match & inside
        runs = np.flatnonzero(hit[:-1] & hit[1:])
        n = int(hit.sum())
        verdict = "agrees" if n == 0 else "partly" if runs.size == 0 else "disagrees"
        where = ", ".join(f(v) for v in values[hit][:6])
        return Verdict(claim, verdict, f"{n} of {int(inside.sum())} values {claim.kinds[0]}"
                       + (f" ({where}{', ...' if n > 6 else ''})" if n else "")
                       + ("; none two grid values wide" if n and runs.size == 0 else ""), {"n": n})

    inside = _inside(values, claim.low, claim.high, claim.low_closed, claim.high_closed)
    core = _inside(values, None if claim.low is None else lo + s_lo, None if claim.high is None else hi - s_hi)
    core &= inside
    wide = _inside(values, lo - s_lo, hi + s_hi)
    ref = core if core.any() else inside if inside.any() else (np.abs(values - lo) == np.min(np.abs(values - lo)))
    n_ref, n_ok = int(ref.sum()), int((match & ref).sum())
    complete = True
    if claim.how == "mixed":
        complete = all(any(MATCHES[k](w) for w, s in zip(words, inside) if s) for k in claim.kinds)
    if n_ok == n_ref and complete:
        verdict = "agrees"
    elif (match & wide).any():
        verdict = "partly"
    else:
        verdict = "disagrees"
    names = {"quasi-periodic": "a band (quasi-periodic or chaotic)", "multi-period": "a period of two or more"}
    shown = [names.get(k, k) for k in claim.kinds + claim.also]    # every kind that counts as a match
    what = "the paper's lines" if claim.how == "lines" else (
        shown[0] if len(shown) == 1 else ", ".join(shown[:-1]) + " or " + shown[-1])
    reason = (f"{n_ok} of {n_ref} {'core ' if core.any() else ''}values at {span} show {what} "
              f"({_text(values, ref, labels, scale)})")
    if claim.how == "mixed" and not complete:
        reason += "; not every kind occurs"
    return Verdict(claim, verdict, reason, {"n_ok": n_ok, "n_ref": n_ref, "share": n_ok / n_ref})




def tally(verdicts) -> dict:
    """Counts of each of :data:`VERDICTS` among verdicts (or their strings)."""
    out = dict.fromkeys(VERDICTS, 0)
    for v in verdicts:
        out[v.verdict if isinstance(v, Verdict) else v] += 1
    return out


def share(verdict):
    """The share of a :class:`Verdict` (``found["share"]``), or :data:`CREDIT` of a verdict string
    (a trend claim's); None for "under-resolved"."""
    if isinstance(verdict, Verdict):
        return verdict.found.get("share", CREDIT.get(verdict.verdict))
    return CREDIT.get(verdict)


def figure_verdict(verdicts) -> dict:
    """The verdict of a figure or table from its claims' verdicts (:class:`Verdict` or strings).

    The mean of the claims' shares (:func:`share`; under-resolved claims left out) graded like
    one share: ``"agrees"`` from 0.9, ``"partly"`` from 0.5, ``"disagrees"`` below;
    ``"under-resolved"`` when no claim has a share. Returns ``dict(verdict, mean, counts)``,
    ``counts`` from :func:`tally`.

    >>> figure_verdict(["agrees", "agrees", "partly", "under-resolved"])["mean"]
    0.8333333333333334
    >>> figure_verdict(["agrees", "partly", "disagrees"])["verdict"]
    'partly'
    """
    verdicts = list(verdicts)
    shares = [s for s in (share(v) for v in verdicts) if s is not None]
    counts = tally(verdicts)
    if not shares:
        return {"verdict": "under-resolved", "mean": None, "counts": counts}
    mean = float(np.mean(shares))
    verdict = "agrees" if mean >= AGREE_SHARE else "partly" if mean >= PARTLY_SHARE else "disagrees"
    return {"verdict": verdict, "mean": mean, "counts": counts}

