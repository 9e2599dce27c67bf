"""Balancing by influence coefficients: trial weights, the correction they imply, and what is left.

A rotor's unbalance is a complex number per balancing plane, ``U = m r e^{i phi}`` (kg m): a
mass ``m`` at radius ``r`` and angle ``phi`` from the rotor's reference mark. At a speed, the
vibration readings (complex amplitudes ``V``, one per sensor, m) of a linear rotor are linear in
the unbalances, ``V = V_0 + A U``. The influence coefficients ``A`` (m per kg m) are measured
with trial weights: one run as found, then one run per plane with a known trial unbalance ``T_k``
there, ``A[:, k] = (V_k - V_0) / T_k``. The correction is the unbalance ``U_c`` that cancels the
readings, ``A U_c = -V_0``: solved exactly for as many readings as planes, in the least-squares
sense for more (several speeds, several sensors). The residual ``V_0 + A U_c`` is zero at the
balancing speeds of a linear model, and not at other speeds unless the correction matches the
unbalance plane by plane.

Here the "measurements" are :func:`rotorlab.unbalance_response` of the model (the discs are the
balancing planes; a trial weight changes a disc's eccentricity and phase). On ball bearings the
response is not linear in the unbalance (the contact stiffens with the amplitude and the race
gap opens and closes): the coefficients then depend on the trial weight's size, and the
correction has to be iterated.

Examples
--------
>>> import numpy as np, rotorlab as rl
>>> rotor = with_unbalance(rl.paper_rotor("table1"), {"disc1": 3e-4, "disc2": 2e-4j})
>>> A = influence_coefficients(rotor, [250.0, 400.0], planes=("disc1", "disc2"), sensors=("bearing1", "bearing2"))
>>> U_c = correction_masses(A, readings(rotor, [250.0, 400.0], sensors=("bearing1", "bearing2")))
>>> bool(np.allclose(U_c, [-3e-4, -2e-4j], rtol=1e-9, atol=0))     # minus the unbalance, exactly
True
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from . import _checks
from .modal import unbalance_response

#: The default trial unbalance of :func:`influence_coefficients`, kg m (10 g at 50 mm).
DEFAULT_TRIAL_UNBALANCE = 0.010 * 0.050


def unbalances(rotor) -> dict:
    """The unbalance of each disc, ``m e e^{i phase}``, kg m, by disc name.

    Examples
    --------
    >>> import rotorlab as rl
    >>> u = unbalances(rl.paper_rotor("table3"))
    >>> sorted(u), round(float(abs(u["disc1"])), 7)
    (['disc1', 'disc2'], 0.0003)
    """
    _checks.rotor("rotor", rotor)
    return {d.name: d.mass * d.eccentricity * np.exp(1j * d.phase) for d in rotor.discs}


def with_unbalance(rotor, unbalance: dict, *, add: bool = False):
    """A copy of ``rotor`` whose discs carry the given unbalances (complex, kg m, by disc name).

    With ``add=True`` the unbalances are added to the discs' own (a trial or correction weight);
    otherwise they replace them. Discs not named keep theirs. The weight's own mass is neglected
    beside the disc's.

    Examples
    --------
    >>> import rotorlab as rl
    >>> r = with_unbalance(rl.paper_rotor("table1"), {"disc2": 1e-3j})
    >>> d = r.discs[1]
    >>> round(d.mass * d.eccentricity, 9), round(d.phase, 6)
    (0.001, 1.570796)
    """
    _checks.rotor("rotor", rotor)
    names = [d.name for d in rotor.discs]
    for name, u in unbalance.items():
        _checks.choice("plane", name, set(names))
        if not np.isfinite(complex(u)):
            raise ValueError(f"unbalance of {name} must be a finite complex number (kg m), got {u!r}")
    own = unbalances(rotor)
    discs = []
    for d in rotor.discs:
        u = complex(unbalance.get(d.name, 0.0)) + (own[d.name] if add or d.name not in unbalance else 0.0)
        discs.append(replace(d, eccentricity=abs(u) / d.mass, phase=float(np.angle(u)) if u != 0 else 0.0))
    return rotor.with_changes(discs=tuple(discs))


def _sensor_indices(rotor, sensors):
    sensors = tuple(sensors)
    if not sensors:
        raise ValueError("sensors must name at least one part, e.g. ('bearing1', 'bearing2')")
    out = []
    for s in sensors:
        part, _, direction = s.partition(".")
        out.append(rotor.dofs.index(part, direction or "x"))
    return out


def readings(rotor, speeds, *, sensors) -> np.ndarray:
    """The complex vibration readings of ``rotor`` at ``speeds``: one per (speed, sensor), m.

    Parameters
    ----------
    rotor : Rotor
        A linear rotor (ball bearings are linearised, :func:`rotorlab.unbalance_response`).
    speeds : array_like
        Balancing speeds, rad/s (> 0).
    sensors : sequence of str
        Parts and directions read, ``"bearing1"`` (``x``) or ``"disc2.y"``.

    Returns
    -------
    ndarray of complex, shape (n_speeds * n_sensors,)
        Speed-major: all sensors at the first speed, then at the next.

    Examples
    --------
    >>> import rotorlab as rl
    >>> readings(rl.paper_rotor("table3"), [300.0], sensors=("bearing1", "disc1.y")).shape
    (2,)
    """
    _checks.rotor("rotor", rotor)
    speeds = _checks.finite_array("speeds", np.atleast_1d(speeds), ndim=1)
    idx = _sensor_indices(rotor, sensors)
    if all(d.eccentricity == 0.0 for d in rotor.discs):
        return np.zeros(len(speeds) * len(idx), dtype=complex)     # a balanced linear rotor does not move
    Q = unbalance_response(rotor, speeds).amplitudes
    return Q[:, idx].reshape(-1)


def influence_coefficients(rotor, speeds, *, planes, sensors, trial_unbalance: complex = DEFAULT_TRIAL_UNBALANCE):
    """The influence coefficients ``A`` from trial-weight runs, m per kg m.

    One run as found and one per plane with ``trial_unbalance`` added there:
    ``A[:, k] = (V_k - V_0) / T``.

    Parameters
    ----------
    rotor : Rotor
    speeds : array_like
        Balancing speeds, rad/s.
    planes : sequence of str
        The discs that take the weights, e.g. ``("disc1", "disc2")``.
    sensors : sequence of str
        See :func:`readings`.
    trial_unbalance : complex
        The trial weight, kg m (nonzero): mass times radius, times ``e^{i phi}``.

    Returns
    -------
    ndarray of complex, shape (n_speeds * n_sensors, n_planes)

    Examples
    --------
    >>> import rotorlab as rl
    >>> influence_coefficients(rl.paper_rotor("table3"), [300.0, 500.0], planes=("disc1",),
    ...                        sensors=("bearing1",)).shape
    (2, 1)
    """
    planes = tuple(planes)
    if not planes:
        raise ValueError("planes must name at least one disc, e.g. ('disc1',)")
    T = complex(trial_unbalance)
    if not np.isfinite(T) or T == 0:
        raise ValueError(f"trial_unbalance must be a finite nonzero complex number (kg m), got {trial_unbalance!r}")
    V0 = readings(rotor, speeds, sensors=sensors)
    columns = []
    for p in planes:
        V = readings(with_unbalance(rotor, {p: T}, add=True), speeds, sensors=sensors)
        columns.append((V - V0) / T)
    return np.stack(columns, axis=1)


def correction_masses(influence, readings_as_found) -> np.ndarray:
    """The correction unbalances ``U_c`` (kg m, one per plane) that cancel the readings: ``A U_c = -V_0``.

    Exact for a square ``A``; the least-squares solution (smallest ``|V_0 + A U_c|``) for more
    readings than planes.

    Parameters
    ----------
    influence : array_like of complex, shape (n_readings, n_planes)
        :func:`influence_coefficients`.
    readings_as_found : array_like of complex, shape (n_readings,)
        :func:`readings` before the correction.

    Examples
    --------
    >>> import numpy as np
    >>> correction_masses(np.array([[2.0j]]), np.array([1.0 + 0j]))
    array([0.+0.5j])
    """
    A = np.atleast_2d(np.asarray(influence, dtype=complex))
    V0 = np.asarray(readings_as_found, dtype=complex).reshape(-1)
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(V0))):
        raise ValueError("influence and readings_as_found must be finite")
    if A.shape[0] != V0.size:
        raise ValueError(f"influence has {A.shape[0]} rows but readings_as_found has {V0.size} values")
    if A.shape[0] < A.shape[1]:
        raise ValueError(f"need at least as many readings ({A.shape[0]}) as planes ({A.shape[1]}): "
                         "add speeds or sensors")
    if np.linalg.matrix_rank(A) < A.shape[1]:
        raise ValueError("influence is rank deficient: the planes cannot be told apart at these speeds and "
                         "sensors (move a sensor, or add a speed)")
    return np.linalg.lstsq(A, -V0, rcond=None)[0]


def as_mass_and_angle(correction, radius: float):
    """A correction unbalance as the mass (kg) at ``radius`` (m) and its angle (degrees, in [0, 360)).

    Examples
    --------
    >>> m, angle = as_mass_and_angle(-5e-4, 0.05)
    >>> round(float(m), 6), float(angle)
    (0.01, 180.0)
    """
    radius = _checks.positive("radius", radius, "m")
    u = np.asarray(correction, dtype=complex)
    return np.abs(u) / radius, np.mod(np.degrees(np.angle(u)), 360.0)


def residual(rotor, correction, speeds, *, planes, sensors) -> np.ndarray:
    """The readings (m, complex) after the correction unbalances are added to the planes.

    Examples
    --------
    >>> import rotorlab as rl
    >>> r = with_unbalance(rl.paper_rotor("table1"), {"disc1": 3e-4})
    >>> A = influence_coefficients(r, [300.0], planes=("disc1",), sensors=("bearing1",))
    >>> U = correction_masses(A, readings(r, [300.0], sensors=("bearing1",)))
    >>> V0 = readings(r, [300.0], sensors=("bearing1",))
    >>> bool(abs(residual(r, U, [300.0], planes=("disc1",), sensors=("bearing1",))[0]) < 1e-10 * abs(V0[0]))
    True
    """
    planes = tuple(planes)
    correction = np.atleast_1d(np.asarray(correction, dtype=complex))
    if correction.size != len(planes):
        raise ValueError(f"correction has {correction.size} values but planes names {len(planes)}")
    corrected = with_unbalance(rotor, dict(zip(planes, correction)), add=True)
    return readings(corrected, speeds, sensors=sensors)
