"""The tables, claim checks and figure helpers of the book's study chapters, in one place.

The study chapters (Studies 1-5) and the reproducibility audit share them, so that one
rule decides a verdict wherever the book prints it. The sweeps are defined in
:mod:`rotorlab.figures.study_sweeps` (imported here, so that a chapter calls ``bt.study1_sweeps()``),
and the audit's verdicts are judged in :mod:`rotorlab.figures.audit_tables`.

Every function returns data or Markdown text; the verdicts come from
:func:`rotorlab.paper_rule.compare` (claims on one sweep) or from the trend checks below (claims
across sweeps). This module sits on top of the package: nothing in rotorlab imports it.

Examples
--------
>>> print(tab_set([("A", "one"), ("B", "two")]).splitlines()[0])
::::{tab-set}
>>> describe("vc-quasi-periodic, period-2")
'locked to the rotation and the ball passes, on two branches (VC torus; the paper would draw period-2)'
"""
from __future__ import annotations

import inspect
from collections import Counter

import numpy as np

from .. import paper
from ..bearing import BallBearing, hertz_ball_loads
from ..cache import cached
from ..classify import Motion
from ..classify_rotor import classify_response
from ..paper import paper_word
from ..presets import paper_rotor
from ..simulate import simulate
from ..spectrum import orbit
from .plotting_nonlinear import KIND_COLORS, KIND_MARKERS

# the sweeps the chapters read, defined in study_sweeps; the chapters reach them as bt.<name>
from .study_sweeps import (RESONANCE_LOADS, RESONANCE_SPEEDS, ROUND_BALLS, SMALL, STATED, STATED_STUDIES,  # noqa: F401
                           STUDIES, STUDY1_LOADS, STUDY1_SPEEDS, STUDY1_SWEEP, STUDY2_LOADS, STUDY2_LYAPUNOV,
                           STUDY2_SPEEDS, STUDY2_SWEEP, STUDY3_ALT_SPEED, STUDY3_SPEED, STUDY3_SWEEP,
                           SWEEP_FAMILIES, audit_sweeps, longer_runs, resonance_sweeps, round_orbit_runs,
                           study1_sweep, study1_sweeps, study2_sweeps, study3_stated_sweeps, study3_sweeps,
                           study5_extra_sweeps, sweep_costs)

#: Columns of the kind-count tables, in the paper's words; other kinds get their own column.
COLUMNS = ("period-1", "period-2", "other periodic", Motion.QUASI_PERIODIC.value, Motion.CHAOTIC.value,
           Motion.INDETERMINATE.value)
#: How the book prints a swept parameter: (factor from SI, unit).
SCALES = {"speed": (1.0, "rad/s"), "contact_stiffness": (1e-9, "10⁹ N/m$^{1.5}$"), "clearance": (1e6, "µm"),
          "n_balls": (1.0, ""), "H": (1.0, "")}


def transmitted_loads(rotor, speed: float, *, H: float = 0.0, revolutions: int = 300, discard: int = 200,
                      cache: bool = True) -> list:
    """The ball forces on the shaft at each ball bearing over the kept revolutions of a run (N).

    One ``(n_t, 2)`` array ``(F_x, F_y)`` per bearing of ``rotor.ball_bearings``: the sum over the
    balls of the Hertz loads (:func:`rotorlab.bearing.hertz_ball_loads`) at the journal's displacement
    relative to its ring, each along its ball's angle, with the sign of a force on the shaft
    (upwards when the shaft rests on its bottom balls). Study 1 reads from it the static load (the
    mean) and the rotating part (the largest excursion from it) that each bearing passes on. The
    forces are kept in the cache (namespace ``"transmitted-loads"``; ``cache=False`` computes them
    afresh), under a key that covers the run and the code of this computation.

    Examples
    --------
    >>> rotor = paper_rotor("table3", clearance=SMALL)
    >>> f1, f2 = transmitted_loads(rotor, 400.0)
    >>> f1.shape[1], bool(f1[:, 1].mean() > 0 and f2[:, 1].mean() > 0)     # both bearings carry the rotor
    (2, True)
    """
    n = len(rotor.ball_bearings)
    inputs = {"f": transmitted_loads, "code": inspect.getsource(_transmitted_loads), "rotor": rotor,
              "speed": float(speed), "H": float(H), "revolutions": int(revolutions), "discard": int(discard)}
    forces = cached("transmitted-loads", inputs, lambda: {f"bearing{k}": f for k, f in enumerate(
        _transmitted_loads(rotor, speed, H, revolutions, discard), 1)},
        expect={f"bearing{k}": (None, 2) for k in range(1, n + 1)}, enabled=cache)
    return [forces[f"bearing{k}"] for k in range(1, n + 1)]


def _transmitted_loads(rotor, speed, H, revolutions, discard):
    record = [name for k in range(1, len(rotor.ball_bearings) + 1) for name in (f"bearing{k}", f"ring{k}")]
    resp = simulate(rotor, speed, H=H, revolutions=revolutions, discard=discard, record=record)
    forces = []
    for k, b in enumerate(rotor.ball_bearings, 1):
        x = resp.displacement(f"bearing{k}", "x") - resp.displacement(f"ring{k}", "x")
        y = resp.displacement(f"bearing{k}", "y") - resp.displacement(f"ring{k}", "y")
        theta = np.array(b.ball_angles(resp.t, speed)).T                 # (n_t, n_balls)
        load = hertz_ball_loads(x[:, None], y[:, None], theta, b.contact_stiffness, b.clearance)
        forces.append(-np.stack([(load * np.cos(theta)).sum(1), (load * np.sin(theta)).sum(1)], 1))
    return forces


# --- Markdown building blocks --------------------------------------------------------------------

def tab_set(items) -> str:
    """A MyST tab set from ``(title, markdown)`` pairs (the page parses printed Markdown as MyST)."""
    out = ["::::{tab-set}"]
    for title, text in items:
        out += [f":::{{tab-item}} {title}", "", text, "", ":::"]
    return "\n".join(out + ["::::"])


def markdown_table(header, rows) -> str:
    """A Markdown table from a header tuple and rows of cells."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def fmt_value(parameter: str, value: float) -> str:
    """A swept value in the book's units, without the unit: ``"0.5"`` (10⁹ N/m^1.5), ``"5"`` (µm), ``"9"``.

    Grid values print exactly (``"6.25"``, ``"8.125"``), not rounded to a few digits; the rounding to
    six decimals only strips the float noise of the scaling.
    """
    scale = SCALES[parameter][0]
    return f"{scale * value:.0f}" if parameter in ("n_balls", "speed") else f"{round(scale * value, 6):g}"


def show_value(parameter: str, value: float) -> str:
    """A swept value with its unit, for titles: ``"0.5·10⁹ N/m$^{1.5}$"``, ``"5 µm"``, ``"9"``."""
    unit = SCALES[parameter][1]
    sep = "·" if unit.startswith("10") else " "
    return fmt_value(parameter, value) + (f"{sep}{unit}" if unit else "")


# --- kinds of motion, in words -----------------------------------------------------------------

_DESCRIPTIONS = {
    Motion.VC_QUASI_PERIODIC: "locked to the rotation and the ball passes (VC torus; the paper would draw period-1)",
    Motion.QUASI_PERIODIC: "quasi-periodic: a frequency of the rotor's own beside the forcing",
    Motion.CHAOTIC: "chaotic: irregular, a broad spectrum",
    Motion.INDETERMINATE: "undecided: the tests disagree",
    Motion.UNSETTLED: "unsettled: still changing at the end of the longest run (no steady state yet)",
}


def describe(label: str) -> str:
    """A rotorlab motion label in words a student understands."""
    if label.startswith("vc-quasi-periodic, period-"):
        n = int(label.rsplit("-", 1)[1])
        branches = {2: "two", 3: "three"}.get(n, str(n))
        return (f"locked to the rotation and the ball passes, on {branches} branches "
                f"(VC torus; the paper would draw period-{n})")
    if label.startswith("period-"):
        n = int(label.split("-")[1])
        return "periodic: repeats every revolution" if n == 1 else f"periodic: repeats every {n} revolutions"
    return _DESCRIPTIONS.get(label, label.replace("-", " "))


def _lines_text(orders, kind) -> str:
    sub = [o for o in orders if o != 1.0]
    if sub:
        return "$f_r$ and " + ", ".join(f"{o:g}" for o in sub) + " $f_r$"
    return {Motion.CHAOTIC: "$f_r$ above a broad, low spectrum",
            Motion.QUASI_PERIODIC: "$f_r$; the rotor's own lines stay below the level"}.get(kind, "$f_r$ only")


def region_markdown(bif, threshold: float = 0.1) -> str:
    """A sweep's region table in words: interval, values, the motion, and its spectral lines.

    The lines are those above ``threshold`` of the largest at most values of the interval
    (:meth:`rotorlab.sweeps.Bifurcation.regions`).
    """
    scale, unit = SCALES[bif.parameter]
    rows = []
    table = bif.regions(threshold=threshold)
    for r in table.rows:
        span = fmt_value(bif.parameter, r.start) if r.start == r.stop else \
            f"{fmt_value(bif.parameter, r.start)}-{fmt_value(bif.parameter, r.stop)}"
        rows.append((span, r.n_values, describe(r.label), _lines_text(r.orders, r.kind)))
    name = bif.parameter.replace("_", " ")
    note = table.settling_note() if getattr(table, "values", 0) else ""
    return markdown_table((f"{name}" + (f" ({unit})" if unit else ""), "values", "motion",
                           f"lines above {100 * threshold:.0f} % of the largest"), rows) + (f"\n\n{note}" if note else "")


def kind_counts(bif) -> dict:
    """Values of each kind in the paper's words (:data:`COLUMNS`, and any further kind found)."""
    words = Counter(paper_word(m) for m in bif.motion)
    out = {c: 0 for c in COLUMNS}
    for w, n in words.items():
        if w in out:
            out[w] += n
        elif w.startswith("period-"):
            out["other periodic"] += n
        else:
            out[w] = out.get(w, 0) + n
    return out


def kind_count_table(bifs: dict, header: tuple) -> str:
    """One row per sweep: its key cells (``header``) and the counts of :func:`kind_counts`."""
    counts = {key: kind_counts(b) for key, b in bifs.items()}
    columns = list(COLUMNS) + sorted({c for n in counts.values() for c in n} - set(COLUMNS))
    rows = [tuple(key if isinstance(key, tuple) else (key,)) + tuple(n.get(c, 0) for c in columns)
            for key, n in counts.items()]
    if all(hasattr(b, "settling_counts") for b in bifs.values()):
        # values that had not settled after the first run and ran longer (rotorlab.bifurcation)
        rows = [row + (b.settling_counts()["extended"],) for row, b in zip(rows, bifs.values())]
        columns.append("ran longer")
    return markdown_table(tuple(header) + tuple(columns), rows)


# --- claims on one sweep -------------------------------------------------------------------------

def claims_table(claims, columns: dict) -> tuple:
    """Compare claims with sweeps: ``columns`` maps a column title to ``{H: Bifurcation}``.

    Returns ``(markdown, verdicts)`` with ``verdicts[title, claim.key]`` a
    :class:`rotorlab.paper_rule.Verdict`. A claim whose ``H`` a column lacks is skipped there.
    """
    verdicts, rows = {}, []
    for c in claims:
        cells = [c.source, "" if c.H is None else f"{c.H:g}", c.words]
        for title, bifs in columns.items():
            if c.H not in bifs:
                cells += ["", ""]
                continue
            v = paper.compare(bifs[c.H], c, scale=SCALES[c.parameter][0])
            verdicts[title, c.key] = v
            cells += [v.reason, f"**{v.verdict}**"]
        rows.append(cells)
    header = ["", "$H$", "the paper"]
    for title in columns:
        header += [f"{title}: what rotorlab finds", "verdict"]
    return markdown_table(header, rows), verdicts


def tallies(verdicts: dict) -> dict:
    """``{column title: {verdict: n}}`` of :func:`claims_table`'s verdicts, every one of
    :data:`rotorlab.paper_rule.VERDICTS` (``"under-resolved"`` included) counted, zeros too."""
    out = {}
    for (title, _), v in verdicts.items():
        out.setdefault(title, dict.fromkeys(paper.VERDICTS, 0))[v.verdict] += 1
    return out


def primary_resonance(bif, below: float = 1000.0) -> float:
    """Speed (rad/s) of the largest orbit of disc 1 below ``below``."""
    low = bif.values < below
    return float(bif.values[low][np.argmax(bif.radius["disc1"][low])])


def intervals_text(bif, kind: str) -> str:
    """rotorlab's intervals of one of the paper's kinds, in the book's units (``"0.1-0.5, 3"``)."""
    match = paper.MATCHES[kind]
    hits = [match(paper_word(m)) for m in bif.motion]
    runs, start = [], None
    for i, h in enumerate(hits + [False]):
        if h and start is None:
            start = i
        if not h and start is not None:
            a, b = bif.values[start], bif.values[i - 1]
            runs.append(fmt_value(bif.parameter, a) if a == b else
                        f"{fmt_value(bif.parameter, a)}-{fmt_value(bif.parameter, b)}")
            start = None
    return ", ".join(runs) or "none"


def side_by_side(name: str, bifs: dict, speed: float = STUDY3_SPEED) -> str:
    """The paper's intervals of Table 5, 6 or 7 beside rotorlab's, per load factor and kind."""
    study = STUDIES[name]
    rows = []
    for H in study["loads"]:
        for kind in ("period-1", "period-2", "quasi-periodic"):
            mine = [c for c in paper.claims(source=f"Table {study['table']}", H=H) if c.kinds == (kind,)]
            spans = [fmt_value(name, c.low) if c.low == c.high else
                     f"{fmt_value(name, c.low)}-{fmt_value(name, c.high)}" for c in mine if c.how == "region"]
            rows.append((f"{H:g}", kind, ", ".join(spans) or "none", intervals_text(bifs[H], kind)))
    unit = SCALES[name][1]
    return markdown_table(("$H$", "kind", f"the paper (Table {study['table']}{', ' + unit if unit else ''})",
                           f"rotorlab at {speed:.0f} rad/s"), rows)


def onset(bif, kinds, allow: int = 1) -> float:
    """The smallest value from which every larger value but at most ``allow`` matches one of the paper's ``kinds``.

    ``kinds="non-periodic"`` matches every class that is not a period-p motion or VC torus
    (``indeterminate`` included). Returns ``None`` when no such value exists.
    """
    if isinstance(kinds, str) and kinds == "non-periodic":
        ok = np.array([not paper_word(m).startswith("period-") for m in bif.motion])
    else:
        ok = np.array([any(paper.MATCHES[k](paper_word(m)) for k in kinds) for m in bif.motion])
    for i, v in enumerate(bif.values):
        if ok[i] and np.sum(~ok[i:]) <= allow:
            return float(v)
    return None


# --- trend claims across sweeps ----------------------------------------------------------------

def trend(values, rising: bool = False) -> str:
    """A claimed fall (rise): agrees if at every step, partly if only from first to last."""
    v = np.asarray(values, dtype=float) * (-1 if rising else 1)
    if np.all(np.diff(v) <= 0) and v[-1] < v[0]:
        return "agrees"
    return "partly" if v[-1] < v[0] else "disagrees"


def count_trend(low, high, rising: bool = False) -> str:
    """:func:`trend` of counts known only between ``low`` and ``high``, in the worst case."""
    lo, hi = (np.asarray(high), np.asarray(low)) if rising else (np.asarray(low), np.asarray(high))
    sign = -1 if rising else 1
    ends = sign * hi[-1] < sign * lo[0]
    steps = all(sign * h <= sign * l for l, h in zip(lo[:-1], hi[1:]))
    return "agrees" if ends and steps else "partly" if ends else "disagrees"


def poincare_spread(bif, part: str = "disc1") -> np.ndarray:
    """Largest distance (m) of a strobe point from the centroid of its value's points."""
    px, py = bif.points[part]["x"], bif.points[part]["y"]
    return np.max(np.hypot(px - px.mean(axis=1, keepdims=True), py - py.mean(axis=1, keepdims=True)), axis=1)


def subsync_share(bif, part: str = "disc1") -> float:
    """Share of the power of ``part`` x (DC excluded) in orders 0.05-0.95, averaged over the values."""
    o, A = bif.orders, bif.spectra[part]["x"]
    return float(np.mean((A[:, (o > 0.05) & (o < 0.95)] ** 2).sum(axis=1) / (A[:, o > 0.05] ** 2).sum(axis=1)))


def _numbers(values, f):
    return " → ".join(f.format(v) for v in values)


#: The labels Study 2 gives the claims of Figs. 9 and 10.
FIG9_LABELS = {"F9-amplitude": "A1", "F9-stable": "A2", "F9-qp-onset": "A3", "F9-qp-share": "A4",
               "F9-p1-share": "A5", "F9-H0-mostly-qp": "A6", "F9-H15-mostly-p1": "A7", "F9-resonance": "A8",
               "F10-lines-H0": "B1", "F10-half": "B2", "F10-low-content": "B3", "F9-multi-share": "A9",
               "F10-mainly-low": "B4", "F10-freq-rises": "B5"}


def load_factor_claims(bifs: dict) -> list:
    """The claims of Figs. 9 and 10 on sweeps ``{H: Bifurcation}`` over the speed (H ascending).

    Returns rows ``(claim key, what rotorlab finds, verdict)``. A trend agrees when the number
    moves the claimed way at every step of ``H``, partly when only from the first to the last;
    "mostly" means more than half the speeds; an indeterminate (or unsettled) speed counts
    against the claim (the worst case).
    """
    loads = sorted(bifs)
    n = len(bifs[loads[0]].values)
    counts = [kind_counts(bifs[H]) for H in loads]
    band = [c[Motion.QUASI_PERIODIC] + c[Motion.CHAOTIC] for c in counts]
    p1 = [c["period-1"] for c in counts]
    undecided = [sum(v for k, v in c.items() if k not in ("period-1", "period-2", "other periodic",
                                                          Motion.QUASI_PERIODIC, Motion.CHAOTIC)) for c in counts]
    radius = [float(np.median(bifs[H].radius["disc1"])) * 1e6 for H in loads]
    spread = [float(np.median(poincare_spread(bifs[H]))) * 1e6 for H in loads]
    share = [100 * subsync_share(bifs[H]) for H in loads]
    lines = {H: [paper.sub_lines(bifs[H], i) for i in range(n)] for H in loads}
    tol = paper.line_tolerance(bifs[loads[0]])

    def whirl_onset(H):
        for v, f in zip(bifs[H].values, lines[H]):
            if any(abs(o - 0.5) > tol for o in f):
                return float(v)
        return float("nan")

    onset_speed = [whirl_onset(H) for H in loads]
    onset_ok = np.all(np.diff(onset_speed) >= 0) and onset_speed[-1] > onset_speed[0]
    h0 = Counter(o for f in lines[loads[0]] if len(f) <= 4 for o in f)
    wanted = (0.33, 0.48, 0.5, 0.56)
    b1 = [any(abs(o - p) <= tol for o in h0) for p in wanted]
    extra = " (undecided: " + ", ".join(f"+{e}" for e in undecided) + ")" if any(undecided) else ""
    return [
        ("F9-amplitude", f"median orbit radius {_numbers(radius, '{:.0f}')} µm", trend(radius)),
        ("F9-stable", f"median spread of the strobe points {_numbers(spread, '{:.2g}')} µm", trend(spread)),
        ("F9-qp-onset", f"first speed with a line of the rotor's own {_numbers(onset_speed, '{:.0f}')} rad/s",
         "agrees" if onset_ok else "partly" if onset_speed[-1] > onset_speed[0] else "disagrees"),
        ("F9-qp-share", f"speeds in a band {_numbers(band, '{}')}{extra}",
         count_trend(band, [b + u for b, u in zip(band, undecided)])),
        ("F9-p1-share", f"period-1 speeds {_numbers(p1, '{}')}{extra}",
         count_trend(p1, [p + u for p, u in zip(p1, undecided)], rising=True)),
        ("F9-H0-mostly-qp", f"at $H$ = {loads[0]:g}: {counts[0]['quasi-periodic']} quasi-periodic, "
         f"{counts[0]['chaotic']} chaotic of {n}", "agrees" if band[0] > n / 2 else "disagrees"),
        ("F9-H15-mostly-p1", f"at $H$ = {loads[-1]:g}: {p1[-1]} period-1 of {n}",
         "agrees" if p1[-1] > n / 2 else "disagrees"),
        ("F10-lines-H0", "found: " + (", ".join(f"{p:g}" for p, ok in zip(wanted, b1) if ok) or "none")
         + f" (median number of lines per speed: {np.median([len(f) for f in lines[loads[0]]]):.0f})",
         "agrees" if all(b1) else "partly" if sum(b1) >= 2 else "disagrees"),
        ("F10-low-content", f"sub-synchronous share of the power {_numbers(share, '{:.1f}')} %", trend(share)),
    ]


def n_lines(bif, index: int, level: float = 0.1) -> int:
    """Number of spectral lines of value ``index`` above ``level`` of the largest."""
    return len(bif.spectrum_at(index, direction="x").peaks(threshold=level))


_TREND_KEYS = {
    "contact_stiffness": ("F11-p1-grows", "F11-qp-shrinks", "F12-fewer-lines", "F13-x-smaller", "F11-complex", None),
    "clearance": ("F14-p1-grows", "F14-qp-shrinks", "F15-fewer-lines", "F16-orbit-smaller", "F15-complex", None),
    "n_balls": ("F17-p1-grows", None, "F18-lines", "F19-y-smaller", "F17-simpler", None),
}


def bearing_claims(name: str, bifs: dict) -> list:
    """The qualitative claims of Figs. 11-19 on one study's two sweeps ``{H: Bifurcation}``.

    Returns rows ``(claim key or None, claim in words, what rotorlab finds, verdict)``. A
    region grows (shrinks) when it has more (fewer) values with the maneuver. The orbit
    shrinks when it is smaller at every value (partly: at most of them). "More complex as it
    grows" counts the values that are not period-1 in the lower and upper halves of the
    range: it agrees when the upper half has at least two more of them, partly when it has
    one more (a difference of one value is at the resolution of the grid).
    """
    H0, H1 = sorted(bifs)
    b0, b1 = bifs[H0], bifs[H1]
    keys = _TREND_KEYS[name]
    rows = []
    p1 = [sum(paper_word(m) == "period-1" for m in b.motion) for b in (b0, b1)]
    n = len(b0.values)
    rows.append((keys[0], f"the maneuver ($H$ = {H1:g}) enlarges the period-1 region",
                 f"{p1[0]} → {p1[1]} of {n} values", "agrees" if p1[1] > p1[0] else "disagrees"))
    qp = [sum(paper.MATCHES["quasi-periodic"](paper_word(m)) for m in b.motion) for b in (b0, b1)]
    rows.append((keys[1], "the maneuver shrinks the quasi-periodic region", f"{qp[0]} → {qp[1]} of {n} values",
                 "agrees" if qp[1] < qp[0] else "disagrees"))
    lines = [np.mean([n_lines(b, i) for i in range(len(b.values))]) for b in (b0, b1)]
    rows.append((keys[2], "the maneuver leaves fewer spectral lines", f"{lines[0]:.1f} → {lines[1]:.1f} lines per value",
                 "agrees" if lines[1] < lines[0] else "disagrees"))
    smaller = int(np.sum(b1.radius["disc1"] < b0.radius["disc1"]))
    ratio = np.median(b1.radius["disc1"] / b0.radius["disc1"])
    rows.append((keys[3], "the maneuver shrinks the orbit",
                 f"smaller at {smaller} of {n} values (median ratio {ratio:.2f})",
                 "agrees" if smaller == n else "partly" if smaller > n - smaller else "disagrees"))
    more = name != "n_balls"
    for H, b, key in ((H0, b0, keys[4]), (H1, b1, keys[5])):
        cplx = np.array([paper_word(m) != "period-1" for m in b.motion])
        half = len(cplx) // 2
        low, high = int(cplx[:half].sum()), int(cplx[-half:].sum())
        gain = (high - low) if more else (low - high)
        what = "more complex as it grows" if more else "simpler as it grows"
        rows.append((key, f"$H$ = {H:g}: the response grows {what}",
                     f"not period-1: {low} of {half} values in the lower half, {high} of {half} in the upper",
                     "agrees" if gain > 1 else "partly" if gain > 0 else "disagrees"))
    return rows


def bearing_claims_markdown(name: str, bifs: dict) -> tuple:
    """Tables 5-7's rows (:func:`claims_table`) and :func:`bearing_claims` for one study, as Markdown.

    Returns ``(markdown, region verdicts, trend rows)``.
    """
    study = STUDIES[name]
    table, verdicts = claims_table(paper.claims(source=f"Table {study['table']}"), {"rotorlab": bifs})
    trends = bearing_claims(name, bifs)
    text = markdown_table(("the paper's text", "what rotorlab finds", "verdict"),
                          [(c, f, f"**{v}**") for _, c, f, v in trends])
    return table + "\n\n" + text, {k: v for (_, k), v in verdicts.items()}, trends


# --- figure helpers of Studies 3-5 ---------------------------------------------------------------

#: The paper's strip colours: its periodic intervals in rotorlab's periodic blue (period 2 a lighter
#: sky blue), its quasi-periodic ones in rotorlab's quasi-periodic orange (Okabe-Ito).
PAPER_COLORS = {"period-1": "#0072B2", "period-2": "#56B4E9", "quasi-periodic": "#E69F00"}


def kind_color(kind: str) -> str:
    """The colour of a rotorlab kind in the book's figures (grey for a kind without one)."""

    return KIND_COLORS.get(kind, "0.3")


def paper_strip(ax, name: str, H: float):
    """The paper's intervals of Table 5, 6 or 7 at ``H`` as a coloured strip along the top of ``ax``."""
    pad = 0.5 if name == "n_balls" else 0.0
    for c in paper.claims(source=f"Table {STUDIES[name]['table']}", H=H):
        if c.how == "region":
            ax.axvspan(c.low - pad, c.high + pad, ymin=0.96, ymax=1.0, color=PAPER_COLORS[c.kinds[0]], lw=0)


def legend_figure(fig):
    """One legend below a figure: rotorlab's kinds and the paper's strip colours."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch


    handles = [Line2D([], [], ls="", marker=KIND_MARKERS[k], ms=5, color=c, label=k) for k, c in KIND_COLORS.items()]
    handles += [Patch(color=c, label=f"paper: {k}") for k, c in PAPER_COLORS.items()]
    fig.legend(handles=handles, loc="outside lower center", ncol=4, fontsize=8, frameon=False)


def orbit_runs(name: str, chosen, speed: float = STUDY3_SPEED, clearance: float = SMALL,
               revolutions: int = 600, discard: int = 500) -> dict:
    """Runs of the rotor at three values of a bearing parameter, without and with the study's maneuver.

    Each starts from the static equilibrium and is kept in the cache (``simulate(..., cache=True)``).
    Returns ``{(value, H): dict(response, motion, x, y)}``,
    ``x`` and ``y`` the half-ranges (m) of disc 1 over the kept revolutions.
    """

    found = {}
    for v in chosen:
        for H in STUDIES[name]["loads"]:
            setting = {"clearance": clearance, name: int(v) if name == "n_balls" else v}
            resp = simulate(paper_rotor("table3", **setting), speed, H=H, revolutions=revolutions,
                            discard=discard, record=["disc1"], cache=True)
            m = classify_response(resp, "disc1")
            x, y = resp.displacement("disc1", "x"), resp.displacement("disc1", "y")
            found[v, H] = dict(response=resp, motion=m, x=np.ptp(x) / 2, y=np.ptp(y) / 2)
    return found


def amplitude_rows(name: str, found: dict, chosen) -> str:
    """Half-ranges of disc 1 in x and y (µm) at the values of :func:`orbit_runs`, as Markdown."""
    H0, H1 = STUDIES[name]["loads"]
    rows = [(show_value(name, v), f"{found[v, H0]['x'] * 1e6:.1f}, {found[v, H0]['y'] * 1e6:.1f}",
             f"{found[v, H1]['x'] * 1e6:.1f}, {found[v, H1]['y'] * 1e6:.1f}") for v in chosen]
    return markdown_table((STUDIES[name]["symbol"], f"$H$ = {H0:g}: $x$, $y$ half-range (µm)",
                           f"$H$ = {H1:g}: $x$, $y$ (µm)"), rows)


def study_diagram(name: str, bifs: dict, axes, paper_strips: bool = True, clearance: float = SMALL):
    """Bifurcation diagrams of one bearing study on ``axes`` (one per load factor), the paper's strip on top.

    A dotted line marks Table 3's value of the parameter (for the clearance, the calibrated 5 µm).
    """
    study = STUDIES[name]
    for ax, (H, bif) in zip(axes, bifs.items()):
        bif.plot(ax=ax, direction="x", marker_size=1.2, legend=False)
        if name == "contact_stiffness":
            ax.xaxis.get_offset_text().set_fontsize(7)
        if paper_strips:
            paper_strip(ax, name, H)
        ax.axvline(clearance if name == "clearance" else study["table3"], color="0.3", ls=":", lw=0.8)
        ax.set_title(f"{study['symbol']}, $H$ = {H:g}", fontsize=10)
        ax.grid(alpha=0.3)


def orbit_figure(name: str, found: dict, chosen):
    """Orbits of :func:`orbit_runs` (columns: values; rows: without and with the maneuver), with strobe points."""
    import matplotlib.pyplot as plt


    loads = STUDIES[name]["loads"]
    fig, axes = plt.subplots(2, len(chosen), figsize=(9, 6), layout="constrained")
    for col, v in enumerate(chosen):
        for row, H in enumerate(loads):
            run, ax = found[v, H], axes[row, col]
            m = run["motion"]
            orbit(run["response"], "disc1", revolutions=10).plot(ax=ax, color="0.5", lw=0.5)
            p = run["response"].poincare("disc1") * 1e6
            ax.plot(p[:, 0], p[:, 1], KIND_MARKERS.get(m.kind, "o"), ms=2.5, mew=0, ls="", color=kind_color(m.kind))
            ax.set_title(f"{STUDIES[name]['symbol']} = {show_value(name, v)}, $H$ = {H:g}\n{m.label}",
                         fontsize=8, color=kind_color(m.kind))
            ax.tick_params(labelsize=7)
            ax.xaxis.label.set_size(8)
            ax.yaxis.label.set_size(8)
            ax.grid(alpha=0.3)
    return fig


def table4_kind(H: float, speed: float, printed_ends: bool = True) -> str:
    """The paper's kind of motion at ``speed`` by its Table 4: ``f_r`` alone is period-1, ``f_r/2``
    period-2, ``f_r/3`` period-3, other lines quasi-periodic (the first band containing the speed).

    ``printed_ends``: the bands' ends as the paper prints them (some bands share an end);
    otherwise every band is read as ``[low, high)`` and the last one closed.
    """
    bands = paper.claims(source="Table 4", H=H)
    for c in bands:
        low_closed, high_closed = (c.low_closed, c.high_closed) if printed_ends else (True, c is bands[-1])
        lo = speed > c.low or (low_closed and speed == c.low)
        hi = speed < c.high or (high_closed and speed == c.high)
        if lo and hi:
            return {(): "period-1", (0.5,): "period-2", (0.33,): "period-3"}.get(c.lines, "quasi-periodic")
    raise ValueError(f"speed must lie in Table 4's range at H = {H:g}, 1000-2000 rad/s; got {speed!r}")


def vc_ripple(load: float, contact_stiffness: float = 5e9, clearance: float = SMALL, n_balls: int = 9,
              positions: int = 31) -> tuple:
    """Mean eccentricity and peak-to-peak VC ripple (m) of a ball bearing carrying ``load`` (N) straight down.

    The eccentricity that carries the load is solved at ``positions`` cage angles over one ball
    pass, with the paper's raceway radii (20.1 and 43.9 mm).
    """
    from scipy.optimize import brentq


    b = BallBearing(1, "ring1", int(n_balls), contact_stiffness, clearance, 0.0201, 0.0439)
    ecc = []
    for phase in np.linspace(0.0, 2 * np.pi / b.n_balls, positions):
        ecc.append(brentq(lambda e: b.force(0.0, -e, cage_angle=phase - np.pi / 2)[1] - load,
                          clearance, clearance + 1e-3, xtol=1e-13))
    ecc = np.array(ecc)
    return float(ecc.mean()), float(ecc.max() - ecc.min())


# ----------------------------------------------------------------------------- the physics reading
def sum_resonance_speed(rotor, first: int, second: int, speeds, H: float = 0.0, *, cache: bool = True) -> float:
    """Speed at which two natural frequencies of the linear model add up to the rotation frequency.

    ``f_first(Omega) + f_second(Omega) = Omega / 2 pi`` (modes numbered from 1 as in
    :func:`rotorlab.campbell`, the ball bearings linearised about the static equilibrium);
    ``first == second`` is the principal parametric resonance ``2 f = f_r``. The crossing is
    interpolated linearly between the two speeds of ``speeds`` that bracket it. The result is kept
    in the cache (namespace ``"resonance"``; ``cache=False`` computes it afresh): the modal
    analysis at every speed takes a tenth of a second per rotor, and the chapters ask for dozens.

    Examples
    --------
    >>> rotor = paper_rotor("table3", clearance=5e-6)
    >>> round(sum_resonance_speed(rotor, 2, 2, np.arange(1000.0, 1201.0, 25.0)))   # 2 f_2 = f_r
    1121
    """
    speeds = np.asarray(speeds, dtype=float)
    # the key: the model, the speeds and the code of the computation (modal.py is in the cache's fingerprint)
    inputs = {"f": sum_resonance_speed, "code": inspect.getsource(_sum_resonance_speed), "rotor": rotor,
              "first": int(first), "second": int(second), "speeds": speeds, "H": float(H)}
    return float(cached("resonance", inputs, lambda: {"speed": np.array(_sum_resonance_speed(
        rotor, first, second, speeds, H))}, expect={"speed": ()}, enabled=cache)["speed"])


def _sum_resonance_speed(rotor, first, second, speeds, H):
    from ..modal import campbell

    c = campbell(rotor, speeds, n_modes=max(first, second) + 1) if H == 0.0 else None
    if c is not None:
        f = c.frequencies_hz[:, first - 1] + c.frequencies_hz[:, second - 1]
    else:
        from ..modal import modal
        f = np.array([sum(modal(rotor, speed=s, H=H).frequencies_hz[[first - 1, second - 1]]) for s in speeds])
    gap = f - speeds / (2 * np.pi)
    cross = np.where(np.diff(np.sign(gap)) != 0)[0]
    if cross.size == 0:
        raise ValueError(f"speeds: f_{first} + f_{second} does not cross f_r between {speeds[0]:g} and "
                         f"{speeds[-1]:g} rad/s")
    k = int(cross[0])
    return float(speeds[k] - gap[k] * (speeds[k + 1] - speeds[k]) / (gap[k + 1] - gap[k]))


def whirl_lines(resp, part: str = "disc1", max_order: float = 0.98, level: float = 0.05) -> list:
    """The sub-synchronous lines of a run with their whirl direction: ``[(order, "forward"|"backward", radius)]``.

    Peaks of the full spectrum (:func:`rotorlab.response_directional_spectrum`) below
    ``max_order`` whose circular radius, forward or backward, is at least ``level`` times the
    largest sub-synchronous one; each line is listed once, in the direction that dominates
    (:meth:`rotorlab.spectrum.DirectionalSpectrum.whirl`), strongest first.

    Examples
    --------
    >>> resp = simulate(paper_rotor("table3", clearance=5e-6), 1100.0, revolutions=300, discard=200,
    ...                 record=["disc1"])
    >>> [(round(o, 2), w) for o, w, _ in whirl_lines(resp)]       # the doubled torus: f_r / 2, forward
    [(0.5, 'forward')]
    """
    from ..spectrum import response_directional_spectrum

    d = response_directional_spectrum(resp, part)
    order = d.forward.order
    both = np.maximum(d.forward.amplitude, d.backward.amplitude)
    sel = (order > 0.02) & (order < max_order)
    top = float(both[sel].max()) if sel.any() else 0.0
    lines = []
    if top <= 0.0:
        return lines
    idx = np.where(sel)[0]
    for k in idx:
        if both[k] >= level * top and both[k] >= both[k - 1] and both[k] >= both[k + 1]:
            o = float(order[k])
            lines.append((o, d.whirl(o), float(both[k])))
    return sorted(lines, key=lambda line: -line[2])


def plot_whirl_reading(ax, resp, modes, part: str = "disc1", max_order: float = 1.6, n_modes: int = 4):
    """The full spectrum of a run with the linear model's natural frequencies marked.

    Forward whirl to the right, backward to the left
    (:func:`rotorlab.figures.plotting_nonlinear.plot_directional_spectrum`); each of the first ``n_modes`` modes of ``modes``
    (:func:`rotorlab.modal` at the run's speed) is a dotted line at ``+f/f_r`` when it whirls
    forward, ``-f/f_r`` when backward, numbered near the top.
    """
    from ..spectrum import response_directional_spectrum

    d = response_directional_spectrum(resp, part)
    d.plot(ax=ax, max_order=max_order)
    f_r = resp.speed / (2 * np.pi)
    for k in range(n_modes):
        o = modes.frequencies_hz[k] / f_r * (1 if modes.whirl[k] == "FW" else -1)
        ax.axvline(o, color="#009E73", ls=":", lw=1.0)
        ax.text(o, 0.97, f"{k + 1} {modes.whirl[k]}", transform=ax.get_xaxis_transform(), ha="center", va="top",
                fontsize=7, color="#006d4f", bbox=dict(facecolor="white", edgecolor="none", pad=1.0, alpha=0.8))
    ax.set_xlim(-max_order, max_order)
    return ax
