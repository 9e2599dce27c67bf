"""Symbolic derivation of the horizontal-yaw maneuver terms (sympy).

The paper never writes out its maneuver load vector ``F_h`` nor the matrices
``C_b`` and ``K_b`` (NOTES item 1; the book writes ``C_m``, ``K_m``). This module derives them from Lagrange's
equations; :mod:`rotorlab.loads` holds the closed forms that the solvers use, and
the tests check that both agree.

Kinematics
----------
The base frame (the engine casing) has axes ``x`` (horizontal), ``y`` (vertical,
up) and ``z`` (the shaft axis, pointing forward). Its origin flies at speed ``V``
along its own ``z`` axis while the frame yaws at the constant rate ``omega_y``
about its ``y`` axis: a steady level turn of radius ``V / omega_y``. In base
coordinates, a point at ``r`` moving with relative velocity ``r'`` has the
absolute velocity

.. math::  v = V e_z + \\omega_y e_y \\times r + \\dot r .

A disc at the axial station ``z_d`` is tilted by the sequence
``R = R_x(theta_x) R_y(theta_y) R_z(phi)`` with ``phi' = Omega`` (the same
sequence behind the disc gyroscopics of :mod:`rotorlab.beam_derivation`). Its
absolute angular velocity, in the tilted but non-spinning frame, is
``R_y^T R_x^T (omega_y e_y + theta_x' e_x + theta_y' R_x e_y) + Omega e_z`` and

.. math::  T = \\tfrac12 m |v|^2 + \\tfrac12 J_d (w_1^2 + w_2^2) + \\tfrac12 J_p w_3^2 .

Lagrange's equations, expanded to first order in the small coordinates, give
``M q'' + (C_m - Omega G) q' + K_m q = F_h`` per disc. The results (for
``q = [x, y, theta_x, theta_y]``) are::

    F_h = [-m V omega_y, 0, -J_p Omega omega_y, 0]     (V omega_y = H g)
    K_m = diag(-m omega_y^2, 0, (J_d - J_p) omega_y^2, 0)
    C_m = 0

* The turn's centripetal acceleration ``V omega_y`` points to ``+x`` (the turn
  centre), so each mass feels the inertial load ``m H g`` along ``-x``.
* Turning the spin axis with the base needs the moment ``J_p Omega omega_y``
  about ``+x``; the disc feels the gyroscopic load ``-J_p Omega omega_y`` on ``theta_x``.
* Centrifugal softening ``-m omega_y^2`` acts on ``x`` only (the yaw axis is ``y``).
* The Coriolis force ``-2 m omega_y e_y x r'`` of a lateral velocity is *axial*:
  with no axial DOF in the model, ``C_m`` vanishes on the lateral DOFs
  (:func:`point_mass_terms` with ``with_axial=True`` shows the ``x``-``z`` coupling it drops).

The bearing rings are point masses (``x, y``); a shaft element gets the same
energy densities (``rho A``, ``rho I``, ``rho I_p`` per unit length) integrated
over its Hermite shape functions.

Examples
--------
>>> F_h, C_b, K_b = disc_terms()
>>> F_h.T
Matrix([[-V*m*omega_y, 0, -J_p*Omega*omega_y, 0]])
>>> C_b.is_zero_matrix
True
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import beam_derivation as bd

#: Symbols of the derivation.
t = sp.Symbol("t", real=True)
V, omega_y, Omega, g, H = sp.symbols("V omega_y Omega g H", real=True)
m, J_d, J_p, z_d = sp.symbols("m J_d J_p z_d", real=True)


def _rot_x(a):
    return sp.Matrix([[1, 0, 0], [0, sp.cos(a), -sp.sin(a)], [0, sp.sin(a), sp.cos(a)]])


def _rot_y(a):
    return sp.Matrix([[sp.cos(a), 0, sp.sin(a)], [0, 1, 0], [-sp.sin(a), 0, sp.cos(a)]])


def absolute_velocity(r, r_dot):
    """``V e_z + omega_y e_y x r + r'`` in base coordinates (3-vectors of sympy expressions)."""
    w = sp.Matrix([0, omega_y, 0])
    return sp.Matrix([0, 0, V]) + w.cross(r) + r_dot


def disc_angular_velocity(theta_x, theta_y):
    """Absolute angular velocity of the disc in its tilted, non-spinning frame ``R_x R_y``.

    Returns ``(w_1, w_2, w_3)``; ``w_3`` is the spin-axis component.
    """
    Rx, Ry = _rot_x(theta_x), _rot_y(theta_y)
    ex, ey = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0])
    w_base = omega_y * ey + theta_x.diff(t) * ex + theta_y.diff(t) * (Rx * ey)
    w = (Rx * Ry).T * w_base + sp.Matrix([0, 0, Omega])
    return tuple(w)


def _coordinates(names):
    return [sp.Function(n, real=True)(t) for n in names]


def linearise(T, coords, potential=0):
    """First-order equations of motion from ``L = T - U``: ``M q'' + C q' + K q = F``.

    Each Lagrange equation ``d/dt dL/dq' - dL/dq`` is expanded to first order in
    the coordinates and their derivatives (a Taylor series about rest).

    Parameters
    ----------
    T : sympy expression
        Kinetic energy in the functions ``coords`` of ``t``.
    coords : list of sympy functions of ``t``
    potential : sympy expression, optional

    Returns
    -------
    (M, C, K, F) : sympy matrices
        ``F`` holds the terms that do not depend on the motion, moved to the right-hand side.
    """
    n = len(coords)
    qs = sp.symbols(f"q0:{n}", real=True)
    vs = sp.symbols(f"v0:{n}", real=True)
    acc = sp.symbols(f"a0:{n}", real=True)
    L = T - potential
    at_rest = {s: 0 for s in (*qs, *vs, *acc)}
    rows = []
    for c in coords:
        eq = L.diff(c.diff(t)).diff(t) - L.diff(c)
        # replace q'', q', q by symbols (highest derivative first)
        for k, ck in enumerate(coords):
            eq = eq.subs(ck.diff(t, 2), acc[k]).subs(ck.diff(t), vs[k]).subs(ck, qs[k])
        # first-order Taylor series about rest: value + gradient . (q, q', q'')
        rows.append(sp.expand(eq.subs(at_rest)
                              + sum(eq.diff(s).subs(at_rest) * s for s in (*qs, *vs, *acc))))
    M = sp.Matrix(n, n, lambda i, j: sp.simplify(rows[i].coeff(acc[j])))
    C = sp.Matrix(n, n, lambda i, j: sp.simplify(rows[i].coeff(vs[j])))
    K = sp.Matrix(n, n, lambda i, j: sp.simplify(rows[i].coeff(qs[j])))
    F = sp.Matrix([sp.simplify(-r.subs(at_rest)) for r in rows])
    return M, C, K, F


def _maneuver_part(M, C, K, F):
    """Split off the maneuver terms: whatever vanishes when the base stops (``omega_y = V = 0``)."""
    still = {omega_y: 0, V: 0}
    C_b = (C - C.subs(still)).applyfunc(sp.simplify)
    K_b = (K - K.subs(still)).applyfunc(sp.simplify)
    F_h = (F - F.subs(still)).applyfunc(sp.simplify)
    return F_h, C_b, K_b


@lru_cache(maxsize=None)
def disc_equations():
    """Linearised equations of a spinning rigid disc in the yawing, flying base.

    Returns
    -------
    (M, C, K, F) : sympy matrices on ``[x, y, theta_x, theta_y]``
        ``C`` holds the spin gyroscopics ``-Omega G`` as well as the maneuver part.
    """
    x, y, tx, ty = _coordinates(["x", "y", "theta_x", "theta_y"])
    v = absolute_velocity(sp.Matrix([x, y, z_d]), sp.Matrix([x.diff(t), y.diff(t), 0]))
    w1, w2, w3 = disc_angular_velocity(tx, ty)
    T = m * v.dot(v) / 2 + J_d * (w1**2 + w2**2) / 2 + J_p * w3**2 / 2
    return linearise(T, [x, y, tx, ty])


@lru_cache(maxsize=None)
def disc_terms():
    """Maneuver terms ``(F_h, C_b, K_b)`` of a rigid disc on ``[x, y, theta_x, theta_y]``."""
    return _maneuver_part(*disc_equations())


@lru_cache(maxsize=None)
def point_mass_terms(with_axial: bool = False):
    """Maneuver terms ``(F_h, C_b, K_b)`` of a point mass (a bearing outer ring).

    Parameters
    ----------
    with_axial : bool
        Keep the axial coordinate ``z`` (about the station ``z_d``) to show the
        Coriolis coupling ``2 m omega_y`` between ``x`` and ``z`` that the lateral
        model drops. Default ``False``: coordinates ``[x, y]``.

    Examples
    --------
    >>> F_h, C_b, K_b = point_mass_terms(with_axial=True)
    >>> C_b
    Matrix([
    [           0, 0, 2*m*omega_y],
    [           0, 0,           0],
    [-2*m*omega_y, 0,           0]])
    """
    names = ["x", "y", "z"] if with_axial else ["x", "y"]
    coords = _coordinates(names)
    x, y = coords[:2]
    z = coords[2] if with_axial else 0
    r = sp.Matrix([x, y, z_d + z])
    v = absolute_velocity(r, r.diff(t))
    return _maneuver_part(*linearise(m * v.dot(v) / 2, coords))


@lru_cache(maxsize=None)
def shaft_element_terms():
    """Maneuver terms ``(F_h, C_b, K_b)`` of a Rayleigh-beam element (8 DOFs).

    The disc's per-unit-length coefficients, with ``m -> rho A``,
    ``J_d -> rho I`` and ``J_p -> rho I_p``, are integrated against the Hermite
    interpolation rows of :func:`rotorlab.beam_derivation.interpolation_rows`
    (Galerkin): ``K_b^e = int R^T k_b R dz`` and ``F_h^e = int R^T f_h dz``.
    Symbols ``rho, A, I, I_p, l`` come from :mod:`rotorlab.beam_derivation`.
    """
    F_h, C_b, K_b = disc_terms()
    density = {m: bd.rho * bd.A, J_d: bd.rho * bd.I, J_p: bd.rho * bd.I_p}
    rows = bd.interpolation_rows()
    R = sp.Matrix.vstack(rows["x"], rows["y"], rows["theta_x"], rows["theta_y"])   # 4 x 8

    def integrate(expr):
        return expr.applyfunc(lambda e: sp.factor(sp.integrate(sp.expand(e), (bd.z, 0, bd.l))))

    K_e = integrate(R.T * K_b.subs(density) * R)
    C_e = integrate(R.T * C_b.subs(density) * R)
    F_e = integrate(R.T * F_h.subs(density))
    return F_e, C_e, K_e


def in_terms_of_H(expr):
    """Rewrite ``V omega_y`` as ``H g`` (the paper's load factor ``H = omega_y V / g``).

    Examples
    --------
    >>> in_terms_of_H(disc_terms()[0])[0]
    -H*g*m
    """
    return sp.simplify(sp.sympify(expr).subs(V, H * g / omega_y))


def numeric(expr, **values):
    """Evaluate a derived matrix for numbers, e.g. ``numeric(K_b, m=15.0, omega_y=0.05)``.

    Keyword names are the symbol names (``m, J_d, J_p, V, omega_y, Omega, z_d`` and
    the beam's ``rho, A, I, I_p, l``). Returns a numpy array.
    """
    import numpy as np

    expr = sp.sympify(expr)
    subs = {s: values[s.name] for s in expr.free_symbols if s.name in values}
    missing = {s.name for s in expr.free_symbols} - set(values)
    if missing:
        raise ValueError(f"numeric needs values for {sorted(missing)}")
    return np.array(expr.subs(subs).evalf(), dtype=float)
