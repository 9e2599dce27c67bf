"""The shared runner: a time response at one :class:`rotorlab.OperatingPoint` with a steady maneuver.

:func:`simulate_at` is the one place where a model meets a Newmark solver. It asks the
model only what :class:`rotorlab.model.Model` promises (the DOF map, the equations of motion
at the point, the race-gap check), so :class:`rotorlab.Rotor` and
:class:`rotorlab.jeffcott.JeffcottRotor` run through the same code; :data:`SOLVERS` names the
solvers a point may ask for. :func:`rotorlab.simulate` (steady or time-varying maneuvers) and
:func:`rotorlab.transient.simulate_transient` both run through it.

Examples
--------
>>> import numpy as np, rotorlab as rl
>>> from rotorlab.jeffcott import paper_jeffcott
>>> point = rl.OperatingPoint(paper_jeffcott(), 800.0, steps_per_rev=64)
>>> resp = simulate_at(point, revolutions=4, discard=2)
>>> resp.q_per_rev.shape, sorted(SOLVERS)
((2, 6), ['fast', 'reference'])
"""
from __future__ import annotations

import time

import numpy as np

from . import _checks
from ._errors import ConvergenceError
from .equilibrium import start_state
from .newmark import RecordPlan, newmark_reference
from .newmark_fast import newmark_fast
from .response import State, TimeResponse, checked_state

#: Largest record :func:`rotorlab.simulate` allocates, bytes (2 GiB). The record costs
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


def _run_fast(eom, q0, v0, cage0, dt, plan, beta, gamma, monitor):
    """The compiled solver (:func:`rotorlab.newmark_fast.newmark_fast`), ``monitor`` called between chunks."""
    return newmark_fast(eom, q0, v0, cage0, dt, plan, beta, gamma, monitor=monitor)


def _run_reference(eom, q0, v0, cage0, dt, plan, beta, gamma, monitor):
    """The textbook solver (:func:`rotorlab.newmark.newmark_reference`), ``monitor`` called at the end."""
    out = newmark_reference(eom, q0, v0, cage0, dt, plan, beta, gamma)
    monitor(out.q, plan.n_steps)
    return out


#: The Newmark solvers by name (``OperatingPoint.solver``): each is called as
#: ``run(eom, q0, v0, cage0, dt, plan, beta, gamma, monitor)`` and returns a
#: :class:`rotorlab.newmark.NewmarkOutput`; ``monitor(q, step)`` may raise to stop the run.
#: Both give the same steps (the tests check it); ``"reference"`` is about 50x slower.
SOLVERS = {"fast": _run_fast, "reference": _run_reference}


def simulate_at(point, revolutions: int = 300, discard: int = 200, initial_state: State = None, record=None,
                decimate: int = 1, *, equations=None) -> TimeResponse:
    """:func:`rotorlab.simulate` at an :class:`rotorlab.OperatingPoint` with a steady maneuver (validated already).

    Parameters
    ----------
    point : OperatingPoint
        Its ``rotor`` is any :class:`rotorlab.model.Model`; ``speed`` must be > 0.
    revolutions, discard, initial_state, record, decimate
        As :func:`rotorlab.simulate`. The default start is the static equilibrium at the point
        (:func:`rotorlab.equilibrium.start_state`, cage angle 0), at rest.
    equations : optional
        The point's equations of motion, ``point.rotor.equations_at(point)``, when the caller
        has them already (a Lyapunov run assembles them once for its start and its tangents).

    Returns
    -------
    TimeResponse
    """
    rotor, speed, steps_per_rev, solver = point.rotor, point.speed, point.steps_per_rev, point.solver
    _checks.rotor("rotor", rotor)                    # the whole model contract (rotorlab.model.Model)
    if speed == 0.0:
        raise ValueError("speed must be > 0 rad/s to integrate in time (in (0, 2e4])")
    revolutions = _checks.integer("revolutions", revolutions, minimum=1)
    discard = _checks.integer("discard", discard, minimum=0, maximum=revolutions - 1)
    decimate = _checks.integer("decimate", decimate, minimum=1)
    parts, dofs = _record_dofs(rotor, record)
    _check_record_size(revolutions, discard, steps_per_rev, decimate, len(dofs))

    eom = rotor.equations_at(point) if equations is None else equations
    if eom.n_dof != rotor.n_dof:
        raise ValueError(f"equations must be the point's equations of motion ({rotor.n_dof} DOFs), "
                         f"got {eom.n_dof} DOFs")
    nb = len(eom.contacts)
    if initial_state is None:
        initial_state = start_state(point, equations=eom)          # the equations assembled once
    checked_state("initial_state", initial_state, rotor.n_dof)
    cage0 = initial_state.cage_angles(nb)

    dt = 2.0 * np.pi / speed / steps_per_rev
    n_steps = revolutions * steps_per_rev
    plan = RecordPlan(n_steps=n_steps, start=discard * steps_per_rev, decimate=decimate,
                      steps_per_rev=steps_per_rev, first_rev=discard, dofs=tuple(int(k) for k in dofs))
    def monitor(q, step):
        rotor.check_displacement(eom, q, f"at t = {step * dt:.6g} s")

    tic = time.perf_counter()
    try:
        out = SOLVERS[solver](eom, initial_state.q, initial_state.v, cage0, dt, plan, point.beta, point.gamma,
                              monitor)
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
