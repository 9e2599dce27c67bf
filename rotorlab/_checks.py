"""Input validation shared by every rotorlab module.

Each check raises a :class:`ValueError` that names the parameter and states
its allowed range, so that a reader who mistypes a slider value is told what
went wrong in words, never with a NaN three calls later.
"""
from __future__ import annotations

import math

import numpy as np


def _not_number(value) -> bool:
    """Booleans, complex numbers and strings are not accepted where a real number is expected
    (``float("0.1")`` would read a string; a slider or a typo should not)."""
    return isinstance(value, (bool, np.bool_, complex, np.complexfloating, str, bytes)) or value is None


def finite(name: str, value) -> float:
    """Return ``value`` as a float, or raise if it is NaN, inf, a bool or not a real number."""
    if _not_number(value):
        raise ValueError(f"{name} must be a real number, got {value!r}")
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
    if _not_number(value):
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


_KIND_NAMES = {"c": "complex", "b": "boolean", "U": "text", "S": "text"}


def finite_array(name: str, values, ndim: int = None) -> np.ndarray:
    """Return ``values`` as a float array with no NaN or inf entries."""
    if values is None or isinstance(values, (str, bytes)):
        raise ValueError(f"{name} must be an array of real numbers, got {values!r}")
    try:
        kind = np.asarray(values).dtype.kind
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an array of real numbers") from None
    if kind in "cbUS":
        raise ValueError(f"{name} must be an array of real numbers, got {_KIND_NAMES[kind]} values")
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


def flag(name: str, value) -> bool:
    """Return ``value`` if it is a real bool (``True``/``False`` or a numpy bool), else raise."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def sequence(name: str, values, length: int = None) -> tuple:
    """Return ``values`` as a tuple (a list, tuple or 1-D array; not a string, scalar or None)."""
    if isinstance(values, np.ndarray) and values.ndim == 1:
        values = values.tolist()
    if not isinstance(values, (list, tuple)):
        what = f"{length} entries" if length is not None else "entries"
        raise ValueError(f"{name} must be a sequence (list or tuple) of {what}, got {values!r}")
    if length is not None and len(values) != length:
        raise ValueError(f"{name} must have {length} entries, got {len(values)}")
    return tuple(values)


def node(name: str, value, n_nodes: int = None) -> int:
    """Return a shaft node number: a true integer (not a float or bool), >= 1 (and <= ``n_nodes``)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        where = f" in [1, {n_nodes}]" if n_nodes else " >= 1"
        raise ValueError(f"{name} must be an integer node number{where}, got {value!r}")
    return integer(name, value, minimum=1, maximum=n_nodes)


#: Plausible range ``(low, high, unit)`` of every physical parameter of the model. A value
#: outside it is rejected when the rotor is built: it would turn into inf or NaN inside the
#: matrices, or describe no machine this model applies to. The ranges are wide (several
#: decades around the paper's rotor, wide enough for the limiting cases the tests use: a
#: nearly massless shaft, nearly rigid bearings, a nearly rigid shaft).
PLAUSIBLE = {
    "length": (1e-4, 10.0, "m"),
    "outer_radius": (1e-4, 2.0, "m"),
    "inner_radius": (0.0, 2.0, "m"),
    "density": (1e-6, 1e6, "kg/m^3"),
    "youngs_modulus": (1e3, 1e18, "Pa"),
    "mass": (1e-6, 1e5, "kg"),
    "diametral_inertia": (1e-9, 1e5, "kg m^2"),
    "polar_inertia": (1e-9, 1e5, "kg m^2"),
    "eccentricity": (0.0, 1e-2, "m"),
    "stiffness": (1e-3, 1e15, "N/m"),
    "damping": (0.0, 1e8, "N s/m"),
    "support_stiffness": (1e-3, 1e15, "N/m"),
    "support_damping": (0.0, 1e8, "N s/m"),
    "contact_stiffness": (1e3, 1e15, "N/m^1.5"),
    "clearance": (0.0, 1e-3, "m"),
    "inner_race_radius": (1e-4, 2.0, "m"),
    "outer_race_radius": (1e-4, 2.0, "m"),
    "n_balls": (1, 200, ""),
    "gravity": (0.0, 1000.0, "m/s^2"),
    "yaw_rate": (-100.0, 100.0, "rad/s"),
    "rate": (-100.0, 100.0, "rad/s"),        # any casing rate (yaw, pitch, roll); a fighter rolls at a few
                                             # rad/s, and the book exaggerates a roll to 20 rad/s to show it
    "angular_frequency": (1e-3, 1e7, "rad/s"),   # a natural frequency (Rayleigh damping's basis)          # any angular rate of the casing (yaw, pitch, roll)
    "angular_acceleration": (-1e3, 1e3, "rad/s^2"),
    "time": (0.0, 1e6, "s"),
    "position": (-1e3, 1e3, "m"),
    "speed": (0.0, 2e4, "rad/s"),
    "H": (-100.0, 100.0, ""),
}


def plausible(name: str, value, quantity: str = None) -> float:
    """Return ``value`` as a float inside the plausible range of ``quantity`` (default ``name``).

    ``name`` is what the message calls the parameter (e.g. ``"disc_masses[0]"``);
    ``quantity`` picks the range in :data:`PLAUSIBLE` (e.g. ``"mass"``).

    Examples
    --------
    >>> plausible("clearance", 5e-5)
    5e-05
    >>> plausible("ring_mass", 1e300, "mass")
    Traceback (most recent call last):
    ...
    ValueError: ring_mass must lie in [1e-06, 100000] kg (plausible range for mass), got 1e+300
    """
    low, high, unit = PLAUSIBLE[quantity or name]
    x = finite(name, value)
    if not low <= x <= high:
        what = quantity or name
        raise ValueError(f"{name} must lie in [{low:g}, {high:g}]{(' ' + unit) if unit else ''} "
                         f"(plausible range for {what.replace('_', ' ')}), "
                         f"got {value!r}")
    return x


def angles(name: str, value, count: int) -> np.ndarray:
    """One angle per ball bearing (rad): a number for all, or ``count`` numbers, finite.

    Examples
    --------
    >>> angles("cage_angles", 0.5, 2).tolist()
    [0.5, 0.5]
    >>> angles("cage_angles", [0.1, 0.2, 0.3], 2)
    Traceback (most recent call last):
    ...
    ValueError: cage_angles must be one angle or 2 angles (one per ball bearing), rad; got shape (3,)
    """
    a = finite_array(name, value)
    if a.ndim > 1 or (a.ndim == 1 and a.size not in (1, count)):
        raise ValueError(f"{name} must be one angle or {count} angles (one per ball bearing), rad; "
                         f"got shape {a.shape}")
    return np.broadcast_to(a.reshape(-1) if a.ndim else a, (count,)).astype(float).copy()


def rotor(name: str, value, needs=None, *, contract: bool = True):
    """Raise unless ``value`` is a model: it fills the contract of :class:`rotorlab.model.Model`
    (a :class:`rotorlab.Rotor`, a :class:`rotorlab.JeffcottRotor`), and has the members ``needs``
    that the caller uses beyond it. ``contract=False`` asks only for ``needs`` (a sweep, which hands
    the model to a simulator of the caller's choice, needs only ``with_parameter``).

    Examples
    --------
    >>> class Half:
    ...     dofs, n_dof = None, 3
    >>> rotor("rotor", Half())
    Traceback (most recent call last):
    ...
    ValueError: rotor must be a rotorlab model (e.g. rotorlab.paper_rotor('table3')), got Half, which lacks ball_bearings, gravity, equations_at, check_displacement, rest_state
    """
    from .model import MEMBERS          # the contract, written once (rotorlab.model imports nothing of ours)
    wanted = (tuple(MEMBERS) if contract else ()) + tuple(needs or ())
    lacking = [] if value is None else [a for a in wanted if not hasattr(value, a)]
    if value is None or isinstance(value, (str, bytes, int, float)) or lacking:
        why = f", which lacks {', '.join(lacking)}" if lacking and value is not None else ""
        raise ValueError(f"{name} must be a rotorlab model (e.g. rotorlab.paper_rotor('table3')), "
                         f"got {type(value).__name__}{why}")
    return value


def check_newmark_parameters(beta, gamma):
    """Validate the Newmark parameters: ``beta`` in (0, 1/2], ``gamma`` in [1/2, 1].

    Returns ``(beta, gamma)`` as floats.

    Examples
    --------
    >>> check_newmark_parameters(0.25, 0.5)
    (0.25, 0.5)
    """
    beta = in_range("beta", beta, 0.0, 0.5, low_open=True)
    gamma = in_range("gamma", gamma, 0.5, 1.0)
    return beta, gamma
