"""Explorer of the study chapters: one operating point of the paper's rotor, read four ways.

:class:`StudyExplorer` is a :class:`rotorlab.figures.widgets.Explorer`: sliders for the spin
speed, the maneuver load factor ``H``, the bearing clearance, the Hertz contact
stiffness and the number of balls; each change runs a short simulation of
``paper_rotor("table3")`` with those values (:func:`rotorlab.simulate`) and redraws

* the orbit of disc 1 over the last revolutions, with its once-per-revolution points;
* the Poincare section alone, zoomed on the points (a VC torus is a small closed
  curve, which the orbit panel is too coarse to show);
* the amplitude spectrum on the order axis ``f / f_r``, with the lines that a
  response forced only by the rotation and the varying compliance can hold
  (``m f_r + n f_vc``, :func:`rotorlab.spectrum.combination_orders`) marked;
* the motion class of :func:`rotorlab.classify_response`, in the title.

A checkbox chooses where each run starts: at the static equilibrium (the default,
so that the figure depends on the slider values only), or at the final state of
the previous run, as within a sweep chunk, so that stepping the speed follows one
attractor the way a sweep does (and ticking the box alone runs on for another
``revolutions``).

By default each run has the sweeps' length (300 revolutions, the first 200
discarded as transient, 100 Poincare points), and, as a sweep does, runs on from its
final state while its verdict says it is still settling (:func:`settled_run`, up to
:data:`RUN_ON` more revolutions); the classification uses the Lyapunov exponent where
the strobe points do not decide. The title names the class in words
(:func:`motion_words`) beside the classifier's label.

Examples
--------
>>> ex = StudyExplorer(revolutions=40, discard=20)
>>> ex.update(speed=800.0)
>>> ex.response.speed
800.0
>>> round(ex.vc_ratio, 4)                  # 9 balls: f_vc = 9 R_i / (R_i + R_o) f_r
2.8266
"""
from __future__ import annotations

import time
from dataclasses import replace

import ipywidgets as widgets
import numpy as np
from matplotlib.ticker import MaxNLocator

from .. import _checks
from ..operating_point import DEFAULT_STEPS_PER_REV
from ..classify import MIN_SAMPLES
from ..classify_rotor import classify_response, vc_ratios
from .._errors import ConvergenceError
from .plotting_nonlinear import KIND_COLORS, plot_orbit, plot_poincare, plot_spectrum
from ..presets import paper_rotor
from ..simulate import min_steps_per_rev, simulate
from ..spectrum import combination_orders, orbit, spectrum
from .widgets import CONTROL_LAYOUT, CONTROL_STYLE, Explorer
from .widgets import slider as _slider

_STYLE, _LAYOUT = CONTROL_STYLE, CONTROL_LAYOUT
UM = 1e6   # metres -> micrometres, for the axes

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


#: Slider ranges: name -> (low, high).
RANGES = {"speed": (500.0, 2500.0), "H": (0.0, 2.0), "clearance": (0.0, 6e-5),
          "contact_stiffness": (1e8, 1e10), "n_balls": (4, 30)}



class StudyExplorer(Explorer):
    """Speed, load factor, clearance, contact stiffness and ball number -> orbit, section, spectrum, kind.

    Parameters
    ----------
    speed : float
        Spin speed, rad/s, in ``[500, 2500]``.
    H : float
        Maneuver load factor ``omega_y V / g``, in ``[0, 2]``.
    clearance : float
        Bearing clearance ``delta_0``, m, in ``[0, 6e-5]`` (Table 3 states 5e-5).
    contact_stiffness : float
        Hertz contact constant ``k_c``, N/m^1.5, in ``[1e8, 1e10]``.
    n_balls : int
        Balls per bearing ``N_b``, in ``[4, 30]``.
    revolutions, discard : int
        Length of each run and the revolutions left out as transient
        (``discard >= 0``, at least 16 revolutions kept for the classification).
    steps_per_rev : int
        Time steps per revolution (raised to :func:`rotorlab.min_steps_per_rev` if
        a large ball number needs more).
    orbit_revolutions : int
        Revolutions drawn in the orbit panel (>= 1).
    part : str
        The part whose motion is shown (default ``"disc1"``).
    run_on : int
        Revolutions a run may add while its verdict is still settling (:func:`settled_run`; 0: none).
    continuation : bool
        Initial state of the checkbox "continue from the last run": when ticked, each
        run starts from the final state of the previous one (as within a sweep chunk),
        so that stepping the speed slider follows an attractor the way a sweep does;
        when not, each run starts from the static equilibrium and what is drawn
        depends on the slider values only.

    Attributes
    ----------
    rotor : Rotor
        The rotor with the current bearing parameters.
    response : TimeResponse or None
        The last run (None if its Newton iteration failed).
    motion : MotionClass or None
        Its classification.
    spectrum : Spectrum or None
        Spectrum of the ``x`` displacement of ``part``.
    vc_ratio : float
        The current ``f_vc / f_r = N_b R_i / (R_i + R_o)``.
    error : str or None
        The solver's message when a run failed.
    update_seconds : float
        Wall time of the last redraw (simulation, classification, drawing and PNG), s.
    orbit_line, section_points, spectrum_line, vc_lines
        The artists drawn (the tests read their data).

    Examples
    --------
    >>> ex = StudyExplorer(speed=1100.0, clearance=5e-6)
    >>> ex.motion.label                        # a period-doubled VC torus
    'vc-quasi-periodic, period-2'
    >>> ex.update(clearance=5e-5)              # Table 3's clearance
    >>> ex.motion.kind
    'chaotic'
    """

    def __init__(self, speed: float = 1000.0, H: float = 0.0, clearance: float = 5e-6,
                 contact_stiffness: float = 5e9, n_balls: int = 9, revolutions: int = 300, discard: int = 200,
                 steps_per_rev: int = DEFAULT_STEPS_PER_REV, orbit_revolutions: int = 10, part: str = "disc1",
                 continuation: bool = False, run_on: int = RUN_ON):
        for name, value in (("speed", speed), ("H", H), ("clearance", clearance),
                            ("contact_stiffness", contact_stiffness)):
            _checks.in_range(name, value, *RANGES[name])
        n_balls = _checks.integer("n_balls", n_balls, *RANGES["n_balls"])
        self.revolutions = _checks.integer("revolutions", revolutions, minimum=17)
        self.discard = _checks.integer("discard", discard, minimum=0, maximum=self.revolutions - MIN_SAMPLES)
        self.steps_per_rev = _checks.integer("steps_per_rev", steps_per_rev, minimum=16)
        self.orbit_revolutions = _checks.integer("orbit_revolutions", orbit_revolutions, minimum=1)
        self.run_on = _checks.integer("run_on", run_on, minimum=0)
        self.part = part
        self.rotor = paper_rotor("table3")
        self.rotor.dofs.index(part, "x")                  # ValueError for an unknown part
        controls = {
            "speed": _slider(widgets.FloatSlider, "speed Ω (rad/s)", value=speed, min=500.0, max=2500.0,
                             step=25.0, readout_format=".0f"),
            "H": _slider(widgets.FloatSlider, "load factor H", value=H, min=0.0, max=2.0, step=0.05,
                         readout_format=".2f"),
            "clearance": _slider(widgets.FloatSlider, "clearance δ₀ (m)", value=clearance, min=0.0,
                                 max=6e-5, step=1e-6, readout_format=".1e"),
            "contact_stiffness": _slider(widgets.FloatLogSlider, "contact constant k_c (N/m^1.5)",
                                         value=contact_stiffness, base=10, min=8, max=10, step=0.05,
                                         readout_format=".2e"),
            "n_balls": _slider(widgets.IntSlider, "balls N_b", value=n_balls, min=4, max=30),
            "continuation": widgets.Checkbox(value=bool(continuation), description="continue from the last run",
                                             style=_STYLE, layout=_LAYOUT),
        }
        super().__init__(controls, figsize=(11.0, 4.2))
        # A fixed layout: the constrained layout of the base class would double the time to render.
        self.figure.set_layout_engine(None)
        self.ax_orbit, self.ax_section, self.ax_spectrum = self.figure.subplots(
            1, 3, gridspec_kw={"width_ratios": (1.0, 1.0, 1.4)})
        self.figure.subplots_adjust(left=0.07, right=0.99, bottom=0.13, top=0.80, wspace=0.38)
        self.update_seconds = 0.0
        self.response = None
        self.redraw()

    def redraw(self) -> None:
        """Recompute and redraw, and time it (stored in ``update_seconds``)."""
        tic = time.perf_counter()
        super().redraw()
        self.update_seconds = time.perf_counter() - tic

    def _run(self, speed, H, clearance, contact_stiffness, n_balls, continuation):
        b = self.rotor.ball_bearings[0]
        start = self.response.final_state if continuation and self.response is not None else None
        if (b.clearance, b.contact_stiffness, b.n_balls) != (clearance, contact_stiffness, n_balls):
            self.rotor = paper_rotor("table3", clearance=clearance, contact_stiffness=contact_stiffness,
                                     n_balls=int(n_balls))
        self.vc_ratio = vc_ratios(self.rotor)[0]
        steps = max(self.steps_per_rev, min_steps_per_rev(self.rotor))
        try:
            self.response, self.motion = settled_run(self.rotor, speed, H, revolutions=self.revolutions,
                                                     discard=self.discard, steps_per_rev=steps,
                                                     part=self.part, initial_state=start, run_on=self.run_on)
        except ConvergenceError as exc:
            self.response, self.motion, self.spectrum, self.error = None, None, None, str(exc)
            return
        self.error = None
        self.spectrum = spectrum(self.response, self.part, "x")

    def draw(self, speed, H, clearance, contact_stiffness, n_balls, continuation=False):
        """Simulate and redraw for the given operating point (SI units)."""
        self._run(speed, H, clearance, contact_stiffness, n_balls, continuation)
        for ax in (self.ax_orbit, self.ax_section, self.ax_spectrum):
            ax.clear()
        setting = (f"Ω = {speed:.0f} rad/s, H = {H:.2f}, δ₀ = {clearance * UM:g} µm, "
                   f"$k_c$ = {contact_stiffness / 1e9:g}·10$^9$ N/m$^{{1.5}}$, N_b = {n_balls} "
                   f"($f_{{vc}}$ = {self.vc_ratio:.4f} $f_r$)")
        if self.response is None:
            self.orbit_line = self.section_points = self.spectrum_line = None
            self.vc_lines = []
            self.ax_orbit.text(0.02, 0.5, "the solver failed:\n" + self.error[:200], fontsize=8, wrap=True,
                               transform=self.ax_orbit.transAxes)
            self.figure.suptitle(setting + ": no result", fontsize=10)
            return
        resp, part = self.response, self.part
        color = KIND_COLORS[self.motion.kind]
        orb = orbit(resp, part, revolutions=min(self.orbit_revolutions, self.revolutions - self.discard))
        plot_orbit(orb, ax=self.ax_orbit, color="0.45", lw=0.6)
        self.orbit_line = self.ax_orbit.lines[-1]
        pts = resp.poincare(part)
        self.ax_orbit.plot(pts[:, 0] * UM, pts[:, 1] * UM, "o", ms=3, color=color)
        self.ax_orbit.set_title(f"orbit, last {self.orbit_revolutions} revolutions", fontsize=9)

        plot_poincare(pts, ax=self.ax_section, labels=(f"{part} x (µm)", f"{part} y (µm)"), color=color)
        self.section_points = self.ax_section.lines[-1]
        self.ax_section.ticklabel_format(useOffset=False)
        self.ax_section.xaxis.set_major_locator(MaxNLocator(4))
        self.ax_section.set_title(f"Poincaré section: {pts.shape[0]} points", fontsize=9)

        plot_spectrum(self.spectrum, ax=self.ax_spectrum, max_order=5.0, peaks=3)
        self.spectrum_line = self.ax_spectrum.lines[0]
        top = float(np.max(self.spectrum.amplitude[1:])) * UM
        if top > 0.0:
            self.ax_spectrum.set_ylim(top * 1e-5, top * 3.0)   # five decades below the largest line
        self.vc_lines = []
        for o in combination_orders([self.vc_ratio], 1, 5.0):
            if o > 0 and abs(o - round(o)) > 1e-9:
                self.vc_lines.append(self.ax_spectrum.axvline(o, color="tab:green", ls=":", lw=0.8))
        self.ax_spectrum.set_title(f"{part} x spectrum; dotted: $m f_r \\pm f_{{vc}}$", fontsize=9)
        for ax in (self.ax_orbit, self.ax_section, self.ax_spectrum):
            ax.tick_params(labelsize=8)
            ax.xaxis.label.set_size(8)
            ax.yaxis.label.set_size(8)
            ax.grid(alpha=0.3)
        last = self.revolutions + self.motion.extension
        self.figure.suptitle(f"{setting}\n{motion_words(self.motion, self.revolutions)} [{self.motion.label}, "
                             f"revolutions {last - self.revolutions + self.discard}-{last}]", fontsize=10,
                             color=color)
