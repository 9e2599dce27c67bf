"""Oracles: small forced oscillators whose motions are known, and their stroboscopic (Poincaré) samples.

The classifiers and the Lyapunov estimate are checked on these before they are trusted on the rotor
(the chapter *Reading a motion* and ``tests/test_chaos.py``, ``tests/test_classify.py``,
``tests/test_classify_oracles.py`` use the same definitions):

* :class:`Ueda`: ``x'' + k x' + x^3 = B cos t`` (Ueda's oscillator, ``k = 0.05``): period-1 at small
  ``B``, a period doubling between ``B = 4.7`` and ``4.8``, and Ueda's chaotic attractor at
  ``B = 7.5``, largest Lyapunov exponent about 0.1 per unit time.
* :class:`Duffing`: ``x'' + d x' + a x + b x^3 = F cos(w t)``, the general Duffing oscillator
  (linear for ``b = 0``: a closed-form steady state).
* :class:`TwoTone`: ``x'' + d x' + a x + b x^3 = f1 cos t + f2 cos(r t)``, forced at two
  incommensurate frequencies (``r = sqrt 2``): a torus, quasi-periodic on the section ``t = 2 pi j``.

Each oracle is a frozen dataclass and is its own right-hand side, ``oracle(t, z) -> (x', v')``
for ``solve_ivp``; being a dataclass, it describes itself exactly to the cache
(:mod:`rotorlab.cache`), so that :func:`strobe`, :func:`section`, :func:`ueda_sweep` and
:func:`lyapunov` can keep their results on disk (``cache=True``): the same inputs and the same
code give the same arrays, bit for bit.

Examples
--------
>>> import math
>>> z = section(Duffing(damping=0.1, stiffness=1.0, cubic=0.0, force=1.0, frequency=0.5),
...             (0.0, 0.0), 3, 40, period=2 * math.pi / 0.5)
>>> amp, lag = 1 / math.hypot(1 - 0.25, 0.1 * 0.5), math.atan2(0.1 * 0.5, 1 - 0.25)
>>> bool(abs(z[-1, 0] - amp * math.cos(lag)) < 1e-6)           # x(jT) = A cos(-lag)
True
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from ._errors import renamed_options
from .cache import cached
from .chaos import LyapunovEstimate, largest_lyapunov

TWO_PI = 2 * math.pi
#: Ueda's damping ``k``.
UEDA_DAMPING = 0.05
#: Cache namespace of this module's results.
NAMESPACE = "oracles"


@dataclass(frozen=True)
class Ueda:
    """Ueda's oscillator ``x'' + damping x' + x^3 = B cos t``, as a right-hand side ``(t, (x, v))``.

    Examples
    --------
    >>> Ueda(7.5)(0.0, (1.0, 0.0))
    (0.0, 6.5)
    """

    B: float
    damping: float = UEDA_DAMPING

    def __call__(self, t, z):
        return (z[1], -self.damping * z[1] - z[0] ** 3 + self.B * math.cos(t))


@dataclass(frozen=True)
class Duffing:
    """``x'' + damping x' + stiffness x + cubic x^3 = force cos(frequency t)``, as a right-hand side.

    With ``cubic = 0`` the steady state is ``x = A cos(frequency t - lag)``,
    ``A = force / sqrt((stiffness - w^2)^2 + (damping w)^2)``, ``tan lag = damping w / (stiffness - w^2)``.

    Examples
    --------
    >>> Duffing(0.3, -1.0, 1.0, 0.5, 1.2)(0.0, (1.0, 0.0))
    (0.0, 0.5)
    """

    damping: float
    stiffness: float
    cubic: float
    force: float
    frequency: float = 1.0

    def __call__(self, t, z):
        x, v = z[0], z[1]
        return (v, -self.damping * v - self.stiffness * x - self.cubic * x ** 3
                + self.force * math.cos(self.frequency * t))


@dataclass(frozen=True)
class TwoTone:
    """``x'' + damping x' + stiffness x + cubic x^3 = first cos t + second cos(ratio t)``.

    The default is the two-frequency oscillator of *Reading a motion* (a torus);
    ``TwoTone(damping=2 zeta, cubic=0.0)`` is a linear oscillator forced at two frequencies, whose
    steady state is the sum of the two closed-form responses.

    Examples
    --------
    >>> TwoTone()(0.0, (0.0, 0.0))
    (0.0, 1.5)
    """

    damping: float = 0.1
    stiffness: float = 1.0
    cubic: float = 0.5
    first: float = 1.0
    second: float = 0.5
    ratio: float = math.sqrt(2)

    def __call__(self, t, z):
        return (z[1], -self.damping * z[1] - self.stiffness * z[0] - self.cubic * z[0] ** 3
                + self.first * math.cos(t) + self.second * math.cos(self.ratio * t))


def _check_oracle(rhs, cache):
    if cache and not isinstance(rhs, (Ueda, Duffing, TwoTone)):
        raise ValueError("cache=True needs an oracle of this module (Ueda, Duffing, TwoTone), which the "
                         f"cache can describe exactly; got {type(rhs).__name__}")


def strobe(rhs, z0, periods: int, discard: int = 0, per_period: int = 1, period: float = TWO_PI,
           rtol: float = 1e-9, atol: float = None, cache: bool = False):
    """Samples ``per_period`` times a period over ``periods`` periods, after ``discard`` periods.

    Integrates ``rhs`` from ``t = 0``, ``z0`` with ``solve_ivp`` (DOP853).

    Parameters
    ----------
    rhs : callable
        ``rhs(t, (x, v)) -> (x', v')``: an oracle of this module, or any function (then ``cache``
        must be off).
    z0 : tuple of float
        ``(x, v)`` at ``t = 0``.
    periods, discard, per_period : int
        Number of periods sampled, periods left out first, samples per period.
    period : float
        The sampling period (``2 pi``: the forcing period of :class:`Ueda`).
    rtol, atol : float
        Tolerances of the integrator; ``atol`` defaults to ``rtol / 100``.
    cache : bool
        Keep the result in rotorlab's cache (namespace ``"oracles"``).

    Returns
    -------
    t, x, v : ndarray
        Times of the samples and the state there.

    Examples
    --------
    >>> t, x, v = strobe(Ueda(0.5), (0.0, 0.0), 3, 150)
    >>> t.shape, bool(np.ptp(x) < 1e-6)                       # period-1: one point
    ((3,), True)
    """
    _check_oracle(rhs, cache)
    atol = rtol * 1e-2 if atol is None else atol

    def compute():
        t = period * (discard + np.arange(periods * per_period) / per_period)
        sol = solve_ivp(rhs, (0.0, t[-1]), z0, method="DOP853", rtol=rtol, atol=atol, t_eval=t)
        return {"t": t, "x": sol.y[0], "v": sol.y[1]}

    n = periods * per_period
    inputs = {"function": strobe, "rhs": rhs, "z0": tuple(float(c) for c in z0), "periods": periods,
              "discard": discard, "per_period": per_period, "period": period, "rtol": rtol, "atol": atol}
    out = cached(NAMESPACE, inputs, compute, expect={"t": (n,), "x": (n,), "v": (n,)}, enabled=cache)
    return out["t"], out["x"], out["v"]


def section(rhs, z0, n: int, discard: int, rtol: float = 1e-9, period: float = TWO_PI, cache: bool = False):
    """The Poincaré section ``(x, v)`` at ``t = j period``, ``n`` points after ``discard`` periods: ``(n, 2)``.

    :func:`strobe` with one sample a period.

    Examples
    --------
    >>> section(Ueda(0.5), (0.0, 0.0), 4, 150).shape
    (4, 2)
    """
    _, x, v = strobe(rhs, z0, n, discard, rtol=rtol, period=period, cache=cache)
    return np.c_[x, v]


def advance(rhs, rtol: float = 1e-9, atol: float = 1e-11):
    """``advance(z, t0, t1)``: the state at ``t1`` from ``z`` at ``t0`` (DOP853), for :func:`rotorlab.chaos.largest_lyapunov`.

    Examples
    --------
    >>> z = advance(Ueda(0.0, damping=0.0))(np.array([0.0, 1.0]), 0.0, 1e-3)   # x'' = -x^3
    >>> bool(abs(z[0] - 1e-3) < 1e-9)
    True
    """
    def step(z, t0, t1):
        return solve_ivp(rhs, (t0, t1), z, method="DOP853", rtol=rtol, atol=atol).y[:, -1]

    return step


@renamed_options(transient_intervals="align")
def lyapunov(rhs, z0, periods: int, separation: float = 1e-8, align: int = 5,
             period: float = TWO_PI, rtol: float = 1e-9, atol: float = 1e-11, cache: bool = False) -> LyapunovEstimate:
    """Largest Lyapunov exponent of an oracle by the two-trajectory method, renormalised every ``period``.

    :func:`rotorlab.chaos.largest_lyapunov` with :func:`advance`, from ``z0`` at ``t = 0``.

    Examples
    --------
    >>> est = lyapunov(Duffing(0.2, 1.0, 0.0, 0.0), (1.0, 0.0), 40, period=1.0, align=0)
    >>> bool(abs(est.exponent + 0.1) < 0.02)                   # -d / 2 for a damped linear oscillator
    True
    """
    _check_oracle(rhs, cache)

    def compute():
        est = largest_lyapunov(advance(rhs, rtol, atol), z0, period, periods, separation=separation,
                               align=align)
        return {"exponent": np.float64(est.exponent), "running": np.asarray(est.running, dtype=float),
                "interval": np.float64(est.interval)}

    inputs = {"function": lyapunov, "rhs": rhs, "z0": np.asarray(z0, dtype=float), "periods": periods,
              "separation": separation, "align": align, "period": period,
              "rtol": rtol, "atol": atol}
    out = cached(NAMESPACE, inputs, compute, expect={"exponent": (), "running": (None,), "interval": ()},
                 enabled=cache)
    return LyapunovEstimate(float(out["exponent"]), out["running"], float(out["interval"]))


def ueda_sweep(B_values, transient: int = 100, points: int = 60, damping: float = UEDA_DAMPING,
               rtol: float = 1e-9, atol: float = 1e-11, cache: bool = False):
    """Poincaré sections of Ueda's oscillator for many forcing amplitudes at once, each from rest.

    All the oscillators are integrated as one system (one ``solve_ivp``, DOP853), so the step
    sizes are those of the hardest one.

    Returns
    -------
    xs, vs : ndarray
        ``(points, len(B_values))``: the section at ``t = 2 pi j``, ``j = transient, ...``.
    nfev : int
        Evaluations of the right-hand side.

    Examples
    --------
    >>> xs, vs, nfev = ueda_sweep([0.5, 0.6], transient=150, points=3)
    >>> xs.shape, bool(np.ptp(xs, axis=0).max() < 1e-6)
    ((3, 2), True)
    """
    B = np.asarray(B_values, dtype=float)
    n = B.size

    def rhs(t, z):
        x, v = z[:n], z[n:]
        return np.concatenate([v, -damping * v - x ** 3 + B * np.cos(t)])

    def compute():
        t = TWO_PI * np.arange(transient, transient + points)
        sol = solve_ivp(rhs, (0.0, t[-1]), np.zeros(2 * n), method="DOP853", rtol=rtol, atol=atol, t_eval=t)
        return {"xs": sol.y[:n].T, "vs": sol.y[n:].T, "nfev": np.int64(sol.nfev)}

    inputs = {"function": ueda_sweep, "B": B, "transient": transient, "points": points, "damping": damping,
              "rtol": rtol, "atol": atol}
    out = cached(NAMESPACE, inputs, compute, expect={"xs": (points, n), "vs": (points, n), "nfev": ()},
                 enabled=cache)
    return out["xs"], out["vs"], int(out["nfev"])


def periodic_orbit(oracle: Duffing, z0, tol: float = 1e-12, max_iter: int = 30, rtol: float = 1e-11,
                   atol: float = 1e-12, cache: bool = False):
    """The period-1 orbit of a :class:`Duffing` oscillator by Newton on its exact period map, and its multipliers.

    The period map ``z -> z(T)``, ``T = 2 pi / frequency``, and its Jacobian come from ``solve_ivp``
    (DOP853) on the equations and their variational equations; Newton stops when its correction is
    below ``tol`` (at most ``max_iter`` steps). A reference for the Newmark shooting of
    :func:`rotorlab.floquet.shoot`.

    Returns
    -------
    z : ndarray
        ``(x, v)`` at ``t = 0`` on the orbit.
    multipliers : ndarray of complex
        The two Floquet multipliers (their product is ``exp(-damping T)``, Liouville).

    Examples
    --------
    >>> osc = Duffing(damping=0.3, stiffness=1.0, cubic=0.0, force=1.0, frequency=1.2)
    >>> z, mu = periodic_orbit(osc, (0.0, 0.0))
    >>> bool(abs(np.prod(mu).real - math.exp(-0.3 * 2 * math.pi / 1.2)) < 1e-9)
    True
    """
    if not isinstance(oracle, Duffing):
        raise ValueError(f"periodic_orbit needs a Duffing oscillator, got {type(oracle).__name__}")
    d, a, b, force, w = oracle.damping, oracle.stiffness, oracle.cubic, oracle.force, oracle.frequency
    period = 2 * math.pi / w

    def flow(t, y):
        x, v = y[0], y[1]
        P = y[2:].reshape(2, 2)
        J = np.array([[0.0, 1.0], [-a - 3 * b * x * x, -d]])
        return np.concatenate([[v, -d * v - a * x - b * x**3 + force * np.cos(w * t)], (J @ P).ravel()])

    def compute():
        z = np.asarray(z0, dtype=float)
        for _ in range(max_iter):
            sol = solve_ivp(flow, (0, period), np.concatenate([z, np.eye(2).ravel()]), method="DOP853",
                            rtol=rtol, atol=atol)
            P = sol.y[2:, -1].reshape(2, 2)
            dz = np.linalg.solve(P - np.eye(2), z - sol.y[:2, -1])
            z = z + dz
            if np.max(np.abs(dz)) < tol:
                break
        sol = solve_ivp(flow, (0, period), np.concatenate([z, np.eye(2).ravel()]), method="DOP853",
                        rtol=rtol, atol=atol)
        return {"z": z, "multipliers": np.linalg.eigvals(sol.y[2:, -1].reshape(2, 2)).astype(complex)}

    inputs = {"function": periodic_orbit, "oracle": oracle, "z0": np.asarray(z0, dtype=float), "tol": tol,
              "max_iter": max_iter, "rtol": rtol, "atol": atol}
    out = cached(NAMESPACE, inputs, compute, expect={"z": (2,), "multipliers": (2,)}, enabled=cache)
    return out["z"], out["multipliers"]
