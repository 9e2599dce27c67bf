"""The paper's rotors, with every ambiguity of the paper turned into a named, documented default.

``paper_rotor("table1")``
    The modal-verification rotor (paper's Table 1): six-node shaft, two discs,
    linear bearings (``k_s = 2.5e6`` N/m, ``c_s = 1050`` N s/m) to ground at nodes 1 and 6.
``paper_rotor("table3")``
    The nonlinear rotor (paper's Table 3): the same shaft and discs; at nodes 1
    and 6 a ball bearing joins the shaft to an outer ring of 2 kg, which sits on
    its support (``k_s = 2.5e7`` N/m, ``c_s = 1050`` N s/m).

Defaults chosen where the paper is silent or inconsistent (see the book's
chapters and ``../shared/paper/NOTES.md``):

* ``polar_inertias``: ``J_p = 2 J_d`` (thin discs); the paper gives no ``J_p``.
* ``eccentricity_phases``: both unbalances in phase (0 rad); not stated.
* ``damping_basis = "supports"``: the Rayleigh fit uses the first two distinct
  frequencies of the shaft at rest on its support stiffnesses; not stated.
* ``gravity = 9.8`` m/s^2 (Table 3; the text uses 10 when defining ``H``).
* ``shaft_weight = False``: the paper's gravity vector loads only discs and rings.
* The yaw rate of Table 3 (``omega_H = 0.05`` rad/s) is not a property of the rotor: it is
  :data:`rotorlab.maneuvers.DEFAULT_YAW_RATE`, the default of :func:`rotorlab.level_turn` and
  of the solvers' ``H=`` shorthand; the flight speed follows from ``H``.
* ``clearance = 5e-5`` m, ``contact_stiffness = 5e9`` N/m^1.5, ``n_balls = 9`` (Table 3),
  although the paper's parameter studies sweep ranges that exclude some of these.

Examples
--------
>>> import rotorlab as rl
>>> r1 = rl.paper_rotor("table1", support_stiffness=2.5e7)
>>> r1.n_dof, rl.paper_rotor("table3").n_dof
(24, 28)
"""
from __future__ import annotations

import numpy as np

from . import _checks
from .assembly import YAW_RATE_MOVED, Rotor
from .bearing import BallBearing
from .elements import BearingRing, Disc, LinearBearing, ShaftElement

PAPER_ELEMENT_LENGTHS = (0.1, 0.2, 0.15, 0.05, 0.1)

_COMMON = dict(
    element_lengths=PAPER_ELEMENT_LENGTHS,
    shaft_radius=0.020,
    shaft_inner_radius=0.0,
    youngs_modulus=209e9,
    density=7850.0,
    disc_nodes=(2, 5),
    disc_masses=(15.0, 20.0),
    diametral_inertias=(0.0375, 0.2),
    polar_inertias=None,
    eccentricity=0.0,
    eccentricity_phases=(0.0, 0.0),
    bearing_nodes=(1, 6),
    support_stiffness=2.5e6,
    support_damping=1050.0,
    damping_ratios=(0.02, 0.04),
    damping_basis="supports",
    gravity=9.8,
    shaft_weight=False,
)

PRESETS = {
    "table1": dict(_COMMON),
    "table3": dict(
        _COMMON,
        support_stiffness=2.5e7,
        eccentricity=2e-5,
        ring_mass=2.0,
        contact_stiffness=5e9,
        clearance=5e-5,
        n_balls=9,
        inner_race_radius=0.0201,
        outer_race_radius=0.0439,
    ),
}


def preset_parameters(name: str) -> dict:
    """The default keyword values of preset ``name`` (a copy)."""
    _checks.choice("name", name, set(PRESETS))
    return dict(PRESETS[name])


_SCALARS = {   # preset key -> quantity of rotorlab._checks.PLAUSIBLE
    "shaft_radius": "outer_radius", "shaft_inner_radius": "inner_radius", "density": "density",
    "youngs_modulus": "youngs_modulus", "support_stiffness": "support_stiffness",
    "support_damping": "support_damping", "gravity": "gravity", "ring_mass": "mass",
    "contact_stiffness": "contact_stiffness", "clearance": "clearance",
    "inner_race_radius": "inner_race_radius", "outer_race_radius": "outer_race_radius",
}
_PER_DISC = {"disc_masses": "mass", "diametral_inertias": "diametral_inertia",
             "polar_inertias": "polar_inertia", "eccentricity": "eccentricity", "eccentricity_phases": None}


def _checked(p: dict) -> dict:
    """Every preset value checked under its own name, before any part is built."""
    p = dict(p)
    for key, quantity in _SCALARS.items():
        if key in p:
            p[key] = _checks.plausible(key, p[key], quantity)
    if "n_balls" in p:
        p["n_balls"] = _checks.integer("n_balls", p["n_balls"], *_checks.PLAUSIBLE["n_balls"][:2])
    p["shaft_weight"] = _checks.flag("shaft_weight", p["shaft_weight"])
    lengths = _checks.sequence("element_lengths", p["element_lengths"])
    if not lengths:
        raise ValueError("element_lengths must hold at least one element length, m")
    p["element_lengths"] = tuple(_checks.plausible(f"element_lengths[{i}]", L, "length")
                                 for i, L in enumerate(lengths))
    n_nodes = len(lengths) + 1
    for key in ("disc_nodes", "bearing_nodes"):
        nodes = _checks.sequence(key, p[key])
        p[key] = tuple(_checks.node(f"{key}[{i}]", v, n_nodes) for i, v in enumerate(nodes))
    if len(set(p["bearing_nodes"])) != len(p["bearing_nodes"]):
        raise ValueError(f"bearing_nodes must be distinct nodes in [1, {n_nodes}], got {p['bearing_nodes']}")
    if not p["bearing_nodes"]:
        raise ValueError("bearing_nodes must name at least one node")
    n_discs = len(p["disc_nodes"])
    for key in ("eccentricity", "polar_inertias"):
        v = p[key]
        if v is None and key == "polar_inertias":
            p[key] = (None,) * n_discs
        elif not isinstance(v, (list, tuple, np.ndarray)):
            p[key] = (v,) * n_discs
    for key, quantity in _PER_DISC.items():
        vals = _checks.sequence(key, p[key])
        if len(vals) != n_discs:
            raise ValueError(f"{key} must have {n_discs} entries (one per disc), got {len(vals)}")
        if key == "polar_inertias":
            p[key] = tuple(None if v is None else _checks.plausible(f"{key}[{i}]", v, quantity)
                           for i, v in enumerate(vals))
        elif quantity is None:
            p[key] = tuple(_checks.finite(f"{key}[{i}]", v) for i, v in enumerate(vals))
        else:
            p[key] = tuple(_checks.plausible(f"{key}[{i}]", v, quantity) for i, v in enumerate(vals))
    p["damping_ratios"] = _checks.sequence("damping_ratios", p["damping_ratios"], 2)
    return p


def paper_rotor(name: str = "table3", **overrides) -> Rotor:
    """Build one of the paper's rotors, with keyword overrides.

    Parameters
    ----------
    name : {"table1", "table3"}
        Preset name.
    **overrides
        Any key of :func:`preset_parameters`, e.g. ``support_stiffness`` (N/m),
        ``support_damping`` (N s/m), ``ring_mass`` (kg), ``contact_stiffness``
        (N/m^1.5), ``clearance`` (m), ``n_balls``, ``inner_race_radius``,
        ``outer_race_radius`` (m), ``eccentricity`` (m, both discs, or a pair),
        ``damping_ratios``, ``polar_inertias``, ``element_lengths`` ...

    Returns
    -------
    Rotor

    Examples
    --------
    >>> rotor = paper_rotor("table3", clearance=1e-5, n_balls=12)
    >>> rotor.ball_bearings[0].n_balls, rotor.ball_bearings[0].clearance
    (12, 1e-05)
    """
    p = preset_parameters(name)
    if "yaw_rate" in overrides:
        raise ValueError(YAW_RATE_MOVED)
    unknown = set(overrides) - set(p)
    if unknown:
        raise ValueError(f"unknown override(s) {sorted(unknown)} for preset {name!r}; "
                         f"allowed: {sorted(p)}")
    p.update(overrides)
    p = _checked(p)

    lengths = p["element_lengths"]
    elements = tuple(ShaftElement(L, p["shaft_radius"], p["shaft_inner_radius"], p["density"],
                                  p["youngs_modulus"]) for L in lengths)
    ecc, jp = p["eccentricity"], p["polar_inertias"]
    discs = tuple(Disc(node, m, jd, j_p, e, ph) for node, m, jd, j_p, e, ph in
                  zip(p["disc_nodes"], p["disc_masses"], p["diametral_inertias"], jp, ecc,
                      p["eccentricity_phases"]))

    linear, rings, balls = (), (), ()
    if name == "table1":
        linear = tuple(LinearBearing(node, p["support_stiffness"], p["support_damping"])
                       for node in p["bearing_nodes"])
    else:
        rings = tuple(BearingRing(node, p["ring_mass"], p["support_stiffness"], p["support_damping"],
                                  name=f"ring{k}") for k, node in enumerate(p["bearing_nodes"], 1))
        balls = tuple(BallBearing(node, f"ring{k}", p["n_balls"], p["contact_stiffness"], p["clearance"],
                                  p["inner_race_radius"], p["outer_race_radius"])
                      for k, node in enumerate(p["bearing_nodes"], 1))
    return Rotor(elements=elements, discs=discs, linear_bearings=linear, rings=rings,
                 ball_bearings=balls, damping_ratios=tuple(p["damping_ratios"]),
                 damping_basis=p["damping_basis"], gravity=p["gravity"],
                 shaft_weight=p["shaft_weight"], name=name)
