"""The paper's reported results as data: every claim of its text about Figs. 7-19 and every row of its Tables 4-7.

The source paper (Mechanics of Solids 58(2), 2023; the book's ``maneuver2023``) reports its
nonlinear studies in words and in four tables. :data:`CLAIMS` holds each of them as a
:class:`Claim`: where it is made (figure or table), the load factor ``H``, the swept parameter
and its interval, the kind of motion in the paper's words, and the spectral lines. The rule
that compares a claim with a sweep is :mod:`rotorlab.paper_rule`; the checks of the trend claims
are :mod:`rotorlab.paper_trends`; :mod:`rotorlab.paper` gathers all three.

**The paper's words.** A rotorlab class is read as the paper would draw it
(:func:`paper_word`): a periodic motion or a VC torus (the rotor locked to its rotation and to
its bearings' varying compliance) of ``p`` branches is the paper's ``period-p``, because at the
scale of a diagram a VC torus is a point. The paper's ``quasi-periodic`` is a band of points in
a bifurcation diagram; its own text calls the same large-stiffness region chaotic (Fig. 11)
that its Table 5 calls quasi-periodic, so it matches rotorlab's ``quasi-periodic`` and
``chaotic`` (:data:`MATCHES`). ``multi-period`` (the paper's "multiple period") is any period of
two or more. Everything else (``indeterminate``, a run that has not settled) matches nothing.
A change of motion counts only between the three classes a diagram tells apart
(:func:`change_class`).

A claim's ``note`` says how an ambiguous entry was read or a sentence made testable (with its
tolerance: :data:`LOW_POWER`, :data:`ELLIPSE_POWER`, :data:`ROUND_RATIO`). Besides the figures
and tables, ``source`` is ``"Figs. 7-8"`` for a claim that compares the two (the audit shows it
with Fig. 8) and ``"Conclusions"`` for the paper's conclusion (1), in multiples of its first
critical speed :data:`FIRST_CRITICAL`. ``inference=True`` marks a claim that is the book's
inference rather than the paper's sentence (F8-gap). :data:`CALIBRATED_ON` names the figures the
book's clearance was fitted on: judged there, they are in-sample.

Examples
--------
>>> from rotorlab import paper_claims
>>> c = paper_claims.claim("F7-doubling")
>>> c.source, c.H, c.low, c.high, c.kinds
('Fig. 7', 0.0, 1050.0, 1150.0, ('multi-period',))
>>> len(paper_claims.claims(source="Table 4"))
38
>>> [c.key for c in paper_claims.CLAIMS if c.inference]
['F8-gap']
"""
from __future__ import annotations

from dataclasses import dataclass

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

