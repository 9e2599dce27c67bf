"""Assembly of the rotor-bearing system: global ``M, K, G, C`` and the DOF map.

The global vector holds, in order, the four DOFs ``x, y, theta_x, theta_y`` of
each shaft node (node 1 first), then ``x, y`` of each bearing outer ring. For
the paper's rotor that is 6 x 4 + 2 x 2 = 28 DOFs, in the order of the paper's
gravity vector.

Damping: ``C = alpha M_r + beta K_s`` (Rayleigh) on the shaft and discs, plus
the dampers of the bearings and ring supports. ``alpha`` and ``beta`` are fitted
to ``damping_ratios = (xi_1, xi_2)`` at the first two *distinct* undamped
natural frequencies of a linear reference system (the paper does not say which;
NOTES item 5). ``damping_basis`` chooses it:

``"supports"`` (default)
    the shaft and discs at rest on the linear stiffness that holds each bearing
    node: a linear bearing's stiffness, or, where the bearing sits in an outer
    ring, the ring's support stiffness (contact taken as rigid, ring mass left out);
``(omega_1, omega_2)``
    two frequencies in rad/s given directly.

Examples
--------
>>> import rotorlab as rl
>>> rotor = rl.paper_rotor("table3")
>>> rotor.n_dof
28
>>> rotor.dofs.index("disc1", "y"), rotor.dofs.index("ring2", "y")
(5, 27)
"""
from __future__ import annotations

from dataclasses import InitVar, dataclass, field, replace

import numpy as np
from scipy import linalg

from . import _checks
from .bearing import BallBearing
from .elements import BearingRing, Disc, LinearBearing, ShaftElement
from .fluid_film import FluidFilmBearing
from . import loads

NODE_DIRECTIONS = ("x", "y", "theta_x", "theta_y")
RING_DIRECTIONS = ("x", "y")
#: What an old ``Rotor(..., yaw_rate=...)`` call is told.
YAW_RATE_MOVED = ("yaw_rate is no longer a property of the Rotor (a rotor is a machine, a maneuver is a load "
                  "case): give it to the maneuver, rl.level_turn(H, yaw_rate=...), or to the solver, "
                  "rl.simulate(rotor, speed, H=..., yaw_rate=...); the default is "
                  "rotorlab.maneuvers.DEFAULT_YAW_RATE = 0.05 rad/s")


class DofMap:
    """Names to indices: ``(part, direction) -> global DOF``.

    Parts are ``"node1"`` ... ``"nodeN"``, the discs (``"disc1"``...), the
    bearings (``"bearing1"``..., the shaft node at each bearing) and the outer
    rings (``"ring1"``...). Directions are ``"x", "y", "theta_x", "theta_y"``
    (rings: ``"x", "y"`` only).
    """

    def __init__(self, n_nodes: int, part_nodes: dict, ring_names: list):
        self.n_nodes = n_nodes
        self._parts = {f"node{i}": ("node", i) for i in range(1, n_nodes + 1)}
        for name, node in part_nodes.items():
            self._parts[name] = ("node", node)
        for k, name in enumerate(ring_names):
            self._parts[name] = ("ring", k)
        self.n_dof = 4 * n_nodes + 2 * len(ring_names)

    @property
    def parts(self) -> list:
        """All part names."""
        return list(self._parts)

    def node_of(self, part: str) -> int:
        """Shaft node (1-based) of a node-type part."""
        kind, i = self._lookup(part)
        if kind != "node":
            raise ValueError(f"part {part!r} is an outer ring, not a shaft node")
        return i

    def _lookup(self, part):
        if part not in self._parts:
            raise ValueError(f"part must be one of {self.parts}, got {part!r}")
        return self._parts[part]

    def index(self, part: str, direction: str) -> int:
        """Global index of ``direction`` of ``part``."""
        kind, i = self._lookup(part)
        if kind == "node":
            _checks.choice("direction", direction, NODE_DIRECTIONS)
            return 4 * (i - 1) + NODE_DIRECTIONS.index(direction)
        _checks.choice("direction", direction, RING_DIRECTIONS)
        return 4 * self.n_nodes + 2 * i + RING_DIRECTIONS.index(direction)

    def indices(self, part: str) -> np.ndarray:
        """All global indices of ``part`` (4 for a node, 2 for a ring)."""
        kind, _ = self._lookup(part)
        dirs = NODE_DIRECTIONS if kind == "node" else RING_DIRECTIONS
        return np.array([self.index(part, d) for d in dirs])

    def label(self, k: int) -> str:
        """Human-readable name of global DOF ``k``, e.g. ``'node2.y'``."""
        if k < 4 * self.n_nodes:
            return f"node{k // 4 + 1}.{NODE_DIRECTIONS[k % 4]}"
        r = k - 4 * self.n_nodes
        ring = [p for p, v in self._parts.items() if v == ("ring", r // 2)][0]
        return f"{ring}.{RING_DIRECTIONS[r % 2]}"


def rayleigh_coefficients(omega_1: float, omega_2: float, xi_1: float, xi_2: float):
    """``alpha, beta`` of ``C = alpha M + beta K`` giving ``xi_i`` at ``omega_i`` (rad/s).

    Solves ``xi_i = alpha / (2 omega_i) + beta omega_i / 2`` for ``i = 1, 2``.

    Examples
    --------
    >>> a, b = rayleigh_coefficients(100.0, 300.0, 0.02, 0.04)
    >>> round(a / 200 + b * 100 / 2, 12), round(a / 600 + b * 300 / 2, 12)
    (0.02, 0.04)
    """
    w1 = _checks.plausible("omega_1", omega_1, "angular_frequency")
    w2 = _checks.plausible("omega_2", omega_2, "angular_frequency")
    if abs(w2 - w1) <= 1e-12 * w2:
        raise ValueError("omega_1 and omega_2 must differ to fit Rayleigh damping")
    alpha = 2.0 * w1 * w2 * (xi_1 * w2 - xi_2 * w1) / (w2**2 - w1**2)
    beta = 2.0 * (xi_2 * w2 - xi_1 * w1) / (w2**2 - w1**2)
    return alpha, beta


def distinct_frequencies(omegas, rtol: float = 1e-6) -> np.ndarray:
    """Merge the degenerate pairs (x and y planes) of a sorted list of frequencies."""
    out = []
    for w in np.sort(np.asarray(omegas)):
        if not out or w > out[-1] * (1.0 + rtol) + 1e-9:
            out.append(w)
    return np.array(out)


@dataclass(frozen=True)
class Rotor:
    """The rotor-bearing system: shaft elements, discs, bearings and outer rings.

    Build one with :func:`rotorlab.paper_rotor` or directly. The global matrices
    are computed once and exposed as attributes ``M, K, G, C`` (``K`` includes the
    linear bearings and ring supports, ``K_shaft`` is the shaft alone).

    Parameters
    ----------
    elements : tuple of ShaftElement
        From node 1 along ``+z``.
    discs : tuple of Disc
    linear_bearings : tuple of LinearBearing
    rings : tuple of BearingRing
    ball_bearings : tuple of BallBearing
    damping_ratios : (float, float)
        ``xi_1, xi_2`` of the Rayleigh fit, each in ``[0, 1)``.
    damping_basis : "supports" or (float, float)
        Linear system whose first two distinct frequencies fix the fit (see module docs).
    gravity : float
        ``g``, m/s^2 (>= 0); acts along ``-y``.
    shaft_weight : bool
        Include the shaft's own weight (the paper does not).
    name : str
    fluid_film_bearings : tuple of FluidFilmBearing
        Fluid-film bearings to ground, whose stiffness and damping depend on the speed: they are
        not in ``K`` and ``C`` but in :meth:`stiffness_matrix` and :meth:`damping_matrix` at a speed.
        The ``"supports"`` damping basis does not count them (give ``damping_basis``).

    Attributes
    ----------
    dofs : DofMap
    M, K, G, C : ndarray
        Global mass, stiffness (shaft, linear bearings, ring supports), gyroscopic and damping matrices.
    M_rotor, K_shaft : ndarray
        Mass of the shaft and discs, stiffness of the shaft alone (the Rayleigh fit's inputs).
    rayleigh_alpha, rayleigh_beta : float
    damping_fit_frequencies : (float, float)
        The two frequencies (rad/s) of the Rayleigh fit.

    Notes
    -----
    A rotor is a machine; a maneuver is a load case. The yaw rate of a turn is not a
    field of the rotor: it belongs to the maneuver (:func:`rotorlab.level_turn`, or the
    ``H=``/``yaw_rate=`` shorthand of the solvers, default
    :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`). ``Rotor(..., yaw_rate=...)`` raises
    and says so. Gravity stays: it is where the machine is (its weight on the bearings
    in level flight), it sets the flight speed of a turn of load factor ``H``, and it
    is a model parameter that studies sweep (:meth:`with_parameter`).
    """

    elements: tuple
    discs: tuple = ()
    linear_bearings: tuple = ()
    rings: tuple = ()
    ball_bearings: tuple = ()
    damping_ratios: tuple = (0.02, 0.04)
    damping_basis: object = "supports"
    gravity: float = 9.8
    shaft_weight: bool = False
    name: str = "rotor"
    fluid_film_bearings: tuple = ()
    # derived in __post_init__ (not arguments, not compared: the fields above decide them)
    dofs: DofMap = field(init=False, repr=False, compare=False)
    M: np.ndarray = field(init=False, repr=False, compare=False)
    M_rotor: np.ndarray = field(init=False, repr=False, compare=False)
    K_shaft: np.ndarray = field(init=False, repr=False, compare=False)
    K: np.ndarray = field(init=False, repr=False, compare=False)
    G: np.ndarray = field(init=False, repr=False, compare=False)
    C: np.ndarray = field(init=False, repr=False, compare=False)
    rayleigh_alpha: float = field(init=False, repr=False, compare=False)
    rayleigh_beta: float = field(init=False, repr=False, compare=False)
    damping_fit_frequencies: tuple = field(init=False, repr=False, compare=False)
    _cache: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    # a rotor whose matrices this one copies instead of assembling them (only with_parameter passes it)
    _same_matrices_as: InitVar["Rotor"] = None

    def __new__(cls, *args, **kwargs):
        if "yaw_rate" in kwargs:
            raise TypeError(YAW_RATE_MOVED)
        return super().__new__(cls)

    def __getattr__(self, name):           # only for attributes not found otherwise
        if name == "yaw_rate":
            raise AttributeError(YAW_RATE_MOVED)
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    def _set(self, **values):
        """Set fields of the frozen rotor while it is built (only :meth:`__post_init__` calls this)."""
        for k, v in values.items():
            object.__setattr__(self, k, v)

    # ------------------------------------------------------------------ setup
    def __post_init__(self, _same_matrices_as=None):
        self._check_parts()
        n_nodes = len(self.elements) + 1
        xi = tuple(self.damping_ratios) if isinstance(self.damping_ratios, (list, tuple, np.ndarray)) else None
        if xi is None or len(xi) != 2:
            raise ValueError(f"damping_ratios must be a pair (xi_1, xi_2), each in [0, 1), "
                             f"got {self.damping_ratios!r}")
        for k, v in enumerate(xi, 1):
            _checks.in_range(f"damping_ratios[{k - 1}] (xi_{k})", v, 0.0, 1.0, high_open=True)
        self._set(damping_ratios=xi)
        _checks.plausible("gravity", self.gravity)
        _checks.flag("shaft_weight", self.shaft_weight)
        if not isinstance(self.name, str):
            moved = f" (a number where the yaw rate used to be? {YAW_RATE_MOVED})" \
                if isinstance(self.name, (int, float)) else ""
            raise ValueError(f"name must be a string, got {self.name!r}{moved}")
        if isinstance(self.damping_basis, str):
            _checks.choice("damping_basis", self.damping_basis, {"supports"})
        else:
            w = tuple(self.damping_basis)
            if len(w) != 2:
                raise ValueError("damping_basis must be 'supports' or a pair (omega_1, omega_2) in rad/s")
            for k, v in enumerate(w, 1):
                _checks.plausible(f"damping_basis[{k - 1}] (omega_{k})", v, "angular_frequency")
            self._set(damping_basis=w)

        # names, in order along the shaft
        discs = tuple(replace(d, name=d.name or f"disc{k}") for k, d in
                      enumerate(sorted(self.discs, key=lambda d: d.node), 1))
        rings = tuple(replace(r, name=r.name or f"ring{k}") for k, r in
                      enumerate(sorted(self.rings, key=lambda r: r.node), 1))
        bearings = sorted(list(self.linear_bearings) + list(self.ball_bearings) + list(self.fluid_film_bearings),
                          key=lambda b: b.node)
        named = {id(b): b.name or f"bearing{k}" for k, b in enumerate(bearings, 1)}
        lin = tuple(replace(b, name=named[id(b)]) for b in self.linear_bearings)
        ball = tuple(replace(b, name=named[id(b)]) for b in self.ball_bearings)
        film = tuple(replace(b, name=named[id(b)]) for b in self.fluid_film_bearings)
        for part in list(discs) + list(rings) + list(lin) + list(ball) + list(film):
            _checks.node(f"{part.name}.node", part.node, n_nodes)
        at = [b.node for b in list(lin) + list(ball) + list(film)]
        if len(set(at)) != len(at):
            raise ValueError(f"bearings must sit at distinct nodes (bearing_nodes), got nodes {sorted(at)}")
        ring_names = [r.name for r in rings]
        for b in list(lin) + list(ball):
            if isinstance(b, BallBearing) and b.ring not in ring_names:
                raise ValueError(f"{b.name}.ring must name one of {ring_names}, got {b.ring!r}")
            if isinstance(b, LinearBearing) and b.ring is not None and b.ring not in ring_names:
                raise ValueError(f"{b.name}.ring must be None or one of {ring_names}, got {b.ring!r}")
        part_nodes = {d.name: d.node for d in discs}
        part_nodes.update({b.name: b.node for b in list(lin) + list(ball) + list(film)})
        self._set(discs=discs, rings=rings, linear_bearings=lin, ball_bearings=ball, fluid_film_bearings=film,
                  dofs=DofMap(n_nodes, part_nodes, ring_names))
        if _same_matrices_as is None:
            self._set(**self._assemble())
        else:                   # the same parts but for the ball bearings' contact law: copy its matrices
            self._set(**{name: (np.array(value) if isinstance(value, np.ndarray) else value)
                         for name, value in ((f, getattr(_same_matrices_as, f)) for f in self._ASSEMBLED)})

    #: Fields of each kind of part checked against ``rotorlab._checks.PLAUSIBLE``.
    _PLAUSIBLE_FIELDS = {
        "elements": ("length", "outer_radius", "inner_radius", "density", "youngs_modulus"),
        "discs": ("mass", "diametral_inertia", "polar_inertia", "eccentricity"),
        "linear_bearings": ("stiffness", "damping"),
        "rings": ("mass", "support_stiffness", "support_damping"),
        "ball_bearings": ("contact_stiffness", "clearance", "inner_race_radius", "outer_race_radius",
                          "n_balls"),
        "fluid_film_bearings": (),
    }

    def _check_parts(self):
        """Types of the parts, and every physical parameter within its plausible range."""
        kinds = {"elements": ShaftElement, "discs": Disc, "linear_bearings": LinearBearing,
                 "rings": BearingRing, "ball_bearings": BallBearing, "fluid_film_bearings": FluidFilmBearing}
        for group, cls in kinds.items():
            parts = getattr(self, group)
            if not isinstance(parts, (list, tuple)):
                raise ValueError(f"{group} must be a tuple of {cls.__name__}, got {parts!r}")
            for k, part in enumerate(parts):
                if not isinstance(part, cls):
                    raise ValueError(f"{group}[{k}] must be a {cls.__name__}, got {type(part).__name__}")
                for name in self._PLAUSIBLE_FIELDS[group]:
                    _checks.plausible(f"{group}[{k}].{name}", getattr(part, name), name)
            self._set(**{group: tuple(parts)})
        if not self.elements:
            raise ValueError("elements must hold at least one ShaftElement")

    # -------------------------------------------------------------- geometry
    @property
    def n_nodes(self) -> int:
        return len(self.elements) + 1

    @property
    def n_dof(self) -> int:
        return self.dofs.n_dof

    @property
    def node_positions(self) -> np.ndarray:
        """Axial position ``z`` of each node, m."""
        return np.concatenate([[0.0], np.cumsum([e.length for e in self.elements])])

    def ring(self, name: str) -> BearingRing:
        return {r.name: r for r in self.rings}[name]

    def with_changes(self, **changes) -> "Rotor":
        """A copy with some fields replaced (matrices are re-assembled)."""
        return replace(self, **changes)

    #: The fields :meth:`_assemble` derives from the parts.
    _ASSEMBLED = ("M", "M_rotor", "K_shaft", "K", "G", "C", "rayleigh_alpha", "rayleigh_beta",
                  "damping_fit_frequencies")

    #: Parameters that :meth:`with_parameter` can change, and the parts they live in.
    PARAMETERS = {
        "contact_stiffness": "ball_bearings", "clearance": "ball_bearings", "n_balls": "ball_bearings",
        "inner_race_radius": "ball_bearings", "outer_race_radius": "ball_bearings",
        "ring_mass": "rings", "support_stiffness": "supports", "support_damping": "supports",
        "eccentricity": "discs", "damping_ratios": "rotor", "gravity": "rotor",
    }

    def with_parameter(self, name: str, value) -> "Rotor":
        """A copy with one named model parameter set on every part that has it.

        This is what parameter sweeps use: ``"contact_stiffness"``, ``"clearance"``,
        ``"n_balls"``, ``"inner_race_radius"``, ``"outer_race_radius"`` (all ball
        bearings), ``"ring_mass"`` (all rings), ``"support_stiffness"``,
        ``"support_damping"`` (ring supports, or linear bearings where there are no
        rings), ``"eccentricity"`` (all discs), ``"damping_ratios"`` (a pair, or one number
        for both ratios, which is how a sweep sets it), ``"gravity"``. (The yaw rate belongs
        to the maneuver: :func:`rotorlab.bifurcation` sweeps ``"yaw_rate"`` as a load case.)

        Examples
        --------
        >>> import rotorlab as rl
        >>> r = rl.paper_rotor("table3").with_parameter("n_balls", 12)
        >>> [b.n_balls for b in r.ball_bearings]
        [12, 12]
        """
        if name == "yaw_rate":
            raise ValueError(YAW_RATE_MOVED)
        _checks.choice("name", name, set(self.PARAMETERS))
        where = self.PARAMETERS[name]
        if where == "ball_bearings":
            if not self.ball_bearings:
                raise ValueError(f"{name} needs a rotor with ball bearings (this one has none)")
            # The matrices do not depend on a ball bearing's contact law (its ring's support holds it in
            # the Rayleigh fit), so the copy takes them from this rotor instead of assembling them again
            # (a sweep over a bearing parameter makes one rotor per value; tests/test_presets.py checks
            # they equal a fresh assembly).
            return replace(self, ball_bearings=tuple(replace(b, **{name: value}) for b in self.ball_bearings),
                           _same_matrices_as=self)
        if where == "rings":
            if not self.rings:
                raise ValueError("ring_mass needs a rotor with bearing outer rings (this one has none)")
            return replace(self, rings=tuple(replace(r, mass=value) for r in self.rings))
        if where == "supports":
            field_name = name.replace("support_", "")
            if self.rings:
                key = "support_" + field_name
                return replace(self, rings=tuple(replace(r, **{key: value}) for r in self.rings))
            return replace(self, linear_bearings=tuple(
                replace(b, **{field_name: value}) for b in self.linear_bearings))
        if name == "damping_ratios" and not isinstance(value, (list, tuple, np.ndarray)):
            value = (value, value)      # a scalar sweeps both ratios together: xi_1 = xi_2 = value
        if where == "discs":
            return replace(self, discs=tuple(replace(d, eccentricity=value) for d in self.discs))
        return replace(self, **{name: value})

    # -------------------------------------------------------------- assembly
    def _assemble(self) -> dict:
        """The global matrices and the Rayleigh fit, from the parts (the derived fields, by name)."""
        n = self.n_dof
        M_r = np.zeros((n, n))   # shaft + discs
        K_s = np.zeros((n, n))   # shaft bending only
        G = np.zeros((n, n))
        for k, el in enumerate(self.elements):
            idx = np.arange(4 * k, 4 * k + 8)
            M_r[np.ix_(idx, idx)] += el.M()
            K_s[np.ix_(idx, idx)] += el.K()
            G[np.ix_(idx, idx)] += el.G()
        for d in self.discs:
            idx = self.dofs.indices(d.name)
            M_r[np.ix_(idx, idx)] += d.M()
            G[np.ix_(idx, idx)] += d.G()

        M = M_r.copy()
        K_sup = np.zeros((n, n))  # linear bearings and ring supports
        C_sup = np.zeros((n, n))
        for r in self.rings:
            idx = self.dofs.indices(r.name)
            M[np.ix_(idx, idx)] += r.M()
            K_sup[np.ix_(idx, idx)] += r.K()
            C_sup[np.ix_(idx, idx)] += r.C()
        for b in self.linear_bearings:
            for direction in ("x", "y"):
                i = self.dofs.index(b.name, direction)
                if b.ring is None:
                    K_sup[i, i] += b.stiffness
                    C_sup[i, i] += b.damping
                else:
                    j = self.dofs.index(b.ring, direction)
                    pair = np.ix_([i, j], [i, j])
                    K_sup[pair] += b.K()
                    C_sup[pair] += b.C()

        alpha, beta, fit = self._rayleigh(M_r, K_s)
        built = dict(M=M, M_rotor=M_r, K_shaft=K_s, K=K_s + K_sup, G=G, C=alpha * M_r + beta * K_s + C_sup,
                     rayleigh_alpha=alpha, rayleigh_beta=beta, damping_fit_frequencies=fit)
        for name in ("M", "K", "G", "C"):
            if not np.all(np.isfinite(built[name])):
                raise ValueError(f"the {name} matrix is not finite: a parameter of the rotor is too large "
                                 "or too small for double precision (see rotorlab._checks.PLAUSIBLE)")
        return built

    def support_stiffness_matrix(self) -> np.ndarray:
        """Stiffness that holds each bearing node to ground in the ``"supports"`` basis.

        A linear bearing to ground contributes its stiffness; a bearing sitting in
        an outer ring contributes the ring's support stiffness (rigid contact).
        Only the shaft-node DOFs are used; ring DOFs stay zero.
        """
        n = self.n_dof
        K = np.zeros((n, n))
        for b in list(self.linear_bearings) + list(self.ball_bearings):
            ring = getattr(b, "ring", None)
            if ring is None:
                k = b.stiffness
            else:
                k_ring = self.ring(ring).support_stiffness
                k = k_ring if isinstance(b, BallBearing) else 1.0 / (1.0 / k_ring + 1.0 / b.stiffness)
            for direction in ("x", "y"):
                i = self.dofs.index(b.name, direction)
                K[i, i] += k
        return K

    def _rayleigh(self, M_r, K_s):
        xi1, xi2 = self.damping_ratios
        if isinstance(self.damping_basis, tuple):
            w1, w2 = self.damping_basis
        else:
            nn = 4 * self.n_nodes
            K_fit = (K_s + self.support_stiffness_matrix())[:nn, :nn]
            if not np.any(np.diag(K_fit) - np.diag(K_s)[:nn]):
                raise ValueError("damping_basis 'supports' needs at least one bearing; "
                                 "give damping_basis=(omega_1, omega_2) instead")
            w2_all = linalg.eigh(K_fit, M_r[:nn, :nn], eigvals_only=True)
            w = distinct_frequencies(np.sqrt(np.clip(w2_all, 0.0, None)))
            w = w[w > 1e-6]
            w1, w2 = w[0], w[1]
        if xi1 == 0.0 and xi2 == 0.0:
            return 0.0, 0.0, (w1, w2)
        a, b = rayleigh_coefficients(w1, w2, xi1, xi2)
        return a, b, (float(w1), float(w2))

    # ---------------------------------------------------------- speed parts
    def damping_matrix(self, speed: float) -> np.ndarray:
        """``C - Omega G``: the velocity matrix of the linear rotor at spin speed ``speed`` (rad/s),
        plus the fluid-film bearings' damping at that speed (:meth:`fluid_film_matrices`)."""
        if self.fluid_film_bearings:
            return self.C - speed * self.G + self.fluid_film_matrices(speed)[1]
        return self.C - speed * self.G

    def stiffness_matrix(self, speed: float) -> np.ndarray:
        """``K`` plus the fluid-film bearings' stiffness at spin speed ``speed`` (rad/s); ``K`` without them.

        Examples
        --------
        >>> import rotorlab as rl
        >>> r = rl.paper_rotor("table1")
        >>> bool((r.stiffness_matrix(100.0) == r.K).all())
        True
        """
        if self.fluid_film_bearings:
            return self.K + self.fluid_film_matrices(speed)[0]
        return self.K

    def fluid_film_matrices(self, speed: float):
        """Global ``(K_f, C_f)`` of the fluid-film bearings at spin speed ``speed`` (rad/s, > 0).

        Each bearing's 2 x 2 coefficients (:meth:`FluidFilmBearing.coefficients`) sit on the
        ``x, y`` DOFs of its node; ``K_f`` is not symmetric. Zero for a rotor without them.
        """
        n = self.n_dof
        K_f, C_f = np.zeros((n, n)), np.zeros((n, n))
        for b in self.fluid_film_bearings:
            idx = [self.dofs.index(b.name, "x"), self.dofs.index(b.name, "y")]
            k, c = b.coefficients(speed)
            K_f[np.ix_(idx, idx)] += k
            C_f[np.ix_(idx, idx)] += c
        return K_f, C_f

    # ---------------------------------------------------------- the model contract
    def equations_at(self, point):
        """The equations of motion at an :class:`rotorlab.OperatingPoint` (:func:`rotorlab.loads.equations_at`);
        part of the solvers' contract, :class:`rotorlab.model.Model`. Fluid-film bearings enter
        linearised at the point's speed (their damping through :meth:`damping_matrix`)."""
        eom = loads.equations_at(point)
        if self.fluid_film_bearings:
            eom = replace(eom, K=eom.K + self.fluid_film_matrices(point.speed)[0])
        return eom

    def check_displacement(self, eom, q, when: str = "") -> None:
        """The race-gap check (:func:`rotorlab.loads.check_displacement`); part of :class:`rotorlab.model.Model`."""
        loads.check_displacement(eom, q, when)

    def rest_state(self, point, cage_angle: float = 0.0):
        """``None``: a run starts from the solvers' static equilibrium (:func:`rotorlab.equilibrium.equilibrium_at`,
        a homotopy on the ball bearings); part of :class:`rotorlab.model.Model`."""
        return None

    def gravity_vector(self) -> np.ndarray:
        """Gravity load: ``-m g`` on the ``y`` DOFs of the discs and rings (and shaft, if enabled)."""
        f = np.zeros(self.n_dof)
        g = self.gravity
        for d in self.discs:
            f[self.dofs.index(d.name, "y")] -= d.mass * g
        for r in self.rings:
            f[self.dofs.index(r.name, "y")] -= r.mass * g
        if self.shaft_weight:
            # consistent nodal loads of a uniform distributed weight q = rho A g
            for k, el in enumerate(self.elements):
                q = el.density * el.area * g
                L = el.length
                fe = -q * np.array([L / 2, -L**2 / 12, L / 2, L**2 / 12])  # on [y_A, tx_A, y_B, tx_B]
                idx = 4 * k + np.array([1, 2, 5, 6])
                f[idx] += fe
        return f
