"""The reproducibility audit's bookkeeping: every claim judged at once, and a figure's verdict in words.

The audit (the book's appendix "Reproducibility audit") judges each claim of
:data:`rotorlab.paper_claims.CLAIMS` on the book's sweeps and gives each figure or table of the
paper one verdict. The rules are those of :mod:`rotorlab.paper_rule` (one claim on one sweep,
a figure from its claims' shares) and :mod:`rotorlab.paper_trends` (claims across sweeps); this
module adds what the audit does with them:

- :func:`judge` compares one claim with one sweep, its reason text in the paper's units
  (:data:`rotorlab.paper_claims.UNITS`);
- :func:`judge_claims` judges every claim at once: a region or point claim on the sweep that
  ``sweep_of`` gives, a trend claim of :data:`rotorlab.paper_trends.TREND_CHECKS` on the sweeps
  that ``trend_sweeps_of`` gives, and the other trend claims by the verdicts of a chapter's checks
  (:func:`as_verdict`);
- :func:`legacy_verdicts` gives the verdicts under the book's first rule (``rule="legacy"``), for
  the totals the audit prints beside the new ones;
- :func:`claims_of` and :func:`figure_summary`: the claims shown with one figure or table
  (:data:`SHOWN`) and its verdict in the audit's words (:data:`FIGURE_WORDS`) with its reason;
- :func:`share_text` and :func:`claim_text`: a verdict's share and a claim in the paper's terms, as
  the audit's tables print them;
- :func:`undecided_reason`: why the classifier left a value undecided, in a few words
  (:data:`UNDECIDED_REASONS`).

Examples
--------
>>> from rotorlab import paper_audit
>>> [c.key for c in paper_audit.claims_of("Fig. 10")][:2]
['F10-lines-H0', 'F10-half']
>>> from rotorlab.paper_claims import claim
>>> v = paper_audit.as_verdict(claim("F9-amplitude"), "partly", "median orbit radius 40 → 38 µm")
>>> v.verdict, v.found["share"], paper_audit.share_text(v)
('partly', 0.5, '50 %')
"""
from __future__ import annotations

from . import _checks
from .paper_claims import CALIBRATED_ON, CLAIMS, UNITS, Claim, claim
from .paper_rule import CREDIT, RULES, VERDICTS, Verdict, compare, figure_verdict
from .paper_trends import TREND_CHECKS, check_trend

#: A claim about two figures is shown with one of them: the claims comparing Figs. 7 and 8, with Fig. 8.
SHOWN = {"Figs. 7-8": "Fig. 8"}
#: A figure's verdict (:func:`rotorlab.paper_rule.figure_verdict`) in the audit's words.
FIGURE_WORDS = {"agrees": "reproduced", "partly": "partly", "disagrees": "not", "under-resolved": "under-resolved"}
#: Every figure and table of the paper, and its conclusions, in the audit's order.
SOURCES = tuple([f"Fig. {n}" for n in range(1, 20)] + [f"Table {n}" for n in range(1, 8)] + ["Conclusions"])
#: The figures and tables that report nonlinear results, each with a tab of its claims in the audit.
CLAIM_SOURCES = tuple([f"Fig. {n}" for n in range(7, 20)] + [f"Table {n}" for n in range(4, 8)] + ["Conclusions"])
#: The classifier's reasons for an undecided value (a phrase of ``MotionClass.reason``), each in a few words.
UNDECIDED_REASONS = (
    ("consistent with 0, but no free line", "λ within 2σ of 0, but no free line and no VC torus"),
    ("consistent with 0, but the samples say chaotic", "λ within 2σ of 0, but the samples say chaotic"),
    ("which says locked, but a free line", "λ < 0 (locked), but a steady line at 0.25 f_r"),
    ("neither consistent with 0 nor beyond the margin", "λ between 2σ and 3σ from 0"),
)


def _claim(c):
    if not isinstance(c, Claim):
        raise ValueError(f"claim must be a rotorlab.paper.Claim (use paper.claim(key)), got {type(c).__name__}")
    return c


def judge(bif, claim: Claim, *, rule: str = "share") -> Verdict:
    """:func:`rotorlab.paper_rule.compare` with the reason text in the paper's units (µm, 10⁹ N/m^1.5).

    >>> import numpy as np
    >>> from types import SimpleNamespace
    >>> from rotorlab import MotionClass
    >>> from rotorlab.paper_claims import claim
    >>> bif = SimpleNamespace(parameter="speed", values=np.arange(500.0, 725.0, 25.0),
    ...                       motion=[MotionClass("periodic", period=1)] * 9)
    >>> judge(bif, claim("F7-p1-low")).verdict
    'agrees'
    """
    c = _claim(claim)
    return compare(bif, c, UNITS[c.parameter][0], rule=rule)


def as_verdict(claim: Claim, verdict: str, reason: str) -> Verdict:
    """A trend verdict of a chapter's check (``"agrees"``, ``"partly"`` or ``"disagrees"``) as a
    :class:`~rotorlab.paper_rule.Verdict`, its share the verdict's credit
    (:data:`rotorlab.paper_rule.CREDIT`) and no count of values."""
    _checks.choice("verdict", verdict, tuple(CREDIT))
    return Verdict(_claim(claim), verdict, str(reason), {"share": CREDIT[verdict], "n_values": None})


def judge_claims(sweep_of, trend_sweeps_of, chapter_trends=(), *, claims=None) -> dict:
    """Every claim judged: ``{key: Verdict}``.

    Parameters
    ----------
    sweep_of : callable
        ``sweep_of(claim)``: the sweep (a :class:`rotorlab.sweeps.Bifurcation`) a region, point
        or lines claim is judged on (by :func:`judge`).
    trend_sweeps_of : callable
        ``trend_sweeps_of(claim)``: what :func:`rotorlab.paper_trends.check_trend` takes for a trend
        claim of :data:`rotorlab.paper_trends.TREND_CHECKS`.
    chapter_trends : iterable
        ``(key, what was found, verdict)`` rows of the chapters' checks; they decide the trend
        claims that ``check_trend`` does not (a row for any other claim is ignored).
    claims : sequence of Claim, optional
        The claims to judge (default: all of :data:`rotorlab.paper_claims.CLAIMS`).

    Raises
    ------
    ValueError
        When a trend claim is decided neither by ``check_trend`` nor by a row of ``chapter_trends``.
    """
    claims = CLAIMS if claims is None else [_claim(c) for c in claims]
    judged = {}
    for c in claims:
        if c.how != "trend":
            judged[c.key] = judge(sweep_of(c), c)
        elif c.key in TREND_CHECKS:
            judged[c.key] = check_trend(c, trend_sweeps_of(c))
    wanted = {c.key: c for c in claims if c.how == "trend"}
    for key, found, verdict in chapter_trends:
        if key in wanted and key not in judged:
            judged[key] = as_verdict(wanted[key], verdict, found)
    missing = [c.key for c in claims if c.key not in judged]
    if missing:
        raise ValueError(f"chapter_trends must decide every trend claim that check_trend does not, missing {missing}")
    return judged


def legacy_verdicts(judged: dict, sweep_of) -> dict:
    """``{key: verdict string}`` under the book's first rule (``compare(..., rule="legacy")``), for the
    claims of ``judged`` (from :func:`judge_claims`); a trend claim keeps its verdict, as both rules
    judge it alike."""
    return {k: v.verdict if v.claim.how == "trend" else judge(sweep_of(v.claim), v.claim, rule=RULES[1]).verdict
            for k, v in judged.items()}


def claims_of(source: str) -> list:
    """The claims the audit shows with one figure or table (``"Fig. 8"`` also shows those of ``"Figs. 7-8"``)."""
    _checks.choice("source", source, SOURCES)
    return [c for c in CLAIMS if SHOWN.get(c.source, c.source) == source]


def figure_summary(judged: dict, source: str) -> tuple:
    """``(verdict in words, reason)`` of one figure or table: the mean share of its claims' verdicts
    ``judged`` (``{key: Verdict}``), graded by :func:`rotorlab.paper_rule.figure_verdict`, with the
    counts beside it.

    >>> from rotorlab.paper_claims import claim
    >>> judged = {c.key: as_verdict(c, "agrees", "") for c in claims_of("Fig. 10")}
    >>> figure_summary(judged, "Fig. 10")[0]
    'reproduced'
    """
    keys = [c.key for c in claims_of(source)]
    fig = figure_verdict(judged[k] for k in keys)
    n = fig["counts"]
    reason = ("no claim resolved" if fig["mean"] is None else f"mean share {100 * fig['mean']:.0f} %") + (
        f"; {n['agrees']} agree, {n['partly']} partly, {n['disagrees']} disagree of {len(keys)}")
    if n[VERDICTS[3]]:
        reason += f", {n[VERDICTS[3]]} under-resolved"
    return FIGURE_WORDS[fig["verdict"]], reason


def share_text(verdict: Verdict) -> str:
    """A verdict's share in per cent and, in brackets, how many grid values decided it (``"75 % (12)"``)."""
    s = verdict.found.get("share")
    n = verdict.found.get("n_values")
    return ("" if s is None else f"{100 * s:.0f} %") + ("" if n is None else f" ({n})")


def claim_text(claim: Claim) -> str:
    """A claim in the paper's terms, for a table cell: the book's words, the paper's printed text in
    quotation marks, and as notes the book's reading and whether it is an inference or in-sample.

    >>> claim_text(claim("F7-doubling")).split(" — ")
    ['multiple-period bifurcation (period doubling) at 1050-1150 rad/s', 'printed: “1050”; “1150”', '*in-sample at 5 µm*']
    """
    c = _claim(claim)
    text = c.words
    if c.printed:
        shown = (p.replace("\\sim", "~").replace("\\omega_c", "ω_c").replace("\\omega", "ω") for p in c.printed)
        text += " — printed: " + "; ".join(f"“{p}”" for p in shown)
    if c.inference:
        text += " — *our inference, not the paper's sentence*"
    if c.note:
        text += f" — *note: {c.note}*"
    if c.source in CALIBRATED_ON:
        text += " — *in-sample at 5 µm*"
    return text.replace("|", "/")


def undecided_reason(motion) -> str:
    """Why the classifier left a motion undecided, in a few words (:data:`UNDECIDED_REASONS`), or ``"other"``.

    >>> from rotorlab import MotionClass
    >>> said = "λ = 0.001 ± 0.002, consistent with 0, but no free line"
    >>> undecided_reason(MotionClass("indeterminate", reason=said))
    'λ within 2σ of 0, but no free line and no VC torus'
    """
    reason = getattr(motion, "reason", None) or ""
    return next((short for text, short in UNDECIDED_REASONS if text in reason), "other")


__all__ = ["SHOWN", "FIGURE_WORDS", "SOURCES", "CLAIM_SOURCES", "UNDECIDED_REASONS", "judge", "as_verdict",
           "judge_claims", "legacy_verdicts", "claims_of", "figure_summary", "share_text", "claim_text",
           "undecided_reason"]
