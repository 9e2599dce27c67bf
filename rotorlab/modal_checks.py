"""Checks of the linear model: frequencies at rest, finer meshes, shear, the pairs of a Campbell diagram.

The chapters that verify the linear rotor (*Modal verification*, *The Rayleigh beam element*,
*Assembling the rotor-bearing system*) ask the same few questions of it, answered here once:

* :func:`undamped_frequencies_hz`: the distinct undamped natural frequencies at rest, from
  ``K phi = omega^2 M phi`` (each frequency of the isotropic rotor appears twice, once per plane);
* :func:`refined_paper_rotor`: a preset on a mesh ``split`` times finer, each element cut into
  equal parts, the discs and bearings at the same places;
* :func:`with_shear`: the same rotor on Timoshenko elements;
* :func:`paired_frequencies` and :func:`pair_splits`: the modes of a Campbell diagram at a speed,
  pair by pair (the pairs of the modes at rest), and the gyroscopic split ``|f_2 - f_1| / f_mean``
  of each pair;
* :func:`n_zero_eigenvalues` (the rigid-body modes of a stiffness matrix) and
  :func:`strain_energy_share` (the part of a mode's strain energy stored in the shaft).

No solver imports this module.

Examples
--------
>>> import rotorlab as rl
>>> f = undamped_frequencies_hz(rl.paper_rotor("table1"), n_modes=3)
>>> f_fine = undamped_frequencies_hz(refined_paper_rotor("table1", 4), n_modes=3)
>>> bool(np.max(np.abs(f_fine / f - 1)) < 1e-3)             # the paper's five elements are enough
True
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy import linalg

from . import _checks
from .assembly import Rotor, distinct_frequencies
from .presets import paper_rotor, preset_parameters


def _rotor(value) -> Rotor:
    if not isinstance(value, Rotor):
        raise ValueError(f"rotor must be a rotorlab Rotor, got {type(value).__name__}")
    return value


def undamped_frequencies_hz(rotor, *, n_modes: int = 3) -> np.ndarray:
    """The lowest ``n_modes`` distinct undamped natural frequencies of ``rotor`` at rest, Hz.

    From the symmetric problem ``K phi = omega^2 M phi`` (no damping, no spin), with the
    degenerate pairs of the two bending planes merged (:func:`rotorlab.assembly.distinct_frequencies`).

    Examples
    --------
    >>> import rotorlab as rl
    >>> np.round(undamped_frequencies_hz(rl.paper_rotor("table1"), n_modes=2), 1).tolist()
    [49.4, 77.2]
    """
    rotor = _rotor(rotor)
    n_modes = _checks.integer("n_modes", n_modes, minimum=1, maximum=rotor.n_dof)
    w2 = linalg.eigh(rotor.K, rotor.M, eigvals_only=True)
    return distinct_frequencies(np.sqrt(w2))[:n_modes] / (2 * np.pi)


def refined_paper_rotor(name: str, split: int, **overrides) -> Rotor:
    """The preset ``name`` with each of its shaft elements cut into ``split`` equal elements.

    The discs and bearings keep their positions along the shaft (their nodes are renumbered);
    ``overrides`` are passed to :func:`rotorlab.paper_rotor` (not the mesh's own keys).

    Examples
    --------
    >>> r = refined_paper_rotor("table1", 2)
    >>> len(r.elements), [d.node for d in r.discs], [b.node for b in r.linear_bearings]
    (10, [3, 9], [1, 11])
    """
    split = _checks.integer("split", split, minimum=1, maximum=100)
    p = preset_parameters(name)
    mesh = dict(element_lengths=tuple(length / split for length in p["element_lengths"] for _ in range(split)),
                disc_nodes=tuple(split * (k - 1) + 1 for k in p["disc_nodes"]),
                bearing_nodes=tuple(split * (k - 1) + 1 for k in p["bearing_nodes"]))
    clash = set(mesh) & set(overrides)
    if clash:
        raise ValueError(f"overrides must not set the mesh ({sorted(clash)}): refined_paper_rotor builds it")
    return paper_rotor(name, **mesh, **overrides)


def with_shear(rotor) -> Rotor:
    """The same rotor with every shaft element a Timoshenko element (``ShaftElement(..., shear=True)``).

    Examples
    --------
    >>> import rotorlab as rl
    >>> r = with_shear(rl.paper_rotor("table1"))
    >>> all(e.shear for e in r.elements), bool(r.elements[0].shear_parameter > 0)
    (True, True)
    """
    rotor = _rotor(rotor)
    return rotor.with_changes(elements=tuple(replace(e, shear=True) for e in rotor.elements))


def paired_frequencies(campbell, speed: float) -> tuple:
    """Frequencies (Hz) and whirl of a Campbell diagram's modes at ``speed``, pair by pair.

    The diagram's columns are taken two at a time (the pairs of the modes at rest, one per
    bending plane), and the lower member of each pair at this speed comes first; the speed is
    the diagram's nearest.

    Parameters
    ----------
    campbell : CampbellResult
        With an even number of modes.
    speed : float
        rad/s.

    Returns
    -------
    frequencies : ndarray, Hz
    whirl : ndarray of str

    Examples
    --------
    >>> import rotorlab as rl
    >>> c = rl.campbell(rl.paper_rotor("table1"), [0.0, 200.0], n_modes=2)
    >>> f, whirl = paired_frequencies(c, 200.0)
    >>> bool(f[0] < f[1]), whirl.tolist()
    (True, ['BW', 'FW'])
    """
    for attribute in ("speeds", "frequencies_hz", "whirl"):
        if not hasattr(campbell, attribute):
            raise ValueError(f"campbell must be a CampbellResult (rotorlab.campbell), got {type(campbell).__name__}")
    speed = _checks.non_negative("speed", speed, "rad/s")
    n = campbell.frequencies_hz.shape[1]
    if n % 2:
        raise ValueError(f"campbell must hold an even number of modes (pairs), got {n}")
    i = int(np.argmin(np.abs(np.asarray(campbell.speeds) - speed)))
    f, w = campbell.frequencies_hz[i], campbell.whirl[i]
    order = np.concatenate([np.argsort(f[k:k + 2]) + k for k in range(0, n, 2)])
    return f[order], w[order]


def pair_splits(frequencies) -> np.ndarray:
    """Relative split ``|f_2 - f_1| / ((f_1 + f_2) / 2)`` of each pair of consecutive frequencies.

    Examples
    --------
    >>> pair_splits([99.0, 101.0, 190.0, 210.0]).tolist()
    [0.02, 0.1]
    """
    f = _checks.finite_array("frequencies", frequencies, ndim=1)
    if f.size % 2 or f.size == 0:
        raise ValueError(f"frequencies must come in pairs (an even, non-zero count), got {f.size}")
    if np.any(f <= 0):
        raise ValueError("frequencies must be > 0")
    return np.abs(f[1::2] - f[::2]) / (0.5 * (f[1::2] + f[::2]))


def n_zero_eigenvalues(stiffness, *, rtol: float = 1e-12) -> int:
    """How many eigenvalues of a symmetric stiffness matrix vanish (below ``rtol`` of the largest).

    One per rigid-body motion the matrix leaves free.

    Examples
    --------
    >>> n_zero_eigenvalues(np.array([[1.0, -1.0], [-1.0, 1.0]]))      # a free spring: one rigid motion
    1
    """
    K = _checks.finite_array("stiffness", stiffness, ndim=2)
    if K.shape[0] != K.shape[1] or not np.allclose(K, K.T):
        raise ValueError(f"stiffness must be a square symmetric matrix, got shape {K.shape}")
    rtol = _checks.positive("rtol", rtol)
    eigenvalues = np.linalg.eigvalsh(K)
    return int(np.sum(np.abs(eigenvalues) < rtol * eigenvalues.max()))


def strain_energy_share(rotor, shape) -> float:
    """Share of a mode's strain energy ``phi^T K phi`` stored in the shaft (``phi^T K_shaft phi``).

    Examples
    --------
    >>> import rotorlab as rl
    >>> r = rl.paper_rotor("table1")
    >>> x = np.zeros(r.n_dof)
    >>> x[r.dofs.indices("node1")[0]] = 1.0                        # node 1 moved alone in x
    >>> round(strain_energy_share(r, x), 3)                        # shaft bending against one support
    0.992
    """
    rotor = _rotor(rotor)
    phi = _checks.finite_array("shape", shape, ndim=1)
    if phi.size != rotor.n_dof:
        raise ValueError(f"shape must have {rotor.n_dof} entries (the rotor's DOFs), got {phi.size}")
    total = phi @ rotor.K @ phi
    if total <= 0:
        raise ValueError("shape must strain the rotor (phi^T K phi > 0)")
    return float((phi @ rotor.K_shaft @ phi) / total)
