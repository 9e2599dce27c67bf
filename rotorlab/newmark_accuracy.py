"""Accuracy and stability of the Newmark-beta scheme: closed forms on the oscillator, and measurements.

One Newmark step of the undamped oscillator ``u'' + omega^2 u = 0`` is a linear map of
``(u, dt v)`` whose amplification matrix depends only on ``beta``, ``gamma`` and
``Omega = omega dt``. Half its trace and its determinant,

    A_1 = 1 - (gamma + 1/2) Omega^2 / (2 (1 + beta Omega^2)),
    A_2 = 1 - (gamma - 1/2) Omega^2 / (1 + beta Omega^2),

(:func:`amplification_invariants`) give everything else in closed form: the spectral radius
(:func:`spectral_radius`), and where the roots are complex the numerical period and the amplitude
lost per period (:func:`period_ratio_and_decay`). The other half of the module measures the same
things on runs of the solvers: :func:`oscillator_run` integrates the oscillator (free, damped or
forced), :func:`measured_period_and_decay` reads the period from zero crossings and the decay from
a fit, :func:`measured_growth` the growth per step, and :func:`forced_oscillator_exact` is the exact
response of the damped, forced oscillator started from rest, against which the order of convergence
is measured. For the rotor, :func:`orbit_convergence` compares the orbit of a part at a range of
step sizes with a fine reference run (each run kept in rotorlab's cache).

This is teaching and checking machinery (the chapter *Newmark-beta with Newton*): no solver imports
it.

Examples
--------
>>> ratio, decay = period_ratio_and_decay(0.25, 0.5, 2 * math.pi / 64)
>>> round(float(ratio - 1), 6), float(decay)        # Omega^2 / 12 too long, no loss
(0.000803, 1.0)
"""
from __future__ import annotations

import math

import numpy as np

from . import _checks
from .newmark import RecordPlan, newmark_reference, oscillator_equations
from .newmark_fast import newmark_fast
from .simulate import simulate

#: Natural frequency of the chapter's oscillator, rad/s: a period of 1 s.
OSCILLATOR_FREQUENCY = 2 * math.pi
_SOLVERS = {"fast": newmark_fast, "reference": newmark_reference}


def _omega_dt(value):
    omega_dt = _checks.finite_array("omega_dt", value)
    if np.any(omega_dt <= 0):
        raise ValueError(f"omega_dt must be > 0 (omega times the time step), got {value!r}")
    return omega_dt


def amplification_invariants(beta, gamma, omega_dt):
    """Half the trace, ``A_1``, and the determinant, ``A_2``, of one Newmark step of the oscillator.

    Parameters
    ----------
    beta, gamma : float
        Newmark parameters (``beta`` in (0, 1/2], ``gamma`` in [1/2, 1]).
    omega_dt : float or array_like
        ``Omega = omega dt`` (> 0): the oscillator's natural frequency times the step.

    Returns
    -------
    A_1, A_2 : float or ndarray
        The eigenvalues of the step solve ``lambda^2 - 2 A_1 lambda + A_2 = 0``.

    Examples
    --------
    >>> a1, a2 = amplification_invariants(0.25, 0.5, 1.0)
    >>> round(float(a1), 6), float(a2)                  # cos(2 atan(1/2)) = 0.6, and no damping
    (0.6, 1.0)
    """
    beta, gamma = _checks.check_newmark_parameters(beta, gamma)
    w2 = _omega_dt(omega_dt) ** 2
    a1 = 1 - (gamma + 0.5) * w2 / (2 * (1 + beta * w2))
    a2 = 1 - (gamma - 0.5) * w2 / (1 + beta * w2)
    return a1, a2


def spectral_radius(beta, gamma, omega_dt):
    """Spectral radius of one Newmark step of the undamped oscillator (largest ``|lambda|``).

    The roots of ``lambda^2 - 2 A_1 lambda + A_2`` (:func:`amplification_invariants`); the
    scheme is stable where the radius does not exceed 1.

    Examples
    --------
    >>> float(spectral_radius(0.25, 0.5, 100.0))           # unconditionally stable
    1.0
    >>> round(spectral_radius(1 / 6, 0.5, 3.4), 12), round(spectral_radius(1 / 6, 0.5, 3.5), 4)   # limit 2 sqrt 3
    (1.0, 1.1798)
    """
    a1, a2 = amplification_invariants(beta, gamma, omega_dt)
    root = np.sqrt(np.asarray(a1 * a1 - a2, dtype=complex))
    radius = np.maximum(np.abs(a1 + root), np.abs(a1 - root))
    return radius if np.ndim(radius) else float(radius)


def period_ratio_and_decay(beta, gamma, omega_dt):
    """Numerical period over the exact one, and the amplitude ratio per numerical period.

    From ``cos(omega_bar dt) = A_1 / sqrt(A_2)`` and ``rho = sqrt(A_2)``; defined where the roots
    are complex, that is while the step resolves the oscillation (``|A_1| < sqrt(A_2)``).

    Raises
    ------
    ValueError
        If ``omega_dt`` is so large that the step has real roots (no numerical oscillation).

    Examples
    --------
    >>> ratio, decay = period_ratio_and_decay(0.3025, 0.6, 2 * math.pi / 8)
    >>> round(float(ratio), 4), round(float(decay), 4)      # the dissipative rule loses a fifth
    (1.0507, 0.799)
    """
    a1, a2 = amplification_invariants(beta, gamma, omega_dt)
    cosine = a1 / np.sqrt(a2)
    if np.any(np.abs(cosine) >= 1):
        raise ValueError(f"omega_dt is too large for a numerical oscillation at beta={beta}, gamma={gamma} "
                         f"(the step has real roots), got {omega_dt!r}")
    wdt = np.arccos(cosine)
    return np.asarray(omega_dt) / wdt, np.sqrt(a2) ** (2 * np.pi / wdt)


def oscillator_run(beta, gamma, steps_per_period, n_periods, *, damping=0.0, force=0.0, frequency=0.0,
                   u0=1.0, v0=0.0, natural_frequency=OSCILLATOR_FREQUENCY, solver="fast"):
    """Newmark run of ``u'' + c u' + omega^2 u = F cos(w t)``: times, displacements, velocities.

    Parameters
    ----------
    beta, gamma : float
        Newmark parameters.
    steps_per_period : int
        Steps per natural period, or per forcing period when there is a force (the fast solver
        tabulates the forcing phase over one of its periods).
    n_periods : int
        Periods run (of the same period as the steps).
    damping : float, optional
        ``c``, 1/s (>= 0).
    force, frequency : float, optional
        Forcing amplitude ``F`` (per unit mass, m/s^2) and frequency ``w`` (rad/s, > 0 if ``F`` is).
    u0, v0 : float, optional
        Initial displacement (m) and velocity (m/s).
    natural_frequency : float, optional
        ``omega``, rad/s (default 2 pi: a period of 1 s).
    solver : {"fast", "reference"}, optional

    Returns
    -------
    t, u, v : ndarray
        ``n_steps + 1`` samples, the initial state first.

    Examples
    --------
    >>> t, u, v = oscillator_run(0.25, 0.5, 8, 1)
    >>> round(float(t[-1]), 12), round(float(u[-1]), 4)     # one period at 8 steps: behind by a phase error
    (1.0, 0.9565)
    """
    beta, gamma = _checks.check_newmark_parameters(beta, gamma)
    n = _checks.integer("steps_per_period", steps_per_period, minimum=2)
    n_periods = _checks.integer("n_periods", n_periods, minimum=1)
    damping = _checks.non_negative("damping", damping, "1/s")
    force = _checks.finite("force", force)
    frequency = _checks.non_negative("frequency", frequency, "rad/s")
    if force and not frequency:
        raise ValueError(f"frequency must be > 0 rad/s when there is a force, got {frequency!r}")
    omega = _checks.positive("natural_frequency", natural_frequency, "rad/s")
    step = _SOLVERS[_checks.choice("solver", solver, tuple(_SOLVERS))]
    eom = oscillator_equations(1.0, damping, omega**2, force, frequency)
    dt = 2 * np.pi / (frequency if frequency else omega) / n
    plan = RecordPlan(n_steps=n * n_periods, start=0, decimate=1, steps_per_rev=n, first_rev=0)
    out = step(eom, np.array([_checks.finite("u0", u0)]), np.array([_checks.finite("v0", v0)]), 0.0, dt, plan,
               beta, gamma)
    t = dt * np.arange(plan.n_steps + 1)
    return t, np.append(out.q_record[:, 0], out.q[0]), np.append(out.v_record[:, 0], out.v[0])


def measured_period_and_decay(t, u, v, *, natural_frequency=OSCILLATOR_FREQUENCY):
    """Period over the exact one, and amplitude ratio per period, measured on a run.

    The period from the zero crossings of ``u`` (linear interpolation between samples), the
    decay from a least-squares fit of ``ln sqrt(u^2 + (v / omega)^2)`` against time.

    Examples
    --------
    >>> t, u, v = oscillator_run(0.25, 0.5, 64, 50)
    >>> ratio, decay = measured_period_and_decay(t, u, v)
    >>> round(float(ratio - 1), 5), round(float(decay), 6)
    (0.0008, 1.0)
    """
    t, u, v = (_checks.finite_array(name, x, ndim=1) for name, x in (("t", t), ("u", u), ("v", v)))
    omega = _checks.positive("natural_frequency", natural_frequency, "rad/s")
    crossings = t[:-1] - u[:-1] * (t[1:] - t[:-1]) / np.where(u[1:] != u[:-1], u[1:] - u[:-1], 1.0)
    crossings = crossings[np.sign(u[:-1]) != np.sign(u[1:])]
    if crossings.size < 3:
        raise ValueError(f"u must cross zero at least three times to measure a period, got {crossings.size}")
    period = 2 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    slope = np.polyfit(t, np.log(np.hypot(u, v / omega)), 1)[0]
    return period / (2 * np.pi / omega), np.exp(slope * period)


def measured_growth(beta, gamma, omega_dt, *, n_steps=100):
    """Growth per step of the state ``(u, dt v)`` of the undamped oscillator over ``n_steps`` steps.

    ``(|x_n| / |x_0|)^(1/n)``, which tends to the spectral radius as ``n`` grows; the run starts
    from ``u = 1``, ``v = omega / 3`` (fast solver).

    Examples
    --------
    >>> round(float(measured_growth(1 / 6, 0.5, 5.0)), 2), round(float(spectral_radius(1 / 6, 0.5, 5.0)), 2)
    (2.42, 2.43)
    """
    beta, gamma = _checks.check_newmark_parameters(beta, gamma)
    omega_dt = float(_omega_dt(omega_dt))
    n_steps = _checks.integer("n_steps", n_steps, minimum=1)
    omega = OSCILLATOR_FREQUENCY
    eom = oscillator_equations(1.0, 0.0, omega**2)
    dt = omega_dt / omega
    plan = RecordPlan(n_steps=n_steps, start=0, decimate=1, steps_per_rev=n_steps, first_rev=0)
    u0, v0 = 1.0, omega / 3
    out = newmark_fast(eom, np.array([u0]), np.array([v0]), 0.0, dt, plan, beta, gamma)
    growth = np.hypot(out.q[0], dt * out.v[0]) / np.hypot(u0, dt * v0)
    return growth ** (1 / n_steps)


def forced_oscillator_exact(t, *, damping_ratio, force, frequency, natural_frequency=OSCILLATOR_FREQUENCY):
    """Exact response of ``u'' + 2 zeta omega u' + omega^2 u = F cos(w t)`` started from rest.

    The steady state ``Re(X e^{i w t})``, ``X = F / (omega^2 - w^2 + 2 i zeta omega w)``, plus the
    decaying free vibration that makes ``u(0) = u'(0) = 0`` (underdamped, ``0 <= zeta < 1``).

    Examples
    --------
    >>> u = forced_oscillator_exact(np.array([0.0, 1e-4]), damping_ratio=0.05, force=1.0, frequency=5.0)
    >>> abs(float(u[0])) < 1e-15, round(float(u[1] / 0.5e-8), 3)      # at rest, then F t^2 / 2
    (True, 1.0)
    """
    t = _checks.finite_array("t", t)
    zeta = _checks.in_range("damping_ratio", damping_ratio, 0.0, 1.0, high_open=True)
    force = _checks.finite("force", force)
    w = _checks.positive("frequency", frequency, "rad/s")
    omega = _checks.positive("natural_frequency", natural_frequency, "rad/s")
    X = force / (omega**2 - w**2 + 2j * zeta * omega * w)          # steady-state amplitude
    w_d = omega * np.sqrt(1 - zeta**2)
    A_h = -X.real                                                    # u(0) = 0
    B_h = (zeta * omega * A_h + w * X.imag) / w_d                    # u'(0) = 0
    transient = np.exp(-zeta * omega * t) * (A_h * np.cos(w_d * t) + B_h * np.sin(w_d * t))
    return (X * np.exp(1j * w * t)).real + transient


def orbit_convergence(rotor, speed, *, revolutions, steps, reference_steps=8192, part="disc1", H=0.0,
                      samples_per_rev=32, compared_revolutions=10):
    """Largest distance of a part's orbit from a fine reference run, per step size, over its radius.

    Runs the rotor from its static equilibrium (:func:`rotorlab.simulate`, each run kept in the
    cache) at each of ``steps`` steps per revolution and at ``reference_steps``, and compares the
    orbits of ``part`` over the last ``compared_revolutions`` revolutions at the same
    ``samples_per_rev`` instants per revolution.

    Returns
    -------
    ndarray
        One relative error per entry of ``steps``.

    Examples
    --------
    >>> import rotorlab as rl
    >>> e = orbit_convergence(rl.paper_rotor("table3", clearance=5e-6), 1000.0, revolutions=12,
    ...                       steps=[64, 128], reference_steps=512, compared_revolutions=2)
    >>> bool(3 < e[0] / e[1] < 5)                                   # second order
    True
    """
    revolutions = _checks.integer("revolutions", revolutions, minimum=1)
    compared = _checks.integer("compared_revolutions", compared_revolutions, minimum=1, maximum=revolutions)
    samples = _checks.integer("samples_per_rev", samples_per_rev, minimum=1)
    steps = [_checks.integer("steps", n, minimum=samples) for n in steps]
    reference_steps = _checks.integer("reference_steps", reference_steps, minimum=samples)
    for n in steps + [reference_steps]:
        if n % samples:
            raise ValueError(f"steps must be multiples of samples_per_rev ({samples}), got {n}")
    orbits = {}
    for n in steps + [reference_steps]:
        resp = simulate(rotor, speed, H=H, revolutions=revolutions, discard=revolutions - compared,
                        steps_per_rev=n, record=[part], decimate=n // samples, cache=True)
        orbits[n] = np.array(resp.orbit(part))
    x_ref, y_ref = orbits[reference_steps]
    size = np.max(np.hypot(x_ref - x_ref.mean(), y_ref - y_ref.mean()))
    return np.array([np.max(np.hypot(*(orbits[n] - orbits[reference_steps]))) / size for n in steps])
