"""Hertzian ball bearing with radial clearance and cage rotation.

Between a shaft node (inner race) and its outer ring, ``N_b`` balls sit at the
angles ``theta_j = omega_cage t + 2 pi (j - 1) / N_b`` with the cage speed
``omega_cage = omega R_i / (R_i + R_o)`` (pure rolling, outer ring fixed; the
paper's printed formula lost its parentheses). With ``x, y`` the shaft-minus-ring
displacement, ball ``j`` is compressed by
``delta_j = x cos theta_j + y sin theta_j - delta_0`` and carries the Hertz force
``k_c delta_j^n`` only while ``delta_j > 0``, with the exponent
``n = HERTZ_EXPONENT = 1.5`` of a point contact.

The law of one contact is written once, readable, in :func:`hertz_load` and
:func:`hertz_load_slope` (plain numpy, the exponent a parameter), and once
compiled, in :func:`hertz_load_kernel` (numba, for the time integrator, which
cannot call numpy per ball at speed). Everything else sums these over the
balls: :func:`hertz_ball_loads`, :func:`hertz_contact_force`,
:func:`hertz_contact_tangent` and :func:`hertz_contact` (the reference) and
:func:`contact_kernel_row` (compiled, force and tangent stiffness together).
The tests check them against each other, against finite differences and
against a hand-worked radial case.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from . import _checks
from ._errors import renamed_options

#: Exponent ``n`` of the Hertz law ``Q = k_c delta^n`` of a ball on its raceways (a point contact).
#: The compiled kernel reads it when numba compiles it: changing it later changes only the numpy functions.
HERTZ_EXPONENT = 1.5


@dataclass(frozen=True)
class BallBearing:
    """Ball bearing joining a shaft node to a bearing outer ring.

    Parameters
    ----------
    node : int
        Shaft node of the inner race (1-based).
    ring : str
        Name of the :class:`rotorlab.elements.BearingRing` that carries the outer race.
    n_balls : int
        Number of balls ``N_b`` (>= 1).
    contact_stiffness : float
        Hertz contact constant ``k_c`` (the paper's ``K_b``), N/m^1.5 (> 0).
    clearance : float
        Radial clearance ``delta_0``, m (>= 0).
    inner_race_radius, outer_race_radius : float
        Raceway radii ``R_i < R_o``, m.
    name : str, optional
        ``"bearing1"``...; set by the assembly if empty.

    Examples
    --------
    >>> b = BallBearing(1, "ring1", n_balls=9, contact_stiffness=5e9, clearance=5e-5,
    ...                 inner_race_radius=0.0201, outer_race_radius=0.0439)
    >>> round(b.cage_speed(1000.0), 3)        # rad/s
    314.062
    >>> round(b.vc_frequency(1000.0), 2)      # rad/s, N_b * omega_cage
    2826.56
    """

    node: int
    ring: str
    n_balls: int
    contact_stiffness: float
    clearance: float
    inner_race_radius: float
    outer_race_radius: float
    name: str = ""

    def __post_init__(self):
        _checks.integer("node", self.node, minimum=1)
        object.__setattr__(self, "n_balls", _checks.integer("n_balls", self.n_balls, minimum=1))
        _checks.positive("contact_stiffness", self.contact_stiffness, "N/m^1.5")
        _checks.non_negative("clearance", self.clearance, "m")
        _checks.positive("inner_race_radius", self.inner_race_radius, "m")
        _checks.positive("outer_race_radius", self.outer_race_radius, "m")
        if not self.inner_race_radius < self.outer_race_radius:
            raise ValueError(
                "inner_race_radius must be < outer_race_radius "
                f"({self.outer_race_radius:g} m), got {self.inner_race_radius!r}")

    @property
    def cage_ratio(self) -> float:
        """``R_i / (R_i + R_o)``: cage speed per unit shaft speed."""
        return self.inner_race_radius / (self.inner_race_radius + self.outer_race_radius)

    def cage_speed(self, speed: float) -> float:
        """Cage angular speed ``omega R_i / (R_i + R_o)``, rad/s, for shaft speed ``speed`` (rad/s)."""
        return self.cage_ratio * speed

    def vc_frequency(self, speed: float) -> float:
        """Varying-compliance frequency ``N_b omega_cage``, rad/s."""
        return self.n_balls * self.cage_speed(speed)

    def vc_ratio(self) -> float:
        """Varying-compliance frequency in multiples of the rotation frequency (``N_b R_i/(R_i+R_o)``)."""
        return self.n_balls * self.cage_ratio

    @renamed_options(cage_angle0="cage_angle")
    def ball_angles(self, t: float, speed: float, cage_angle: float = 0.0):
        """Ball angles ``theta_j`` (rad) at time ``t`` for shaft speed ``speed``."""
        base = cage_angle + self.cage_speed(speed) * t
        return [base + 2.0 * math.pi * j / self.n_balls for j in range(self.n_balls)]

    # ------------------------------------------------------------ contact law
    @renamed_options(cage_angle0="cage_angle")
    def force(self, x: float, y: float, t: float = 0.0, speed: float = 0.0, cage_angle: float = 0.0):
        """Contact force on the shaft, N, for shaft-minus-ring displacement ``(x, y)``, m.

        The ring carries the equal and opposite force. See :func:`hertz_contact_force`.

        Examples
        --------
        >>> b = BallBearing(1, "ring1", 9, 5e9, 5e-5, 0.0201, 0.0439)
        >>> [abs(float(f)) for f in b.force(0.0, 0.0)]   # inside the clearance
        [0.0, 0.0]
        """
        angles = self.ball_angles(t, speed, cage_angle)
        return hertz_contact_force(x, y, angles, self.contact_stiffness, self.clearance)

    @renamed_options(cage_angle0="cage_angle")
    def ball_loads(self, x: float, y: float, t: float = 0.0, speed: float = 0.0, cage_angle: float = 0.0):
        """Angles (rad) and Hertz loads (N) of the balls for shaft-minus-ring displacement ``(x, y)``, m.

        See :func:`hertz_ball_loads`; :meth:`force` is minus their vector sum.

        Examples
        --------
        >>> b = BallBearing(1, "ring1", 4, 1e9, 1e-5, 0.02, 0.04)
        >>> angles, loads = b.ball_loads(1.5e-5, 0.0)
        >>> np.round(loads, 4).tolist()                  # only the ball at theta = 0 is compressed
        [11.1803, 0.0, 0.0, 0.0]
        """
        angles = np.asarray(self.ball_angles(t, speed, cage_angle), dtype=float)
        return angles, hertz_ball_loads(x, y, angles, self.contact_stiffness, self.clearance)

    @renamed_options(cage_angle0="cage_angle")
    def tangent_stiffness(self, x: float, y: float, t: float = 0.0, speed: float = 0.0,
                          cage_angle: float = 0.0) -> np.ndarray:
        """Tangent stiffness ``-dF/d(x, y)``, 2 x 2, N/m (see :func:`hertz_contact_tangent`)."""
        angles = self.ball_angles(t, speed, cage_angle)
        return hertz_contact_tangent(x, y, angles, self.contact_stiffness, self.clearance)

    def vertical_curves(self, displacements, cage_angles):
        """Vertical force (N, up) and ``k_yy`` (N/m) with the shaft pushed straight down.

        :meth:`force` (y component) and :meth:`tangent_stiffness` (``[1, 1]``) at ``(0, -d)`` for every
        downward displacement ``d`` (m) and cage angle (rad), evaluated on the whole grid at once:
        the bearing chapter's force and stiffness curves. Returns two arrays of shape
        ``(len(cage_angles), len(displacements))``.

        Examples
        --------
        >>> b = BallBearing(1, "ring1", 4, 1e9, 1e-5, 0.02, 0.04)
        >>> force, k_yy = b.vertical_curves([2e-5], [-math.pi / 2])   # a ball at the bottom, 10 µm in
        >>> np.round(force, 4).tolist(), np.round(k_yy, 1).tolist()
        ([[31.6228]], [[4743416.5]])
        """
        d = np.asarray(displacements, dtype=float)
        theta = (np.asarray(cage_angles, dtype=float)[:, None, None]
                 + 2 * np.pi * np.arange(self.n_balls)[None, None, :] / self.n_balls)
        sin = np.sin(theta)
        compression = np.clip(-d[None, :, None] * sin - self.clearance, 0.0, None)
        force = -np.sum(hertz_load(compression, self.contact_stiffness) * sin, axis=2)
        stiffness = np.sum(hertz_load_slope(compression, self.contact_stiffness) * sin**2, axis=2)
        return force, stiffness


def hertz_load(compression, contact_stiffness, exponent=HERTZ_EXPONENT):
    """Hertz load ``Q = k_c max(delta, 0)^n`` of a contact compressed by ``delta``, N (reference).

    Parameters
    ----------
    compression : float or array_like
        ``delta``, m; a contact with ``delta <= 0`` is open and carries nothing.
    contact_stiffness : float
        ``k_c``, N/m^n.
    exponent : float, optional
        ``n`` (>= 1): :data:`HERTZ_EXPONENT` = 1.5 for a ball (point contact).

    Returns
    -------
    ndarray
        ``Q``, N, the shape of ``compression``.

    Examples
    --------
    >>> hertz_load([5e-6, -1e-6], 1e9).round(4).tolist()          # 1e9 * (5e-6)^1.5
    [11.1803, 0.0]
    >>> float(hertz_load(2e-6, 1e6, exponent=1.0))                 # a linear spring
    2.0
    """
    _checks.in_range("exponent", exponent, 1.0, math.inf)
    delta = np.asarray(compression, dtype=float)
    pressed = np.where(delta > 0.0, delta, 0.0)
    # delta * delta^(n - 1): for n = 1.5 one square root, the operations of hertz_load_kernel
    return contact_stiffness * pressed * pressed ** (exponent - 1.0)


def hertz_load_slope(compression, contact_stiffness, exponent=HERTZ_EXPONENT):
    """Contact stiffness ``dQ/d delta = n k_c max(delta, 0)^(n - 1)`` of :func:`hertz_load`, N/m.

    Zero for an open contact (``delta <= 0``), also when ``n = 1``.

    Examples
    --------
    >>> hertz_load_slope([5e-6, 0.0], 1e9).round(2).tolist()       # 1.5e9 * (5e-6)^0.5
    [3354101.97, 0.0]
    """
    _checks.in_range("exponent", exponent, 1.0, math.inf)
    delta = np.asarray(compression, dtype=float)
    pressed = np.where(delta > 0.0, delta, 0.0)
    return np.where(delta > 0.0, exponent * contact_stiffness * pressed ** (exponent - 1.0), 0.0)


@njit(cache=True, fastmath={"reassoc", "contract"})
def hertz_load_kernel(compression, contact_stiffness, exponent):
    """Compiled :func:`hertz_load` and :func:`hertz_load_slope` of one contact: ``(Q, dQ/d delta)``.

    Both are ``k_c delta delta^(n - 1)`` and ``n k_c delta^(n - 1)``, as in the numpy
    functions; for the ball exponent 1.5 the power is a square root (a general power
    costs several times as much in the integrator's inner loop).

    Examples
    --------
    >>> [round(v, 2) for v in hertz_load_kernel(5e-6, 1e9, 1.5)]
    [11.18, 3354101.97]
    """
    if compression <= 0.0:
        return 0.0, 0.0
    power = math.sqrt(compression) if exponent == 1.5 else compression ** (exponent - 1.0)
    return contact_stiffness * compression * power, exponent * contact_stiffness * power


def hertz_ball_loads(x, y, ball_angles, contact_stiffness, clearance):
    """Hertz load ``Q_j = k_c max(delta_j, 0)^1.5`` of each ball, N (reference, plain numpy).

    ``delta_j = x cos theta_j + y sin theta_j - clearance`` for the shaft-minus-ring
    displacement ``(x, y)``, m, and the ball angles ``theta_j``, rad; the law is
    :func:`hertz_load`.

    Examples
    --------
    >>> hertz_ball_loads(1.5e-5, 0.0, [0.0, np.pi], 1e9, 1e-5).round(4).tolist()
    [11.1803, 0.0]
    """
    theta = np.asarray(ball_angles, dtype=float)
    return hertz_load(x * np.cos(theta) + y * np.sin(theta) - clearance, contact_stiffness)


def hertz_contact_force(x, y, ball_angles, contact_stiffness, clearance):
    """Hertz contact force of a ball bearing on the shaft (reference, plain numpy).

    Ball ``j`` at angle ``theta_j`` is compressed by
    ``delta_j = x cos theta_j + y sin theta_j - clearance`` and pushes back with
    ``contact_stiffness * delta_j^1.5`` only while ``delta_j > 0`` (:func:`hertz_load`)::

        F = -k_c sum_j delta_j^1.5 H(delta_j) [cos theta_j, sin theta_j]

    Parameters
    ----------
    x, y : float
        Shaft node minus outer ring displacement, m.
    ball_angles : array_like
        ``theta_j``, rad.
    contact_stiffness : float
        ``k_c``, N/m^1.5.
    clearance : float
        Radial clearance ``delta_0``, m.

    Returns
    -------
    ndarray, shape (2,)
        ``[F_x, F_y]`` on the shaft, N.

    Examples
    --------
    >>> f = hertz_contact_force(1.5e-5, 0.0, [0.0, np.pi], 1e9, 1e-5)   # ball 1 compressed 5 um
    >>> round(float(f[0]), 6), abs(round(float(f[1]), 6))
    (-11.18034, 0.0)
    """
    theta = np.asarray(ball_angles, dtype=float)
    load = hertz_ball_loads(x, y, theta, contact_stiffness, clearance)
    return -np.array([np.sum(load * np.cos(theta)), np.sum(load * np.sin(theta))])


def hertz_contact_tangent(x, y, ball_angles, contact_stiffness, clearance):
    """Analytic tangent stiffness ``-dF/d(x, y)`` of :func:`hertz_contact_force`, N/m.

    ``K_t = sum_j k_j [c_j, s_j]^T [c_j, s_j]`` with ``c_j, s_j = cos, sin theta_j`` and
    ``k_j = 1.5 k_c delta_j^0.5 H(delta_j)`` (:func:`hertz_load_slope`): symmetric and
    positive semi-definite.

    Examples
    --------
    >>> np.round(hertz_contact_tangent(1.5e-5, 0.0, [0.0, np.pi], 1e9, 1e-5), 2)
    array([[3354101.97,       0.  ],
           [      0.  ,       0.  ]])
    """
    theta = np.asarray(ball_angles, dtype=float)
    cos, sin = np.cos(theta), np.sin(theta)
    k = hertz_load_slope(x * cos + y * sin - clearance, contact_stiffness)
    return np.array([[np.sum(k * cos * cos), np.sum(k * cos * sin)],
                     [np.sum(k * cos * sin), np.sum(k * sin * sin)]])


def hertz_contact(x, y, ball_angles, contact_stiffness, clearance):
    """Force (on the shaft) and tangent stiffness together: ``(F, K_t)``, as the two functions above.

    Examples
    --------
    >>> F, Kt = hertz_contact(1.5e-5, 0.0, [0.0, np.pi], 1e9, 1e-5)
    >>> round(float(F[0]), 6), round(float(Kt[0, 0]), 2)
    (-11.18034, 3354101.97)
    """
    theta = np.asarray(ball_angles, dtype=float)
    cos, sin = np.cos(theta), np.sin(theta)
    delta = x * cos + y * sin - clearance
    load = hertz_load(delta, contact_stiffness)
    k = hertz_load_slope(delta, contact_stiffness)
    force = -np.array([load @ cos, load @ sin])
    kc, ks = k * cos, k * sin
    tangent = np.array([[kc @ cos, kc @ sin], [kc @ sin, ks @ sin]])
    return force, tangent


@njit(cache=True, fastmath={"reassoc", "contract"})
def contact_kernel_row(x, y, cos_balls, sin_balls, row, n_balls, contact_stiffness, clearance):
    """Compiled contact force and tangent stiffness of one ball bearing (numba).

    Same law as :func:`hertz_contact_force` and :func:`hertz_contact_tangent`
    (:func:`hertz_load_kernel` with :data:`HERTZ_EXPONENT`), with the balls' ``cos theta_j, sin theta_j`` given in row ``row`` of the 2-D
    arrays ``cos_balls, sin_balls`` (the time integrator keeps one row per bearing
    and advances it by a rotation recurrence). Only the first ``n_balls`` entries
    are read. Reassociation and contraction are allowed (about twice as fast);
    ``nnan`` is not, so that a NaN still shows.

    Returns
    -------
    tuple of float
        ``(F_x, F_y, k_xx, k_xy, k_yy)``: force on the shaft (N) and tangent
        stiffness ``-dF/d(x, y)`` (N/m).
    """
    fx = 0.0
    fy = 0.0
    kxx = 0.0
    kxy = 0.0
    kyy = 0.0
    for j in range(n_balls):
        c = cos_balls[row, j]
        s = sin_balls[row, j]
        delta = x * c + y * s - clearance
        if delta > 0.0:
            load, k = hertz_load_kernel(delta, contact_stiffness, HERTZ_EXPONENT)
            fx -= load * c
            fy -= load * s
            kxx += k * c * c
            kxy += k * c * s
            kyy += k * s * s
    return fx, fy, kxx, kxy, kyy


@njit(cache=True)
def contact_kernel(x, y, cos_balls, sin_balls, n_balls, contact_stiffness, clearance):
    """:func:`contact_kernel_row` for one bearing whose balls are given as 1-D arrays.

    Returns ``(F_x, F_y, k_xx, k_xy, k_yy)``.

    Examples
    --------
    >>> th = np.array([0.0, np.pi])
    >>> f = contact_kernel(1.5e-5, 0.0, np.cos(th), np.sin(th), 2, 1e9, 1e-5)
    >>> round(f[0], 6), round(f[2], 2)
    (-11.18034, 3354101.97)
    """
    n = cos_balls.shape[0]
    return contact_kernel_row(x, y, np.ascontiguousarray(cos_balls).reshape((1, n)),
                              np.ascontiguousarray(sin_balls).reshape((1, n)), 0, n_balls,
                              contact_stiffness, clearance)
