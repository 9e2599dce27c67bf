"""The rotor's equations of motion as a first-order ODE, for an outside integrator (scipy's ``solve_ivp``).

rotorlab integrates the nonlinear rotor with its own Newmark scheme
(:mod:`rotorlab.newmark`, :mod:`rotorlab.newmark_fast`). This module writes the
same equations, from the same :class:`~rotorlab.loads.EquationsOfMotion`, in the
state-space form that a general-purpose stiff ODE code takes,

.. math::  \\dot{\\mathbf q} = \\mathbf v, \\qquad
           \\dot{\\mathbf v} = M^{-1}\\big(\\mathbf f(t) + \\mathbf f_c(\\mathbf q, \\boldsymbol\\phi)
                                - C \\mathbf v - K \\mathbf q\\big), \\qquad
           \\dot\\phi_b = \\omega_{cage,b},

with the cage angle ``phi_b`` of each ball bearing carried as a state of its own,
so that the ball positions ``phi_b + 2 pi j / N_b`` are read from the state rather
than from the clock. It is the independent check of the Newmark solver in the
book's Newmark chapter and in ``tests/test_ode_reference.py``.

Examples
--------
>>> import numpy as np, rotorlab as rl
>>> rotor = rl.paper_rotor("table3", clearance=5e-6)
>>> eom = rl.equations_of_motion(rotor, speed=500.0)
>>> rhs, jac = first_order_system(eom)
>>> y0 = np.zeros(2 * rotor.n_dof + 2)
>>> rhs(0.0, y0).shape, jac(0.0, y0).shape
((58,), (58, 58))
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
from scipy import integrate, linalg

from . import _checks
from .cache import cached
from .response import State, checked_state


def first_order_system(eom):
    """Right-hand side ``f(t, y)`` and its Jacobian for ``y = [q, v, cage angles]``.

    The Jacobian holds the contact's tangent stiffness (from
    :meth:`~rotorlab.loads.EquationsOfMotion.contact`); the small dependence of
    the contact force on the cage angle is left out of it, which changes only
    the Newton iteration of an implicit method, not its answer.
    """
    n, nb = eom.n_dof, len(eom.contacts)
    Minv = linalg.inv(eom.M)
    MK, MC = Minv @ eom.K, Minv @ eom.C
    cage_speed = np.array([b.cage_speed for b in eom.contacts])

    def rhs(t, y):
        q, v, cage = y[:n], y[n:2 * n], y[2 * n:]
        f = eom.external_force(t) + (eom.contact(q, 0.0, cage)[0] if nb else 0.0)
        return np.concatenate([v, Minv @ f - MK @ q - MC @ v, cage_speed])

    def jac(t, y):
        q, cage = y[:n], y[2 * n:]
        Kc = eom.contact(q, 0.0, cage)[1] if nb else 0.0
        J = np.zeros((2 * n + nb, 2 * n + nb))
        J[:n, n:2 * n] = np.eye(n)
        J[n:2 * n, :n] = -MK - Minv @ Kc
        J[n:2 * n, n:2 * n] = -MC
        return J

    return rhs, jac


def integrate_revolutions(eom, state: State, revolutions: int, samples_per_rev: int = 64,
                          method: str = "Radau", rtol: float = 1e-8, atol: float = None, cache: bool = False):
    """Integrate from ``state`` (at ``t = 0``) over whole revolutions with ``solve_ivp``.

    Parameters
    ----------
    eom : EquationsOfMotion
    state : State
        Initial ``q, v`` and cage angle(s) at ``t = 0``.
    revolutions : int
        Revolutions to integrate (>= 1).
    samples_per_rev : int
        Output samples per revolution (dense output; >= 1).
    method : {"Radau", "LSODA", "BDF"}
        A stiff method of ``solve_ivp``.
    rtol : float
        Relative tolerance (> 0).
    atol : float, optional
        Absolute tolerance; default ``rtol`` times 1e-3 of the clearance-sized
        length scale (``rtol * 1e-9`` m, m/s).
    cache : bool
        Keep the integration in rotorlab's on-disk cache (:mod:`rotorlab.cache`, namespace
        ``"ode_reference"``), keyed by the equations, the state and the settings. Default off.

    Returns
    -------
    (t, q, v, sol)
        Sample times (s), displacements and velocities (samples x DOFs), and the
        ``solve_ivp`` result (``sol.nfev``, ``sol.success``...); with ``cache=True`` ``sol`` is a
        plain record of the same ``t``, ``y``, ``nfev``, ``njev``, ``nlu``, ``status``,
        ``message`` and ``success``.
    """
    revolutions = _checks.integer("revolutions", revolutions, minimum=1)
    samples_per_rev = _checks.integer("samples_per_rev", samples_per_rev, minimum=1)
    _checks.choice("method", method, {"Radau", "LSODA", "BDF"})
    rtol = _checks.positive("rtol", rtol)
    atol = rtol * 1e-9 if atol is None else _checks.positive("atol", atol)
    n, nb = eom.n_dof, len(eom.contacts)
    checked_state("state", state, n)
    cache = _checks.flag("cache", cache)
    rhs, jac = first_order_system(eom)
    y0 = np.concatenate([state.q, state.v, state.cage_angles(nb)])
    T = 2 * np.pi / eom.speed
    t_eval = T * np.arange(revolutions * samples_per_rev + 1) / samples_per_rev

    def run():
        sol = integrate.solve_ivp(rhs, (0.0, t_eval[-1]), y0, method=method, t_eval=t_eval, jac=jac,
                                  rtol=rtol, atol=atol)
        if not sol.success:
            raise RuntimeError(f"solve_ivp ({method}, rtol={rtol:g}) failed: {sol.message}")
        return sol

    if cache:
        def compute():
            sol = run()
            return ({"t": sol.t, "y": sol.y},
                    {k: int(getattr(sol, k)) for k in ("nfev", "njev", "nlu", "status")} | {"message": str(sol.message)})

        inputs = {"function": integrate_revolutions, "eom": eom, "state": state, "revolutions": revolutions,
                  "samples_per_rev": samples_per_rev, "method": method, "rtol": rtol, "atol": atol}
        arrays, meta = cached("ode_reference", inputs, compute, meta=True,
                              expect={"t": t_eval.shape, "y": (y0.size, t_eval.size)})
        sol = SimpleNamespace(t=arrays["t"], y=arrays["y"], success=True, **meta)
    else:
        sol = run()
    return sol.t, sol.y[:n].T, sol.y[n:2 * n].T, sol
