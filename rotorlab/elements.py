"""Finite elements of the rotor: the Rayleigh-beam shaft element (Timoshenko as an option), rigid discs,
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


def _planar(length, shear_parameter=0.0):
    """Dimensionless planar beam integrals on ``[x_A, rotation_A, x_B, rotation_B]``.

    Returns ``(nn, dd, cc)``: the translational mass per ``rho A``, the rotary
    mass per ``rho I`` and the stiffness per ``E I``, the three building blocks of
    every beam matrix. With ``shear_parameter = Phi = 12 E I / (kappa G A l^2)``
    they are the Timoshenko element's (derived in
    :func:`rotorlab.beam_derivation.timoshenko_planar_symbolic`); at ``Phi = 0``
    the Rayleigh element's Hermite integrals.
    """
    L, F = length, shear_parameter
    a, b, c, d = 280 * F**2 + 588 * F + 312, 35 * F**2 + 77 * F + 44, 140 * F**2 + 252 * F + 108, \
        35 * F**2 + 63 * F + 26
    e, f = 7 * F**2 + 14 * F + 8, 7 * F**2 + 14 * F + 6
    nn = L / (840.0 * (1 + F) ** 2) * np.array([
        [a, b * L, c, -d * L],
        [b * L, e * L**2, d * L, -f * L**2],
        [c, d * L, a, -b * L],
        [-d * L, -f * L**2, -b * L, e * L**2],
    ])
    g, h, k = (3 - 15 * F) * L, (10 * F**2 + 5 * F + 4) * L**2, (5 * F**2 - 5 * F - 1) * L**2
    dd = 1.0 / (30.0 * L * (1 + F) ** 2) * np.array([
        [36, g, -36, g],
        [g, h, -g, k],
        [-36, -g, 36, -g],
        [g, k, -g, h],
    ])
    cc = 1.0 / (L**3 * (1 + F)) * np.array([
        [12, 6 * L, -12, 6 * L],
        [6 * L, (4 + F) * L**2, -6 * L, (2 - F) * L**2],
        [-12, -6 * L, 12, -6 * L],
        [6 * L, (2 - F) * L**2, -6 * L, (4 + F) * L**2],
    ])
    return nn, dd, cc


def cowper_shear_coefficient(outer_radius, inner_radius=0.0, poissons_ratio=0.3):
    """Shear coefficient ``kappa`` of a solid or hollow circular section, by Cowper's formula.

    Cowper (1966), for a tube of radius ratio ``m = r_i / r_o``::

        kappa = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu) (1 + m^2)^2 + (20 + 12 nu) m^2)

    which gives ``6 (1 + nu) / (7 + 6 nu)`` for a solid section (0.886 at ``nu = 0.3``)
    and tends to ``2 (1 + nu) / (4 + 3 nu)`` for a thin tube. ROSS uses the same formula
    by default.

    Examples
    --------
    >>> round(cowper_shear_coefficient(0.02), 4)
    0.8864
    >>> round(cowper_shear_coefficient(0.02, 0.019999), 4)   # thin tube
    0.5306
    """
    outer_radius = _checks.plausible("outer_radius", outer_radius)
    inner_radius = _checks.plausible("inner_radius", inner_radius)
    if not inner_radius < outer_radius:
        raise ValueError(f"inner_radius must be < outer_radius ({outer_radius:g} m), got {inner_radius!r}")
    _checks.in_range("poissons_ratio", poissons_ratio, -1.0, 0.5, low_open=True, high_open=True)
    m2 = (inner_radius / outer_radius) ** 2
    nu = poissons_ratio
    return 6 * (1 + nu) * (1 + m2) ** 2 / ((7 + 6 * nu) * (1 + m2) ** 2 + (20 + 12 * nu) * m2)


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
    shear : bool, optional
        ``False`` (default): the Rayleigh beam. ``True``: the Timoshenko beam, with
        shear deformation through ``Phi = 12 E I / (kappa G A l^2)``, the shear
        coefficient ``kappa`` of :func:`cowper_shear_coefficient` and
        ``G = E / (2 (1 + nu))``. The rotations ``theta_x, theta_y`` are then the
        section rotations, no longer the slopes.
    poissons_ratio : float, optional
        ``nu`` in ``(-1, 0.5)``, default 0.3; used only with ``shear=True``.

    Examples
    --------
    >>> el = ShaftElement(0.2, 0.02, inner_radius=0.01)
    >>> np.allclose(el.G(), -el.G().T)
    True
    >>> t = ShaftElement(0.2, 0.02, shear=True)   # solid: Phi = (7 + 6 nu) r_o^2 / l^2
    >>> round(t.shear_parameter, 6)
    0.088
    """

    length: float
    outer_radius: float
    inner_radius: float = 0.0
    density: float = 7850.0
    youngs_modulus: float = 209e9
    shear: bool = False
    poissons_ratio: float = 0.3

    def __post_init__(self):
        # plausible ranges (rotorlab._checks.PLAUSIBLE), so that absurd sizes are refused, not overflowed
        _checks.plausible("length", self.length)
        _checks.plausible("outer_radius", self.outer_radius)
        _checks.plausible("inner_radius", self.inner_radius)
        if not self.inner_radius < self.outer_radius:
            raise ValueError(
                f"inner_radius must be < outer_radius ({self.outer_radius:g} m), got {self.inner_radius!r}")
        _checks.plausible("density", self.density)
        _checks.plausible("youngs_modulus", self.youngs_modulus)
        if not isinstance(self.shear, (bool, np.bool_)):
            raise ValueError(f"shear must be True (Timoshenko) or False (Rayleigh), got {self.shear!r}")
        _checks.in_range("poissons_ratio", self.poissons_ratio, -1.0, 0.5, low_open=True, high_open=True)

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

    @property
    def shear_modulus(self) -> float:
        """``G = E / (2 (1 + nu))``, Pa."""
        return self.youngs_modulus / (2.0 * (1.0 + self.poissons_ratio))

    @property
    def shear_coefficient(self) -> float:
        """Cowper's ``kappa`` of the section (:func:`cowper_shear_coefficient`)."""
        return cowper_shear_coefficient(self.outer_radius, self.inner_radius, self.poissons_ratio)

    @property
    def shear_parameter(self) -> float:
        """``Phi = 12 E I / (kappa G A l^2)`` with ``shear=True``, else 0."""
        if not self.shear:
            return 0.0
        return 12.0 * self.youngs_modulus * self.second_moment / (
            self.shear_coefficient * self.shear_modulus * self.area * self.length**2)

    def M_T(self) -> np.ndarray:
        """Translational (consistent) mass matrix, 8 x 8."""
        nn, _, _ = _planar(self.length, self.shear_parameter)
        return self.density * self.area * _both_planes(nn)

    def M_R(self) -> np.ndarray:
        """Rotary-inertia mass matrix (the Rayleigh correction), 8 x 8."""
        _, dd, _ = _planar(self.length, self.shear_parameter)
        return self.density * self.second_moment * _both_planes(dd)

    def M(self) -> np.ndarray:
        """Total mass matrix ``M_T + M_R``."""
        return self.M_T() + self.M_R()

    def K(self) -> np.ndarray:
        """Bending (and, with ``shear=True``, shear) stiffness matrix, 8 x 8."""
        _, _, cc = _planar(self.length, self.shear_parameter)
        return self.youngs_modulus * self.second_moment * _both_planes(cc)

    def G(self) -> np.ndarray:
        """Gyroscopic matrix per unit spin speed (paper's sign), 8 x 8, skew-symmetric.

        From ``T_gyro = Omega rho I_p int theta_x' theta_y dz`` with
        ``theta_y = N' q_xz`` and ``theta_x = -FLIP N' q_yz`` (the section
        rotations' shape functions with ``shear=True``).
        """
        _, dd, _ = _planar(self.length, self.shear_parameter)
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
