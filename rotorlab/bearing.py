"""Hertzian ball bearing with radial clearance and cage rotation.

Between a shaft node (inner race) and its outer ring, ``N_b`` balls sit at the
angles ``theta_j = omega_cage t + 2 pi (j - 1) / N_b`` with the cage speed
``omega_cage = omega R_i / (R_i + R_o)`` (pure rolling, outer ring fixed; the
paper's printed formula lost its parentheses). With ``x, y`` the shaft-minus-ring
displacement, ball ``j`` is compressed by
``delta_j = x cos theta_j + y sin theta_j - delta_0`` and carries the Hertz force
``K_b delta_j^1.5`` only while ``delta_j > 0``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from . import _checks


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
        Hertz contact stiffness ``K_b``, N/m^1.5 (> 0).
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

    def ball_angles(self, t: float, speed: float, cage_angle0: float = 0.0):
        """Ball angles ``theta_j`` (rad) at time ``t`` for shaft speed ``speed``."""
        base = cage_angle0 + self.cage_speed(speed) * t
        return [base + 2.0 * math.pi * j / self.n_balls for j in range(self.n_balls)]
