"""Loads on the rotor and the assembled equations of motion that the solvers integrate.

The equation of motion of the nonlinear rotor, in the paper's sign, is

.. math::  M \\ddot q + (C + C_m - \\Omega G) \\dot q + (K + K_m) q
           = F_{unbalance}(t) + F_{bearing}(q, t) + F_h + F_{gravity} .

* **Unbalance** of each disc: ``m e Omega^2 [cos(Omega t + phase), sin(Omega t + phase)]``.
* **Gravity**: :meth:`rotorlab.assembly.Rotor.gravity_vector` (discs and rings, the
  shaft's own weight if ``rotor.shaft_weight``).
* **Maneuver** (horizontal yaw, derived in :mod:`rotorlab.maneuver_derivation`):
  the base flies at ``V`` along ``+z`` and yaws at ``omega_y`` about ``+y``, with
  the load factor ``H = omega_y V / g`` given and ``V = H g / omega_y``. On each
  disc and ring (and on the shaft if asked)::

      F_h:  -m H g on x;   -J_p Omega omega_y on theta_x (discs)
      K_m:  -m omega_y^2 on x;   (J_d - J_p) omega_y^2 on theta_x (discs)
      C_m:  0 (the Coriolis force of lateral motion is axial)

  **Sign of H**: for ``H > 0`` the lateral inertial load points along ``-x``
  (away from the turn centre, which lies at ``+x`` when ``omega_y > 0`` and
  ``V > 0``); ``H < 0`` loads ``+x``. The load ``-m H g`` does not depend on the
  sign of ``omega_y``; the gyroscopic moment does.

  **H = 0 is straight flight.** With ``yaw_rate=None`` the yaw rate is
  :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE` (``0.05`` rad/s, our reading of Table 3) whenever ``H != 0`` and zero
  when ``H = 0``: the paper's "no maneuver load" case has neither the lateral
  load nor the gyroscopic moment. (Holding ``omega_y`` at 0.05 with ``H = 0``
  would be a yaw on the spot, ``V = 0``, which still twists the discs.) Pass
  ``yaw_rate`` explicitly to study such cases.
* **Bearing contacts**: :func:`rotorlab.bearing.hertz_contact_force` between each
  ball bearing's shaft node and its ring, equal and opposite on the two.

Examples
--------
>>> import rotorlab as rl
>>> rotor = rl.paper_rotor("table3")
>>> F_h = maneuver_load(rotor, H=1.0, speed=1000.0)
>>> float(F_h[rotor.dofs.index("disc1", "x")]), float(F_h[rotor.dofs.index("disc2", "theta_x")])
(-147.0, -20.0)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._errors import keyword_options
from . import _checks
from .bearing import hertz_contact
from .elements import XZ, YZ, _FLIP, _planar
from .maneuvers import DEFAULT_YAW_RATE, maneuver_terms
from .operating_point import DEFAULT_CAGE, resolve


def flight_speed(H: float, yaw_rate: float, gravity: float) -> float:
    """Flight speed ``V = H g / omega_y`` (m/s) of the steady turn with load factor ``H``.

    ``H = 0`` gives ``V = 0`` for any yaw rate; ``H != 0`` needs ``yaw_rate != 0``.

    Examples
    --------
    >>> round(flight_speed(0.5, 0.05, 9.8), 6)
    98.0
    """
    H = _checks.finite("H", H)
    yaw_rate = _checks.finite("yaw_rate", yaw_rate)
    if H == 0.0:
        return 0.0
    if yaw_rate == 0.0:
        raise ValueError("yaw_rate must be non-zero when H != 0 (the flight speed is V = H g / yaw_rate)")
    return H * _checks.non_negative("gravity", gravity, "m/s^2") / yaw_rate


def _yaw(yaw_rate, H=None):
    """The yaw rate in use: explicit, else :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`, except in
    straight flight (``H == 0``)."""
    if yaw_rate is not None:
        return _checks.finite("yaw_rate", yaw_rate)
    return 0.0 if H is not None and H == 0 else DEFAULT_YAW_RATE


@keyword_options("model", "speed", example="maneuver_load(rotor, 1000.0, H=0.5)")
def maneuver_load(rotor, speed: float = 0.0, *, H: float = 0.0, yaw_rate: float = None,
                  maneuver_on_shaft: bool = False) -> np.ndarray:
    """Maneuver load vector ``F_h`` (N, N m) of a horizontal yaw with load factor ``H``.

    Parameters
    ----------
    rotor : Rotor
    speed : float
        Spin speed ``Omega``, rad/s (the gyroscopic moment ``J_p Omega omega_y``).
    H : float
        Load factor ``omega_y V / g`` (lateral acceleration in g); see the module's sign convention.
    yaw_rate : float, optional
        ``omega_y``, rad/s; default :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`.
    maneuver_on_shaft : bool
        Also load the shaft elements (consistent nodal loads). The paper does not.

    Examples
    --------
    >>> import rotorlab as rl
    >>> r = rl.paper_rotor("table3")
    >>> round(float(maneuver_load(r, H=0.4)[r.dofs.index("ring1", "x")]), 6)   # -m_b H g
    -7.84
    """
    H = _checks.finite("H", H)
    w = _yaw(yaw_rate, H)
    V = flight_speed(H, w, rotor.gravity)
    speed = _checks.finite("speed", speed)
    f = np.zeros(rotor.n_dof)
    a = V * w                       # = H g, the turn's centripetal acceleration
    for d in rotor.discs:
        f[rotor.dofs.index(d.name, "x")] -= d.mass * a
        f[rotor.dofs.index(d.name, "theta_x")] -= d.polar_inertia * speed * w
    for r in rotor.rings:
        f[rotor.dofs.index(r.name, "x")] -= r.mass * a
    if _checks.flag("maneuver_on_shaft", maneuver_on_shaft):
        f += _shaft_yaw_load(rotor, a, w, speed)
    return f


def _shaft_yaw_load(rotor, a, w, speed):
    """Consistent nodal loads of a yaw on the shaft: ``-rho A a`` along ``x``, ``-rho I_p Omega w`` on ``theta_x``."""
    f = np.zeros(rotor.n_dof)
    for k, el in enumerate(rotor.elements):
        L = el.length
        fe = np.zeros(8)
        fe[XZ] = -el.density * el.area * a * np.array([L / 2, L**2 / 12, L / 2, -L**2 / 12])
        fe[[1, 5]] = -el.density * el.polar_moment * speed * w * np.array([1.0, -1.0])
        f[4 * k:4 * k + 8] += fe
    return f


@keyword_options("model", example="maneuver_matrices(rotor, yaw_rate=0.05)")
def maneuver_matrices(rotor, *, yaw_rate: float = None, maneuver_on_shaft: bool = False):
    """Velocity and stiffness matrices ``(C_m, K_m)`` of the yawing base (the paper's ``C_b``, ``K_b``).

    ``K_m = -m omega_y^2`` on the ``x`` DOF of each disc and ring, ``(J_d - J_p)
    omega_y^2`` on each disc's ``theta_x``; ``C_m = 0`` (see the module notes).

    Examples
    --------
    >>> import rotorlab as rl
    >>> r = rl.paper_rotor("table3")
    >>> C_b, K_b = maneuver_matrices(r)
    >>> float(abs(C_b).max()), round(float(K_b[r.dofs.index("disc1", "x")].sum()), 6)
    (0.0, -0.0375)
    """
    w = _yaw(yaw_rate)
    n = rotor.n_dof
    C_b = np.zeros((n, n))
    K_b = np.zeros((n, n))
    for d in rotor.discs:
        i = rotor.dofs.index(d.name, "x")
        K_b[i, i] -= d.mass * w**2
        j = rotor.dofs.index(d.name, "theta_x")
        K_b[j, j] += (d.diametral_inertia - d.polar_inertia) * w**2
    for r in rotor.rings:
        i = rotor.dofs.index(r.name, "x")
        K_b[i, i] -= r.mass * w**2
    if _checks.flag("maneuver_on_shaft", maneuver_on_shaft):
        K_b += _shaft_yaw_stiffness(rotor, w)
    return C_b, K_b


def _shaft_yaw_stiffness(rotor, w):
    """Consistent ``K_m`` of a yaw at ``w`` (rad/s) on the shaft elements."""
    n = rotor.n_dof
    K = np.zeros((n, n))
    for k, el in enumerate(rotor.elements):
        nn, dd, _ = _planar(el.length, el.shear_parameter)   # Timoshenko shape functions with shear=True
        ke = np.zeros((8, 8))
        ke[np.ix_(XZ, XZ)] = -el.density * el.area * w**2 * nn
        ke[np.ix_(YZ, YZ)] = (el.density * (el.second_moment - el.polar_moment) * w**2
                              * (_FLIP @ dd @ _FLIP))
        K[4 * k:4 * k + 8, 4 * k:4 * k + 8] += ke
    return K


def unbalance_vectors(rotor, speed: float):
    """Cosine and sine parts of the unbalance load: ``f(t) = u_c cos(Omega t) + u_s sin(Omega t)``.

    Examples
    --------
    >>> import rotorlab as rl
    >>> r = rl.paper_rotor("table3")
    >>> u_c, u_s = unbalance_vectors(r, 1000.0)
    >>> float(u_c[r.dofs.index("disc1", "x")]), float(u_s[r.dofs.index("disc1", "y")])   # m e Omega^2
    (300.0, 300.0)
    """
    speed = _checks.finite("speed", speed)
    u_c = np.zeros(rotor.n_dof)
    u_s = np.zeros(rotor.n_dof)
    for d in rotor.discs:
        a = d.mass * d.eccentricity * speed**2
        c, s = np.cos(d.phase), np.sin(d.phase)
        ix, iy = rotor.dofs.index(d.name, "x"), rotor.dofs.index(d.name, "y")
        # cos(W t + p) = cos p cos W t - sin p sin W t ; sin(W t + p) = sin p cos W t + cos p sin W t
        u_c[ix] += a * c
        u_s[ix] -= a * s
        u_c[iy] += a * s
        u_s[iy] += a * c
    return u_c, u_s


@dataclass(frozen=True)
class BearingContact:
    """Numbers of one ball bearing as the solvers see it.

    ``shaft`` and ``ring`` are the global indices ``(x, y)`` of the shaft node and
    the outer ring (``y`` follows ``x``); ``cage_speed`` is in rad/s at the
    equations' spin speed.
    """

    name: str
    shaft: tuple
    ring: tuple
    n_balls: int
    contact_stiffness: float
    clearance: float
    cage_speed: float

    def __post_init__(self):
        if self.shaft[1] != self.shaft[0] + 1 or self.ring[1] != self.ring[0] + 1:
            raise ValueError("shaft and ring must be consecutive (x, y) index pairs")

    def ball_angles(self, t: float, cage_angle: float = 0.0) -> np.ndarray:
        """``theta_j = cage_angle + omega_cage t + 2 pi j / N_b``, rad."""
        return cage_angle + self.cage_speed * t + 2.0 * np.pi * np.arange(self.n_balls) / self.n_balls


@dataclass(frozen=True)
class EquationsOfMotion:
    """``M a + C v + K q = f_static + u_c cos(Omega t) + u_s sin(Omega t) + f_contact(q, t)``.

    Built by :func:`equations_of_motion`. ``C`` already holds ``C + C_m - Omega G``
    and ``K`` holds ``K + K_m``; ``f_static`` is gravity plus the maneuver load.
    """

    rotor: object
    speed: float
    H: float
    yaw_rate: float
    flight_speed: float
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    f_static: np.ndarray
    unbalance_cos: np.ndarray
    unbalance_sin: np.ndarray
    contacts: tuple
    maneuver: object = None
    operating_point: object = None

    @property
    def n_dof(self) -> int:
        return self.M.shape[0]

    def external_force(self, t: float) -> np.ndarray:
        """Gravity, maneuver and unbalance load at time ``t``, N."""
        w = self.speed * t
        return self.f_static + np.cos(w) * self.unbalance_cos + np.sin(w) * self.unbalance_sin

    def _cages(self, cage_angle):
        return _checks.angles("cage_angle", cage_angle, len(self.contacts))

    def contact_force(self, q: np.ndarray, t: float, cage_angle=0.0) -> np.ndarray:
        """Ball-bearing forces on every DOF (shaft nodes and rings), N."""
        return self.contact(q, t, cage_angle)[0]

    def contact_tangent(self, q: np.ndarray, t: float, cage_angle=0.0) -> np.ndarray:
        """Tangent stiffness ``-d f_contact / d q`` of the ball bearings, n x n, N/m."""
        return self.contact(q, t, cage_angle)[1]

    def contact(self, q: np.ndarray, t: float, cage_angle=0.0):
        """Contact forces and their tangent stiffness together: ``(f_contact, K_contact)``.

        ``cage_angle`` is the angle of ball 1 at ``t = 0`` (one per bearing, or one for all).
        """
        f = np.zeros(self.n_dof)
        Kt = np.zeros((self.n_dof, self.n_dof))
        for b, cage in zip(self.contacts, self._cages(cage_angle)):
            s = slice(b.shaft[0], b.shaft[0] + 2)      # (x, y) of the shaft node
            r = slice(b.ring[0], b.ring[0] + 2)        # (x, y) of the ring
            x, y = q[s] - q[r]
            force, kt = hertz_contact(x, y, b.ball_angles(t, cage), b.contact_stiffness, b.clearance)
            f[s] += force
            f[r] -= force
            Kt[s, s] += kt
            Kt[r, r] += kt
            Kt[s, r] -= kt
            Kt[r, s] -= kt
        return f, Kt


def driving_load(eom) -> str:
    """Which input drives the largest load of ``eom``, in words that name it.

    Compares the gravity load, the maneuver load (``H``) and the unbalance
    (``m e Omega^2``: ``eccentricity`` and ``speed``) by their largest force.
    """
    gravity = eom.rotor.gravity_vector()
    loads = {
        f"gravity = {eom.rotor.gravity:g} m/s^2": np.max(np.abs(gravity), initial=0.0),
        f"the maneuver load (H = {eom.H:g}, yaw_rate = {eom.yaw_rate:g} rad/s)":
            np.max(np.abs(eom.f_static - gravity), initial=0.0),
        "the unbalance m e Omega^2 (eccentricity = "
        + ", ".join(f"{d.eccentricity:g}" for d in eom.rotor.discs) + f" m, speed = {eom.speed:g} rad/s)":
            np.max(np.hypot(eom.unbalance_cos, eom.unbalance_sin), initial=0.0),
    }
    return max(loads, key=loads.get)


def displacement_limit(rotor) -> float:
    """Largest displacement the model describes, m: the widest race gap of the ball bearings
    (``outer_race_radius - inner_race_radius``), or the shaft's largest outer radius if there are none."""
    gaps = [b.outer_race_radius - b.inner_race_radius for b in rotor.ball_bearings]
    return max(gaps) if gaps else max(e.outer_radius for e in rotor.elements)


def check_displacement(eom, q, when: str = ""):
    """The race-gap check of a :class:`rotorlab.Rotor` (:meth:`rotorlab.model.Model.check_displacement`):
    raise if a translation in ``q`` exceeds :func:`displacement_limit`, naming the driving load.

    Beyond the race gap the shaft would pass through the balls (and a shaft bent by more
    than its radius is outside the beam model): a result there is not a result. Checked
    for the translations of every shaft node and ring, and for each ball bearing's
    shaft-minus-ring displacement.
    """
    rotor = eom.rotor
    limit = displacement_limit(rotor)
    moves = {}
    for part in [f"node{i}" for i in range(1, rotor.n_nodes + 1)] + [r.name for r in rotor.rings]:
        ix, iy = rotor.dofs.index(part, "x"), rotor.dofs.index(part, "y")
        moves[part] = float(np.hypot(q[ix], q[iy]))
    for b in rotor.ball_bearings:
        d = rotor.dofs
        moves[f"{b.name} (shaft minus ring)"] = float(np.hypot(
            q[d.index(b.name, "x")] - q[d.index(b.ring, "x")], q[d.index(b.name, "y")] - q[d.index(b.ring, "y")]))
    part = max(moves, key=moves.get)
    if not moves[part] <= limit:
        what = "the race gap (outer_race_radius - inner_race_radius)" if rotor.ball_bearings else \
            "the shaft's outer radius"
        raise ValueError(
            f"{part} moved {moves[part]:.3g} m{(' ' + when) if when else ''}, beyond {what} of {limit:.3g} m: "
            f"the model does not hold there. The largest load is {driving_load(eom)}: reduce it.")


@keyword_options("model", "speed", example="equations_of_motion(rotor, 1000.0, H=0.5)")
def equations_of_motion(rotor, speed: float = None, *, H: float = 0.0, yaw_rate: float = None,
                        maneuver_on_shaft: bool = False, maneuver=None, cage: str = DEFAULT_CAGE) -> EquationsOfMotion:
    """Assemble the matrices and loads of the rotor at spin speed ``speed`` and load factor ``H``.

    Parameters
    ----------
    rotor : Rotor or OperatingPoint
        The rotor, or a whole :class:`rotorlab.OperatingPoint` (then give nothing else).
    speed : float
        Spin speed ``Omega``, rad/s (>= 0; 0 gives the static problem).
    H : float
        Maneuver load factor (see the module's sign convention).
    yaw_rate : float, optional
        ``omega_y``, rad/s; default :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`, or 0 when
        ``H = 0`` (straight flight; :func:`rotorlab.maneuvers.load_case`).
    maneuver_on_shaft : bool
        Apply the maneuver terms to the shaft elements too (default off, as the paper).
    maneuver : rotorlab.Maneuver, optional
        Any base motion (:mod:`rotorlab.maneuvers`), in place of ``H`` and ``yaw_rate``
        (which must then keep their defaults); its terms at ``t = 0``.
    cage : {"running", "frozen"}
        As :class:`rotorlab.OperatingPoint`: ``"frozen"`` holds the balls at their angles of
        ``t = 0`` (cage speed 0), so the forcing repeats every revolution (Floquet's periodic orbits).

    Examples
    --------
    >>> import rotorlab as rl
    >>> eom = equations_of_motion(rl.paper_rotor("table3"), speed=1000.0, H=0.4)
    >>> eom.n_dof, len(eom.contacts), round(eom.flight_speed, 3)
    (28, 2, 78.4)
    >>> [b.cage_speed for b in equations_of_motion(rl.paper_rotor("table3"), 1000.0, cage="frozen").contacts]
    [0.0, 0.0]
    """
    return equations_at(resolve(rotor, speed, H=H, yaw_rate=yaw_rate, maneuver=maneuver,
                                maneuver_on_shaft=maneuver_on_shaft, cage=cage))


def equations_at(point) -> EquationsOfMotion:
    """The equations of motion of an :class:`rotorlab.OperatingPoint` (its maneuver's terms at ``t = 0``).

    The maneuver's load, ``C_b`` and ``K_b`` come from :func:`rotorlab.maneuver_terms`; with
    ``point.maneuver_on_shaft`` the level turn's consistent shaft terms
    (:func:`maneuver_load`, :func:`maneuver_matrices` with ``maneuver_on_shaft``) are added. With
    ``point.cage == "frozen"`` the balls stay at their angles of ``t = 0`` (cage speed 0).

    Examples
    --------
    >>> import rotorlab as rl
    >>> eom = equations_at(rl.OperatingPoint.build(rl.paper_rotor("table3"), 1000.0, H=0.4))
    >>> round(eom.H, 12), eom.yaw_rate
    (0.4, 0.05)
    """
    rotor, speed, m = point.rotor, point.speed, point.maneuver
    terms = maneuver_terms(rotor, m, speed)
    C_b, K_b, F_h = terms.damping, terms.stiffness, terms.force
    w, V = m.angular_velocity[1], m.flight_speed
    if point.maneuver_on_shaft:          # a pure yaw (checked by the point): the shaft's terms on top
        F_h = F_h + _shaft_yaw_load(rotor, V * w, w, speed)
        K_b = K_b + _shaft_yaw_stiffness(rotor, w)
    u_c, u_s = unbalance_vectors(rotor, speed)
    contacts = tuple(
        BearingContact(b.name, (rotor.dofs.index(b.name, "x"), rotor.dofs.index(b.name, "y")),
                       (rotor.dofs.index(b.ring, "x"), rotor.dofs.index(b.ring, "y")),
                       b.n_balls, float(b.contact_stiffness), float(b.clearance),
                       b.cage_speed(speed) if point.cage == "running" else 0.0)
        for b in rotor.ball_bearings)
    return EquationsOfMotion(
        rotor=rotor, speed=speed, H=m.load_factor, yaw_rate=w, flight_speed=V,
        M=rotor.M.copy(), C=rotor.damping_matrix(speed) + C_b, K=rotor.K + K_b,
        f_static=rotor.gravity_vector() + F_h,
        unbalance_cos=u_c, unbalance_sin=u_s, contacts=contacts, maneuver=m, operating_point=point)
