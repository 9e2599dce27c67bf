"""Static equilibrium of the rotor on its ball bearings, under gravity and the maneuver load.

The static problem, at a fixed cage angle, is

.. math::  R(q) = (K + K_m) q - f_{contact}(q) - f_{static} = 0 ,

with ``f_static`` the weight and the maneuver load (its gyroscopic moment taken
at the given spin speed). It is solved by Newton's method with the analytic
contact Jacobian ``K_T = K + K_m + K_contact(q)``.

At ``q = 0`` every ball sits inside its clearance: the shaft floats and ``K_T``
is singular. The solver therefore starts from a *homotopy*: a linear spring
``mu`` joins each shaft node to its ring, which makes the problem well posed;
``mu`` is then lowered step by step to zero, each solution starting the next
Newton solve (with a backtracking line search). A problem that still fails
raises :class:`ConvergenceError` with the residual.

Examples
--------
>>> import rotorlab as rl
>>> eq = rl.static_equilibrium(rl.paper_rotor("table3"), H=0.0)
>>> eq.displacement("disc1", "y") < -5e-5      # sags by more than the clearance
True
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _checks
from .loads import equations_at
from .response import State


class ConvergenceError(RuntimeError):
    """A Newton iteration (static or in a time step) did not converge; the message says where."""


@dataclass(frozen=True)
class Equilibrium:
    """A static equilibrium: ``q`` (m, rad) and how it was found.

    Attributes
    ----------
    q : ndarray
    rotor : Rotor
    H, speed, yaw_rate, cage_angle : float
    maneuver : Maneuver
    operating_point : OperatingPoint
        The point it was computed at.
    iterations : int
        Newton iterations over all homotopy stages.
    residual : float
        Largest out-of-balance force at the solution, N.
    contact_forces : dict
        Ball-bearing force on the shaft, ``name -> (F_x, F_y)``, N (the ring carries the opposite).
    """

    q: np.ndarray
    rotor: object
    H: float
    speed: float
    yaw_rate: float
    cage_angle: float
    iterations: int
    residual: float
    contact_forces: dict
    maneuver: object = None
    operating_point: object = None

    def displacement(self, part: str, direction: str = "x") -> float:
        """Static displacement of ``part`` in ``direction`` (m or rad)."""
        return float(self.q[self.rotor.dofs.index(part, direction)])

    @property
    def state(self) -> State:
        """The equilibrium as a :class:`State` at rest (zero velocity)."""
        return State(self.q, np.zeros_like(self.q), self.cage_angle)


def _newton(residual, tangent, q, force_scale, length_scale, max_iter=100):
    """Newton's method with a backtracking line search. Returns ``(q, iterations, |R|)``."""
    r = residual(q)
    norm = np.max(np.abs(r))
    for it in range(1, max_iter + 1):
        Kt = tangent(q)
        try:
            dq = np.linalg.solve(Kt, -r)
        except np.linalg.LinAlgError:
            dq = np.linalg.lstsq(Kt, -r, rcond=None)[0]
        if not np.all(np.isfinite(dq)):
            dq = np.linalg.lstsq(Kt, -r, rcond=None)[0]
        alpha = 1.0
        for _ in range(40):
            q_try = q + alpha * dq
            r_try = residual(q_try)
            norm_try = np.max(np.abs(r_try))
            if np.isfinite(norm_try) and norm_try <= (1.0 - 1e-4 * alpha) * norm:
                break
            alpha *= 0.5
        else:  # no decrease along dq (round-off level): take the full step
            q_try = q + dq
            r_try = residual(q_try)
            norm_try = np.max(np.abs(r_try))
        step = alpha * np.max(np.abs(dq))
        q, r, norm = q_try, r_try, norm_try
        if norm <= 1e-9 * force_scale and step <= 1e-9 * length_scale:
            return q, it, norm
    return q, max_iter, norm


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
    """Raise if a translation in ``q`` exceeds :func:`displacement_limit`, naming the driving load.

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


def static_equilibrium(rotor, H: float = 0.0, speed: float = 0.0, yaw_rate: float = None,
                       cage_angle: float = 0.0, maneuver_on_shaft: bool = False, maneuver=None) -> Equilibrium:
    """Static equilibrium of the rotor under gravity and the maneuver load.

    Parameters
    ----------
    rotor : Rotor or OperatingPoint
        Linear (table1) or nonlinear (table3) rotor, or a whole :class:`rotorlab.OperatingPoint`
        (then give only ``cage_angle``).
    H : float
        Maneuver load factor ``omega_y V / g`` (see :mod:`rotorlab.loads` for its sign).
    speed : float
        Spin speed, rad/s (>= 0): sets the maneuver's gyroscopic moment ``J_p Omega omega_y``.
    yaw_rate : float, optional
        ``omega_y``, rad/s; default :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`
        (:func:`rotorlab.maneuvers.load_case`).
    cage_angle : float
        Angle of ball 1 of each bearing, rad (held fixed).
    maneuver_on_shaft : bool
        Apply the maneuver load to the shaft elements too (default off, as the paper).
    maneuver : rotorlab.Maneuver, optional
        Any steady base motion (:mod:`rotorlab.maneuvers`) in place of ``H``/``yaw_rate``
        (``rl.level_turn(H, yaw_rate)`` is what ``H`` means).

    Returns
    -------
    Equilibrium

    Raises
    ------
    ConvergenceError
        If Newton's method fails at the end of the homotopy.

    Examples
    --------
    >>> import rotorlab as rl
    >>> eq = rl.static_equilibrium(rl.paper_rotor("table3"), H=1.0)
    >>> eq.displacement("disc1", "x") < 0          # H > 0 pushes along -x
    True
    >>> op = rl.OperatingPoint.build(rl.paper_rotor("table3"), 1000.0, H=1.0)
    >>> bool(np.array_equal(rl.static_equilibrium(op).q, rl.static_equilibrium(op.rotor, 1.0, 1000.0).q))
    True
    """
    from .operating_point import resolve
    point = resolve(rotor, speed, speed_default=0.0, H=H, yaw_rate=yaw_rate, maneuver=maneuver,
                    maneuver_on_shaft=maneuver_on_shaft)
    return equilibrium_at(point, cage_angle)


def equilibrium_at(point, cage_angle: float = 0.0, *, equations=None) -> Equilibrium:
    """:func:`static_equilibrium` of an :class:`rotorlab.OperatingPoint` (steady maneuver), cage at ``cage_angle``.

    ``equations``, if given, is ``equations_at(point)`` already assembled by the caller (a run
    assembles its equations once)."""
    cage_angle = _checks.finite("cage_angle", cage_angle)
    if not point.maneuver.is_steady:
        raise ValueError("maneuver must be steady for a static equilibrium (ramp_time == 0); "
                         "use maneuver.frozen(t)")
    eom = equations_at(point) if equations is None else equations
    K, f = eom.K, eom.f_static
    force_scale = max(np.max(np.abs(f)), 1.0)
    if not eom.contacts:
        try:
            q = np.linalg.solve(K, f)
        except np.linalg.LinAlgError:
            raise ConvergenceError("the linear rotor has a singular stiffness matrix: it is not held "
                                   "in place (add bearings)") from None
        return _result(eom, q, cage_angle, 1, float(np.max(np.abs(K @ q - f))))

    # homotopy springs mu between each shaft node and its ring (D maps q to shaft-minus-ring)
    D = np.zeros((2 * len(eom.contacts), eom.n_dof))
    for k, b in enumerate(eom.contacts):
        for d in range(2):
            D[2 * k + d, b.shaft[d]] = 1.0
            D[2 * k + d, b.ring[d]] = -1.0
    DtD = D.T @ D
    length_scale = max(max(b.clearance for b in eom.contacts), 1e-6)
    mu0 = float(np.max(np.diag(K)))
    q = np.linalg.solve(K + mu0 * DtD, f)
    total = 0
    for mu in [mu0 * 10.0**-k for k in range(0, 10, 2)] + [0.0]:
        def residual(q, mu=mu):
            return K @ q + mu * (DtD @ q) - eom.contact_force(q, 0.0, cage_angle) - f

        def tangent(q, mu=mu):
            return K + mu * DtD + eom.contact_tangent(q, 0.0, cage_angle)

        q, it, norm = _newton(residual, tangent, q, force_scale, length_scale)
        total += it
    if np.all(np.isfinite(q)):
        check_displacement(eom, q, "in static equilibrium")
    if not (np.all(np.isfinite(q)) and norm <= 1e-7 * force_scale):
        raise ConvergenceError(
            f"static equilibrium not found (H={eom.H:g}, speed={eom.speed:g} rad/s): largest "
            f"residual force {norm:.3g} N after {total} Newton iterations")
    return _result(eom, q, cage_angle, total, float(norm))


def _result(eom, q, cage_angle, iterations, residual):
    f = eom.contact_force(q, 0.0, cage_angle)
    forces = {b.name: (float(f[b.shaft[0]]), float(f[b.shaft[1]])) for b in eom.contacts}
    q = np.array(q, dtype=float)
    q.flags.writeable = False
    return Equilibrium(q=q, rotor=eom.rotor, H=eom.H, speed=eom.speed, yaw_rate=eom.yaw_rate,
                       cage_angle=cage_angle, iterations=iterations, residual=residual,
                       contact_forces=forces, maneuver=eom.maneuver,
                       operating_point=eom.operating_point)
