"""The settings the paper did not state, identified from its own claims (the book's chapter
"What the paper did not say", and ``make identify``).

The paper leaves out or contradicts six settings (:data:`SETTINGS`): the bearing clearance
(0.05 mm in its Table 3, while 5 µm fits its Fig. 7), the damping, the polar moment of the
discs, the yaw rate of the turn, the gravity (9.8 or 10 m/s²) and the fixed speed of its
bearing-parameter studies (1325 or 1000 rad/s). This module scores a setting by the paper's own
claims, with the share rule of :func:`rotorlab.paper_rule.compare`:

- the **training set** is the claims of Figs. 7 and 8 (Study 1: speed sweeps at H = 0 and
  0.4, 500-2500 rad/s, steps of 25 rad/s); the score of a setting is the mean share of those
  claims (:func:`rotorlab.paper_rule.figure_verdict`), with the counts of the verdicts;
- :func:`plan` fits the settings on it: the calibrated and the stated settings, then one
  setting at a time around the calibrated one (the sensitivity), then a grid over the two
  most influential settings (the score landscape), then one refinement next to the best;
- the **held-out claims** (Table 4: Study 2's speed sweeps at H = 0, 0.4, 1, 1.5, steps of
  12.5 rad/s; Table 7: the ball study at 1325 and at 1000 rad/s) are scored at the fitted,
  the calibrated and the stated settings.

**Stored sweeps.** :func:`store` keeps of a sweep what :func:`rotorlab.paper_rule.compare` reads:
the values, the motion of each value (:meth:`rotorlab.MotionClass.to_dict`), the orbit radius
of disc 1, the settings ``revolutions`` and ``discard``, and the spectral lines of disc 1's x
spectrum above 1 % of its largest line (order, level relative to the largest, amplitude), so
that ``Spectrum.peaks(threshold)`` is answered exactly for any ``threshold >= 0.01``
(:data:`PEAK_LEVEL`). :class:`StoredSweep` reads it back (checked for shape) and stands in for
the :class:`rotorlab.Bifurcation` in :func:`rotorlab.paper_rule.compare`, so that the book re-scores
the stored sweeps with the claims of the day, without running anything.

The sweeps run through :func:`rotorlab.bifurcation` with Study 1's and Study 2's settings, in the
cache; their cold cost is the sweeps' ``compute_seconds`` (:class:`rotorlab.Bifurcation`), stored per value.

Examples
--------
>>> from rotorlab import identification as ident
>>> ident.CALIBRATED["clearance"], ident.STATED["clearance"]
(5e-06, 5e-05)
>>> r = ident.setting_rotor(dict(ident.CALIBRATED, polar_ratio=1.0))
>>> float(r.discs[0].polar_inertia), float(r.discs[0].diametral_inertia)
(0.0375, 0.0375)
>>> [c.key for c in ident.training_claims()][:2]
['F7-p1-low', 'F7-resonance']
"""
from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import _checks, paper
from .classify import MotionClass
from .maneuvers import DEFAULT_YAW_RATE
from .operating_point import DEFAULT_STEPS_PER_REV
from .presets import preset_parameters, paper_rotor
from .sweeps import bifurcation

#: The unstated settings: name -> (unit, what it is). ``damping_scale`` multiplies both of the
#: paper's damping ratios (0.02, 0.04); ``polar_ratio`` is J_p / J_d of both discs.
SETTINGS = {
    "clearance": ("m", "radial clearance of both ball bearings"),
    "damping_scale": ("", "factor on the Rayleigh damping ratios 0.02, 0.04"),
    "polar_ratio": ("", "polar over diametral moment of inertia of the discs, J_p / J_d"),
    "yaw_rate": ("rad/s", "yaw rate of the level turn (the flight speed follows from H)"),
    "gravity": ("m/s^2", "gravity, also in H = yaw rate x V / g"),
}
#: The book's calibrated setting: 5 µm (it fits Fig. 7) and the presets' defaults.
CALIBRATED = dict(clearance=5e-6, damping_scale=1.0, polar_ratio=2.0, yaw_rate=DEFAULT_YAW_RATE, gravity=9.8)
#: The paper's stated setting: Table 3's clearance 0.05 mm, the rest as calibrated.
STATED = dict(CALIBRATED, clearance=5e-5)
#: One-at-a-time alternatives around :data:`CALIBRATED` (the sensitivity stage of :func:`plan`).
ALTERNATIVES = {
    "clearance": (2.5e-6, 1e-5),
    "damping_scale": (0.5, 2.0),
    "polar_ratio": (1.0,),
    "yaw_rate": (0.2,),
    "gravity": (10.0,),
}
#: Settings whose refinement is geometric (a factor) rather than arithmetic.
GEOMETRIC = ("clearance", "damping_scale", "yaw_rate")
#: The fixed speeds of the bearing-parameter studies the paper may have used (rad/s).
BEARING_SPEEDS = (1325.0, 1000.0)

#: Study 1's sweeps (the training set), as rotorlab.figures.booktables.STUDY1_* (a test checks it).
TRAINING_SPEEDS = np.arange(500.0, 2501.0, 25.0)
TRAINING_LOADS = (0.0, 0.4)
TRAINING_SWEEP = dict(revolutions=300, discard=200, steps_per_rev=DEFAULT_STEPS_PER_REV, parts=("disc1",),
                      lyapunov=True)
#: Study 2's speed grid (Table 4), as rotorlab.figures.booktables.STUDY2_SPEEDS.
TABLE4_SPEEDS = np.union1d(np.arange(1000.0, 2001.0, 12.5), [1756.25, 1768.75])
TABLE4_LOADS = (0.0, 0.4, 1.0, 1.5)
TABLE4_SWEEP = dict(TRAINING_SWEEP, chunk_size=42)
#: The ball study (Table 7), as booktables.STUDIES["n_balls"].
BALLS = np.arange(4.0, 31.0)
BALL_LOADS = (0.0, 1.5)

#: Lowest relative level of the spectral lines a stored sweep keeps (``peaks(threshold)`` is
#: exact for ``threshold >= PEAK_LEVEL``).
PEAK_LEVEL = 0.01
#: Layout version of the stored results.
FORMAT = 1


def training_claims() -> list:
    """The claims of Figs. 7 and 8 that :func:`rotorlab.paper_rule.compare` judges (trend claims left out)."""
    return [c for s in ("Fig. 7", "Fig. 8") for c in paper.claims(source=s) if c.how != "trend"]


def heldout_claims() -> list:
    """The held-out claims this module's sweeps can judge: Table 4 (speed) and Table 7 (balls)."""
    return [c for s in ("Table 4", "Table 7") for c in paper.claims(source=s) if c.how != "trend"]


def check_setting(setting: dict) -> dict:
    """A full setting (every key of :data:`SETTINGS`), checked; missing keys take :data:`CALIBRATED`.

    >>> check_setting({"clearance": 1e-5})["damping_scale"]
    1.0
    """
    unknown = set(setting) - set(SETTINGS)
    if unknown:
        raise ValueError(f"setting must only hold keys of rotorlab.identification.SETTINGS "
                         f"({', '.join(SETTINGS)}), got {sorted(unknown)}")
    s = dict(CALIBRATED, **setting)
    _checks.in_range("clearance", s["clearance"], 0.0, 1e-3)
    _checks.in_range("damping_scale", s["damping_scale"], 0.0, 20.0, low_open=True)
    _checks.in_range("polar_ratio", s["polar_ratio"], 0.0, 2.0, low_open=True)
    _checks.in_range("yaw_rate", s["yaw_rate"], 0.0, 10.0, low_open=True)
    _checks.in_range("gravity", s["gravity"], 9.0, 11.0)
    return {k: float(v) for k, v in s.items()}


def setting_rotor(setting: dict):
    """The Table 3 rotor at ``setting`` (:func:`check_setting`); the yaw rate goes to the sweep."""
    s = check_setting(setting)
    p = preset_parameters("table3")
    return paper_rotor("table3", clearance=s["clearance"],
                       damping_ratios=tuple(s["damping_scale"] * z for z in p["damping_ratios"]),
                       polar_inertias=tuple(s["polar_ratio"] * j for j in p["diametral_inertias"]),
                       gravity=s["gravity"])


def training_sweep(setting: dict, H: float, *, speeds=None, n_jobs: int = 1, cache=True):
    """One Study 1 speed sweep at ``setting`` and load factor ``H`` (a :class:`rotorlab.Bifurcation`).

    ``speeds`` defaults to :data:`TRAINING_SPEEDS`; a chunk of them (9 consecutive speeds from
    500 rad/s) runs exactly as in the whole sweep, which the tests use.
    """
    s = check_setting(setting)
    return bifurcation(setting_rotor(s), "speed", TRAINING_SPEEDS if speeds is None else speeds, H=H,
                       rate=s["yaw_rate"], n_jobs=n_jobs, cache=cache, progress=False, **TRAINING_SWEEP)


def table4_sweep(setting: dict, H: float, *, n_jobs: int = 1, cache=True):
    """One Study 2 speed sweep (Table 4's grid) at ``setting`` and ``H``."""
    s = check_setting(setting)
    return bifurcation(setting_rotor(s), "speed", TABLE4_SPEEDS, H=H, rate=s["yaw_rate"], n_jobs=n_jobs,
                       cache=cache, progress=False, **TABLE4_SWEEP)


def ball_sweep(setting: dict, H: float, speed: float, *, n_jobs: int = 1, cache=True):
    """One ball-number sweep (Table 7's grid) at ``setting``, ``H`` and the fixed ``speed`` (rad/s)."""
    s = check_setting(setting)
    return bifurcation(setting_rotor(s), "n_balls", BALLS, speed=speed, H=H, rate=s["yaw_rate"], n_jobs=n_jobs,
                       cache=cache, progress=False, **TRAINING_SWEEP)


# --- stored sweeps -------------------------------------------------------------------------------

def store(bif, **labels) -> dict:
    """What :func:`rotorlab.paper_rule.compare` reads of a sweep, as plain JSON (module docstring).

    ``labels`` (e.g. ``H=0.4``, ``speed=1325.0``) are kept beside it.
    """
    n_rec = bif.settings["revolutions"] - bif.settings["discard"]
    peaks = []
    for i in range(len(bif.values)):
        spec = bif.spectrum_at(i, direction="x")
        a = np.asarray(spec.amplitude)
        top = float(np.max(a[1:]))
        rows = []
        for pk in spec.peaks(PEAK_LEVEL):
            b = int(round(pk.order * n_rec))
            rows.append([float(pk.order), float(a[b] / top), float(pk.amplitude)])
        peaks.append(rows)
    return {
        **labels,
        "parameter": bif.parameter,
        "values": [float(v) for v in bif.values],
        "motions": [m.to_dict() for m in bif.motion],
        "radius": [float(r) for r in bif.radius[bif.parts[0]]],
        "settings": {"revolutions": int(bif.settings["revolutions"]), "discard": int(bif.settings["discard"]),
                     "lyapunov": bool(bif.settings["lyapunov"]), "part": bif.parts[0]},
        "peaks_x": peaks,
        "compute_seconds": [float(t) for t in bif.compute_seconds],
    }


@dataclass(frozen=True)
class StoredPeak:
    """A spectral line of a stored sweep: its order, its level relative to the largest line, its amplitude (m)."""

    order: float
    level: float
    amplitude: float

    @property
    def frequency(self) -> float:
        """The order (a stored spectrum's rotation frequency is 1)."""
        return self.order


class StoredSpectrum:
    """The lines of one stored value, answering ``peaks(threshold)`` for ``threshold >= PEAK_LEVEL``."""

    def __init__(self, rows):
        self._peaks = [StoredPeak(*map(float, r)) for r in rows]

    def peaks(self, threshold: float = PEAK_LEVEL) -> list:
        """The lines at least ``threshold`` times the largest (as :meth:`rotorlab.Spectrum.peaks`)."""
        threshold = _checks.in_range("threshold", threshold, PEAK_LEVEL, 1.0)
        return [p for p in self._peaks if p.level >= threshold]


class StoredSweep:
    """A sweep read back from :func:`store`'s JSON, standing in for a :class:`rotorlab.Bifurcation`
    in :func:`rotorlab.paper_rule.compare` (``parameter``, ``values``, ``motion``, ``radius``,
    ``settings``, ``spectrum_at``). The shapes are checked: one motion, radius and line list per value.
    """

    def __init__(self, d: dict):
        try:
            self.parameter = str(d["parameter"])
            self.values = np.asarray(d["values"], dtype=float)
            n = self.values.size
            self.part = str(d["settings"]["part"])
            self.settings = {"revolutions": int(d["settings"]["revolutions"]),
                             "discard": int(d["settings"]["discard"]),
                             "lyapunov": bool(d["settings"]["lyapunov"]),
                             "parts": [self.part], "directions": ["x"]}
            self.motions = {self.part: [MotionClass.from_dict(m) for m in d["motions"]]}
            self.radius = {self.part: np.asarray(d["radius"], dtype=float)}
            self._peaks = list(d["peaks_x"])
            self.compute_seconds = np.asarray(d["compute_seconds"], dtype=float)
            self.labels = {k: d[k] for k in ("H", "speed", "setting") if k in d}
        except (KeyError, TypeError) as exc:
            raise ValueError(f"a stored sweep must hold parameter, values, motions, radius, settings, peaks_x "
                             f"and compute_seconds ({exc!r})") from None
        if self.values.ndim != 1 or n == 0 or not np.isfinite(self.values).all():
            raise ValueError(f"a stored sweep's values must be a non-empty 1-D finite list, got shape "
                             f"{self.values.shape}")
        for name, seq in (("motions", self.motions[self.part]), ("radius", self.radius[self.part]),
                          ("peaks_x", self._peaks), ("compute_seconds", self.compute_seconds)):
            if len(seq) != n:
                raise ValueError(f"a stored sweep must hold one entry of {name} per value: {len(seq)} for {n} values")

    @property
    def motion(self) -> list:
        """Motion class per value."""
        return self.motions[self.part]

    @property
    def parts(self) -> list:
        return [self.part]

    def labels_of(self) -> list:
        """Motion label per value."""
        return [m.label for m in self.motion]

    def spectrum_at(self, index: int, part: str = None, direction: str = None) -> StoredSpectrum:
        """The stored lines of value ``index`` (disc 1, x only)."""
        if part not in (None, self.part) or direction not in (None, "x"):
            raise ValueError(f"a stored sweep keeps the x spectrum of {self.part} only, got part={part!r}, "
                             f"direction={direction!r}")
        return StoredSpectrum(self._peaks[int(index)])


# --- scores --------------------------------------------------------------------------------------

def score(sweeps: dict, claims) -> dict:
    """Judge ``claims`` on ``sweeps`` (``{H: sweep}`` of one parameter; a claim whose ``H`` or
    parameter no sweep has is left out) with :func:`rotorlab.paper_rule.compare`.

    Returns ``dict(mean, verdict, counts, verdicts, keys)``: :func:`rotorlab.paper_rule.figure_verdict`
    of the judged claims, their :class:`rotorlab.paper_rule.Verdict` objects and keys.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> from rotorlab import MotionClass, paper
    >>> values = np.arange(500.0, 1301.0, 25.0)
    >>> motion = [MotionClass("periodic", period=1 if v <= 1000 else 2) for v in values]
    >>> sweep = SimpleNamespace(parameter="speed", values=values, motion=motion)
    >>> s = score({0.0: sweep}, [paper.claim("F7-p1"), paper.claim("F7-doubling")])
    >>> s["mean"], s["counts"]["agrees"]
    (1.0, 2)
    """
    verdicts = [paper.compare(sweeps[c.H], c) for c in claims
                if c.H in sweeps and getattr(sweeps[c.H], "parameter", c.parameter) == c.parameter]
    fv = paper.figure_verdict(verdicts)
    return {"mean": fv["mean"], "verdict": fv["verdict"], "counts": fv["counts"], "verdicts": verdicts,
            "keys": [v.claim.key for v in verdicts]}


#: The unit a setting is shown in: (factor from SI, unit).
SETTING_UNITS = {"clearance": (1e6, "µm"), "damping_scale": (1.0, ""), "polar_ratio": (1.0, ""),
                 "yaw_rate": (1.0, "rad/s"), "gravity": (1.0, "m/s²")}


def setting_text(name: str, value: float) -> str:
    """A setting's value in its unit (:data:`SETTING_UNITS`), three significant digits.

    >>> setting_text("clearance", 5e-6), setting_text("polar_ratio", 2.0), setting_text("gravity", 9.8)
    ('5 µm', '2', '9.8 m/s²')
    """
    _checks.choice("name", name, tuple(SETTING_UNITS))
    f, unit = SETTING_UNITS[name]
    return f"{f * _checks.finite('value', value):.3g}" + (f" {unit}" if unit else "")


def counts_text(scored: dict) -> str:
    """The counts of a :func:`score` in words: ``"3 agree, 1 partly, 2 disagree"`` (and the
    under-resolved ones, when there are any).

    >>> counts_text({"counts": {"agrees": 3, "partly": 1, "disagrees": 2, "under-resolved": 0}})
    '3 agree, 1 partly, 2 disagree'
    """
    c = scored["counts"]
    return (f"{c['agrees']} agree, {c['partly']} partly, {c['disagrees']} disagree"
            + (f", {c['under-resolved']} under-resolved" if c["under-resolved"] else ""))


def heldout_score(results: dict, sid: str, source: str, *, speed: float = None):
    """:func:`score` of one setting on the held-out claims of ``source``, from :func:`load`'s ``results``.

    ``source`` is ``"Table 4"`` (the speed sweeps at its four loads) or ``"Table 7"`` (the ball
    sweeps at ``speed``, one of :data:`BEARING_SPEEDS`). Returns None when the setting ``sid``
    (:func:`setting_id`) has no held-out sweeps, or lacks one of the loads the claims need.

    Examples
    --------
    >>> heldout_score({"heldout": {}}, setting_id(CALIBRATED), "Table 4") is None
    True
    """
    _checks.choice("source", source, ("Table 4", "Table 7"))
    if source == "Table 7":
        _checks.choice("speed", speed, BEARING_SPEEDS)
    e = results["heldout"].get(sid)
    if e is None:
        return None
    grid = "speed" if source == "Table 4" else "n_balls"
    sweeps = {s.labels["H"]: s for s in e["sweeps"] if s.parameter == grid
              and (grid == "speed" or s.labels.get("speed") == speed)}
    held = [c for c in paper.claims(source=source) if c.how != "trend"]
    if not sweeps or {c.H for c in held} - set(sweeps):
        return None
    return score(sweeps, [c for c in held if c.H in sweeps])


# --- the plan of make identify -------------------------------------------------------------------

def setting_id(setting: dict) -> str:
    """A short, stable name of a setting, e.g. ``"c=5um,z=1,j=2,w=0.05,g=9.8"``.

    >>> setting_id(CALIBRATED)
    'c=5um,z=1,j=2,w=0.05,g=9.8'
    """
    s = check_setting(setting)
    return (f"c={s['clearance'] * 1e6:g}um,z={s['damping_scale']:g},j={s['polar_ratio']:g},"
            f"w={s['yaw_rate']:g},g={s['gravity']:g}")


def _midpoint(name, a, b):
    return float(np.sqrt(a * b)) if name in GEOMETRIC else 0.5 * (a + b)


def plan(path, *, n_jobs: int = 1, cache=True, log=print) -> dict:
    """Run the identification and write its results to ``path`` (JSON) after every sweep.

    Stages, in order (each setting's sweeps are computed once, through the cache):

    1. ``anchors``: the training sweeps at :data:`CALIBRATED` and :data:`STATED`;
    2. ``sensitivity``: the training sweeps at each of :data:`ALTERNATIVES`, one setting changed
       at a time (at H = 0 there is no turn, so the yaw rate's H = 0 sweep is the calibrated one,
       read from the cache);
    3. ``heldout``: Table 4's sweeps and Table 7's at both anchors (Table 7 at both
       :data:`BEARING_SPEEDS` at the calibrated setting, at 1325 rad/s at the stated one);
    4. ``landscape``: the two settings whose alternatives move the training score most, on the grid
       of their calibrated value and alternatives;
    5. ``refinement``: the midpoint between the best tested value of the most influential setting
       (other than the gravity, which is 9.8 or 10) and its better neighbour on the landscape;
    6. ``fitted``: the held-out sweeps at the best tested setting, unless it is an anchor.

    Returns the results dict (as written).
    """
    path = Path(path)
    results = {"format": FORMAT, "settings": {k: list(v) for k, v in SETTINGS.items()},
               "calibrated": CALIBRATED, "stated": STATED, "stages": [], "training": {}, "heldout": {},
               "sensitivity": {}, "landscape": None, "fitted": None, "started": time.time()}

    def write():
        results["elapsed"] = time.time() - results["started"]
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps(results, allow_nan=False, separators=(",", ":")))
        tmp.replace(path)

    def train(setting):
        sid = setting_id(setting)
        entry = results["training"].setdefault(sid, {"setting": check_setting(setting), "sweeps": {}})
        for H in TRAINING_LOADS:
            if f"{H:g}" not in entry["sweeps"]:
                tic = time.time()
                bif = training_sweep(setting, H, n_jobs=n_jobs, cache=cache)
                entry["sweeps"][f"{H:g}"] = store(bif, H=H)
                log(f"training {sid} H={H:g}: {time.time() - tic:.0f} s")
                write()
        sweeps = {float(h): StoredSweep(d) for h, d in entry["sweeps"].items()}
        return score(sweeps, training_claims())["mean"]

    def heldout(setting, speeds=BEARING_SPEEDS):
        sid = setting_id(setting)
        entry = results["heldout"].setdefault(sid, {"setting": check_setting(setting), "sweeps": []})
        done = {(d["parameter"], d["H"], d.get("speed")) for d in entry["sweeps"]}
        jobs = [("speed", H, None) for H in TABLE4_LOADS] + \
               [("n_balls", H, v) for v in speeds for H in BALL_LOADS]
        for parameter, H, speed in jobs:
            if (parameter, H, speed) in done:
                continue
            tic = time.time()
            bif = (table4_sweep(setting, H, n_jobs=n_jobs, cache=cache) if parameter == "speed" else
                   ball_sweep(setting, H, speed, n_jobs=n_jobs, cache=cache))
            entry["sweeps"].append(store(bif, H=H, speed=speed))
            log(f"held-out {sid} {parameter} H={H:g}{'' if speed is None else f' at {speed:g} rad/s'}: "
                f"{time.time() - tic:.0f} s")
            write()

    base = train(CALIBRATED)
    train(STATED)
    results["stages"].append("anchors")
    write()
    effect = {}
    for name, alts in ALTERNATIVES.items():
        scores = {}
        for v in alts:
            s = dict(CALIBRATED, **{name: v})
            scores[v] = train(s)
        effect[name] = max(abs(x - base) for x in scores.values())
        results["sensitivity"][name] = {"values": [float(v) for v in alts], "scores": list(scores.values()),
                                        "base": base, "effect": effect[name]}
    results["stages"].append("sensitivity")
    write()
    heldout(CALIBRATED)
    heldout(STATED, speeds=BEARING_SPEEDS[:1])
    results["stages"].append("heldout")
    write()

    # the landscape over the two most influential settings
    top = sorted(effect, key=lambda k: -effect[k])[:2]
    levels = {k: sorted((CALIBRATED[k],) + ALTERNATIVES[k]) for k in top}
    grid = np.full((len(levels[top[0]]), len(levels[top[1]])), np.nan)
    for i, a in enumerate(levels[top[0]]):
        for j, b in enumerate(levels[top[1]]):
            grid[i, j] = train(dict(CALIBRATED, **{top[0]: a, top[1]: b}))
    results["landscape"] = {"names": top, "levels": [levels[k] for k in top], "scores": grid.tolist()}
    results["stages"].append("landscape")
    write()

    # refine the most influential setting that has values between its levels (g is 9.8 or 10)
    i, j = np.unravel_index(int(np.nanargmax(grid)), grid.shape)
    best = dict(CALIBRATED, **{top[0]: levels[top[0]][i], top[1]: levels[top[1]][j]})
    axis = 0 if top[0] != "gravity" else 1
    name, at = top[axis], (i, j)[axis]
    line = grid[:, j] if axis == 0 else grid[i, :]
    nbrs = [k for k in (at - 1, at + 1) if 0 <= k < line.size]
    if nbrs and name != "gravity":
        k = max(nbrs, key=lambda m: line[m])
        mid = dict(best, **{name: _midpoint(name, levels[name][at], levels[name][k])})
        train(mid)
        results["refinement"] = {"setting": check_setting(mid), "from": check_setting(best)}
    results["stages"].append("refinement")
    write()

    full = [e for e in results["training"].values() if len(e["sweeps"]) == len(TRAINING_LOADS)]
    fitted = max(full, key=lambda e: score({float(h): StoredSweep(d) for h, d in e["sweeps"].items()},
                                           training_claims())["mean"])["setting"]
    results["fitted"] = fitted
    heldout(fitted)
    results["stages"].append("fitted")
    write()
    return results


def load(path) -> dict:
    """Read :func:`plan`'s results, checked: the format, and every stored sweep (:class:`StoredSweep`).

    Returns the results with ``training[id]["sweeps"]`` as ``{H: StoredSweep}`` and
    ``heldout[id]["sweeps"]`` as a list of :class:`StoredSweep`.
    """
    d = json.loads(Path(path).read_text())
    if d.get("format") != FORMAT:
        raise ValueError(f"{path} must be identification results of format {FORMAT}, got {d.get('format')!r}")
    for key in ("training", "heldout", "stages", "calibrated", "stated"):
        if key not in d:
            raise ValueError(f"{path} lacks {key!r}")
    for entry in d["training"].values():
        check_setting(entry["setting"])
        entry["sweeps"] = {float(h): StoredSweep(s) for h, s in entry["sweeps"].items()}
    for entry in d["heldout"].values():
        check_setting(entry["setting"])
        entry["sweeps"] = [StoredSweep(s) for s in entry["sweeps"]]
    return d
