"""Explorers for the browser: an explorer's states precomputed on a grid and drawn by Bokeh.

The static HTML book has no kernel, so its explorers cannot recompute anything.
Here each explorer of the book (modal, bearing, maneuver, Newmark, study) is
described once as a *state function* (slider values -> the arrays and the texts
that its panels draw) and a *layout* (which panel draws which array, how).
:func:`web_explorer` evaluates the state function on a grid of slider values,
through rotorlab's cache (:class:`rotorlab.cache.Cache`, namespace
``"web_explorer"``), and returns a :class:`WebExplorer`: a Bokeh layout whose
sliders (Bokeh widgets, running in the browser) switch between the precomputed
states with a short ``CustomJS`` callback. The same layout serves a live kernel:
:meth:`WebExplorer.live` computes the state for any slider value and replaces the
figure's data in place (``jupyter_bokeh``), so one figure definition draws both.

A grid is a union of *blocks*: each block is the tensor product of some axes
with every other axis at its base value (for the studies: speed x load factor at
the base bearing, and clearance, contact stiffness and ball number, one at a time,
at the base speed). Moving a slider to a value off the current block moves the
other sliders to their base values, and says so in the note.

Examples
--------
>>> ex = web_explorer("newmark", grid={"beta": [0.25], "gamma": [0.5, 0.6], "steps_per_period": [8, 16]},
...                   cache=False)
>>> ex.n_states
4
>>> "amplitude 1," in ex.state_data(gamma=0.5, steps_per_period=16)["texts"]["heading"]   # energy conserved
True
>>> "amplitude 1," in ex.state_data(gamma=0.6, steps_per_period=16)["texts"]["heading"]   # gamma > 1/2 damps
False
"""
from __future__ import annotations

import functools
import hashlib
import html
import inspect
import itertools
import json
import math
import uuid
from dataclasses import dataclass, field

import numpy as np

from .. import _checks
from ..cache import Cache

#: The sentence under every static explorer.
STATIC_NOTE = ("Precomputed grid of {n} states, drawn in your browser: the sliders step between "
               "the computed values{snap}. For the continuous live explorer, run this notebook with "
               "<code>make lab</code>.")

UM = 1e6
FW_COLOR, BW_COLOR = "#d62728", "#1f77b4"
KIND_COLORS = {"periodic": "#1f77b4", "quasi-periodic": "#ff7f0e", "vc-quasi-periodic": "#2ca02c",
               "chaotic": "#d62728", "indeterminate": "#7f7f7f"}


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

    def labels(self):
        return [self.fmt.format(v) for v in self.values]

    @property
    def base_index(self) -> int:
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
def _campbell(support_stiffness, max_speed, n_speeds, n_modes):
    from ..modal import campbell
    from ..presets import paper_rotor

    rotor = paper_rotor("table1", support_stiffness=support_stiffness)
    return campbell(rotor, np.linspace(0.0, max_speed, n_speeds), n_modes=n_modes)


def modal_state(support_stiffness, speed, max_speed=2500.0, n_speeds=26, n_modes=6):
    """Campbell diagram and the first four mode shapes (as :class:`rotorlab.figures.widgets.ModalExplorer`)."""
    from ..modal import modal
    from .plotting import _interpolated_shape
    from ..presets import paper_rotor

    rotor = paper_rotor("table1", support_stiffness=support_stiffness)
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
    texts = {"heading": f"paper_rotor('table1'), k_b = {support_stiffness:.2e} N/m, at {speed:.0f} rad/s "
                        f"({speed * 60 / (2 * np.pi):.0f} r/min)"}
    for k in range(4):
        zq, X, Y = _interpolated_shape(rotor, modes.shapes[:, k], 11)
        Xr = X * np.exp(-1j * np.angle(X[np.argmax(np.abs(X))]))
        Yr = Y * np.exp(-1j * np.angle(Y[np.argmax(np.abs(Y))]))
        series[f"shape{k}"] = {"z": np.asarray(zq, dtype=float), "x": Xr.real, "y": Yr.real}
        texts[f"shape{k}"] = f"mode {k + 1}: {fm[k]:.1f} Hz {modes.whirl[k]}"
    return {"series": series, "texts": texts}


def bearing_state(clearance, n_balls, offset, contact_stiffness=5e9, cage_angle_deg=0.0, n_points=61, n_cage=16):
    """Ball loads, force and stiffness curves (as :class:`rotorlab.figures.explorers_model.BearingExplorer`)."""
    from ..bearing import BallBearing, hertz_load, hertz_load_slope
    from ..presets import preset_parameters

    p = preset_parameters("table3")
    b = BallBearing(1, "ring1", int(n_balls), contact_stiffness, clearance, p["inner_race_radius"],
                    p["outer_race_radius"])
    cage0 = math.radians(cage_angle_deg)
    angles, loads = b.ball_loads(0.0, -offset, cage_angle0=cage0)
    force = np.asarray(b.force(0.0, -offset, cage_angle0=cage0))
    k_now = b.tangent_stiffness(0.0, -offset, cage_angle0=cage0)[1, 1]
    top = max(float(np.max(loads)), 1.0)
    # ball loads as radial spokes (ball at angle theta, load Q: from the ring at radius 1 inwards... drawn outwards)
    spokes_x = _nan_join([[math.cos(a), (1 + q / top) * math.cos(a)] for a, q in zip(angles, loads)])
    spokes_y = _nan_join([[math.sin(a), (1 + q / top) * math.sin(a)] for a, q in zip(angles, loads)])
    d = np.linspace(0.0, 1.5e-4, n_points)
    pitch = 2 * np.pi / n_balls
    cages = cage0 + pitch * np.arange(n_cage + 1) / n_cage
    theta = cages[:, None, None] + 2 * np.pi * np.arange(b.n_balls)[None, None, :] / b.n_balls
    sin = np.sin(theta)
    delta = np.clip(-d[None, :, None] * sin - b.clearance, 0.0, None)
    F = -np.sum(hertz_load(delta, b.contact_stiffness) * sin, axis=2)
    K = np.sum(hertz_load_slope(delta, b.contact_stiffness) * sin**2, axis=2)
    n_loaded = int((loads > 0).sum())
    series = {"balls": {"x": np.cos(angles), "y": np.sin(angles)},
              "spokes": {"x": spokes_x, "y": spokes_y},
              "force": {"x": d * UM, "y": F[0], "lo": F.min(axis=0), "hi": F.max(axis=0)},
              "stiffness": {"x": d * UM, "y": K[0], "lo": K.min(axis=0), "hi": K.max(axis=0)},
              "force_now": {"x": np.array([offset * UM]), "y": np.array([force[1]])},
              "stiffness_now": {"x": np.array([offset * UM]), "y": np.array([k_now])},
              "gap": {"x": np.array([0.0, clearance * UM]), "lo": np.zeros(2), "hi": np.full(2, 1.0)}}
    texts = {"heading": f"K_b = {contact_stiffness:.2e} N/m^1.5, δ₀ = {clearance * UM:.0f} µm, {n_balls} balls, "
                        f"offset {offset * UM:.0f} µm down",
             "balls": f"{n_loaded} of {n_balls} balls loaded, largest {float(np.max(loads)):.0f} N",
             "force": f"bearing force {force[1]:.0f} N up", "stiffness": f"k_yy = {k_now:.3e} N/m"}
    return {"series": series, "texts": texts}


def maneuver_state(H, yaw_rate, speed=1500.0, revolutions=200, discard=160, points_per_rev=32):
    """Static deflection and the orbit of disc 1 (as :class:`rotorlab.figures.explorers_model.ManeuverExplorer`)."""
    from ..equilibrium import static_equilibrium
    from ..loads import flight_speed
    from ..presets import paper_rotor
    from ..simulate import simulate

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
    texts = {"heading": f"H = {H:.2f}, ω_y = {yaw_rate:.2f} rad/s: flight speed V = Hg/ω_y = {V:.0f} m/s; "
                        f"disc 1 at Ω = {speed:.0f} rad/s, revolutions {discard}-{revolutions}"}
    return {"series": series, "texts": texts}


def newmark_state(beta, gamma, steps_per_period, n_periods=20, max_points=400):
    """Newmark against ``cos(omega t)`` (as :class:`rotorlab.figures.explorers_model.NewmarkExplorer`).

    The error curve is reduced to at most ``max_points`` points by keeping the
    largest error of each block of steps (the envelope the eye reads).
    """
    from ..newmark import RecordPlan, oscillator_equations
    from ..newmark_fast import newmark_fast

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
              "error": {"x": t_env, "y": np.maximum(env, 1e-17)}}
    texts = {"heading": f"β = {beta:.3f}, γ = {gamma:.2f}, ωΔt = {omega * dt:.3f}: after {n_periods} periods "
                        f"amplitude {amplitude:.4g}, phase lag {math.degrees(phase):.1f}°; "
                        f"largest error {error.max():.2e}"}
    return {"series": series, "texts": texts}


def study_state(speed, H, clearance, contact_stiffness, n_balls, revolutions=300, discard=200, steps_per_rev=256,
                orbit_revolutions=10, points_per_rev=64, part="disc1", max_order=5.0):
    """Orbit, Poincare section, spectrum and class (as :class:`rotorlab.figures.explorers_study.StudyExplorer`)."""
    from ..classify_rotor import classify_response, vc_ratios
    from ..equilibrium import ConvergenceError
    from ..presets import paper_rotor
    from ..simulate import min_steps_per_rev, simulate
    from ..spectrum import combination_orders, orbit, spectrum

    rotor = paper_rotor("table3", clearance=clearance, contact_stiffness=contact_stiffness, n_balls=int(n_balls))
    vc = vc_ratios(rotor)[0]
    setting = (f"Ω = {speed:.0f} rad/s, H = {H:.2f}, δ₀ = {clearance * UM:.1f} µm, K_b = {contact_stiffness:.2e} "
               f"N/m^1.5, N_b = {int(n_balls)} (f_vc = {vc:.4f} f_r)")
    steps = max(steps_per_rev, min_steps_per_rev(rotor))
    empty = {"x": np.zeros(0), "y": np.zeros(0)}
    try:
        resp = simulate(rotor, speed, H=H, revolutions=revolutions, discard=discard, steps_per_rev=steps,
                        record=[part])
    except ConvergenceError as exc:
        return {"series": {"orbit": empty, "section": empty, "spectrum": empty, "vc": empty},
                "texts": {"heading": f"{setting}: the solver failed ({str(exc)[:120]})", "kind": "indeterminate"}}
    motion = classify_response(resp, part)
    spec = spectrum(resp, part, "x")
    orb = orbit(resp, part, revolutions=min(orbit_revolutions, revolutions - discard))
    step = max(1, steps // points_per_rev)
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
    texts = {"heading": f"{setting}: {motion.label} (revolutions {discard}-{revolutions})", "kind": motion.kind}
    return {"series": series, "texts": texts}


# ----------------------------------------------------------------------------- the explorers
def _log_values(lo_exp, hi_exp, per_decade):
    n = int(round((hi_exp - lo_exp) * per_decade)) + 1
    return [float(f"{v:.3g}") for v in np.logspace(lo_exp, hi_exp, n)]


def _with(values, extra):
    return sorted(set(float(v) for v in values) | {float(extra)})


def modal_spec(support_stiffness=2.5e6, speed=2000 * 2 * np.pi / 60, grid=None):
    grid = grid or {}
    axes = [Axis("support_stiffness", "support stiffness k_b (N/m)",
                 grid.get("support_stiffness", _with(_log_values(6, 9, 4), support_stiffness)), support_stiffness,
                 "{:.2e}", step=0.25, log=True),
            Axis("speed", "spin speed Ω (rad/s)", grid.get("speed", _with(np.arange(0.0, 2501.0, 100.0), speed)),
                 speed, "{:.0f}", step=10.0)]
    panels = [Panel("campbell", "speed Ω (rad/s)", "damped natural frequency (Hz)", width=860, height=320,
                    title="Campbell diagram (FW red, BW blue, dashed 1x)")] + \
             [Panel(f"shape{k}", "z (m)", "normalised amplitude", width=430, height=220, title=f"shape{k}")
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


def bearing_spec(clearance=5e-5, n_balls=9, offset=6e-5, contact_stiffness=5e9, grid=None):
    grid = grid or {}
    axes = [Axis("clearance", "clearance δ₀ (m)", grid.get("clearance", _with(np.arange(0, 101, 10) * 1e-6, clearance)),
                 clearance, "{:.1e}"),
            Axis("n_balls", "balls N_b", grid.get("n_balls", sorted({4, 6, 8, 9, 12, 16, 20, 24, 30, int(n_balls)})),
                 n_balls, "{:d}"),
            Axis("offset", "shaft offset, down (m)", grid.get("offset", _with(np.arange(0, 151, 10) * 1e-6, offset)),
                 offset, "{:.1e}")]
    band = {"fill_alpha": 0.25, "fill_color": "#1f77b4"}
    panels = [Panel("balls", "", "", width=340, height=340, match_aspect=True, title="balls",
                    x_range=(-2.1, 2.1)),
              Panel("force", "downward shaft displacement (µm)", "force F_y (N)", width=520, height=200,
                    title="force"),
              Panel("stiffness", "downward shaft displacement (µm)", "stiffness k_yy (N/m)", width=520, height=200,
                    title="stiffness")]
    glyphs = [Glyph("balls", "spokes", "line", {"x": "x", "y": "y"}, {"color": "#ff7f0e", "line_width": 4}),
              Glyph("balls", "balls", "scatter", {"x": "x", "y": "y"},
                    {"size": 9, "fill_color": "white", "line_color": "black"})]
    for name in ("force", "stiffness"):
        glyphs += [Glyph(name, name, "varea", {"x": "x", "y1": "lo", "y2": "hi"}, band),
                   Glyph(name, name, "line", {"x": "x", "y": "y"}, {"color": "#1f77b4"}),
                   Glyph(name, f"{name}_now", "scatter", {"x": "x", "y": "y"}, {"size": 7, "color": "black"})]
    return Spec("bearing", bearing_state, axes, panels, glyphs, [["balls", ("force", "stiffness")]],
                blocks=None)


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


def newmark_spec(beta=0.25, gamma=0.5, steps_per_period=20, grid=None):
    grid = grid or {}
    axes = [Axis("beta", "β", grid.get("beta", _with([0.01, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]
                                                       + [1 / 6], beta)), beta, "{:.3f}"),
            Axis("gamma", "γ", grid.get("gamma", _with([0.5, 0.55, 0.6, 0.75, 1.0], gamma)), gamma, "{:.2f}"),
            Axis("steps_per_period", "steps per period",
                 grid.get("steps_per_period", sorted({4, 6, 8, 12, 16, 20, 32, 50, 100, 200, int(steps_per_period)})),
                 steps_per_period, "{:d}")]
    panels = [Panel("u", "t (s)", "u", width=430, height=300, title="last two periods: exact (grey), Newmark (red)"),
              Panel("error", "t (s)", "error |u_n - cos ωt_n|", width=430, height=300, y_log=True,
                    title="error (largest over blocks of steps)")]
    glyphs = [Glyph("u", "exact", "line", {"x": "x", "y": "y"}, {"color": "#555555"}),
              Glyph("u", "computed", "line", {"x": "x", "y": "y"}, {"color": "#d62728"}),
              Glyph("u", "computed", "scatter", {"x": "x", "y": "y"}, {"size": 4, "color": "#d62728"}),
              Glyph("error", "error", "line", {"x": "x", "y": "y"}, {"color": "#d62728"})]
    return Spec("newmark", newmark_state, axes, panels, glyphs, [["u", "error"]])


def study_spec(speed=1000.0, H=0.0, clearance=5e-6, contact_stiffness=5e9, n_balls=9, grid=None):
    grid = grid or {}
    axes = [Axis("speed", "speed Ω (rad/s)", grid.get("speed", _with(np.arange(500.0, 2501.0, 50.0), speed)),
                 speed, "{:.0f}"),
            Axis("H", "load factor H", grid.get("H", _with([0.0, 0.4, 1.0, 1.5, 2.0], H)), H, "{:.2f}"),
            Axis("clearance", "clearance δ₀ (m)",
                 grid.get("clearance", _with(np.array([0, 2.5, 5, 10, 20, 30, 40, 50, 60]) * 1e-6, clearance)),
                 clearance, "{:.1e}"),
            Axis("contact_stiffness", "contact stiffness K_b (N/m^1.5)",
                 grid.get("contact_stiffness", _with([1e8, 3e8, 1e9, 2e9, 5e9, 1e10], contact_stiffness)),
                 contact_stiffness, "{:.2e}", step=0.05, log=True),
            Axis("n_balls", "balls N_b", grid.get("n_balls", sorted({4, 6, 8, 9, 12, 16, 20, 24, 30, int(n_balls)})),
                 n_balls, "{:d}")]
    panels = [Panel("orbit", "disc1 x (µm)", "disc1 y (µm)", width=330, height=330, match_aspect=True,
                    title="orbit, last 10 revolutions"),
              Panel("section", "disc1 x (µm)", "disc1 y (µm)", width=330, height=330, title="Poincaré section"),
              Panel("spectrum", "frequency / rotation frequency f/f_r", "amplitude (µm)", width=430, height=330,
                    y_log=True, x_range=(0.0, 5.0), title="disc1 x spectrum; dotted: m f_r ± f_vc")]
    glyphs = [Glyph("orbit", "orbit", "line", {"x": "x", "y": "y"}, {"color": "#737373", "line_width": 0.7}),
              Glyph("orbit", "section", "scatter", {"x": "x", "y": "y"}, {"size": 4, "color": "color"}),
              Glyph("section", "section", "scatter", {"x": "x", "y": "y"}, {"size": 5, "color": "color"}),
              Glyph("spectrum", "spectrum", "line", {"x": "x", "y": "y"}, {"color": "#1f77b4", "line_width": 0.9}),
              Glyph("spectrum", "vc", "line", {"x": "x", "y": "y"}, {"color": "#2ca02c", "line_dash": "dotted"})]
    return Spec("study", study_state, axes, panels, glyphs, [["orbit", "section", "spectrum"]],
                blocks=[["speed", "H"], ["clearance"], ["contact_stiffness"], ["n_balls"]], thin={"orbit": 2})


SPECS = {"modal": modal_spec, "bearing": bearing_spec, "maneuver": maneuver_spec, "newmark": newmark_spec,
         "study": study_spec}


# ----------------------------------------------------------------------------- grid evaluation
def _grid_points(spec):
    """Index tuples of the grid: the union of the blocks (each a tensor product, other axes at base)."""
    names = [a.name for a in spec.axes]
    blocks = spec.blocks or [names]
    seen, points = set(), []
    for block in blocks:
        ranges = [range(len(a.values)) if a.name in block else [a.base_index] for a in spec.axes]
        for idx in itertools.product(*ranges):
            if idx not in seen:
                seen.add(idx)
                points.append(idx)
    return points


@functools.lru_cache(maxsize=1)
def _state_code() -> str:
    """Hash of the source of the state functions and their helpers: a change of what a state
    holds invalidates the cache entries, a change of layout does not."""
    functions = (_nan_join, _campbell, modal_state, bearing_state, maneuver_state, newmark_state, study_state)
    return hashlib.sha256("".join(inspect.getsource(f) for f in functions).encode()).hexdigest()


def _state_source_hash(spec):
    return _state_code()


spec_code = _state_source_hash


def _values_at(spec, idx):
    out = {}
    for a, i in zip(spec.axes, idx):
        v = a.values[i]
        out[a.name] = int(v) if isinstance(v, (int, np.integer)) else float(v)
    return out


def _compute(spec, values, store):
    """One state, through the cache (arrays in the .npz, texts in the .json)."""
    key = None
    if store is not None:
        inputs = {"explorer": spec.name, "state_code": spec_code(spec), "values": values}
        key = store.key(inputs)
        hit = store.load(key)
        if hit is not None:
            arrays, meta = hit
            series = {}
            for name, cols in meta["columns"].items():
                series[name] = {c: arrays[f"{name}/{c}"] for c in cols}
            return {"series": series, "texts": meta["texts"]}
    state = spec.state(**values)
    if store is not None:
        arrays = {f"{s}/{c}": np.asarray(v, dtype=float) for s, cols in state["series"].items() for c, v in cols.items()}
        meta = {"columns": {s: list(cols) for s, cols in state["series"].items()}, "texts": state["texts"]}
        try:
            store.save(key, arrays, meta, inputs=inputs)
        except OSError:
            pass
    return state


def _compute_job(spec_name, spec_kwargs, values, cache_dir):
    spec = SPECS[spec_name](**spec_kwargs)
    store = Cache(cache_dir, namespace="web_explorer") if cache_dir is not False else None
    return _compute(spec, values, store)


# ----------------------------------------------------------------------------- the figure
class WebExplorer:
    """An explorer's states on a grid, and the Bokeh figure that switches between them.

    Made by :func:`web_explorer`. Displayed in a notebook it is the static figure
    (HTML: a Bokeh document that the page's BokehJS renders, see
    ``book/_ext/bokeh_static.py``); :meth:`live` gives the live version.

    Attributes
    ----------
    spec : Spec
    points : list of tuple
        The grid, as one index per axis.
    states : list of dict
        The state of each grid point (``series`` and ``texts``).
    """

    def __init__(self, spec, points, states):
        self.spec, self.points, self.states = spec, points, states
        self._lookup = {p: i for i, p in enumerate(points)}

    @property
    def n_states(self) -> int:
        return len(self.points)

    def index(self, **values) -> int:
        """Grid index of the state at ``values`` (missing axes at their base; each value must be on the grid)."""
        idx = []
        for a in self.spec.axes:
            if a.name in values:
                hits = [i for i, v in enumerate(a.values) if math.isclose(float(v), float(values[a.name]),
                                                                          rel_tol=1e-9, abs_tol=1e-15)]
                if not hits:
                    raise ValueError(f"{a.name} must be one of the grid values {a.values}, got {values[a.name]!r}")
                idx.append(hits[0])
            else:
                idx.append(a.base_index)
        idx = tuple(idx)
        if idx not in self._lookup:
            raise ValueError(f"{values} is not a point of the grid (its blocks: {self.spec.blocks})")
        return self._lookup[idx]

    def state_data(self, **values) -> dict:
        """The stored state at ``values`` (see :meth:`index`)."""
        return self.states[self.index(**values)]

    # ------------------------------------------------------------ packing
    def packed(self):
        """Series data packed for the browser: per series and column one float32 array of all
        distinct states, with ``offsets`` and a per-state ``row`` (identical states are stored once)."""
        packs = {}
        for name in self.states[0]["series"]:
            cols = list(self.states[0]["series"][name])
            rows, seen, chunks, offsets = [], {}, {c: [] for c in cols}, [0]
            for st in self.states:
                data = st["series"][name]
                step = (self.spec.thin or {}).get(name, 1)
                arrays = [np.asarray(data[c], dtype=np.float32)[::step] for c in cols]
                h = hashlib.sha1(b"".join(a.tobytes() for a in arrays)).hexdigest()
                if h not in seen:
                    seen[h] = len(seen)
                    for c, a in zip(cols, arrays):
                        chunks[c].append(a)
                    offsets.append(offsets[-1] + len(arrays[0]))
                rows.append(seen[h])
            packs[name] = {"columns": {c: (np.concatenate(chunks[c]) if chunks[c] else np.zeros(0, np.float32))
                                       for c in cols},
                           "offsets": np.asarray(offsets, dtype=np.int32), "rows": np.asarray(rows, dtype=np.int32)}
        return packs

    def data_bytes(self) -> int:
        """Bytes of the packed arrays (before base64)."""
        return int(sum(a.nbytes for p in self.packed().values()
                       for a in list(p["columns"].values()) + [p["offsets"], p["rows"]]))

    # ------------------------------------------------------------ bokeh
    def _figures(self, state):
        from bokeh.models import ColumnDataSource, Div, Range1d
        from bokeh.plotting import figure

        figs, sources, titles = {}, {}, {}
        for p in self.spec.panels:
            kw = dict(width=p.width, height=p.height, x_axis_label=p.x_label, y_axis_label=p.y_label,
                      sizing_mode="scale_width",
                      tools="pan,wheel_zoom,box_zoom,reset,save", toolbar_location="right",
                      y_axis_type="log" if p.y_log else "linear", match_aspect=p.match_aspect)
            if p.x_range is not None:
                kw["x_range"] = Range1d(*p.x_range)
                if p.match_aspect:
                    kw["y_range"] = Range1d(*p.x_range)
            f = figure(**kw)
            text = state["texts"].get(p.title, p.title) if p.title else ""
            f.title.text = text or ""
            f.title.text_font_size = "9pt"
            if p.name == "balls":
                f.axis.visible = False
                f.grid.visible = False
            figs[p.name] = f
            if p.title in state["texts"]:
                titles[p.title] = f.title
        for g in self.spec.glyphs:
            if g.series not in sources:
                step = (self.spec.thin or {}).get(g.series, 1)
                data = {c: np.asarray(v, dtype=np.float32)[::step] for c, v in state["series"][g.series].items()}
                if self.spec.name == "study" and g.series == "section":
                    data["color"] = [KIND_COLORS.get(state["texts"]["kind"], "#7f7f7f")] * len(data["x"])
                sources[g.series] = ColumnDataSource(data)
            style = dict(g.style)
            if style.get("color") == "color":
                style["color"] = "color"
            getattr(figs[g.panel], g.kind)(source=sources[g.series], **g.fields, **style)
        heading = Div(text=html.escape(state["texts"][self.spec.heading]),
                      styles={"font-weight": "bold", "font-size": "10pt"})
        return figs, sources, titles, heading

    def _grid_layout(self, figs, heading, sliders, note):
        from bokeh.layouts import column, row

        rows = []
        for names in self.spec.rows:       # a tuple in a row is a column of panels
            items = [column(*(figs[m] for m in n), sizing_mode="scale_width") if isinstance(n, tuple) else figs[n]
                     for n in names]
            rows.append(row(*items, sizing_mode="scale_width"))
        return column(*(sliders + [heading] + rows + ([note] if note is not None else [])),
                      sizing_mode="stretch_width", max_width=1100)

    def _label(self, name):
        return next(a.label for a in self.spec.axes if a.name == name).split(" (")[0]

    def bokeh_layout(self):
        """The static figure: Bokeh sliders over the grid, a CustomJS callback, the note."""
        from bokeh.models import CustomJS, CustomJSTickFormatter, Div, Slider

        axes = [a for a in self.spec.axes]
        base = [a.base_index for a in axes]
        state = self.states[self._lookup[tuple(base)]]
        figs, sources, titles, heading = self._figures(state)
        sliders = []
        for a in axes:
            labels = a.labels()
            shown = CustomJSTickFormatter(args=dict(labels=labels), code="return labels[Math.round(tick)];")
            s = Slider(start=0, end=max(len(a.values) - 1, 1), step=1, value=a.base_index, format=shown,
                       title=a.label, width=420, disabled=len(a.values) < 2, name=f"slider:{a.name}")
            sliders.append(s)
        snap = "" if self.spec.blocks is None else (
            "; moving the " + ", the ".join(" or ".join(self._label(n) for n in b) for b in self.spec.blocks[1:]) +
            " slider from its base value sets the other sliders to theirs")
        note = Div(text=f"<em>{STATIC_NOTE.format(n=self.n_states, snap=snap)}</em>",
                   styles={"font-size": "9pt"}, width=860)
        packs = self.packed()
        lookup = {",".join(map(str, p)): i for i, p in enumerate(self.points)}
        blocks = [[i for i, a in enumerate(axes) if a.name in b] for b in (self.spec.blocks or [[a.name for a in axes]])]
        texts = {k: [st["texts"][k] for st in self.states] for k in self.states[0]["texts"]}
        extra = {}
        if self.spec.name == "study":
            extra["colors"] = [KIND_COLORS.get(k, "#7f7f7f") for k in texts["kind"]]
        store = {name: {"columns": p["columns"], "offsets": p["offsets"], "rows": p["rows"]}
                 for name, p in packs.items()}
        callback = CustomJS(args=dict(sliders=sliders, sources=sources, titles=titles, heading=heading,
                                      store=store, lookup=lookup, blocks=blocks, base=base, texts=texts,
                                      labels=[a.label for a in axes], value_labels=[a.labels() for a in axes],
                                      extra=extra), code=_JS)
        for s in sliders:
            s.js_on_change("value", callback)
        return self._grid_layout(figs, heading, sliders, note)

    def html(self) -> str:
        """The figure as an HTML fragment: a div and the Bokeh document as JSON, rendered by the page's BokehJS."""
        from bokeh.embed import json_item

        item = json.dumps(json_item(self.bokeh_layout()), separators=(",", ":")).replace("</", "<\\/")
        ident = f"rotorlab-web-{self.spec.name}-{uuid.uuid4().hex[:8]}"
        return (f'<div class="rotorlab-web-explorer" data-explorer="{self.spec.name}" '
                f'data-states="{self.n_states}"><div id="{ident}"></div>'
                f'<script type="application/json" id="{ident}-data">{item}</script>'
                f"<script>(function(){{var el=document.getElementById('{ident}');"
                f"if(window.Bokeh&&Bokeh.embed){{Bokeh.embed.embed_item(JSON.parse("
                f"document.getElementById('{ident}-data').textContent),'{ident}');}}"
                f"else{{el.textContent='(The precomputed explorer is drawn in the HTML book; here, use the live "
                f"explorer.)';}}}})();</script></div>")

    def _repr_mimebundle_(self, include=None, exclude=None):
        """The live explorer for a running kernel (widget view), the static figure for the HTML book."""
        _load_bokehjs_in_jupyterlab()
        bundle = self.live().widget()._repr_mimebundle_()
        bundle["text/html"] = self.html()
        bundle["text/plain"] = repr(self)
        return bundle

    def live(self) -> "LiveExplorer":
        """The same figure driven by a kernel: continuous sliders, each move recomputed and drawn in place."""
        if getattr(self, "_live", None) is None:
            self._live = LiveExplorer(self)
        return self._live

    def __repr__(self):
        return f"<WebExplorer {self.spec.name!r}: {self.n_states} states>"


_BOKEHJS_LOADED = False


def _same_data(old, new) -> bool:
    return set(old) == set(new) and all(np.array_equal(np.asarray(old[k]), np.asarray(new[k])) for k in new)


def _load_bokehjs_in_jupyterlab():
    """Load BokehJS into JupyterLab once per kernel (``jupyter_bokeh`` draws with the page's BokehJS).

    Published under Bokeh's load mime type only, which JupyterLab's jupyter_bokeh extension runs and
    the static book ignores (its pages load BokehJS from ``_static``; nothing is inlined there).
    """
    global _BOKEHJS_LOADED
    if _BOKEHJS_LOADED:
        return
    from bokeh.embed.bundle import bundle_for_objs_and_resources
    from bokeh.io.notebook import LOAD_MIME_TYPE, _loading_js
    from bokeh.resources import INLINE
    from IPython.display import publish_display_data

    bundle = bundle_for_objs_and_resources(None, INLINE)
    publish_display_data({LOAD_MIME_TYPE: _loading_js(bundle, None, 5000, register_mime=False)})
    _BOKEHJS_LOADED = True


class LiveExplorer:
    """The figure of a :class:`WebExplorer` with ipywidgets sliders that recompute its state.

    Each slider move calls the explorer's state function for the exact slider values
    (no grid, no cache) and replaces the data of the Bokeh figure's sources in place
    (``jupyter_bokeh`` sends only the new arrays to the browser).

    Attributes
    ----------
    controls : dict
        The sliders, by parameter name.
    state : dict
        The state drawn.
    update_seconds : float
        Wall time of the last update in the kernel (state and data), s.
    """

    def __init__(self, web: WebExplorer):
        import ipywidgets as widgets

        self.web, spec = web, web.spec
        base = {a.name: a.base for a in spec.axes}
        self.state = web.states[web._lookup[tuple(a.base_index for a in spec.axes)]]
        self.figures, self.sources, self.titles, self.heading = web._figures(self.state)
        self.layout = web._grid_layout(self.figures, self.heading, [], None)
        style, layout = {"description_width": "initial"}, widgets.Layout(width="420px")
        self.controls = {}
        for a in spec.axes:
            lo, hi = min(a.values), max(a.values)
            common = dict(description=a.label, style=style, layout=layout, continuous_update=False)
            if a.log:
                c = widgets.FloatLogSlider(value=a.base, base=10, min=math.log10(lo), max=math.log10(hi),
                                           step=a.step, readout_format=".2e", **common)
            elif all(isinstance(v, (int, np.integer)) for v in a.values):
                c = widgets.IntSlider(value=int(a.base), min=int(lo), max=int(hi), step=int(a.step or 1), **common)
            else:
                c = widgets.FloatSlider(value=float(a.base), min=float(lo), max=float(hi),
                                        step=a.step or (float(hi) - float(lo)) / 40, readout_format=".3g", **common)
            c.observe(self._on_change, names="value")
            self.controls[a.name] = c
        self.update_seconds = 0.0
        self._holding = False
        self._widget = None
        self._base = base

    def values(self) -> dict:
        """Current slider values, by name."""
        return {n: c.value for n, c in self.controls.items()}

    def widget(self):
        """The sliders above the Bokeh figure (a ``jupyter_bokeh.BokehModel``)."""
        if self._widget is None:
            import ipywidgets as widgets
            from jupyter_bokeh import BokehModel

            self.model = BokehModel(self.layout)
            box = widgets.HBox(list(self.controls.values()), layout=widgets.Layout(flex_flow="row wrap"))
            self._widget = widgets.VBox([box, self.model])
        return self._widget

    def update(self, **values) -> None:
        """Set several sliders at once (each within its range) and redraw once."""
        for name, value in values.items():
            _checks.choice("control name", name, set(self.controls))
            c = self.controls[name]
            lo, hi = (c.base ** c.min, c.base ** c.max) if hasattr(c, "base") else (c.min, c.max)
            _checks.in_range(name, value, lo, hi)
        self._holding = True
        try:
            for name, value in values.items():
                self.controls[name].value = value
        finally:
            self._holding = False
        self.redraw()

    def redraw(self) -> None:
        """Recompute the state for the slider values and replace the figure's data."""
        import time

        tic = time.perf_counter()
        v = self.values()
        for a in self.web.spec.axes:
            if all(isinstance(x, (int, np.integer)) for x in a.values):
                v[a.name] = int(v[a.name])
        self.state = self._grid_state(v) or self.web.spec.state(**v)
        for name, src in self.sources.items():
            data = {c: np.asarray(x, dtype=np.float32) for c, x in self.state["series"][name].items()}
            if "color" in src.data:
                data["color"] = [KIND_COLORS.get(self.state["texts"].get("kind"), "#7f7f7f")] * len(data["x"])
            if not _same_data(src.data, data):           # send only what changed to the browser
                src.data = data
        for key, title in self.titles.items():
            title.text = self.state["texts"][key]
        self.heading.text = html.escape(self.state["texts"][self.web.spec.heading])
        self.update_seconds = time.perf_counter() - tic

    def _grid_state(self, values):
        """The precomputed state when every value is a grid value (to 0.2 %), else None."""
        idx = []
        for a in self.web.spec.axes:
            v = float(values[a.name])
            hits = [i for i, g in enumerate(a.values) if math.isclose(float(g), v, rel_tol=2e-3, abs_tol=1e-12)]
            if not hits:
                return None
            idx.append(hits[0])
        i = self.web._lookup.get(tuple(idx))
        return None if i is None else self.web.states[i]

    def _on_change(self, change):
        if not self._holding:
            self.redraw()


_JS = r"""
const get = (m, k) => (m instanceof Map ? m.get(k) : m[k]);
const keys = (m) => (m instanceof Map ? Array.from(m.keys()) : Object.keys(m));
if (window.__rotorlab_busy) { return; }
const idx = sliders.map((s) => Math.round(s.value));
let key = idx.join(",");
if (get(lookup, key) === undefined) {
  const moved = sliders.indexOf(cb_obj);
  for (const block of blocks) {
    if (block.includes(moved)) {
      for (let a = 0; a < idx.length; a++) { if (!block.includes(a)) { idx[a] = base[a]; } }
      break;
    }
  }
  key = idx.join(",");
  window.__rotorlab_busy = true;
  try { sliders.forEach((s, a) => { if (Math.round(s.value) !== idx[a]) { s.value = idx[a]; } }); }
  finally { window.__rotorlab_busy = false; }
}
const i = get(lookup, key);
if (i === undefined) { return; }
for (const name of keys(sources)) {
  const pack = get(store, name);
  const r = get(pack, "rows")[i];
  const off = get(pack, "offsets");
  const cols = get(pack, "columns");
  const data = {};
  for (const c of keys(cols)) { data[c] = get(cols, c).slice(off[r], off[r + 1]); }
  if (name === "section" && get(extra, "colors") !== undefined) {
    data["color"] = new Array(off[r + 1] - off[r]).fill(get(extra, "colors")[i]);
  }
  get(sources, name).data = data;
}
for (const k of keys(titles)) { get(titles, k).text = get(texts, k)[i]; }
heading.text = get(texts, "heading")[i].replace(/&/g, "&amp;").replace(/</g, "&lt;");
"""


def _grid_inputs(spec, values):
    return {"explorer": spec.name, "state_code": _state_source_hash(spec), "grid": values}


def _load_grid(store, key):
    """The states of a whole grid from one cache entry (None if missing)."""
    hit = store.load(key)
    if hit is None:
        return None
    arrays, meta = hit
    states = [{"series": {}, "texts": t} for t in meta["texts"]]
    for name, cols in meta["columns"].items():
        bounds = np.concatenate([[0], np.cumsum(arrays[f"{name}/#lengths"])])
        for c in cols:
            whole = arrays[f"{name}/{c}"]
            for i, st in enumerate(states):
                st["series"].setdefault(name, {})[c] = whole[bounds[i]:bounds[i + 1]]
    return states


def _save_grid(store, key, inputs, states):
    arrays, columns = {}, {}
    for name, cols in states[0]["series"].items():
        columns[name] = list(cols)
        arrays[f"{name}/#lengths"] = np.array([len(next(iter(st["series"][name].values()))) for st in states])
        for c in cols:
            arrays[f"{name}/{c}"] = np.concatenate([np.asarray(st["series"][name][c], dtype=float) for st in states])
    try:
        store.save(key, arrays, {"columns": columns, "texts": [st["texts"] for st in states]}, inputs=inputs)
    except OSError:
        pass


def web_explorer(name: str, grid: dict = None, cache=True, n_jobs: int = 1, **base) -> WebExplorer:
    """Evaluate explorer ``name`` on its grid (through the cache) and return its client-side figure.

    The whole grid is one cache entry (quick to read); when it is missing, each state
    is read from its own entry or computed (so grids that share states share the work).

    Parameters
    ----------
    name : {"modal", "bearing", "maneuver", "newmark", "study"}
    grid : dict, optional
        Grid values per slider name, replacing the default grid of that slider.
    cache : bool, str or Path
        ``True``: rotorlab's cache directory; a path: that directory; ``False``: no cache.
    n_jobs : int
        Processes for the states missing from the cache (joblib; -1 = all cores).
    **base
        The base point: the explorer's initial slider values (on the grid).

    Returns
    -------
    WebExplorer
    """
    _checks.choice("name", name, set(SPECS))
    spec = SPECS[name](grid=grid, **base)
    points = _grid_points(spec)
    values = [_values_at(spec, p) for p in points]
    n_jobs = _checks.integer("n_jobs", n_jobs)
    cache_dir = None if cache is True else (False if cache is False else cache)
    if cache_dir is False:
        return WebExplorer(spec, points, [spec.state(**v) for v in values])
    store = Cache(cache_dir, namespace="web_explorer")
    inputs = _grid_inputs(spec, values)
    key = store.key(inputs)
    states = _load_grid(store, key)
    if states is None:
        if n_jobs != 1:
            import joblib

            kwargs = {a.name: a.base for a in spec.axes}
            kwargs["grid"] = {a.name: a.values for a in spec.axes}
            code = _state_source_hash(spec)
            missing = [v for v in values
                       if store.key({"explorer": spec.name, "state_code": code, "values": v}) not in store]
            joblib.Parallel(n_jobs=n_jobs)(joblib.delayed(_compute_job)(name, kwargs, v, cache_dir)
                                           for v in missing)
        states = [_compute(spec, v, store) for v in values]
        _save_grid(store, key, inputs, states)
    return WebExplorer(spec, points, states)
