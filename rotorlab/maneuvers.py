"""Maneuvers as load cases: any base motion of the casing, and the terms it adds to the rotor.

A :class:`Maneuver` is the motion of the base (the engine casing): its angular
velocity ``W = (omega_x, omega_y, omega_z)`` in its own axes (``x`` horizontal,
``y`` up, ``z`` the shaft axis, forward), the flight speed ``V`` of its origin along
``z``, and the axial station ``rotation_centre_z`` (in the rotor's ``z``, m) about
which it turns. :func:`maneuver_terms` turns it into the load vector, ``C_b`` and
``K_b`` of the rotor at a spin speed ``Omega`` (held relative to the casing), from the
closed forms derived in :mod:`rotorlab.maneuver_derivation` (general base motion)
and tested against it. As in the paper, the terms act on the discs and the bearing
rings, not on the shaft; gravity stays along ``-y`` of the base (the instant at the
bottom of a pull-up) and is added by the solvers, not here.

Constructors of the common cases:

* :func:`level_turn` - the paper's steady turn, yaw ``omega_y`` about ``+y``;
  ``V = H g / omega_y``, the inertial load ``-m H g`` along ``x``.
* :func:`pull_up` - nose-up pitch at ``pitch_rate`` (``omega_x = -pitch_rate``);
  the inertial load ``-m H g`` along ``y``, on top of gravity.
* :func:`roll` - roll at ``rate`` about the shaft axis (``omega_z``): no load, but a
  Coriolis ``C_b`` that couples ``x``-``y`` and ``theta_x``-``theta_y``.
* :func:`entering_turn` - a level turn whose yaw rate rises from 0 along a half-cosine
  ramp of ``ramp_time`` seconds at constant ``V``: ``W(t)`` and the Euler terms ``W'(t)``.

Examples
--------
>>> import rotorlab as rl
>>> rotor = rl.paper_rotor("table3")
>>> terms = maneuver_terms(rotor, level_turn(H=1.0), speed=1000.0)
>>> round(float(terms.force[rotor.dofs.index("disc1", "x")]), 9)   # -m H g
-147.0
>>> terms = maneuver_terms(rotor, roll(roll_rate=1.0), speed=1000.0)
>>> i, j = rotor.dofs.index("disc1", "x"), rotor.dofs.index("disc1", "y")
>>> float(terms.damping[i, j]), float(terms.damping[j, i])          # -2 m omega_z, +2 m omega_z
(-30.0, 30.0)
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from . import _checks
from ._errors import renamed_options

KINDS = ("custom", "level_turn", "pull_up", "roll", "entering_turn")
#: Gravity used to turn a load factor ``H`` into a flight speed (the paper's preset value), m/s^2.
GRAVITY = 9.8
#: Largest base rate accepted, rad/s (a fighter rolls at a few rad/s).
MAX_RATE = _checks.PLAUSIBLE["rate"][1]   # rad/s: the plausible range of every casing rate
#: Yaw rate of a level turn that does not say, rad/s: our reading of the paper's Table 3
#: (``omega_H = 0.05``). It is what the ``H=`` shorthand of the solvers means (:func:`load_case`).
DEFAULT_YAW_RATE = 0.05


def _vector(name, value):
    try:
        w = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be three numbers (rad/s), got {value!r}") from None
    if w.shape != (3,) or not np.all(np.isfinite(w)):
        raise ValueError(f"{name} must be three finite numbers (x, y, z), got {value!r}")
    quantity = "angular_acceleration" if name == "angular_acceleration" else "rate"
    for c, wc in zip("xyz", w):
        _checks.plausible(f"{name}[{c}]", float(wc), quantity)
    return tuple(float(c) for c in w)


@dataclass(frozen=True)
class Maneuver:
    """The motion of the casing: a load case for the rotor.

    Parameters
    ----------
    angular_velocity : (float, float, float)
        ``W = (omega_x, omega_y, omega_z)`` in the base's axes, rad/s (the final
        value, if ``ramp_time > 0``).
    flight_speed : float
        ``V`` of the base's origin along its ``z`` axis, m/s.
    rotation_centre_z : float
        Axial station of the centre of the base's rotation in the rotor's
        coordinates, m (node 1 at ``z = 0``). It matters when two rates combine
        (``omega_x omega_z``, ``omega_y omega_z``) and for the Euler terms.
    ramp_time : float
        0 for a steady maneuver; otherwise ``W(t) = W s(t)`` with the half-cosine
        ramp ``s = (1 - cos(pi t / ramp_time)) / 2`` for ``t < ramp_time``, 1 after.
    kind : str
        One of ``KINDS``; set by the constructors, used for :attr:`load_factor` and labels.
    gravity : float
        ``g`` used in :attr:`load_factor`, m/s^2 (>= 0; with 0, as with ``V = 0``, the load factor is 0).
    angular_acceleration : (float, float, float)
        ``W'`` held with a steady ``W``, rad/s^2: the snapshot :meth:`frozen` takes of a
        ramp, so that a piecewise-constant run keeps the Euler terms. Default zero.

    Examples
    --------
    >>> m = Maneuver(angular_velocity=(0.0, 0.05, 0.0), flight_speed=196.0)
    >>> m.is_steady, round(m.load_factor, 12)
    (True, 1.0)
    """

    angular_velocity: tuple = (0.0, 0.0, 0.0)
    flight_speed: float = 0.0
    rotation_centre_z: float = 0.0
    ramp_time: float = 0.0
    kind: str = "custom"
    gravity: float = GRAVITY
    angular_acceleration: tuple = (0.0, 0.0, 0.0)

    def __post_init__(self):
        object.__setattr__(self, "angular_velocity", _vector("angular_velocity", self.angular_velocity))
        object.__setattr__(self, "flight_speed", _checks.finite("flight_speed", self.flight_speed))
        object.__setattr__(self, "rotation_centre_z",
                           _checks.plausible("rotation_centre_z", self.rotation_centre_z, "position"))
        object.__setattr__(self, "ramp_time", _checks.plausible("ramp_time", self.ramp_time, "time"))
        _checks.choice("kind", self.kind, set(KINDS))
        object.__setattr__(self, "gravity", _checks.plausible("gravity", self.gravity))
        object.__setattr__(self, "angular_acceleration",
                           _vector("angular_acceleration", self.angular_acceleration))
        if self.ramp_time > 0 and any(self.angular_acceleration):
            raise ValueError("angular_acceleration must be zero when ramp_time > 0 (the ramp sets W'(t))")

    @property
    def is_steady(self) -> bool:
        """True when ``W`` does not change in time (``ramp_time == 0``)."""
        return self.ramp_time == 0.0

    def rates(self, t: float = 0.0):
        """``(W(t), W'(t))``, rad/s and rad/s^2, as numpy 3-vectors."""
        W = np.array(self.angular_velocity)
        if self.is_steady:
            return W, np.array(self.angular_acceleration)
        if t >= self.ramp_time:
            return W, np.zeros(3)
        if t <= 0.0:
            return np.zeros(3), np.zeros(3)
        a = np.pi / self.ramp_time
        return W * (1.0 - np.cos(a * t)) / 2.0, W * a * np.sin(a * t) / 2.0

    def acceleration(self, t: float = 0.0) -> np.ndarray:
        """Acceleration ``W x V e_z`` of the base's origin in its axes, m/s^2."""
        W, _ = self.rates(t)
        return np.cross(W, [0.0, 0.0, self.flight_speed])

    @property
    def load_factor(self) -> float:
        """Load factor of the final motion, in g: ``V omega_y / g`` for a turn (the paper's ``H``),
        ``-V omega_x / g`` for a pull-up, otherwise the magnitude ``|W x V e_z| / g``."""
        wx, wy, _ = self.angular_velocity
        if self.flight_speed == 0.0 or self.gravity == 0.0:   # no acceleration of the origin (or no g to count in)
            return 0.0
        if self.kind in ("level_turn", "entering_turn"):
            return self.flight_speed * wy / self.gravity
        if self.kind == "pull_up":
            return -self.flight_speed * wx / self.gravity
        return float(np.linalg.norm(np.cross(self.angular_velocity, [0.0, 0.0, self.flight_speed]))
                     / self.gravity)

    def frozen(self, t: float, euler: bool = True) -> "Maneuver":
        """The steady maneuver with the rates ``W(t)`` (and ``W'(t)`` if ``euler``) of time ``t``."""
        W, dW = self.rates(t)
        dW = dW if euler else np.zeros(3)
        kind = "level_turn" if self.kind == "entering_turn" else self.kind
        return Maneuver(tuple(W), self.flight_speed, self.rotation_centre_z, 0.0, kind, self.gravity,
                        tuple(dW))


def _speed_for(H, rate, gravity, rate_name):
    H = _checks.plausible("H", H)
    rate = _checks.plausible(rate_name, rate, "rate")
    gravity = _checks.plausible("gravity", gravity)      # checked here, not as the flight speed it makes
    if H == 0.0:
        return 0.0, 0.0
    if rate == 0.0:
        raise ValueError(f"{rate_name} must be non-zero when H != 0 (the flight speed is V = H g / {rate_name})")
    return H * gravity / rate, rate


def level_turn(H: float, yaw_rate: float = DEFAULT_YAW_RATE, rotation_centre_z: float = 0.0,
               gravity: float = GRAVITY) -> Maneuver:
    """The paper's steady level turn: yaw ``yaw_rate`` (rad/s) about ``+y``, ``V = H g / yaw_rate``.

    ``H = 0`` is straight flight (no yaw, ``V = 0``), as :mod:`rotorlab.loads` has it.

    Examples
    --------
    >>> m = level_turn(H=1.0, yaw_rate=0.05)
    >>> m.angular_velocity, round(m.flight_speed, 9)
    ((0.0, 0.05, 0.0), 196.0)
    """
    V, w = _speed_for(H, yaw_rate, gravity, "yaw_rate")
    return Maneuver((0.0, w, 0.0), V, rotation_centre_z, 0.0, "level_turn", gravity)


def pull_up(H: float, pitch_rate: float = DEFAULT_YAW_RATE, rotation_centre_z: float = 0.0,
            gravity: float = GRAVITY) -> Maneuver:
    """A steady nose-up pitch at ``pitch_rate`` (rad/s): ``omega_x = -pitch_rate``, ``V = H g / pitch_rate``.

    The base's origin accelerates by ``H g`` along ``+y``, so each mass feels ``-m H g``
    along ``y``: the same direction as its weight.

    Examples
    --------
    >>> m = pull_up(H=2.0, pitch_rate=0.1)
    >>> m.angular_velocity, round(m.flight_speed, 9), round(float(m.acceleration()[1]), 9)
    ((-0.1, 0.0, 0.0), 196.0, 19.6)
    """
    V, w = _speed_for(H, pitch_rate, gravity, "pitch_rate")
    return Maneuver((-w, 0.0, 0.0), V, rotation_centre_z, 0.0, "pull_up", gravity)


def load_case(H: float = 0.0, yaw_rate: float = None, gravity: float = GRAVITY) -> Maneuver:
    """What ``H=`` and ``yaw_rate=`` of the solvers mean: the paper's level turn, or straight flight.

    ``yaw_rate=None`` takes :data:`DEFAULT_YAW_RATE` when ``H != 0``; ``H = 0`` is then
    straight flight (no base motion), the paper's "no maneuver load". An explicit
    ``yaw_rate`` with ``H = 0`` is a yaw on the spot (``V = 0``), which still loads the
    discs with the gyroscopic moment ``J_p Omega omega_y``.

    Examples
    --------
    >>> load_case(1.0) == level_turn(1.0, DEFAULT_YAW_RATE)
    True
    >>> load_case(0.0).angular_velocity, load_case(0.0, yaw_rate=0.05).angular_velocity
    ((0.0, 0.0, 0.0), (0.0, 0.05, 0.0))
    """
    if yaw_rate is None:
        return level_turn(H, DEFAULT_YAW_RATE, gravity=gravity)
    w = _checks.plausible("yaw_rate", yaw_rate)
    turn = level_turn(H, w, gravity=gravity)
    if turn.flight_speed == 0.0 and w != 0.0:       # H = 0 with an explicit rate: yaw on the spot
        return replace(turn, angular_velocity=(0.0, w, 0.0))
    return turn


@renamed_options(rate="roll_rate")
def roll(roll_rate: float, flight_speed: float = 0.0, rotation_centre_z: float = 0.0) -> Maneuver:
    """A steady roll at ``roll_rate`` (rad/s) about the shaft axis ``z`` (the flight speed along it adds
    no load); the rate is named as a sweep names it (``bifurcation(rotor, "roll_rate", ...)``), like
    ``yaw_rate`` of :func:`level_turn` and ``pitch_rate`` of :func:`pull_up`.

    Examples
    --------
    >>> roll(roll_rate=1.0).angular_velocity
    (0.0, 0.0, 1.0)
    """
    roll_rate = _checks.plausible("roll_rate", roll_rate, "rate")
    return Maneuver((0.0, 0.0, roll_rate), flight_speed, rotation_centre_z, 0.0, "roll")


def entering_turn(H: float, yaw_rate: float = 0.05, ramp_time: float = 0.5,
                  rotation_centre_z: float = 0.0, gravity: float = GRAVITY) -> Maneuver:
    """A level turn entered at constant ``V = H g / yaw_rate``: the yaw rate rises from 0 to
    ``yaw_rate`` along a half-cosine ramp of ``ramp_time`` s (so ``H(t)`` rises from 0 to ``H``).

    Examples
    --------
    >>> m = entering_turn(H=1.0, yaw_rate=0.05, ramp_time=0.5)
    >>> W, dW = m.rates(0.25)
    >>> round(float(W[1]), 12), round(float(dW[1]), 12)          # half-way: half the rate, fastest rise
    (0.025, 0.157079632679)
    """
    ramp_time = _checks.positive("ramp_time", ramp_time, "s")
    V, w = _speed_for(H, yaw_rate, gravity, "yaw_rate")
    return Maneuver((0.0, w, 0.0), V, rotation_centre_z, ramp_time, "entering_turn", gravity)


@dataclass(frozen=True)
class ManeuverTerms:
    """The maneuver's load ``force`` (N, N m), ``damping`` ``C_b`` and ``stiffness`` ``K_b`` (n_dof)."""

    force: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray


def point_mass_terms(mass, z, W, dW, V):
    """Closed forms of ``(F_h, C_b, K_b)`` of a point mass on ``[x, y]`` at ``z`` from the rotation centre."""
    wx, wy, wz = W
    ax, ay, az = dW
    f = -mass * np.array([V * wy + z * (ay + wx * wz), -V * wx - z * (ax - wy * wz)])
    C = 2.0 * mass * wz * np.array([[0.0, -1.0], [1.0, 0.0]])
    K = -mass * np.array([[wy**2 + wz**2, az - wx * wy], [-az - wx * wy, wx**2 + wz**2]])
    return f, C, K


def disc_rotation_terms(diametral, polar, speed, W, dW):
    """Closed forms of ``(F_h, C_b, K_b)`` of a disc on ``[theta_x, theta_y]`` (spin ``speed`` on the casing)."""
    wx, wy, wz = W
    ax, ay, az = dW
    Jd, Jp = diametral, polar
    f = np.array([-Jd * ax + Jd * wy * wz - Jp * speed * wy - Jp * wy * wz,
                  -Jd * ay - Jd * wx * wz + Jp * speed * wx + Jp * wx * wz])
    C = (Jp - 2.0 * Jd) * wz * np.array([[0.0, 1.0], [-1.0, 0.0]])
    spin = Jp * speed * wz + (Jp - Jd) * wz**2
    K = np.array([[(Jd - Jp) * wy**2 + spin, (Jp - Jd) * (az + wx * wy)],
                  [Jd * az + (Jp - Jd) * wx * wy, (Jd - Jp) * wx**2 + spin]])
    return f, C, K


def maneuver_terms(rotor, maneuver: Maneuver, speed: float, t: float = 0.0) -> ManeuverTerms:
    """Load vector, ``C_b`` and ``K_b`` of ``maneuver`` on ``rotor`` at spin speed ``speed``, time ``t``.

    Full-size (``rotor.n_dof``) arrays; the discs and the bearing rings carry the
    terms (at their node's ``z`` minus ``maneuver.rotation_centre_z``), the shaft does not.

    Examples
    --------
    >>> import rotorlab as rl
    >>> rotor = rl.paper_rotor("table3")
    >>> terms = maneuver_terms(rotor, pull_up(H=1.0, pitch_rate=0.05), speed=1000.0)
    >>> round(float(terms.force[rotor.dofs.index("disc2", "y")]), 9)      # -m H g, along gravity
    -196.0
    """
    _checks.rotor("rotor", rotor)
    if not isinstance(maneuver, Maneuver):
        raise ValueError(f"maneuver must be a rotorlab Maneuver, got {type(maneuver).__name__}")
    speed = _checks.plausible("speed", speed)
    t = _checks.plausible("t", t, "time")
    W, dW = maneuver.rates(t)
    V = maneuver.flight_speed
    z_nodes = rotor.node_positions
    n = rotor.n_dof
    f, C, K = np.zeros(n), np.zeros((n, n)), np.zeros((n, n))

    def add(idx, fi, Ci, Ki):
        f[idx] += fi
        C[np.ix_(idx, idx)] += Ci
        K[np.ix_(idx, idx)] += Ki

    for part in list(rotor.discs) + list(rotor.rings):
        z = z_nodes[part.node - 1] - maneuver.rotation_centre_z
        idx = rotor.dofs.indices(part.name)
        add(idx[:2], *point_mass_terms(part.mass, z, W, dW, V))
    for d in rotor.discs:
        idx = rotor.dofs.indices(d.name)
        add(idx[2:4], *disc_rotation_terms(d.diametral_inertia, d.polar_inertia, speed, W, dW))
    return ManeuverTerms(force=f, damping=C, stiffness=K)
