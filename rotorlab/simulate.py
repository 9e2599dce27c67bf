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

from ._errors import keyword_options
from .operating_point import (DEFAULT_BETA, DEFAULT_CAGE, DEFAULT_GAMMA, DEFAULT_SOLVER,  # noqa: F401
                              DEFAULT_STEPS_PER_REV, MIN_STEPS_PER_REV, MIN_STEPS_PER_VC_PERIOD,
                              min_steps_per_rev, resolve)
import numpy as np

from .cache import cached
from .response import State, TimeResponse
from .runner import MAX_RECORD_BYTES, SOLVERS, simulate_at  # noqa: F401 (re-exported)
from .transient import simulate_transient

@keyword_options("model", "speed", example="simulate(rotor, 1000.0, H=0.5, revolutions=300)")
def simulate(rotor, speed: float = None, *, H: float = 0.0, revolutions: int = 300, discard: int = 200,
             steps_per_rev: int = None, solver: str = DEFAULT_SOLVER, yaw_rate: float = None,
             initial_state: State = None, record=None, decimate: int = 1, beta: float = DEFAULT_BETA,
             gamma: float = DEFAULT_GAMMA, maneuver_on_shaft: bool = False, maneuver=None,
             cage: str = DEFAULT_CAGE, cache: bool = False) -> TimeResponse:
    """Integrate the rotor's equations of motion at a constant spin speed.

    Parameters
    ----------
    rotor : Rotor, JeffcottRotor or OperatingPoint
        Any model of :class:`rotorlab.model.Model`: the nonlinear (``paper_rotor("table3")``) or
        linear (``"table1"``) rotor, or a :class:`rotorlab.jeffcott.JeffcottRotor`; or a whole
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
    steps_per_rev : int, optional
        Time steps per revolution (>= :func:`min_steps_per_rev`); default the model's
        ``default_steps_per_rev`` (:data:`DEFAULT_STEPS_PER_REV`, 256, for a Rotor; 128 for a
        Jeffcott rotor), or the model's minimum if that is larger.
    solver : {"fast", "reference"}
        Compiled solver, or the plain-numpy textbook one (same result, ~50x slower); the keys
        of :data:`SOLVERS`.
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
        Newmark parameters, ``beta`` in (0, 1/2], ``gamma`` in [1/2, 1] (default
        :data:`DEFAULT_BETA`, :data:`DEFAULT_GAMMA`: average acceleration).
    maneuver_on_shaft : bool
        Apply the maneuver terms to the shaft too (default off, as the paper; level turns only).
    maneuver : rotorlab.Maneuver, optional
        Any base motion (:mod:`rotorlab.maneuvers`) in place of ``H``/``yaw_rate``;
        ``H=h`` is shorthand for ``maneuver=rl.maneuvers.load_case(h)``, the level turn
        at the default yaw rate. A time-varying one (``ramp_time > 0``) runs revolution by
        revolution with the rates and Euler terms of each revolution's midpoint held over it
        (:func:`rotorlab.transient.simulate_transient`).
    cage : {"running", "frozen"}
        The balls roll at the cage speed (default, :data:`DEFAULT_CAGE`), or stay at their angles
        of ``t = 0`` (no varying compliance).
    cache : bool
        Keep the response in rotorlab's on-disk cache (:mod:`rotorlab.cache`, namespace
        ``"simulate"``) and return it from there when the same run (the resolved operating
        point, ``revolutions``, ``discard``, ``initial_state``, ``record``, ``decimate``) with
        the same code was made before: the same arrays, bit for bit (``wall_time`` is the
        stored run's). Default off.

    Returns
    -------
    TimeResponse
        With ``operating_point`` the point of the run.

    Raises
    ------
    ValueError
        For inputs out of range (each message names the parameter and its range).
    ValueError
        When a displacement exceeds the race gap (the model's ``check_displacement``;
        checked at the start and between chunks of the run; the message names the driving load).
    ConvergenceError
        When a Newton iteration fails (with the step, time and residual, and the
        ``steps_per_rev`` to try).
    """
    point = resolve(rotor, speed, H=H, yaw_rate=yaw_rate, maneuver=maneuver, steps_per_rev=steps_per_rev,
                    solver=solver, beta=beta, gamma=gamma, maneuver_on_shaft=maneuver_on_shaft, cage=cage)

    def run():
        if not point.maneuver.is_steady:
            return simulate_transient(point, revolutions=revolutions, discard=discard, initial_state=initial_state,
                                      record=record, decimate=decimate)
        return simulate_at(point, revolutions=revolutions, discard=discard, initial_state=initial_state, record=record,
                           decimate=decimate)

    if not cache:
        return run()
    return _cached_response(point, run, revolutions=revolutions, discard=discard, initial_state=initial_state,
                           record=record, decimate=decimate)


#: The arrays of a cached :class:`TimeResponse` and their number of dimensions.
_RESPONSE_ARRAYS = {"t": 1, "dof_indices": 1, "q_record": 2, "v_record": 2, "q_per_rev": 2, "v_per_rev": 2,
                    "final_q": 1, "final_v": 1, "final_cage": 1}


def _cached_response(point, run, **inputs) -> TimeResponse:
    """The :class:`TimeResponse` of ``run()`` (a run at ``point``), through the on-disk cache.

    ``inputs`` are the run's other arguments (``revolutions``, ``discard``, ``initial_state``,
    ``record``, ``decimate``); with ``point`` they make the key. The response is stored as its
    arrays (``t``, the records, the final state) and plain metadata, no pickle.
    """
    expect = {name: (None,) * ndim for name, ndim in _RESPONSE_ARRAYS.items()}
    expect["final_q"] = expect["final_v"] = (point.rotor.n_dof,)

    def compute():
        resp = run()
        fs = resp.final_state
        arrays = {"t": resp.t, "dof_indices": resp.dof_indices, "q_record": resp.q_record,
                  "v_record": resp.v_record, "q_per_rev": resp.q_per_rev, "v_per_rev": resp.v_per_rev,
                  "final_q": fs.q, "final_v": fs.v, "final_cage": np.atleast_1d(np.asarray(fs.cage_angle, float))}
        meta = {"revolutions": resp.revolutions, "discard": resp.discard, "decimate": resp.decimate,
                "parts": list(resp.parts), "cage_scalar": bool(np.ndim(fs.cage_angle) == 0),
                "n_newton_max": int(resp.n_newton_max), "n_newton_mean": float(resp.n_newton_mean),
                "wall_time": float(resp.wall_time)}
        return arrays, meta

    a, m = cached("simulate", {"point": point, **inputs}, compute, expect=expect, meta=True)
    cage = float(a["final_cage"][0]) if m["cage_scalar"] else tuple(float(c) for c in a["final_cage"])
    return TimeResponse(t=a["t"], operating_point=point, revolutions=m["revolutions"], discard=m["discard"],
                        decimate=m["decimate"], parts=list(m["parts"]), dof_indices=a["dof_indices"],
                        q_record=a["q_record"], v_record=a["v_record"], q_per_rev=a["q_per_rev"],
                        v_per_rev=a["v_per_rev"], final_state=State(a["final_q"], a["final_v"], cage),
                        n_newton_max=m["n_newton_max"], n_newton_mean=m["n_newton_mean"], wall_time=m["wall_time"])
