"""One operating point: the rotor, its spin speed, the maneuver and the integration settings, validated once.

A :class:`OperatingPoint` is frozen, so a run can be repeated from it exactly,
and :meth:`OperatingPoint.from_response` reads it back from a
:class:`rotorlab.TimeResponse`, so that nothing a run depends on is dropped
between a first run and a rerun (the tests check the round trip).

Examples
--------
>>> import rotorlab as rl
>>> op = OperatingPoint(rl.paper_rotor("table3"), 1000.0, rl.pull_up(1.0, pitch_rate=0.05))
>>> resp = op.simulate(revolutions=3, discard=1)
>>> OperatingPoint.from_response(resp) == op
True
"""
from __future__ import annotations

from dataclasses import dataclass, field

from . import _checks
from .maneuvers import Maneuver, level_turn
from .newmark import check_newmark_parameters


@dataclass(frozen=True)
class OperatingPoint:
    """Rotor, spin speed (rad/s), maneuver and Newmark settings of a run.

    Parameters
    ----------
    rotor : Rotor
    speed : float
        Spin speed, rad/s, in (0, 2e4].
    maneuver : Maneuver, optional
        Default: straight flight (no base motion).
    steps_per_rev : int
        Time steps per revolution (>= :func:`rotorlab.min_steps_per_rev`).
    solver : {"fast", "reference"}
    beta, gamma : float
        Newmark parameters.
    """

    rotor: object
    speed: float
    maneuver: Maneuver = field(default_factory=Maneuver)
    steps_per_rev: int = 256
    solver: str = "fast"
    beta: float = 0.25
    gamma: float = 0.5

    def __post_init__(self):
        from .simulate import min_steps_per_rev
        _checks.rotor("rotor", self.rotor)
        speed = _checks.plausible("speed", _checks.positive("speed", self.speed, "rad/s"))
        object.__setattr__(self, "speed", speed)
        if not isinstance(self.maneuver, Maneuver):
            raise ValueError(f"maneuver must be a rotorlab Maneuver, got {type(self.maneuver).__name__}")
        object.__setattr__(self, "steps_per_rev", _checks.integer(
            "steps_per_rev", self.steps_per_rev, minimum=min_steps_per_rev(self.rotor)))
        _checks.choice("solver", self.solver, {"fast", "reference"})
        beta, gamma = check_newmark_parameters(self.beta, self.gamma)
        object.__setattr__(self, "beta", beta)
        object.__setattr__(self, "gamma", gamma)

    @classmethod
    def level_turn(cls, rotor, speed: float, H: float, yaw_rate: float = None, **settings):
        """The paper's operating point: a level turn of load factor ``H`` (yaw rate: the rotor's)."""
        w = rotor.yaw_rate if yaw_rate is None else yaw_rate
        return cls(rotor, speed, level_turn(H, yaw_rate=w, gravity=rotor.gravity), **settings)

    @classmethod
    def from_response(cls, response):
        """The operating point a :class:`rotorlab.TimeResponse` was computed at."""
        m = response.maneuver
        if m is None:
            m = level_turn(response.H, yaw_rate=response.yaw_rate, gravity=response.rotor.gravity) \
                if response.H != 0 else Maneuver((0.0, response.yaw_rate, 0.0), 0.0)
        return cls(response.rotor, response.speed, m, response.steps_per_rev, response.solver,
                   response.beta, response.gamma)

    def equations(self):
        """The equations of motion at this point (:func:`rotorlab.equations_of_motion`, ``t = 0``)."""
        from .loads import equations_of_motion
        return equations_of_motion(self.rotor, self.speed, maneuver=self.maneuver)

    def static_equilibrium(self, cage_angle: float = 0.0):
        """:func:`rotorlab.static_equilibrium` under the maneuver's rates at ``t = 0``."""
        from .equilibrium import static_equilibrium
        return static_equilibrium(self.rotor, speed=self.speed, cage_angle=cage_angle,
                                  maneuver=self.maneuver.frozen(0.0) if not self.maneuver.is_steady
                                  else self.maneuver)

    def simulate(self, revolutions: int = 300, discard: int = 200, **run):
        """:func:`rotorlab.simulate` at this point; ``run`` takes ``initial_state``, ``record``, ``decimate``."""
        from .simulate import simulate
        for name in ("H", "yaw_rate", "maneuver", "steps_per_rev", "solver", "beta", "gamma"):
            if name in run:
                raise ValueError(f"{name} is part of the operating point; make a new OperatingPoint instead")
        return simulate(self.rotor, self.speed, revolutions=revolutions, discard=discard,
                        maneuver=self.maneuver, steps_per_rev=self.steps_per_rev, solver=self.solver,
                        beta=self.beta, gamma=self.gamma, **run)
