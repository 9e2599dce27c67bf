"""Plain fluid-film journal bearings in the short-bearing (Ocvirk) approximation.

A journal of diameter ``D`` turns at ``Omega`` in a bearing of length ``L`` with radial clearance
``c``, lubricated by an oil of viscosity ``eta``, and carries a steady load ``W`` (the rotor's weight
on it, along ``-y``). For ``L / D`` below about 0.5 the circumferential pressure flow is small beside
the axial one, and the Reynolds equation integrates in closed form over the length. With the
cavitated half of the film set to zero pressure (the Guembel, or pi-film, condition) the film force
and its derivatives are closed forms of the eccentricity ratio ``epsilon = e / c`` alone:

- the load relation: the modified Sommerfeld number
  ``S_s = D Omega eta L^3 / (8 W c^2) = (1 - eps^2)^2 / (eps sqrt(16 eps^2 + pi^2 (1 - eps^2)))``
  (:func:`modified_sommerfeld_number`, inverted by :meth:`ShortJournalBearing.eccentricity_ratio`);
- the attitude angle ``tan(phi) = pi sqrt(1 - eps^2) / (4 eps)`` between load and eccentricity;
- eight linearised coefficients ``K = (W / c) a(eps)``, ``C = (W / (c Omega)) b(eps)``
  (:func:`dimensionless_coefficients`), in the form of Friswell et al. (2010), chapter 5.

The frame is rotorlab's: ``x`` horizontal, ``y`` up, the load along ``-y``, the spin from ``+x``
towards ``+y``. ``K`` is not symmetric: the cross-coupled stiffness ``K_xy != K_yx`` feeds energy
into a forward whirl and sets the bearing's stability threshold (oil whirl, oil whip).

:class:`FluidFilmBearing` places one of these bearings at a shaft node of a
:class:`rotorlab.Rotor`; the rotor's matrices then depend on the speed
(:meth:`rotorlab.Rotor.stiffness_matrix`, :meth:`rotorlab.Rotor.damping_matrix`), and
:func:`rotorlab.modal`, :func:`rotorlab.campbell` and :func:`rotorlab.unbalance_response` use them
at each speed.

Examples
--------
>>> b = ShortJournalBearing(diameter=0.04, length=0.02, radial_clearance=5e-5, viscosity=0.02, load=171.5)
>>> round(float(b.eccentricity_ratio(800.0)), 4)
0.195
>>> K, C = b.coefficients(800.0)
>>> bool(K[0, 1] > 0 > K[1, 0])          # cross-coupled stiffness, opposite signs
True
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import integrate, linalg, optimize

from . import _checks


def modified_sommerfeld_number(eccentricity_ratio):
    """The short bearing's load relation ``S_s(eps) = (1 - eps^2)^2 / (eps sqrt(16 eps^2 + pi^2 (1 - eps^2)))``.

    ``S_s = D Omega eta L^3 / (8 W c^2)``; it falls from infinity at ``eps = 0`` (no load, or
    infinite speed) to 0 at ``eps = 1`` (the journal touches the bearing).

    Parameters
    ----------
    eccentricity_ratio : float or array_like
        ``eps = e / c``, in ``(0, 1)``.

    Examples
    --------
    >>> round(float(modified_sommerfeld_number(0.5)), 5)
    0.33316
    """
    e = np.asarray(eccentricity_ratio, dtype=float)
    if np.any(~np.isfinite(e)) or np.any(e <= 0.0) or np.any(e >= 1.0):
        raise ValueError(f"eccentricity_ratio must lie in (0, 1), got {eccentricity_ratio!r}")
    e2 = e * e
    out = (1.0 - e2) ** 2 / (e * np.sqrt(16.0 * e2 + np.pi**2 * (1.0 - e2)))
    return out if out.ndim else float(out)


def attitude_angle(eccentricity_ratio):
    """Angle between the load line and the line of centres, rad: ``tan(phi) = pi sqrt(1 - eps^2) / (4 eps)``.

    Examples
    --------
    >>> round(float(attitude_angle(1e-9)), 6) == round(np.pi / 2, 6)    # light load: at right angles
    True
    """
    e = np.asarray(eccentricity_ratio, dtype=float)
    if np.any(~np.isfinite(e)) or np.any(e <= 0.0) or np.any(e >= 1.0):
        raise ValueError(f"eccentricity_ratio must lie in (0, 1), got {eccentricity_ratio!r}")
    out = np.arctan2(np.pi * np.sqrt(1.0 - e * e), 4.0 * e)
    return out if out.ndim else float(out)


def dimensionless_coefficients(eccentricity_ratio):
    """The short bearing's eight coefficients, scaled: ``a = K c / W`` and ``b = C c Omega / W``.

    In rotorlab's frame (load along ``-y``, spin from ``+x`` to ``+y``), with
    ``h0 = (pi^2 (1 - eps^2) + 16 eps^2)^(-3/2)``:

    - ``a_xx = 4 h0 (pi^2 (2 - eps^2) + 16 eps^2)``
    - ``a_xy = h0 pi (pi^2 (1 - eps^2)^2 - 16 eps^4) / (eps sqrt(1 - eps^2))``
    - ``a_yx = -h0 pi (pi^2 (1 - eps^2)(1 + 2 eps^2) + 32 eps^2 (1 + eps^2)) / (eps sqrt(1 - eps^2))``
    - ``a_yy = 4 h0 (pi^2 (1 + 2 eps^2) + 32 eps^2 (1 + eps^2) / (1 - eps^2))``
    - ``b_xx = 2 pi h0 sqrt(1 - eps^2) (pi^2 (1 + 2 eps^2) - 16 eps^2) / eps``
    - ``b_xy = b_yx = -8 h0 (pi^2 (1 + 2 eps^2) - 16 eps^2)``
    - ``b_yy = 2 pi h0 (pi^2 (1 - eps^2)^2 + 48 eps^2) / (eps sqrt(1 - eps^2))``

    (Friswell et al. 2010, chapter 5; the tests check them against a numerical integral of
    the short-bearing pressure, differentiated by finite differences.)

    Parameters
    ----------
    eccentricity_ratio : float
        ``eps``, in ``(0, 1)``.

    Returns
    -------
    a, b : ndarray, shape (2, 2)
        Rows and columns ``(x, y)``; ``K_ij = -dF_i/dq_j``, ``C_ij = -dF_i/dq'_j``.

    Examples
    --------
    >>> a, b = dimensionless_coefficients(0.5)
    >>> bool(np.allclose(b, b.T))           # the damping is symmetric, the stiffness is not
    True
    >>> bool(np.isclose(a[0, 1], a[1, 0]))
    False
    """
    e = _checks.in_range("eccentricity_ratio", eccentricity_ratio, 0.0, 1.0, low_open=True, high_open=True)
    e2, pi2 = e * e, np.pi**2
    h0 = 1.0 / (pi2 * (1.0 - e2) + 16.0 * e2) ** 1.5
    s = np.sqrt(1.0 - e2)
    a = h0 * np.array([
        [4.0 * (pi2 * (2.0 - e2) + 16.0 * e2),
         np.pi * (pi2 * (1.0 - e2) ** 2 - 16.0 * e2 * e2) / (e * s)],
        [-np.pi * (pi2 * (1.0 - e2) * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2)) / (e * s),
         4.0 * (pi2 * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2) / (1.0 - e2))]])
    b_xy = -8.0 * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2)
    b = h0 * np.array([
        [2.0 * np.pi * s * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2) / e, b_xy],
        [b_xy, 2.0 * np.pi * (pi2 * (1.0 - e2) ** 2 + 48.0 * e2) / (e * s)]])
    return a, b


@dataclass(frozen=True)
class ShortJournalBearing:
    """A plain cylindrical journal bearing, short-bearing theory, under a steady load along ``-y``.

    Parameters
    ----------
    diameter : float
        Journal diameter ``D``, m (> 0).
    length : float
        Axial length ``L``, m (> 0); the theory holds best for ``L / D <= 0.5``.
    radial_clearance : float
        ``c``, m (> 0, below ``diameter / 10``).
    viscosity : float
        Dynamic viscosity ``eta`` of the oil, Pa s (> 0).
    load : float
        Steady load ``W`` the bearing carries, N (> 0): the rotor's weight on it.

    Examples
    --------
    >>> b = ShortJournalBearing(diameter=0.04, length=0.02, radial_clearance=5e-5, viscosity=0.02, load=171.5)
    >>> round(float(b.sommerfeld_number(800.0)), 3)
    1.901
    >>> ShortJournalBearing(diameter=0.04, length=0.02, radial_clearance=-1.0, viscosity=0.02, load=1.0)
    Traceback (most recent call last):
    ...
    ValueError: radial_clearance must be > 0 m, got -1.0
    """

    diameter: float
    length: float
    radial_clearance: float
    viscosity: float
    load: float

    def __post_init__(self):
        _checks.positive("diameter", self.diameter, "m")
        _checks.positive("length", self.length, "m")
        _checks.positive("radial_clearance", self.radial_clearance, "m")
        _checks.positive("viscosity", self.viscosity, "Pa s")
        _checks.positive("load", self.load, "N")
        if not self.radial_clearance < self.diameter / 10.0:
            raise ValueError(f"radial_clearance must be below diameter / 10 = {self.diameter / 10.0:g} m "
                             f"(a thin film), got {self.radial_clearance!r}")

    @staticmethod
    def _speed(speed):
        return _checks.positive("speed", speed, "rad/s (a fluid-film bearing carries no load at rest)")

    def sommerfeld_number(self, speed: float) -> float:
        """The (classical) Sommerfeld number ``S = eta N L D / W (R / c)^2``, ``N = Omega / 2 pi`` in rev/s.

        Parameters
        ----------
        speed : float
            Spin speed ``Omega``, rad/s (> 0).
        """
        speed = self._speed(speed)
        R = self.diameter / 2.0
        return float(self.viscosity * speed / (2.0 * np.pi) * self.length * self.diameter / self.load
                     * (R / self.radial_clearance) ** 2)

    def modified_sommerfeld_number(self, speed: float) -> float:
        """``S_s = D Omega eta L^3 / (8 W c^2) = pi (L / D)^2 S``, the short bearing's load parameter."""
        return float(np.pi * (self.length / self.diameter) ** 2 * self.sommerfeld_number(speed))

    def eccentricity_ratio(self, speed: float) -> float:
        """``eps = e / c`` at which the film carries the load at ``speed`` (rad/s): ``S_s(eps) = S_s``.

        Examples
        --------
        >>> b = ShortJournalBearing(diameter=0.04, length=0.02, radial_clearance=5e-5, viscosity=0.02, load=171.5)
        >>> bool(b.eccentricity_ratio(2000.0) < b.eccentricity_ratio(200.0))    # faster: the journal rises
        True
        """
        target = self.modified_sommerfeld_number(speed)
        # S_s(eps) falls monotonically from +inf to 0 on (0, 1); solve in log form for accuracy
        g = lambda e: np.log(modified_sommerfeld_number(e)) - np.log(target)
        lo, hi = 1e-12, 1.0 - 1e-12
        if g(lo) <= 0.0:
            return lo
        if g(hi) >= 0.0:
            raise ValueError(f"speed: at {speed!r} rad/s the film cannot carry the load (eccentricity ratio -> 1)")
        return float(optimize.brentq(g, lo, hi, xtol=1e-15, rtol=1e-14))

    def attitude_angle(self, speed: float) -> float:
        """Angle between the load line and the line of centres at ``speed``, rad."""
        return attitude_angle(self.eccentricity_ratio(speed))

    def journal_position(self, speed: float) -> np.ndarray:
        """Static position ``(x, y)`` of the journal centre in the bearing at ``speed``, m.

        The journal sits ``e = eps c`` from the bearing centre, below it and ahead in the sense
        of rotation by the attitude angle.
        """
        eps = self.eccentricity_ratio(speed)
        phi = attitude_angle(eps)
        e = eps * self.radial_clearance
        return np.array([e * np.sin(phi), -e * np.cos(phi)])

    def coefficients(self, speed: float):
        """The linearised stiffness and damping of the film at ``speed`` (rad/s).

        Returns
        -------
        K : ndarray, shape (2, 2)
            N/m, rows and columns ``(x, y)``, not symmetric.
        C : ndarray, shape (2, 2)
            N s/m, symmetric.

        Examples
        --------
        >>> b = ShortJournalBearing(diameter=0.04, length=0.02, radial_clearance=5e-5, viscosity=0.02, load=171.5)
        >>> K, C = b.coefficients(800.0)
        >>> K.shape, C.shape
        ((2, 2), (2, 2))
        """
        speed = self._speed(speed)
        a, b = dimensionless_coefficients(self.eccentricity_ratio(speed))
        scale = self.load / self.radial_clearance
        return scale * a, scale / speed * b

    def film_force(self, speed: float, x: float, y: float, vx: float = 0.0, vy: float = 0.0, *,
                   n_points: int = 40001) -> np.ndarray:
        """The film's force on the journal, N, by quadrature of the short-bearing pressure: the readable reference.

        The closed forms above come from integrating the short-bearing Reynolds equation over
        ``theta`` by hand; this does that integral numerically instead. The pressure, parabolic
        over the length in short-bearing theory, integrates over ``z`` to
        ``-(eta L^3 / (2 h^3)) (Omega (x sin theta - y cos theta) - 2 (vx cos theta + vy sin theta))``
        with the film thickness ``h = c - x cos theta - y sin theta``; negative values are set to
        zero (the pi-film, as in the closed forms), and the force ``-R int (cos theta, sin theta) p d theta``
        follows by the trapezoidal rule on ``n_points`` points. At :meth:`journal_position` it
        balances the load, and its central differences are :meth:`coefficients`
        (``tests/test_fluid_film.py``).

        Parameters
        ----------
        speed : float
            Spin speed ``Omega``, rad/s (> 0).
        x, y : float
            Journal centre in the bearing, m, inside the clearance circle (``x^2 + y^2 < c^2``).
        vx, vy : float
            Journal velocity, m/s.
        n_points : int
            Quadrature points over ``0 <= theta <= 2 pi`` (>= 101).

        Returns
        -------
        ndarray, shape (2,)
            ``(F_x, F_y)`` on the journal, N.

        Examples
        --------
        >>> b = ShortJournalBearing(diameter=0.04, length=0.02, radial_clearance=5e-5, viscosity=0.02, load=171.5)
        >>> F = b.film_force(800.0, *b.journal_position(800.0))
        >>> abs(round(float(F[0]), 3)), round(float(F[1]), 3)        # holds the journal up against the load
        (0.0, 171.5)
        """
        speed = self._speed(speed)
        x, y = _checks.finite("x", x), _checks.finite("y", y)
        vx, vy = _checks.finite("vx", vx), _checks.finite("vy", vy)
        n_points = _checks.integer("n_points", n_points, minimum=101)
        c = self.radial_clearance
        if not x * x + y * y < c * c:
            raise ValueError(f"x, y must lie inside the clearance circle of radius {c:g} m, got "
                             f"({x!r}, {y!r}) m at {np.hypot(x, y):g} m from the centre")
        R, L, eta = self.diameter / 2, self.length, self.viscosity
        theta = np.linspace(0.0, 2 * np.pi, n_points)
        cos, sin = np.cos(theta), np.sin(theta)
        h = c - x * cos - y * sin
        p = np.maximum(-(eta * L**3 / (2 * h**3)) * (speed * (x * sin - y * cos) - 2 * (vx * cos + vy * sin)), 0.0)
        return -R * np.array([integrate.trapezoid(p * cos, theta), integrate.trapezoid(p * sin, theta)])


@dataclass(frozen=True)
class FluidFilmBearing:
    """A fluid-film journal bearing from a shaft node to ground: speed-dependent, cross-coupled.

    The part a :class:`rotorlab.Rotor` holds (``fluid_film_bearings=``). Its stiffness and
    damping are the film's at the spin speed (:meth:`ShortJournalBearing.coefficients`): ``K`` is
    not symmetric, and neither exists at rest, so a rotor with one has matrices only at a speed
    (:meth:`rotorlab.Rotor.stiffness_matrix`, :meth:`rotorlab.Rotor.damping_matrix`).

    Parameters
    ----------
    node : int
        Shaft node (1-based).
    film : ShortJournalBearing
        The bearing's geometry, oil and load.
    name : str, optional
        Part name, e.g. ``"bearing1"``; set by the assembly if empty.

    Examples
    --------
    >>> film = ShortJournalBearing(diameter=0.04, length=0.02, radial_clearance=5e-5, viscosity=0.02, load=171.5)
    >>> K, C = FluidFilmBearing(node=1, film=film).coefficients(800.0)
    >>> bool(K[0, 1] != K[1, 0])
    True
    """

    node: int
    film: ShortJournalBearing
    name: str = ""

    #: A fluid-film bearing joins its node to ground (no outer ring).
    ring = None

    def __post_init__(self):
        _checks.integer("node", self.node, minimum=1)
        if not isinstance(self.film, ShortJournalBearing):
            raise ValueError(f"film must be a rotorlab.fluid_film.ShortJournalBearing, got {type(self.film).__name__}")

    def coefficients(self, speed: float):
        """``(K, C)``, each 2 x 2 on ``(x, y)`` of the node, N/m and N s/m, at ``speed`` (rad/s)."""
        return self.film.coefficients(speed)


def jeffcott_on_films_eigenvalues(bearing: ShortJournalBearing, speed: float, *, shaft_stiffness: float,
                                  disc_mass: float) -> np.ndarray:
    """Eigenvalues (1/s) of a Jeffcott rotor on two identical short bearings, massless journals: an independent model.

    A disc of mass ``m`` at mid-span of a massless shaft of mid-span stiffness ``k`` (so
    ``k / 2`` to each journal), the journals massless and held by the film's ``K, C``
    (:meth:`ShortJournalBearing.coefficients`). With the disc displacement ``u``, its velocity
    ``u'`` and the journal displacement ``w`` the motion is first order in ``(u, u', w)``::

        m u''  = -k (u - w)
        C w'   = (k / 2)(u - w) - K w

    six eigenvalues. It is written by hand, apart from the finite-element rotor, so that the
    onset of oil whirl of :func:`on_fluid_film_bearings` on a Jeffcott-like rotor can be checked
    against it (``book/fluid_film.ipynb``, ``tests/test_fluid_film.py``).

    Parameters
    ----------
    bearing : ShortJournalBearing
        One of the two bearings; its ``load`` is half the disc's weight.
    speed : float
        Spin speed, rad/s (> 0).
    shaft_stiffness : float
        ``k``, the shaft's stiffness at the disc with the ends held, N/m (> 0).
    disc_mass : float
        ``m``, kg (> 0).

    Returns
    -------
    ndarray of complex, shape (6,)
        By descending real part: the first is the least stable mode.

    Examples
    --------
    >>> b = ShortJournalBearing(diameter=0.04, length=0.02, radial_clearance=5e-5, viscosity=0.02, load=49.0)
    >>> lam = jeffcott_on_films_eigenvalues(b, 3000.0, shaft_stiffness=8.3e6, disc_mass=10.0)
    >>> bool(lam[0].real > 0)                 # far above the onset: oil whip grows
    True
    """
    if not isinstance(bearing, ShortJournalBearing):
        raise ValueError(f"bearing must be a ShortJournalBearing, got {type(bearing).__name__}")
    k = _checks.positive("shaft_stiffness", shaft_stiffness, "N/m")
    m = _checks.positive("disc_mass", disc_mass, "kg")
    K, Cb = bearing.coefficients(speed)
    Ci, I, Z = np.linalg.inv(Cb), np.eye(2), np.zeros((2, 2))
    A = np.block([[Z, I, Z], [-k / m * I, Z, k / m * I],
                  [Ci * k / 2, Z, -Ci @ (k / 2 * I + K)]])
    lam = linalg.eigvals(A)
    return lam[np.argsort(-lam.real, kind="stable")]


def bearing_loads(rotor) -> np.ndarray:
    """The static load each linear bearing of ``rotor`` carries under gravity, N (one per bearing).

    The reaction ``k y`` of each bearing at the static deflection ``K q = f_g`` (exact for two
    bearings, where the reactions do not depend on the stiffnesses).

    Examples
    --------
    >>> import rotorlab as rl
    >>> [round(float(w), 1) for w in bearing_loads(rl.paper_rotor("table1"))]   # 35 kg in all
    [155.2, 187.8]
    """
    _checks.rotor("rotor", rotor)
    if not rotor.linear_bearings or rotor.rings:
        raise ValueError("rotor must stand on linear bearings to ground (e.g. rotorlab.paper_rotor('table1'))")
    q = np.linalg.solve(rotor.K, rotor.gravity_vector())
    return np.array([-b.stiffness * q[rotor.dofs.index(b.name, "y")] for b in rotor.linear_bearings])


def on_fluid_film_bearings(rotor, *, diameter: float, length: float, radial_clearance: float,
                           viscosity: float):
    """The rotor with each linear bearing replaced by a short journal bearing at the same node.

    Each bearing's ``load`` is the weight it carries (:func:`bearing_loads`). The Rayleigh damping
    of the shaft keeps the fit frequencies of ``rotor`` (``damping_basis``), since the film has
    no stiffness at rest to fit them on.

    Parameters
    ----------
    rotor : Rotor
        A rotor on linear bearings to ground, e.g. ``rotorlab.paper_rotor("table1")``.
    diameter, length, radial_clearance, viscosity : float
        Of every bearing: m, m, m, Pa s (see :class:`ShortJournalBearing`).

    Examples
    --------
    >>> import rotorlab as rl
    >>> r = on_fluid_film_bearings(rl.paper_rotor("table1"), diameter=0.04, length=0.02,
    ...                            radial_clearance=5e-5, viscosity=0.02)
    >>> [b.name for b in r.fluid_film_bearings], len(r.linear_bearings)
    (['bearing1', 'bearing2'], 0)
    """
    loads = bearing_loads(rotor)
    films = tuple(FluidFilmBearing(node=b.node, name=b.name,
                                   film=ShortJournalBearing(diameter=diameter, length=length,
                                                            radial_clearance=radial_clearance,
                                                            viscosity=viscosity, load=float(w)))
                  for b, w in zip(rotor.linear_bearings, loads))
    return rotor.with_changes(linear_bearings=(), fluid_film_bearings=films,
                              damping_basis=tuple(rotor.damping_fit_frequencies))
