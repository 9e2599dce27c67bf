"""Run-up through a critical speed at a constant angular acceleration.

The spin speed rises as ``Omega(t) = Omega_0 + alpha t`` and the rotor has turned through
``phi(t) = Omega_0 t + alpha t^2 / 2``. A mass ``m`` whose centre sits ``e`` off the axis at
the angle ``phi + phi_0`` then pulls on the shaft with

.. math::  F_x + i F_y = m e\\,(\\dot\\phi^2 - i\\ddot\\phi)\\,e^{i(\\phi + \\phi_0)}
           = m e\\,(\\Omega^2 - i\\alpha)\\,e^{i(\\phi + \\phi_0)} ,

the centripetal part of the steady rotor plus a tangential part ``m e alpha`` that lags it by a
quarter turn. The linear equations ``M q'' + C(Omega) q' + K(Omega) q = f(t)`` of any linear model
(the Jeffcott rotor, with or without rotating damping, or ``paper_rotor("table1")``, whose velocity
matrix ``C - Omega G`` carries the gyroscopic term) are integrated with the average-acceleration
Newmark scheme, the matrices taken at the current speed at every step. The model's matrices are
read through the model contract (:meth:`rotorlab.model.Model.equations_at`) at two speeds; a
model whose matrices are not affine in the speed is refused. The static deflection under gravity is
left out: the equations are linear, so it only adds on.

Examples
--------
>>> from rotorlab.jeffcott import JeffcottRotor
>>> rotor = JeffcottRotor(mass=1.0, stiffness=1e4, damping_ratio=0.05, eccentricity=1e-3)
>>> run = runup(rotor, 50.0, 150.0, 20.0)                   # through omega_n = 100 rad/s
>>> peak = run.peak("disc")
>>> round(peak.amplitude / 1e-3, 2), bool(peak.speed > 100.0)     # the steady peak is 1/(2 zeta) = 10
(9.52, True)
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import _checks
from .cache import cached
from .operating_point import OperatingPoint

#: This module's source, in the cache key of :func:`runup` (the cache's own fingerprint covers only
#: the computing modules, :func:`rotorlab.cache.computing_modules`, and this one is not among them).
_SOURCE = hashlib.sha256(Path(__file__).read_bytes()).hexdigest()


@dataclass(frozen=True)
class LinearSpeedModel:
    """The linear equations of a model as affine functions of the spin speed.

    ``M q'' + (C_0 + Omega C_1) q' + (K_0 + Omega K_1) q = f(t)``, with the unbalance force
    ``Re(u e^{i phi}) (Omega^2)`` written through ``u_cos, u_sin``: the unbalance vectors of the
    model at unit speed (``m e`` per DOF).
    """

    M: np.ndarray
    C0: np.ndarray
    C1: np.ndarray
    K0: np.ndarray
    K1: np.ndarray
    u_cos: np.ndarray
    u_sin: np.ndarray


def linear_speed_model(model) -> LinearSpeedModel:
    """Read a linear model's matrices at speeds 1 and 2 rad/s and check them at 3 (affine in the speed).

    Examples
    --------
    >>> import rotorlab as rl
    >>> lin = linear_speed_model(rl.paper_rotor("table1"))
    >>> lin.M.shape, bool(np.abs(lin.C1).max() > 0)             # the gyroscopic term -G
    ((24, 24), True)
    """
    if getattr(model, "ball_bearings", ()):
        raise ValueError("model must be linear (no ball bearings): a run-up integrates linear equations; "
                         f"got {len(model.ball_bearings)} ball bearing(s)")
    eom = [model.equations_at(OperatingPoint(model, s, cage="frozen")) for s in (1.0, 2.0, 3.0)]
    C1, K1 = eom[1].C - eom[0].C, eom[1].K - eom[0].K
    C0, K0 = eom[0].C - C1, eom[0].K - K1
    for name, a, b in (("damping", C0 + 3.0 * C1, eom[2].C), ("stiffness", K0 + 3.0 * K1, eom[2].K),
                       ("mass", eom[0].M, eom[2].M)):
        if not np.allclose(a, b, rtol=1e-9, atol=1e-9 * max(np.abs(b).max(), 1.0)):
            raise ValueError(f"model's {name} matrix must be affine in the speed for a run-up")
    return LinearSpeedModel(eom[0].M, C0, C1, K0, K1, eom[0].unbalance_cos, eom[0].unbalance_sin)


@dataclass(frozen=True)
class Peak:
    """The largest orbit radius of a part in a run-up: ``amplitude`` (m), reached at ``speed`` (rad/s), ``time`` (s)."""

    amplitude: float
    speed: float
    time: float


@dataclass(frozen=True)
class RunUp:
    """A run-up: the time, the speed and the displacements of every DOF.

    Attributes
    ----------
    time : ndarray, s
    speed : ndarray, rad/s
        ``Omega_0 + alpha t``.
    angle : ndarray
        ``phi = Omega_0 t + alpha t^2 / 2``, rad.
    q : ndarray, shape (n_times, n_dof)
        Displacements, m (rad for rotations).
    acceleration : float
        ``alpha``, rad/s^2.
    model : object
        The model (its ``dofs`` name the columns).
    """

    time: np.ndarray
    speed: np.ndarray
    angle: np.ndarray
    q: np.ndarray
    acceleration: float
    model: object

    def displacement(self, part: str, direction: str = "x") -> np.ndarray:
        """One DOF over time, m."""
        return self.q[:, self.model.dofs.index(part, direction)]

    def radius(self, part: str) -> np.ndarray:
        """Orbit radius ``sqrt(x^2 + y^2)`` of ``part`` over time, m."""
        return np.hypot(self.displacement(part, "x"), self.displacement(part, "y"))

    def peak(self, part: str) -> Peak:
        """Where the orbit radius of ``part`` is largest."""
        r = self.radius(part)
        k = int(np.argmax(r))
        return Peak(float(r[k]), float(self.speed[k]), float(self.time[k]))


def _unbalance_force(lin, speed, accel, angle):
    """``f = Omega^2 (u_c cos phi + u_s sin phi) + alpha (u_c sin phi - u_s cos phi)``."""
    c, s = math.cos(angle), math.sin(angle)
    return speed**2 * (lin.u_cos * c + lin.u_sin * s) + accel * (lin.u_cos * s - lin.u_sin * c)


def _integrate(lin, w0, alpha, dt, n_steps, keep):
    """Newmark (average acceleration) from rest; the displacements at the steps ``keep``."""
    beta, gamma = 0.25, 0.5
    M, n = lin.M, lin.M.shape[0]
    q, v = np.zeros(n), np.zeros(n)
    a = np.linalg.solve(M, _unbalance_force(lin, w0, alpha, 0.0))
    Q = np.empty((len(keep), n))
    Q[0] = q
    j = 1
    for k in range(1, n_steps + 1):
        t = k * dt
        speed = w0 + alpha * t
        C, K = lin.C0 + speed * lin.C1, lin.K0 + speed * lin.K1
        f = _unbalance_force(lin, speed, alpha, w0 * t + 0.5 * alpha * t * t)
        # predict, then solve the equation of motion at t_{k} for the new acceleration
        q_p = q + dt * v + dt * dt * (0.5 - beta) * a
        v_p = v + dt * (1.0 - gamma) * a
        a = np.linalg.solve(M + gamma * dt * C + beta * dt * dt * K, f - C @ v_p - K @ q_p)
        q, v = q_p + beta * dt * dt * a, v_p + gamma * dt * a
        if j < len(keep) and keep[j] == k:
            Q[j] = q
            j += 1
    return Q


def runup(model, start_speed: float, end_speed: float, acceleration: float, *, steps_per_rev: int = 64,
          record_every: int = 4, cache: bool = False) -> RunUp:
    """Run a linear model up from ``start_speed`` to ``end_speed`` at ``acceleration``, from rest.

    Parameters
    ----------
    model : Model
        A linear model (:class:`rotorlab.jeffcott.JeffcottRotor` without a bearing,
        ``paper_rotor("table1")``), with its unbalance.
    start_speed, end_speed : float
        ``Omega_0`` (>= 0) and the final speed (> ``start_speed``), rad/s.
    acceleration : float
        ``alpha``, rad/s^2 (> 0).
    steps_per_rev : int
        Time steps per revolution at ``end_speed`` (>= 16); the step is fixed.
    record_every : int
        Keep every ``record_every``-th step (>= 1).
    cache : bool
        Keep the run in rotorlab's on-disk cache (:mod:`rotorlab.cache`, namespace ``"runup"``),
        keyed by the model, the settings and this module's source (it is outside the computing
        modules the cache's fingerprint covers). Default off.

    Returns
    -------
    RunUp

    Examples
    --------
    >>> from rotorlab.jeffcott import JeffcottRotor
    >>> run = runup(JeffcottRotor(mass=1.0, stiffness=1e4, damping_ratio=0.05, eccentricity=1e-3),
    ...             50.0, 150.0, 100.0)
    >>> round(float(run.speed[-1]), 1), run.q.shape[1]
    (150.0, 2)
    """
    w0 = _checks.non_negative("start_speed", start_speed, "rad/s")
    w1 = _checks.positive("end_speed", end_speed, "rad/s")
    if not w1 > w0:
        raise ValueError(f"end_speed must be > start_speed ({w0:g} rad/s), got {w1:g}")
    alpha = _checks.positive("acceleration", acceleration, "rad/s^2")
    n_rev = _checks.integer("steps_per_rev", steps_per_rev, minimum=16)
    every = _checks.integer("record_every", record_every, minimum=1)
    lin = linear_speed_model(model)
    duration = (w1 - w0) / alpha
    dt = 2.0 * math.pi / (w1 * n_rev)
    n_steps = int(math.ceil(duration / dt))
    if n_steps > 5_000_000:
        raise ValueError(f"acceleration must be large enough for at most 5e6 steps; {alpha:g} rad/s^2 needs "
                         f"{n_steps:.2g} (raise it, or lower steps_per_rev)")
    dt = duration / n_steps
    keep = np.arange(0, n_steps + 1, every)

    def compute():
        return {"q": _integrate(lin, w0, alpha, dt, n_steps, keep)}

    inputs = {"function": runup, "source": _SOURCE, "model": model, "start_speed": w0, "end_speed": w1,
              "acceleration": alpha, "steps_per_rev": n_rev, "record_every": every}
    Q = cached("runup", inputs, compute, expect={"q": (len(keep), lin.M.shape[0])},
               enabled=_checks.flag("cache", cache))["q"]
    time = keep * dt
    return RunUp(time=time, speed=w0 + alpha * time, angle=w0 * time + 0.5 * alpha * time**2, q=Q,
                 acceleration=alpha, model=model)


def dimensionless_acceleration(acceleration: float, natural_frequency: float) -> float:
    """``eta = alpha / omega_n^2``: the angular acceleration on the scale of the critical speed.

    Examples
    --------
    >>> dimensionless_acceleration(20.0, 100.0)
    0.002
    """
    alpha = _checks.positive("acceleration", acceleration, "rad/s^2")
    wn = _checks.positive("natural_frequency", natural_frequency, "rad/s")
    return alpha / wn**2


def fresnel_peak() -> tuple:
    """``(max |F(u)|, u at the max)`` of ``F(u) = int_{-inf}^u exp(i pi s^2/2) ds`` (scipy's Fresnel integrals).

    The first loop of the Cornu spiral after the stationary point ``u = 0``; ``|F(inf)| = sqrt(2)``.

    Examples
    --------
    >>> [round(v, 3) for v in fresnel_peak()]
    [1.656, 1.217]
    """
    from scipy import optimize, special

    def minus_modulus(u):
        s, c = special.fresnel(u)
        return -math.hypot(c + 0.5, s + 0.5)

    res = optimize.minimize_scalar(minus_modulus, bounds=(0.5, 2.0), method="bounded",
                                   options={"xatol": 1e-10})
    return float(-res.fun), float(res.x)


def undamped_passage(eccentricity: float, natural_frequency: float, acceleration: float) -> dict:
    """The stationary-phase (Fresnel) estimate of an undamped passage of a Jeffcott rotor through ``omega_n``.

    Near resonance the forward whirl amplitude grows as ``(e omega_n / 2) int exp(i alpha s^2/2) ds``:
    with ``eta = alpha / omega_n^2``, the amplitude after the passage is ``e sqrt(pi / (2 eta))``,
    the largest amplitude ``e sqrt(pi / (4 eta)) max|F|`` and the speed at it
    ``omega_n (1 + u* sqrt(pi eta))`` (:func:`fresnel_peak`): peak ``~ eta^-1/2``, delay ``~ eta^1/2``.
    Valid for ``eta << 1``.

    Returns
    -------
    dict
        ``after`` and ``peak`` (m) and ``peak_speed`` (rad/s).

    Examples
    --------
    >>> est = undamped_passage(1e-3, 100.0, 10.0)
    >>> round(est["after"] / 1e-3, 2), round(est["peak"] / 1e-3, 2), round(est["peak_speed"], 1)
    (39.63, 46.4, 106.8)
    """
    e = _checks.non_negative("eccentricity", eccentricity, "m")
    wn = _checks.positive("natural_frequency", natural_frequency, "rad/s")
    eta = dimensionless_acceleration(acceleration, wn)
    f_max, u_max = fresnel_peak()
    return dict(after=e * math.sqrt(math.pi / (2 * eta)), peak=e * 0.5 * math.sqrt(math.pi / eta) * f_max,
                peak_speed=wn * (1.0 + u_max * math.sqrt(math.pi * eta)))
