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
from ._errors import ConvergenceError, keyword_options
from .loads import check_displacement, displacement_limit, driving_load  # noqa: F401 (re-exported)
from .operating_point import resolve
from .response import State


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


@keyword_options("model", "speed", example="static_equilibrium(rotor, 1000.0, H=0.5)")
def static_equilibrium(rotor, speed: float = 0.0, *, H: float = 0.0, yaw_rate: float = None,
                       cage_angle: float = 0.0, maneuver_on_shaft: bool = False, maneuver=None) -> Equilibrium:
    """Static equilibrium of the rotor under gravity and the maneuver load.

    Parameters
    ----------
    rotor : Rotor or OperatingPoint
        Linear (table1) or nonlinear (table3) rotor, or a whole :class:`rotorlab.OperatingPoint`
        (then give only ``cage_angle``).
    speed : float
        Spin speed, rad/s (>= 0): sets the maneuver's gyroscopic moment ``J_p Omega omega_y``.
    H : float
        Maneuver load factor ``omega_y V / g`` (see :mod:`rotorlab.loads` for its sign).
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
    >>> bool(np.array_equal(rl.static_equilibrium(op).q, rl.static_equilibrium(op.rotor, 1000.0, H=1.0).q))
    True
    """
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
    _checks.rotor("rotor", point.rotor)              # the whole model contract (rotorlab.model.Model)
    eom = point.rotor.equations_at(point) if equations is None else equations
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
        point.rotor.check_displacement(eom, q, "in static equilibrium")
    if not (np.all(np.isfinite(q)) and norm <= 1e-7 * force_scale):
        raise ConvergenceError(
            f"static equilibrium not found (H={eom.H:g}, speed={eom.speed:g} rad/s): largest "
            f"residual force {norm:.3g} N after {total} Newton iterations")
    return _result(eom, q, cage_angle, total, float(norm))


def start_state(point, cage_angle: float = 0.0, *, equations=None) -> State:
    """Where a run at ``point`` starts when no state is given: the model's own rest state
    (:meth:`rotorlab.model.Model.rest_state`), else :func:`equilibrium_at` the point (its maneuver at
    ``t = 0``) as a state at rest. ``equations``: the point's equations, if the caller has them.

    Examples
    --------
    >>> import rotorlab as rl
    >>> from rotorlab.jeffcott import paper_jeffcott
    >>> j = paper_jeffcott()
    >>> bool(np.array_equal(start_state(rl.OperatingPoint(j, 800.0)).q, j.static_state().q))
    True
    """
    own = point.rotor.rest_state(point, cage_angle)
    if own is not None:
        return own
    if point.maneuver.is_steady:        # the caller's equations are those of the point (assembled once)
        return equilibrium_at(point, cage_angle, equations=equations).state
    return equilibrium_at(point.at(0.0), cage_angle).state


def _result(eom, q, cage_angle, iterations, residual):
    f = eom.contact_force(q, 0.0, cage_angle)
    forces = {b.name: (float(f[b.shaft[0]]), float(f[b.shaft[1]])) for b in eom.contacts}
    q = np.array(q, dtype=float)
    q.flags.writeable = False
    return Equilibrium(q=q, rotor=eom.rotor, H=eom.H, speed=eom.speed, yaw_rate=eom.yaw_rate,
                       cage_angle=cage_angle, iterations=iterations, residual=residual,
                       contact_forces=forces, maneuver=eom.maneuver,
                       operating_point=eom.operating_point)
