"""Explorer of the study chapters, driven from code: one operating point of the paper's rotor, read four ways.

:class:`StudyExplorer` is the live explorer of ``web_explorer("study")`` (the same state
function, :func:`rotorlab.figures.explorers_states.study_state`, the same Bokeh figure), without
a precomputed grid, and with one control more: a checkbox that chooses where each run starts. Its
sliders set the spin speed, the maneuver load factor ``H``, the bearing clearance, the Hertz
contact stiffness and the number of balls; each change runs ``paper_rotor("table3")`` with those
values (:func:`rotorlab.figures.explorers_states.study_run`) and draws

* the orbit of disc 1 over the last revolutions, with its once-per-revolution points;
* the Poincare section alone, zoomed on the points (a VC torus is a small closed
  curve, which the orbit panel is too coarse to show);
* the amplitude spectrum on the order axis ``f / f_r``, with the lines that a
  response forced only by the rotation and the varying compliance can hold
  (``m f_r + n f_vc``, :func:`rotorlab.spectrum.combination_orders`) marked;
* the motion class of :func:`rotorlab.classify_response`, in words, in the heading.

The checkbox "continue from the last run" starts each run at the final state of the previous
one, as within a sweep chunk, so that stepping the speed follows one attractor the way a sweep
does (and ticking the box alone runs on for another ``revolutions``); unticked (the default),
each run starts at the static equilibrium, so that the figure depends on the slider values only,
as the book's precomputed states do.

By default each run has the sweeps' length (300 revolutions, the first 200 discarded as
transient, 100 Poincare points), and runs on from its final state while its verdict says it is
still settling (:func:`rotorlab.figures.explorers_states.settled_run`, up to
:data:`rotorlab.figures.explorers_states.RUN_ON` more revolutions).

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

import ipywidgets as widgets

from .. import _checks
from ..classify import MIN_SAMPLES
from ..operating_point import DEFAULT_STEPS_PER_REV
from ..presets import paper_rotor
from .explorers_controls import CONTROL_LAYOUT, CONTROL_STYLE
from .explorers_states import RUN_ON, study_run, study_spec, study_view
from .explorers_web import LiveExplorer, single_state

#: Slider ranges: name -> (low, high).
RANGES = {"speed": (500.0, 2500.0), "H": (0.0, 2.0), "clearance": (0.0, 6e-5),
          "contact_stiffness": (1e8, 1e10), "n_balls": (4, 30)}


class StudyExplorer(LiveExplorer):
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
    continuation : bool
        Initial state of the checkbox "continue from the last run" (see the module's text).
    run_on : int
        Revolutions a run may add while its verdict is still settling (0: none).

    Attributes
    ----------
    run : StudyRun
        The last run (:class:`rotorlab.figures.explorers_states.StudyRun`).
    response : TimeResponse or None
        Its response (None if its Newton iteration failed).
    motion : MotionClass or None
        Its classification.
    rotor : Rotor
        The rotor with the current bearing parameters.
    vc_ratio : float
        The current ``f_vc / f_r = N_b R_i / (R_i + R_o)``.
    error : str or None
        The solver's message when a run failed.
    state : dict
        What the figure draws (:func:`rotorlab.figures.explorers_states.study_view` of the run).
    update_seconds : float
        Wall time of the last update (simulation, classification, the figure's new data), s.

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
        values = {name: _checks.in_range(name, value, *RANGES[name])
                  for name, value in (("speed", speed), ("H", H), ("clearance", clearance),
                                      ("contact_stiffness", contact_stiffness))}
        values["n_balls"] = _checks.integer("n_balls", n_balls, *RANGES["n_balls"])
        revolutions = _checks.integer("revolutions", revolutions, minimum=17)
        self.run_options = {
            "revolutions": revolutions,
            "discard": _checks.integer("discard", discard, minimum=0, maximum=revolutions - MIN_SAMPLES),
            "steps_per_rev": _checks.integer("steps_per_rev", steps_per_rev, minimum=16),
            "run_on": _checks.integer("run_on", run_on, minimum=0), "part": part}
        self.view_options = {"orbit_revolutions": _checks.integer("orbit_revolutions", orbit_revolutions, minimum=1)}
        paper_rotor("table3").dofs.index(part, "x")                  # ValueError for an unknown part
        spec = study_spec(**values, grid={name: list(r) for name, r in RANGES.items()})
        self.run = None
        state = self._state(values, None)
        checkbox = widgets.Checkbox(value=bool(continuation), description="continue from the last run",
                                    style=CONTROL_STYLE, layout=CONTROL_LAYOUT)
        super().__init__(single_state(spec, state), extra_controls={"continuation": checkbox})

    def compute(self, values: dict) -> dict:
        """Run at ``values`` (from the last run's final state when the checkbox is ticked) and draw it."""
        start = None
        if self.controls["continuation"].value and self.run is not None and self.run.response is not None:
            start = self.run.response.final_state
        return self._state(values, start)

    def _state(self, values, start):
        self.run = study_run(**values, **self.run_options, initial_state=start)
        return study_view(self.run, **self.view_options)

    @property
    def response(self):
        return self.run.response

    @property
    def motion(self):
        return self.run.motion

    @property
    def rotor(self):
        return self.run.rotor

    @property
    def vc_ratio(self) -> float:
        return self.run.vc_ratio

    @property
    def error(self):
        return self.run.error
