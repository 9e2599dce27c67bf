"""Symbolic derivation of the Rayleigh-beam shaft element (sympy).

The book's beam chapter shows this module; :mod:`rotorlab.elements` holds the
closed-form numeric matrices that the solvers use, and the tests check that the
two agree entry by entry.

Conventions (the paper's): the shaft runs along ``z``; each node carries
``x, y, theta_x, theta_y``. Small rotations follow the right-hand rule, so the
slopes of the deflection curves are

.. math::  \\theta_y = \\partial x / \\partial z, \\qquad \\theta_x = -\\partial y / \\partial z .

The element degrees of freedom are ordered
``[x_A, y_A, theta_xA, theta_yA, x_B, y_B, theta_xB, theta_yB]``.

Energies of a spinning Rayleigh beam (spin speed :math:`\\Omega` about ``+z``)::

    T = 1/2 rho A  int (x'^2 + y'^2) dz                    -> M_T
      + 1/2 rho I  int (theta_x'^2 + theta_y'^2) dz        -> M_R
      + Omega rho I_p int theta_x' theta_y dz               -> G
    U = 1/2 E I    int (x''^2 + y''^2) dz                   -> K

(dots are time derivatives, written ``'`` above for plain text). Lagrange's
equations give ``M q'' - Omega G q' + K q = f`` with ``M = M_T + M_R`` and the
gyroscopic matrix in the paper's sign convention ``G = A^T - A``, where
``T_gyro = Omega q'^T A q``.

Examples
--------
>>> from rotorlab.beam_derivation import element_matrices_symbolic
>>> mats = element_matrices_symbolic()
>>> sorted(mats)
['G', 'K', 'M_R', 'M_T']
>>> mats["K"][0, 0]
12*E*I/l**3
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

#: Symbols used in the derivation: coordinate, element length and section data.
z, l = sp.symbols("z l", positive=True)
rho, E, A, I, I_p = sp.symbols("rho E A I I_p", positive=True)


def hermite_shape_functions():
    """Return the four cubic Hermite shape functions ``(N1, N2, N3, N4)`` on ``[0, l]``.

    ``N1, N3`` interpolate the end displacements and ``N2, N4`` the end slopes.

    Examples
    --------
    >>> N1, N2, N3, N4 = hermite_shape_functions()
    >>> [N.subs(z, 0) for N in (N1, N2, N3, N4)]
    [1, 0, 0, 0]
    """
    xi = z / l
    N1 = 1 - 3 * xi**2 + 2 * xi**3
    N2 = l * (xi - 2 * xi**2 + xi**3)
    N3 = 3 * xi**2 - 2 * xi**3
    N4 = l * (-(xi**2) + xi**3)
    return N1, N2, N3, N4


def interpolation_rows():
    """Rows that map the 8 element DOFs to ``x(z)``, ``y(z)``, ``theta_x(z)``, ``theta_y(z)``.

    Returns
    -------
    dict of sympy.Matrix
        Each value is a 1 x 8 row; e.g. ``x(z) = rows["x"] * q``.
    """
    N1, N2, N3, N4 = hermite_shape_functions()
    # x-z plane: x = N1 x_A + N2 theta_yA + N3 x_B + N4 theta_yB   (theta_y = dx/dz)
    Nx = sp.Matrix([[N1, 0, 0, N2, N3, 0, 0, N4]])
    # y-z plane: y = N1 y_A - N2 theta_xA + N3 y_B - N4 theta_xB   (theta_x = -dy/dz)
    Ny = sp.Matrix([[0, N1, -N2, 0, 0, N3, -N4, 0]])
    return {
        "x": Nx,
        "y": Ny,
        "theta_x": -Ny.diff(z),
        "theta_y": Nx.diff(z),
    }


def _integrate(expr_matrix):
    return expr_matrix.applyfunc(lambda e: sp.factor(sp.integrate(sp.expand(e), (z, 0, l))))


@lru_cache(maxsize=None)
def element_matrices_symbolic():
    """Derive ``M_T``, ``M_R``, ``K`` and ``G`` of the Rayleigh-beam element.

    Returns
    -------
    dict of sympy.Matrix
        ``M_T = rho A int Nx^T Nx + Ny^T Ny``, ``M_R = rho I int (...)`` of the
        slopes, ``K = E I int`` of the curvatures, and the gyroscopic ``G``
        (paper's sign: the equation of motion reads ``M q'' - Omega G q' + K q``).
        Symbols: ``rho, E, A, I, I_p, l`` from this module.
    """
    r = interpolation_rows()
    Nx, Ny, Tx, Ty = r["x"], r["y"], r["theta_x"], r["theta_y"]
    M_T = rho * A * _integrate(Nx.T * Nx + Ny.T * Ny)
    M_R = rho * I * _integrate(Tx.T * Tx + Ty.T * Ty)
    K = E * I * _integrate(Nx.diff(z, 2).T * Nx.diff(z, 2) + Ny.diff(z, 2).T * Ny.diff(z, 2))
    # T_gyro = Omega * rho I_p int theta_x' theta_y dz = Omega q'^T A_g q
    A_g = rho * I_p * _integrate(Tx.T * Ty)
    G = (A_g.T - A_g).applyfunc(sp.factor)
    return {"M_T": M_T.applyfunc(sp.factor), "M_R": M_R.applyfunc(sp.factor),
            "K": K.applyfunc(sp.factor), "G": G}


def element_matrices_numeric(length, area, second_moment, polar_moment, density, youngs_modulus):
    """Evaluate the symbolic element matrices for numbers (slow; for tests and the book).

    Parameters
    ----------
    length, area, second_moment, polar_moment, density, youngs_modulus : float
        Element length (m), cross-section area (m^2), diametral and polar second
        moments of area (m^4), density (kg/m^3) and Young's modulus (Pa).

    Returns
    -------
    dict of numpy.ndarray
        The 8 x 8 matrices ``M_T, M_R, K, G``.
    """
    import numpy as np

    values = {l: length, A: area, I: second_moment, I_p: polar_moment, rho: density, E: youngs_modulus}
    mats = element_matrices_symbolic()
    return {k: np.array(v.subs(values).evalf(), dtype=float) for k, v in mats.items()}


def rigid_disc_gyroscopic_symbolic():
    """Gyroscopic matrix of a rigid disc on ``[theta_x, theta_y]``, from its kinetic energy.

    The spin-axis angular velocity of a disc tilted by ``theta_x`` then
    ``theta_y`` is ``Omega + theta_x' theta_y`` to second order, so
    ``T = 1/2 J_d (theta_x'^2 + theta_y'^2) + J_p Omega theta_x' theta_y + const``.

    Returns
    -------
    sympy.Matrix
        ``[[0, -J_p], [J_p, 0]]`` in the paper's sign convention.

    Examples
    --------
    >>> rigid_disc_gyroscopic_symbolic()
    Matrix([
    [  0, -J_p],
    [J_p,    0]])
    """
    J_p = sp.Symbol("J_p", positive=True)
    A_g = sp.Matrix([[0, J_p], [0, 0]])  # T_gyro = Omega [tx', ty'] A_g [tx, ty]^T
    return A_g.T - A_g


# ---------------------------------------------------------------------------
# The Timoshenko element: shear deformation added to the Rayleigh beam
# ---------------------------------------------------------------------------
#: Shear parameter ``Phi = 12 E I / (kappa G A l^2)`` of the Timoshenko element (0: no shear).
Phi = sp.Symbol("Phi", nonnegative=True)


def timoshenko_shape_functions():
    """Deflection and section-rotation shape functions of the shear-deformable beam.

    In a Timoshenko beam the section rotation ``psi`` is no longer the slope
    ``w'``: the two differ by the shear strain ``gamma = w' - psi``. The shape
    functions are the exact static solution of the beam's homogeneous equations
    ``(kappa G A gamma)' = 0`` and ``E I psi'' + kappa G A gamma = 0``: ``w`` is a
    cubic ``a0 + a1 z + a2 z^2 + a3 z^3``, the shear strain is constant,
    ``gamma = -6 a3 E I / (kappa G A) = -a3 Phi l^2 / 2``, and ``psi = w' - gamma``.
    The four coefficients follow from the end values ``[w_A, psi_A, w_B, psi_B]``.

    Returns
    -------
    (sympy.Matrix, sympy.Matrix)
        Rows ``N_w`` and ``N_psi`` (1 x 4) with ``w(z) = N_w q`` and
        ``psi(z) = N_psi q`` on ``[w_A, psi_A, w_B, psi_B]``. At ``Phi = 0`` they
        are the Hermite functions and their derivatives.

    Examples
    --------
    >>> N_w, N_psi = timoshenko_shape_functions()
    >>> hermite = sp.Matrix([hermite_shape_functions()])
    >>> sp.simplify(N_w.subs(Phi, 0) - hermite) == sp.zeros(1, 4)
    True
    >>> sp.simplify(N_psi.subs(Phi, 0) - hermite.diff(z)) == sp.zeros(1, 4)
    True
    >>> sp.simplify(N_psi[1].subs(z, 0))
    1
    """
    a = sp.symbols("a0:4")
    w = a[0] + a[1] * z + a[2] * z**2 + a[3] * z**3
    gamma = -a[3] * Phi * l**2 / 2
    psi = sp.diff(w, z) - gamma
    q = sp.symbols("q0:4")
    ends = [sp.Eq(w.subs(z, 0), q[0]), sp.Eq(psi.subs(z, 0), q[1]),
            sp.Eq(w.subs(z, l), q[2]), sp.Eq(psi.subs(z, l), q[3])]
    sol = sp.solve(ends, a, dict=True)[0]
    w_q, psi_q = sp.expand(w.subs(sol)), sp.expand(psi.subs(sol))
    N_w = sp.Matrix([[sp.factor(w_q.coeff(qk)) for qk in q]])
    N_psi = sp.Matrix([[sp.factor(psi_q.coeff(qk)) for qk in q]])
    return N_w, N_psi


def _integrate_rational(expr_matrix):
    return expr_matrix.applyfunc(
        lambda e: sp.factor(sp.integrate(sp.expand(sp.together(e) * (1 + Phi) ** 2), (z, 0, l)) / (1 + Phi) ** 2))


@lru_cache(maxsize=None)
def timoshenko_planar_symbolic():
    """Planar (one bending plane) matrices of the Timoshenko element on ``[w_A, psi_A, w_B, psi_B]``.

    Energies, with ``gamma = w' - psi`` the shear strain::

        T = 1/2 rho A int w'^2 dz + 1/2 rho I int psi'^2 dz      (dots: time)
        U = 1/2 E I int (psi')^2 dz + 1/2 kappa G A int gamma^2 dz

    The shear term is written with ``kappa G A = 12 E I / (Phi l^2)``, so the
    matrices depend on the section only through ``rho A``, ``rho I``, ``E I`` and ``Phi``.

    Returns
    -------
    dict of sympy.Matrix
        ``"nn"`` (``M_T / (rho A)``), ``"dd"`` (``M_R / (rho I)``) and ``"cc"``
        (``K / (E I)``), each 4 x 4. At ``Phi = 0`` they are the Rayleigh element's.

    Examples
    --------
    >>> p = timoshenko_planar_symbolic()
    >>> sp.factor(p["cc"][1, 1])
    (Phi + 4)/(l*(Phi + 1))
    """
    N_w, N_psi = timoshenko_shape_functions()
    gamma = N_w.diff(z) - N_psi
    nn = _integrate_rational(N_w.T * N_w)
    dd = _integrate_rational(N_psi.T * N_psi)
    bending = _integrate_rational(N_psi.diff(z).T * N_psi.diff(z))
    # kappa G A / (E I) = 12 / (Phi l^2); gamma is proportional to Phi, so the product stays finite at Phi = 0
    shear = _integrate_rational((gamma.T * gamma).applyfunc(lambda e: sp.cancel(12 * e / (Phi * l**2))))
    cc = (bending + shear).applyfunc(sp.factor)
    return {"nn": nn, "dd": dd, "cc": cc}


@lru_cache(maxsize=None)
def timoshenko_matrices_symbolic():
    """``M_T``, ``M_R``, ``K`` and ``G`` of the 8-DOF Timoshenko element (sympy).

    The planar matrices of :func:`timoshenko_planar_symbolic` are placed in both
    bending planes with the element's sign convention (the rotations
    ``theta_y = psi_xz`` and ``theta_x = -psi_yz`` are now section rotations, not
    slopes); the gyroscopic matrix comes from
    ``T_gyro = Omega rho I_p int theta_x' theta_y dz`` as in the Rayleigh element.

    Examples
    --------
    >>> mats = timoshenko_matrices_symbolic()
    >>> sp.simplify(mats["K"].subs(Phi, 0) - element_matrices_symbolic()["K"]) == sp.zeros(8, 8)
    True
    """
    N_w, N_psi = timoshenko_shape_functions()
    zero = sp.Integer(0)

    def row(entries, where):
        r = [zero] * 8
        for k, e in zip(where, entries):
            r[k] = e
        return sp.Matrix([r])

    xz, yz = (0, 3, 4, 7), (1, 2, 5, 6)
    flip = (1, -1, 1, -1)
    Nx = row(list(N_w), xz)
    Ny = row([s * e for s, e in zip(flip, N_w)], yz)
    Ty = row(list(N_psi), xz)                                  # theta_y = psi of the x-z plane
    Tx = row([-s * e for s, e in zip(flip, N_psi)], yz)        # theta_x = -psi of the y-z plane
    gx = Nx.diff(z) - Ty
    gy = Ny.diff(z) + Tx
    M_T = rho * A * _integrate_rational(Nx.T * Nx + Ny.T * Ny)
    M_R = rho * I * _integrate_rational(Tx.T * Tx + Ty.T * Ty)
    bend = _integrate_rational(Tx.diff(z).T * Tx.diff(z) + Ty.diff(z).T * Ty.diff(z))
    shear = _integrate_rational((gx.T * gx + gy.T * gy).applyfunc(lambda e: sp.cancel(12 * e / (Phi * l**2))))
    K = E * I * (bend + shear)
    A_g = rho * I_p * _integrate_rational(Tx.T * Ty)
    G = A_g.T - A_g
    return {k: v.applyfunc(sp.factor) for k, v in
            {"M_T": M_T, "M_R": M_R, "K": K, "G": G}.items()}


def timoshenko_matrices_numeric(length, area, second_moment, polar_moment, density, youngs_modulus,
                                shear_parameter):
    """Evaluate :func:`timoshenko_matrices_symbolic` for numbers (slow; for tests and the book).

    Parameters are those of :func:`element_matrices_numeric`, plus
    ``shear_parameter`` ``Phi = 12 E I / (kappa G A l^2)`` (>= 0).

    Returns
    -------
    dict of numpy.ndarray
        The 8 x 8 matrices ``M_T, M_R, K, G``.
    """
    import numpy as np

    values = {l: length, A: area, I: second_moment, I_p: polar_moment, rho: density, E: youngs_modulus,
              Phi: shear_parameter}
    mats = timoshenko_matrices_symbolic()
    return {k: np.array(v.subs(values).evalf(), dtype=float) for k, v in mats.items()}


def parse_printed_entry(entry: str):
    """A matrix entry as the paper prints it (``"22l"``, ``"-3l^2"``, ``"0"``) as a sympy expression in ``l``.

    Examples
    --------
    >>> parse_printed_entry("-3l^2"), parse_printed_entry("22l"), parse_printed_entry("156")
    (-3*l**2, 22*l, 156)
    """
    import re

    if not isinstance(entry, str) or not re.fullmatch(r"[-+]?\d*l?(\^\d+)?", entry.strip()) or not entry.strip():
        raise ValueError(f"entry must be a printed matrix entry such as '22l' or '-3l^2', got {entry!r}")
    text = re.sub(r"(\d)l", r"\1*l", entry.strip()).replace("^", "**")
    return sp.sympify(text, locals={"l": l})


def compare_printed(printed_rows, derived, row_of) -> tuple:
    """Compare a printed matrix with a derived one, entry by entry.

    Parameters
    ----------
    printed_rows : list of list
        The printed rows, each a list of entries (sympy expressions, see
        :func:`parse_printed_entry`); a row may be short (the missing entries count as wrong).
    derived : sympy.Matrix
        The matrix it should be (8 x 8 for an element), divided by the same scalar factor.
    row_of : list of int or None
        For each printed row, the row of ``derived`` it stands for (``None``: a printed row that
        belongs to no row of the matrix).

    Returns
    -------
    rows : list of (int or None, list of (printed, derived, agrees))
        Per printed row, its derived row index and, per column, the printed entry (``None`` where
        the printed row is short), the derived one (``None`` for a row that belongs nowhere), and
        whether they are equal.
    n_wrong : int
        Entries that disagree (every entry of a row that belongs nowhere counts).

    Examples
    --------
    >>> derived = sp.Matrix([[1, l], [l, 2]])
    >>> rows, n_wrong = compare_printed([[1, l], [l, 3]], derived, [0, 1])
    >>> n_wrong, rows[1][1][1]
    (1, (3, 2, False))
    """
    if len(printed_rows) != len(row_of):
        raise ValueError(f"row_of must name a row for each of the {len(printed_rows)} printed rows, got {len(row_of)}")
    n_cols = derived.shape[1]
    out, n_wrong = [], 0
    for printed_row, i in zip(printed_rows, row_of):
        if i is None:
            cells = [(value, None, False) for value in printed_row]
        else:
            padded = list(printed_row) + [None] * (n_cols - len(printed_row))
            cells = [(value, derived[i, j], value is not None and sp.simplify(value - derived[i, j]) == 0)
                     for j, value in enumerate(padded)]
        n_wrong += sum(not ok for _, _, ok in cells)
        out.append((i, cells))
    return out, n_wrong
