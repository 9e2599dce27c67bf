"""Newmark-beta time integration with Newton-Raphson on the bearing forces: the reference solver.

This is the textbook algorithm, written to be read (the book shows it); the
fast solver in :mod:`rotorlab.newmark_fast` computes the same steps with the
algebra rearranged and compiled, and the tests check that both agree.

The equations (:class:`rotorlab.loads.EquationsOfMotion`) are

.. math::  M a + C v + K q = f(t) + f_c(q, t) .

One step from ``t_n`` to ``t_{n+1} = t_n + dt``:

1. **Predict** from the known state::

       q~ = q_n + dt v_n + dt^2 (1/2 - beta) a_n
       v~ = v_n + dt (1 - gamma) a_n

2. **Correct** with the new acceleration: ``q_{n+1} = q~ + beta dt^2 a_{n+1}`` and
   ``v_{n+1} = v~ + gamma dt a_{n+1}``. Written in ``q_{n+1}``, the equation of
   motion at ``t_{n+1}`` is the nonlinear residual

       r(q) = M a(q) + C v(q) + K q - f(t_{n+1}) - f_c(q, t_{n+1}) = 0 ,

   solved by Newton-Raphson with the tangent
   ``K_T = M / (beta dt^2) + gamma C / (beta dt) + K + K_c(q)``, where ``K_c`` is
   the analytic contact stiffness ``-d f_c / d q``.

``gamma = 1/2, beta = 1/4`` (average acceleration, the default) is second-order
accurate, unconditionally stable and conserves the energy of an undamped linear
system.

Examples
--------
>>> import numpy as np
>>> from rotorlab.newmark import oscillator_equations, newmark_reference, RecordPlan
>>> eom = oscillator_equations(mass=1.0, damping=0.0, stiffness=1.0)
>>> plan = RecordPlan(n_steps=100, start=0, decimate=1, steps_per_rev=100, first_rev=0)
>>> out = newmark_reference(eom, np.array([1.0]), np.array([0.0]), 0.0, 2 * np.pi / 100, plan)
>>> round(float(out.q[0]), 6)    # back to the start after one period, to O((omega dt)^2)
0.999998
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._checks import check_newmark_parameters
from ._errors import ConvergenceError
from .operating_point import DEFAULT_BETA, DEFAULT_GAMMA
from .loads import EquationsOfMotion

#: Newton stops when the largest correction is below this fraction of the length scale.
NEWTON_RTOL = 1e-12
#: Newton iterations allowed per step before :class:`ConvergenceError` is raised.
NEWTON_MAX_ITER = 50


@dataclass(frozen=True)
class RecordPlan:
    """Which steps a run keeps.

    The state after ``k`` steps is kept in the continuous record when
    ``k >= start`` and ``(k - start) % decimate == 0`` (``k < n_steps``), and in
    the once-per-revolution record when ``k % steps_per_rev == 0`` and
    ``k // steps_per_rev >= first_rev``. ``dofs`` are the global DOFs kept.
    """

    n_steps: int
    start: int
    decimate: int
    steps_per_rev: int
    first_rev: int
    dofs: tuple = None

    @property
    def n_record(self) -> int:
        return max(0, -(-(self.n_steps - self.start) // self.decimate))

    @property
    def n_per_rev(self) -> int:
        return max(0, -(-self.n_steps // self.steps_per_rev) - self.first_rev)


@dataclass
class NewmarkOutput:
    """Raw arrays of a run (:func:`rotorlab.simulate` wraps them in a TimeResponse)."""

    q: np.ndarray
    v: np.ndarray
    q_record: np.ndarray
    v_record: np.ndarray
    q_per_rev: np.ndarray
    v_per_rev: np.ndarray
    newton_max: int
    newton_mean: float


def length_scale(eom, q) -> float:
    """Length against which Newton's corrections are judged, m."""
    clearance = max([b.clearance for b in eom.contacts], default=0.0)
    return max(float(np.max(np.abs(q))), clearance, 1e-9)


def initial_acceleration(eom: EquationsOfMotion, q, v, cage_angles) -> np.ndarray:
    """``a_0`` from the equation of motion at ``t = 0``."""
    f = eom.external_force(0.0) + eom.contact_force(q, 0.0, cage_angles)
    return np.linalg.solve(eom.M, f - eom.C @ v - eom.K @ q)


@np.errstate(invalid="ignore", over="ignore")      # a non-finite state raises ConvergenceError instead
def newmark_reference(eom: EquationsOfMotion, q0, v0, cage_angles, dt: float, plan: RecordPlan,
                      beta: float = DEFAULT_BETA, gamma: float = DEFAULT_GAMMA) -> NewmarkOutput:
    """Integrate ``eom`` from ``(q0, v0)`` at ``t = 0`` for ``plan.n_steps`` steps of ``dt``.

    Parameters
    ----------
    eom : EquationsOfMotion
    q0, v0 : ndarray
        Initial displacements and velocities.
    cage_angles : float or ndarray
        Angle of ball 1 of each ball bearing at ``t = 0``, rad.
    dt : float
        Time step, s.
    plan : RecordPlan
        What to keep.
    beta, gamma : float
        Newmark parameters.

    Raises
    ------
    ConvergenceError
        When Newton's method fails in a step (the message gives the step, time and residual).
    """
    beta, gamma = check_newmark_parameters(beta, gamma)
    M, C, K = eom.M, eom.C, eom.K
    dofs = np.arange(eom.n_dof) if plan.dofs is None else np.asarray(plan.dofs)
    q, v = np.array(q0, dtype=float), np.array(v0, dtype=float)
    a = initial_acceleration(eom, q, v, cage_angles)
    q_rec = np.empty((plan.n_record, len(dofs)))
    v_rec = np.empty_like(q_rec)
    q_rev = np.empty((plan.n_per_rev, len(dofs)))
    v_rev = np.empty_like(q_rev)
    K_lin = M / (beta * dt**2) + gamma / (beta * dt) * C + K   # linear part of the tangent
    newton_max, newton_total = 0, 0

    for n in range(plan.n_steps):
        # --- keep what the plan asks for (the state after n steps, t = n dt)
        if n >= plan.start and (n - plan.start) % plan.decimate == 0:
            row = (n - plan.start) // plan.decimate
            q_rec[row], v_rec[row] = q[dofs], v[dofs]
        if n % plan.steps_per_rev == 0 and n // plan.steps_per_rev >= plan.first_rev:
            row = n // plan.steps_per_rev - plan.first_rev
            q_rev[row], v_rev[row] = q[dofs], v[dofs]

        # --- 1. predictor
        t = (n + 1) * dt
        q_pred = q + dt * v + dt**2 * (0.5 - beta) * a
        v_pred = v + dt * (1.0 - gamma) * a
        f = eom.external_force(t)

        # --- 2. Newton-Raphson on q_{n+1}, starting from a_{n+1} = a_n
        q_new = q_pred + beta * dt**2 * a
        tol = NEWTON_RTOL * length_scale(eom, q_new)
        for it in range(1, NEWTON_MAX_ITER + 1):
            a_new = (q_new - q_pred) / (beta * dt**2)
            v_new = v_pred + gamma * dt * a_new
            f_c, K_c = eom.contact(q_new, t, cage_angles)
            r = M @ a_new + C @ v_new + K @ q_new - f - f_c
            K_T = K_lin + K_c
            dq = np.linalg.solve(K_T, -r)
            q_new = q_new + dq
            correction = np.max(np.abs(dq))
            if not np.isfinite(correction):
                raise ConvergenceError(f"Newmark step {n + 1} (t = {t:.9g} s): the state is no longer "
                                       "finite (NaN or inf)")
            if correction <= tol:
                break
        else:
            raise ConvergenceError(
                f"Newmark step {n + 1} (t = {t:.9g} s) did not converge in {NEWTON_MAX_ITER} Newton "
                f"iterations: last correction {correction:.3g} m, residual {np.max(np.abs(r)):.3g} N")
        newton_max = max(newton_max, it)
        newton_total += it

        # --- 3. the new state
        a = (q_new - q_pred) / (beta * dt**2)
        v = v_pred + gamma * dt * a
        q = q_new

    return NewmarkOutput(q, v, q_rec, v_rec, q_rev, v_rev, newton_max,
                         newton_total / max(plan.n_steps, 1))


def oscillator_equations(mass: float, damping: float, stiffness: float, force: float = 0.0,
                         frequency: float = 0.0) -> EquationsOfMotion:
    """A single-DOF oscillator ``m a + c v + k q = F cos(w t)`` as EquationsOfMotion (for tests).

    Examples
    --------
    >>> oscillator_equations(1.0, 0.1, 4.0).K
    array([[4.]])
    """
    one = lambda x: np.array([[float(x)]])
    return EquationsOfMotion(rotor=None, speed=float(frequency), H=0.0, yaw_rate=0.0, flight_speed=0.0,
                             M=one(mass), C=one(damping), K=one(stiffness), f_static=np.zeros(1),
                             unbalance_cos=np.array([float(force)]), unbalance_sin=np.zeros(1),
                             contacts=())
