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

import time

import numpy as np

from . import _checks
from .equilibrium import ConvergenceError, check_displacement, equilibrium_at
from .loads import equations_at
from .newmark import RecordPlan, newmark_reference
from .newmark_fast import newmark_fast
from .operating_point import MIN_STEPS_PER_REV, MIN_STEPS_PER_VC_PERIOD, min_steps_per_rev, resolve  # noqa: F401
from .response import State, TimeResponse

#: Largest record :func:`simulate` allocates, bytes (2 GiB). The record costs
#: ``16 * n_dofs * (steps_per_rev / decimate + 1)`` bytes per recorded revolution
#: (displacements and velocities, float64): 112.4 KiB for all 28 DOFs of the paper's
#: rotor at 256 steps, i.e. about 18 600 revolutions within the limit.
MAX_RECORD_BYTES = 2 << 30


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


def simulate(rotor, speed: float = None, H: float = 0.0, revolutions: int = 300, discard: int = 200,
             steps_per_rev: int = 256, solver: str = "fast", yaw_rate: float = None,
             initial_state: State = None, record=None, decimate: int = 1, beta: float = 0.25,
             gamma: float = 0.5, maneuver_on_shaft: bool = False, maneuver=None) -> TimeResponse:
    """Integrate the rotor's equations of motion at a constant spin speed.

    Parameters
    ----------
    rotor : Rotor or OperatingPoint
        Nonlinear (``paper_rotor("table3")``) or linear (``"table1"``) rotor; or a whole
        :class:`rotorlab.OperatingPoint`, which then sets the speed, the maneuver and
        the integration settings (give only ``revolutions``, ``discard``,
        ``initial_state``, ``record``, ``decimate``).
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
        ``omega_y``, rad/s; default :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE` (0.05).
        The flight speed is ``V = H g / omega_y``.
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
        Apply the maneuver terms to the shaft too (default off, as the paper; level turns only).
    maneuver : rotorlab.Maneuver, optional
        Any base motion (:mod:`rotorlab.maneuvers`) in place of ``H``/``yaw_rate``;
        ``H=h`` is shorthand for ``maneuver=rl.maneuvers.load_case(h)``, the level turn
        at the default yaw rate. A time-varying one (``ramp_time > 0``) runs revolution by
        revolution with the rates and Euler terms of each revolution's midpoint held over it
        (:func:`rotorlab.transient.simulate_transient`).

    Returns
    -------
    TimeResponse
        With ``operating_point`` the point of the run.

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
    point = resolve(rotor, speed, H=H, yaw_rate=yaw_rate, maneuver=maneuver, steps_per_rev=steps_per_rev,
                    solver=solver, beta=beta, gamma=gamma, maneuver_on_shaft=maneuver_on_shaft)
    if not point.maneuver.is_steady:
        from .transient import simulate_transient
        return simulate_transient(point, revolutions=revolutions, discard=discard, initial_state=initial_state,
                                  record=record, decimate=decimate)
    return simulate_at(point, revolutions, discard, initial_state, record, decimate)


def simulate_at(point, revolutions: int = 300, discard: int = 200, initial_state: State = None, record=None,
                decimate: int = 1) -> TimeResponse:
    """:func:`simulate` at an :class:`rotorlab.OperatingPoint` with a steady maneuver (validated already)."""
    rotor, speed, steps_per_rev, solver = point.rotor, point.speed, point.steps_per_rev, point.solver
    if speed == 0.0:
        raise ValueError("speed must be > 0 rad/s to integrate in time (in (0, 2e4])")
    revolutions = _checks.integer("revolutions", revolutions, minimum=1)
    discard = _checks.integer("discard", discard, minimum=0, maximum=revolutions - 1)
    decimate = _checks.integer("decimate", decimate, minimum=1)
    parts, dofs = _record_dofs(rotor, record)
    _check_record_size(revolutions, discard, steps_per_rev, decimate, len(dofs))

    eom = equations_at(point)
    nb = len(eom.contacts)
    if initial_state is None:
        initial_state = equilibrium_at(point, equations=eom).state      # the equations assembled once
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
            out = newmark_fast(eom, initial_state.q, initial_state.v, cage0, dt, plan, point.beta, point.gamma,
                               monitor=monitor)
        else:
            out = newmark_reference(eom, initial_state.q, initial_state.v, cage0, dt, plan, point.beta,
                                    point.gamma)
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
        t=t, operating_point=point, revolutions=revolutions, discard=discard, decimate=decimate, parts=parts,
        dof_indices=dofs, q_record=out.q_record, v_record=out.v_record, q_per_rev=out.q_per_rev,
        v_per_rev=out.v_per_rev, final_state=State(out.q, out.v, cage_end),
        n_newton_max=out.newton_max, n_newton_mean=out.newton_mean, wall_time=wall)
