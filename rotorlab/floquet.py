"""Periodic orbits by shooting on the Newmark map, their Floquet multipliers, and two Lyapunov exponents.

For equations whose forcing repeats every rotation period ``T = 2 pi / Omega``
(linear rotors, Jeffcott rotors, the paper's rotor with the cage frozen), the
Newmark scheme of :mod:`rotorlab.newmark` with ``steps_per_rev`` steps per
revolution defines the **p-revolution map** ``P: z_0 -> z_{p N}`` on the state
``z = (q, v)``. A period-p orbit is a fixed point ``P(z) = z``, found by Newton's
method (**shooting**) with the Jacobian ``Phi - I``, where ``Phi = dP/dz`` is
the **monodromy matrix**. Its eigenvalues are the **Floquet multipliers**; the
orbit is stable while all lie inside the unit circle, and the way the first one
leaves names the bifurcation (:func:`name_crossing`):

* through ``+1``: a fold (saddle-node) or a symmetry-breaking pitchfork;
* through ``-1``: a period doubling;
* as a complex pair: a Neimark-Sacker bifurcation (a torus is born).

**The linearisation of one Newmark step** (:func:`newmark_tangent`). With
``a_n = M^-1 (f(t_n) + f_c(q_n, t_n) - C v_n - K q_n)`` and ``K_c = -d f_c / d q``::

    da_n  = -M^-1 ((K + K_c(q_n)) dq_n + C dv_n)
    dq~   = dq_n + dt dv_n + dt^2 (1/2 - beta) da_n ,   dv~ = dv_n + dt (1 - gamma) da_n
    K_T(q_{n+1}) dq_{n+1} = (M / (beta dt^2) + gamma C / (beta dt)) dq~ - C dv~
    da_{n+1} = (dq_{n+1} - dq~) / (beta dt^2) ,         dv_{n+1} = dv~ + gamma dt da_{n+1}

which is the derivative of the step that Newton's method in
:func:`rotorlab.newmark.newmark_reference` solves (same tangent ``K_T``).
``Phi`` is the product of these step Jacobians along the orbit; the tests check
it against finite differences of the map. For a linear system with the average
acceleration (``beta = 1/4, gamma = 1/2``) the scheme is the trapezoidal rule,
so each eigenvalue ``lambda`` of the system becomes the multiplier
``((1 + lambda dt / 2) / (1 - lambda dt / 2))^N``, which tends to ``exp(lambda T)``.

**With the varying compliance running** the forcing has two incommensurate
periods (rotation and ball passing) and a response that follows both lies on a
torus, not on a periodic orbit: there is no fixed point to shoot for. There
:func:`lyapunov_exponents` gives the largest Lyapunov exponents of the Newmark
map by the QR method (Benettin et al., 1980): negative for an attracting torus,
positive for chaos.

Examples
--------
>>> import numpy as np
>>> from rotorlab.newmark import oscillator_equations
>>> eom = oscillator_equations(mass=1.0, damping=0.2, stiffness=4.0, force=1.0, frequency=1.0)
>>> orbit = shoot(eom, np.zeros(2), steps_per_rev=200)
>>> orbit.converged, orbit.stable
(True, True)
>>> lam, h = -0.1 + 1j * np.sqrt(4 - 0.01), 2 * np.pi / 200   # eigenvalue of the oscillator, time step
>>> cayley = ((1 + lam * h / 2) / (1 - lam * h / 2)) ** 200
>>> bool(np.min(np.abs(orbit.multipliers - cayley)) < 1e-12)     # the trapezoidal rule, exactly
True
>>> round(float(abs(orbit.leading)), 4), round(float(abs(np.exp(lam * 2 * np.pi))), 4)  # exp(lambda T), to O(dt^2)
(0.5338, 0.5335)
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

from . import _checks
from .cache import cached
from ._errors import ConvergenceError
from .loads import EquationsOfMotion
from ._checks import check_newmark_parameters
from .newmark import RecordPlan, newmark_reference
from .newmark_fast import newmark_fast
from .operating_point import DEFAULT_BETA, DEFAULT_GAMMA, DEFAULT_SOLVER, DEFAULT_STEPS_PER_REV, SOLVER_NAMES

#: A multiplier counts as on the unit circle within this distance (for naming only).
UNIT_CIRCLE_TOL = 1e-6


# ------------------------------------------------------------------ models
@dataclass(frozen=True)
class CubicSpringEquations(EquationsOfMotion):
    """``M a + C v + K q + k_3 q^3 = f(t)``: a Duffing oscillator (or one per DOF) for the Newmark solvers.

    The cubic spring enters as the "contact" force ``-k_3 q^3`` with tangent ``3 k_3 q^2``;
    only :func:`rotorlab.newmark.newmark_reference` integrates it (the fast solver knows ball bearings only).
    """

    cubic_stiffness: float = 0.0

    def contact(self, q, t, cage_angle=0.0):
        return -self.cubic_stiffness * q**3, np.diag(3.0 * self.cubic_stiffness * q**2)



def _equations(eom):
    """``eom`` if it is an :class:`rotorlab.EquationsOfMotion`; a ``ValueError`` that says how to get one."""
    if not isinstance(eom, EquationsOfMotion):
        raise ValueError("eom must be a rotorlab EquationsOfMotion (model.equations_at(point), "
                         f"rotorlab.equations_of_motion(rotor, speed, cage='frozen')), got {type(eom).__name__}")
    return eom

def duffing_equations(damping: float, stiffness: float, cubic_stiffness: float, force: float,
                      frequency: float, mass: float = 1.0) -> CubicSpringEquations:
    """Duffing's equation ``m x'' + c x' + k x + k_3 x^3 = F cos(w t)`` as equations of motion.

    Examples
    --------
    >>> eom = duffing_equations(0.3, -1.0, 1.0, 0.3, 1.2)
    >>> [float(f) for f in eom.contact(np.array([2.0]), 0.0)[0]]
    [-8.0]
    """
    one = lambda x: np.array([[float(x)]])
    return CubicSpringEquations(
        rotor=None, speed=_checks.positive("frequency", frequency, "rad/s"), H=0.0, yaw_rate=0.0,
        flight_speed=0.0, M=one(_checks.positive("mass", mass, "kg")), C=one(_checks.finite("damping", damping)),
        K=one(_checks.finite("stiffness", stiffness)), f_static=np.zeros(1),
        unbalance_cos=np.array([_checks.finite("force", force)]), unbalance_sin=np.zeros(1), contacts=(),
        cubic_stiffness=_checks.finite("cubic_stiffness", cubic_stiffness))


# ------------------------------------------------------------------ the map and its Jacobian
def newmark_tangent(eom, q_path, dt: float, vectors, cage_angles=0.0, beta: float = DEFAULT_BETA,
                    gamma: float = DEFAULT_GAMMA) -> np.ndarray:
    """Carry tangent vectors ``(dq, dv)`` along a Newmark trajectory: the linearised scheme (reference).

    Parameters
    ----------
    eom : EquationsOfMotion
    q_path : ndarray
        Displacements at ``t = 0, dt, ..., n_steps dt`` of the trajectory, one row per instant.
    dt : float
        Time step, s.
    vectors : ndarray
        Tangent vectors at ``t = 0``, one per column (``dq`` stacked over ``dv``, ``2 n_dof`` rows).
    cage_angles, beta, gamma
        As :func:`rotorlab.newmark.newmark_reference`.

    Returns
    -------
    ndarray
        The vectors at ``t = n_steps dt``; with ``vectors = I`` this is the Jacobian of the map.
    """
    _equations(eom)
    beta, gamma = check_newmark_parameters(beta, gamma)
    M, C, K = eom.M, eom.C, eom.K
    n = eom.n_dof
    dt = _checks.positive("dt", dt, "s")
    q_path = _checks.finite_array("q_path", q_path, ndim=2)
    if q_path.shape[1] != n or q_path.shape[0] < 1:
        raise ValueError(f"q_path must have one row per instant and n_dof = {n} columns, got shape {q_path.shape}")
    X = _checks.finite_array("vectors", vectors)
    if X.shape[0] != 2 * n or X.ndim > 2:
        raise ValueError(f"vectors must have 2 n_dof = {2 * n} rows (one vector per column), got shape {X.shape}")
    X = X.reshape(2 * n, -1)
    _checks.angles("cage_angles", cage_angles, len(eom.contacts))
    dq, dv = X[:n].copy(), X[n:].copy()
    M_inv = np.linalg.inv(M)
    lead = M / (beta * dt**2) + gamma / (beta * dt) * C
    K_c = eom.contact(q_path[0], 0.0, cage_angles)[1]
    da = -M_inv @ ((K + K_c) @ dq + C @ dv)
    for k in range(len(q_path) - 1):
        t = (k + 1) * dt
        dq_pred = dq + dt * dv + dt**2 * (0.5 - beta) * da
        dv_pred = dv + dt * (1.0 - gamma) * da
        K_c = eom.contact(q_path[k + 1], t, cage_angles)[1]
        dq = np.linalg.solve(lead + K + K_c, lead @ dq_pred - C @ dv_pred)
        da = (dq - dq_pred) / (beta * dt**2)
        dv = dv_pred + gamma * dt * da
    return np.vstack([dq, dv])


def _integrate(eom, z, n_steps, dt, steps_per_rev, cage_angles, beta, gamma, solver, record):
    n = eom.n_dof
    plan = RecordPlan(n_steps=n_steps, start=0 if record else n_steps, decimate=1,
                      steps_per_rev=steps_per_rev, first_rev=n_steps // steps_per_rev + 1)
    compiled = solver == "fast" and type(eom).contact is EquationsOfMotion.contact   # ball bearings only
    run = newmark_fast if compiled else newmark_reference
    out = run(eom, z[:n], z[n:], cage_angles, dt, plan, beta, gamma)
    z_end = np.concatenate([out.q, out.v])
    if not record:
        return z_end, None
    return z_end, np.vstack([out.q_record, out.q[None, :]])


def period_map(eom, z, periods: int = 1, steps_per_rev: int = DEFAULT_STEPS_PER_REV, cage_angles=0.0,
               jacobian: bool = True, beta: float = DEFAULT_BETA, gamma: float = DEFAULT_GAMMA,
               solver: str = DEFAULT_SOLVER, cache: bool = False):
    """The p-revolution Newmark map ``z -> P(z)`` and, if asked, its Jacobian ``Phi`` (the monodromy matrix).

    Parameters
    ----------
    eom : EquationsOfMotion
        Forcing periodic in ``T = 2 pi / eom.speed`` (for ball bearings, the equations with
        ``cage="frozen"`` of :func:`rotorlab.equations_of_motion`).
    z : array_like
        ``(q, v)`` at ``t = 0`` (``2 n_dof`` entries).
    periods : int
        ``p``: revolutions of the map (>= 1).
    steps_per_rev : int
        Newmark steps per revolution (>= 8).
    cage_angles : float or array_like
        Angle of ball 1 of each bearing (held, with a frozen cage).
    jacobian : bool
        Also return ``Phi`` (``None`` otherwise).
    solver : {"fast", "reference"}
        Integrator of the trajectory (the fast one for ball-bearing rotors; other
        nonlinear forces always use the reference one). The tangent is always
        :func:`newmark_tangent`.
    cache : bool
        Keep the result in rotorlab's on-disk cache (:mod:`rotorlab.cache`, namespace
        ``"floquet"``), keyed by the equations, ``z`` and the settings. Default off.

    Returns
    -------
    (ndarray, ndarray or None)

    Examples
    --------
    >>> from rotorlab.newmark import oscillator_equations
    >>> eom = oscillator_equations(mass=1.0, damping=0.0, stiffness=4.0, frequency=2.0)
    >>> z, Phi = period_map(eom, [1.0, 0.0], steps_per_rev=400)
    >>> np.round(z, 2).tolist(), np.round(np.abs(np.linalg.eigvals(Phi)), 12).tolist()   # undamped: |mu| = 1
    ([1.0, 0.0], [1.0, 1.0])
    """
    _equations(eom)
    if eom.speed <= 0:
        raise ValueError(f"eom.speed must be > 0 rad/s (the forcing period is 2 pi / speed), got {eom.speed!r}")
    periods = _checks.integer("periods", periods, minimum=1)
    steps_per_rev = _checks.integer("steps_per_rev", steps_per_rev, minimum=8)
    _checks.choice("solver", solver, SOLVER_NAMES)
    beta, gamma = check_newmark_parameters(beta, gamma)
    z = _checks.finite_array("z", z, ndim=1)
    if z.shape != (2 * eom.n_dof,):
        raise ValueError(f"z must hold 2 n_dof = {2 * eom.n_dof} entries, got {z.size}")
    _checks.angles("cage_angles", cage_angles, len(eom.contacts))
    jacobian = _checks.flag("jacobian", jacobian)
    cache = _checks.flag("cache", cache)
    dt = 2.0 * math.pi / eom.speed / steps_per_rev
    n_steps = periods * steps_per_rev

    def compute():
        z_end, path = _integrate(eom, z, n_steps, dt, steps_per_rev, cage_angles, beta, gamma, solver, jacobian)
        if not jacobian:
            return {"z": z_end}
        return {"z": z_end, "Phi": newmark_tangent(eom, path, dt, np.eye(z.size), cage_angles, beta, gamma)}

    inputs = {"function": period_map, "eom": eom, "z": z, "periods": periods, "steps_per_rev": steps_per_rev,
              "cage_angles": cage_angles, "jacobian": jacobian, "beta": beta, "gamma": gamma, "solver": solver}
    expect = {"z": z.shape, "Phi": (z.size, z.size)} if jacobian else {"z": z.shape}
    out = cached("floquet", inputs, compute, expect=expect, enabled=cache)
    return out["z"], out.get("Phi")


def monodromy_by_differences(eom, z, step: float, *, scale=None, periods: int = 1,
                             steps_per_rev: int = DEFAULT_STEPS_PER_REV, cage_angles=0.0, cache: bool = False):
    """The monodromy matrix by central differences of the map: the check of :func:`newmark_tangent`.

    Column ``j`` is ``W (P(z + h e_j / W) - P(z - h e_j / W)) / (2 h)``: the derivative of the map in
    the coordinates ``W z`` (``W = scale``; ``(1, ..., 1 / Omega, ...)`` puts displacements and
    velocities in metres alike). It agrees with ``W Phi W^-1`` from :func:`period_map` to
    ``O(h^2)`` until round-off, ``O(eps / h)``, takes over. Each column costs two runs of the
    map (``4 n_dof`` runs in all); with ``cache=True`` the whole matrix is one cache entry.

    Parameters
    ----------
    eom, z, periods, steps_per_rev, cage_angles
        As :func:`period_map`.
    step : float
        ``h``, in the scaled coordinates (m), > 0.
    scale : array_like, optional
        ``W``, one positive entry per state (default all ones).
    cache : bool
        Keep the matrix in rotorlab's cache (namespace ``"floquet"``).

    Returns
    -------
    ndarray, shape (2 n_dof, 2 n_dof)

    Examples
    --------
    >>> eom = duffing_equations(0.3, -1.0, 1.0, 0.2, 1.2)
    >>> z = np.array([0.5, 0.3])
    >>> Phi = period_map(eom, z, steps_per_rev=64)[1]
    >>> bool(np.max(np.abs(monodromy_by_differences(eom, z, 1e-6, steps_per_rev=64) - Phi)) < 1e-8)
    True
    """
    _equations(eom)
    z = _checks.finite_array("z", z, ndim=1)
    if z.shape != (2 * eom.n_dof,):
        raise ValueError(f"z must hold 2 n_dof = {2 * eom.n_dof} entries, got {z.size}")
    step = _checks.positive("step", step, "m")
    W = np.ones(z.size) if scale is None else _checks.finite_array("scale", scale, ndim=1)
    if W.shape != z.shape or np.any(W <= 0):
        raise ValueError(f"scale must hold {z.size} positive entries (one per state), got {W!r}")
    cache = _checks.flag("cache", cache)
    settings = dict(periods=periods, steps_per_rev=steps_per_rev, cage_angles=cage_angles, jacobian=False)

    def compute():
        cols = [W * (period_map(eom, z + step * e / W, **settings)[0]
                     - period_map(eom, z - step * e / W, **settings)[0]) / (2 * step)
                for e in np.eye(z.size)]
        return {"Phi": np.column_stack(cols)}

    inputs = {"function": monodromy_by_differences, "eom": eom, "z": z, "step": step, "scale": W, **settings}
    return cached("floquet", inputs, compute, expect={"Phi": (z.size, z.size)}, enabled=cache)["Phi"]


# ------------------------------------------------------------------ shooting
@dataclass(frozen=True)
class PeriodicOrbit:
    """A fixed point of the p-revolution Newmark map, with its Floquet multipliers.

    Attributes
    ----------
    z : ndarray
        ``(q, v)`` at ``t = 0`` (mod ``p T``).
    periods : int
    multipliers : ndarray of complex
        Eigenvalues of the monodromy matrix, by decreasing modulus.
    monodromy : ndarray
    converged : bool
    iterations : int
    residual : float
        ``|P(z) - z|`` at the end, in the scaled norm (m).
    speed : float
    """

    z: np.ndarray
    periods: int
    multipliers: np.ndarray
    monodromy: np.ndarray
    converged: bool
    iterations: int
    residual: float
    speed: float

    @property
    def stable(self) -> bool:
        """All multipliers strictly inside the unit circle."""
        return bool(np.max(np.abs(self.multipliers)) < 1.0)

    @property
    def leading(self) -> complex:
        """The multiplier of largest modulus."""
        return complex(self.multipliers[0])


def _scaled(z, n, speed):
    """``(q, v / Omega)``: both halves in metres."""
    return np.concatenate([z[:n], z[n:] / speed])


def shoot(eom, z0, periods: int = 1, steps_per_rev: int = DEFAULT_STEPS_PER_REV, cage_angles=0.0,
          tol: float = 1e-10, max_iter: int = 30, beta: float = DEFAULT_BETA, gamma: float = DEFAULT_GAMMA,
          solver: str = DEFAULT_SOLVER, cache: bool = False) -> PeriodicOrbit:
    """Newton's method on ``P(z) - z = 0`` (the p-revolution Newmark map): a periodic orbit and its multipliers.

    Parameters
    ----------
    eom : EquationsOfMotion
        Periodic forcing (see :func:`period_map`).
    z0 : array_like
        Starting guess ``(q, v)``, e.g. the state after a transient run.
    periods, steps_per_rev, cage_angles, beta, gamma, solver
        As :func:`period_map`.
    tol : float
        Stop when the Newton correction of ``(q, v / Omega)`` is below ``tol`` times
        the orbit's size (the largest ``|q|``, at least 1 nm).
    max_iter : int
    cache : bool
        Keep the orbit in rotorlab's on-disk cache (:mod:`rotorlab.cache`, namespace
        ``"floquet"``), keyed by the equations, ``z0`` and the settings. Default off
        (:func:`follow` passes it on).

    Returns
    -------
    PeriodicOrbit
        ``converged`` is False (not an exception) when Newton did not converge, so that a
        continuation can report where it lost the branch.
    """
    _equations(eom)
    tol = _checks.positive("tol", tol)
    max_iter = _checks.integer("max_iter", max_iter, minimum=1)
    if cache:
        return _cached_orbit(eom, z0, periods, steps_per_rev, cage_angles, tol, max_iter, beta, gamma, solver)
    n = eom.n_dof
    z = _checks.finite_array("z0", z0, ndim=1).copy()
    W = np.concatenate([np.ones(n), np.full(n, 1.0 / eom.speed)])   # scaling of the state
    converged, it, res = False, 0, math.inf
    Phi = np.full((2 * n, 2 * n), np.nan)
    for it in range(1, max_iter + 1):
        try:
            z_end, Phi = period_map(eom, z, periods, steps_per_rev, cage_angles, True, beta, gamma, solver)
        except ConvergenceError:
            break
        g = z_end - z
        res = float(np.max(np.abs(W * g)))
        dz = np.linalg.solve(Phi - np.eye(2 * n), -g)
        z = z + dz
        size = max(float(np.max(np.abs(z[:n]))), 1e-9)
        if float(np.max(np.abs(W * dz))) <= tol * size:
            converged = True
            break
    if converged:      # the multipliers at the converged orbit
        z_end, Phi = period_map(eom, z, periods, steps_per_rev, cage_angles, True, beta, gamma, solver)
        res = float(np.max(np.abs(W * (z_end - z))))
    mu = np.linalg.eigvals(Phi) if np.all(np.isfinite(Phi)) else np.full(2 * n, np.nan + 0j)
    mu = mu[np.argsort(-np.abs(mu))]
    return PeriodicOrbit(z=z, periods=periods, multipliers=mu, monodromy=Phi, converged=converged,
                         iterations=it, residual=res, speed=float(eom.speed))


def _cached_orbit(eom, z0, periods, steps_per_rev, cage_angles, tol, max_iter, beta, gamma, solver):
    """:func:`shoot` through the cache: the orbit kept as its arrays and plain numbers."""
    z0 = _checks.finite_array("z0", z0, ndim=1)
    args = (periods, steps_per_rev, cage_angles, tol, max_iter, beta, gamma, solver)

    def compute():
        o = shoot(eom, z0, *args)
        return {"z": o.z, "multipliers": o.multipliers, "monodromy": o.monodromy,
                "converged": np.bool_(o.converged), "iterations": np.int64(o.iterations),
                "residual": np.float64(o.residual), "periods": np.int64(o.periods), "speed": np.float64(o.speed)}

    inputs = {"function": shoot, "eom": eom, "z0": z0, "periods": periods, "steps_per_rev": steps_per_rev,
              "cage_angles": cage_angles, "tol": tol, "max_iter": max_iter, "beta": beta, "gamma": gamma,
              "solver": solver}
    m = z0.size
    a = cached("floquet", inputs, compute, expect={"z": (m,), "multipliers": (m,), "monodromy": (m, m),
                                                   "converged": (), "iterations": (), "residual": (),
                                                   "periods": (), "speed": ()})
    return PeriodicOrbit(z=a["z"], periods=int(a["periods"]), multipliers=a["multipliers"], monodromy=a["monodromy"],
                         converged=bool(a["converged"]), iterations=int(a["iterations"]),
                         residual=float(a["residual"]), speed=float(a["speed"]))


def name_crossing(multiplier) -> str:
    """What it means when ``multiplier`` leaves (or sits on) the unit circle.

    Examples
    --------
    >>> name_crossing(-1.02), name_crossing(1.01), name_crossing(0.3 + 1.0j), name_crossing(0.5)
    ('period doubling', 'fold or symmetry breaking', 'Neimark-Sacker', 'inside the unit circle')
    """
    if isinstance(multiplier, (str, bytes, bool, np.bool_)) or multiplier is None:
        raise ValueError(f"multiplier must be a (complex) number, got {multiplier!r}")
    try:
        mu = complex(multiplier)
    except (TypeError, ValueError):
        raise ValueError(f"multiplier must be a (complex) number, got {multiplier!r}") from None
    if not (math.isfinite(mu.real) and math.isfinite(mu.imag)):
        raise ValueError(f"multiplier must be finite (a failed orbit has no multiplier), got {multiplier!r}")
    if abs(mu) < 1.0 - UNIT_CIRCLE_TOL:
        return "inside the unit circle"
    if abs(mu.imag) > UNIT_CIRCLE_TOL * max(abs(mu), 1.0):
        return "Neimark-Sacker"
    return "period doubling" if mu.real < 0 else "fold or symmetry breaking"


@dataclass(frozen=True)
class Continuation:
    """Periodic orbits followed over a parameter (:func:`follow`)."""

    values: np.ndarray
    orbits: list

    @property
    def leading(self) -> np.ndarray:
        """Leading multiplier at each value (complex; NaN where Newton failed)."""
        return np.array([o.leading if o.converged else complex(np.nan, np.nan) for o in self.orbits])

    @property
    def multipliers(self) -> np.ndarray:
        """All multipliers, one row per value."""
        return np.array([o.multipliers for o in self.orbits])

    def first_crossing(self):
        """``(value, name)`` where the leading multiplier first leaves the unit circle, or ``None``.

        The value is interpolated linearly in ``|mu| - 1`` between the two orbits that bracket it;
        the name is :func:`name_crossing` of the first multiplier outside.
        """
        r = np.abs(self.leading) - 1.0
        for k in range(1, len(r)):
            if r[k - 1] < 0.0 <= r[k]:
                v0, v1 = self.values[k - 1], self.values[k]
                value = v0 + (v1 - v0) * (-r[k - 1]) / (r[k] - r[k - 1])
                return float(value), name_crossing(self.leading[k])
        return None


def follow(make_equations, values, z0, periods: int = 1, steps_per_rev: int = DEFAULT_STEPS_PER_REV, cage_angles=0.0,
           **shoot_kw) -> Continuation:
    """Natural-parameter continuation: shoot at each value, starting from the orbit at the previous one.

    The branch is followed whether it is stable or not (Newton does not care), so
    the multipliers can be watched leaving the unit circle.

    Parameters
    ----------
    make_equations : callable
        ``value -> EquationsOfMotion`` (periodic forcing).
    values : array_like
        The parameter values, in the order to follow.
    z0 : array_like
        Guess at the first value.

    Examples
    --------
    >>> from rotorlab.newmark import oscillator_equations
    >>> make = lambda w: oscillator_equations(1.0, 0.1, 1.0, force=1.0, frequency=w)
    >>> branch = follow(make, [0.5, 0.8, 1.2], np.zeros(2), steps_per_rev=64)
    >>> all(o.converged and o.stable for o in branch.orbits), branch.first_crossing()
    (True, None)
    """
    if not callable(make_equations):
        raise ValueError("make_equations must be a callable value -> EquationsOfMotion")
    values = _checks.finite_array("values", values, ndim=1)
    if values.size == 0:
        raise ValueError("values must hold at least one parameter value to follow, got none")
    z = _checks.finite_array("z0", z0, ndim=1)
    orbits = []
    for value in values:
        orbit = shoot(make_equations(float(value)), z, periods, steps_per_rev, cage_angles, **shoot_kw)
        orbits.append(orbit)
        if orbit.converged:
            z = orbit.z
    return Continuation(values, orbits)


#: What :func:`locate_crossing` looks for: a real multiplier through -1, or any through the circle.
CROSSING_KINDS = ("period doubling", "unit circle")


@dataclass(frozen=True)
class Crossing:
    """Where a continued orbit's multiplier crosses the unit circle (:func:`locate_crossing`).

    Attributes
    ----------
    value : float
        The parameter at the crossing.
    z : ndarray
        The state of the last orbit computed, at a parameter within ``xtol`` of ``value``: a
        starting guess for orbits on either side.
    multipliers : ndarray of complex
        That orbit's multipliers.
    """

    value: float
    z: np.ndarray
    multipliers: np.ndarray


def locate_crossing(make_equations, low: float, high: float, z0, *, kind: str = "period doubling",
                    orbit=None, xtol: float = 1e-10, **orbit_kw) -> Crossing:
    """The parameter at which a periodic orbit's multiplier crosses the unit circle, by Brent's method.

    Between ``low`` and ``high`` the orbit is found again at each trial value, starting from
    the orbit of the previous trial (continuation inside the root finder), and the margin is

    * ``kind="period doubling"``: ``min Re mu + 1``, zero when a real multiplier passes -1;
    * ``kind="unit circle"``: ``max |mu| - 1``, zero when any multiplier leaves the circle
      (a Neimark-Sacker pair or a fold; :func:`name_crossing` tells which).

    Its root is found by ``scipy.optimize.brentq`` to ``xtol``.

    Parameters
    ----------
    make_equations : callable
        ``value -> equations`` for the orbit finder (an :class:`EquationsOfMotion` for :func:`shoot`).
    low, high : float
        A bracket of the parameter: the margin must change sign between them.
    z0 : array_like
        Starting guess for the orbit at the first trial (``low``).
    kind : {"period doubling", "unit circle"}
    orbit : callable, optional
        ``(equations, z, **orbit_kw) -> PeriodicOrbit`` or ``(z, multipliers)``; default :func:`shoot`.
        Another finder, such as :func:`rotorlab.oracles.periodic_orbit` on the exact flow of an
        oscillator, checks the Newmark answer.
    xtol : float
        Absolute tolerance on the parameter (> 0).
    **orbit_kw
        Passed to ``orbit`` (``steps_per_rev``, ``cache``, ...).

    Returns
    -------
    Crossing

    Examples
    --------
    >>> make = lambda force: duffing_equations(0.3, -1.0, 1.0, force, 1.2)
    >>> c = locate_crossing(make, 0.255, 0.27, [0.42, 0.33], steps_per_rev=128, xtol=1e-6)
    >>> round(c.value, 4), bool(abs(np.min(c.multipliers.real) + 1) < 1e-4)     # a real multiplier at -1
    (0.2657, True)
    """
    if not callable(make_equations):
        raise ValueError("make_equations must be a callable value -> equations of motion")
    kind = _checks.choice("kind", kind, CROSSING_KINDS)
    low, high = _checks.finite("low", low), _checks.finite("high", high)
    if not low < high:
        raise ValueError(f"low must be below high (a bracket of the parameter), got low={low!r}, high={high!r}")
    xtol = _checks.positive("xtol", xtol)
    if orbit is None:
        orbit = shoot
    elif not callable(orbit):
        raise ValueError(f"orbit must be a callable (equations, z, **kw) -> PeriodicOrbit or (z, multipliers), "
                         f"got {orbit!r}")
    last = {"z": _checks.finite_array("z0", z0, ndim=1), "multipliers": None}

    def margin(value):
        found = orbit(make_equations(value), last["z"], **orbit_kw)
        if isinstance(found, PeriodicOrbit):
            z, mu = found.z, found.multipliers
            size = abs(found.leading)
        else:
            z, mu = found
            size = float(np.max(np.abs(mu)))
        last["z"], last["multipliers"] = z, mu
        return float(np.min(mu.real)) + 1.0 if kind == "period doubling" else size - 1.0

    try:
        value = brentq(margin, low, high, xtol=xtol)
    except ValueError as error:
        if "different signs" not in str(error):
            raise
        raise ValueError(f"low, high must bracket a crossing ({kind}): the margin has the same sign at "
                         f"low={low!r} and high={high!r}") from None
    return Crossing(float(value), last["z"], last["multipliers"])


# ------------------------------------------------------------------ Lyapunov exponents (QR)
@dataclass(frozen=True)
class LyapunovSpectrum:
    """The largest Lyapunov exponents of the Newmark map (:func:`lyapunov_exponents`).

    Attributes
    ----------
    exponents : ndarray
        Per revolution, largest first (multiply by ``speed / 2 pi`` for 1/s).
    running : ndarray
        The estimates after each revolution, one row per revolution (to judge convergence).
    final : tuple
        ``(q, v, cage_angles)`` at the end.
    """

    exponents: np.ndarray
    running: np.ndarray
    final: tuple


def lyapunov_exponents(eom, q0, v0, cage_angles=0.0, revolutions: int = 100, n_exponents: int = 2,
                       steps_per_rev: int = DEFAULT_STEPS_PER_REV, discard: int = 0, beta: float = DEFAULT_BETA,
                       gamma: float = DEFAULT_GAMMA, solver: str = DEFAULT_SOLVER,
                       cache: bool = False) -> LyapunovSpectrum:
    """The ``n_exponents`` largest Lyapunov exponents of the Newmark scheme, by QR re-orthonormalisation.

    Each revolution is one run of the solver (which starts at ``t = 0``, keeping
    the unbalance phase); the cages advance by ``omega_cage T`` between runs, so
    the varying compliance runs on. ``k`` tangent vectors are carried by
    :func:`newmark_tangent` and re-orthonormalised (QR) after every revolution;
    the exponents are the mean logarithms of the diagonal of ``R``. The state is
    measured as ``(q, v / Omega)``.

    With ``cache=True`` the spectrum is kept in rotorlab's on-disk cache (:mod:`rotorlab.cache`,
    namespace ``"floquet"``), keyed by the equations, the start and the settings.

    Examples
    --------
    >>> from rotorlab.newmark import oscillator_equations
    >>> eom = oscillator_equations(mass=1.0, damping=0.2, stiffness=4.0, force=1.0, frequency=1.0)
    >>> spec = lyapunov_exponents(eom, [0.0], [0.0], revolutions=40, steps_per_rev=200)
    >>> np.round(spec.exponents, 2).tolist()                    # Re(lambda) T = -0.1 * 2 pi, twice
    [-0.63, -0.63]
    """
    _equations(eom)
    revolutions = _checks.integer("revolutions", revolutions, minimum=1)
    discard = _checks.integer("discard", discard, minimum=0)
    steps_per_rev = _checks.integer("steps_per_rev", steps_per_rev, minimum=8)
    n = eom.n_dof
    k = _checks.integer("n_exponents", n_exponents, minimum=1, maximum=2 * n)
    for name, x in (("q0", q0), ("v0", v0)):
        if _checks.finite_array(name, x, ndim=1).shape != (n,):
            raise ValueError(f"{name} must hold n_dof = {n} entries, got {np.size(x)}")
    _checks.angles("cage_angles", cage_angles, len(eom.contacts))
    _checks.choice("solver", solver, SOLVER_NAMES)
    check_newmark_parameters(beta, gamma)
    if _checks.flag("cache", cache):
        args = (cage_angles, revolutions, n_exponents, steps_per_rev, discard, beta, gamma, solver)

        def compute():
            spec = lyapunov_exponents(eom, q0, v0, *args)
            q, v, cages = spec.final
            return {"exponents": spec.exponents, "running": spec.running, "q": q, "v": v, "cages": cages}

        inputs = {"function": lyapunov_exponents, "eom": eom, "q0": np.asarray(q0, dtype=float),
                  "v0": np.asarray(v0, dtype=float), "args": args}
        a = cached("floquet", inputs, compute, expect={"exponents": (k,), "running": (revolutions, k), "q": (n,),
                                                       "v": (n,), "cages": (len(eom.contacts),)})
        return LyapunovSpectrum(a["exponents"], a["running"], (a["q"], a["v"], a["cages"]))
    T = 2.0 * math.pi / eom.speed
    dt = T / steps_per_rev
    cages = _checks.angles("cage_angles", cage_angles, len(eom.contacts))
    cage_speeds = np.array([b.cage_speed for b in eom.contacts])
    z = np.concatenate([np.asarray(q0, dtype=float), np.asarray(v0, dtype=float)])
    S = np.concatenate([np.ones(n), np.full(n, eom.speed)])      # tangent in (dq, dv/Omega) -> (dq, dv)
    Q = np.linalg.qr(np.random.default_rng(0).standard_normal((2 * n, k)))[0]
    total = np.zeros(k)
    running = np.empty((revolutions, k))
    for rev in range(discard + revolutions):
        cage_arg = cages if len(cages) else 0.0
        z_end, path = _integrate(eom, z, steps_per_rev, dt, steps_per_rev, cage_arg, beta, gamma, solver, True)
        V = newmark_tangent(eom, path, dt, S[:, None] * Q, cage_arg, beta, gamma) / S[:, None]
        Q, R = np.linalg.qr(V)
        if rev >= discard:
            total += np.log(np.abs(np.diag(R)))
            running[rev - discard] = total / (rev - discard + 1)
        z = z_end
        cages = np.fmod(cages + cage_speeds * T, 2.0 * math.pi)
    order = np.argsort(-running[-1])
    return LyapunovSpectrum(running[-1][order], running[:, order], (z[:n], z[n:], cages))
