"""The paper's Table 1 rotor rebuilt in ROSS (petrobras/ross 2.3.0), and ROSS's answers for it.

This module runs only in the verification environment (``make verify``), which has
ROSS; the book's environment does not. It reads the rotor's data from a rotorlab
:class:`~rotorlab.Rotor` and rebuilds it with ROSS's own elements, so that every
number compared comes out of ROSS's assembly and eigen-solver, not rotorlab's.

Matching the models
-------------------
* Shaft: ROSS ``ShaftElement`` with rotary inertia and gyroscopics on; shear off
  (rotorlab's default Rayleigh beam) or on (rotorlab's ``shear=True``; both use
  Cowper's shear coefficient with ``nu = 0.3``).
* Discs: ``DiskElement`` with rotorlab's ``m, J_d, J_p`` (``J_p = 2 J_d``).
* Bearings: ``BearingElement`` with ``k_xx = k_yy = k_b`` and ``c_xx = c_yy = c_b``.
* ROSS carries six DOFs a node (axial and torsion too); its axial and torsional
  modes are dropped by their mode shapes (:func:`lateral_modes`).
* Damping: rotorlab adds Rayleigh damping ``alpha M_r + beta K_s`` over the shaft
  *and the discs*. ROSS's shaft element takes ``alpha, beta`` for its own matrices,
  but its discs take none, so the two cannot be matched exactly. The exact
  comparisons therefore use the bearing dampers alone on both sides
  (``damping_ratios=(0, 0)`` in rotorlab); :func:`rayleigh_on_shaft_only` gives
  the nearest ROSS model of the full damping, whose gap is reported, not hidden.
"""
from __future__ import annotations

import contextlib
import io
import warnings

import numpy as np

with warnings.catch_warnings(), contextlib.redirect_stdout(io.StringIO()), \
        contextlib.redirect_stderr(io.StringIO()):
    warnings.simplefilter("ignore")
    import ross as rs   # prints a REFPROP warning at import; silenced here

#: Lateral DOFs in ROSS's six-DOF node ``[x, y, z, alpha, beta, theta]``.
_LATERAL = (0, 1, 3, 4)


def ross_rotor(rotor, shear: bool = False, alpha: float = 0.0, beta: float = 0.0, poissons_ratio: float = 0.3):
    """ROSS model of a rotorlab rotor with linear bearings to ground (the Table 1 rotor).

    Parameters
    ----------
    rotor : rotorlab.Rotor
        Linear rotor (shaft elements, discs, linear bearings to ground).
    shear : bool
        Timoshenko shaft elements (ROSS's ``shear_effects``) instead of Rayleigh.
    alpha, beta : float
        Rayleigh coefficients put on ROSS's shaft elements (its discs take none).
    poissons_ratio : float
        ``nu`` of the material; ``G = E / (2 (1 + nu))``.
    """
    if rotor.rings or rotor.ball_bearings:
        raise ValueError("rotor must have linear bearings to ground only (the table1 rotor)")
    el0 = rotor.elements[0]
    steel = rs.Material(name="rotorlab_steel", rho=el0.density, E=el0.youngs_modulus, Poisson=poissons_ratio)
    shaft = [rs.ShaftElement(L=e.length, idl=2 * e.inner_radius, odl=2 * e.outer_radius, material=steel,
                             shear_effects=shear, rotary_inertia=True, gyroscopic=True,
                             shear_method_calc="cowper", alpha=alpha, beta=beta)
             for e in rotor.elements]
    discs = [rs.DiskElement(n=d.node - 1, m=d.mass, Id=d.diametral_inertia, Ip=d.polar_inertia)
             for d in rotor.discs]
    bearings = [rs.BearingElement(n=b.node - 1, kxx=b.stiffness, cxx=b.damping) for b in rotor.linear_bearings]
    return rs.Rotor(shaft, discs, bearings)


def lateral_modes(model, speed: float, n_modes: int = 8, max_damping_ratio: float = 0.95):
    """ROSS's eigenvalues of the lateral modes at ``speed`` (rad/s), ascending in damped frequency.

    A mode is lateral when most of its displacement (``|v|^2``) lies on the
    ``x, y, alpha, beta`` DOFs; in this rotor the axial and torsional modes have
    none there. Modes damped more than ``max_damping_ratio`` (the overdamped
    pairs that stiffness-proportional damping makes of the high element modes)
    are dropped, as :func:`rotorlab.modal` drops them.

    Returns
    -------
    ndarray of complex
        The first ``n_modes`` eigenvalues ``lambda`` with ``Im(lambda) > 0``.
    """
    m = model.run_modal(speed, num_modes=2 * model.ndof, sparse=False)
    n = model.ndof
    lateral = np.array([i % model.number_dof in _LATERAL for i in range(n)])
    lam = []
    for k, ev in enumerate(m.evalues):
        v = m.evectors[:n, k]
        if ev.imag > 0 and -ev.real < max_damping_ratio * abs(ev) and np.sum(np.abs(v[lateral]) ** 2) > 0.5 * np.sum(np.abs(v) ** 2):
            lam.append(ev)
    lam = np.array(sorted(lam, key=lambda e: e.imag))
    return lam[:n_modes]


def rayleigh_on_shaft_only(rotor):
    """ROSS model with rotorlab's ``alpha, beta`` on the shaft elements only (its discs take none)."""
    return ross_rotor(rotor, alpha=rotor.rayleigh_alpha, beta=rotor.rayleigh_beta)


def unbalance_amplitude(model, rotor, speeds, part: str = "disc1", direction: str = "x"):
    """ROSS's steady unbalance response amplitude of ``part`` over ``speeds`` (rad/s), m.

    Each disc carries ``m e`` (kg m) at its phase, as in rotorlab.
    """
    nodes = [d.node - 1 for d in rotor.discs]
    magnitudes = [d.mass * d.eccentricity for d in rotor.discs]
    phases = [d.phase for d in rotor.discs]
    resp = model.run_unbalance_response(nodes, magnitudes, phases, frequency=np.asarray(speeds, dtype=float))
    node = rotor.dofs.node_of(part) - 1
    dof = model.number_dof * node + {"x": 0, "y": 1}[direction]
    return np.abs(resp.forced_resp[dof])


def ross_version() -> str:
    return rs.__version__
