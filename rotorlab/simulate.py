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
from .equilibrium import ConvergenceError, check_displacement, static_equilibrium
from .loads import equations_of_motion
from .newmark import RecordPlan, check_newmark_parameters, newmark_reference
from .newmark_fast import newmark_fast
from .response import State, TimeResponse

#: Fewest steps per revolution accepted, whatever the bearing.
MIN_STEPS_PER_REV = 16
#: Fewest steps per varying-compliance period (``2 pi / (N_b omega_cage)``) accepted.
MIN_STEPS_PER_VC_PERIOD = 8
#: Largest record :func:`simulate` allocates, bytes (2 GiB). The record costs
#: ``16 * n_dofs * (steps_per_rev / decimate + 1)`` bytes per recorded revolution
#: (displacements and velocities, float64): 112.4 KiB for all 28 DOFs of the paper's
#: rotor at 256 steps, i.e. about 18 600 revolutions within the limit.
MAX_RECORD_BYTES = 2 << 30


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
    if not isinstance(record, (list, tuple)) or not all(isinstance(p, str) for p in record):
        raise ValueError(f"record must be None (all parts), a part name or a list of part names "
                         f"(from {rotor.dofs.parts}), got {record!r}")
    parts = list(record)
    if not parts:
        raise ValueError("record must name at least one part (or be None for all)")
    dofs = []
    for part in parts:
        if part not in rotor.dofs.parts:
            raise ValueError(f"record must name parts of the rotor, one of {rotor.dofs.parts}; got {part!r}")
        for k in rotor.dofs.indices(part):
            if k not in dofs:
                dofs.append(int(k))
    return parts, np.array(dofs, dtype=np.int64)


def _check_record_size(revolutions, discard, steps_per_rev, decimate, n_dofs):
    recorded = revolutions - discard
    size = 16 * n_dofs * (-(-recorded * steps_per_rev // decimate) + recorded)
    if size > MAX_RECORD_BYTES:
        raise ValueError(
            f"the record of {recorded} revolutions (revolutions - discard) x {n_dofs} DOFs would take "
            f"{size / 2**30:.1f} GiB, above the limit of {MAX_RECORD_BYTES / 2**30:.1f} GiB "
            "(rotorlab.simulate.MAX_RECORD_BYTES): lower revolutions, raise discard or decimate, record "
            "fewer parts (record=[...]), or run in pieces continued from resp.final_state")


def simulate(rotor, speed: float, H: float = 0.0, revolutions: int = 300, discard: int = 200,
             steps_per_rev: int = 256, solver: str = "fast", yaw_rate: float = None,
             initial_state: State = None, record=None, decimate: int = 1, beta: float = 0.25,
             gamma: float = 0.5, maneuver_on_shaft: bool = False, maneuver=None) -> TimeResponse:
    """Integrate the rotor's equations of motion at a constant spin speed.

    Parameters
    ----------
    rotor : Rotor
        Nonlinear (``paper_rotor("table3")``) or linear (``"table1"``) rotor.
    speed : float
        Spin speed ``Omega``, rad/s, in (0, 2e4] (see ``rotorlab._checks.PLAUSIBLE``).
    H : float
        Maneuver load factor ``omega_y V / g``, in [-100, 100]; ``H > 0`` loads along ``-x``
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
        Parts to keep (all their directions); default all parts. The record costs
        ``16 n_dofs (steps_per_rev / decimate + 1)`` bytes per revolution after
        ``discard`` (112.4 KiB for all 28 DOFs at 256 steps); above
        :data:`MAX_RECORD_BYTES` (2 GiB) the run is refused.
    decimate : int
        Keep every ``decimate``-th step of the continuous record (the
        once-per-revolution samples are kept regardless).
    beta, gamma : float
        Newmark parameters (default: average acceleration).
    maneuver_on_shaft : bool
        Apply the maneuver terms to the shaft too (default off, as the paper).
    maneuver : rotorlab.Maneuver, optional
        Any base motion (:mod:`rotorlab.maneuvers`) in place of ``H``/``yaw_rate``;
        ``H=h`` is shorthand for ``maneuver=rl.level_turn(h, rotor.yaw_rate)``. A
        time-varying one (``ramp_time > 0``) runs revolution by revolution with the
        rates and Euler terms of each revolution's midpoint held over it
        (:func:`rotorlab.transient.simulate_transient`).

    Returns
    -------
    TimeResponse

    Raises
    ------
    ValueError
        For inputs out of range (each message names the parameter and its range).
    ValueError
        When a displacement exceeds the race gap (:func:`rotorlab.equilibrium.check_displacement`;
        checked at the start and between chunks of the run; the message names the driving load).
    ConvergenceError
        When a Newton iteration fails (with the step, time and residual, and the
        ``steps_per_rev`` to try).
    """
    _checks.rotor("rotor", rotor)
    if maneuver is not None and not getattr(maneuver, "is_steady", True):
        from .transient import simulate_transient
        return simulate_transient(rotor, speed, maneuver, revolutions=revolutions, discard=discard,
                                  steps_per_rev=steps_per_rev, solver=solver, initial_state=initial_state,
                                  record=record, decimate=decimate, beta=beta, gamma=gamma)
    speed = _checks.positive("speed", speed, "rad/s")
    speed = _checks.plausible("speed", speed)
    H = _checks.plausible("H", H)
    maneuver_on_shaft = _checks.flag("maneuver_on_shaft", maneuver_on_shaft)
    if yaw_rate is not None:
        _checks.plausible("yaw_rate", yaw_rate)
    revolutions = _checks.integer("revolutions", revolutions, minimum=1)
    discard = _checks.integer("discard", discard, minimum=0, maximum=revolutions - 1)
    steps_per_rev = _checks.integer("steps_per_rev", steps_per_rev, minimum=min_steps_per_rev(rotor))
    decimate = _checks.integer("decimate", decimate, minimum=1)
    _checks.choice("solver", solver, {"fast", "reference"})
    beta, gamma = check_newmark_parameters(beta, gamma)
    parts, dofs = _record_dofs(rotor, record)
    _check_record_size(revolutions, discard, steps_per_rev, decimate, len(dofs))

    eom = equations_of_motion(rotor, speed, H, yaw_rate, maneuver_on_shaft, maneuver=maneuver)
    nb = len(eom.contacts)
    if initial_state is None and maneuver is not None:
        initial_state = static_equilibrium(rotor, speed=speed, maneuver=maneuver).state
    elif initial_state is None:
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
    def monitor(q, step):
        check_displacement(eom, q, f"at t = {step * dt:.6g} s")

    tic = time.perf_counter()
    try:
        if solver == "fast":
            out = newmark_fast(eom, initial_state.q, initial_state.v, cage0, dt, plan, beta, gamma,
                               monitor=monitor)
        else:
            out = newmark_reference(eom, initial_state.q, initial_state.v, cage0, dt, plan, beta, gamma)
            monitor(out.q, n_steps)
    except ConvergenceError as exc:
        raise ConvergenceError(f"{exc}; at speed = {speed:g} rad/s a step is {dt:.3g} s: a larger "
                               f"steps_per_rev (now {steps_per_rev}, try {4 * steps_per_rev}) shortens it"
                               ) from None
    wall = time.perf_counter() - tic

    t_end = n_steps * dt
    cage_end = [float(np.fmod(c + b.cage_speed * t_end, 2.0 * np.pi)) for c, b in zip(cage0, eom.contacts)]
    if not cage_end:
        cage_end = float(np.atleast_1d(initial_state.cage_angle)[0])
    elif all(c == cage_end[0] for c in cage_end):
        cage_end = cage_end[0]
    t = dt * (plan.start + decimate * np.arange(plan.n_record))
    return TimeResponse(
        t=t, speed=speed, H=eom.H, yaw_rate=eom.yaw_rate, steps_per_rev=steps_per_rev,
        revolutions=revolutions, discard=discard, decimate=decimate, rotor=rotor, parts=parts,
        dof_indices=dofs, q_record=out.q_record, v_record=out.v_record, q_per_rev=out.q_per_rev,
        v_per_rev=out.v_per_rev, final_state=State(out.q, out.v, cage_end),
        n_newton_max=out.newton_max, n_newton_mean=out.newton_mean, solver=solver, wall_time=wall,
        beta=beta, gamma=gamma, maneuver=maneuver)
