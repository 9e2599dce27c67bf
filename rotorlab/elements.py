"""Finite elements of the rotor: the Rayleigh-beam shaft element, rigid discs,
linear bearings and bearing outer rings.

Every element has the same small interface, in the spirit of ROSS: methods
``M()``, ``K()``, ``G()`` (and ``C()`` where it damps) return its matrices on its
own degrees of freedom; :mod:`rotorlab.assembly` places them in the global ones.

Conventions: SI units; shaft along ``z``; node DOFs ``x, y, theta_x, theta_y``
with ``theta_y = dx/dz`` and ``theta_x = -dy/dz``; spin ``Omega > 0`` about ``+z``.
The gyroscopic matrices follow the paper's sign: the equation of motion reads
``M q'' + (C - Omega G) q' + K q = f``.

The closed-form matrices here are the fast path; :mod:`rotorlab.beam_derivation`
derives the same ones from the shape functions with sympy, and the tests check
that both agree.

Examples
--------
>>> el = ShaftElement(length=0.1, outer_radius=0.02)
>>> el.M().shape, el.K().shape, el.G().shape
((8, 8), (8, 8), (8, 8))
>>> round(el.mass, 4)   # kg: rho * A * l
0.9865
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import _checks

#: Element DOFs of the x-z plane ``[x_A, theta_yA, x_B, theta_yB]`` inside the 8-vector.
XZ = np.array([0, 3, 4, 7])
#: Element DOFs of the y-z plane ``[y_A, theta_xA, y_B, theta_xB]`` inside the 8-vector.
YZ = np.array([1, 2, 5, 6])
#: ``theta_x = -dy/dz``: the y-z plane sees the x-z plane's matrices with the slope signs flipped.
_FLIP = np.diag([1.0, -1.0, 1.0, -1.0])


def _planar(length):
    """Dimensionless planar Hermite integrals on ``[x_A, slope_A, x_B, slope_B]``.

    Returns ``(N^T N, N'^T N', N''^T N'')`` integrated over the element, the
    three building blocks of every beam matrix.
    """
    L = length
    nn = L / 420.0 * np.array([
        [156, 22 * L, 54, -13 * L],
        [22 * L, 4 * L**2, 13 * L, -3 * L**2],
        [54, 13 * L, 156, -22 * L],
        [-13 * L, -3 * L**2, -22 * L, 4 * L**2],
    ])
    dd = 1.0 / (30.0 * L) * np.array([
        [36, 3 * L, -36, 3 * L],
        [3 * L, 4 * L**2, -3 * L, -L**2],
        [-36, -3 * L, 36, -3 * L],
        [3 * L, -L**2, -3 * L, 4 * L**2],
    ])
    cc = 1.0 / L**3 * np.array([
        [12, 6 * L, -12, 6 * L],
        [6 * L, 4 * L**2, -6 * L, 2 * L**2],
        [-12, -6 * L, 12, -6 * L],
        [6 * L, 2 * L**2, -6 * L, 4 * L**2],
    ])
    return nn, dd, cc


def _both_planes(planar):
    """Place a symmetric planar 4 x 4 matrix in both bending planes of the 8-DOF element."""
    out = np.zeros((8, 8))
    out[np.ix_(XZ, XZ)] = planar
    out[np.ix_(YZ, YZ)] = _FLIP @ planar @ _FLIP
    return out


@dataclass(frozen=True)
class ShaftElement:
    """Rayleigh-beam element of a solid or hollow circular shaft.

    Parameters
    ----------
    length : float
        Element length, m (> 0).
    outer_radius : float
        Outer radius of the section, m (> 0).
    inner_radius : float, optional
        Bore radius, m (0 <= inner_radius < outer_radius). Default 0 (solid).
    density : float, optional
        kg/m^3, default 7850.
    youngs_modulus : float, optional
        Pa, default 209e9.

    Examples
    --------
    >>> el = ShaftElement(0.2, 0.02, inner_radius=0.01)
    >>> np.allclose(el.G(), -el.G().T)
    True
    """

    length: float
    outer_radius: float
    inner_radius: float = 0.0
    density: float = 7850.0
    youngs_modulus: float = 209e9

    def __post_init__(self):
        _checks.positive("length", self.length, "m")
        _checks.positive("outer_radius", self.outer_radius, "m")
        _checks.non_negative("inner_radius", self.inner_radius, "m")
        if not self.inner_radius < self.outer_radius:
            raise ValueError(
                f"inner_radius must be < outer_radius ({self.outer_radius:g} m), got {self.inner_radius!r}")
        _checks.positive("density", self.density, "kg/m^3")
        _checks.positive("youngs_modulus", self.youngs_modulus, "Pa")

    @property
    def area(self) -> float:
        """Cross-section area ``pi (r_o^2 - r_i^2)``, m^2."""
        return math.pi * (self.outer_radius**2 - self.inner_radius**2)

    @property
    def second_moment(self) -> float:
        """Diametral second moment of area ``pi (r_o^4 - r_i^4) / 4``, m^4."""
        return math.pi * (self.outer_radius**4 - self.inner_radius**4) / 4.0

    @property
    def polar_moment(self) -> float:
        """Polar second moment of area ``2 I``, m^4."""
        return 2.0 * self.second_moment

    @property
    def mass(self) -> float:
        """Element mass ``rho A l``, kg."""
        return self.density * self.area * self.length

    def M_T(self) -> np.ndarray:
        """Translational (consistent) mass matrix, 8 x 8."""
        nn, _, _ = _planar(self.length)
        return self.density * self.area * _both_planes(nn)

    def M_R(self) -> np.ndarray:
        """Rotary-inertia mass matrix (the Rayleigh correction), 8 x 8."""
        _, dd, _ = _planar(self.length)
        return self.density * self.second_moment * _both_planes(dd)

    def M(self) -> np.ndarray:
        """Total mass matrix ``M_T + M_R``."""
        return self.M_T() + self.M_R()

    def K(self) -> np.ndarray:
        """Bending stiffness matrix, 8 x 8."""
        _, _, cc = _planar(self.length)
        return self.youngs_modulus * self.second_moment * _both_planes(cc)

    def G(self) -> np.ndarray:
        """Gyroscopic matrix per unit spin speed (paper's sign), 8 x 8, skew-symmetric.

        From ``T_gyro = Omega rho I_p int theta_x' theta_y dz`` with
        ``theta_y = N' q_xz`` and ``theta_x = -FLIP N' q_yz``.
        """
        _, dd, _ = _planar(self.length)
        g = np.zeros((8, 8))
        coupling = self.density * self.polar_moment * dd
        g[np.ix_(XZ, YZ)] = -coupling @ _FLIP
        g[np.ix_(YZ, XZ)] = _FLIP @ coupling
        return g


@dataclass(frozen=True)
class Disc:
    """Rigid disc at a shaft node, with unbalance.

    Parameters
    ----------
    node : int
        Shaft node (1-based, as in the paper).
    mass : float
        kg (> 0).
    diametral_inertia : float
        ``J_d``, kg m^2 (> 0).
    polar_inertia : float, optional
        ``J_p``, kg m^2. Default ``2 J_d`` (thin disc), since the paper does not give it.
    eccentricity : float, optional
        Mass-centre offset ``e``, m (>= 0). The unbalance force is ``m e Omega^2``.
    phase : float, optional
        Angle of the unbalance at ``t = 0``, rad, measured from ``+x`` towards ``+y``.
    name : str, optional
        Part name, e.g. ``"disc1"``; set by the assembly if empty.

    Examples
    --------
    >>> Disc(node=2, mass=15.0, diametral_inertia=0.0375).polar_inertia
    0.075
    """

    node: int
    mass: float
    diametral_inertia: float
    polar_inertia: float = None
    eccentricity: float = 0.0
    phase: float = 0.0
    name: str = ""

    def __post_init__(self):
        _checks.integer("node", self.node, minimum=1)
        _checks.positive("mass", self.mass, "kg")
        _checks.positive("diametral_inertia", self.diametral_inertia, "kg m^2")
        if self.polar_inertia is None:
            object.__setattr__(self, "polar_inertia", 2.0 * float(self.diametral_inertia))
        _checks.positive("polar_inertia", self.polar_inertia, "kg m^2")
        _checks.non_negative("eccentricity", self.eccentricity, "m")
        _checks.finite("phase", self.phase)

    def M(self) -> np.ndarray:
        """Mass matrix on ``[x, y, theta_x, theta_y]``."""
        return np.diag([self.mass, self.mass, self.diametral_inertia, self.diametral_inertia])

    def G(self) -> np.ndarray:
        """Gyroscopic matrix per unit speed on ``[x, y, theta_x, theta_y]`` (paper's sign)."""
        g = np.zeros((4, 4))
        g[2, 3] = -self.polar_inertia
        g[3, 2] = self.polar_inertia
        return g


@dataclass(frozen=True)
class LinearBearing:
    """Isotropic linear bearing: spring and damper from a shaft node to ground or to a ring.

    Parameters
    ----------
    node : int
        Shaft node (1-based).
    stiffness : float
        N/m (> 0), the same in ``x`` and ``y``.
    damping : float, optional
        N s/m (>= 0).
    ring : str or None, optional
        Name of the outer ring it joins (``"ring1"``...), or ``None`` for ground.
    name : str, optional
        Part name, e.g. ``"bearing1"``; set by the assembly if empty.

    Examples
    --------
    >>> LinearBearing(node=1, stiffness=2.5e6, damping=1050.0).K()
    array([[ 2500000., -2500000.],
           [-2500000.,  2500000.]])
    """

    node: int
    stiffness: float
    damping: float = 0.0
    ring: str = None
    name: str = ""

    def __post_init__(self):
        _checks.integer("node", self.node, minimum=1)
        _checks.positive("stiffness", self.stiffness, "N/m")
        _checks.non_negative("damping", self.damping, "N s/m")

    def K(self) -> np.ndarray:
        """2 x 2 coupling pattern on ``[node, other]`` (one direction); ``other`` is ground or ring."""
        k = self.stiffness
        return np.array([[k, -k], [-k, k]])

    def C(self) -> np.ndarray:
        """2 x 2 damping pattern on ``[node, other]`` (one direction)."""
        c = self.damping
        return np.array([[c, -c], [-c, c]])


@dataclass(frozen=True)
class BearingRing:
    """Outer ring of a bearing: a lumped mass on its support spring and damper to the housing.

    It adds two DOFs (``x``, ``y``) to the model. The ring is joined to its shaft
    node by a :class:`LinearBearing` or a :class:`rotorlab.bearing.BallBearing`.

    Parameters
    ----------
    node : int
        Shaft node of the bearing it belongs to (1-based).
    mass : float
        kg (> 0).
    support_stiffness : float
        Ring-to-housing stiffness ``k_s`` (the paper's ``k_b``), N/m (> 0).
    support_damping : float, optional
        Ring-to-housing damping ``c_s`` (the paper's ``c_b``), N s/m (>= 0).
    name : str, optional
        ``"ring1"``, ``"ring2"``...; set by the assembly if empty.

    Examples
    --------
    >>> BearingRing(node=1, mass=2.0, support_stiffness=2.5e7).M()
    array([[2., 0.],
           [0., 2.]])
    """

    node: int
    mass: float
    support_stiffness: float
    support_damping: float = 0.0
    name: str = ""

    def __post_init__(self):
        _checks.integer("node", self.node, minimum=1)
        _checks.positive("mass", self.mass, "kg")
        _checks.positive("support_stiffness", self.support_stiffness, "N/m")
        _checks.non_negative("support_damping", self.support_damping, "N s/m")

    def M(self) -> np.ndarray:
        return self.mass * np.eye(2)

    def K(self) -> np.ndarray:
        return self.support_stiffness * np.eye(2)

    def C(self) -> np.ndarray:
        return self.support_damping * np.eye(2)
