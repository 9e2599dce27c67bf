"""The Jeffcott rotor, built up to the paper's ball bearing: the book's on-ramp model.

A disc of mass ``m`` sits at the middle of a massless shaft of lateral stiffness
``k`` (per direction, so that the supports may be anisotropic), with its centre of
mass ``e`` off the shaft axis. Three steps, all as :class:`JeffcottRotor`:

1. **linear** (``bearing=None``): the shaft's ends are held rigidly; two DOFs
   ``disc.x, disc.y``. Closed forms: the critical speed ``sqrt(k/m)`` and the
   unbalance response ``X = e r^2 / (1 - r^2 + 2 i zeta r)`` with ``r = Omega / omega_n``
   (:meth:`JeffcottRotor.unbalance_response`).
2. **on a ball bearing** (``bearing=`` a :class:`rotorlab.bearing.BallBearing`,
   ``cage="frozen"``): the shaft end becomes a journal of mass ``m_j`` that
   touches an outer ring of mass ``m_b`` through the Hertz law with clearance of
   :mod:`rotorlab.bearing`; the ring sits on the support ``k_b, c_b``. Six DOFs
   ``disc, journal, ring`` (``x, y`` each). With the cage frozen the balls stay
   where they are and the forcing is periodic in the rotation.
3. **varying compliance** (``cage="running"``, the default): the balls roll at the
   cage speed and the stiffness of the bearing pulses at ``N_b omega_cage``.

Each step gives a :class:`rotorlab.loads.EquationsOfMotion` (:meth:`JeffcottRotor.equations`).
A :class:`JeffcottRotor` fills the solvers' contract (:class:`rotorlab.model.Model`: its DOF
map, :meth:`JeffcottRotor.equations_at` an operating point, :meth:`JeffcottRotor.check_displacement`),
so the same runner integrates it as the paper's rotor: ``rl.simulate(rotor, speed, ...)``
returns a :class:`rotorlab.TimeResponse`, which the same instruments (spectrum, orbit,
Poincare section, classification) read. Its points default to
:attr:`JeffcottRotor.default_steps_per_rev` (128) steps per revolution. :func:`paper_jeffcott` builds the
Jeffcott rotor that stands in for the paper's 28-DOF rotor (the bridge).

Examples
--------
>>> import numpy as np
>>> rotor = JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.05, eccentricity=1e-5)
>>> rotor.critical_speeds()
(316.22776601683796, 316.22776601683796)
>>> X, Y = rotor.unbalance_response(rotor.critical_speeds()[0])
>>> round(float(abs(X)) / rotor.eccentricity, 6), round(float(np.degrees(-np.angle(X))), 3)   # 1/(2 zeta), 90 deg
(10.0, 90.0)
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from . import _checks
from ._errors import ConvergenceError
from .bearing import BallBearing
from .loads import BearingContact, EquationsOfMotion
from .operating_point import CAGES, DEFAULT_CAGE
from .response import State

DIRECTIONS = ("x", "y")
#: Steps per revolution of a Jeffcott rotor's operating point that does not say.
JEFFCOTT_STEPS_PER_REV = 128


class JeffcottDofs:
    """Names to indices for a Jeffcott rotor: parts ``disc`` (and ``journal``, ``ring``), directions ``x, y``.

    ``bearing`` is another name of the journal (the shaft at the bearing, as in the paper's rotor).

    Examples
    --------
    >>> d = JeffcottDofs(("disc", "journal", "ring"))
    >>> d.index("ring", "y"), d.index("bearing", "x"), d.label(3)
    (5, 2, 'journal.y')
    """

    def __init__(self, parts):
        self._parts = {p: k for k, p in enumerate(parts)}
        if "journal" in self._parts:
            self._parts["bearing"] = self._parts["journal"]
        self._names = tuple(parts)
        self.n_dof = 2 * len(parts)

    @property
    def parts(self) -> list:
        """Part names (without the alias ``bearing``)."""
        return list(self._names)

    def index(self, part: str, direction: str) -> int:
        """Global index of ``direction`` of ``part``."""
        if part not in self._parts:
            raise ValueError(f"part must be one of {list(self._parts)}, got {part!r}")
        _checks.choice("direction", direction, DIRECTIONS)
        return 2 * self._parts[part] + DIRECTIONS.index(direction)

    def indices(self, part: str) -> np.ndarray:
        """Both indices ``(x, y)`` of ``part``."""
        return np.array([self.index(part, d) for d in DIRECTIONS])

    def label(self, k: int) -> str:
        """Name of DOF ``k``, e.g. ``'disc.x'``."""
        return f"{self._names[k // 2]}.{DIRECTIONS[k % 2]}"


def jeffcott_bearing(clearance: float = 5e-5, contact_stiffness: float = 5e9, n_balls: int = 9,
                     inner_race_radius: float = 0.0201, outer_race_radius: float = 0.0439) -> BallBearing:
    """The ball bearing of a Jeffcott rotor (defaults: the paper's Table 3 bearing).

    Examples
    --------
    >>> b = jeffcott_bearing(clearance=5e-6)
    >>> b.clearance, b.n_balls, round(b.vc_ratio(), 4)
    (5e-06, 9, 2.8266)
    """
    return BallBearing(node=2, ring="ring", n_balls=n_balls, contact_stiffness=contact_stiffness,
                       clearance=clearance, inner_race_radius=inner_race_radius,
                       outer_race_radius=outer_race_radius, name="bearing")


@dataclass(frozen=True)
class JeffcottRotor:
    """A disc on a massless elastic shaft; optionally on a Hertzian ball bearing.

    Parameters
    ----------
    mass : float
        Disc mass ``m``, kg (> 0).
    stiffness : float
        Lateral stiffness ``k`` of the shaft at the disc, N/m (> 0), along ``x``.
    damping_ratio : float
        ``zeta`` of the shaft (in ``[0, 1)``); the damper ``c = 2 zeta sqrt(k m)`` acts
        per direction with that direction's stiffness.
    eccentricity : float
        Mass eccentricity ``e`` of the disc, m (>= 0).
    stiffness_y : float, optional
        Stiffness along ``y``, N/m (> 0); default ``stiffness`` (isotropic).
    gravity : float
        ``g`` along ``-y``, m/s^2 (>= 0); default 0 (the textbook Jeffcott rotor is weightless).
    bearing : BallBearing, optional
        The ball bearing between the shaft end (journal) and the outer ring
        (:func:`jeffcott_bearing`); ``None`` holds the shaft end rigidly.
    journal_mass, ring_mass : float
        Masses of the journal and of the outer ring, kg (> 0; used with a bearing).
    support_stiffness, support_damping : float
        The ring's support to ground, N/m (> 0) and N s/m (>= 0).
    name : str
    rotating_damping : float, optional
        ``c_r``, N s/m (>= 0; keyword only, default 0): a damper that turns with the shaft (internal
        friction of the shaft, friction in shrink fits). Seen from the fixed frame it adds ``c_r`` to
        the damping and the circulatory stiffness ``Omega c_r [[0, 1], [-1, 0]]``; the shaft's
        ``damping_ratio`` damper stays the non-rotating ``c_n`` (:meth:`stability_threshold`).
    """

    mass: float
    stiffness: float
    damping_ratio: float = 0.02
    eccentricity: float = 2e-5
    stiffness_y: float = None
    gravity: float = 0.0
    bearing: BallBearing = None
    journal_mass: float = 1.0
    ring_mass: float = 2.0
    support_stiffness: float = 2.5e7
    support_damping: float = 1050.0
    name: str = "jeffcott"
    rotating_damping: float = field(default=0.0, kw_only=True)
    dofs: JeffcottDofs = field(init=False, repr=False, compare=False)

    #: Steps per revolution of an operating point of this model that does not say.
    default_steps_per_rev = JEFFCOTT_STEPS_PER_REV

    def __post_init__(self):
        _checks.positive("mass", self.mass, "kg")
        _checks.positive("stiffness", self.stiffness, "N/m")
        _checks.in_range("damping_ratio", self.damping_ratio, 0.0, 1.0, high_open=True)
        _checks.non_negative("eccentricity", self.eccentricity, "m")
        if self.stiffness_y is None:
            object.__setattr__(self, "stiffness_y", float(self.stiffness))
        _checks.positive("stiffness_y", self.stiffness_y, "N/m")
        _checks.non_negative("gravity", self.gravity, "m/s^2")
        if self.bearing is not None and not isinstance(self.bearing, BallBearing):
            raise ValueError(f"bearing must be a BallBearing or None, got {type(self.bearing).__name__}")
        _checks.positive("journal_mass", self.journal_mass, "kg")
        _checks.positive("ring_mass", self.ring_mass, "kg")
        _checks.positive("support_stiffness", self.support_stiffness, "N/m")
        _checks.non_negative("support_damping", self.support_damping, "N s/m")
        _checks.non_negative("rotating_damping", self.rotating_damping, "N s/m")
        parts = ("disc",) if self.bearing is None else ("disc", "journal", "ring")
        object.__setattr__(self, "dofs", JeffcottDofs(parts))

    # ----------------------------------------------------------- properties
    @property
    def n_dof(self) -> int:
        return self.dofs.n_dof

    @property
    def ball_bearings(self) -> tuple:
        """The ball bearings (zero or one), as on :class:`rotorlab.Rotor`."""
        return () if self.bearing is None else (self.bearing,)

    def with_changes(self, **changes) -> "JeffcottRotor":
        """A copy with some fields replaced; ``clearance``, ``contact_stiffness``, ``n_balls`` change the bearing.

        Examples
        --------
        >>> r = paper_jeffcott().with_changes(clearance=1e-5, damping_ratio=0.05)
        >>> r.bearing.clearance, r.damping_ratio
        (1e-05, 0.05)
        """
        bearing_keys = {"clearance", "contact_stiffness", "n_balls", "inner_race_radius", "outer_race_radius"}
        bearing_changes = {k: changes.pop(k) for k in list(changes) if k in bearing_keys}
        if bearing_changes:
            if self.bearing is None:
                raise ValueError(f"{sorted(bearing_changes)} need a rotor with a bearing (this one has none)")
            changes["bearing"] = replace(self.bearing, **bearing_changes)
        return replace(self, **changes)

    def natural_frequencies(self) -> tuple:
        """Undamped natural frequencies ``sqrt(k_x/m), sqrt(k_y/m)`` of the linear rotor, rad/s."""
        return math.sqrt(self.stiffness / self.mass), math.sqrt(self.stiffness_y / self.mass)

    def critical_speeds(self) -> tuple:
        """Critical speeds of the linear rotor, rad/s: the natural frequencies (no gyroscopic effect)."""
        return self.natural_frequencies()

    def shaft_damping(self) -> tuple:
        """Dampers ``c = 2 zeta sqrt(k m)`` along ``x`` and ``y``, N s/m."""
        return tuple(2.0 * self.damping_ratio * math.sqrt(k * self.mass)
                     for k in (self.stiffness, self.stiffness_y))

    def stability_threshold(self) -> float:
        """Onset speed of the instability that rotating damping drives, rad/s: ``omega_n (1 + c_n / c_r)``.

        The isotropic linear rotor (``bearing=None``): with ``z = x + i y`` the free motion obeys
        ``m z'' + (c_n + c_r) z' + (k - i Omega c_r) z = 0``; the forward root crosses the imaginary
        axis at ``omega = omega_n`` when ``(c_n + c_r) omega_n = Omega c_r``. ``inf`` without
        rotating damping (the rotor is then stable at every speed).

        Examples
        --------
        >>> r = JeffcottRotor(mass=1.0, stiffness=1e4, damping_ratio=0.01, rotating_damping=1.0)
        >>> r.stability_threshold()                      # c_n = 2 zeta sqrt(k m) = 2 N s/m
        300.0
        """
        self._linear_isotropic("stability_threshold")
        if self.rotating_damping == 0.0:
            return math.inf
        c_n = self.shaft_damping()[0]
        return self.natural_frequencies()[0] * (1.0 + c_n / self.rotating_damping)

    def eigenvalues(self, speed: float) -> np.ndarray:
        """Eigenvalues ``lambda`` (1/s) of the linear rotor's free motion at ``speed``, from :meth:`equations`.

        All ``2 n_dof`` eigenvalues of the first-order form of ``M q'' + C q' + K q = 0``, the least
        stable first (descending real part). A positive real part is a growing mode (with rotating
        damping, above :meth:`stability_threshold`).

        Examples
        --------
        >>> r = JeffcottRotor(mass=1.0, stiffness=1e4, damping_ratio=0.01, rotating_damping=1.0)
        >>> lam = r.eigenvalues(300.0)[0]                # the forward root, on the imaginary axis
        >>> round(abs(float(lam.real)), 9), round(abs(float(lam.imag)), 6)
        (0.0, 100.0)
        """
        self._linear_isotropic("eigenvalues", isotropic=False)
        eom = self.equations(_checks.non_negative("speed", speed, "rad/s"), cage="frozen")
        n = self.n_dof
        Minv = np.linalg.inv(eom.M)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ eom.K, -Minv @ eom.C]])
        lam = np.linalg.eigvals(A)
        return lam[np.argsort(-lam.real, kind="stable")]

    def growth_rate(self, speed: float) -> float:
        """The largest real part of :meth:`eigenvalues` at ``speed``, 1/s: > 0 when a free whirl grows.

        The orbit radius of the least stable mode changes as ``exp(growth_rate * t)``; the rate
        passes zero at :meth:`stability_threshold`.

        Examples
        --------
        >>> r = JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.01, eccentricity=0.0, rotating_damping=100.0)
        >>> w = r.stability_threshold()
        >>> r.growth_rate(0.8 * w) < 0 < r.growth_rate(1.2 * w), abs(r.growth_rate(w)) < 1e-9
        (True, True)
        """
        return float(self.eigenvalues(speed)[0].real)

    def _linear_isotropic(self, what, isotropic=True):
        if self.bearing is not None:
            raise ValueError(f"{what} needs the linear rotor (bearing=None), got a rotor on a ball bearing")
        if isotropic and self.stiffness_y != self.stiffness:
            raise ValueError(f"{what} needs an isotropic rotor (stiffness_y == stiffness), got "
                             f"{self.stiffness_y:g} and {self.stiffness:g} N/m")

    # ------------------------------------------------------------ linear oracles
    def unbalance_response(self, speed):
        """Complex amplitudes ``(X, Y)`` of the steady unbalance orbit of the linear rotor, m.

        ``x(t) = Re(X e^{i Omega t})``, ``y(t) = Re(Y e^{i Omega t})`` under the force
        ``m e Omega^2 (cos Omega t, sin Omega t)``: with ``r = Omega / omega_n`` per direction,
        ``X = e r^2 / (1 - r^2 + 2 i zeta r)`` and ``Y = -i e r_y^2 / (1 - r_y^2 + 2 i zeta r_y)``.
        ``|X| = e r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2)``; ``-arg X`` is the phase lag,
        90 degrees at ``r = 1``.

        Examples
        --------
        >>> r = JeffcottRotor(mass=1.0, stiffness=1.0, damping_ratio=0.1, eccentricity=1.0)
        >>> X, Y = r.unbalance_response(1e3)        # far above resonance the disc centre of mass stays put
        >>> round(float(abs(X)), 4), round(float(np.degrees(-np.angle(X))), 1)
        (1.0, 180.0)
        """
        speed = np.asarray(speed, dtype=float)
        if np.any(~np.isfinite(speed)) or np.any(speed < 0):
            raise ValueError(f"speed must be finite and >= 0 rad/s, got {speed!r}")
        if self.rotating_damping > 0 and self.stiffness_y != self.stiffness:
            raise ValueError("rotating_damping must be 0 for the closed-form unbalance response of an anisotropic "
                             "rotor (its synchronous orbit is then not a circle, and c_r acts on it)")
        wx, wy = self.natural_frequencies()
        z, e = self.damping_ratio, self.eccentricity
        rx, ry = speed / wx, speed / wy
        X = e * rx**2 / (1.0 - rx**2 + 2j * z * rx)
        Y = -1j * e * ry**2 / (1.0 - ry**2 + 2j * z * ry)
        return X, Y

    def whirl(self, speed: float) -> str:
        """``"forward"`` or ``"backward"``: the sense of the linear unbalance orbit at ``speed``.

        Writing ``x + i y = W_f e^{i Omega t} + W_b e^{-i Omega t}``, the orbit whirls
        forward (with the rotation) when ``|W_f| > |W_b|``. An isotropic rotor always
        whirls forward; with ``k_x < k_y`` it whirls backward between the two critical speeds.

        Examples
        --------
        >>> r = JeffcottRotor(mass=1.0, stiffness=1.0, stiffness_y=2.0, damping_ratio=0.01)
        >>> r.whirl(0.5), r.whirl(1.2), r.whirl(3.0)
        ('forward', 'backward', 'forward')
        """
        X, Y = self.unbalance_response(_checks.non_negative("speed", speed, "rad/s"))
        forward = abs(X + 1j * Y) / 2
        backward = abs(np.conj(X) + 1j * np.conj(Y)) / 2
        return "forward" if forward >= backward else "backward"

    # ------------------------------------------------------------ equations
    def equations(self, speed: float, cage: str = DEFAULT_CAGE) -> EquationsOfMotion:
        """The equations of motion at spin speed ``speed`` (rad/s), for the shared Newmark solvers.

        ``cage="frozen"`` holds the balls at their angles at ``t = 0`` (no varying
        compliance; the forcing is then periodic in the rotation); ``"running"`` lets
        them roll at the cage speed.

        Examples
        --------
        >>> eom = paper_jeffcott().equations(1000.0)
        >>> eom.n_dof, round(eom.contacts[0].cage_speed, 3)
        (6, 314.062)
        """
        speed = _checks.non_negative("speed", speed, "rad/s")
        _checks.choice("cage", cage, CAGES)
        n = self.n_dof
        cx, cy = self.shaft_damping()
        c_r = self.rotating_damping
        # the rotating damper, seen from the fixed frame: c_r on the velocity and the circulatory
        # force c_r Omega (-y, x) on the displacement (a skew-symmetric stiffness)
        spring = np.diag([self.stiffness, self.stiffness_y]) + c_r * speed * np.array([[0.0, 1.0], [-1.0, 0.0]])
        damper = np.diag([cx + c_r, cy + c_r])
        masses = [self.mass] if self.bearing is None else [self.mass, self.journal_mass, self.ring_mass]
        M = np.diag(np.repeat(masses, 2))
        K = np.zeros((n, n))
        C = np.zeros((n, n))
        d, j = slice(0, 2), slice(2, 4)
        if self.bearing is None:                  # shaft end held: the spring goes to ground
            K[d, d], C[d, d] = spring, damper
        else:                                      # shaft spring between disc and journal
            for mat, el in ((K, spring), (C, damper)):
                mat[d, d] += el
                mat[j, j] += el
                mat[d, j] -= el
                mat[j, d] -= el
            K[4:6, 4:6] += self.support_stiffness * np.eye(2)
            C[4:6, 4:6] += self.support_damping * np.eye(2)
        f_static = np.zeros(n)
        f_static[1::2] = -np.array(masses) * self.gravity
        u_c, u_s = np.zeros(n), np.zeros(n)
        u_c[0] = u_s[1] = self.mass * self.eccentricity * speed**2
        contacts = ()
        if self.bearing is not None:
            b = self.bearing
            cage_speed = b.cage_speed(speed) if cage == "running" else 0.0
            contacts = (BearingContact("bearing", (2, 3), (4, 5), b.n_balls, float(b.contact_stiffness),
                                       float(b.clearance), float(cage_speed)),)
        return EquationsOfMotion(rotor=self, speed=speed, H=0.0, yaw_rate=0.0, flight_speed=0.0, M=M, C=C,
                                 K=K, f_static=f_static, unbalance_cos=u_c, unbalance_sin=u_s,
                                 contacts=contacts)

    def static_state(self, cage_angle: float = 0.0) -> State:
        """The static equilibrium under gravity (cage frozen at ``cage_angle``), at rest.

        Without gravity (or without a bearing) this is the centred position. With a
        bearing and gravity, Newton's method starts with the journal resting on the
        bottom of the clearance.

        Examples
        --------
        >>> s = paper_jeffcott().static_state()
        >>> bool(s.q[3] < -paper_jeffcott().bearing.clearance)    # the journal sits below the clearance
        True
        """
        eom = self.equations(0.0, cage="frozen")
        n = self.n_dof
        if self.bearing is None or self.gravity == 0.0:
            q = np.linalg.solve(eom.K, eom.f_static) if self.bearing is None else np.zeros(n)
            return State(q, np.zeros(n), cage_angle)
        weight = float(-eom.f_static.sum())
        ring_drop = weight / self.support_stiffness
        q = np.zeros(n)
        q[5] = -ring_drop
        q[3] = q[5] - self.bearing.clearance - (weight / self.bearing.contact_stiffness) ** (2 / 3)
        q[1] = q[3] + self.mass * self.gravity / self.stiffness_y
        scale = max(abs(q[1]), 1e-9)
        for _ in range(100):
            f_c, K_c = eom.contact(q, 0.0, cage_angle)
            r = eom.K @ q - eom.f_static - f_c
            dq = np.linalg.solve(eom.K + K_c, -r)
            q = q + dq
            if np.max(np.abs(dq)) < 1e-13 * scale:
                return State(q, np.zeros(n), cage_angle)
        raise ConvergenceError("the static equilibrium of the Jeffcott rotor did not converge in 100 Newton steps")

    # ------------------------------------------------------------ the model contract
    def equations_at(self, point) -> EquationsOfMotion:
        """The equations of motion at an :class:`rotorlab.OperatingPoint` (:class:`rotorlab.model.Model`).

        :meth:`equations` at the point's speed and cage setting. The Jeffcott rotor has no
        maneuver terms: the point's maneuver must be straight flight (no angular velocity or
        acceleration, no ramp), else a ``ValueError``.

        Examples
        --------
        >>> import rotorlab as rl
        >>> point = rl.OperatingPoint(paper_jeffcott(), 800.0, cage="frozen")
        >>> eom = paper_jeffcott().equations_at(point)
        >>> eom.contacts[0].cage_speed, eom.operating_point is point
        (0.0, True)
        """
        m = point.maneuver
        if any(m.angular_velocity) or any(m.angular_acceleration) or not m.is_steady or point.maneuver_on_shaft:
            raise ValueError("maneuver must be straight flight for a Jeffcott rotor (it has no maneuver terms): "
                             f"got a {m.kind} with angular_velocity {m.angular_velocity}"
                             + (" and maneuver_on_shaft=True" if point.maneuver_on_shaft else ""))
        return replace(self.equations(point.speed, point.cage), maneuver=m, operating_point=point)

    def rest_state(self, point, cage_angle: float = 0.0) -> State:
        """Where a run at ``point`` starts by default (:class:`rotorlab.model.Model`): :meth:`static_state`
        (the static equilibrium under gravity does not depend on the speed or the cage setting)."""
        return self.static_state(cage_angle)

    def displacement_limit(self) -> float:
        """Largest displacement the model describes, m: the race gap
        ``outer_race_radius - inner_race_radius`` of the bearing, or ``inf`` without one (the
        linear rotor has no gap)."""
        if self.bearing is None:
            return math.inf
        return self.bearing.outer_race_radius - self.bearing.inner_race_radius

    def check_displacement(self, eom, q, when: str = "") -> None:
        """The race-gap check (:class:`rotorlab.model.Model`): raise ``ValueError`` if the disc, the
        journal, the ring or the journal relative to the ring moves beyond :meth:`displacement_limit`.

        Examples
        --------
        >>> import numpy as np
        >>> r = paper_jeffcott()
        >>> r.check_displacement(None, np.zeros(6))            # centred: nothing to say
        >>> try:
        ...     r.check_displacement(None, np.array([0, 0, 0.1, 0, 0, 0.0]), "at t = 0")
        ... except ValueError as exc:
        ...     print(str(exc)[:40])
        journal moved 0.1 m at t = 0, beyond the
        """
        limit = self.displacement_limit()
        if math.isinf(limit):
            return
        q = np.asarray(q, dtype=float)
        moves = {p: float(np.hypot(*q[self.dofs.indices(p)])) for p in self.dofs.parts}
        rel = q[self.dofs.indices("journal")] - q[self.dofs.indices("ring")]
        moves["journal (shaft minus ring)"] = float(np.hypot(*rel))
        part = max(moves, key=moves.get)
        if not moves[part] <= limit:
            raise ValueError(f"{part} moved {moves[part]:.3g} m{(' ' + when) if when else ''}, beyond the race gap "
                             f"(outer_race_radius - inner_race_radius) of {limit:.3g} m: the model does not hold "
                             "there; lower the eccentricity or the speed")


def pinned_shaft_frequency(rotor) -> float:
    """First natural frequency (rad/s) of a rotor's shaft and discs with the bearing nodes pinned.

    The translations ``x, y`` of every bearing node are held; the shaft bends, the
    discs add their mass and inertia, rings and supports are left out, no spin.
    This is the ``sqrt(k/m)`` that a Jeffcott rotor standing in for ``rotor`` should have.

    Examples
    --------
    >>> import rotorlab as rl
    >>> round(pinned_shaft_frequency(rl.paper_rotor("table3")), 1)
    587.2
    """
    from scipy import linalg

    held = [rotor.dofs.index(b.name, d) for b in list(rotor.linear_bearings) + list(rotor.ball_bearings)
            for d in DIRECTIONS]
    ring_dofs = [k for r in rotor.rings for k in rotor.dofs.indices(r.name)]
    free = [k for k in range(rotor.n_dof) if k not in held and k not in ring_dofs]
    K = rotor.K_shaft[np.ix_(free, free)]
    M = rotor.M_rotor[np.ix_(free, free)]
    return float(np.sqrt(linalg.eigh(K, M, eigvals_only=True)[0]))


def paper_jeffcott(**changes) -> JeffcottRotor:
    """The Jeffcott rotor that stands in for the paper's rotor (half of it, on one of its two bearings).

    The paper's bearing (Table 3: ``K_b = 5e9`` N/m^1.5, clearance 0.05 mm, 9 balls),
    ring (2 kg on 2.5e7 N/m and 1050 N s/m), eccentricity (0.02 mm) and gravity; a
    disc of half the two discs' mass (17.5 kg) on a shaft stiffness chosen so that
    ``sqrt(k/m)`` is the first critical speed of the paper's shaft on rigid supports
    (:func:`pinned_shaft_frequency`, 587.2 rad/s), ``zeta = 0.02`` (the paper's ``xi_1``) and a journal of
    a quarter of the shaft's mass. Keyword arguments change any field (or the
    bearing's ``clearance``, ``contact_stiffness``, ``n_balls``).

    Examples
    --------
    >>> r = paper_jeffcott()
    >>> r.mass, r.bearing.n_balls, round(r.critical_speeds()[0], 1)
    (17.5, 9, 587.2)
    """
    base = JeffcottRotor(mass=17.5, stiffness=17.5 * 587.168**2, damping_ratio=0.02, eccentricity=2e-5,
                         gravity=9.8, bearing=jeffcott_bearing(), journal_mass=1.48, ring_mass=2.0,
                         support_stiffness=2.5e7, support_damping=1050.0, name="paper_jeffcott")
    return base.with_changes(**changes)
