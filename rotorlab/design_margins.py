"""Critical speeds as a designer reads them: amplification factors and separation margins (API 684 / API 617).

A critical speed matters to a designer by how sharp its peak is and how far it sits from the
speeds the machine runs at. The American Petroleum Institute's rotordynamics tutorial (API RP 684)
and its compressor standard (API 617) put numbers on both:

- the **amplification factor** by the half-power method: on the unbalance response, the peak at
  ``N_c1`` and the two speeds ``N_1 < N_c1 < N_2`` where the amplitude is the peak's
  ``1 / sqrt(2)``; ``AF = N_c1 / (N_2 - N_1)`` (:func:`half_power_band`). For a lightly damped
  single mode ``AF ~ 1 / (2 zeta)``, the dynamic magnification at resonance;
- the **separation margin** of a critical speed from the operating range, in percent of the
  nearer bound of that range (:func:`separation_margin`);
- the **required margin** as a function of ``AF`` (:func:`required_separation_margin`), in the form
  of API 617, 7th edition (2002), on lateral analysis, which API 684, 2nd edition (2005) explains: no
  margin for ``AF < 2.5`` (a critically damped peak), otherwise
  ``SM = min(16, 17 (1 - 1 / (AF - 1.5)))`` % below the minimum operating speed and
  ``SM = min(26, 10 + 17 (1 - 1 / (AF - 1.5)))`` % above the maximum continuous speed.

Examples
--------
>>> import numpy as np
>>> r = np.linspace(0.5, 1.5, 20001)
>>> zeta = 0.05
>>> amplitude = 1 / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)
>>> round(amplification_factor(r, amplitude), 2)     # about 1 / (2 zeta) = 10
9.95
>>> required_separation_margin(2.0), round(required_separation_margin(10.0), 2)
(0.0, 15.0)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _checks

#: Below this amplification factor API 617 calls a peak critically damped and asks no margin.
CRITICALLY_DAMPED_AF = 2.5
#: The caps of the required margin, percent: below the operating range, above it.
MARGIN_CAPS = {"below": 16.0, "above": 26.0}


@dataclass(frozen=True)
class HalfPowerBand:
    """A resonance peak and its half-power band (:func:`half_power_band`).

    Attributes
    ----------
    peak : float
        ``N_c1``: where the amplitude peaks (the unit of the frequency axis given).
    peak_amplitude : float
    lower, upper : float
        ``N_1``, ``N_2``: where the amplitude is ``peak_amplitude / sqrt(2)``, by linear interpolation.
    """

    peak: float
    peak_amplitude: float
    lower: float
    upper: float

    @property
    def amplification_factor(self) -> float:
        """``AF = N_c1 / (N_2 - N_1)``."""
        return self.peak / (self.upper - self.lower)

    @property
    def damping_ratio(self) -> float:
        """The equivalent damping ratio ``1 / (2 AF)`` of a single lightly damped mode."""
        return 1.0 / (2.0 * self.amplification_factor)


def half_power_band(frequency, amplitude, *, near: float = None) -> HalfPowerBand:
    """The peak of a sampled response curve and its half-power points.

    Parameters
    ----------
    frequency : array_like
        Speeds or frequencies, strictly ascending (any unit: the band comes back in it).
    amplitude : array_like
        Response amplitudes there (>= 0), e.g. ``UnbalanceResponse.major_axis("disc1")``.
    near : float, optional
        Take the local peak nearest this frequency (a critical speed); default the highest peak.

    Returns
    -------
    HalfPowerBand

    Raises
    ------
    ValueError
        If the curve does not fall to ``1 / sqrt(2)`` of the peak on both sides within the data
        (widen the speed range), or the inputs are not finite.

    Examples
    --------
    >>> band = half_power_band([1.0, 2.0, 3.0, 4.0, 5.0], [0.1, 0.5, 1.0, 0.5, 0.1])
    >>> band.peak, round(band.lower, 4), round(band.upper, 4)
    (3.0, 2.4142, 3.5858)
    """
    f = _checks.finite_array("frequency", frequency, ndim=1)
    a = _checks.finite_array("amplitude", amplitude, ndim=1)
    if f.shape != a.shape or f.size < 3:
        raise ValueError(f"frequency and amplitude must have the same length, at least 3, got {f.size} and {a.size}")
    if np.any(np.diff(f) <= 0):
        raise ValueError("frequency must be strictly ascending")
    if np.any(a < 0):
        raise ValueError("amplitude must be >= 0 (take the modulus of a complex response)")
    if near is None:
        k = int(np.argmax(a))
    else:
        near = _checks.finite("near", near)
        interior = np.nonzero((a[1:-1] >= a[:-2]) & (a[1:-1] >= a[2:]))[0] + 1
        if interior.size == 0:
            raise ValueError("amplitude has no interior peak to take near the frequency given")
        k = int(interior[np.argmin(np.abs(f[interior] - near))])
    level = a[k] / np.sqrt(2.0)
    below = np.nonzero(a[:k] < level)[0]
    above = np.nonzero(a[k + 1:] < level)[0]
    if below.size == 0 or above.size == 0:
        raise ValueError("the response does not fall to 1/sqrt(2) of its peak on both sides within the "
                         "frequency range: widen the range (or refine it) around the peak")
    i = below[-1]                      # a[i] < level <= a[i + 1]
    j = k + 1 + above[0]               # a[j - 1] >= level > a[j]
    lower = f[i] + (level - a[i]) * (f[i + 1] - f[i]) / (a[i + 1] - a[i])
    upper = f[j - 1] + (a[j - 1] - level) * (f[j] - f[j - 1]) / (a[j - 1] - a[j])
    return HalfPowerBand(peak=float(f[k]), peak_amplitude=float(a[k]), lower=float(lower), upper=float(upper))


def amplification_factor(frequency, amplitude, *, near: float = None) -> float:
    """API 684's amplification factor ``AF = N_c1 / (N_2 - N_1)`` by the half-power method.

    See :func:`half_power_band` for the parameters.

    Examples
    --------
    >>> round(amplification_factor([1.0, 2.0, 3.0, 4.0, 5.0], [0.1, 0.5, 1.0, 0.5, 0.1]), 3)
    2.561
    """
    return half_power_band(frequency, amplitude, near=near).amplification_factor


def required_separation_margin(af: float, *, side: str = "below") -> float:
    """The separation margin, percent, that API 617 (7th ed.) asks of a critical speed.

    Parameters
    ----------
    af : float
        Amplification factor of the critical speed (> 0).
    side : {"below", "above"}
        Whether the critical speed lies below the minimum operating speed or above the maximum
        continuous speed.

    Returns
    -------
    float
        0 for ``AF < 2.5``; else ``min(16, 17 (1 - 1 / (AF - 1.5)))`` below, and
        ``min(26, 10 + 17 (1 - 1 / (AF - 1.5)))`` above.

    Examples
    --------
    >>> round(required_separation_margin(5.0, side="above"), 3)
    22.143
    """
    af = _checks.positive("af", af)
    _checks.choice("side", side, set(MARGIN_CAPS))
    if af < CRITICALLY_DAMPED_AF:
        return 0.0
    base = 17.0 * (1.0 - 1.0 / (af - 1.5))
    return float(min(MARGIN_CAPS[side], base + (10.0 if side == "above" else 0.0)))


def separation_margin(critical_speed: float, operating_range) -> float:
    """The margin of a critical speed from an operating range, percent of the nearer bound.

    Parameters
    ----------
    critical_speed : float
        rad/s (or any speed unit, the same as the range), > 0.
    operating_range : (float, float)
        Minimum operating and maximum continuous speeds, ``0 < low < high``.

    Returns
    -------
    float
        ``100 (low - N_c) / low`` below the range, ``100 (N_c - high) / high`` above it; inside the
        range, minus the smaller of the two distances (a negative margin: the machine runs on
        the critical speed).

    Examples
    --------
    >>> separation_margin(800.0, (1000.0, 2000.0)), separation_margin(2500.0, (1000.0, 2000.0))
    (20.0, 25.0)
    >>> separation_margin(1100.0, (1000.0, 2000.0))
    -10.0
    """
    nc = _checks.positive("critical_speed", critical_speed)
    lo, hi = _checks.sequence("operating_range", operating_range, 2)
    lo, hi = _checks.positive("operating_range[0]", lo), _checks.positive("operating_range[1]", hi)
    if not hi > lo:
        raise ValueError(f"operating_range must be (low, high) with high > low, got {operating_range!r}")
    if nc <= lo:
        return float(100.0 * (lo - nc) / lo)
    if nc >= hi:
        return float(100.0 * (nc - hi) / hi)
    return float(-100.0 * min((nc - lo) / lo, (hi - nc) / hi))


@dataclass(frozen=True)
class SeparationCheck:
    """One critical speed against an operating range (:func:`separation_check`).

    Attributes
    ----------
    critical_speed, amplification_factor : float
    side : str
        ``"below"``, ``"above"`` or ``"inside"`` the operating range.
    margin, required : float
        Percent: the margin there is (:func:`separation_margin`) and the one API 617 asks
        (:func:`required_separation_margin`; for a critical speed inside the range, the larger
        of the two sides').
    """

    critical_speed: float
    amplification_factor: float
    side: str
    margin: float
    required: float

    @property
    def passes(self) -> bool:
        """Whether the margin is at least the required one (a peak with ``AF < 2.5`` always passes)."""
        return self.required == 0.0 or self.margin >= self.required


def separation_check(critical_speed: float, af: float, operating_range) -> SeparationCheck:
    """A critical speed with amplification factor ``af`` against ``operating_range`` (API 617).

    Examples
    --------
    >>> c = separation_check(800.0, 8.0, (1000.0, 2000.0))
    >>> c.side, c.passes
    ('below', True)
    >>> separation_check(1100.0, 8.0, (1000.0, 2000.0)).passes
    False
    """
    margin = separation_margin(critical_speed, operating_range)
    lo, hi = operating_range
    side = "below" if critical_speed <= lo else "above" if critical_speed >= hi else "inside"
    required = (max(required_separation_margin(af, side="below"), required_separation_margin(af, side="above"))
                if side == "inside" else required_separation_margin(af, side=side))
    return SeparationCheck(float(critical_speed), float(af), side, margin, required)
