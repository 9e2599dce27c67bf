"""One operating point: the rotor, its spin speed, the maneuver and the integration settings, validated once.

Every solver takes its settings from an :class:`OperatingPoint`:
:func:`rotorlab.simulate`, :func:`rotorlab.static_equilibrium`,
:func:`rotorlab.equations_of_motion`, :func:`rotorlab.bifurcation` (one point per
swept value), :func:`rotorlab.rotor_lyapunov` and the Lyapunov rerun of
:func:`rotorlab.classify_response`. A public call with loose arguments
(``simulate(rotor, 1000.0, H=0.4, beta=0.3)``) builds the point once, with
:meth:`OperatingPoint.build`, and hands it down; the result keeps it
(``TimeResponse.operating_point``), and so does the cache key of a
sweep. A rerun from a response therefore repeats every setting of the first run:
nothing can be dropped on the way (the tests check it).

The point is frozen; ``dataclasses.replace`` makes a changed copy, validated again.
:func:`resolve` turns a public call's arguments into its point; :func:`sweep_points` makes
the points of a sweep, one per value, with the maneuver's rates (:data:`RATE_PARAMETERS`)
sweepable like any other parameter.

Examples
--------
>>> import rotorlab as rl
>>> op = OperatingPoint(rl.paper_rotor("table3"), 1000.0, rl.pull_up(1.0, pitch_rate=0.05))
>>> resp = op.simulate(revolutions=3, discard=1)
>>> resp.operating_point is op, OperatingPoint.from_response(resp) == op
(True, True)
>>> OperatingPoint.build(op.rotor, 1000.0, H=0.4).maneuver == rl.level_turn(0.4)   # the H shorthand
True
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from . import _checks
from .maneuvers import Maneuver, load_case

#: Fewest steps per revolution accepted, whatever the bearing.
MIN_STEPS_PER_REV = 16
#: Fewest steps per varying-compliance period (``2 pi / (N_b omega_cage)``) accepted.
MIN_STEPS_PER_VC_PERIOD = 8
#: Steps per revolution of a point that does not say (the book's resolution), unless the
#: rotor needs more (:func:`min_steps_per_rev`).
DEFAULT_STEPS_PER_REV = 256
#: The settings of a point besides the rotor and the speed, and their defaults in :meth:`OperatingPoint.build`.
SETTINGS = ("steps_per_rev", "solver", "beta", "gamma", "maneuver_on_shaft")


def min_steps_per_rev(rotor) -> int:
    """Smallest ``steps_per_rev`` that :func:`rotorlab.simulate` accepts for ``rotor``.

    At least :data:`MIN_STEPS_PER_REV`, and :data:`MIN_STEPS_PER_VC_PERIOD` steps
    in each period of the varying-compliance excitation ``N_b omega_cage``.

    Examples
    --------
    >>> import rotorlab as rl
    >>> min_steps_per_rev(rl.paper_rotor("table3")), min_steps_per_rev(rl.paper_rotor("table3", n_balls=30))
    (23, 76)
    """
    vc = max([b.vc_ratio() for b in rotor.ball_bearings], default=0.0)
    return max(MIN_STEPS_PER_REV, math.ceil(MIN_STEPS_PER_VC_PERIOD * vc))


def _is_pure_yaw(m: Maneuver) -> bool:
    wx, _, wz = m.angular_velocity
    return m.is_steady and wx == 0.0 and wz == 0.0 and not any(m.angular_acceleration)


@dataclass(frozen=True)
class OperatingPoint:
    """Rotor, spin speed (rad/s), maneuver and Newmark settings of a run.

    Parameters
    ----------
    rotor : Rotor
    speed : float
        Spin speed, rad/s, in [0, 2e4] (0: the static problem; a time integration needs > 0).
    maneuver : Maneuver, optional
        The load case (:mod:`rotorlab.maneuvers`). Default: straight flight (no base motion).
    steps_per_rev : int, optional
        Time steps per revolution (>= :func:`min_steps_per_rev`); default
        :data:`DEFAULT_STEPS_PER_REV`, or the rotor's minimum if that is larger.
    solver : {"fast", "reference"}
    beta, gamma : float
        Newmark parameters (default: average acceleration).
    maneuver_on_shaft : bool
        Apply the maneuver's terms to the shaft elements too (the paper does not). Only the
        level turn's shaft terms are derived: other base motions raise.

    Examples
    --------
    >>> import rotorlab as rl
    >>> op = OperatingPoint(rl.paper_rotor("table3"), 1000.0, rl.roll(1.0), beta=0.3, gamma=0.55)
    >>> op.steps_per_rev, op.maneuver.kind
    (256, 'roll')
    """

    rotor: object
    speed: float
    maneuver: Maneuver = field(default_factory=Maneuver)
    steps_per_rev: int = None
    solver: str = "fast"
    beta: float = 0.25
    gamma: float = 0.5
    maneuver_on_shaft: bool = False

    def __post_init__(self):
        from .newmark import check_newmark_parameters
        _checks.rotor("rotor", self.rotor)
        speed = _checks.plausible("speed", _checks.non_negative("speed", self.speed, "rad/s"))
        object.__setattr__(self, "speed", speed)
        if not isinstance(self.maneuver, Maneuver):
            raise ValueError(f"maneuver must be a rotorlab Maneuver, got {type(self.maneuver).__name__}")
        low = min_steps_per_rev(self.rotor)
        steps = max(DEFAULT_STEPS_PER_REV, low) if self.steps_per_rev is None else self.steps_per_rev
        object.__setattr__(self, "steps_per_rev", _checks.integer("steps_per_rev", steps, minimum=low))
        _checks.choice("solver", self.solver, {"fast", "reference"})
        beta, gamma = check_newmark_parameters(self.beta, self.gamma)
        object.__setattr__(self, "beta", beta)
        object.__setattr__(self, "gamma", gamma)
        _checks.flag("maneuver_on_shaft", self.maneuver_on_shaft)
        if self.maneuver_on_shaft and not _is_pure_yaw(self.maneuver):
            raise ValueError("maneuver_on_shaft=True needs a steady level turn (a yaw about y only): the "
                             "shaft's terms of other base motions are not derived; got a "
                             f"{self.maneuver.kind} with angular_velocity {self.maneuver.angular_velocity}")

    @classmethod
    def build(cls, rotor, speed: float, H: float = 0.0, yaw_rate: float = None, maneuver: Maneuver = None,
              **settings) -> "OperatingPoint":
        """The point of a call with loose arguments: ``H``/``yaw_rate`` or ``maneuver``, and ``settings``.

        ``H`` and ``yaw_rate`` are shorthand for :func:`rotorlab.maneuvers.load_case`
        (the level turn at the rotor's gravity, yaw rate
        :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE` unless given); ``settings`` are
        fields of :data:`SETTINGS` (``steps_per_rev``, ``solver``, ``beta``, ``gamma``,
        ``maneuver_on_shaft``).

        Examples
        --------
        >>> import rotorlab as rl
        >>> rotor = rl.paper_rotor("table3")
        >>> OperatingPoint.build(rotor, 1000.0, H=1.0, yaw_rate=0.1).maneuver.flight_speed
        98.0
        """
        unknown = set(settings) - set(SETTINGS)
        if unknown:
            raise ValueError(f"unknown setting(s) {sorted(unknown)} of an operating point; allowed: {list(SETTINGS)}")
        if maneuver is not None:
            if (H is not None and H != 0.0) or yaw_rate is not None:
                raise ValueError("give the maneuver either as maneuver=... or by H/yaw_rate, not both")
        else:
            _checks.rotor("rotor", rotor)
            maneuver = load_case(0.0 if H is None else H, yaw_rate, gravity=rotor.gravity)
        return cls(rotor, speed, maneuver, **settings)

    @classmethod
    def level_turn(cls, rotor, speed: float, H: float, yaw_rate: float = None, **settings) -> "OperatingPoint":
        """The paper's operating point: a level turn of load factor ``H`` (default yaw rate
        :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`)."""
        return cls.build(rotor, speed, H=H, yaw_rate=yaw_rate, **settings)

    @classmethod
    def from_response(cls, response) -> "OperatingPoint":
        """The operating point a :class:`rotorlab.TimeResponse` was computed at."""
        return response.operating_point

    # ------------------------------------------------------------ what the maneuver says
    @property
    def H(self) -> float:
        """Load factor of the maneuver (:attr:`rotorlab.Maneuver.load_factor`)."""
        return self.maneuver.load_factor

    @property
    def yaw_rate(self) -> float:
        """``omega_y`` of the maneuver (its final value for a ramp), rad/s."""
        return self.maneuver.angular_velocity[1]

    def at(self, t: float) -> "OperatingPoint":
        """The steady point with the maneuver's rates (and Euler terms) of time ``t``
        (:meth:`rotorlab.Maneuver.frozen`); a steady point is returned as it is."""
        if self.maneuver.is_steady:
            return self
        return replace(self, maneuver=self.maneuver.frozen(t))

    # ------------------------------------------------------------ the solvers
    def equations(self):
        """The equations of motion at this point (:func:`rotorlab.loads.equations_at`, ``t = 0``)."""
        from .loads import equations_at
        return equations_at(self)

    def static_equilibrium(self, cage_angle: float = 0.0):
        """:func:`rotorlab.static_equilibrium` under the maneuver's rates at ``t = 0``."""
        from .equilibrium import static_equilibrium
        return static_equilibrium(self.at(0.0), cage_angle=cage_angle)

    def simulate(self, revolutions: int = 300, discard: int = 200, **run):
        """:func:`rotorlab.simulate` at this point; ``run`` takes ``initial_state``, ``record``, ``decimate``."""
        from .simulate import simulate
        for name in ("speed", "H", "yaw_rate", "maneuver") + SETTINGS:
            if name in run:
                raise ValueError(f"{name} is part of the operating point; make a new OperatingPoint instead")
        return simulate(self, revolutions=revolutions, discard=discard, **run)


#: Defaults of the loose arguments of the public calls (a point given whole must leave them so).
LOOSE_DEFAULTS = dict(H=0.0, yaw_rate=None, maneuver=None, steps_per_rev=(None, DEFAULT_STEPS_PER_REV),
                      solver="fast", beta=0.25, gamma=0.5, maneuver_on_shaft=False)


def resolve(rotor, speed=None, speed_default=None, **loose) -> OperatingPoint:
    """The operating point of a public call: ``rotor`` itself if it is an :class:`OperatingPoint`
    (then ``speed`` and every loose argument must keep its default), else the point
    :meth:`OperatingPoint.build` makes of ``rotor``, ``speed`` and ``loose``.

    Examples
    --------
    >>> import rotorlab as rl
    >>> op = resolve(rl.paper_rotor("table3"), 1000.0, H=0.4, beta=0.3)
    >>> resolve(op) is op, op.beta
    (True, 0.3)
    """
    if isinstance(rotor, OperatingPoint):
        given = [] if speed == speed_default else ["speed"]
        for k, v in loose.items():
            default = LOOSE_DEFAULTS.get(k, ())
            if not (v in default if isinstance(default, tuple) else (v is None if default is None else v == default)):
                given.append(k)
        if given:
            raise ValueError(f"give either an OperatingPoint or {', '.join(given)}, not both "
                             "(dataclasses.replace(point, ...) changes a point)")
        return rotor
    _checks.rotor("rotor", rotor)
    if speed is None:
        raise ValueError("speed (rad/s, >= 0) is required with a rotor")
    return OperatingPoint.build(rotor, speed, **loose)


# ------------------------------------------------------------------ the points of a sweep
#: Sweep parameters that are rates of a maneuver, and the maneuver each belongs to.
RATE_PARAMETERS = {"yaw_rate": "level_turn", "pitch_rate": "pull_up", "roll_rate": "roll"}
#: Sweep parameters that change the load case, not the rotor.
LOAD_CASE_PARAMETERS = ("speed", "H") + tuple(RATE_PARAMETERS)
#: Maneuvers a sweep can run (``maneuver=`` of :func:`rotorlab.bifurcation`).
SWEEP_MANEUVERS = ("level_turn", "pull_up", "roll")
_SWEEP_DEFAULTS = dict(H=0.0, speed=None, steps_per_rev=256, solver="fast", maneuver="level_turn", rate=None,
                       beta=0.25, gamma=0.5, maneuver_on_shaft=False)


def sweep_maneuver(kind: str, H: float, rate: float, gravity: float) -> Maneuver:
    """The :class:`rotorlab.Maneuver` of a sweep value: a level turn or pull-up of load factor ``H``
    at ``rate`` (default :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`), or a roll at ``rate``.

    Examples
    --------
    >>> sweep_maneuver("pull_up", 1.0, None, 9.8).angular_velocity
    (-0.05, 0.0, 0.0)
    """
    from .maneuvers import DEFAULT_YAW_RATE, level_turn, pull_up, roll
    if kind == "roll":
        if H != 0.0:
            raise ValueError(f"H must be 0 with maneuver='roll' (a roll about the shaft carries no load "
                             f"factor), got {H!r}")
        if rate is None:
            raise ValueError("rate (the roll rate, rad/s) is required with maneuver='roll'")
        return roll(rate)
    return (pull_up if kind == "pull_up" else level_turn)(H, DEFAULT_YAW_RATE if rate is None else rate,
                                                         gravity=gravity)


def sweep_point(base: OperatingPoint, parameter: str, value, maneuver="level_turn", H=0.0, rate=None):
    """The :class:`OperatingPoint` of one value of a sweep.

    ``base`` holds the rotor, the fixed speed (any, for a speed sweep) and the integration
    settings; the swept ``parameter`` takes ``value``; the load case is ``maneuver`` at
    ``H`` and ``rate`` unless one of them is swept, or ``base.maneuver`` with ``maneuver=None``
    (then ``parameter`` must be ``"speed"`` or a rotor parameter).

    Examples
    --------
    >>> import rotorlab as rl
    >>> base = rl.OperatingPoint(rl.paper_rotor("table3"), 1000.0)
    >>> sweep_point(base, "roll_rate", 2.0, maneuver="roll").maneuver.angular_velocity
    (0.0, 0.0, 2.0)
    >>> sweep_point(base, "clearance", 1e-5, H=1.0).rotor.ball_bearings[0].clearance
    1e-05
    """
    load_case = parameter in LOAD_CASE_PARAMETERS
    rotor = base.rotor if load_case else base.rotor.with_parameter(parameter, value)
    if maneuver is None:
        if load_case and parameter != "speed":
            raise ValueError(f"sweeping {parameter!r} needs the maneuver's kind (maneuver=...), not a fixed maneuver")
        m = base.maneuver
    else:
        m = sweep_maneuver(maneuver, value if parameter == "H" else H,
                           value if parameter in RATE_PARAMETERS else rate, rotor.gravity)
    return replace(base, rotor=rotor, speed=value if parameter == "speed" else base.speed, maneuver=m)


def sweep_points(rotor, parameter: str, values, H: float = 0.0, speed: float = None, steps_per_rev: int = 256,
                 solver: str = "fast", beta: float = 0.25, gamma: float = 0.5, maneuver: str = "level_turn",
                 rate: float = None, maneuver_on_shaft: bool = False):
    """Check a sweep's parameter, values and load case, and make its points (arguments as
    :func:`rotorlab.bifurcation`'s).

    Every value is checked as the point it will run before any is computed.

    Returns
    -------
    rotor, values, points, load
        The rotor, the values (float array), ``points[value]`` (:class:`OperatingPoint`), and the
        load case and integration settings in words (``H``, ``speed``, ``maneuver``, ``rate``,
        ``steps_per_rev``, ``solver``, ``beta``, ``gamma``, ``maneuver_on_shaft``) for the sweep's record.

    Examples
    --------
    >>> import rotorlab as rl
    >>> _, _, points, load = sweep_points(rl.paper_rotor("table3"), "roll_rate", [1.0, 2.0], speed=1000.0,
    ...                                   maneuver="roll")
    >>> [p.maneuver.angular_velocity[2] for p in points.values()], load["maneuver"]
    ([1.0, 2.0], 'roll')
    """
    given = None
    if isinstance(rotor, OperatingPoint):      # a whole point: its maneuver and settings, over speed or the rotor
        loose = [k for k, v in dict(H=H, speed=speed, steps_per_rev=steps_per_rev, solver=solver, maneuver=maneuver,
                                    rate=rate, beta=beta, gamma=gamma, maneuver_on_shaft=maneuver_on_shaft).items()
                 if v != _SWEEP_DEFAULTS[k]]
        if loose:
            raise ValueError(f"give either an OperatingPoint or {', '.join(loose)}, not both")
        if parameter in LOAD_CASE_PARAMETERS and parameter != "speed":
            raise ValueError(f"sweeping {parameter!r} needs a rotor and maneuver=... (a point fixes its maneuver)")
        given, rotor = rotor, rotor.rotor
        speed = None if parameter == "speed" else given.speed
    _checks.rotor("rotor", rotor, needs=("with_parameter",))
    names = set(LOAD_CASE_PARAMETERS) | set(getattr(rotor, "PARAMETERS", {}))
    _checks.choice("parameter", parameter, names)
    _checks.choice("maneuver", maneuver, set(SWEEP_MANEUVERS))
    if parameter in RATE_PARAMETERS and RATE_PARAMETERS[parameter] != maneuver:
        raise ValueError(f"parameter {parameter!r} needs maneuver={RATE_PARAMETERS[parameter]!r}, got {maneuver!r}")
    if parameter == "H" and maneuver == "roll":
        raise ValueError("parameter 'H' needs maneuver='level_turn' or 'pull_up' (a roll has no load factor)")
    vals = _checks.finite_array("values", values, ndim=1)
    if vals.size == 0 or np.unique(vals).size != vals.size:
        raise ValueError("values must be a non-empty sequence of distinct numbers")
    if parameter == "speed":
        if speed is not None:
            raise ValueError("speed must be None when the swept parameter is 'speed'")
        if np.any(vals <= 0):
            raise ValueError("values of 'speed' must be > 0 rad/s")
    elif speed is None:
        raise ValueError(f"speed (rad/s, > 0) is required when sweeping {parameter!r}")
    else:
        _checks.positive("speed", speed, "rad/s")
    if given is not None:
        base, maneuver, H, rate = given, None, given.H, None
    else:
        base = OperatingPoint(rotor, float(vals[0]) if parameter == "speed" else speed,
                              steps_per_rev=steps_per_rev, solver=solver, beta=beta, gamma=gamma)
        H = 0.0 if parameter == "H" else _checks.plausible("H", H)
        rate = None if rate is None or parameter in RATE_PARAMETERS else _checks.finite("rate", rate)
    points = {}
    for v in vals.tolist():
        try:
            p = sweep_point(base, parameter, v, maneuver, H, rate)
            points[v] = p if given is not None else replace(p, maneuver_on_shaft=maneuver_on_shaft)
        except ValueError as exc:
            raise ValueError(f"values: {parameter} = {v!r} is not allowed: {exc}") from None
    load = dict(H=None if parameter == "H" else H, speed=None if parameter == "speed" else base.speed,
                steps_per_rev=base.steps_per_rev, solver=base.solver, beta=base.beta, gamma=base.gamma,
                maneuver_on_shaft=base.maneuver_on_shaft if given is not None else maneuver_on_shaft,
                maneuver=base.maneuver.kind if given is not None else maneuver, rate=rate)
    return rotor, vals, points, load
