"""``simulate``: the time response of the rotor at one speed and maneuver load.

Every run starts at ``t = 0`` with each disc's unbalance at its phase and lasts
a whole number of revolutions, so a run continued from ``resp.final_state``
keeps the unbalance phase; the cage angle is carried in the :class:`State`.

Examples
--------
>>> import rotorlab as rl
>>> resp = rl.simulate(rl.paper_rotor("table3"), speed=1000.0, H=0.4, revolutions=20, discard=10)
>>> resp.poincare("disc1").shape
(10, 2)
>>> resp2 = rl.simulate(resp.rotor, 1000.0, H=0.4, revolutions=5, discard=0,
...                     initial_state=resp.final_state)      # continue the run
"""
from __future__ import annotations

import math
import time

import numpy as np

from . import _checks
from .equilibrium import static_equilibrium
from .loads import equations_of_motion
from .newmark import RecordPlan, check_newmark_parameters, newmark_reference
from .newmark_fast import newmark_fast
from .response import State, TimeResponse

#: Fewest steps per revolution accepted, whatever the bearing.
MIN_STEPS_PER_REV = 16
#: Fewest steps per varying-compliance period (``2 pi / (N_b omega_cage)``) accepted.
MIN_STEPS_PER_VC_PERIOD = 8


def min_steps_per_rev(rotor) -> int:
    """Smallest ``steps_per_rev`` that :func:`simulate` accepts for ``rotor``.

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


def _record_dofs(rotor, record):
    if record is None:
        return list(rotor.dofs.parts), np.arange(rotor.n_dof)
    if isinstance(record, str):
        record = [record]
    parts = list(record)
    if not parts:
        raise ValueError("record must name at least one part (or be None for all)")
    dofs = []
    for part in parts:
        for k in rotor.dofs.indices(part):
            if k not in dofs:
                dofs.append(int(k))
    return parts, np.array(dofs, dtype=np.int64)


def simulate(rotor, speed: float, H: float = 0.0, revolutions: int = 300, discard: int = 200,
             steps_per_rev: int = 256, solver: str = "fast", yaw_rate: float = None,
             initial_state: State = None, record=None, decimate: int = 1, beta: float = 0.25,
             gamma: float = 0.5, maneuver_on_shaft: bool = False) -> TimeResponse:
    """Integrate the rotor's equations of motion at a constant spin speed.

    Parameters
    ----------
    rotor : Rotor
        Nonlinear (``paper_rotor("table3")``) or linear (``"table1"``) rotor.
    speed : float
        Spin speed ``Omega``, rad/s (> 0).
    H : float
        Maneuver load factor ``omega_y V / g``; ``H > 0`` loads along ``-x``
        (see :mod:`rotorlab.loads`).
    revolutions : int
        Length of the run, in revolutions (>= 1).
    discard : int
        Revolutions left out of the records as transient (``0 <= discard < revolutions``).
    steps_per_rev : int
        Time steps per revolution (>= :func:`min_steps_per_rev`; the book uses 256).
    solver : {"fast", "reference"}
        Compiled solver, or the plain-numpy textbook one (same result, ~50x slower).
    yaw_rate : float, optional
        ``omega_y``, rad/s; default ``rotor.yaw_rate``. The flight speed is ``V = H g / omega_y``.
    initial_state : State, optional
        Where to start; default: the static equilibrium at this speed and ``H``
        (cage angle 0), at rest.
    record : list of str, optional
        Parts to keep (all their directions); default all parts.
    decimate : int
        Keep every ``decimate``-th step of the continuous record (the
        once-per-revolution samples are kept regardless).
    beta, gamma : float
        Newmark parameters (default: average acceleration).
    maneuver_on_shaft : bool
        Apply the maneuver terms to the shaft too (default off, as the paper).

    Returns
    -------
    TimeResponse

    Raises
    ------
    ValueError
        For inputs out of range (each message names the parameter and its range).
    ConvergenceError
        When a Newton iteration fails (with the step, time and residual).
    """
    speed = _checks.positive("speed", speed, "rad/s")
    H = _checks.finite("H", H)
    revolutions = _checks.integer("revolutions", revolutions, minimum=1)
    discard = _checks.integer("discard", discard, minimum=0, maximum=revolutions - 1)
    steps_per_rev = _checks.integer("steps_per_rev", steps_per_rev, minimum=min_steps_per_rev(rotor))
    decimate = _checks.integer("decimate", decimate, minimum=1)
    _checks.choice("solver", solver, {"fast", "reference"})
    beta, gamma = check_newmark_parameters(beta, gamma)
    parts, dofs = _record_dofs(rotor, record)

    eom = equations_of_motion(rotor, speed, H, yaw_rate, maneuver_on_shaft)
    nb = len(eom.contacts)
    if initial_state is None:
        initial_state = static_equilibrium(rotor, H, speed, eom.yaw_rate, 0.0, maneuver_on_shaft).state
    if not isinstance(initial_state, State):
        raise ValueError("initial_state must be a rotorlab State or None, "
                         f"got {type(initial_state).__name__}")
    if initial_state.q.shape != (rotor.n_dof,):
        raise ValueError(f"initial_state must have {rotor.n_dof} DOFs, got {initial_state.q.shape[0]}")
    cage0 = initial_state.cage_angles(nb)

    dt = 2.0 * np.pi / speed / steps_per_rev
    n_steps = revolutions * steps_per_rev
    plan = RecordPlan(n_steps=n_steps, start=discard * steps_per_rev, decimate=decimate,
                      steps_per_rev=steps_per_rev, first_rev=discard, dofs=tuple(int(k) for k in dofs))
    integrate = newmark_fast if solver == "fast" else newmark_reference
    tic = time.perf_counter()
    out = integrate(eom, initial_state.q, initial_state.v, cage0, dt, plan, beta, gamma)
    wall = time.perf_counter() - tic

    t_end = n_steps * dt
    cage_end = [float(np.fmod(c + b.cage_speed * t_end, 2.0 * np.pi)) for c, b in zip(cage0, eom.contacts)]
    if not cage_end:
        cage_end = float(np.atleast_1d(initial_state.cage_angle)[0])
    elif all(c == cage_end[0] for c in cage_end):
        cage_end = cage_end[0]
    t = dt * (plan.start + decimate * np.arange(plan.n_record))
    return TimeResponse(
        t=t, speed=speed, H=H, yaw_rate=eom.yaw_rate, steps_per_rev=steps_per_rev,
        revolutions=revolutions, discard=discard, decimate=decimate, rotor=rotor, parts=parts,
        dof_indices=dofs, q_record=out.q_record, v_record=out.v_record, q_per_rev=out.q_per_rev,
        v_per_rev=out.v_per_rev, final_state=State(out.q, out.v, cage_end),
        n_newton_max=out.newton_max, n_newton_mean=out.newton_mean, solver=solver, wall_time=wall,
        beta=beta, gamma=gamma)
