"""Modal analysis of the spinning linear rotor: frequencies, damping, whirl, mode shapes,
Campbell diagram, critical speeds and the frequency-domain unbalance response.

The linear system at spin speed ``Omega`` is

.. math::  M \\ddot q + (C - \\Omega G) \\dot q + K q = f .

Written in first-order form ``z = [q, q']``, its eigenvalues come in complex
pairs ``lambda = -zeta omega_n +/- i omega_d``. Each pair is one mode: the damped
natural frequency is ``omega_d`` (reported in Hz), the damping ratio
``-Re(lambda)/|lambda|``. A mode whirls *forward* (FW) when its orbits turn
the same way as the spin (from ``+x`` towards ``+y``), *backward* (BW) otherwise.

A rotor with ball bearings has no linear model of its own. For it, each
bearing's Hertz contact is replaced by its tangent stiffness at the static
equilibrium under gravity and the maneuver load, averaged over one ball pitch
of cage angles (:func:`contact_linearization`): the small-vibration model about
the loaded position.

Examples
--------
>>> import rotorlab as rl
>>> rotor = rl.paper_rotor("table1")
>>> m = rl.modal(rotor, speed=0.0)
>>> [round(float(f), 1) for f in m.frequencies_hz[:4]]
[49.4, 49.4, 76.9, 76.9]
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import linalg, optimize

from ._errors import keyword_options
from . import _checks
from .equilibrium import static_equilibrium
from .loads import equations_of_motion
from .maneuvers import DEFAULT_YAW_RATE
from .operating_point import OperatingPoint


@keyword_options("model", "speed", example="contact_linearization(rotor, 1000.0, H=0.5)")
def contact_linearization(rotor, speed: float = 0.0, *, H: float = 0.0, n_angles: int = 8) -> np.ndarray:
    """Tangent stiffness of the ball bearings about the static equilibrium, averaged over the cage angle.

    The contact stiffness changes as the balls pass (varying compliance); the
    average over ``n_angles`` cage angles spread over one ball pitch
    ``2 pi / N_b`` is the time-invariant stiffness that a small vibration about
    the loaded position feels on average.

    Parameters
    ----------
    rotor : Rotor
    speed : float
        Spin speed, rad/s (the maneuver's gyroscopic moment depends on it).
    H : float
        Maneuver load factor (shifts the loaded position, and so the stiffness).
    n_angles : int
        Cage angles averaged over (>= 1).

    Returns
    -------
    ndarray, shape (n_dof, n_dof)
        ``-d f_contact / d q``, N/m; zero for a rotor without ball bearings.

    Examples
    --------
    >>> import rotorlab as rl
    >>> K_c = contact_linearization(rl.paper_rotor("table3"))
    >>> bool(K_c[1, 1] > K_c[0, 0] > 0)   # gravity loads the lower balls: stiffer vertically
    True
    """
    _checks.rotor("rotor", rotor)
    n = rotor.n_dof
    if not rotor.ball_bearings:
        return np.zeros((n, n))
    n_angles = _checks.integer("n_angles", n_angles, minimum=1)
    pitch = 2 * np.pi / min(b.n_balls for b in rotor.ball_bearings)
    eom = equations_of_motion(rotor, speed, H=H)
    K_c = np.zeros((n, n))
    for angle in np.arange(n_angles) * pitch / n_angles:
        eq = static_equilibrium(rotor, H=H, speed=speed, cage_angle=angle)
        K_c += eom.contact_tangent(eq.q, 0.0, angle)
    return K_c / n_angles


def _point_settings(point, speed, H):
    """``(rotor, speed, H)`` of an operating point given to :func:`modal` whole."""
    if speed is not None or H is not None:
        raise ValueError("give the operating point alone: it sets speed and H "
                         "(modal(point), or modal(rotor, speed, H=...))")
    turn = point.maneuver
    level = turn.kind in ("level_turn", "custom") and turn.is_steady and not any(turn.angular_acceleration) and \
        turn.angular_velocity[0] == 0.0 and turn.angular_velocity[2] == 0.0
    if not level or (point.H != 0.0 and point.yaw_rate != DEFAULT_YAW_RATE) or \
            (point.H == 0.0 and point.yaw_rate != 0.0):
        raise ValueError(f"modal linearises about straight flight or a level turn at the default yaw rate "
                         f"({DEFAULT_YAW_RATE} rad/s); this point's maneuver is {turn.kind} with angular velocity "
                         f"{turn.angular_velocity} rad/s")
    return point.rotor, point.speed, point.H


def _linear_matrices(rotor, H=0.0, speed=0.0):
    if getattr(rotor, "fluid_film_bearings", ()):      # speed-dependent film coefficients
        return rotor.M, _linear_matrices_without_film(rotor, H, speed) + rotor.fluid_film_matrices(speed)[0]
    return rotor.M, _linear_matrices_without_film(rotor, H, speed)


def _linear_matrices_without_film(rotor, H=0.0, speed=0.0):
    if not rotor.ball_bearings:
        return rotor.K
    # without a maneuver the loaded position does not depend on speed
    key = ("contact_linearization", float(H), float(speed) if H else 0.0)
    if key not in rotor._cache:
        rotor._cache[key] = rotor.K + contact_linearization(rotor, H=H, speed=key[2])
    return rotor._cache[key]


@dataclass
class ModalResult:
    """Modes of the rotor at one speed, sorted by damped natural frequency.

    Attributes
    ----------
    speed : float
        Spin speed, rad/s.
    eigenvalues : ndarray of complex
        ``lambda`` with ``Im(lambda) > 0``, one per mode.
    frequencies_hz : ndarray
        Damped natural frequencies ``Im(lambda) / 2 pi``, ascending.
    damping_ratios : ndarray
        ``-Re(lambda) / |lambda|``.
    whirl : ndarray of str
        ``"FW"`` or ``"BW"``.
    shapes : ndarray of complex, shape (n_dof, n_modes)
        Displacement part of each eigenvector, scaled so that its largest
        translational component is 1 (real and positive).
    rotor : Rotor
    """

    speed: float
    eigenvalues: np.ndarray
    frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    whirl: np.ndarray
    shapes: np.ndarray
    rotor: object

    @property
    def n_modes(self) -> int:
        return len(self.frequencies_hz)

    def shape_along_shaft(self, mode: int, direction: str = "x") -> np.ndarray:
        """Complex amplitude of ``direction`` at every shaft node for mode ``mode`` (0-based)."""
        idx = [self.rotor.dofs.index(f"node{i}", direction) for i in range(1, self.rotor.n_nodes + 1)]
        return self.shapes[idx, mode]

    def table(self, n: int = 6) -> str:
        """Plain-text table of the first ``n`` modes."""
        rows = [f"{'mode':>4} {'f (Hz)':>10} {'zeta':>8} {'whirl':>5}"]
        for k in range(min(n, self.n_modes)):
            rows.append(f"{k + 1:>4} {self.frequencies_hz[k]:>10.3f} {self.damping_ratios[k]:>8.4f} "
                        f"{self.whirl[k]:>5}")
        return "\n".join(rows)


def whirl_direction(rotor, shape: np.ndarray) -> str:
    """``"FW"`` if the translational orbits of ``shape`` turn from ``+x`` to ``+y``, else ``"BW"``.

    For ``x = Re(X e^{i w t})``, ``y = Re(Y e^{i w t})`` with ``w > 0`` the orbit
    turns counter-clockwise (forward, with the spin) when ``Im(X conj(Y)) > 0``;
    the sign is summed over the shaft nodes, which weights the nodes that move most.
    """
    ix = [rotor.dofs.index(f"node{i}", "x") for i in range(1, rotor.n_nodes + 1)]
    iy = [rotor.dofs.index(f"node{i}", "y") for i in range(1, rotor.n_nodes + 1)]
    s = np.sum(np.imag(shape[ix] * np.conj(shape[iy])))
    return "FW" if s > 0 else "BW"


def _normalise(rotor, vecs):
    trans = [rotor.dofs.index(f"node{i}", d) for i in range(1, rotor.n_nodes + 1) for d in ("x", "y")]
    out = np.empty_like(vecs)
    for k in range(vecs.shape[1]):
        v = vecs[:, k]
        j = trans[int(np.argmax(np.abs(v[trans])))]
        out[:, k] = v / v[j]
    return out


@keyword_options("model", "speed", example="modal(rotor, 1000.0, n_modes=6, H=0.5)")
def modal(rotor, speed: float = None, *, n_modes: int = None, max_damping_ratio: float = 0.95,
          H: float = None) -> ModalResult:
    """Modes of the linear rotor spinning at ``speed``.

    Parameters
    ----------
    rotor : Rotor or OperatingPoint
        The rotor; ball bearings are linearised about the static equilibrium
        (see :func:`contact_linearization`). Or a whole :class:`rotorlab.OperatingPoint`
        (straight flight or a level turn at the default yaw rate, the cases the linearisation
        knows), which sets the speed and ``H`` (then give neither).
    speed : float
        Spin speed ``Omega``, rad/s (>= 0).
    n_modes : int, optional
        Keep only the lowest ``n_modes`` modes.
    max_damping_ratio : float, optional
        Modes more damped than this are dropped (default 0.95). The high
        finite-element modes are overdamped by the stiffness-proportional
        damping; with gyroscopic coupling their real eigenvalues pair up with
        tiny imaginary parts, which are not vibration modes.
    H : float, optional
        Maneuver load factor of the loaded position (ball-bearing rotors only).

    Returns
    -------
    ModalResult

    Examples
    --------
    >>> import rotorlab as rl
    >>> m = rl.modal(rl.paper_rotor("table1"), speed=209.44)
    >>> [str(w) for w in m.whirl[:2]]
    ['BW', 'FW']
    """
    if isinstance(rotor, OperatingPoint):
        rotor, speed, H = _point_settings(rotor, speed, H)
    speed = 0.0 if speed is None else speed
    H = 0.0 if H is None else H
    _checks.rotor("rotor", rotor)
    speed = _checks.non_negative("speed", speed, "rad/s")
    M, K = _linear_matrices(rotor, H=H, speed=speed)
    Cv = rotor.damping_matrix(speed)
    n = M.shape[0]
    if "mass_inverse" not in rotor._cache:          # speed-independent: once per rotor, not per speed
        rotor._cache["mass_inverse"] = linalg.inv(M)
    Minv = rotor._cache["mass_inverse"]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ Cv]])
    lam, vec = linalg.eig(A)
    max_damping_ratio = _checks.in_range("max_damping_ratio", max_damping_ratio, 0.0, 1.0, low_open=True)
    keep = (lam.imag > 1e-9 * np.maximum(np.abs(lam), 1.0)) & (-lam.real < max_damping_ratio * np.abs(lam))
    lam, vec = lam[keep], vec[:n, keep]
    order = np.argsort(lam.imag)
    lam, vec = lam[order], vec[:, order]
    if n_modes is not None:
        n_modes = _checks.integer("n_modes", n_modes, minimum=1)
        lam, vec = lam[:n_modes], vec[:, :n_modes]
    shapes = _normalise(rotor, vec)
    whirl = np.array([whirl_direction(rotor, shapes[:, k]) for k in range(len(lam))])
    return ModalResult(speed=speed, eigenvalues=lam, frequencies_hz=lam.imag / (2 * np.pi),
                       damping_ratios=-lam.real / np.abs(lam), whirl=whirl, shapes=shapes, rotor=rotor)


@dataclass
class CampbellResult:
    """Damped natural frequencies over speed, with each column following one mode.

    Attributes
    ----------
    speeds : ndarray, rad/s
    frequencies_hz : ndarray, shape (n_speeds, n_modes)
        Column ``k`` tracks one mode across speeds (by mode-shape correlation),
        ordered by its frequency at the first speed.
    damping_ratios : ndarray, shape (n_speeds, n_modes)
    whirl : ndarray of str, shape (n_speeds, n_modes)
    """

    speeds: np.ndarray
    frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    whirl: np.ndarray
    rotor: object

    def plot(self, ax=None, **kwargs):
        """Campbell diagram with FW/BW marked and the 1x line (see :func:`rotorlab.figures.plotting.plot_campbell`)."""
        from .figures.plotting import plot_campbell

        return plot_campbell(self, ax=ax, **kwargs)


def _mac(a, b):
    """Modal assurance criterion between the columns of two complex shape sets."""
    num = np.abs(np.conj(a).T @ b) ** 2
    den = np.outer(np.sum(np.abs(a) ** 2, axis=0), np.sum(np.abs(b) ** 2, axis=0))
    return num / den


@keyword_options("model", "speeds", example="campbell(rotor, speeds, n_modes=6)")
def campbell(rotor, speeds, *, n_modes: int = 6) -> CampbellResult:
    """Campbell diagram: the lowest ``n_modes`` modes at each speed, tracked by mode shape.

    It takes the model and a set of speeds, not an :class:`rotorlab.OperatingPoint`: a point
    fixes one speed, and this sweeps it.

    Modes are followed from one speed to the next by maximising the modal
    assurance criterion (MAC) between their shapes (a linear assignment), so a
    column keeps its mode when an FW and a BW branch cross. Use speed steps fine
    enough for shapes to change little between neighbours.

    Parameters
    ----------
    rotor : Rotor
        Linear rotor.
    speeds : array_like
        Spin speeds, rad/s, ascending, >= 0.
    n_modes : int
        Number of modes to follow.

    Examples
    --------
    >>> import numpy as np, rotorlab as rl
    >>> c = rl.campbell(rl.paper_rotor("table1"), np.linspace(0, 2000, 21), n_modes=4)
    >>> c.frequencies_hz.shape
    (21, 4)
    """
    _checks.rotor("rotor", rotor)
    speeds = _checks.finite_array("speeds", speeds, ndim=1)
    if np.any(speeds < 0) or np.any(np.diff(speeds) <= 0):
        raise ValueError("speeds must be >= 0 rad/s and strictly ascending")
    n_modes = _checks.integer("n_modes", n_modes, minimum=1)
    extra = min(n_modes + 4, 2 * rotor.n_dof)
    freqs = np.empty((len(speeds), n_modes))
    zetas = np.empty_like(freqs)
    whirl = np.empty(freqs.shape, dtype="<U2")
    prev = None
    for i, w in enumerate(speeds):
        m = modal(rotor, w, n_modes=extra)
        if prev is None:
            pick = np.arange(n_modes)
        else:
            _, pick = optimize.linear_sum_assignment(-_mac(prev, m.shapes))
        freqs[i] = m.frequencies_hz[pick]
        zetas[i] = m.damping_ratios[pick]
        whirl[i] = m.whirl[pick]
        prev = m.shapes[:, pick]
    return CampbellResult(speeds, freqs, zetas, whirl, rotor)


@keyword_options("model", "speed_range", example="critical_speeds(rotor, (0.0, 3000.0), n_modes=6)")
def critical_speeds(rotor, speed_range, *, n_modes: int = 6, n_points: int = 81):
    """Critical speeds: where a mode's damped frequency crosses the 1x line ``f = Omega / 2 pi``.

    It takes the model and a set of speeds, not an :class:`rotorlab.OperatingPoint`: a point
    fixes one speed, and this sweeps it.

    Parameters
    ----------
    rotor : Rotor
        Linear rotor.
    speed_range : (float, float)
        Lowest and highest spin speed to search, rad/s.
    n_modes : int
        Number of modes to follow.
    n_points : int
        Speeds of the coarse Campbell scan that brackets each crossing.

    Returns
    -------
    list of dict
        One entry per crossing, ascending: ``speed`` (rad/s), ``speed_rpm``,
        ``frequency_hz``, ``whirl`` and the tracked ``mode`` column.

    Examples
    --------
    >>> import rotorlab as rl
    >>> cs = rl.critical_speeds(rl.paper_rotor("table1"), (10.0, 1500.0), n_modes=4)
    >>> [c["whirl"] for c in cs][:2]
    ['BW', 'FW']
    """
    _checks.rotor("rotor", rotor)
    speed_range = _checks.sequence("speed_range", speed_range, 2)
    lo, hi = (_checks.non_negative("speed_range[0]", speed_range[0], "rad/s"),
              _checks.positive("speed_range[1]", speed_range[1], "rad/s"))
    if not hi > lo:
        raise ValueError("speed_range must be (low, high) with high > low")
    speeds = np.linspace(lo, hi, _checks.integer("n_points", n_points, minimum=3))
    c = campbell(rotor, speeds, n_modes=n_modes)
    g = c.frequencies_hz * 2 * np.pi - speeds[:, None]
    found = []
    for k in range(n_modes):
        for i in np.nonzero(np.sign(g[:-1, k]) != np.sign(g[1:, k]))[0]:
            def h(w, k=k, i=i):
                m = modal(rotor, w, n_modes=min(n_modes + 4, 2 * rotor.n_dof))
                # follow the tracked mode: nearest frequency with the same whirl
                cand = [j for j in range(m.n_modes) if m.whirl[j] == c.whirl[i, k]]
                j = min(cand, key=lambda j: abs(m.frequencies_hz[j] - c.frequencies_hz[i, k]))
                return m.frequencies_hz[j] * 2 * np.pi - w
            w = optimize.brentq(h, speeds[i], speeds[i + 1], xtol=1e-8)
            found.append(dict(speed=w, speed_rpm=w * 60 / (2 * np.pi), frequency_hz=w / (2 * np.pi),
                              whirl=str(c.whirl[i, k]), mode=k))
    return sorted(found, key=lambda d: d["speed"])


@dataclass
class UnbalanceResponse:
    """Steady-state response to the discs' unbalance, over speed.

    Attributes
    ----------
    speeds : ndarray, rad/s
    amplitudes : ndarray of complex, shape (n_speeds, n_dof)
        ``q(t) = Re(amplitudes e^{i Omega t})``.
    rotor : Rotor
    """

    speeds: np.ndarray
    amplitudes: np.ndarray
    rotor: object

    def amplitude(self, part: str, direction: str = "x") -> np.ndarray:
        """Amplitude ``|Q|`` of one DOF over speed, m (or rad)."""
        return np.abs(self.amplitudes[:, self.rotor.dofs.index(part, direction)])

    def phase(self, part: str, direction: str = "x") -> np.ndarray:
        """Phase of one DOF over speed, rad."""
        return np.angle(self.amplitudes[:, self.rotor.dofs.index(part, direction)])

    def major_axis(self, part: str) -> np.ndarray:
        """Semi-major axis of the elliptical orbit of ``part`` over speed, m."""
        X = self.amplitudes[:, self.rotor.dofs.index(part, "x")]
        Y = self.amplitudes[:, self.rotor.dofs.index(part, "y")]
        # x + i y = a_f e^{i w t} + a_b e^{-i w t}; semi-major axis = |a_f| + |a_b|
        a_f = 0.5 * (X + 1j * Y)
        a_b = 0.5 * np.conj(X - 1j * Y)
        return np.abs(a_f) + np.abs(a_b)

    def plot(self, parts=("disc1", "disc2"), ax=None, **kwargs):
        """Amplitude against speed (see :func:`rotorlab.figures.plotting.plot_unbalance_response`)."""
        from .figures.plotting import plot_unbalance_response

        return plot_unbalance_response(self, parts=parts, ax=ax, **kwargs)


def unbalance_force_amplitudes(rotor, speed: float) -> np.ndarray:
    """Complex load ``F`` with ``f(t) = Re(F e^{i Omega t})`` from the discs' unbalance.

    Disc ``d`` pushes ``m e Omega^2 [cos(Omega t + phi), sin(Omega t + phi)]``, i.e.
    ``F_x = m e Omega^2 e^{i phi}`` and ``F_y = -i m e Omega^2 e^{i phi}``.
    """
    F = np.zeros(rotor.n_dof, dtype=complex)
    for d in rotor.discs:
        a = d.mass * d.eccentricity * speed**2 * np.exp(1j * d.phase)
        F[rotor.dofs.index(d.name, "x")] += a
        F[rotor.dofs.index(d.name, "y")] += -1j * a
    return F


@keyword_options("model", "speeds", example="unbalance_response(rotor, speeds, eccentricity=2e-5)")
def unbalance_response(rotor, speeds, *, eccentricity: float = None) -> UnbalanceResponse:
    """Steady-state unbalance response by a direct complex solve at each speed.

    It takes the model and a set of speeds, not an :class:`rotorlab.OperatingPoint`: a point
    fixes one speed, and this sweeps it.

    Solves ``(K - Omega^2 M + i Omega (C - Omega G)) Q = F(Omega)``.

    Parameters
    ----------
    rotor : Rotor
        Linear rotor.
    speeds : array_like
        Spin speeds, rad/s (> 0).
    eccentricity : float, optional
        Override every disc's eccentricity, m (the table1 preset has none; a
        response needs one). Default: the rotor's own, or 2e-5 m if all are zero.

    Examples
    --------
    >>> import numpy as np, rotorlab as rl
    >>> r = rl.unbalance_response(rl.paper_rotor("table1"), np.linspace(100, 1500, 8))
    >>> r.amplitude("disc1", "x").shape
    (8,)
    """
    _checks.rotor("rotor", rotor)
    speeds = _checks.finite_array("speeds", speeds, ndim=1)
    if np.any(speeds <= 0):
        raise ValueError("speeds must be > 0 rad/s")
    M, K = rotor.M, _linear_matrices_without_film(rotor)
    if eccentricity is not None:
        rotor = rotor.with_parameter("eccentricity", _checks.non_negative("eccentricity", eccentricity, "m"))
    elif all(d.eccentricity == 0 for d in rotor.discs):
        rotor = rotor.with_parameter("eccentricity", 2e-5)
    Q = np.empty((len(speeds), rotor.n_dof), dtype=complex)
    for i, w in enumerate(speeds):
        K_w = K + rotor.fluid_film_matrices(w)[0] if getattr(rotor, "fluid_film_bearings", ()) else K
        D = K_w - w**2 * M + 1j * w * rotor.damping_matrix(w)
        Q[i] = linalg.solve(D, unbalance_force_amplitudes(rotor, w))
    return UnbalanceResponse(speeds, Q, rotor)
