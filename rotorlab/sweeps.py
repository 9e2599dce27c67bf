"""Bifurcation sweeps: continuation over a parameter, in parallel chunks, cached, with progress.

:func:`bifurcation` runs :func:`rotorlab.simulate` at each value of a parameter
("speed", "H", or anything :meth:`rotorlab.Rotor.with_parameter` accepts) and keeps,
per value, the Poincare points of the chosen parts and directions, their
spectra on the order axis, the orbit radius, and the motion class
(:func:`rotorlab.classify_response`).

**Continuation and chunks.** The values, in sweep order (ascending for
``sweep="up"``, descending for ``"down"``), are cut into consecutive chunks of
``chunk_size`` values. The default size depends on the number of values only:
``ceil(n / ceil(n / 10))``, i.e. chunks of at most 10. Within a chunk each value
starts from the previous value's ``final_state``; the first value of a chunk
starts from the static equilibrium. A chunk is therefore a pure function of its
inputs, whichever process runs it: ``n_jobs`` only decides how many chunks run at
once, and the result is bitwise identical for any ``n_jobs`` (the tests check
1 against 2). Restarting at chunk boundaries may pick another of two
coexisting attractors; use ``chunk_size=len(values)`` for one unbroken
continuation, and ``sweep="both"`` to see hysteresis.

**Classification.** Each value is classified from its once-per-revolution
samples (:func:`rotorlab.classify_response`). ``lyapunov=True`` adds the largest
Lyapunov exponent for the values that are neither periodic nor a VC torus; it
settles verdicts that 100 samples of a 56-dimensional state cannot, at roughly
twice the cost of those values. A value whose verdict says it is still settling
(``MotionClass.transient``: a decaying free line, a drifting exponent, motion locked
to its forcing that is not yet periodic or a VC torus) runs on from where it is, in
steps of ``revolutions``, up to ``max_extension`` extra revolutions
(:data:`MAX_EXTENSION`); :meth:`Bifurcation.settling_counts` and the region tables say
how many values needed it and how many ended ``"unsettled"``.

**Cache.** Each chunk is one cache entry (:mod:`rotorlab.cache`), keyed by the
rotor, the chunk's values and every other setting. A rerun loads finished chunks;
a sweep that was interrupted resumes with the chunks it had not finished.

**Parallel back ends.** Chunks are distributed by joblib. To run on a Dask
cluster, use joblib's dask back end around the call::

    from dask.distributed import Client
    import joblib
    client = Client("tcp://scheduler:8786")      # or Client(processes=False) locally
    with joblib.parallel_config(backend="dask"):
        bif = rl.bifurcation(rotor, "speed", speeds, H=0.4)

**Progress.** A tqdm bar (``tqdm.auto``: a widget in Jupyter, text elsewhere)
counts values as chunks finish; ``progress=False`` or ``TQDM_DISABLE=1`` hides it.

Examples
--------
>>> import numpy as np, rotorlab as rl
>>> bif = rl.bifurcation(rl.paper_rotor("table1", eccentricity=2e-5), "speed", [400.0, 600.0],
...                      revolutions=100, discard=60, cache=False, progress=False, n_jobs=1)
>>> [m.label for m in bif.motion]
['period-1', 'period-1']
"""
from __future__ import annotations

import importlib
import math
import os
import sys
import time
import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from . import _checks
from .cache import Cache, CacheWarning, store_for
from .classify import MIN_SAMPLES, Motion, MotionClass
from ._errors import ConvergenceError, keyword_options
from .maneuvers import DEFAULT_YAW_RATE, Maneuver, level_turn, pull_up, roll
from .operating_point import (DEFAULT_BETA, DEFAULT_GAMMA, DEFAULT_SOLVER, DEFAULT_STEPS_PER_REV,
                              OperatingPoint)
from .classify_rotor import classify_response, orbit_radius
from .regions import Region, RegionTable
from .spectrum import Cascade, Spectrum, spectrum


#: Default cap on the extra revolutions of a value that has not settled (:func:`bifurcation`):
#: six more runs of the default 300 revolutions. On the paper's rotor (clearance 5 um, H = 0)
#: the free mode near 0.08 f_r decays at about 0.006 per revolution, and at 2350 and 2450 rad/s
#: the response passes the VC-torus test 1200-1500 revolutions after the default record.
MAX_EXTENSION = 1800


# ------------------------------------------------------------------ the points of a sweep
#: Sweep parameters that are rates of a maneuver, and the maneuver each belongs to.
RATE_PARAMETERS = {"yaw_rate": "level_turn", "pitch_rate": "pull_up", "roll_rate": "roll"}
#: Sweep parameters that change the load case, not the rotor.
LOAD_CASE_PARAMETERS = ("speed", "H") + tuple(RATE_PARAMETERS)
#: Maneuvers a sweep can run (``maneuver=`` of :func:`rotorlab.bifurcation`).
SWEEP_MANEUVERS = ("level_turn", "pull_up", "roll")
_SWEEP_DEFAULTS = dict(H=0.0, speed=None, steps_per_rev=DEFAULT_STEPS_PER_REV, solver=DEFAULT_SOLVER,
                       maneuver="level_turn", rate=None, beta=DEFAULT_BETA, gamma=DEFAULT_GAMMA,
                       maneuver_on_shaft=False)


def sweep_maneuver(kind: str, H: float, rate: float, gravity: float) -> Maneuver:
    """The :class:`rotorlab.Maneuver` of a sweep value: a level turn or pull-up of load factor ``H``
    at ``rate`` (default :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`), or a roll at ``rate``.

    Examples
    --------
    >>> sweep_maneuver("pull_up", 1.0, None, 9.8).angular_velocity
    (-0.05, 0.0, 0.0)
    """
    if kind == "roll":
        if H != 0.0:
            raise ValueError(f"H must be 0 with maneuver='roll' (a roll about the shaft carries no load "
                             f"factor), got {H!r}")
        if rate is None:
            raise ValueError("rate (the roll rate, rad/s) is required with maneuver='roll'")
        return roll(rate)
    return (pull_up if kind == "pull_up" else level_turn)(H, DEFAULT_YAW_RATE if rate is None else rate,
                                                         gravity=gravity)


def sweep_point(base: OperatingPoint, parameter: str, value, maneuver="level_turn", H=0.0, rate=None):
    """The :class:`OperatingPoint` of one value of a sweep.

    ``base`` holds the rotor, the fixed speed (any, for a speed sweep) and the integration
    settings; the swept ``parameter`` takes ``value``; the load case is ``maneuver`` at
    ``H`` and ``rate`` unless one of them is swept, or ``base.maneuver`` with ``maneuver=None``
    (then ``parameter`` must be ``"speed"`` or a rotor parameter).

    Examples
    --------
    >>> import rotorlab as rl
    >>> base = OperatingPoint(rl.paper_rotor("table3"), 1000.0)
    >>> sweep_point(base, "roll_rate", 2.0, maneuver="roll").maneuver.angular_velocity
    (0.0, 0.0, 2.0)
    >>> sweep_point(base, "clearance", 1e-5, H=1.0).rotor.ball_bearings[0].clearance
    1e-05
    """
    load_case = parameter in LOAD_CASE_PARAMETERS
    rotor = base.rotor if load_case else base.rotor.with_parameter(parameter, value)
    if maneuver is None:
        if load_case and parameter != "speed":
            raise ValueError(f"sweeping {parameter!r} needs the maneuver's kind (maneuver=...), not a fixed maneuver")
        m = base.maneuver
    else:
        m = sweep_maneuver(maneuver, value if parameter == "H" else H,
                           value if parameter in RATE_PARAMETERS else rate, rotor.gravity)
    return replace(base, rotor=rotor, speed=value if parameter == "speed" else base.speed, maneuver=m)


def sweep_points(rotor, parameter: str, values, *, H: float = 0.0, speed: float = None,
                 steps_per_rev: int = DEFAULT_STEPS_PER_REV, solver: str = DEFAULT_SOLVER,
                 beta: float = DEFAULT_BETA, gamma: float = DEFAULT_GAMMA, maneuver: str = "level_turn",
                 rate: float = None, maneuver_on_shaft: bool = False):
    """Check a sweep's parameter, values and load case, and make its points (arguments as
    :func:`rotorlab.bifurcation`'s).

    Every value is checked as the point it will run before any is computed.

    Returns
    -------
    rotor, values, points, load
        The rotor, the values (float array), ``points[value]`` (:class:`OperatingPoint`), and the
        load case and integration settings in words (``H``, ``speed``, ``maneuver``, ``rate``,
        ``steps_per_rev``, ``solver``, ``beta``, ``gamma``, ``maneuver_on_shaft``) for the sweep's record.

    Examples
    --------
    >>> import rotorlab as rl
    >>> _, _, points, load = sweep_points(rl.paper_rotor("table3"), "roll_rate", [1.0, 2.0], speed=1000.0,
    ...                                   maneuver="roll")
    >>> [p.maneuver.angular_velocity[2] for p in points.values()], load["maneuver"]
    ([1.0, 2.0], 'roll')
    """
    given = None
    if isinstance(maneuver, Maneuver):         # a fixed maneuver: the sweep runs the point it makes
        if isinstance(rotor, OperatingPoint):
            raise ValueError("give either an OperatingPoint or maneuver=Maneuver(...), not both")
        if parameter in LOAD_CASE_PARAMETERS and parameter != "speed":
            raise ValueError(f"sweeping {parameter!r} needs the maneuver's kind by name (maneuver= one of "
                             f"{sorted(SWEEP_MANEUVERS)}): a Maneuver fixes its {parameter}")
        if H != _SWEEP_DEFAULTS["H"] or rate is not None:
            raise ValueError("a Maneuver carries its own load factor and rates: give H and rate only with a "
                             f"maneuver's name (one of {sorted(SWEEP_MANEUVERS)})")
        if parameter != "speed" and speed is None:
            raise ValueError(f"speed (rad/s, > 0) is required when sweeping {parameter!r}")
        rotor = OperatingPoint(rotor, 1.0 if parameter == "speed" else speed, maneuver=maneuver,
                               steps_per_rev=steps_per_rev, solver=solver, beta=beta, gamma=gamma,
                               maneuver_on_shaft=maneuver_on_shaft)
        speed, steps_per_rev, solver, beta, gamma, maneuver_on_shaft = (
            _SWEEP_DEFAULTS[k] for k in ("speed", "steps_per_rev", "solver", "beta", "gamma", "maneuver_on_shaft"))
        maneuver = _SWEEP_DEFAULTS["maneuver"]
    if isinstance(rotor, OperatingPoint):      # a whole point: its maneuver and settings, over speed or the rotor
        loose = [k for k, v in dict(H=H, speed=speed, steps_per_rev=steps_per_rev, solver=solver, maneuver=maneuver,
                                    rate=rate, beta=beta, gamma=gamma, maneuver_on_shaft=maneuver_on_shaft).items()
                 if v != _SWEEP_DEFAULTS[k]]
        if loose:
            raise ValueError(f"give either an OperatingPoint or {', '.join(loose)}, not both")
        if parameter in LOAD_CASE_PARAMETERS and parameter != "speed":
            raise ValueError(f"sweeping {parameter!r} needs a rotor and maneuver=... (a point fixes its maneuver)")
        given, rotor = rotor, rotor.rotor
        speed = None if parameter == "speed" else given.speed
    _checks.rotor("rotor", rotor, needs=("with_parameter",), contract=False)
    names = set(LOAD_CASE_PARAMETERS) | set(getattr(rotor, "PARAMETERS", {}))
    _checks.choice("parameter", parameter, names)
    _checks.choice("maneuver", maneuver, set(SWEEP_MANEUVERS))
    if parameter in RATE_PARAMETERS and RATE_PARAMETERS[parameter] != maneuver:
        raise ValueError(f"parameter {parameter!r} needs maneuver={RATE_PARAMETERS[parameter]!r}, got {maneuver!r}")
    if parameter == "H" and maneuver == "roll":
        raise ValueError("parameter 'H' needs maneuver='level_turn' or 'pull_up' (a roll has no load factor)")
    vals = _checks.finite_array("values", values, ndim=1)
    if vals.size == 0 or np.unique(vals).size != vals.size:
        raise ValueError("values must be a non-empty sequence of distinct numbers")
    if parameter == "speed":
        if speed is not None:
            raise ValueError("speed must be None when the swept parameter is 'speed'")
        if np.any(vals <= 0):
            raise ValueError("values of 'speed' must be > 0 rad/s")
    elif speed is None:
        raise ValueError(f"speed (rad/s, > 0) is required when sweeping {parameter!r}")
    else:
        _checks.positive("speed", speed, "rad/s")
    if given is not None:
        base, maneuver, H, rate = given, None, given.H, None
    else:
        base = OperatingPoint(rotor, float(vals[0]) if parameter == "speed" else speed,
                              steps_per_rev=steps_per_rev, solver=solver, beta=beta, gamma=gamma)
        H = 0.0 if parameter == "H" else _checks.plausible("H", H)
        rate = None if rate is None or parameter in RATE_PARAMETERS else _checks.finite("rate", rate)
    points = {}
    for v in vals.tolist():
        try:
            p = sweep_point(base, parameter, v, maneuver, H, rate)
            points[v] = p if given is not None else replace(p, maneuver_on_shaft=maneuver_on_shaft)
        except ValueError as exc:
            raise ValueError(f"values: {parameter} = {v!r} is not allowed: {exc}") from None
    load = dict(H=None if parameter == "H" else H, speed=None if parameter == "speed" else base.speed,
                steps_per_rev=base.steps_per_rev, solver=base.solver, beta=base.beta, gamma=base.gamma,
                maneuver_on_shaft=base.maneuver_on_shaft if given is not None else maneuver_on_shaft,
                maneuver=base.maneuver.kind if given is not None else maneuver, rate=rate)
    return rotor, vals, points, load


def default_chunk_size(n_values: int) -> int:
    """Chunk size used when none is given: at most 10, from the number of values only."""
    n = _checks.integer("n_values", n_values, minimum=1)
    return math.ceil(n / math.ceil(n / 10))


def _simulator():
    """``rotorlab.simulate.simulate``, looked up at call time (tests replace it)."""
    return importlib.import_module("rotorlab.simulate").simulate


def _key(part, direction=None, what="points"):
    return f"{what}__{part}" + (f"__{direction}" if direction else "")


def _verdicts(resp, settings, extension, settling_only):
    """Each recorded part's verdict on ``resp``, ``extension`` revolutions after the value's first run.
    ``settling_only``: another run on may follow, so a verdict already marked transient skips the
    exponent (:func:`rotorlab.classify_response`)."""
    return {p: replace(classify_response(resp, p, settings["directions"], lyapunov=settings["lyapunov"],
                                         settling_only=settling_only), extension=extension)
            for p in settings["parts"]}


def run_chunk(simulate, points, parameter, values, settings) -> tuple:
    """Compute one chunk: continuation over ``values`` (one :class:`rotorlab.OperatingPoint` each)
    from the static equilibrium.

    A value whose verdict is ``transient`` (:func:`rotorlab.classify_response`: still
    settling) for any part runs on from its final state, ``revolutions`` at a time
    (the last ``revolutions - discard`` recorded), while the extra revolutions stay
    within ``settings["max_extension"]``; the kept record and verdict are the last
    ones, with ``extension`` set to the extra revolutions run.

    Returns ``(arrays, motions)``: the arrays to cache (with ``compute_seconds``, the wall time of
    each value's runs and verdicts, extensions included), and per part a list of
    :meth:`MotionClass.to_dict` results.
    """
    parts, directions = settings["parts"], settings["directions"]
    arrays = {"values": np.asarray(values, dtype=float)}
    n_rec = settings["revolutions"] - settings["discard"]      # bins fall on multiples of f_r / n_rec
    orders = np.arange(int(math.floor(settings["max_order"] * n_rec + 1e-9)) + 1) / n_rec
    lists, motions, state = {}, {p: [] for p in parts}, None
    cap = settings.get("max_extension", 0)
    run = dict(revolutions=settings["revolutions"], discard=settings["discard"], record=list(parts))
    seconds = []
    for v, point in zip(values, points):
        tic = time.perf_counter()
        try:
            resp = simulate(point, initial_state=state, **run)
            extension = 0
            while True:
                may_run_on = extension + settings["revolutions"] <= cap
                verdicts = _verdicts(resp, settings, extension, settling_only=may_run_on)
                if not (may_run_on and any(m.transient for m in verdicts.values())):
                    break
                resp = simulate(point, initial_state=resp.final_state, **run)
                extension += settings["revolutions"]
        except (ConvergenceError, ValueError) as exc:     # say which value of the sweep failed
            raise type(exc)(f"at {parameter} = {v!r} of the sweep: {exc}") from None
        state = resp.final_state
        for part in parts:
            for d in directions:
                lists.setdefault(_key(part, d), []).append(resp.poincare(part, (d,))[:, 0])
                s = spectrum(resp, part, d)
                lists.setdefault(_key(part, d, "spectrum"), []).append(np.interp(orders, s.order, s.amplitude))
            lists.setdefault(_key(part, what="radius"), []).append(orbit_radius(resp, part, directions))
            motions[part].append(verdicts[part].to_dict())
        seconds.append(time.perf_counter() - tic)
    arrays.update({k: np.array(v) for k, v in lists.items()})
    arrays["compute_seconds"] = np.array(seconds)
    arrays["orders"] = orders
    return arrays, motions


def _die_with_parent(parent_pid: int):
    """In a loky worker: end this process when the sweep's process dies (Linux ``PR_SET_PDEATHSIG``).

    joblib's loky workers otherwise outlive a killed sweep until their idle timeout
    (minutes). Only a loky worker started by the sweep's process (``parent_pid``) asks;
    the sweep's own process, threads and remote (dask) workers are left alone. A worker
    that finds its parent already gone exits at once.
    """
    global _DEATH_SIGNAL_SET
    import multiprocessing

    if _DEATH_SIGNAL_SET or not sys.platform.startswith("linux") or os.getpid() == parent_pid or \
            not multiprocessing.current_process().name.startswith("LokyProcess"):
        return
    if os.getppid() != parent_pid:                          # the sweep died before this job arrived
        os._exit(1)
    _DEATH_SIGNAL_SET = True
    try:
        import ctypes
        import signal

        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGTERM), 0, 0, 0)   # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        return
    if os.getppid() != parent_pid:                          # it died while we asked
        os._exit(1)


_DEATH_SIGNAL_SET = False


def _run_job(simulate, parameter, settings, job):
    if "parent_pid" in job:
        _die_with_parent(job["parent_pid"])
    return (job["index"],) + run_chunk(simulate, job["points"], parameter, job["values"], settings)


def _run_settings(settings):
    """The settings a chunk reads besides its points (what the points hold is left out of the key)."""
    return {k: settings[k] for k in ("revolutions", "discard", "parts", "directions", "max_order", "lyapunov",
                                     "max_extension")}


def effective_n_jobs(n_jobs: int, n_chunks: int, local: bool = True) -> int:
    """Processes a sweep starts: ``n_jobs`` (-1 = all cores, -2 = all but one ...), capped at the
    number of chunks to compute and, for a ``local`` back end (not a Dask cluster), the cores.

    Examples
    --------
    >>> effective_n_jobs(6, 2) <= 2, effective_n_jobs(-1, 100) == (os.cpu_count() or 1)
    (True, True)
    """
    cores = os.cpu_count() or 1
    n = _checks.integer("n_jobs", n_jobs)
    if n == 0:
        raise ValueError("n_jobs must be a non-zero integer (-1 = all cores)")
    if not local:                          # a cluster: its workers, at most one per chunk
        return min(n, n_chunks) if n > 0 else n
    n = n if n > 0 else max(1, cores + 1 + n)
    return max(1, min(n, cores, n_chunks))


def _local_backend() -> bool:
    """Whether joblib's active back end runs on this machine (loky, processes, threads)."""
    try:
        from joblib.parallel import get_active_backend

        return type(get_active_backend()[0]).__name__ in (
            "LokyBackend", "MultiprocessingBackend", "ThreadingBackend", "SequentialBackend")
    except (ImportError, AttributeError, TypeError):
        return True


def _valid_hit(hit, job, settings) -> bool:
    """A loaded chunk has the arrays and motions this sweep reads (a checksum does not prove that)."""
    arrays, meta = hit
    motions = meta.get("motions") if isinstance(meta, dict) else None
    n = len(job["values"])
    try:
        if not np.array_equal(arrays["values"], np.asarray(job["values"], dtype=float)) or "orders" not in arrays:
            return False
        if np.shape(arrays["compute_seconds"]) != (n,):
            return False
        for part in settings["parts"]:
            if len(motions[part]) != n or len(arrays[_key(part, what="radius")]) != n:
                return False
            for m in motions[part]:
                MotionClass.from_dict(m)
            n_points = settings["revolutions"] - settings["discard"]
            for d in settings["directions"]:
                if np.shape(arrays[_key(part, d)]) != (n, n_points) or \
                        np.shape(arrays[_key(part, d, "spectrum")]) != (n, len(arrays["orders"])):
                    return False
    except (KeyError, TypeError, ValueError):
        return False
    return True


def _results(jobs, args, n_jobs):
    """Yield ``(index, arrays, motions)`` as chunks finish (in this process if one at a time)."""
    if len(jobs) > 1:
        n_jobs = effective_n_jobs(n_jobs, len(jobs), _local_backend())
    if n_jobs == 1 or len(jobs) <= 1:
        yield from (_run_job(*args, job) for job in jobs)
        return
    import joblib

    try:
        parallel = joblib.Parallel(n_jobs=n_jobs, return_as="generator_unordered", batch_size=1)
    except ValueError:   # a back end without generators
        parallel = joblib.Parallel(n_jobs=n_jobs, batch_size=1)
    me = os.getpid()
    yield from parallel(joblib.delayed(_run_job)(*args, dict(job, parent_pid=me)) for job in jobs)


@keyword_options("rotor", "parameter", "values", example='bifurcation(rotor, "speed", speeds, H=0.4)')
def bifurcation(rotor, parameter: str, values, *, H: float = 0.0, revolutions: int = 300, discard: int = 200,
                steps_per_rev: int = DEFAULT_STEPS_PER_REV, speed: float = None, parts=("disc1",), directions=("x", "y"),
                sweep: str = "up", n_jobs: int = -1, chunk_size: int = None, cache=True, progress=True,
                solver: str = DEFAULT_SOLVER, max_order: float = 5.0, lyapunov: bool = False,
                max_extension: int = MAX_EXTENSION, maneuver: str = "level_turn",
                rate: float = None, beta: float = DEFAULT_BETA, gamma: float = DEFAULT_GAMMA,
                maneuver_on_shaft: bool = False) -> "Bifurcation":
    """Bifurcation sweep over one parameter, with continuation, parallel chunks and a cache.

    Parameters
    ----------
    rotor : Rotor or OperatingPoint
        The rotor; or a whole :class:`rotorlab.OperatingPoint`, whose maneuver, speed and
        integration settings every value keeps (then sweep ``"speed"`` or a rotor
        parameter, and give none of ``H``, ``speed``, ``steps_per_rev``, ``solver``,
        ``beta``, ``gamma``, ``maneuver``, ``rate``, ``maneuver_on_shaft``).
    parameter : str
        ``"speed"`` (rad/s), ``"H"``, a rate of the maneuver
        (:data:`rotorlab.sweeps.RATE_PARAMETERS`:
        ``"yaw_rate"`` with ``maneuver="level_turn"``, ``"pitch_rate"`` with ``"pull_up"``,
        ``"roll_rate"`` with ``"roll"``; rad/s), or a name of
        :attr:`rotorlab.Rotor.PARAMETERS` (``"contact_stiffness"``, ``"clearance"``, ``"n_balls"``, ...).
    values : array_like
        Distinct values of the parameter (any order; they are sorted).
    H : float
        Maneuver load factor (when ``parameter`` is not ``"H"``; 0 for a roll).
    revolutions, discard, steps_per_rev, solver, beta, gamma, maneuver_on_shaft
        Per value, as :func:`rotorlab.simulate`; ``revolutions - discard`` Poincare points.
    speed : float, optional
        Fixed speed, rad/s; required unless ``parameter == "speed"``.
    parts, directions : sequence of str
        What to record; the motion of each part is classified from its ``directions``.
    sweep : {"up", "down", "both"}
        Continuation order. ``"both"`` returns the up sweep with the down sweep in ``.down``.
    n_jobs : int
        Processes (joblib; -1 = all cores), capped at the chunks to compute and the cores
        (:func:`effective_n_jobs`). Does not change the result. Workers end with a killed parent (Linux).
    chunk_size : int, optional
        Values per chunk (default :func:`default_chunk_size`).
    cache : bool, str, Path or Cache
        ``True``: the default directory (``$ROTORLAB_CACHE_DIR`` or ``~/.cache/rotorlab``);
        a path: that directory; ``False``: no cache.
    progress : bool
        Show a progress bar.
    max_order : float
        Spectra are kept up to this order of ``f_r``.
    lyapunov : bool
        Settle non-periodic verdicts with the largest Lyapunov exponent (see
        :func:`rotorlab.classify_response`; roughly doubles the cost of those values).
    max_extension : int
        Cap on the extra revolutions a value may run when its verdict says it is still
        settling (``MotionClass.transient``), in steps of ``revolutions`` (>= 0; default
        :data:`MAX_EXTENSION`; 0 turns the extension off). A value still unsettled at
        the cap keeps its last verdict, typically ``"unsettled"``.
    maneuver : {"level_turn", "pull_up", "roll"} or Maneuver
        The load case (:mod:`rotorlab.maneuvers`); the level turn at the default yaw rate
        is what ``H`` has always meant. A :class:`rotorlab.Maneuver` fixes the load case
        whole (then give neither ``H`` nor ``rate``, and sweep neither).
    rate : float, optional
        Yaw rate of the turn or pitch rate of the pull-up, rad/s (default
        :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`), or the roll rate (required for a roll),
        unless it is the swept parameter.

    Returns
    -------
    Bifurcation
        Its ``points_at`` (one :class:`rotorlab.OperatingPoint` per value, ascending) say
        exactly what each value ran.
    """
    rotor, vals, points, load = sweep_points(
        rotor, parameter, values, H=H, speed=speed, steps_per_rev=steps_per_rev, solver=solver, beta=beta,
        gamma=gamma, maneuver=maneuver, rate=rate, maneuver_on_shaft=maneuver_on_shaft)
    settings = dict(
        **load, revolutions=_checks.integer("revolutions", revolutions, minimum=2),
        parts=[str(p) for p in parts], directions=[str(d) for d in directions],
        max_order=_checks.positive("max_order", max_order),
        lyapunov=_checks.flag("lyapunov", lyapunov),
        max_extension=_checks.integer("max_extension", max_extension, minimum=0))
    progress = _checks.flag("progress", progress)
    settings["discard"] = _checks.integer("discard", discard, minimum=0)
    if settings["discard"] > settings["revolutions"] - MIN_SAMPLES:
        raise ValueError(f"discard must leave at least {MIN_SAMPLES} Poincare points: 0 <= discard <= revolutions - "
                         f"{MIN_SAMPLES} (= {settings['revolutions'] - MIN_SAMPLES}), got {discard!r}")
    if not settings["parts"] or not settings["directions"]:
        raise ValueError("parts and directions must each name at least one entry")
    if getattr(rotor, "dofs", None) is not None:
        for p in settings["parts"]:
            for d in settings["directions"]:
                rotor.dofs.index(p, d)
    _checks.choice("sweep", sweep, {"up", "down", "both"})
    effective_n_jobs(n_jobs, 1)                  # checks n_jobs
    chunk_size = default_chunk_size(vals.size) if chunk_size is None else \
        _checks.integer("chunk_size", chunk_size, minimum=1)
    store = store_for(cache)

    simulate = _simulator()
    directions_run = ["up", "down"] if sweep == "both" else [sweep]
    jobs = []
    for way in directions_run:
        ordered = np.sort(vals) if way == "up" else np.sort(vals)[::-1]
        for start in range(0, ordered.size, chunk_size):
            chunk = ordered[start:start + chunk_size]
            # the key: every point the chunk runs (rotor, speed, maneuver, integration settings), and the rest
            inputs = {"simulate": simulate, "points": [points[v] for v in chunk.tolist()], "parameter": parameter,
                      "values": chunk.tolist(), "settings": _run_settings(settings)}
            jobs.append({"index": len(jobs), "way": way, "values": chunk.tolist(), "points": inputs["points"],
                         "inputs": inputs,
                         "key": store.key(inputs) if store else None})

    tic = time.perf_counter()
    done, pending = {}, []
    for job in jobs:
        hit = store.load(job["key"]) if store else None
        if hit is not None and not _valid_hit(hit, job, settings):
            warnings.warn(f"cache entry {job['key'][:12]} in {store.directory} does not hold this chunk's "
                          "arrays and motions; recomputing", CacheWarning)
            hit = None
        if hit is None:
            pending.append(job)
        else:
            done[job["index"]] = (hit[0], hit[1]["motions"])
    from tqdm.auto import tqdm

    label = f"{parameter} sweep" + (f" ({sweep})" if sweep != "up" else "")
    with tqdm(total=sum(len(j["values"]) for j in jobs), desc=label, unit="value", disable=not progress) as bar:
        bar.update(sum(len(jobs[i]["values"]) for i in done))
        for index, arrays, motions in _results(pending, (simulate, parameter, settings), n_jobs):
            done[index] = (arrays, motions)
            if store:
                try:
                    store.save(jobs[index]["key"], arrays, {"motions": motions}, inputs=jobs[index]["inputs"])
                except OSError as exc:        # a read-only or full disk must not lose the sweep
                    warnings.warn(f"could not write the cache in {store.directory}: {exc}", CacheWarning)
            bar.update(len(jobs[index]["values"]))
    wall = time.perf_counter() - tic

    results = {}
    for way in directions_run:
        mine = [j["index"] for j in jobs if j["way"] == way]
        results[way] = Bifurcation._assemble(parameter, way, [done[i] for i in mine], settings, wall,
                                             n_computed=sum(1 for j in pending if j["way"] == way),
                                             n_chunks=len(mine))
        results[way].points_at = [points[v] for v in results[way].values.tolist()]
    bif = results[directions_run[0]]
    if sweep == "both":
        bif.down = results["down"]
    return bif

@dataclass
class Bifurcation:
    """Result of :func:`bifurcation`, values in ascending order whatever the sweep direction.

    Attributes
    ----------
    parameter : str
    values : ndarray, shape (n,)
    points : dict
        ``points[part][direction]``: Poincare points, shape ``(n, revolutions - discard)``.
    motions : dict
        ``motions[part]``: one :class:`MotionClass` per value.
    orders : ndarray
        Order axis of the spectra (multiples of ``f_r``).
    spectra : dict
        ``spectra[part][direction]``: amplitudes, shape ``(n, len(orders))``.
    radius : dict
        ``radius[part]``: orbit radius per value, m.
    sweep : str
        ``"up"`` or ``"down"``.
    settings : dict
        Every setting of the sweep.
    wall_time : float
        Seconds for the whole call (cached chunks included).
    compute_seconds : ndarray, shape (n,)
        Wall time of each value's runs and verdicts when it was computed (on one core, read
        back from the cache on a later call): the cold cost of the sweep, whatever the cache held.
    n_computed, n_chunks : int
        Chunks computed in this call, and in all.
    down : Bifurcation or None
        The down sweep, for ``sweep="both"``.
    points_at : list of OperatingPoint
        The operating point of each value (in the order of ``values``).
    """

    parameter: str
    values: np.ndarray
    points: dict
    motions: dict
    orders: np.ndarray
    spectra: dict
    radius: dict
    sweep: str
    settings: dict
    wall_time: float = 0.0
    compute_seconds: np.ndarray = None
    n_computed: int = 0
    n_chunks: int = 0
    down: "Bifurcation" = field(default=None, repr=False)
    points_at: list = field(default=None, repr=False)

    @classmethod
    def _assemble(cls, parameter, way, chunks, settings, wall, n_computed, n_chunks):
        parts, directions = settings["parts"], settings["directions"]
        values = np.concatenate([a["values"] for a, _ in chunks])
        order = np.argsort(values, kind="stable")

        def stack(name):
            return np.concatenate([a[name] for a, _ in chunks])[order]

        motions = {p: [MotionClass.from_dict(m) for _, ms in chunks for m in ms[p]] for p in parts}
        return cls(parameter, values[order],
                   {p: {d: stack(_key(p, d)) for d in directions} for p in parts},
                   {p: [motions[p][i] for i in order] for p in parts}, chunks[0][0]["orders"],
                   {p: {d: stack(_key(p, d, "spectrum")) for d in directions} for p in parts},
                   {p: stack(_key(p, what="radius")) for p in parts}, way, dict(settings), wall,
                   stack("compute_seconds"), n_computed, n_chunks)

    @property
    def parts(self) -> list:
        return list(self.settings["parts"])

    @property
    def directions(self) -> list:
        return list(self.settings["directions"])

    @property
    def motion(self) -> list:
        """Motion class per value, for the first part."""
        return self.motions[self.parts[0]]

    @property
    def up(self) -> "Bifurcation":
        return self

    def labels(self, part: str = None) -> list:
        """Motion label per value (``"period-1"``, ``"quasi-periodic"`` ...)."""
        return [m.label for m in self.motions[self._part(part)]]

    def settling_counts(self, part: str = None) -> dict:
        """How many values ran longer than ``revolutions`` (``"extended"``), and how many ended
        ``"unsettled"`` (``"unsettled"``), of ``"values"``, for ``part`` (default the first)."""
        ms = self.motions[self._part(part)]
        return {"values": len(ms), "extended": sum(1 for m in ms if m.extension > 0),
                "unsettled": sum(1 for m in ms if m.kind == Motion.UNSETTLED),
                "max_extension": int(self.settings.get("max_extension", 0))}

    def _part(self, part):
        return self.parts[0] if part is None else _checks.choice("part", part, set(self.parts))

    def _direction(self, direction):
        return self.directions[0] if direction is None else _checks.choice("direction", direction,
                                                                            set(self.directions))

    def spectrum_at(self, index: int, part: str = None, direction: str = None) -> Spectrum:
        """Stored spectrum of value ``index`` (frequencies in orders: ``rotation_frequency = 1``)."""
        p, d = self._part(part), self._direction(direction)
        return Spectrum(self.orders, self.spectra[p][d][index], 1.0, f"{p} {d}")

    def cascade(self, part: str = None, direction: str = None) -> Cascade:
        """Spectrum cascade (waterfall data) of the sweep."""
        p, d = self._part(part), self._direction(direction)
        return Cascade(self.parameter, self.values, self.orders, self.spectra[p][d], p, d)

    def regions(self, part: str = None, direction: str = None, threshold: float = 0.05,
                min_share: float = 0.5) -> "RegionTable":
        """Intervals of the parameter per kind of motion, with their frequency content (paper's Tables 4-7).

        Parameters
        ----------
        part, direction : str, optional
            Whose motion and spectrum (default the first ones).
        threshold : float
            Spectral lines below this fraction of the largest line are ignored.
        min_share : float
            A line belongs to an interval's content if it is present at this share of its values.
        """
        p, d = self._part(part), self._direction(direction)
        min_share = _checks.in_range("min_share", min_share, 0.0, 1.0, low_open=True)
        labels = self.labels(p)
        rows, start = [], 0
        for i in range(1, len(labels) + 1):
            if i == len(labels) or labels[i] != labels[start]:
                counts = {}
                for k in range(start, i):
                    for o in {round(pk.order, 2) for pk in self.spectrum_at(k, p, d).peaks(threshold)}:
                        counts[o] = counts.get(o, 0) + 1
                content = tuple(sorted(o for o, c in counts.items() if c >= min_share * (i - start)))
                m = self.motions[p][start]
                rows.append(Region(labels[start], m.kind, m.period, float(self.values[start]),
                                   float(self.values[i - 1]), i - start, content))
                start = i
        return RegionTable(self.parameter, rows, self.sweep, p, d, **self.settling_counts(p))

    def coexistence(self, part: str = None, rtol: float = 0.01) -> list:
        """Values where the up and down sweeps (``sweep="both"``) end on different attractors.

        Different means: another motion label, or orbit radii differing by more than
        ``rtol`` of the larger one.
        """
        if self.down is None:
            raise ValueError("coexistence needs a sweep run with sweep='both'")
        p = self._part(part)
        rtol = _checks.non_negative("rtol", rtol)
        up, down = self.labels(p), self.down.labels(p)
        ru, rd = self.radius[p], self.down.radius[p]
        return [float(v) for v, a, b, x, y in zip(self.values, up, down, ru, rd)
                if a != b or abs(x - y) > rtol * max(x, y)]

    def plot(self, part: str = None, direction: str = None, ax=None, **kw):
        """Bifurcation diagram; see :func:`rotorlab.figures.plotting_nonlinear.plot_bifurcation`."""
        from .figures.plotting_nonlinear import plot_bifurcation

        return plot_bifurcation(self, part=self._part(part), direction=self._direction(direction), ax=ax, **kw)
