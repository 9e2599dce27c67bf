"""The uniform shaft without discs: its natural frequencies in closed form, and from rotorlab's elements.

A uniform beam is the element's natural test: its frequencies are known exactly. With
``kappa = sqrt(E I / rho A)`` and the radius of gyration ``r_g = sqrt(I / A)``,

* pinned-pinned, Euler-Bernoulli: ``omega_n = (n pi / L)^2 kappa``;
* pinned-pinned, Rayleigh (rotary inertia ``rho I``): the same over ``sqrt(1 + (n pi r_g / L)^2)``;
* free-free, Euler-Bernoulli: ``omega_n = (beta_n L)^2 kappa / L^2`` with ``cos(beta L) cosh(beta L) = 1``
  (:func:`free_free_roots`).

:func:`uniform_beam_frequencies` gives these; :func:`planar_beam_frequencies` assembles
``n_elements`` equal :class:`rotorlab.elements.ShaftElement` matrices in one bending plane (``x``,
``theta_y``), with ``M_T`` alone or ``M_T + M_R``, and solves the eigenvalue problem, for the
convergence study of the chapter *The Rayleigh beam element*. No solver imports this module.

Examples
--------
>>> exact = uniform_beam_frequencies(0.6, 0.02, ends="pinned", rotary_inertia=True)
>>> fe = planar_beam_frequencies(16, length=0.6, outer_radius=0.02, ends="pinned", rotary_inertia=True)
>>> bool(np.all(np.abs(fe / exact - 1) < 1e-4))
True
"""
from __future__ import annotations

import math

import numpy as np
from scipy import linalg, optimize

from . import _checks
from .elements import ShaftElement

#: The two kinds of end the closed forms cover.
ENDS = ("pinned", "free")
_PLANE = [0, 3, 4, 7]          # x_A, theta_yA, x_B, theta_yB of an element: the x-z plane


def free_free_roots(n_modes: int = 3) -> np.ndarray:
    """The first ``n_modes`` positive roots ``beta_n L`` of ``cos(b) cosh(b) = 1`` (the rigid root 0 left out).

    Examples
    --------
    >>> np.round(free_free_roots(3), 6).tolist()
    [4.730041, 7.853205, 10.995608]
    """
    n_modes = _checks.integer("n_modes", n_modes, minimum=1, maximum=50)
    f = lambda b: np.cos(b) * np.cosh(b) - 1
    return np.array([optimize.brentq(f, (k + 0.3) * np.pi, (k + 0.7) * np.pi, xtol=1e-14)
                     for k in range(1, n_modes + 1)])


def _section(length, outer_radius, density, youngs_modulus):
    return ShaftElement(length, outer_radius, density=density, youngs_modulus=youngs_modulus)


def uniform_beam_frequencies(length: float, outer_radius: float, *, ends: str, rotary_inertia: bool,
                             n_modes: int = 3, density: float = 7850.0, youngs_modulus: float = 209e9) -> np.ndarray:
    """Closed-form natural frequencies (rad/s) of a uniform solid shaft, its lowest flexible modes.

    Parameters
    ----------
    length, outer_radius : float
        m (> 0, in rotorlab's plausible ranges).
    ends : {"pinned", "free"}
        Both ends pinned, or both free (the rigid-body modes left out).
    rotary_inertia : bool
        Rayleigh beam (``True``, pinned ends only: free ends have no simple closed form) or
        Euler-Bernoulli beam (``False``).
    n_modes : int, optional
    density, youngs_modulus : float, optional
        kg/m^3 and Pa (rotorlab's steel by default).

    Examples
    --------
    >>> eb = uniform_beam_frequencies(0.6, 0.02, ends="pinned", rotary_inertia=False)
    >>> ra = uniform_beam_frequencies(0.6, 0.02, ends="pinned", rotary_inertia=True)
    >>> round(float(eb[0] / (2 * np.pi)), 2), round(float(100 * (1 - ra[0] / eb[0])), 3)    # Hz, % lower
    (225.14, 0.137)
    """
    shaft = _section(length, outer_radius, density, youngs_modulus)
    ends = _checks.choice("ends", ends, ENDS)
    rotary_inertia = _checks.flag("rotary_inertia", rotary_inertia)
    n_modes = _checks.integer("n_modes", n_modes, minimum=1, maximum=50)
    if ends == "free" and rotary_inertia:
        raise ValueError("rotary_inertia must be False with ends='free' (the free-free Rayleigh beam has no "
                         "simple closed form)")
    L = shaft.length
    kappa = math.sqrt(shaft.youngs_modulus * shaft.second_moment / (shaft.density * shaft.area))
    n = np.arange(1, n_modes + 1)
    if ends == "free":
        return (free_free_roots(n_modes) / L) ** 2 * kappa
    pinned = (n * np.pi / L) ** 2 * kappa
    if not rotary_inertia:
        return pinned
    r_g = math.sqrt(shaft.second_moment / shaft.area)
    return pinned / np.sqrt(1 + (n * np.pi * r_g / L) ** 2)


def planar_beam_frequencies(n_elements: int, *, length: float, outer_radius: float, ends: str,
                            rotary_inertia: bool, n_modes: int = 3, density: float = 7850.0,
                            youngs_modulus: float = 209e9) -> np.ndarray:
    """Lowest flexible natural frequencies (rad/s) of a uniform shaft from ``n_elements`` rotorlab elements.

    The elements' ``M_T`` (and ``M_R`` with ``rotary_inertia=True``) and ``K`` on the ``x-z`` plane
    (``x``, ``theta_y`` at each node) are assembled, node by node; pinned ends remove ``x`` at the
    two end nodes, free ends keep everything and the two rigid-body modes are left out.

    Examples
    --------
    >>> fe = planar_beam_frequencies(4, length=0.6, outer_radius=0.02, ends="free", rotary_inertia=False)
    >>> exact = uniform_beam_frequencies(0.6, 0.02, ends="free", rotary_inertia=False)
    >>> np.round(fe / exact - 1, 4).tolist()                 # four elements: the first mode to 0.1 %
    [0.0011, 0.0062, 0.0079]
    """
    n_elements = _checks.integer("n_elements", n_elements, minimum=1, maximum=10_000)
    ends = _checks.choice("ends", ends, ENDS)
    rotary_inertia = _checks.flag("rotary_inertia", rotary_inertia)
    n_modes = _checks.integer("n_modes", n_modes, minimum=1)
    el = _section(_checks.positive("length", length, "m") / n_elements, outer_radius, density, youngs_modulus)
    n_dof = 2 * (n_elements + 1)
    n_flexible = n_dof - 2                                    # pinned: 2 fixed DOFs; free: 2 rigid modes
    if n_modes > n_flexible:
        raise ValueError(f"n_modes must be <= {n_flexible} for {n_elements} elements with {ends} ends, got {n_modes}")
    m_el = el.M_T() + (el.M_R() if rotary_inertia else 0)
    local = np.ix_(_PLANE, _PLANE)
    M, K = np.zeros((n_dof, n_dof)), np.zeros((n_dof, n_dof))
    for e in range(n_elements):
        idx = np.ix_(range(2 * e, 2 * e + 4), range(2 * e, 2 * e + 4))
        M[idx] += m_el[local]
        K[idx] += el.K()[local]
    keep = np.arange(n_dof)
    if ends == "pinned":
        keep = np.setdiff1d(keep, [0, n_dof - 2])             # x = 0 at both ends
    sub = np.ix_(keep, keep)
    w = np.sqrt(np.clip(linalg.eigh(K[sub], M[sub], eigvals_only=True), 0, None))
    return w[2:2 + n_modes] if ends == "free" else w[:n_modes]
