"""The paper's reported results as data, and one rule that compares a sweep with them.

The source paper (Mechanics of Solids 58(2), 2023; the book's ``maneuver2023``) reports its
nonlinear studies in words and in four tables: the text about its Figs. 7-19 and the rows of
its Tables 4-7. :data:`CLAIMS` holds each of them as a :class:`Claim`: where it is made
(figure or table), the load factor ``H``, the swept parameter and its interval, the kind of
motion in the paper's words, and the spectral lines. :func:`compare` checks one claim
against one sweep (a :class:`rotorlab.sweeps.Bifurcation`) and returns a :class:`Verdict`.

**The paper's words.** A rotorlab class is read as the paper would draw it
(:func:`paper_word`): a periodic motion or a VC torus (the rotor locked to its rotation and to
its bearings' varying compliance) of ``p`` branches is the paper's ``period-p``, because at the
scale of a diagram a VC torus is a point. The paper's ``quasi-periodic`` is a band of points in
a bifurcation diagram; its own text calls the same large-stiffness region chaotic (Fig. 11)
that its Table 5 calls quasi-periodic, so it matches rotorlab's ``quasi-periodic`` and
``chaotic`` (:data:`MATCHES`). ``multi-period`` (the paper's "multiple period") is any period of
two or more. Everything else (``indeterminate``, a run that has not settled) matches nothing.

**The rule: shares of the claimed interval.** The paper read its intervals off diagrams; a
sweep knows each region only to within one grid step of the swept parameter. :func:`compare`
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
- a *change* counts only between the three classes a diagram tells apart (:func:`change_class`):
  period-1, a period of two or more, and a band (quasi-periodic or chaotic). A change to or
  from ``indeterminate`` or ``unsettled``, and a change between quasi-periodic and chaotic, do
  not count.
- an *absent* claim ("no double periodic region") **agrees** when no core value has the kind;
  it **disagrees** when some do and form a region at the table's own resolution: where the
  paper's table reports one-value regions (Table 7's "[4]" and "[5]",
  :data:`ONE_VALUE_SOURCES`) one value is a region, elsewhere a region is two neighbouring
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

Trend claims (``how="trend"``: "the amplitude becomes smaller as H grows") compare several
sweeps, and :func:`compare` refuses them. :func:`check_trend` decides those of
:data:`TREND_CHECKS`, each by the quantity the paper's sentence names (the x displacement for
Fig. 13, the y displacement for Fig. 19, sub-harmonic lines only for Figs. 12, 15 and 18, the
first band as Fig. 9's quasi-periodic onset, the resonance at all four loads within a grid step,
an orbit's axis ratio for Fig. 19's "approximately circular", ...); the others keep the checks of
:mod:`rotorlab.figures.booktables`. A claim's ``note`` says how an ambiguous entry was read or a
sentence made testable (with its tolerance: :data:`LOW_POWER`, :data:`ELLIPSE_POWER`,
:data:`ROUND_RATIO`).

Besides the figures and tables, ``source`` is ``"Figs. 7-8"`` for a claim that compares the two
(the audit shows it with Fig. 8) and ``"Conclusions"`` for the paper's conclusion (1), in
multiples of its first critical speed :data:`FIRST_CRITICAL`. ``inference=True`` marks a claim
that is the book's inference rather than the paper's sentence (F8-gap). :data:`CALIBRATED_ON`
names the figures the book's clearance was fitted on: judged there, they are in-sample.

Examples
--------
>>> from rotorlab import paper
>>> c = paper.claim("F7-doubling")
>>> c.source, c.H, c.low, c.high, c.kinds
('Fig. 7', 0.0, 1050.0, 1150.0, ('multi-period',))
>>> len(paper.claims(source="Table 4"))
38
>>> [c.key for c in paper.CLAIMS if c.inference]
['F8-gap']
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from . import _checks
from .classify import Motion

#: rotorlab words (:func:`paper_word`) that the paper's kinds match.
MATCHES = {
    "period-1": lambda w: w == "period-1",
    "period-2": lambda w: w == "period-2",
    "period-3": lambda w: w == "period-3",
    "multi-period": lambda w: w.startswith("period-") and w != "period-1",
    "quasi-periodic": lambda w: w in (Motion.QUASI_PERIODIC, Motion.CHAOTIC),
    "chaotic": lambda w: w == Motion.CHAOTIC,
}
#: How a claim is tested (see the module docstring).
HOWS = ("region", "mixed", "absent", "peak", "change", "lines", "trend")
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
#: The paper's first critical speed (rad/s, Fig. 7's text), for its statements in multiples of it.
FIRST_CRITICAL = 625.0
#: Fig. 10's "mainly low-frequency": the share of a speed's power at orders up to 1.
LOW_POWER = 0.5
#: Fig. 13's "approximately elliptical": the share of the x and of the y power in the line at f_r.
ELLIPSE_POWER = 0.9
#: Fig. 19's "approximately circular": the least ratio of the orbit's minor to its major axis.
ROUND_RATIO = 0.8
#: The figures whose claims chose the book's calibrated clearance (5 µm): judged in-sample there.
CALIBRATED_ON = frozenset({"Fig. 7"})
#: The parameters the paper sweeps (and ``"H"``).
PARAMETERS = ("speed", "contact_stiffness", "clearance", "n_balls", "H")


@dataclass(frozen=True)
class Claim:
    """One result the paper reports.

    Attributes
    ----------
    key : str
        Short identifier, e.g. ``"F7-doubling"``, ``"T5-H0-p1-1"``.
    source : str
        Where the paper states it: ``"Fig. 7"`` ... ``"Fig. 19"`` or ``"Table 4"`` ... ``"Table 7"``.
    H : float or None
        Load factor; None for a trend over ``H``.
    parameter : str
        The swept parameter, one of :data:`PARAMETERS` (SI units: rad/s, N/m^1.5, m, balls).
    low, high : float or None
        The interval as the book reads it (None: open-ended or the whole sweep).
    kinds : tuple of str
        The paper's kinds of motion (keys of :data:`MATCHES`).
    how : str
        How the claim is tested, one of :data:`HOWS`.
    words : str
        The claim in the book's words.
    printed : tuple of str
        The numbers as the paper prints them, for checking the encoding against its text.
    lines : tuple of float or None
        Sub-synchronous lines in orders of ``f_r`` (Table 4; ``()``: ``f_r`` alone).
    low_closed, high_closed : bool
        Whether the interval's ends belong to it (Table 4 states them).
    also : tuple of str
        Kinds that a mixed claim allows besides ``kinds`` ("accompanied by multiple periods").
    note : str
        How a slip of the paper was read, or how an ambiguous statement was made testable
        (shown beside the paper's words in the audit).
    inference : bool
        True when the claim is the book's inference from the paper, not a sentence of it
        (F8-gap: "not single-periodic between its two single-periodic ranges").
    """

    key: str
    source: str
    H: float
    parameter: str
    low: float
    high: float
    kinds: tuple
    how: str
    words: str
    printed: tuple = ()
    lines: tuple = None
    low_closed: bool = True
    high_closed: bool = True
    also: tuple = ()
    note: str = ""
    inference: bool = False

    def __post_init__(self):
        _checks.choice("how", self.how, HOWS)
        _checks.choice("parameter", self.parameter, PARAMETERS)
        for k in self.kinds + self.also:
            _checks.choice("kind", k, set(MATCHES))


@dataclass(frozen=True)
class Verdict:
    """The outcome of :func:`compare`: ``verdict`` in :data:`VERDICTS`, and one line of reason."""

    claim: Claim
    verdict: str
    reason: str
    found: dict = field(default_factory=dict)


def _region(key, source, H, parameter, low, high, kind, words, printed, **kw):
    return Claim(key, source, H, parameter, None if low is None else float(low),
                 None if high is None else float(high), (kind,) if isinstance(kind, str) else tuple(kind),
                 kw.pop("how", "region"), words, tuple(printed), **kw)


def _trend(key, source, H, parameter, words, printed=(), note=""):
    return Claim(key, source, H, parameter, None, None, (), "trend", words, tuple(printed), note=note)


def _table4():
    # (H, low, high, low closed, high closed, lines besides f_r), as printed in Table 4.
    rows = {
        0.0: [(1000, 1050, 1, 0, ()), (1050, 1250, 1, 0, (0.5,)), (1250, 1350, 1, 0, (0.48, 0.5, 0.56)),
              (1350, 1575, 1, 0, ()), (1575, 1600, 1, 1, (0.33,)), (1600, 1650, 1, 0, (0.48, 0.56)),
              (1650, 1750, 1, 0, ()), (1750, 1775, 1, 0, (0.33,)), (1775, 2000, 1, 1, (0.5,))],
        0.4: [(1000, 1050, 1, 0, ()), (1050, 1200, 1, 0, (0.5,)), (1200, 1275, 1, 0, (0.24, 0.5)),
              (1275, 1350, 1, 1, (0.44, 0.5, 0.57)), (1350, 1450, 0, 0, ()), (1450, 1475, 1, 1, (0.48, 0.5)),
              (1475, 1600, 0, 1, (0.44, 0.62)), (1600, 1725, 0, 0, (0.44, 0.57)), (1725, 2000, 1, 1, (0.5,))],
        1.0: [(1000, 1100, 1, 0, ()), (1100, 1200, 1, 0, (0.5,)), (1200, 1250, 1, 1, (0.23, 0.43)),
              (1250, 1325, 0, 0, ()), (1325, 1425, 1, 0, (0.43, 0.62)), (1425, 1525, 1, 0, ()),
              (1525, 1550, 1, 1, (0.5,)), (1550, 1675, 1, 0, (0.43, 0.62)), (1675, 1800, 1, 1, ()),
              (1800, 2000, 1, 1, (0.5,))],
        1.5: [(1000, 1150, 1, 0, ()), (1150, 1200, 1, 1, (0.5,)), (1200, 1400, 1, 0, ()),
              (1400, 1450, 1, 1, (0.37, 0.63)), (1450, 1550, 1, 0, ()), (1550, 1600, 1, 1, (0.5,)),
              (1600, 1675, 1, 0, ()), (1675, 1700, 1, 1, (0.37, 0.63)), (1700, 1950, 1, 1, ()),
              (1950, 2000, 1, 1, (0.5,))],
    }
    out = []
    for H, bands in rows.items():
        for i, (lo, hi, a, b, lines) in enumerate(bands):
            text = ", ".join(f"{o:g} f_r" for o in lines + (1.0,)).replace("1 f_r", "f_r")
            out.append(Claim(f"T4-H{H:g}-{i + 1}", "Table 4", H, "speed", float(lo), float(hi), (), "lines",
                             f"{text} at {lo}-{hi} rad/s", (str(lo), str(hi)) + tuple(f"{o:g}" for o in lines),
                             lines=lines, low_closed=bool(a), high_closed=bool(b)))
    return out


#: The paper's names of the kinds in its Tables 5-7.
TABLE_NAMES = {"period-1": "single periodic", "period-2": "double periodic", "quasi-periodic": "quasi periodic"}
#: The units the audit shows a swept parameter in: (factor from SI, unit), as the paper's tables use them.
UNITS = {"speed": (1.0, "rad/s"), "contact_stiffness": (1e-9, "10⁹ N/m^1.5"), "clearance": (1e6, "µm"),
         "n_balls": (1.0, "balls"), "H": (1.0, "")}


def _periodic_table(number, parameter, H0, H1, table, unit, printed):
    """Rows of one of Tables 5-7: {H: {kind: [(low, high), ...] or []}}."""
    out = []
    name = UNITS[parameter][1]
    for H, kinds in table.items():
        for kind, spans in kinds.items():
            tag = {"period-1": "p1", "period-2": "p2", "quasi-periodic": "qp"}[kind]
            if not spans:
                out.append(_region(f"T{number}-H{H:g}-{tag}-none", f"Table {number}", H, parameter, None, None, kind,
                                   f"no {TABLE_NAMES[kind]} region", ("None",), how="absent"))
            for i, (lo, hi) in enumerate(spans):
                span = f"{lo * unit:g}" + (f"-{hi * unit:g}" if hi != lo else "")
                out.append(_region(f"T{number}-H{H:g}-{tag}-{i + 1}", f"Table {number}", H, parameter, lo, hi, kind,
                                   f"{TABLE_NAMES[kind]} region {span} {name}", printed[H, kind, i]))
    return out


def _claims():
    c = []
    s = "speed"
    # Fig. 7, H = 0 (the paper's section 4.1).
    c += [
        _region("F7-p1-low", "Fig. 7", 0.0, s, 500, 700, "period-1", "single-periodic at 500-700 rad/s",
                ("500 \\sim 700",)),
        _region("F7-resonance", "Fig. 7", 0.0, s, 625, 625, (), "largest amplitude (first critical speed) "
                "near 625 rad/s", ("625",), how="peak"),
        _region("F7-p1", "Fig. 7", 0.0, s, 700, 1025, "period-1", "single-periodic at 700-1025 rad/s",
                ("700", "1025")),
        _region("F7-doubling", "Fig. 7", 0.0, s, 1050, 1150, "multi-period",
                "multiple-period bifurcation (period doubling) at 1050-1150 rad/s", ("1050", "1150")),
        _region("F7-mixed", "Fig. 7", 0.0, s, 1225, 1800, ("quasi-periodic", "period-1"),
                "mainly quasi-periodic and single-periodic at 1225-1800 rad/s, with multiple periods",
                ("1225 \\sim 1800",), how="mixed", also=("multi-period",)),
        _region("F7-p2-1450", "Fig. 7", 0.0, s, 1450, 1450, "period-2", "period-2 at 1450 rad/s", ("1450",)),
        _region("F7-p3-1800", "Fig. 7", 0.0, s, 1800, 1800, "period-3", "period-3 at 1800 rad/s", ("1800",)),
        _region("F7-p3-above", "Fig. 7", 0.0, s, 1800, None, "period-3", "period-3 above 1800 rad/s",
                ("\\omega > 1800",), low_closed=False),
    ]
    # Fig. 8, H = 0.4.
    c += [
        _region("F8-alternate", "Fig. 8", 0.4, s, 500, 1275, ("period-1", "multi-period"),
                "single- and multi-periodic in turn below 1275 rad/s", ("\\omega < 1275",), how="mixed",
                high_closed=False),
        _region("F8-p1-low", "Fig. 8", 0.4, s, 500, 675, "period-1", "single-periodic at 500-675 rad/s",
                ("500", "675")),
        _region("F8-gap", "Fig. 8", 0.4, s, 675, 825, "period-1",
                "not single-periodic between its two single-periodic ranges (675-825 rad/s)", ("675", "825"),
                how="absent", low_closed=False, high_closed=False, inference=True,
                note="the book's inference from the two single-periodic ranges; the paper does not say it"),
        _region("F8-p1-high", "Fig. 8", 0.4, s, 825, 1025, "period-1", "single-periodic at 825-1025 rad/s",
                ("825", "1025")),
        _region("F8-qp-onset", "Fig. 8", 0.4, s, 1300, 1450, "quasi-periodic",
                "enters quasi-periodic motion at 1300-1450 rad/s", ("1300", "1450")),
        _region("F8-qp", "Fig. 8", 0.4, s, 1450, 1900, "quasi-periodic", "quasi-periodic at 1450-1900 rad/s",
                ("1450 \\sim 1900",)),
        _region("F8-bifurcation", "Fig. 8", 0.4, s, 1850, 1850, (), "a bifurcation at 1850 rad/s", ("1850",),
                how="change"),
        _region("F8-p2", "Fig. 8", 0.4, s, 1925, 2000, "period-2", "period-2 after 1925 rad/s, up to 2000",
                ("1925",), high_closed=False),
        _region("F8-p1-2000", "Fig. 8", 0.4, s, 2000, 2000, "period-1", "about single-periodic at 2000 rad/s",
                ("2000",)),
        _region("F8-qp-above", "Fig. 8", 0.4, s, 2250, None, "quasi-periodic", "quasi-periodic above 2250 rad/s",
                ("\\omega > 2250",), low_closed=False),
        _trend("F8-stable-high", "Figs. 7-8", 0.4, s, "with the maneuver the rotor is relatively stable at high "
               "speed, with a small amplitude (Fig. 8 against Fig. 7)", ("relatively stable at high speed",
                                                                        "small amplitude"),
               note=f"high speed read as above {3 * FIRST_CRITICAL:g} rad/s (three times the paper's first critical "
                    "speed); stable: more periodic speeds with the maneuver; small: a smaller orbit at 90 % of them"),
    ]
    # Figs. 9 and 10, trends over H = 0, 0.4, 1, 1.5 at 1000-2000 rad/s (section 4.2).
    c += [
        _trend("F9-amplitude", "Fig. 9", None, s, "the amplitude becomes smaller as H grows"),
        _trend("F9-stable", "Fig. 9", None, s, "the motion becomes more stable as H grows"),
        _trend("F9-qp-onset", "Fig. 9", None, s, "the quasi-periodic bifurcation point moves to higher speeds",
               note="the first speed with a band (quasi-periodic or chaotic), not any line besides 1/2: a period-3 "
                    "(1/3) line is no onset"),
        _trend("F9-qp-share", "Fig. 9", None, s, "the share of quasi-periodic speeds in 1000-2000 rad/s falls"),
        _trend("F9-p1-share", "Fig. 9", None, s, "the share of single-periodic speeds rises"),
        _trend("F9-H0-mostly-qp", "Fig. 9", 0.0, s, "without a maneuver the motion is mostly quasi-periodic"),
        _trend("F9-H15-mostly-p1", "Fig. 9", 1.5, s, "at H = 1.5 the motion is mostly single-periodic", ("1.5",)),
        _trend("F9-resonance", "Fig. 9", None, s, "the primary resonance moves to a higher speed",
               note="the largest orbit below 1000 rad/s at H = 0, 0.4, 1, 1.5; a rise within one grid step is no rise"),
        _trend("F10-lines-H0", "Fig. 10", 0.0, s, "at H = 0 lines at 0.33, 0.48, 0.5 and 0.56 f_r",
               ("0.33f_r", "0.48f_r", "0.5f_r", "0.56f_r")),
        _trend("F10-half", "Fig. 10", 0.0, s, "at H = 0, a 1/2 sub-harmonic line at twice the first critical speed",
               ("\\omega = 2\\omega_c", "1/2 subharmonic vibration"),
               note=f"a point claim at 2 × {FIRST_CRITICAL:g} = {2 * FIRST_CRITICAL:g} rad/s: a sub-harmonic line "
                    "within the line tolerance of 0.5"),
        _trend("F10-low-content", "Fig. 10", None, s, "the low-frequency content falls as H grows"),
        _trend("F9-multi-share", "Fig. 9", None, s, "the share of multi-periodic speeds rises as H grows",
               ("the proportion of single-periodic motion and multi-periodic motion increased",),
               note="counted like the single-periodic share: an undecided speed counts against the claim"),
        _trend("F10-mainly-low", "Fig. 10", None, s, "the whole system is mainly low-frequency vibration",
               ("mainly low-frequency vibration",),
               note=f"low: at or below f_r; a speed is mainly low-frequency when at least {LOW_POWER:.0%} of its "
                    "x power (the mean left out) lies at orders up to 1"),
        _trend("F10-freq-rises", "Fig. 10", None, s, "the overall frequency of the system rises as H grows",
               ("the overall system frequency will increase",),
               note="overall frequency: the power-weighted mean order of the x spectrum, its median over the speeds"),
    ]
    c += _table4()
    # Tables 5-7 and the text of Figs. 11-19 (sections 4.3-4.5).
    k = "contact_stiffness"
    c += _periodic_table(5, k, 0.0, 1.0, {
        0.0: {"period-1": [(0.1e9, 0.5e9), (1.8e9, 2.6e9), (3e9, 4.3e9)], "period-2": [(1e9, 1.1e9), (2.7e9, 2.9e9)],
              "quasi-periodic": [(0.6e9, 0.9e9), (1.2e9, 1.7e9), (4.4e9, 8e9)]},
        1.0: {"period-1": [(0.1e9, 0.4e9), (1.6e9, 4e9)], "period-2": [(0.5e9, 1.5e9)],
              "quasi-periodic": [(4.1e9, 8e9)]}}, 1e-9, {
        (0.0, "period-1", 0): ("[0.1e9,0.5e9]",), (0.0, "period-1", 1): ("[1.8e9,2.6e9]",),
        (0.0, "period-1", 2): ("[3e9,4.3e9]",), (0.0, "period-2", 0): ("[1e9,1.1e9]",),
        (0.0, "period-2", 1): ("[2.7e9,2.9e9]",), (0.0, "quasi-periodic", 0): ("[0.6e9,0.9e9]",),
        (0.0, "quasi-periodic", 1): ("[1.09,1.7e9]", "[1.e9,1.7e9]"), (0.0, "quasi-periodic", 2): ("[4.4e9,8e9]",),
        (1.0, "period-1", 0): ("[0.1e9,0.4e9]",), (1.0, "period-1", 1): ("[1.6e9,4e9]",),
        (1.0, "period-2", 0): ("[0.5e9,1.5e9]",), (1.0, "quasi-periodic", 0): ("[4.1e9,8e9]",)})
    c = [x if x.key != "T5-H0-qp-2" else Claim(**{**x.__dict__, "low": 1.2e9, "note":
         "printed [1.09, 1.7e9] in the text and [1.e9, 1.7e9] in the table; read as [1.2, 1.7]·10⁹ N/m^1.5, "
         "the value after the double periodic region ending at 1.1·10⁹"}) for x in c]
    c += [
        _trend("F11-p1-grows", "Fig. 11", 1.0, k, "the maneuver enlarges the single-periodic region"),
        _trend("F11-qp-shrinks", "Fig. 11", 1.0, k, "the maneuver shrinks the quasi-periodic region"),
        _trend("F11-complex", "Fig. 11", 0.0, k, "the response grows more complex as K_b grows"),
        _region("F11-chaotic", "Fig. 11", 0.0, k, 4.4e9, 8e9, "chaotic", "chaotic motion at large stiffness, "
                "4.4-8 10⁹ N/m^1.5", ("when the bearing stiffness is large, the system shows chaotic motion",),
                note="large read as Table 5's last quasi periodic region at H = 0, [4.4e9, 8e9]; chaotic as "
                     "rotorlab's chaotic (a positive Lyapunov exponent)"),
        _trend("F11-x-falls-p1", "Fig. 11", 1.0, k, "with the maneuver the displacement falls as K_b grows, in the "
               "single periodic region", ("decreases with the increase of bearing stiffness in the single periodic "
                                          "region",),
               note="displacement: the orbit radius of disc 1; judged on neighbouring grid values both period-1"),
        _trend("F12-fewer-lines", "Fig. 12", 1.0, k, "fewer frequency-division components with the maneuver",
               note="frequency-division components: sub-harmonic lines (not f_r, its harmonics or VC lines)"),
        _trend("F13-x-smaller", "Fig. 13", 1.0, k, "the x excursion of the orbit is smaller with the maneuver",
               note="x displacement: the RMS of disc 1's x motion (its spectrum, the mean left out), value by value"),
        _trend("F13-elliptical", "Fig. 13", 1.0, k, "with the maneuver the orbit is approximately elliptical",
               ("approximately elliptical",),
               note=f"an orbit is an ellipse when its x and y motions are each one line at f_r: here at least "
                    f"{ELLIPSE_POWER:.0%} of each one's power"),
    ]
    d = "clearance"
    c += _periodic_table(6, d, 0.0, 2.0, {
        0.0: {"period-1": [(0.0, 0.3e-6), (2.1e-6, 3.6e-6)], "period-2": [(0.6e-6, 1.8e-6)],
              "quasi-periodic": [(3.9e-6, 2e-5)]},
        2.0: {"period-1": [(0.0, 1.17e-5)], "period-2": [], "quasi-periodic": [(1.5e-5, 2e-5)]}}, 1e6, {
        (0.0, "period-1", 0): ("[0,0.3e-5]",), (0.0, "period-1", 1): ("[0.21e-5,0.36e-5]",),
        (0.0, "period-2", 0): ("[0.06e-5,0.18e-5]",), (0.0, "quasi-periodic", 0): ("[0.39e-5,2e-5]",),
        (2.0, "period-1", 0): ("[0,1.17e-5]",), (2.0, "quasi-periodic", 0): ("[1.5e-5,2e-5]",)})
    c = [x if x.key != "T6-H0-p1-1" else Claim(**{**x.__dict__, "note":
         "printed [0, 0.3e-5] m = 0-3 µm, which contains the double periodic region 0.6-1.8 µm; read as 0-0.3 µm "
         "([0, 0.03e-5], a dropped zero)"})
         for x in c]
    c += [
        _trend("F14-p1-grows", "Fig. 14", 2.0, d, "the maneuver enlarges the single-periodic region"),
        _trend("F14-qp-shrinks", "Fig. 14", 2.0, d, "the maneuver shrinks the quasi-periodic region"),
        _trend("F14-fewer-types", "Fig. 14", 2.0, d, "the maneuver reduces the bifurcation types (Table 6)",
               ("effectively reducing the bifurcation type",),
               note="types: period-1, a period of two or more, a band; one counts when it fills two neighbouring "
                    "grid values"),
        _trend("F15-fewer-lines", "Fig. 15", 2.0, d, "more frequency components without the maneuver",
               note="frequency components: sub-harmonic lines (not f_r, its harmonics or VC lines)"),
        _trend("F15-complex", "Fig. 15", 0.0, d, "the response grows more complex as the clearance grows"),
        _trend("F16-orbit-smaller", "Fig. 16", 2.0, d, "the orbit with the maneuver is always the smaller"),
        _trend("F16-p1-to-qp", "Fig. 16", None, d, "as the clearance grows the motion goes from single periodic to "
               "quasi periodic", ("changes from single periodic to quasi periodic",),
               note="at each load: mostly period-1 in the lowest quarter of the clearances, mostly a band in the "
                    "highest"),
    ]
    n = "n_balls"
    c += _periodic_table(7, n, 0.0, 1.5, {
        0.0: {"period-1": [(5, 5), (13, 30)], "period-2": [], "quasi-periodic": [(4, 4), (6, 12)]},
        1.5: {"period-1": [(7, 10), (15, 30)], "period-2": [(10, 14)], "quasi-periodic": [(4, 5)]}}, 1.0, {
        (0.0, "period-1", 0): ("[5]",), (0.0, "period-1", 1): ("[13,30]",), (0.0, "quasi-periodic", 0): ("[4]",),
        (0.0, "quasi-periodic", 1): ("[6, 12]",), (1.5, "period-1", 0): ("[7, 10]",),
        (1.5, "period-1", 1): ("[15, 30]",), (1.5, "period-2", 0): ("[10, 14]",),
        (1.5, "quasi-periodic", 0): ("[4, 5]",)})
    c += [
        _trend("F17-p1-grows", "Fig. 17", 1.5, n, "the maneuver enlarges the single-periodic region"),
        _region("F17-simpler", "Fig. 17", 0.0, n, 15, 30, "period-1", "single periodic with many balls, 15-30",
                ("when the number of balls is taken at a larger value",),
                note="many read as 15-30, where both rows of Table 7 say single periodic"),
        _region("F17-simpler-H1.5", "Fig. 17", 1.5, n, 15, 30, "period-1",
                "single periodic with many balls, 15-30", ("when the number of balls is taken at a larger value",),
                note="many read as 15-30, where both rows of Table 7 say single periodic"),
        _trend("F18-lines", "Fig. 18", None, n, "few balls give more frequency-division components",
               ("when the number of balls is small, the system has more frequency division components",),
               note="frequency-division components: sub-harmonic lines (not f_r, its harmonics or VC lines), per "
                    "value; few: the lower half of the range, against the upper half, at each load"),
        _trend("F19-y-smaller", "Fig. 19", 1.5, n, "the y excursion is smaller with the maneuver",
               note="y displacement: the RMS of disc 1's y motion (its spectrum, the mean left out), value by value"),
        _trend("F19-round", "Fig. 19", None, n, "the orbit is nearly circular with many balls",
               ("approximately circular when the number of balls is larger",),
               note=f"round: the minor axis of the orbit (its principal axes) at least {ROUND_RATIO:g} of the major, "
                    "in runs at 20, 25 and 30 balls, both loads"),
        _trend("F19-regular", "Fig. 19", 1.5, n, "the maneuver makes the orbit more regular",
               ("the maneuver load makes the axis motion trajectory more regular",),
               note="regular: a periodic motion (period-p or a VC torus); more of them with the maneuver"),
    ]
    # Conclusion (1): the maneuver flight at H = 0.4 (Fig. 8), from the first critical speed to three times it.
    wc = FIRST_CRITICAL
    c += [
        _region("C1-periodic", "Conclusions", 0.4, s, wc, 2 * wc, ("period-1", "multi-period"),
                f"only single- and multi-periodic motion between ω_c and 2ω_c ({wc:g}-{2 * wc:g} rad/s)",
                ("between one critical speed and two times critical speed", "only single-periodic motion and "
                 "multi-periodic motion"), note=f"ω_c = {wc:g} rad/s (Fig. 7); the maneuver flight read as Fig. 8's "
                                                "H = 0.4"),
        _region("C1-rich", "Conclusions", 0.4, s, 2 * wc, 3 * wc, ("period-1", "multi-period", "quasi-periodic"),
                f"single-, multi- and quasi-periodic motion between 2ω_c and 3ω_c ({2 * wc:g}-{3 * wc:g} rad/s)",
                ("between two times critical speed and three times critical speed",), how="mixed",
                note=f"ω_c = {wc:g} rad/s (Fig. 7); the maneuver flight read as Fig. 8's H = 0.4"),
    ]
    return tuple(c)


#: Every claim of the text about Figs. 7-19 and every row of Tables 4-7.
CLAIMS = _claims()

#: The tables that report regions one grid value wide (Table 7's "[4]" and "[5]"): in their
#: absent claims, one value of the kind is a region (see the module docstring).
ONE_VALUE_SOURCES = frozenset(c.source for c in CLAIMS if c.source.startswith("Table") and c.how == "region"
                              and c.low is not None and c.low == c.high)

#: The paper's figures and tables that report no result to reproduce, and what they are.
SCHEMATICS = {
    "Fig. 1": "schematic of the ball bearing",
    "Fig. 2": "schematic of a shaft element and its coordinates",
    "Fig. 3": "schematic of the rotor-bearing system",
    "Fig. 6": "flow chart of the simulation",
    "Table 1": "parameters of the modal comparison (input)",
    "Table 3": "parameters of the nonlinear studies (input)",
}


def claims(source: str = None, H: float = None, how: str = None) -> list:
    """The claims of one figure or table (``"Fig. 7"``, ``"Table 5"``), one load factor, one test."""
    return [c for c in CLAIMS if (source is None or c.source == source) and (H is None or c.H == H)
            and (how is None or c.how == how)]


def claim(key: str) -> Claim:
    """The claim with this key."""
    for c in CLAIMS:
        if c.key == key:
            return c
    raise ValueError(f"key must be one of the keys of rotorlab.paper.CLAIMS, got {key!r}")


def paper_word(motion) -> str:
    """A rotorlab :class:`~rotorlab.classify.MotionClass` in the paper's vocabulary.

    A periodic motion or a VC torus of ``p`` branches is ``"period-p"``; other kinds keep their name.

    >>> from rotorlab import MotionClass
    >>> paper_word(MotionClass("vc-quasi-periodic", period=2)), paper_word(MotionClass("chaotic"))
    ('period-2', 'chaotic')
    """
    if motion.kind in (Motion.PERIODIC, Motion.VC_QUASI_PERIODIC):
        return f"period-{motion.period or 1}"
    return str(motion.kind)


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


def change_class(word: str):
    """The class of one of the paper's words for a change claim, or None if it takes part in none.

    ``"period-1"``; ``"multi-period"`` for a period of two or more; ``"band"`` for
    quasi-periodic and chaotic motion, which a diagram cannot tell apart; None for
    everything else (``indeterminate``, ``unsettled``).

    >>> [change_class(w) for w in ("period-1", "period-3", "chaotic", "quasi-periodic", "indeterminate")]
    ['period-1', 'multi-period', 'band', 'band', None]
    """
    if word == "period-1":
        return "period-1"
    if MATCHES["multi-period"](word):
        return "multi-period"
    if MATCHES["quasi-periodic"](word):
        return "band"
    return None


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
        Not a trend claim, and not its key (use :func:`claim`).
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


# --- trend claims: checks across sweeps ------------------------------------------------------------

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
    region claim's core (:data:`AGREE_SHARE`, :data:`PARTLY_SHARE`). Returns a :class:`Verdict`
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
