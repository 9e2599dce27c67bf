"""The book's study sweeps, defined once: the settings the chapters state, and the sweeps they read.

Studies 1-5 and the reproducibility audit read these sweeps through rotorlab's cache
(``bifurcation(..., cache=True)``), so the audit judges the very results the chapters show.
:func:`sweep_costs` sums what they cost when they were computed (the Performance appendix), and
``scripts/execute_book.py`` computes them once before the chapters run side by side.
:mod:`rotorlab.figures.booktables` imports these names for the chapters (``bt.study1_sweeps()``).

Examples
--------
>>> float(STUDY1_SPEEDS[0]), float(STUDY1_SPEEDS[-1]), STUDY1_LOADS
(500.0, 2500.0, (0.0, 0.4))
>>> sorted(STUDIES), STUDIES["n_balls"]["loads"]
(['clearance', 'contact_stiffness', 'n_balls'], (0.0, 1.5))
"""
from __future__ import annotations

import time

import numpy as np

from ..cache import cached, source_fingerprint
from ..classify_rotor import classify_response
from ..operating_point import DEFAULT_STEPS_PER_REV
from ..presets import paper_rotor
from ..simulate import simulate
from ..sweeps import bifurcation

STATED, SMALL = 5e-5, 5e-6          # Table 3's clearance, and the calibrated one (m)
#: Study 1: per speed 300 revolutions of 256 steps, the first 200 discarded, Lyapunov exponents.
STUDY1_SWEEP = dict(revolutions=300, discard=200, steps_per_rev=DEFAULT_STEPS_PER_REV, parts=("disc1",), n_jobs=-1,
                    cache=True, progress=False, lyapunov=True)
STUDY1_SPEEDS = np.arange(500.0, 2501.0, 25.0)
STUDY1_LOADS = (0.0, 0.4)
#: Study 2: as Study 1, two chunks per sweep; Lyapunov exponents at the small clearance only.
STUDY2_SWEEP = dict(revolutions=300, discard=200, steps_per_rev=DEFAULT_STEPS_PER_REV, parts=("disc1",), n_jobs=-1,
                    chunk_size=42, cache=True, progress=False)
#: Steps of 12.5 rad/s, so that each band of Table 4 holds at least three speeds; Table 4's narrowest
#: half-open band, [1750, 1775) at H = 0, gets two more (1756.25, 1768.75).
STUDY2_SPEEDS = np.union1d(np.arange(1000.0, 2001.0, 12.5), [1756.25, 1768.75])
STUDY2_LOADS = (0.0, 0.4, 1.0, 1.5)
STUDY2_LYAPUNOV = {STATED: False, SMALL: True}
#: Studies 3-5: the fixed speed, the second speed of the ball study, and the three parameters.
STUDY3_SPEED, STUDY3_ALT_SPEED = 1325.0, 1000.0
STUDY3_SWEEP = STUDY1_SWEEP
STUDIES = {
    # Steps of 0.05e9, finer than the paper's printed 0.1e9 so that Table 5's [1, 1.1] holds three values.
    "contact_stiffness": dict(values=np.round(np.arange(0.1e9, 8.001e9, 0.05e9), 3),
                              loads=(0.0, 1.0), table3=5e9, symbol="$k_c$", table=5),
    # Steps of 0.3125 µm (the paper prints about 0.3 µm), and of 0.078125 µm below 0.625 µm, so that
    # Table 6's [0, 0.3] µm holds four values.
    "clearance": dict(values=np.round(np.r_[np.arange(0.0, 0.62e-6, 0.078125e-6),
                                            np.arange(0.625e-6, 2.001e-5, 0.3125e-6)], 12),
                      loads=(0.0, 2.0), table3=STATED, symbol=r"$\delta_0$", table=6),
    "n_balls": dict(values=np.arange(4.0, 31.0), loads=(0.0, 1.5), table3=9, symbol="$N_b$", table=7),
}


def _timed(seconds, key, call):
    tic = time.perf_counter()
    out = call()
    seconds[key] = time.perf_counter() - tic
    return out


def study1_sweeps():
    """Study 1's four speed sweeps ``{(clearance, H): Bifurcation}`` and their wall times (s)."""

    sweeps, seconds = {}, {}
    for c in (STATED, SMALL):
        rotor = paper_rotor("table3", clearance=c)
        for H in STUDY1_LOADS:
            sweeps[c, H] = _timed(seconds, (c, H), lambda: bifurcation(rotor, "speed", STUDY1_SPEEDS, H=H,
                                                                        **STUDY1_SWEEP))
    return sweeps, seconds


def study2_sweeps():
    """Study 2's eight speed sweeps ``{(clearance, H): Bifurcation}`` and their wall times (s)."""

    sweeps, seconds = {}, {}
    for c in (STATED, SMALL):
        rotor = paper_rotor("table3", clearance=c)
        for H in STUDY2_LOADS:
            sweeps[c, H] = _timed(seconds, (c, H), lambda: bifurcation(
                rotor, "speed", STUDY2_SPEEDS, H=H, lyapunov=STUDY2_LYAPUNOV[c], **STUDY2_SWEEP))
    return sweeps, seconds


def study3_sweeps():
    """The sweeps of Studies 3-5 ``{(name, H): Bifurcation}`` at 1325 rad/s and 5 µm, and wall times (s)."""

    rotor = paper_rotor("table3", clearance=SMALL)
    sweeps, seconds = {}, {}
    for name, study in STUDIES.items():
        for H in study["loads"]:
            sweeps[name, H] = _timed(seconds, (name, H), lambda: bifurcation(
                rotor, name, study["values"], speed=STUDY3_SPEED, H=H, **STUDY3_SWEEP))
    return sweeps, seconds


def study5_extra_sweeps():
    """The ball study at 1000 rad/s (``{H: Bifurcation}``) and at 1325 rad/s with 50 µm, H = 0 (no exponents)."""

    values = STUDIES["n_balls"]["values"]
    rotor = paper_rotor("table3", clearance=SMALL)
    alt = {H: bifurcation(rotor, "n_balls", values, speed=STUDY3_ALT_SPEED, H=H, **STUDY3_SWEEP)
           for H in STUDIES["n_balls"]["loads"]}
    stated = bifurcation(paper_rotor("table3", clearance=STATED), "n_balls", values, speed=STUDY3_SPEED, H=0.0,
                         **{**STUDY3_SWEEP, "lyapunov": False})
    return alt, stated


#: The audit's sweeps of Studies 3 and 5 at Table 3's 50 µm: the stiffness at the paper's printed
#: resolution, 0.1e9, with 1.05e9 added so that Table 5's [1, 1.1] holds three values; all the ball numbers.
#: (The clearance study sweeps the clearance itself: it is the same sweep at either clearance.)
STATED_STUDIES = {"contact_stiffness": np.union1d(np.round(np.arange(0.1e9, 8.001e9, 0.1e9), 3), [1.05e9]),
                  "n_balls": STUDIES["n_balls"]["values"]}
#: The audit's resonance sweeps: 500-1000 rad/s at Study 1's 25 rad/s, for the two loads Study 1 lacks.
RESONANCE_SPEEDS = np.arange(500.0, 1001.0, 25.0)
RESONANCE_LOADS = (1.0, 1.5)
#: The audit's orbit runs for Fig. 19's "approximately circular with many balls": ball numbers, loads.
ROUND_BALLS = (20, 25, 30)


def study3_stated_sweeps():
    """Studies 3 and 5 at 50 µm for the audit: ``{(name, H): Bifurcation}`` over :data:`STATED_STUDIES`
    at 1325 rad/s (Lyapunov exponents on, as at 5 µm), and wall times (s)."""

    rotor = paper_rotor("table3", clearance=STATED)
    sweeps, seconds = {}, {}
    for name, values in STATED_STUDIES.items():
        for H in STUDIES[name]["loads"]:
            sweeps[name, H] = _timed(seconds, (name, H), lambda: bifurcation(
                rotor, name, values, speed=STUDY3_SPEED, H=H, **STUDY3_SWEEP))
    return sweeps, seconds


def resonance_sweeps():
    """Speed sweeps ``{(clearance, H): Bifurcation}`` over :data:`RESONANCE_SPEEDS` at H = 1 and 1.5, both
    clearances, without Lyapunov exponents (only the orbit size is read), and wall times (s).
    With Study 1's H = 0 and 0.4 they give the primary resonance at the paper's four loads (Fig. 9)."""

    sweeps, seconds = {}, {}
    for c in (STATED, SMALL):
        rotor = paper_rotor("table3", clearance=c)
        for H in RESONANCE_LOADS:
            sweeps[c, H] = _timed(seconds, (c, H), lambda: bifurcation(
                rotor, "speed", RESONANCE_SPEEDS, H=H, **{**STUDY1_SWEEP, "lyapunov": False}))
    return sweeps, seconds


def round_orbit_runs(clearance: float = SMALL, speed: float = STUDY3_SPEED) -> dict:
    """Cached runs (``simulate(..., cache=True)``, 300 revolutions, 200 discarded) of disc 1 at the ball
    numbers :data:`ROUND_BALLS`, without and with the ball study's maneuver:
    ``{(n_balls, H): TimeResponse}``."""

    return {(n, H): simulate(paper_rotor("table3", clearance=clearance, n_balls=n), speed, H=H,
                             revolutions=300, discard=200, record=["disc1"], cache=True)
            for n in ROUND_BALLS for H in STUDIES["n_balls"]["loads"]}


def longer_runs(clearance: float, H: float, speeds, revolutions: int = 1200, discard: int = 1100,
                lyapunov_revolutions: int = 400) -> dict:
    """Study 1's undecided speeds again, each a longer cached run from the static equilibrium
    (``simulate(..., cache=True)``) and a Lyapunov estimate four times as long (its standard error
    about half): ``{speed: MotionClass}`` of disc 1. A fresh start may settle on another
    attractor than the sweep's continuation did."""

    rotor = paper_rotor("table3", clearance=clearance)
    out = {}
    for w in speeds:
        resp = simulate(rotor, float(w), H=H, revolutions=revolutions, discard=discard, record=["disc1"], cache=True)
        out[float(w)] = classify_response(resp, "disc1", lyapunov=True, lyapunov_revolutions=lyapunov_revolutions,
                                          cache=True)
    return out


def audit_sweeps() -> dict:
    """Every sweep the audit judges on, from the cache: ``{"study1", "study2", "study3", "study3_stated",
    "resonance": {key: Bifurcation}}`` (:func:`study1_sweeps` and the others)."""
    return {"study1": study1_sweeps()[0], "study2": study2_sweeps()[0], "study3": study3_sweeps()[0],
            "study3_stated": study3_stated_sweeps()[0], "resonance": resonance_sweeps()[0]}


def study1_sweep(clearance: float, H: float):
    """One of Study 1's sweeps (:func:`study1_sweeps`), from the cache."""
    return bifurcation(paper_rotor("table3", clearance=clearance), "speed", STUDY1_SPEEDS, H=H, **STUDY1_SWEEP)


#: The sweep families of the book, as the Performance appendix reports their cost.
SWEEP_FAMILIES = ("Study 1 (speed)", "Study 2 (speed, load factor)", "Studies 3-5 (bearing parameters)",
                  "Study 5 (second speed, stated clearance)")


def sweep_costs(*, cache: bool = True) -> dict:
    """What the book's sweeps cost when they were computed, per family (:data:`SWEEP_FAMILIES`).

    ``{family: dict(sweeps, values, with_exponents, extended, seconds)}``: the number of sweeps and of
    values, the values with Lyapunov exponents, the values run on while still settling
    (``Bifurcation.settling_counts()["extended"]``), and the sum of ``Bifurcation.compute_seconds`` (one
    core, measured when each value was computed). Reading the 21 sweeps from the cache takes seconds,
    so the summary is kept in the cache too (namespace ``"sweep-costs"``), under a key that covers the
    sweeps' code (the cache's fingerprint) and this module's source.
    """
    def compute():
        alt, stated = study5_extra_sweeps()
        families = dict(zip(SWEEP_FAMILIES, (study1_sweeps()[0], study2_sweeps()[0], study3_sweeps()[0],
                                             {**{H: b for H, b in alt.items()}, "stated": stated})))
        rows = np.array([[len(sweeps), sum(b.values.size for b in sweeps.values()),
                          sum(b.values.size for b in sweeps.values() if b.settings["lyapunov"]),
                          sum(b.settling_counts()["extended"] for b in sweeps.values()),
                          sum(float(np.sum(b.compute_seconds)) for b in sweeps.values())]
                         for sweeps in families.values()], dtype=float)
        return {"rows": rows}

    inputs = {"f": sweep_costs, "code": source_fingerprint(("figures/study_sweeps.py",)), "families": list(SWEEP_FAMILIES)}
    rows = cached("sweep-costs", inputs, compute, expect={"rows": (len(SWEEP_FAMILIES), 5)}, enabled=cache)["rows"]
    names = ("sweeps", "values", "with_exponents", "extended")
    return {family: {**{k: int(v) for k, v in zip(names, row[:4])}, "seconds": float(row[4])}
            for family, row in zip(SWEEP_FAMILIES, rows)}
