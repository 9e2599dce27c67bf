"""A run through a time-varying maneuver (entering or leaving a turn), revolution by revolution.

The fast Newmark kernel integrates constant matrices and a constant static load.
A maneuver whose rates change, ``W(t)`` (:class:`rotorlab.Maneuver` with
``ramp_time > 0``), is therefore run in chunks of whole revolutions: over chunk
``k`` the base rates and their Euler terms are held at their values at the
chunk's midpoint (:meth:`rotorlab.Maneuver.frozen`), and each chunk continues
from the state the previous one ended in. Whole revolutions keep the unbalance
phase continuous; the cage angle is carried over. The error of holding ``W``
over one revolution is of the order of the change of ``W`` in a revolution
(``2 pi / Omega`` times ``W'``), small when the ramp lasts many revolutions. The
tests check it against scipy's Radau integration of the linear rotor under the
continuous ``W(t)``: for a ramp of 8 revolutions the largest error is under 1 % of
the response, and it falls about eightfold each time the hold is halved.

Examples
--------
>>> import rotorlab as rl
>>> m = rl.entering_turn(H=1.0, yaw_rate=0.05, ramp_time=0.02)
>>> resp = simulate_transient(rl.paper_rotor("table3"), 1000.0, m, revolutions=6, discard=0)
>>> resp.q_per_rev.shape[0], resp.maneuver.kind
(6, 'entering_turn')
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from . import _checks
from .equilibrium import start_state
from .operating_point import DEFAULT_BETA, DEFAULT_GAMMA, DEFAULT_SOLVER, OperatingPoint, resolve
from .runner import simulate_at


def simulate_transient(rotor, speed: float = None, maneuver=None, revolutions: int = 300, discard: int = 0,
                       steps_per_rev: int = None, solver: str = DEFAULT_SOLVER, initial_state=None, record=None,
                       decimate: int = 1, beta: float = DEFAULT_BETA, gamma: float = DEFAULT_GAMMA,
                       chunk_revolutions: int = 1):
    """Integrate through a time-varying maneuver, holding its rates piecewise constant.

    Parameters
    ----------
    rotor : Rotor or OperatingPoint
        The rotor (with ``speed``, ``maneuver`` and the settings), or a whole
        :class:`rotorlab.OperatingPoint` (then give none of them).
    speed, revolutions, discard, steps_per_rev, solver, record, decimate, beta, gamma
        As :func:`rotorlab.simulate`.
    maneuver : rotorlab.Maneuver
        Usually time-varying (``rl.entering_turn``); a steady one gives one chunk's result repeated.
    initial_state : State, optional
        Default: the static equilibrium under the maneuver's rates at ``t = 0``.
    chunk_revolutions : int
        Revolutions over which the rates are held (>= 1).

    Returns
    -------
    TimeResponse
        With ``operating_point`` the point of the time-varying maneuver (``H`` its final load factor).
    """
    if maneuver is None and not isinstance(rotor, OperatingPoint):
        raise ValueError("maneuver (a rotorlab Maneuver) is required with a rotor")
    point = resolve(rotor, speed, maneuver=maneuver, steps_per_rev=steps_per_rev, solver=solver, beta=beta,
                    gamma=gamma)
    speed, maneuver = point.speed, point.maneuver
    if speed == 0.0:
        raise ValueError("speed must be > 0 rad/s to integrate in time (in (0, 2e4])")
    revolutions = _checks.integer("revolutions", revolutions, minimum=1)
    discard = _checks.integer("discard", discard, minimum=0, maximum=revolutions - 1)
    chunk = _checks.integer("chunk_revolutions", chunk_revolutions, minimum=1)
    period = 2.0 * np.pi / speed
    if initial_state is None:
        initial_state = start_state(point)
    state, pieces, newton = initial_state, [], []
    start = 0
    while start < revolutions:
        n = min(chunk, revolutions - start)
        t_mid = (start + n / 2.0) * period
        piece = simulate_at(replace(point, maneuver=maneuver.frozen(t_mid)), revolutions=n, discard=0,
                            initial_state=state, record=record, decimate=decimate)
        state = piece.final_state
        newton.append((piece.n_newton_max, piece.n_newton_mean, n))
        pieces.append((start, piece))
        start += n
    kept = [(s, p) for s, p in pieces if s + p.revolutions > discard]

    def cut(s, p, arr, per_rev):
        skip = max(0, discard - s)
        if per_rev:
            return arr[skip:]
        return arr[int(np.searchsorted(p.t, skip * period - 1e-12 * period)):]

    first = pieces[0][1]
    t = np.concatenate([cut(s, p, p.t, False) + s * period for s, p in kept])
    return replace(
        first, t=t, operating_point=point, revolutions=revolutions, discard=discard,
        q_record=np.concatenate([cut(s, p, p.q_record, False) for s, p in kept]),
        v_record=np.concatenate([cut(s, p, p.v_record, False) for s, p in kept]),
        q_per_rev=np.concatenate([cut(s, p, p.q_per_rev, True) for s, p in kept]),
        v_per_rev=np.concatenate([cut(s, p, p.v_per_rev, True) for s, p in kept]),
        final_state=state, n_newton_max=max(x[0] for x in newton),
        n_newton_mean=sum(x[1] * x[2] for x in newton) / revolutions,
        wall_time=sum(p.wall_time for _, p in pieces))
