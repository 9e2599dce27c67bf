"""How a ball bearing shares its load among the balls: ball loads at a rotor state, and Stribeck's ratio.

:func:`relative_displacement` is the shaft node minus its outer ring at a state of the rotor (a
static equilibrium, or any object with ``displacement(part, dof)``), the displacement that
compresses the balls; :func:`ball_loads_at` gives the angle and Hertz load of every ball there
(:meth:`rotorlab.bearing.BallBearing.ball_loads`). :func:`load_share` presses a bearing straight
down, with a ball at the bottom, until it carries a given radial load, and returns
``N_b Q_max / F_r``, the most loaded ball's load over an equal share, with the number of loaded
balls; :func:`stribeck_load_share` is its many-ball, no-clearance limit
``2 pi / B(1/2, 7/4) = 4.37`` (Stribeck's).

Teaching machinery for the chapter *The ball bearing*: no solver imports it.

Examples
--------
>>> from rotorlab.bearing import BallBearing
>>> b = BallBearing(1, "ring1", n_balls=9, contact_stiffness=5e9, clearance=0.0,
...                 inner_race_radius=0.0201, outer_race_radius=0.0439)
>>> share, n_loaded = load_share(b, 200.0)
>>> round(share, 2), n_loaded, round(stribeck_load_share(), 2)
(4.39, 5, 4.37)
"""
from __future__ import annotations

import math

import numpy as np
from scipy import optimize, special

from . import _checks
from .bearing import BallBearing


def _bearing(value) -> BallBearing:
    if not isinstance(value, BallBearing):
        raise ValueError(f"bearing must be a rotorlab BallBearing, got {type(value).__name__}")
    return value


def relative_displacement(state, bearing) -> tuple:
    """Shaft node minus outer ring, ``(x, y)`` in m, of ``bearing`` at ``state``.

    Parameters
    ----------
    state : Equilibrium
        A :class:`rotorlab.Equilibrium`, or anything else with ``displacement(part, dof)`` in m.
    bearing : BallBearing
        One of the rotor's ball bearings (its ``name`` and ``ring`` are parts of the state).

    Examples
    --------
    >>> import rotorlab as rl
    >>> rotor = rl.paper_rotor("table3")
    >>> x, y = relative_displacement(rl.static_equilibrium(rotor), rotor.ball_bearings[0])
    >>> bool(y < -rotor.ball_bearings[0].clearance)          # pressed down through the clearance
    True
    """
    bearing = _bearing(bearing)
    if not callable(getattr(state, "displacement", None)):
        raise ValueError(f"state must have a displacement(part, dof) method, got {type(state).__name__}")
    return tuple(float(state.displacement(bearing.name, d) - state.displacement(bearing.ring, d))
                 for d in ("x", "y"))


def ball_loads_at(state, bearing):
    """Angles (rad) and Hertz loads (N) of the balls of ``bearing`` at ``state``, cage at ``state.cage_angle``.

    Eqs. (compression) and (Hertz) of the bearing chapter at :func:`relative_displacement`; minus
    their vector sum is the bearing's contact force at the state.

    Examples
    --------
    >>> import rotorlab as rl
    >>> rotor = rl.paper_rotor("table3")
    >>> eq = rl.static_equilibrium(rotor)
    >>> theta, Q = ball_loads_at(eq, rotor.ball_bearings[0])
    >>> F = -np.array([np.sum(Q * np.cos(theta)), np.sum(Q * np.sin(theta))])
    >>> bool(np.allclose(F, eq.contact_forces["bearing1"], atol=1e-9))
    True
    """
    x, y = relative_displacement(state, bearing)
    cage = _checks.finite("state.cage_angle", getattr(state, "cage_angle", 0.0))
    return bearing.ball_loads(x, y, cage_angle=cage)


def load_share(bearing, radial_load: float) -> tuple:
    """``N_b Q_max / F_r`` and the number of loaded balls under a vertical load, a ball at the bottom.

    The shaft is pushed straight down (``-y``) until the bearing's upward force equals
    ``radial_load``; the most loaded ball's load ``Q_max`` over the equal share ``F_r / N_b``
    says how unevenly the balls share the load (1 for a perfectly even share; ``N_b`` when one
    ball carries it all).

    Parameters
    ----------
    bearing : BallBearing
    radial_load : float
        ``F_r``, N (> 0).

    Returns
    -------
    share : float
    n_loaded : int

    Examples
    --------
    >>> from rotorlab.bearing import BallBearing
    >>> b = BallBearing(1, "ring1", n_balls=9, contact_stiffness=5e9, clearance=5e-5,
    ...                 inner_race_radius=0.0201, outer_race_radius=0.0439)
    >>> share, n_loaded = load_share(b, 10.0)      # a light load: the bottom ball carries it alone
    >>> round(share, 9), n_loaded
    (9.0, 1)
    """
    bearing = _bearing(bearing)
    F_r = _checks.positive("radial_load", radial_load, "N")
    cage = 1.5 * math.pi                                              # ball 1 at 270 degrees
    gap = lambda s: bearing.force(0.0, -s, cage_angle=cage)[1] - F_r
    d = optimize.brentq(gap, bearing.clearance, bearing.clearance + 1e-3, xtol=1e-15)
    _, Q = bearing.ball_loads(0.0, -d, cage_angle=cage)
    return float(bearing.n_balls * Q.max() / F_r), int(np.sum(Q > 0))


def stribeck_load_share() -> float:
    """``2 pi / B(1/2, 7/4)``: ``N_b Q_max / F_r`` of a bearing without clearance and with many balls.

    Examples
    --------
    >>> round(stribeck_load_share(), 3)
    4.37
    """
    return float(2 * np.pi / special.beta(0.5, 1.75))
