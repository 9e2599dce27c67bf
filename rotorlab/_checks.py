"""Input validation shared by every rotorlab module.

Each check raises a :class:`ValueError` that names the parameter and states
its allowed range, so that a reader who mistypes a slider value is told what
went wrong in words, never with a NaN three calls later.
"""
from __future__ import annotations

import math

import numpy as np


def finite(name: str, value) -> float:
    """Return ``value`` as a float, or raise if it is NaN, inf or not a number."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return x


def positive(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float that is finite and > 0."""
    x = finite(name, value)
    if x <= 0.0:
        raise ValueError(f"{name} must be > 0{(' ' + unit) if unit else ''}, got {value!r}")
    return x


def non_negative(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float that is finite and >= 0."""
    x = finite(name, value)
    if x < 0.0:
        raise ValueError(f"{name} must be >= 0{(' ' + unit) if unit else ''}, got {value!r}")
    return x


def in_range(name: str, value, low: float, high: float, *, low_open=False, high_open=False) -> float:
    """Return ``value`` as a float inside the interval given by ``low`` and ``high``."""
    x = finite(name, value)
    lo_ok = x > low if low_open else x >= low
    hi_ok = x < high if high_open else x <= high
    if not (lo_ok and hi_ok):
        lb = "(" if low_open else "["
        hb = ")" if high_open else "]"
        raise ValueError(f"{name} must lie in {lb}{low:g}, {high:g}{hb}, got {value!r}")
    return x


def integer(name: str, value, minimum: int = None, maximum: int = None) -> int:
    """Return ``value`` as an int, checking that it is integral and within bounds."""
    if isinstance(value, bool):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an integer, got {value!r}") from None
    if not math.isfinite(x) or x != int(x):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    n = int(x)
    if minimum is not None and n < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {value!r}")
    if maximum is not None and n > maximum:
        raise ValueError(f"{name} must be <= {maximum}, got {value!r}")
    return n


def finite_array(name: str, values, ndim: int = None) -> np.ndarray:
    """Return ``values`` as a float array with no NaN or inf entries."""
    try:
        a = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an array of real numbers") from None
    if ndim is not None and a.ndim != ndim:
        raise ValueError(f"{name} must be a {ndim}-D array, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must contain only finite values (no NaN or inf)")
    return a


def choice(name: str, value, allowed) -> str:
    """Return ``value`` if it is one of ``allowed``."""
    if value not in allowed:
        raise ValueError(f"{name} must be one of {sorted(allowed)}, got {value!r}")
    return value
