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

The point is a plain frozen value: it knows no solver (``rl.simulate(point)`` runs it,
``rl.static_equilibrium(point)`` balances it), and it imports only :mod:`rotorlab.maneuvers`
and ``rotorlab._checks``, so every solver may import it. ``dataclasses.replace`` makes a
changed copy, validated again. :func:`resolve` turns a public call's arguments into its point.
The defaults of the settings are named here once (:data:`DEFAULT_BETA`, :data:`DEFAULT_GAMMA`,
:data:`DEFAULT_STEPS_PER_REV`, :data:`DEFAULT_SOLVER`, :data:`DEFAULT_CAGE`).

Examples
--------
>>> import rotorlab as rl
>>> op = OperatingPoint(rl.paper_rotor("table3"), 1000.0, rl.pull_up(1.0, pitch_rate=0.05))
>>> resp = rl.simulate(op, revolutions=3, discard=1)
>>> resp.operating_point is op, OperatingPoint.from_response(resp) == op
(True, True)
>>> OperatingPoint.build(op.rotor, 1000.0, H=0.4).maneuver == rl.level_turn(0.4)   # the H shorthand
True
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from . import _checks
from .maneuvers import Maneuver, load_case

#: Fewest steps per revolution accepted, whatever the bearing.
MIN_STEPS_PER_REV = 16
#: Fewest steps per varying-compliance period (``2 pi / (N_b omega_cage)``) accepted.
MIN_STEPS_PER_VC_PERIOD = 8
#: Steps per revolution of a point that does not say (the book's resolution), unless the
#: model names its own (``default_steps_per_rev``) or needs more (:func:`min_steps_per_rev`).
DEFAULT_STEPS_PER_REV = 256
#: Newmark's ``beta`` of a point that does not say (average acceleration, with :data:`DEFAULT_GAMMA`).
DEFAULT_BETA = 0.25
#: Newmark's ``gamma`` of a point that does not say.
DEFAULT_GAMMA = 0.5
#: The solver of a point that does not say (a key of ``rotorlab.simulate.SOLVERS``).
DEFAULT_SOLVER = "fast"
#: Solver names a point accepts (the keys of ``rotorlab.simulate.SOLVERS``).
SOLVER_NAMES = ("fast", "reference")
#: The cage of a point that does not say: the balls roll at the cage speed (varying compliance).
DEFAULT_CAGE = "running"
#: The cage settings: ``"running"`` (the balls roll at the cage speed) or ``"frozen"`` (held at
#: their angles at ``t = 0``: no varying compliance).
CAGES = ("running", "frozen")
#: The settings of a point besides the rotor and the speed, and their defaults in :meth:`OperatingPoint.build`.
SETTINGS = ("steps_per_rev", "solver", "beta", "gamma", "maneuver_on_shaft", "cage")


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


#: What a point reads of its model (a sweep's toy model may have no more); a solver asks for the
#: whole contract of :class:`rotorlab.model.Model` when it runs the point.
POINT_NEEDS = ("dofs", "n_dof", "ball_bearings", "gravity")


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
        Time steps per revolution (>= :func:`min_steps_per_rev`); default the model's
        ``default_steps_per_rev`` (:data:`DEFAULT_STEPS_PER_REV` for a :class:`rotorlab.Rotor`),
        or the rotor's minimum if that is larger.
    solver : {"fast", "reference"}
        Default :data:`DEFAULT_SOLVER`.
    beta, gamma : float
        Newmark parameters, ``beta`` in (0, 1/2], ``gamma`` in [1/2, 1] (default
        :data:`DEFAULT_BETA`, :data:`DEFAULT_GAMMA`: average acceleration).
    maneuver_on_shaft : bool
        Apply the maneuver's terms to the shaft elements too (the paper does not). Only the
        level turn's shaft terms are derived: other base motions raise.
    cage : {"running", "frozen"}
        ``"running"`` (default, :data:`DEFAULT_CAGE`): the balls roll at the cage speed and the
        bearing's stiffness pulses at ``N_b omega_cage``; ``"frozen"``: the balls stay at their
        angles at ``t = 0``.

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
    solver: str = DEFAULT_SOLVER
    beta: float = DEFAULT_BETA
    gamma: float = DEFAULT_GAMMA
    maneuver_on_shaft: bool = False
    cage: str = DEFAULT_CAGE

    def __post_init__(self):
        _checks.rotor("rotor", self.rotor, needs=POINT_NEEDS, contract=False)
        speed = _checks.plausible("speed", _checks.non_negative("speed", self.speed, "rad/s"))
        object.__setattr__(self, "speed", speed)
        if not isinstance(self.maneuver, Maneuver):
            raise ValueError(f"maneuver must be a rotorlab Maneuver, got {type(self.maneuver).__name__}")
        low = min_steps_per_rev(self.rotor)
        default = getattr(self.rotor, "default_steps_per_rev", DEFAULT_STEPS_PER_REV)
        steps = max(default, low) if self.steps_per_rev is None else self.steps_per_rev
        object.__setattr__(self, "steps_per_rev", _checks.integer("steps_per_rev", steps, minimum=low))
        _checks.choice("solver", self.solver, SOLVER_NAMES)
        _checks.choice("cage", self.cage, CAGES)
        beta, gamma = _checks.check_newmark_parameters(self.beta, self.gamma)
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
        ``maneuver_on_shaft``, ``cage``).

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
            _checks.rotor("rotor", rotor, needs=POINT_NEEDS, contract=False)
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


#: Defaults of the loose arguments of the public calls (a point given whole must leave them so).
LOOSE_DEFAULTS = dict(H=0.0, yaw_rate=None, maneuver=None, steps_per_rev=(None, DEFAULT_STEPS_PER_REV),
                      solver=DEFAULT_SOLVER, beta=DEFAULT_BETA, gamma=DEFAULT_GAMMA, maneuver_on_shaft=False,
                      cage=DEFAULT_CAGE)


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
    _checks.rotor("rotor", rotor, needs=POINT_NEEDS, contract=False)
    if speed is None:
        raise ValueError("speed (rad/s, >= 0) is required with a rotor")
    return OperatingPoint.build(rotor, speed, **loose)
