"""What each explorer of the book shows: its sliders, its state function and its panels.

An explorer is described once, as a :class:`Spec`: its sliders (:class:`Axis`, with the
grid of values the static book precomputes), a *state function* (slider values -> the
arrays and the texts that its panels draw) and a layout (:class:`Panel` figures and the
:class:`Glyph` series drawn in them). :mod:`rotorlab.figures.explorers_web` evaluates a spec on
its grid and draws it with Bokeh, in the static book and in a live kernel.

This is the one description of each of these explorers: the static book's grid, the live
explorer of a kernel (:class:`rotorlab.figures.explorers_web.LiveExplorer`) and the two explorers
the book drives from code (:class:`rotorlab.figures.widgets.ModalExplorer`,
:class:`rotorlab.figures.explorers_study.StudyExplorer`) all compute through the state functions
here and draw the same panels. ``tests/test_explorers_web.py`` and ``tests/test_explorers_model.py``
hold the states against independent computations and closed forms.

Examples
--------
>>> state = newmark_state(beta=0.25, gamma=0.5, steps_per_period=16)
>>> sorted(state["series"])
['computed', 'error', 'exact']
>>> "amplitude 1," in state["texts"]["heading"]     # the trapezoidal rule conserves energy
True
>>> SPECS["bearing"]().axes[1].name
'n_balls'
"""
from __future__ import annotations

import functools
import hashlib
import inspect
import math
from dataclasses import dataclass, field, replace

import numpy as np
from matplotlib.colors import to_hex

from .. import _checks
from .._errors import ConvergenceError
from ..bearing import BallBearing
from ..classify_rotor import classify_response, vc_ratios
from ..equilibrium import static_equilibrium
from ..jeffcott import CAGES, paper_jeffcott
from ..loads import flight_speed
from ..maneuvers import level_turn, pull_up, roll
from ..modal import campbell, modal
from ..newmark import RecordPlan, oscillator_equations
from ..newmark_fast import newmark_fast
from ..operating_point import DEFAULT_BETA, DEFAULT_GAMMA, DEFAULT_STEPS_PER_REV
from ..presets import paper_rotor, preset_parameters
from ..simulate import min_steps_per_rev, simulate
from ..spectrum import combination_orders, orbit, spectrum
from .plotting import _interpolated_shape
from .plotting_nonlinear import KIND_COLORS as _MATPLOTLIB_KIND_COLORS
from .plotting_nonlinear import KIND_MARKERS_BOKEH as _KIND_MARKERS_BOKEH

UM = 1e6
FW_COLOR, BW_COLOR = "#d62728", "#1f77b4"
#: The motion classes' colours of the book's matplotlib figures, as hex strings for Bokeh.
KIND_COLORS = {str(kind): to_hex(color) for kind, color in _MATPLOTLIB_KIND_COLORS.items()}
#: Their marker shapes (Bokeh names), the same shapes as the matplotlib figures'.
KIND_MARKERS = {str(kind): marker for kind, marker in _KIND_MARKERS_BOKEH.items()}


# ----------------------------------------------------------------------------- description
@dataclass
class Axis:
    """One slider: parameter ``name``, its grid ``values`` and the label shown for each."""

    name: str
    label: str
    values: list
    base: object
    fmt: str = "{:g}"
    step: float = None       # live slider step (None: integers step by 1, floats by a fortieth of the range)
    log: bool = False        # live slider on a log scale
    scale: float = 1.0       # shown value = SI value * scale (the label's unit, e.g. 1e6 for µm); step in it

    def labels(self):
        return [self.fmt.format(v * self.scale if self.scale != 1.0 else v) for v in self.values]

    @property
    def choices(self) -> bool:
        """True for a choice among named options (strings): buttons live, an index slider static."""
        return isinstance(self.values[0], str)

    def index_of(self, value, rel_tol=1e-9):
        """Index of the grid value equal to ``value`` (numbers to ``rel_tol``), or None."""
        for i, v in enumerate(self.values):
            if self.choices:
                if v == value:
                    return i
            elif not isinstance(value, str) and math.isclose(float(v), float(value), rel_tol=rel_tol,
                                                                abs_tol=1e-15):
                return i
        return None

    @property
    def base_index(self) -> int:
        if self.choices:
            return self.values.index(self.base)
        return int(np.argmin([abs(float(v) - float(self.base)) for v in self.values]))


@dataclass
class Glyph:
    """One drawn series: ``kind`` is a Bokeh glyph method (line, scatter, varea, ...)."""

    panel: str
    series: str
    kind: str
    fields: dict            # glyph argument -> column name, e.g. {"x": "x", "y": "y"}
    style: dict = field(default_factory=dict)


@dataclass
class Panel:
    """One Bokeh figure."""

    name: str
    x_label: str
    y_label: str
    width: int = 420
    height: int = 300
    y_log: bool = False
    x_range: tuple = None
    match_aspect: bool = False
    title: str = None        # a key of the state's texts, else a fixed title
    y_range: tuple = None    # a fixed vertical range (the modal shapes: symmetric, the same for every mode)
    y_tick_scale: float = None   # tick labels show y / y_tick_scale (e.g. 1e6: N/m read as MN/m)


@dataclass
class Spec:
    """An explorer for the browser: its axes, its state function, its panels and glyphs."""

    name: str
    state: object                         # callable(**values) -> {"series": {...}, "texts": {...}}
    axes: list
    panels: list
    glyphs: list
    rows: list                            # panel names, row by row
    heading: str = "heading"              # the text key shown above the figure
    blocks: list = None                   # lists of axis names; None = the full tensor grid
    thin: dict = None                     # series -> keep every n-th point in the browser (page weight)


# ----------------------------------------------------------------------------- state functions
def _nan_join(pieces):
    """Concatenate 1-D arrays with a NaN between them (Bokeh breaks a line at NaN)."""
    out = []
    for p in pieces:
        out.extend([np.asarray(p, dtype=float), [np.nan]])
    return np.concatenate(out[:-1]) if out else np.zeros(0)


@functools.lru_cache(maxsize=64)
def _table1_rotor(support_stiffness):
    """The modal rotor on these supports, built once (its speed-independent matrices are reused)."""

    return paper_rotor("table1", support_stiffness=support_stiffness)


@functools.lru_cache(maxsize=64)
def _campbell(support_stiffness, max_speed, n_speeds, n_modes):

    return campbell(_table1_rotor(support_stiffness), np.linspace(0.0, max_speed, n_speeds), n_modes=n_modes)


def modal_state(support_stiffness, speed, max_speed=2500.0, n_speeds=26, n_modes=6):
    """Campbell diagram over ``0 ... max_speed`` and the first four mode shapes at ``speed`` of ``paper_rotor("table1")``
    on supports of stiffness ``support_stiffness`` (N/m)."""

    rotor = _table1_rotor(float(support_stiffness))
    speeds = np.linspace(0.0, max_speed, n_speeds)
    camp = _campbell(float(support_stiffness), float(max_speed), int(n_speeds), int(n_modes))
    f = camp.frequencies_hz
    fw = camp.whirl == "FW"
    series = {"campbell_fw": {"x": _nan_join([speeds] * f.shape[1]),
                              "y": _nan_join([np.where(fw[:, k], f[:, k], np.nan) for k in range(f.shape[1])])},
              "campbell_bw": {"x": _nan_join([speeds] * f.shape[1]),
                              "y": _nan_join([np.where(~fw[:, k], f[:, k], np.nan) for k in range(f.shape[1])])},
              "one_x": {"x": np.array([0.0, max_speed]), "y": np.array([0.0, max_speed / (2 * np.pi)])}}
    modes = modal(rotor, speed, n_modes=n_modes)
    fm = modes.frequencies_hz
    series["markers"] = {"x": np.full(len(fm), float(speed)), "y": np.asarray(fm, dtype=float)}
    series["speed_line"] = {"x": np.array([speed, speed], dtype=float), "y": np.array([0.0, 1.05 * np.nanmax(f)])}
    texts = {"heading": f"paper_rotor('table1'), k_s = {support_stiffness:.2e} N/m, at {speed:.0f} rad/s "
                        f"({speed * 60 / (2 * np.pi):.0f} r/min)"}
    for k in range(4):
        zq, X, Y = _interpolated_shape(rotor, modes.shapes[:, k], 11)
        Xr = X * np.exp(-1j * np.angle(X[np.argmax(np.abs(X))]))
        Yr = Y * np.exp(-1j * np.angle(Y[np.argmax(np.abs(Y))]))
        series[f"shape{k}"] = {"z": np.asarray(zq, dtype=float), "x": Xr.real, "y": Yr.real}
        texts[f"shape{k}"] = f"mode {k + 1}: {fm[k]:.1f} Hz {modes.whirl[k]}"
    return {"series": series, "texts": texts}


def bearing_state(clearance, n_balls, offset, contact_stiffness=5e9, cage_angle_deg=0.0, n_points=61, n_cage=16):
    """One ball bearing with the paper's raceways (Table 3), the shaft ``offset`` (m) below the ring's centre.

    The load on each ball (as radial spokes), and the bearing's vertical force and tangent
    stiffness ``k_yy`` against the downward displacement, at the cage angle ``cage_angle_deg``
    (line) and over all cage angles of one ball pitch (band: the varying compliance).
    """

    p = preset_parameters("table3")
    b = BallBearing(1, "ring1", int(n_balls), contact_stiffness, clearance, p["inner_race_radius"],
                    p["outer_race_radius"])
    cage0 = math.radians(cage_angle_deg)
    angles, loads = b.ball_loads(0.0, -offset, cage_angle=cage0)
    force = np.asarray(b.force(0.0, -offset, cage_angle=cage0))
    k_now = b.tangent_stiffness(0.0, -offset, cage_angle=cage0)[1, 1]
    top = max(float(np.max(loads)), 1.0)
    # ball loads as radial spokes (ball at angle theta, load Q: from the ring at radius 1 inwards... drawn outwards)
    spokes_x = _nan_join([[math.cos(a), (1 + q / top) * math.cos(a)] for a, q in zip(angles, loads)])
    spokes_y = _nan_join([[math.sin(a), (1 + q / top) * math.sin(a)] for a, q in zip(angles, loads)])
    d = np.linspace(0.0, 1.5e-4, n_points)
    pitch = 2 * np.pi / n_balls
    cages = cage0 + pitch * np.arange(n_cage + 1) / n_cage
    F, K = b.vertical_curves(d, cages)
    n_loaded = int((loads > 0).sum())
    series = {"balls": {"x": np.cos(angles), "y": np.sin(angles), "load": np.asarray(loads, dtype=float)},
              "spokes": {"x": spokes_x, "y": spokes_y},
              "force": {"x": d * UM, "y": F[0], "lo": F.min(axis=0), "hi": F.max(axis=0)},
              "stiffness": {"x": d * UM, "y": K[0], "lo": K.min(axis=0), "hi": K.max(axis=0)},
              "force_now": {"x": np.array([offset * UM]), "y": np.array([force[1]])},
              "stiffness_now": {"x": np.array([offset * UM]), "y": np.array([k_now])},
              "gap": {"x": np.array([0.0, clearance * UM]), "lo": np.zeros(2), "hi": np.full(2, 1.0)}}
    texts = {"heading": f"k_c = {contact_stiffness:.2e} N/m^1.5, δ₀ = {clearance * UM:.0f} µm, {n_balls} balls, "
                        f"offset {offset * UM:.0f} µm down, cage angle {cage_angle_deg:.0f}° (ball 1 from +x)",
             "balls": f"{n_loaded} of {n_balls} balls loaded, largest {float(np.max(loads)):.0f} N",
             "force": f"bearing force {force[1]:.0f} N up", "stiffness": f"k_yy = {k_now / 1e6:.0f} MN/m"}
    return {"series": series, "texts": texts}


def maneuver_state(H, yaw_rate, speed=1500.0, revolutions=200, discard=160, points_per_rev=32):
    """A level turn: the static deflection of ``paper_rotor("table3")`` and the orbit of disc 1.

    The static equilibrium under gravity and the maneuver load, as the shaft's deflected line in
    ``x`` and in ``y``; the orbit of disc 1 from a run that starts at that equilibrium, with its
    once-per-revolution points, and the class of its motion. ``H = 0`` keeps the yaw rate (a yaw
    on the spot), unlike :func:`maneuvers_state`, whose ``H = 0`` is straight flight.
    """

    rotor = paper_rotor("table3")
    eq = static_equilibrium(rotor, H=H, speed=speed, yaw_rate=yaw_rate)
    resp = simulate(rotor, speed, H=H, revolutions=revolutions, discard=discard, yaw_rate=yaw_rate,
                    initial_state=eq.state, record=["disc1"])
    z = np.asarray(rotor.node_positions, dtype=float)
    nodes = [f"node{i}" for i in range(1, rotor.n_nodes + 1)]
    series = {}
    for d in ("x", "y"):
        series[f"shaft_{d}"] = {"x": z, "y": np.array([eq.displacement(n, d) for n in nodes]) * UM}
        series[f"rings_{d}"] = {"x": np.array([z[r.node - 1] for r in rotor.rings]),
                                "y": np.array([eq.displacement(r.name, d) for r in rotor.rings]) * UM}
    x, y = resp.orbit("disc1")
    step = max(1, len(x) // ((revolutions - discard) * points_per_rev))
    series["orbit"] = {"x": x[::step] * UM, "y": y[::step] * UM}
    p = resp.poincare("disc1") * UM
    series["poincare"] = {"x": p[:, 0], "y": p[:, 1]}
    series["equilibrium"] = {"x": np.array([eq.displacement("disc1", "x")]) * UM,
                             "y": np.array([eq.displacement("disc1", "y")]) * UM}
    V = flight_speed(H, yaw_rate, rotor.gravity)
    motion = classify_response(resp, "disc1")
    # H = 0 keeps the yaw rate here (a yaw on the spot); the Other-maneuvers explorer's H = 0 is straight flight
    texts = {"heading": f"H = {H:.2f}, ω_y = {yaw_rate:.2f} rad/s: flight speed V = Hg/ω_y = {V:.0f} m/s; "
                        f"disc 1 at Ω = {speed:.0f} rad/s, revolutions {discard}-{revolutions}; "
                        f"motion: {motion.label}"
                        + (". H = 0 keeps the yaw here: a yaw on the spot (V = 0, the gyroscopic moment J_p Ω ω_y, "
                           "no side load), not the straight flight of the Other-maneuvers explorer" if H == 0 else "")}
    return {"series": series, "texts": texts}


def newmark_state(beta, gamma, steps_per_period, n_periods=20, max_points=400):
    """Newmark-beta on ``u'' + omega^2 u = 0`` (period 1 s, from ``u = 1, u' = 0``) against ``cos(omega t)``.

    The error curve is reduced to at most ``max_points`` points by keeping the
    largest error of each block of steps (the envelope the eye reads).
    """

    omega = 2.0 * np.pi
    n = int(steps_per_period)
    dt = 1.0 / n
    eqs = oscillator_equations(mass=1.0, damping=0.0, stiffness=omega**2)
    plan = RecordPlan(n_steps=n_periods * n, start=0, decimate=1, steps_per_rev=n, first_rev=0)
    out = newmark_fast(eqs, np.array([1.0]), np.array([0.0]), 0.0, dt, plan, beta, gamma)
    t = dt * np.arange(plan.n_steps + 1)
    u = np.append(out.q_record[:, 0], out.q[0])
    error = np.abs(u - np.cos(omega * t))
    amplitude = float(np.hypot(out.q[0], out.v[0] / omega))
    phase = float(np.arctan2(out.v[0] / omega, out.q[0]))
    last = t >= n_periods - 2.0 - 1e-12
    block = max(1, math.ceil((len(t) - 1) / max_points))
    e = error[1:]
    n_blocks = math.ceil(len(e) / block)
    pad = np.full(n_blocks * block - len(e), -np.inf)
    env = np.max(np.concatenate([e, pad]).reshape(n_blocks, block), axis=1)
    t_env = t[1:][np.minimum(np.arange(n_blocks) * block + block - 1, len(e) - 1)]
    fine = np.linspace(n_periods - 2.0, n_periods, 200)
    bound = max(1.2, min(float(np.max(np.abs(u[last]))) * 1.1, 1e12))
    series = {"exact": {"x": fine, "y": np.cos(omega * fine)},
              "computed": {"x": t[last], "y": np.clip(u[last], -bound, bound)},
              "error": {"x": t_env, "y": np.clip(env, 1e-17, 1e30)}}     # float32 in the page: no overflow
    texts = {"heading": f"β = {beta:.3f}, γ = {gamma:.2f}, ωΔt = {omega * dt:.3f}: after {n_periods} periods "
                        f"amplitude {amplitude:.4g}, phase lag {math.degrees(phase):.1f}°; "
                        f"largest error {error.max():.2e}"}
    return {"series": series, "texts": texts}


#: Revolutions a run may add, 300 at a time, while its verdict says it is still settling (as the
#: sweeps' run-on, :data:`rotorlab.sweeps.MAX_EXTENSION`, shorter: an explorer state must stay cheap).
RUN_ON = 900


def settled_run(rotor, speed, H, *, revolutions=300, discard=200, steps_per_rev=DEFAULT_STEPS_PER_REV,
                part="disc1", initial_state=None, run_on=RUN_ON):
    """One explorer run, run on until its verdict has settled: ``(response, motion)``.

    The run is classified with the Lyapunov exponent where the strobe points are neither
    periodic nor a VC torus (:func:`rotorlab.classify_response` with ``lyapunov=True``).
    While the verdict is *transient* (still settling: a decaying free line, a drifting
    exponent, an aliased long period) the rotor runs on from its final state,
    ``revolutions`` at a time, as a sweep does (:func:`rotorlab.sweeps.run_chunk`), while the
    added revolutions stay within ``run_on``; the verdict's ``extension`` says how many were added.

    Examples
    --------
    >>> rotor = paper_rotor("table3", clearance=5e-5)
    >>> resp, motion = settled_run(rotor, 1000.0, 0.0)
    >>> motion.kind, motion.extension               # chaos at Table 3's clearance, decided at once
    ('chaotic', 0)
    """
    run_on = _checks.integer("run_on", run_on, minimum=0)
    run = dict(H=H, revolutions=revolutions, discard=discard, steps_per_rev=steps_per_rev, record=[part])
    resp = simulate(rotor, speed, initial_state=initial_state, **run)
    extension = 0
    while True:
        may_run_on = extension + revolutions <= run_on
        motion = classify_response(resp, part, lyapunov=True, settling_only=may_run_on)
        if not (may_run_on and motion.transient):
            break
        resp = simulate(rotor, speed, initial_state=resp.final_state, **run)
        extension += revolutions
    return resp, replace(motion, extension=extension)


def motion_words(motion, revolutions: int = 300) -> str:
    """The class of an explorer state in words a reader of the book knows (the class name stays beside it).

    Examples
    --------
    >>> from rotorlab import MotionClass
    >>> motion_words(MotionClass("vc-quasi-periodic", period=2))
    "two-branch VC torus (the paper's period-2)"
    >>> motion_words(MotionClass("unsettled", extension=900))
    'still settling after 1200 revolutions'
    """
    kind, period = str(motion.kind), motion.period or 1
    if kind == "vc-quasi-periodic":
        return ("VC torus, locked to the rotation and the ball passing (the paper's period-1)" if period == 1
                else f"{'two' if period == 2 else period}-branch VC torus (the paper's period-{period})")
    if kind == "periodic":
        if period <= 4:
            return f"periodic, repeats every {period} revolution{'s' if period > 1 else ''}"
        return (f"repeats only every {period} revolutions: a long period that a VC torus mimics "
                f"when f_vc is nearly a multiple of f_r, not a period of the rotor")
    if kind == "quasi-periodic":
        return "quasi-periodic: a free whirl beside the rotation"
    if kind == "chaotic":
        return "chaotic: a positive Lyapunov exponent"
    if kind == "unsettled":
        return f"still settling after {revolutions + (motion.extension or 0)} revolutions"
    alias = getattr(motion, "alias_period", None)
    reason = getattr(motion, "reason", "") or ""
    if "disagree" in reason and "free line" in reason:
        return "undecided: its spectrum shows a steady free whirl, its Lyapunov exponent says locked"
    return ("undecided: not periodic, not a torus, not clearly chaotic"
            + (f" (nearly repeats every {alias} revolutions)" if alias else ""))


@dataclass(frozen=True)
class StudyRun:
    """One run of the study explorer (:func:`study_run`): the rotor, its response and the verdict.

    ``response`` and ``motion`` are None, and ``error`` holds the solver's message, when the
    Newton iteration of a step failed.
    """

    speed: float
    H: float
    rotor: object
    response: object
    motion: object
    revolutions: int
    discard: int
    steps_per_rev: int
    part: str
    error: str = None

    @property
    def vc_ratio(self) -> float:
        """``f_vc / f_r = N_b R_i / (R_i + R_o)`` of the rotor's first bearing."""
        return float(vc_ratios(self.rotor)[0])


def study_run(speed, H, clearance, contact_stiffness, n_balls, *, revolutions=300, discard=200,
              steps_per_rev=DEFAULT_STEPS_PER_REV, part="disc1", initial_state=None, run_on=RUN_ON):
    """Run ``paper_rotor("table3")`` with these bearing parameters at one operating point (:func:`settled_run`).

    ``initial_state`` None starts at the static equilibrium; a state (a previous run's
    ``final_state``) continues from it, as within a sweep chunk. The time step is raised to
    :func:`rotorlab.min_steps_per_rev` where a large ball number needs it.

    Examples
    --------
    >>> run = study_run(1100.0, 0.0, 5e-6, 5e9, 9)
    >>> run.motion.label, round(run.vc_ratio, 4)       # a period-doubled VC torus; 9 R_i / (R_i + R_o)
    ('vc-quasi-periodic, period-2', 2.8266)
    """
    rotor = paper_rotor("table3", clearance=clearance, contact_stiffness=contact_stiffness, n_balls=int(n_balls))
    steps = max(steps_per_rev, min_steps_per_rev(rotor))
    common = dict(speed=speed, H=H, rotor=rotor, revolutions=revolutions, discard=discard, steps_per_rev=steps,
                  part=part)
    try:
        resp, motion = settled_run(rotor, speed, H, revolutions=revolutions, discard=discard, steps_per_rev=steps,
                                   part=part, initial_state=initial_state, run_on=run_on)
    except ConvergenceError as exc:
        return StudyRun(response=None, motion=None, error=str(exc), **common)
    return StudyRun(response=resp, motion=motion, **common)


def study_view(run, orbit_revolutions=10, points_per_rev=64, max_order=5.0):
    """What the study explorer draws of a :class:`StudyRun`: orbit, Poincare section, spectrum and class.

    The heading names the class in words (:func:`motion_words`) beside the classifier's label.
    """
    b = run.rotor.ball_bearings[0]
    vc, part, revolutions, discard = run.vc_ratio, run.part, run.revolutions, run.discard
    setting = (f"Ω = {run.speed:.0f} rad/s, H = {run.H:.2f}, δ₀ = {b.clearance * UM:g} µm, "
               f"k_c = {b.contact_stiffness / 1e9:g}·10⁹ N/m^1.5, N_b = {int(b.n_balls)} (f_vc = {vc:.4f} f_r)")
    if run.response is None:
        empty = {"x": np.zeros(0), "y": np.zeros(0)}
        return {"series": {"orbit": empty, "section": empty, "spectrum": empty, "vc": empty},
                "texts": {"heading": f"{setting}: the solver failed ({run.error[:120]})", "kind": "indeterminate"}}
    resp, motion = run.response, run.motion
    spec = spectrum(resp, part, "x")
    orb = orbit(resp, part, revolutions=min(orbit_revolutions, revolutions - discard))
    step = max(1, run.steps_per_rev // points_per_rev)
    pts = resp.poincare(part) * UM
    sel = spec.order <= max_order
    amp = spec.amplitude[sel] * UM
    top = float(np.max(spec.amplitude[1:])) * UM
    floor = top * 1e-5 if top > 0 else 1e-12
    lines = [o for o in combination_orders([vc], 1, max_order) if o > 0 and abs(o - round(o)) > 1e-9]
    series = {"orbit": {"x": orb.x[::step] * UM, "y": orb.y[::step] * UM},
              "section": {"x": pts[:, 0], "y": pts[:, 1]},
              "spectrum": {"x": spec.order[sel], "y": np.maximum(amp, floor)},
              "vc": {"x": _nan_join([[o, o] for o in lines]),
                     "y": _nan_join([[floor, 3 * top if top > 0 else 1.0] for _ in lines])}}
    last = revolutions + motion.extension
    texts = {"heading": f"{setting}: {motion_words(motion, revolutions)} [{motion.label}, revolutions "
                        f"{last - revolutions + discard}-{last}]",
             "kind": motion.kind, "words": motion_words(motion, revolutions)}
    return {"series": series, "texts": texts}


def study_state(speed, H, clearance, contact_stiffness, n_balls, revolutions=300, discard=200,
                steps_per_rev=DEFAULT_STEPS_PER_REV, orbit_revolutions=10, points_per_rev=64, part="disc1",
                max_order=5.0, initial_state=None, run_on=RUN_ON):
    """Orbit, Poincare section, spectrum and class at one operating point: :func:`study_view` of :func:`study_run`.

    The run goes on until its verdict has settled (:func:`settled_run`); ``initial_state``
    continues from a previous run's final state (:class:`rotorlab.figures.explorers_study.StudyExplorer`'s
    "continue from the last run"), None starts at the static equilibrium (every grid state).
    """
    run = study_run(speed, H, clearance, contact_stiffness, n_balls, revolutions=revolutions, discard=discard,
                    steps_per_rev=steps_per_rev, part=part, initial_state=initial_state, run_on=run_on)
    return study_view(run, orbit_revolutions=orbit_revolutions, points_per_rev=points_per_rev, max_order=max_order)


def jeffcott_state(speed, clearance, damping_ratio, cage, revolutions=300, discard=200, orbit_revolutions=16,
                   points_per_rev=32, max_order=5.0):
    """The Jeffcott rotor on the paper's bearing (:func:`rotorlab.jeffcott.paper_jeffcott`): orbit, spectrum of the
    disc's vertical motion on the order axis, and Poincare section."""

    rotor = paper_jeffcott(clearance=clearance, damping_ratio=damping_ratio)
    resp = simulate(rotor, speed, revolutions=revolutions, discard=discard, cage=cage)
    motion = classify_response(resp, "disc")
    o = orbit(resp, "disc", revolutions=min(orbit_revolutions, revolutions - discard))
    step = max(1, len(o.x) // (min(orbit_revolutions, revolutions - discard) * points_per_rev))
    spec = spectrum(resp, "disc", "y")
    keep = spec.order <= max_order
    p = resp.poincare("disc") * UM
    series = {"orbit": {"x": o.x[::step] * UM, "y": o.y[::step] * UM},
              "spectrum": {"x": spec.order[keep], "y": np.maximum(spec.amplitude[keep], 1e-12) * UM},
              "section": {"x": p[:, 0], "y": p[:, 1]}}
    texts = {"heading": f"Jeffcott rotor on the paper's bearing: Ω = {speed:.0f} rad/s, δ₀ = {clearance * UM:.1f} µm, "
                        f"ζ = {damping_ratio:.3f}, cage {cage}", "orbit": f"orbit: {motion.label}"}
    return {"series": series, "texts": texts}


@functools.lru_cache(maxsize=1)
def _table3_rotor():

    return paper_rotor("table3")


def maneuvers_state(kind, H, rate, speed):
    """Static deflection and bearing loads of ``paper_rotor("table3")`` under a level turn, a pull-up or a roll.

    ``rate`` is the yaw rate of a level turn, the pitch rate of a pull-up or the roll rate (rad/s);
    a roll ignores ``H`` (a roll about the shaft axis has no load), and ``H = 0`` is straight flight
    whatever the rate. The static equilibrium only: no vibration, so no motion class.

    Examples
    --------
    >>> state = maneuvers_state("pull_up", 2.0, 0.05, 1000.0)
    >>> round(float(state["series"]["load_y"]["top"][0]), 1)      # (1 + H) times the weight it carries
    465.5
    """

    rotor = _table3_rotor()
    g = rotor.gravity
    maneuver = {"level_turn": lambda: level_turn(H, yaw_rate=rate, gravity=g),
                "pull_up": lambda: pull_up(H, pitch_rate=rate, gravity=g), "roll": lambda: roll(rate)}[kind]()
    eq = static_equilibrium(rotor, speed=speed, maneuver=maneuver)
    z = np.asarray(rotor.node_positions, dtype=float)
    series = {}
    for d in ("x", "y"):
        series[f"shaft_{d}"] = {"x": z, "y": np.array([eq.q[rotor.dofs.index(f"node{i + 1}", d)]
                                                       for i in range(len(z))]) * UM}
    names = list(eq.contact_forces)
    f = np.array([eq.contact_forces[n] for n in names], dtype=float)
    pos = np.arange(1, len(names) + 1, dtype=float)
    series["load_x"] = {"x": pos - 0.2, "top": f[:, 0]}
    series["load_y"] = {"x": pos + 0.2, "top": f[:, 1]}
    loads = ", ".join(f"{n} ({round(f[k, 0])}, {round(f[k, 1])}) N" for k, n in enumerate(names))
    texts = {"heading": f"{kind.replace('_', ' ')}, H = {H:.2f}, rate {rate:.3g} rad/s, Ω = {speed:.0f} rad/s "
                        f"(a roll ignores H; H = 0 is straight flight, whatever the rate, unlike the level-turn "
                        f"explorer of the maneuver chapter, where H = 0 is a yaw on the spot); static equilibrium "
                        f"only, no vibration computed, so no motion class; "
                        f"forces on the shaft (F_x, F_y): {loads}",
             "loads": "F_x (blue), F_y (orange)"}
    return {"series": series, "texts": texts}


# ----------------------------------------------------------------------------- the explorers
def _log_values(lo_exp, hi_exp, per_decade):
    n = int(round((hi_exp - lo_exp) * per_decade)) + 1
    return [float(f"{v:.3g}") for v in np.logspace(lo_exp, hi_exp, n)]


def _with(values, extra):
    return sorted(set(float(v) for v in values) | {float(extra)})


def modal_spec(support_stiffness=2.5e6, speed=2000 * 2 * np.pi / 60, grid=None):
    grid = grid or {}
    axes = [Axis("support_stiffness", "support stiffness k_s (N/m)",
                 grid.get("support_stiffness", _with(_log_values(6, 9, 4), support_stiffness)), support_stiffness,
                 "{:.2e}", step=0.25, log=True),
            Axis("speed", "spin speed Ω (rad/s)", grid.get("speed", _with(np.arange(0.0, 2501.0, 100.0), speed)),
                 speed, "{:.0f}", step=10.0)]
    panels = [Panel("campbell", "speed Ω (rad/s)", "damped natural frequency (Hz)", width=860, height=320,
                    title="Campbell diagram (FW red, BW blue, dashed 1x)")] + \
             [Panel(f"shape{k}", "z (m)", "normalised amplitude", width=430, height=220, title=f"shape{k}",
                    y_range=(-1.15, 1.15))
              for k in range(4)]
    glyphs = [Glyph("campbell", "campbell_fw", "line", {"x": "x", "y": "y"}, {"color": FW_COLOR, "line_width": 2}),
              Glyph("campbell", "campbell_bw", "line", {"x": "x", "y": "y"}, {"color": BW_COLOR, "line_width": 2}),
              Glyph("campbell", "one_x", "line", {"x": "x", "y": "y"}, {"color": "black", "line_dash": "dashed"}),
              Glyph("campbell", "speed_line", "line", {"x": "x", "y": "y"}, {"color": "gray", "line_dash": "dotted"}),
              Glyph("campbell", "markers", "scatter", {"x": "x", "y": "y"},
                    {"size": 8, "fill_color": None, "line_color": "black"})]
    for k in range(4):
        glyphs += [Glyph(f"shape{k}", f"shape{k}", "line", {"x": "z", "y": "x"}, {"color": FW_COLOR}),
                   Glyph(f"shape{k}", f"shape{k}", "line", {"x": "z", "y": "y"},
                         {"color": BW_COLOR, "line_dash": "dashed"})]
    return Spec("modal", modal_state, axes, panels, glyphs, [["campbell"], ["shape0", "shape1"], ["shape2", "shape3"]])


def bearing_spec(clearance=5e-5, n_balls=9, offset=6e-5, contact_stiffness=5e9, cage_angle_deg=0.0, grid=None):
    grid = grid or {}
    axes = [Axis("clearance", "clearance δ₀ (m)", grid.get("clearance", _with(np.arange(0, 101, 10) * 1e-6, clearance)),
                 clearance, "{:.1e}"),
            Axis("n_balls", "balls N_b", grid.get("n_balls", sorted({4, 6, 8, 9, 12, 16, 20, 24, 30, int(n_balls)})),
                 n_balls, "{:d}"),
            Axis("offset", "shaft offset, down (m)", grid.get("offset", _with(np.arange(0, 151, 10) * 1e-6, offset)),
                 offset, "{:.1e}"),
            Axis("contact_stiffness", "contact constant k_c (10⁹ N/m^1.5)",
                 grid.get("contact_stiffness", _with([1e8, 3e8, 1e9, 2.5e9, 1e10], contact_stiffness)),
                 contact_stiffness, "{:g}", step=0.05, log=True, scale=1e-9),
            Axis("cage_angle_deg", "cage angle (°)", grid.get("cage_angle_deg", _with(np.arange(-40, 41, 5), cage_angle_deg)),
                 cage_angle_deg, "{:.0f}", step=1.0)]
    band = {"fill_alpha": 0.25, "fill_color": "#1f77b4"}
    panels = [Panel("balls", "", "", width=340, height=340, match_aspect=True, title="balls",
                    x_range=(-2.1, 2.1)),
              Panel("force", "downward shaft displacement (µm)", "force F_y (N)", width=520, height=200,
                    title="force"),
              Panel("stiffness", "downward shaft displacement (µm)", "stiffness k_yy (MN/m)", width=520, height=200,
                    title="stiffness", y_tick_scale=1e6)]
    glyphs = [Glyph("balls", "spokes", "line", {"x": "x", "y": "y"}, {"color": "#ff7f0e", "line_width": 4}),
              Glyph("balls", "balls", "scatter", {"x": "x", "y": "y"},
                    {"size": 9, "fill_color": "white", "line_color": "black"})]
    for name in ("force", "stiffness"):
        glyphs += [Glyph(name, name, "varea", {"x": "x", "y1": "lo", "y2": "hi"}, band),
                   Glyph(name, name, "line", {"x": "x", "y": "y"}, {"color": "#1f77b4"}),
                   Glyph(name, f"{name}_now", "scatter", {"x": "x", "y": "y"}, {"size": 7, "color": "black"})]
    # the bearing's shape (clearance x balls x offset), then the contact constant and the cage angle,
    # each against the offset, at the base bearing
    return Spec("bearing", bearing_state, axes, panels, glyphs, [["balls", ("force", "stiffness")]],
                blocks=[["clearance", "n_balls", "offset"], ["contact_stiffness", "offset"],
                        ["cage_angle_deg", "offset"]])


def maneuver_spec(H=0.4, yaw_rate=0.05, grid=None):
    grid = grid or {}
    axes = [Axis("H", "load factor H", grid.get("H", _with(np.arange(0.0, 3.01, 0.25), H)), H, "{:.2f}"),
            Axis("yaw_rate", "yaw rate ω_y (rad/s)", grid.get("yaw_rate", _with([0.01, 0.05, 0.1, 0.2, 0.3, 0.5],
                                                                               yaw_rate)), yaw_rate, "{:.2f}")]
    panels = [Panel("x", "z (m)", "static x (µm)", width=520, height=200),
              Panel("y", "z (m)", "static y (µm)", width=520, height=200),
              Panel("orbit", "disc 1: x (µm)", "y (µm)", width=400, height=400, match_aspect=True,
                    title="orbit of disc 1 (red: once per revolution; +: static equilibrium)")]
    glyphs = []
    for d in ("x", "y"):
        glyphs += [Glyph(d, f"shaft_{d}", "line", {"x": "x", "y": "y"}, {"color": "#1f77b4"}),
                   Glyph(d, f"shaft_{d}", "scatter", {"x": "x", "y": "y"}, {"size": 5, "color": "#1f77b4"}),
                   Glyph(d, f"rings_{d}", "scatter", {"x": "x", "y": "y"},
                         {"size": 9, "marker": "square", "color": "#ff7f0e"})]
    glyphs += [Glyph("orbit", "orbit", "line", {"x": "x", "y": "y"}, {"color": "#1f77b4", "line_width": 0.8}),
               Glyph("orbit", "poincare", "scatter", {"x": "x", "y": "y"}, {"size": 4, "color": "#d62728"}),
               Glyph("orbit", "equilibrium", "scatter", {"x": "x", "y": "y"},
                     {"size": 14, "marker": "cross", "color": "black"})]
    return Spec("maneuver", maneuver_state, axes, panels, glyphs, [[("x", "y"), "orbit"]])


def newmark_spec(beta=DEFAULT_BETA, gamma=DEFAULT_GAMMA, steps_per_period=20, grid=None):
    grid = grid or {}
    axes = [Axis("beta", "β", grid.get("beta", _with([0.01, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]
                                                       + [1 / 6], beta)), beta, "{:.3f}"),
            Axis("gamma", "γ", grid.get("gamma", _with([0.5, 0.55, 0.6, 0.75, 1.0], gamma)), gamma, "{:.2f}"),
            Axis("steps_per_period", "steps per period",
                 grid.get("steps_per_period", sorted({2, 3, 4, 6, 8, 12, 16, 20, 32, 50, 100, 200, int(steps_per_period)})),
                 steps_per_period, "{:d}")]
    panels = [Panel("u", "t (s)", "u", width=430, height=300, title="last two periods: exact (grey), Newmark (red)"),
              Panel("error", "t (s)", "error |u_n - cos ωt_n|", width=430, height=300, y_log=True,
                    title="error (largest over blocks of steps)")]
    glyphs = [Glyph("u", "exact", "line", {"x": "x", "y": "y"}, {"color": "#555555"}),
              Glyph("u", "computed", "line", {"x": "x", "y": "y"}, {"color": "#d62728"}),
              Glyph("u", "computed", "scatter", {"x": "x", "y": "y"}, {"size": 4, "color": "#d62728"}),
              Glyph("error", "error", "line", {"x": "x", "y": "y"}, {"color": "#d62728"})]
    return Spec("newmark", newmark_state, axes, panels, glyphs, [["u", "error"]])


#: The planes of each study chapter's explorer: the grid values of its sliders and its blocks
#: (each block a tensor product, the other sliders at their base). Every study is based at the
#: paper's nine balls and k_c = 5·10⁹ N/m^1.5, and each bearing parameter it studies is crossed with H.
STUDY_PLANES = {
    1: {"grid": {"speed": np.arange(500.0, 2501.0, 50.0), "H": [0.0, 0.4],
                 "clearance": [0.0, 2.5e-6, 5e-6, 1e-5, 2e-5, 3e-5, 4e-5, 5e-5],
                 "contact_stiffness": [5e9], "n_balls": [9]},
        "blocks": [["speed", "H"], ["clearance", "H"]]},
    2: {"grid": {"speed": np.arange(1000.0, 2001.0, 50.0), "H": [0.0, 0.4, 1.0, 1.5],
                 "clearance": [5e-6, 5e-5], "contact_stiffness": [5e9], "n_balls": [9]},
        "blocks": [["speed", "H", "clearance"]]},
    3: {"grid": {"speed": [1000.0, 1325.0], "H": [0.0, 0.5, 1.0, 1.5, 2.0],
                 "clearance": [0.0, 2.5e-6, 5e-6, 7.5e-6, 1e-5, 1.5e-5, 2e-5],
                 "contact_stiffness": [1e8, 3e8, 1e9, 2e9, 5e9, 1e10],
                 "n_balls": [4, 6, 8, 9, 12, 16, 20, 24, 30]},
        "blocks": [["speed", "n_balls", "H"], ["clearance", "H"], ["contact_stiffness", "H"]]},
}


def study_spec(speed=1000.0, H=0.0, clearance=5e-6, contact_stiffness=5e9, n_balls=9, grid=None, study=1):
    """The explorer of study chapter ``study`` (1, 2 or 3): its planes are :data:`STUDY_PLANES` ``[study]``."""
    if study not in STUDY_PLANES:
        raise ValueError(f"study must be one of {sorted(STUDY_PLANES)}, got {study!r}")
    planes = STUDY_PLANES[study]
    grid = {**planes["grid"], **(grid or {})}
    axes = [Axis("speed", "speed Ω (rad/s)", _with(grid["speed"], speed), speed, "{:.0f}", step=25.0),
            Axis("H", "load factor H", _with(grid["H"], H), H, "{:.2f}", step=0.05),
            Axis("clearance", "clearance δ₀ (µm)", _with(grid["clearance"], clearance), clearance, "{:g}",
                 step=0.5, scale=UM),
            Axis("contact_stiffness", "contact constant k_c (10⁹ N/m^1.5)",
                 _with(grid["contact_stiffness"], contact_stiffness), contact_stiffness, "{:g}", step=0.05,
                 log=True, scale=1e-9),
            Axis("n_balls", "balls N_b", sorted({int(n) for n in grid["n_balls"]} | {int(n_balls)}), n_balls, "{:d}")]
    panels = [Panel("orbit", "disc1 x (µm)", "disc1 y (µm)", width=330, height=330, match_aspect=True,
                    title="orbit, last 10 revolutions"),
              Panel("section", "disc1 x (µm)", "disc1 y (µm)", width=330, height=330, title="Poincaré section"),
              Panel("spectrum", "frequency / rotation frequency f/f_r", "amplitude of x (µm)", width=660,
                    height=300, y_log=True, x_range=(0.0, 5.0), title="disc1 x spectrum; dotted: m f_r ± f_vc")]
    glyphs = [Glyph("orbit", "orbit", "line", {"x": "x", "y": "y"}, {"color": "#737373", "line_width": 0.7}),
              Glyph("orbit", "section", "scatter", {"x": "x", "y": "y"}, {"size": 4, "color": "color",
                                                                          "marker": "marker"}),
              Glyph("section", "section", "scatter", {"x": "x", "y": "y"}, {"size": 5, "color": "color",
                                                                            "marker": "marker"}),
              Glyph("spectrum", "spectrum", "line", {"x": "x", "y": "y"}, {"color": "#0072B2", "line_width": 0.9}),
              Glyph("spectrum", "vc", "line", {"x": "x", "y": "y"}, {"color": "#009E73", "line_dash": "dotted"})]
    return Spec("study", study_state, axes, panels, glyphs, [["orbit", "section"], ["spectrum"]],
                blocks=planes["blocks"], thin={"orbit": 2})


def jeffcott_spec(speed=1000.0, clearance=5e-6, damping_ratio=0.02, cage="running", grid=None):

    grid = grid or {}
    axes = [Axis("speed", "speed Ω (rad/s)", grid.get("speed", _with(np.arange(100.0, 2501.0, 100.0), speed)),
                 speed, "{:.0f}", step=10.0),
            Axis("clearance", "clearance δ₀ (m)",
                 grid.get("clearance", _with(np.array([0.0, 5.0, 10.0, 20.0, 50.0]) * 1e-6, clearance)),
                 clearance, "{:.1e}", step=1e-6),
            Axis("damping_ratio", "damping ratio ζ",
                 grid.get("damping_ratio", _with([0.005, 0.01, 0.05, 0.1, 0.2], damping_ratio)),
                 damping_ratio, "{:.3f}", step=0.005),
            Axis("cage", "cage", grid.get("cage", list(CAGES)), cage, "{}")]
    panels = [Panel("orbit", "disc x (µm)", "disc y (µm)", width=330, height=330, match_aspect=True, title="orbit"),
              Panel("spectrum", "order (f / f_r)", "amplitude of y (µm)", width=330, height=330, y_log=True,
                    x_range=(0.0, 5.0), title="spectrum"),
              Panel("section", "disc x at t = kT (µm)", "disc y at t = kT (µm)", width=330, height=330,
                    title="Poincaré section")]
    glyphs = [Glyph("orbit", "orbit", "line", {"x": "x", "y": "y"}, {"color": "#1f77b4", "line_width": 0.7}),
              Glyph("spectrum", "spectrum", "line", {"x": "x", "y": "y"}, {"color": "#1f77b4", "line_width": 0.8}),
              Glyph("section", "section", "scatter", {"x": "x", "y": "y"}, {"size": 4, "color": "#1f77b4"})]
    return Spec("jeffcott", jeffcott_state, axes, panels, glyphs, [["orbit", "spectrum", "section"]],
                blocks=[["speed", "clearance"], ["damping_ratio"], ["cage"]])


def maneuvers_spec(kind="level_turn", H=1.0, rate=0.05, speed=1000.0, grid=None):
    grid = grid or {}
    axes = [Axis("H", "load factor H", grid.get("H", _with(np.arange(0.0, 3.01, 0.5), H)), H, "{:.2f}", step=0.1),
            Axis("rate", "rate (rad/s)", grid.get("rate", _with([0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0],
                                                                  rate)), rate, "{:.3g}", step=0.1, log=True),
            Axis("speed", "Ω (rad/s)", grid.get("speed", _with(np.arange(0.0, 2501.0, 250.0), speed)), speed,
                 "{:.0f}", step=50.0),
            Axis("kind", "maneuver", grid.get("kind", ["level_turn", "pull_up", "roll"]), kind, "{}")]
    panels = [Panel("deflection", "z (m)", "static displacement (µm)", width=560, height=300,
                    title="static deflection: x (blue), y (orange)"),
              Panel("loads", "bearing", "force on the shaft (N)", width=330, height=300, title="loads")]
    glyphs = [Glyph("deflection", "shaft_x", "line", {"x": "x", "y": "y"}, {"color": "#1f77b4"}),
              Glyph("deflection", "shaft_x", "scatter", {"x": "x", "y": "y"}, {"size": 6, "color": "#1f77b4"}),
              Glyph("deflection", "shaft_y", "line", {"x": "x", "y": "y"}, {"color": "#ff7f0e"}),
              Glyph("deflection", "shaft_y", "scatter", {"x": "x", "y": "y"},
                    {"size": 6, "marker": "square", "color": "#ff7f0e"}),
              Glyph("loads", "load_x", "vbar", {"x": "x", "top": "top"}, {"width": 0.4, "color": "#1f77b4"}),
              Glyph("loads", "load_y", "vbar", {"x": "x", "top": "top"}, {"width": 0.4, "color": "#ff7f0e"})]
    return Spec("maneuvers", maneuvers_state, axes, panels, glyphs, [["deflection", "loads"]],
                blocks=[["kind", "H", "rate"], ["speed"]])


#: The explorers by name: ``SPECS[name](grid=None, **base)`` gives the :class:`Spec` on that base point.
SPECS = {"modal": modal_spec, "bearing": bearing_spec, "maneuver": maneuver_spec, "newmark": newmark_spec,
         "study": study_spec, "jeffcott": jeffcott_spec, "maneuvers": maneuvers_spec}


#: The helpers each state function calls (their source is part of its cache key).
_HELPERS = {"modal_state": ("_nan_join", "_table1_rotor", "_campbell"), "bearing_state": ("_nan_join",),
            "study_state": ("_nan_join", "settled_run", "motion_words", "StudyRun", "study_run", "study_view"),
            "maneuvers_state": ("_table3_rotor",)}


@functools.lru_cache(maxsize=None)
def _state_code(state) -> str:
    """Hash of the source of state function ``state`` and of the helpers it calls: a change of
    what a state holds invalidates that explorer's cache entries, a change of layout (or of
    another explorer) does not."""
    functions = [state] + [globals()[h] for h in _HELPERS.get(state.__name__, ())]
    return hashlib.sha256("".join(inspect.getsource(f) for f in functions).encode()).hexdigest()
