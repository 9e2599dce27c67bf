"""The result of a time integration: :class:`TimeResponse`, and the :class:`State` to continue from.

A response keeps only what was asked for, so that long runs stay small:

* the **continuous record** starts after ``discard`` revolutions and holds every
  ``decimate``-th step, for the recorded parts only (all their directions);
* the **once-per-revolution samples** (Poincare section) are taken at
  ``t = k T`` (``T = 2 pi / Omega``) for ``k = discard ... revolutions - 1``,
  whatever ``decimate`` is; with ``decimate`` dividing ``steps_per_rev`` they are
  also points of the continuous record;
* the **final state** at ``t = revolutions T``, exact, to continue a sweep from.

Examples
--------
>>> import numpy as np
>>> s = State(q=np.zeros(3), v=np.zeros(3), cage_angle=0.0)
>>> s.q.shape, s.cage_angle
((3,), 0.0)
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import _checks


@dataclass(frozen=True)
class State:
    """Displacements ``q`` (m, rad), velocities ``v`` and cage angle of the rotor at one instant.

    ``cage_angle`` (rad) is the angle of ball 1 of every ball bearing, or a
    sequence with one angle per ball bearing.

    Examples
    --------
    >>> State(np.ones(2), np.zeros(2), 0.1).cage_angle
    0.1
    """

    q: np.ndarray
    v: np.ndarray
    cage_angle: object = 0.0

    def __post_init__(self):
        q = _checks.finite_array("q", self.q, ndim=1).copy()
        v = _checks.finite_array("v", self.v, ndim=1).copy()
        if q.shape != v.shape:
            raise ValueError(f"q and v must have the same shape, got {q.shape} and {v.shape}")
        q.flags.writeable = False
        v.flags.writeable = False
        object.__setattr__(self, "q", q)
        object.__setattr__(self, "v", v)
        if np.ndim(self.cage_angle) == 0:
            object.__setattr__(self, "cage_angle", _checks.finite("cage_angle", self.cage_angle))
        else:
            a = _checks.finite_array("cage_angle", self.cage_angle, ndim=1)
            object.__setattr__(self, "cage_angle", tuple(float(x) for x in a))

    def cage_angles(self, n_bearings: int) -> np.ndarray:
        """One cage angle per ball bearing (a scalar is broadcast; ``rotorlab._checks.angles``)."""
        return _checks.angles("cage_angle", self.cage_angle, n_bearings)


def checked_state(name: str, value, n_dof: int) -> State:
    """``value`` if it is a :class:`State` of ``n_dof`` DOFs; a ``ValueError`` naming ``name`` otherwise.

    Examples
    --------
    >>> import numpy as np
    >>> checked_state("initial_state", State(np.zeros(2), np.zeros(2)), 2).q.tolist()
    [0.0, 0.0]
    >>> checked_state("initial_state", "rest", 2)
    Traceback (most recent call last):
    ...
    ValueError: initial_state must be a rotorlab State, got str
    """
    if not isinstance(value, State):
        raise ValueError(f"{name} must be a rotorlab State, got {type(value).__name__}")
    if value.q.shape != (n_dof,):
        raise ValueError(f"{name} must have {n_dof} DOFs, got {value.q.shape[0]}")
    return value


@dataclass(frozen=True)
class Orbit:
    """Axis trajectory ``(x(t), y(t))`` of one part, m (:meth:`TimeResponse.orbit`).

    It is also the pair ``(x, y)`` the record held before there was an Orbit: it unpacks as
    ``x, y = resp.orbit("disc1")``, ``orbit[0]`` is ``x``, and ``np.array(orbit)`` has shape ``(2, n)``.

    Examples
    --------
    >>> import numpy as np
    >>> o = Orbit(np.arange(3.0), np.zeros(3), np.ones(3), "disc1", 1000.0)
    >>> x, y = o
    >>> len(o), o[1].tolist(), np.array(o).shape
    (2, [1.0, 1.0, 1.0], (2, 3))
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    part: str
    speed: float

    def __iter__(self):
        """``x, y = orbit``: the two coordinates, m."""
        return iter((self.x, self.y))

    def __len__(self):
        return 2

    def __getitem__(self, index):
        """``orbit[0]`` is ``x``, ``orbit[1]`` is ``y`` (as the pair they were)."""
        return (self.x, self.y)[index]

    @property
    def centre(self) -> tuple:
        """Mean position ``(x, y)``, m."""
        return float(np.mean(self.x)), float(np.mean(self.y))

    @property
    def radius(self) -> float:
        """Largest distance from the mean position, m: the size of the motion."""
        cx, cy = self.centre
        return float(np.max(np.hypot(self.x - cx, self.y - cy)))

    def plot(self, ax=None, **kw):
        """Draw the orbit; see :func:`rotorlab.figures.plotting.plot_orbit`."""
        from .figures.plotting import plot_orbit

        return plot_orbit(self, ax=ax, **kw)


@dataclass
class TimeResponse:
    """Time response of the rotor at one operating point (made by :func:`rotorlab.simulate`).

    Attributes
    ----------
    t : ndarray
        Times of the continuous record, s (from ``discard`` revolutions on).
    operating_point : OperatingPoint
        Rotor, speed, maneuver and integration settings of the run
        (:class:`rotorlab.OperatingPoint`); a rerun from it repeats every one of them.
    revolutions, discard, decimate : int
    parts : list of str
        Recorded parts.
    final_state : State
        State at ``t = revolutions * 2 pi / speed``.
    n_newton_max, n_newton_mean : int, float
        Newton iterations per step (largest, mean).
    wall_time : float
        Seconds spent in the integrator.
    rotor, speed, maneuver, steps_per_rev, solver, beta, gamma, maneuver_on_shaft
        Read from :attr:`operating_point` (properties).
    H, yaw_rate : float
        Load factor and yaw rate (rad/s) of the maneuver (its final values for a ramp).
    """

    t: np.ndarray
    operating_point: object
    revolutions: int
    discard: int
    decimate: int
    parts: list
    dof_indices: np.ndarray
    q_record: np.ndarray
    v_record: np.ndarray
    q_per_rev: np.ndarray
    v_per_rev: np.ndarray
    final_state: State
    n_newton_max: int = 0
    n_newton_mean: float = 0.0
    wall_time: float = 0.0
    _column: dict = field(default_factory=dict, repr=False)

    def __post_init__(self):
        self._column = {int(k): c for c, k in enumerate(self.dof_indices)}

    # ------------------------------------------------------- the operating point
    rotor = property(lambda self: self.operating_point.rotor, doc="The rotor.")
    speed = property(lambda self: self.operating_point.speed, doc="Spin speed, rad/s.")
    maneuver = property(lambda self: self.operating_point.maneuver, doc="The maneuver (a Maneuver).")
    steps_per_rev = property(lambda self: self.operating_point.steps_per_rev, doc="Time steps per revolution.")
    solver = property(lambda self: self.operating_point.solver, doc="``'fast'`` or ``'reference'``.")
    beta = property(lambda self: self.operating_point.beta, doc="Newmark beta.")
    gamma = property(lambda self: self.operating_point.gamma, doc="Newmark gamma.")
    maneuver_on_shaft = property(lambda self: self.operating_point.maneuver_on_shaft,
                                 doc="Whether the maneuver's terms act on the shaft too.")
    H = property(lambda self: self.operating_point.H, doc="Load factor of the maneuver.")
    yaw_rate = property(lambda self: self.operating_point.yaw_rate, doc="``omega_y`` of the maneuver, rad/s.")

    # ---------------------------------------------------------------- access
    @property
    def period(self) -> float:
        """Rotation period ``2 pi / speed``, s."""
        return 2.0 * np.pi / self.speed

    @property
    def dt(self) -> float:
        """Time step, s."""
        return self.period / self.steps_per_rev

    @property
    def t_per_rev(self) -> np.ndarray:
        """Times of the once-per-revolution samples, s."""
        return self.period * np.arange(self.discard, self.revolutions)

    def _col(self, part, direction):
        k = self.rotor.dofs.index(part, direction)
        if k not in self._column:
            raise ValueError(f"part {part!r} was not recorded; recorded parts: {self.parts}")
        return self._column[k]

    def displacement(self, part: str, direction: str = "x") -> np.ndarray:
        """Continuous record of one displacement (m) or rotation (rad)."""
        return self.q_record[:, self._col(part, direction)]

    def velocity(self, part: str, direction: str = "x") -> np.ndarray:
        """Continuous record of one velocity (m/s or rad/s)."""
        return self.v_record[:, self._col(part, direction)]

    def orbit(self, part: str, revolutions: int = None) -> Orbit:
        """The axis trajectory of ``part`` over the last ``revolutions`` of the continuous record
        (default all), m; it unpacks as ``x, y``.

        Examples
        --------
        >>> import rotorlab as rl
        >>> resp = rl.simulate(rl.paper_rotor("table1", eccentricity=2e-5), 600.0, revolutions=30,
        ...                    discard=20, record=["disc1"])
        >>> x, y = resp.orbit("disc1")
        >>> x.shape == resp.t.shape, resp.orbit("disc1", revolutions=2).x.shape == (2 * resp.steps_per_rev,)
        (True, True)
        """
        x, y, t = self.displacement(part, "x"), self.displacement(part, "y"), self.t
        if revolutions is not None:
            revolutions = _checks.integer("revolutions", revolutions, minimum=1)
            n = min(x.size, int(round(revolutions * self.steps_per_rev / self.decimate)))
            x, y, t = x[-n:], y[-n:], t[-n:]
        return Orbit(np.asarray(t), np.asarray(x), np.asarray(y), part, float(self.speed))

    def poincare(self, part: str, directions=("x", "y"), quantity: str = "displacement") -> np.ndarray:
        """Once-per-revolution samples, shape ``(revolutions - discard, len(directions))``.

        Parameters
        ----------
        part : str
        directions : sequence of str
        quantity : {"displacement", "velocity"}
        """
        _checks.choice("quantity", quantity, {"displacement", "velocity"})
        data = self.q_per_rev if quantity == "displacement" else self.v_per_rev
        return np.stack([data[:, self._col(part, d)] for d in directions], axis=1)

    def strobe(self, part: str, every: int = 1, directions=("x", "y"), offset: int = 0,
               quantity: str = "displacement") -> np.ndarray:
        """Samples every ``every`` revolutions (``every = q`` shows period-q motion as one point)."""
        every = _checks.integer("every", every, minimum=1)
        offset = _checks.integer("offset", offset, minimum=0)
        return self.poincare(part, directions, quantity)[offset::every]

    def __repr__(self):
        return (f"TimeResponse(speed={self.speed:g} rad/s, H={self.H:g}, revolutions={self.revolutions}, "
                f"discard={self.discard}, steps_per_rev={self.steps_per_rev}, samples={len(self.t)}, "
                f"parts={self.parts}, solver={self.solver!r})")
