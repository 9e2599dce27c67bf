"""The gyroscopic rigid rotor on two flexible supports: four DOFs and a Campbell diagram in closed form.

A rigid body of mass ``m``, transverse (diametral) moment of inertia ``J_d`` and polar moment
``J_p`` about its centre of mass spins at ``Omega`` on isotropic springs ``k_1, k_2`` at the axial
positions ``z_1, z_2`` (measured from the centre of mass along ``+z``). Its DOFs are those of a node
of the finite-element rotor, at the centre of mass: ``[x, y, theta_x, theta_y]`` with
``theta_y = dx/dz`` and ``theta_x = -dy/dz``, so a point at ``z`` moves by
``x + z theta_y, y - z theta_x``. The equations are

.. math::  M \\ddot q - \\Omega G \\dot q + K q = 0 ,

with ``M = diag(m, m, J_d, J_d)``, the gyroscopic matrix of :class:`rotorlab.Disc` and the
support stiffness built from ``k_T = k_1 + k_2``, ``k_C = k_1 z_1 + k_2 z_2`` and
``k_R = k_1 z_1^2 + k_2 z_2^2``. In the complex coordinates ``r = x + i y`` and
``phi = theta_y - i theta_x`` a whirl ``e^{i omega t}`` (``omega > 0`` forward, ``< 0`` backward)
solves the quartic

.. math::  (k_T - m\\omega^2)(k_R - J_d\\omega^2 + J_p\\Omega\\omega) - k_C^2 = 0 ,

whose four real roots are the natural frequencies at ``Omega`` (:meth:`RigidRotor.whirl_frequencies`).
With ``omega = +Omega`` (forward) or ``-Omega`` (backward) it becomes a quadratic in ``Omega^2``:
the critical speeds in closed form (:meth:`RigidRotor.critical_speeds`). When ``k_C = 0`` the
translation (cylindrical mode, ``sqrt(k_T/m)``) and the tilt (conical mode) uncouple; a conical
forward critical speed exists only if ``J_p < J_d``.

Examples
--------
>>> rotor = RigidRotor(mass=10.0, transverse_inertia=0.5, polar_inertia=0.2,
...                    support_stiffnesses=(1e6, 1e6), support_positions=(-0.2, 0.2))
>>> [round(w, 2) for w in rotor.whirl_frequencies(0.0)]     # conical, cylindrical (k_C = 0)
[400.0, -400.0, 447.21, -447.21]
>>> [round(w, 1) for w in rotor.critical_speeds("forward")]
[447.2, 516.4]
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _checks

#: The DOFs of the rigid rotor, at its centre of mass (those of a finite-element node).
RIGID_DOFS = ("x", "y", "theta_x", "theta_y")
#: The whirl directions a critical speed is asked for in.
WHIRLS = ("forward", "backward")


@dataclass(frozen=True)
class RigidRotor:
    """A rigid, spinning rotor on two isotropic springs (a frozen value).

    Parameters
    ----------
    mass : float
        ``m``, kg (> 0).
    transverse_inertia : float
        ``J_d``, the diametral moment of inertia about the centre of mass, kg m^2 (> 0).
    polar_inertia : float
        ``J_p``, kg m^2 (>= 0).
    support_stiffnesses : (float, float)
        ``k_1, k_2`` of the two supports, N/m (> 0), the same along ``x`` and ``y``.
    support_positions : (float, float)
        ``z_1, z_2`` of the supports measured from the centre of mass along the axis, m, distinct.
    name : str
    """

    mass: float
    transverse_inertia: float
    polar_inertia: float
    support_stiffnesses: tuple
    support_positions: tuple
    name: str = "rigid rotor"

    def __post_init__(self):
        object.__setattr__(self, "mass", _checks.positive("mass", self.mass, "kg"))
        object.__setattr__(self, "transverse_inertia",
                           _checks.positive("transverse_inertia", self.transverse_inertia, "kg m^2"))
        object.__setattr__(self, "polar_inertia",
                           _checks.non_negative("polar_inertia", self.polar_inertia, "kg m^2"))
        k = _checks.sequence("support_stiffnesses", self.support_stiffnesses, 2)
        z = _checks.sequence("support_positions", self.support_positions, 2)
        k = tuple(_checks.positive(f"support_stiffnesses[{i}]", v, "N/m") for i, v in enumerate(k))
        z = tuple(_checks.finite(f"support_positions[{i}]", v) for i, v in enumerate(z))
        if z[0] == z[1]:
            raise ValueError(f"support_positions must be two distinct positions, m, got {z}")
        object.__setattr__(self, "support_stiffnesses", k)
        object.__setattr__(self, "support_positions", z)

    # ------------------------------------------------------------- from the FE rotor
    @classmethod
    def from_rotor(cls, rotor, name: str = None) -> "RigidRotor":
        """The rigid-body properties of a finite-element :class:`rotorlab.Rotor` on linear bearings.

        The rotor's mass and gyroscopic matrices are projected on its four rigid-body motions
        (``T^T M T``, ``T^T G T``): the mass, the centre of mass, ``J_d`` about it and ``J_p`` of the
        shaft and discs together. The supports are its linear bearings to ground.

        Examples
        --------
        >>> import rotorlab as rl
        >>> r = RigidRotor.from_rotor(rl.paper_rotor("table1"))
        >>> round(r.mass, 3), [round(z, 4) for z in r.support_positions]
        (40.919, [-0.3244, 0.2756])
        """
        bearings = list(rotor.linear_bearings)
        if len(bearings) != 2 or rotor.ball_bearings or any(b.ring is not None for b in bearings):
            raise ValueError("rotor must stand on exactly two linear bearings to ground (paper_rotor('table1')), "
                             f"got {len(bearings)} linear and {len(rotor.ball_bearings)} ball bearings")
        z_nodes = rotor.node_positions

        def projection(z_ref):
            T = np.zeros((rotor.n_dof, 4))
            for i, z in enumerate(z_nodes, 1):
                node = f"node{i}"
                T[rotor.dofs.index(node, "x"), 0] = 1.0
                T[rotor.dofs.index(node, "x"), 3] = z - z_ref
                T[rotor.dofs.index(node, "y"), 1] = 1.0
                T[rotor.dofs.index(node, "y"), 2] = -(z - z_ref)
                T[rotor.dofs.index(node, "theta_x"), 2] = 1.0
                T[rotor.dofs.index(node, "theta_y"), 3] = 1.0
            return T

        T0 = projection(0.0)
        M0 = T0.T @ rotor.M @ T0
        mass = float(M0[0, 0])
        z_c = float(M0[0, 3]) / mass
        T = projection(z_c)
        M = T.T @ rotor.M @ T
        G = T.T @ rotor.G @ T
        return cls(mass=mass, transverse_inertia=float(M[3, 3]), polar_inertia=float(G[3, 2]),
                   support_stiffnesses=tuple(float(b.stiffness) for b in bearings),
                   support_positions=tuple(float(z_nodes[b.node - 1] - z_c) for b in bearings),
                   name=name or f"rigid {rotor.name}")

    # ------------------------------------------------------------- properties
    @property
    def inertia_ratio(self) -> float:
        """``J_p / J_d``: above 1 (a disc-like rotor) there is no conical forward critical speed."""
        return self.polar_inertia / self.transverse_inertia

    def stiffness_sums(self) -> tuple:
        """``(k_T, k_C, k_R)``: translational, coupling and rotational support stiffness (N/m, N, N m)."""
        (k1, k2), (z1, z2) = self.support_stiffnesses, self.support_positions
        return k1 + k2, k1 * z1 + k2 * z2, k1 * z1**2 + k2 * z2**2

    def matrices(self) -> tuple:
        """``(M, G, K)`` on ``[x, y, theta_x, theta_y]``: the velocity term is ``-Omega G``."""
        kT, kC, kR = self.stiffness_sums()
        M = np.diag([self.mass, self.mass, self.transverse_inertia, self.transverse_inertia])
        G = np.zeros((4, 4))
        G[2, 3] = -self.polar_inertia
        G[3, 2] = self.polar_inertia
        K = np.array([[kT, 0.0, 0.0, kC],
                      [0.0, kT, -kC, 0.0],
                      [0.0, -kC, kR, 0.0],
                      [kC, 0.0, 0.0, kR]])
        return M, G, K

    # ------------------------------------------------------------- closed forms
    def whirl_frequencies(self, speed: float) -> list:
        """The four natural frequencies at spin ``speed`` (rad/s), signed: ``> 0`` forward, ``< 0`` backward.

        The real roots of the quartic of the module's docs, sorted by ``|omega|`` and forward
        first at a tie; rad/s.

        Examples
        --------
        >>> r = RigidRotor(10.0, 0.5, 0.2, (1e6, 1e6), (-0.2, 0.2))
        >>> [round(w, 1) for w in r.whirl_frequencies(500.0)]
        [-312.3, 447.2, -447.2, 512.3]
        """
        speed = _checks.non_negative("speed", speed, "rad/s")
        kT, kC, kR = self.stiffness_sums()
        m, Jd, Jp = self.mass, self.transverse_inertia, self.polar_inertia
        # (kT - m w^2)(kR - Jd w^2 + Jp W w) - kC^2, highest power first
        coeffs = [m * Jd, -m * Jp * speed, -(m * kR + kT * Jd), kT * Jp * speed, kT * kR - kC**2]
        roots = np.roots(coeffs)
        w = np.sort_complex(roots)
        if np.max(np.abs(w.imag)) > 1e-6 * np.max(np.abs(w)):
            raise ArithmeticError("the undamped rigid rotor's whirl frequencies must be real")  # pragma: no cover
        return sorted((float(v) for v in w.real), key=lambda v: (round(abs(v), 9), -v))

    def natural_frequencies(self, speed: float) -> list:
        """``|omega|`` of the four modes at ``speed``, ascending, rad/s (the Campbell diagram's ordinate)."""
        return sorted(abs(w) for w in self.whirl_frequencies(speed))

    def critical_speeds(self, whirl: str = "forward") -> list:
        """Speeds (rad/s) at which a mode whirling ``whirl`` runs at the spin speed, ascending.

        With ``omega = s Omega`` (``s = +1`` forward, ``-1`` backward) the quartic becomes
        ``(k_T - m Omega^2)(k_R - (J_d - s J_p) Omega^2) - k_C^2 = 0``, a quadratic in ``Omega^2``.
        When ``J_d - s J_p <= 0`` it has one positive root: no conical critical speed.

        Examples
        --------
        >>> disc_like = RigidRotor(10.0, 0.5, 0.8, (1e6, 1e6), (-0.2, 0.2))    # J_p > J_d
        >>> [round(w, 1) for w in disc_like.critical_speeds("forward")]
        [447.2]
        >>> [round(w, 1) for w in disc_like.critical_speeds("backward")]
        [248.1, 447.2]
        """
        _checks.choice("whirl", whirl, WHIRLS)
        s = 1.0 if whirl == "forward" else -1.0
        kT, kC, kR = self.stiffness_sums()
        m, a = self.mass, self.transverse_inertia - s * self.polar_inertia
        # m a u^2 - (kT a + m kR) u + (kT kR - kC^2) = 0,  u = Omega^2
        c2, c1, c0 = m * a, -(kT * a + m * kR), kT * kR - kC**2
        if abs(c2) < 1e-12 * abs(kT * a + m * kR) or a == 0.0:
            u = [-c0 / c1]
        else:
            disc = math.sqrt(max(c1 * c1 - 4.0 * c2 * c0, 0.0))
            u = [(-c1 - disc) / (2 * c2), (-c1 + disc) / (2 * c2)]
        return sorted(math.sqrt(v) for v in u if v > 0.0)

    def eigenvalues(self, speed: float) -> np.ndarray:
        """Eigenvalues of the first-order form of ``M q'' - Omega G q' + K q = 0`` (rad/s), by ``|Im|``.

        The numerical check of :meth:`whirl_frequencies`: they are ``+/- i omega``.

        Examples
        --------
        >>> r = RigidRotor(10.0, 0.5, 0.2, (1e6, 1e6), (-0.2, 0.2))
        >>> lam = r.eigenvalues(500.0)
        >>> round(float(np.max(np.abs(lam.real))), 6), round(float(lam.imag.max()), 1)
        (0.0, 512.3)
        """
        speed = _checks.non_negative("speed", speed, "rad/s")
        M, G, K = self.matrices()
        Minv = np.linalg.inv(M)
        A = np.block([[np.zeros((4, 4)), np.eye(4)], [-Minv @ K, speed * Minv @ G]])
        lam = np.linalg.eigvals(A)
        return lam[np.argsort(np.abs(lam.imag))]

    def campbell(self, speeds) -> np.ndarray:
        """Signed whirl frequencies (rad/s) at each of ``speeds``, shape ``(n, 4)``, columns by :meth:`whirl_frequencies`.

        Examples
        --------
        >>> r = RigidRotor(10.0, 0.5, 0.2, (1e6, 1e6), (-0.2, 0.2))
        >>> r.campbell([0.0, 100.0, 200.0]).shape
        (3, 4)
        """
        speeds = _checks.finite_array("speeds", speeds, ndim=1)
        if np.any(speeds < 0):
            raise ValueError("speeds must be >= 0 rad/s")
        out = np.empty((len(speeds), 4))
        for i, w in enumerate(speeds):
            f = np.array(self.whirl_frequencies(float(w)))
            fw, bw = np.sort(f[f > 0]), np.sort(-f[f < 0])
            out[i] = np.concatenate([np.pad(fw, (0, 2 - len(fw)), constant_values=np.nan)[:2],
                                     -np.pad(bw, (0, 2 - len(bw)), constant_values=np.nan)[:2]])
        return out
