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

Any base motion
---------------
:func:`general_disc_terms` and :func:`general_point_mass_terms` repeat the
derivation for a base with any angular velocity ``W(t) = (omega_x, omega_y,
omega_z)`` in its own axes (``W' = (alpha_x, alpha_y, alpha_z)``, the Euler
terms of entering or leaving a maneuver), the origin flying at ``V`` along ``z``
and ``z_d`` measured from the centre of the base's rotation. For a point mass::

    F_h = -m [V omega_y + z_d (alpha_y + omega_x omega_z),
              -V omega_x - z_d (alpha_x - omega_y omega_z)]
    C_b = 2 m omega_z [[0, -1], [1, 0]]                      (Coriolis of a roll)
    K_b = -m [[omega_y^2 + omega_z^2, alpha_z - omega_x omega_y],
              [-alpha_z - omega_x omega_y, omega_x^2 + omega_z^2]]

A disc adds, on ``theta_x, theta_y``, ``C_b = (J_p - 2 J_d) omega_z [[0, 1], [-1, 0]]``
and the moments and stiffnesses printed by :func:`general_disc_terms`. With
``omega_x = omega_z = 0`` and ``W' = 0`` all of it reduces to the level turn above
(``tests/test_maneuver_general.py`` checks this, and checks the general equations
against Newton-Euler mechanics in inertial axes). ``C_b`` is non-zero only for a
roll rate ``omega_z`` about the shaft axis.

The longest derivations (:func:`shaft_element_terms`, :func:`general_disc_terms`,
:func:`general_point_mass_terms`, seconds each) are kept in rotorlab's on-disk cache
(:mod:`rotorlab.cache`, namespace ``"derivation"``) as ``sympy.srepr`` text, keyed by the code and
the sympy version, and read back by a parser that rebuilds sympy objects only and runs no code.

Examples
--------
>>> F_h, C_b, K_b = disc_terms()
>>> F_h.T
Matrix([[-V*m*omega_y, 0, -J_p*Omega*omega_y, 0]])
>>> C_b.is_zero_matrix
True
"""
from __future__ import annotations

import ast
import functools
from functools import lru_cache

import sympy as sp

from . import beam_derivation as bd
from .cache import cached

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


def linearise(T, coords, potential=0, substitutions=()):
    """First-order equations of motion from ``L = T - U``: ``M q'' + C q' + K q = F``.

    Each Lagrange equation ``d/dt dL/dq' - dL/dq`` is expanded to first order in
    the coordinates and their derivatives (a Taylor series about rest).

    Parameters
    ----------
    T : sympy expression
        Kinetic energy in the functions ``coords`` of ``t``.
    coords : list of sympy functions of ``t``
    potential : sympy expression, optional
    substitutions : sequence, optional
        Pairs ``(old, new)`` applied to each equation before the coordinates are replaced, e.g. the base
        rates ``omega_x(t) -> omega_x`` and their derivatives ``omega_x'(t) -> alpha_x``.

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
        for old, new in substitutions:
            eq = eq.subs(old, new)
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


def _from_srepr(text: str):
    """The sympy object ``sp.srepr`` wrote as ``text``, rebuilt without ``eval``.

    Only calls of sympy's expression and matrix classes are rebuilt, with numbers, tuples, lists,
    sympy's named constants (``pi``, ``I``...) and, for ``Symbol``, ``Dummy``, ``Function`` and
    ``Float`` only, strings as their arguments; anything else is refused (``ValueError``).
    So a stored derivation is data: reading it runs no code (strings never reach sympify).

    Examples
    --------
    >>> e = sp.Symbol("x", real=True) ** 2 / 3 + sp.pi * sp.Symbol("y")
    >>> _from_srepr(sp.srepr(e)) == e
    True
    >>> _from_srepr("Add('x + 1', Integer(1))")
    Traceback (most recent call last):
    ...
    ValueError: a string argument of Add in a stored expression
    """
    def sympy_name(name, kind):
        obj = getattr(sp, name, None)
        if kind == "call" and isinstance(obj, type) and issubclass(obj, (sp.Basic, sp.MatrixBase)):
            return obj
        if kind == "value" and isinstance(obj, sp.Basic):
            return obj
        raise ValueError(f"{name!r} in a stored expression is no sympy class or constant")

    def build(node):
        if isinstance(node, ast.Constant) and isinstance(node.value, (bool, int, float, str, type(None))):
            return node.value
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub) and isinstance(node.operand, ast.Constant) \
                and type(node.operand.value) in (int, float):
            return -node.operand.value
        if isinstance(node, ast.List):
            return [build(e) for e in node.elts]
        if isinstance(node, ast.Tuple):
            return tuple(build(e) for e in node.elts)
        if isinstance(node, ast.Name):
            return sympy_name(node.id, "value")
        if isinstance(node, ast.Call):
            if isinstance(node.func, ast.Name):
                name, func = node.func.id, sympy_name(node.func.id, "call")
            elif isinstance(node.func, ast.Call):             # Function('x')(t): an undefined function applied
                name, func = "an applied function", build(node.func)
                if not isinstance(func, sp.core.function.UndefinedFunction):
                    raise ValueError("only an undefined function may be applied in a stored expression")
            else:
                raise ValueError("a stored expression calls something other than a sympy class")
            args = [build(a) for a in node.args]
            keywords = {k.arg: build(k.value) for k in node.keywords}
            if any(k is None for k in keywords) or any(isinstance(v, str) for v in keywords.values()):
                raise ValueError(f"a keyword argument of {name} in a stored expression")
            if name not in ("Symbol", "Dummy", "Function", "Float") and any(isinstance(a, str) for a in args):
                raise ValueError(f"a string argument of {name} in a stored expression")
            return func(*args, **keywords)
        raise ValueError(f"a stored expression holds {type(node).__name__}, which is no sympy construct")

    return build(ast.parse(text, mode="eval").body)


def _stored(function):
    """Keep the sympy matrices ``function()`` returns in rotorlab's on-disk cache, as ``srepr`` text.

    The key is the function and the sympy version (and, as for every entry, rotorlab's code);
    an entry is read back with :func:`_from_srepr`, and a result is stored only if it reads back
    equal. The derivations take seconds; reading them, milliseconds.
    """
    @functools.wraps(function)
    def wrapper(*args):
        def compute():
            result = function(*args)
            text = [sp.srepr(x) for x in result]
            exact = all(_from_srepr(t) == x for t, x in zip(text, result))
            return {}, {"srepr": text if exact else None}

        inputs = {"function": function, "args": list(args), "sympy": sp.__version__}
        _, meta = cached("derivation", inputs, compute, expect={}, meta=True)
        if meta.get("srepr") is None:
            return function(*args)
        try:
            return tuple(_from_srepr(t) for t in meta["srepr"])
        except (ValueError, TypeError, SyntaxError):
            return function(*args)

    return wrapper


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
@_stored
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


# ------------------------------------------------------------------ any base motion
#: Symbols of the general base motion: the base's angular velocity ``W = (omega_x,
#: omega_y, omega_z)`` in its own axes, its rate of change ``W' = (alpha_x, alpha_y,
#: alpha_z)`` (the Euler terms), and ``z_d``, the mass's axial station measured from
#: the centre of the base's rotation.
omega_x, omega_z = sp.symbols("omega_x omega_z", real=True)
alpha_x, alpha_y, alpha_z = sp.symbols("alpha_x alpha_y alpha_z", real=True)
RATES = (omega_x, omega_y, omega_z)
ACCELERATIONS = (alpha_x, alpha_y, alpha_z)


def _base_rates():
    """``W(t)`` as functions of time, and the substitutions that freeze them to symbols."""
    W = [sp.Function(f"W_{c}", real=True)(t) for c in "xyz"]
    subs = [(w.diff(t), a) for w, a in zip(W, ACCELERATIONS)] + list(zip(W, RATES))
    return sp.Matrix(W), subs


def general_absolute_velocity(W, r, r_dot):
    """``V e_z + W x r + r'`` in base coordinates, ``r`` measured from the centre of rotation."""
    return sp.Matrix([0, 0, V]) + W.cross(r) + r_dot


def general_disc_angular_velocity(W, theta_x, theta_y):
    """Absolute angular velocity of the disc in its tilted, non-spinning frame, for a base rate ``W``."""
    Rx, Ry = _rot_x(theta_x), _rot_y(theta_y)
    ex, ey = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0])
    w_base = W + theta_x.diff(t) * ex + theta_y.diff(t) * (Rx * ey)
    return tuple((Rx * Ry).T * w_base + sp.Matrix([0, 0, Omega]))


def _general_part(M, C, K, F):
    still = {**{w: 0 for w in RATES}, **{a: 0 for a in ACCELERATIONS}, V: 0}
    return tuple((X - X.subs(still)).applyfunc(sp.simplify) for X in (F, C, K))


@lru_cache(maxsize=None)
def general_disc_equations():
    """Linearised equations of a spinning rigid disc on a base with any angular velocity ``W(t)``.

    The spin ``Omega`` is held relative to the casing; the disc's centre sits at
    ``(x, y, z_d)`` from the centre of the base's rotation, and the base's origin
    flies at ``V`` along its ``z`` axis.

    Returns
    -------
    (M, C, K, F) : sympy matrices on ``[x, y, theta_x, theta_y]``
    """
    W, subs = _base_rates()
    x, y, tx, ty = _coordinates(["x", "y", "theta_x", "theta_y"])
    v = general_absolute_velocity(W, sp.Matrix([x, y, z_d]), sp.Matrix([x.diff(t), y.diff(t), 0]))
    w1, w2, w3 = general_disc_angular_velocity(W, tx, ty)
    T = m * v.dot(v) / 2 + J_d * (w1**2 + w2**2) / 2 + J_p * w3**2 / 2
    return linearise(T, [x, y, tx, ty], substitutions=subs)


@lru_cache(maxsize=None)
@_stored
def general_disc_terms():
    """Maneuver terms ``(F_h, C_b, K_b)`` of a rigid disc for any base motion.

    Everything that vanishes when the base stands still (``W = W' = 0``, ``V = 0``).

    Examples
    --------
    >>> F_h, C_b, K_b = general_disc_terms()
    >>> C_b[0, 1], C_b[2, 3]           # a roll rate couples x-y and theta_x-theta_y
    (-2*m*omega_z, omega_z*(-2*J_d + J_p))
    """
    return _general_part(*general_disc_equations())


@lru_cache(maxsize=None)
@_stored
def general_point_mass_terms():
    """Maneuver terms ``(F_h, C_b, K_b)`` of a point mass on ``[x, y]`` for any base motion.

    Examples
    --------
    >>> F_h, C_b, K_b = general_point_mass_terms()
    >>> F_h.T
    Matrix([[-m*(V*omega_y + alpha_y*z_d + omega_x*omega_z*z_d), m*(V*omega_x + alpha_x*z_d - omega_y*omega_z*z_d)]])
    """
    W, subs = _base_rates()
    x, y = _coordinates(["x", "y"])
    r = sp.Matrix([x, y, z_d])
    v = general_absolute_velocity(W, r, r.diff(t))
    return _general_part(*linearise(m * v.dot(v) / 2, [x, y], substitutions=subs))
