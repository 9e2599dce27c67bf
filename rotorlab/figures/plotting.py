"""Matplotlib figures of the linear model: rotor schematic, Campbell diagram, mode shapes
and unbalance response. (The nonlinear instruments plot from :mod:`rotorlab.figures.plotting_nonlinear`.)

Every function takes an optional ``ax`` and returns the axes it drew on, so the
book can compose figures and the widgets can redraw in place.
"""
from __future__ import annotations

import numpy as np

FW_COLOR = "tab:red"
BW_COLOR = "tab:blue"


def _axes(ax, projection=None, figsize=(6.4, 4.0)):
    import matplotlib.pyplot as plt

    if ax is not None:
        return ax
    fig = plt.figure(figsize=figsize)
    return fig.add_subplot(111, projection=projection)


def plot_rotor(rotor, ax=None):
    """Side view of the rotor: shaft elements, discs, bearings and node numbers."""
    ax = _axes(ax, figsize=(7.0, 2.6))
    z = rotor.node_positions
    for el, z0 in zip(rotor.elements, z[:-1]):
        ax.add_patch(_rect(z0, -el.outer_radius, el.length, 2 * el.outer_radius, "0.75"))
    for d in rotor.discs:
        zd = z[d.node - 1]
        h = 0.1 * np.sqrt(d.mass / 15.0)
        ax.add_patch(_rect(zd - 0.01, -h, 0.02, 2 * h, "tab:gray"))
        ax.annotate(d.name, (zd, h), xytext=(0, 4), textcoords="offset points", ha="center", fontsize=8)
    for b in list(rotor.linear_bearings) + list(rotor.ball_bearings):
        zb = z[b.node - 1]
        ax.plot([zb], [-0.035], marker="^", ms=12, color="k")
        ax.annotate(b.name, (zb, -0.06), ha="center", va="top", fontsize=8)
    for i, zi in enumerate(z, 1):
        ax.annotate(str(i), (zi, 0.0), xytext=(0, -2), textcoords="offset points", ha="center", va="top",
                    fontsize=7, color="tab:purple")
    ax.set_xlim(z[0] - 0.05, z[-1] + 0.05)
    ax.set_ylim(-0.16, 0.16)
    ax.set_xlabel("z (m)")
    ax.set_yticks([])
    ax.set_aspect("equal")
    return ax


def _rect(x, y, w, h, color):
    from matplotlib.patches import Rectangle

    return Rectangle((x, y), w, h, facecolor=color, edgecolor="k", lw=0.6)


def plot_campbell(campbell, ax=None, rpm: bool = False, harmonics=(1,)):
    """Campbell diagram: tracked damped frequencies over speed, FW in red, BW in blue,
    with the ``n x`` excitation lines and the critical-speed crossings marked.

    Parameters
    ----------
    campbell : CampbellResult
    ax : matplotlib Axes, optional
    rpm : bool
        Speed axis in r/min instead of rad/s.
    harmonics : tuple of float
        Excitation orders to draw (``1`` is the synchronous ``1x`` line).
    """
    ax = _axes(ax)
    s = campbell.speeds * (60 / (2 * np.pi) if rpm else 1.0)
    f = campbell.frequencies_hz
    for k in range(f.shape[1]):
        fw = campbell.whirl[:, k] == "FW"
        for mask, color in ((fw, FW_COLOR), (~fw, BW_COLOR)):
            y = np.where(mask, f[:, k], np.nan)
            ax.plot(s, y, color=color, lw=1.6)
    for h in harmonics:
        ax.plot(s, h * campbell.speeds / (2 * np.pi), "k--", lw=1.0)
        ax.annotate(f"{h:g}x", (s[-1], h * campbell.speeds[-1] / (2 * np.pi)), fontsize=8,
                    xytext=(-14, 2), textcoords="offset points")
    ax.plot([], [], color=FW_COLOR, label="FW")
    ax.plot([], [], color=BW_COLOR, label="BW")
    ax.set_xlabel("speed (r/min)" if rpm else r"speed $\Omega$ (rad/s)")
    ax.set_ylabel("damped natural frequency (Hz)")
    ax.set_xlim(s[0], s[-1])
    ax.set_ylim(0, np.nanmax(f) * 1.05)
    ax.legend(loc="upper left")
    ax.grid(alpha=0.3)
    return ax


def plot_mode_shape(modal_result, mode: int, ax=None, three_d: bool = False, n_points: int = 11):
    """One mode shape along the shaft.

    In 2-D: the real and imaginary parts of ``x`` and ``y`` along ``z``, interpolated
    between nodes with the element's cubic shape functions. In 3-D: the whirl
    orbits of the shaft at each node and the deflected line at one instant.

    Parameters
    ----------
    modal_result : ModalResult
    mode : int
        0-based mode index.
    three_d : bool
        Draw the 3-D whirl picture.
    """
    rotor = modal_result.rotor
    zq, X, Y = _interpolated_shape(rotor, modal_result.shapes[:, mode], n_points)
    title = (f"mode {mode + 1}: {modal_result.frequencies_hz[mode]:.1f} Hz "
             f"{modal_result.whirl[mode]} at {modal_result.speed:.0f} rad/s")
    if not three_d:
        ax = _axes(ax)
        # each plane drawn at the instant of its own largest deflection
        Xr = X * np.exp(-1j * np.angle(X[np.argmax(np.abs(X))]))
        Yr = Y * np.exp(-1j * np.angle(Y[np.argmax(np.abs(Y))]))
        ax.plot(zq, Xr.real, color="tab:red", label="x-z plane")
        ax.plot(zq, Yr.real, color="tab:blue", ls="--", label="y-z plane")
        ax.plot(rotor.node_positions, np.zeros(rotor.n_nodes), "ko", ms=3)
        ax.set_xlabel("z (m)")
        ax.set_ylabel("normalised amplitude")
        ax.legend(fontsize=8)
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
        return ax
    ax = _axes(ax, projection="3d")
    phase = np.linspace(0, 2 * np.pi, 49)
    zn = rotor.node_positions
    for i in range(rotor.n_nodes):
        xi = modal_result.shapes[rotor.dofs.index(f"node{i + 1}", "x"), mode]
        yi = modal_result.shapes[rotor.dofs.index(f"node{i + 1}", "y"), mode]
        ax.plot(np.full_like(phase, zn[i]), np.real(xi * np.exp(1j * phase)), np.real(yi * np.exp(1j * phase)),
                color="0.5", lw=0.8)
    ax.plot(zq, X.real, Y.real, color="tab:red", lw=2)
    ax.plot(zq, 0 * zq, 0 * zq, "k-", lw=0.6)
    ax.set_xlabel("z (m)")
    ax.set_ylabel("x")
    ax.set_zlabel("y")
    ax.set_title(title, fontsize=10)
    return ax


def _interpolated_shape(rotor, shape, n_points):
    """Cubic interpolation of a complex mode shape between nodes (Hermite shape functions)."""
    zs, xs, ys = [], [], []
    z0 = rotor.node_positions
    for k, el in enumerate(rotor.elements):
        L = el.length
        s = np.linspace(0.0, 1.0, n_points)
        N1, N2, N3, N4 = 1 - 3 * s**2 + 2 * s**3, L * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3, L * (s**3 - s**2)
        a, b = rotor.dofs.indices(f"node{k + 1}"), rotor.dofs.indices(f"node{k + 2}")
        qa, qb = shape[a], shape[b]
        xs.append(N1 * qa[0] + N2 * qa[3] + N3 * qb[0] + N4 * qb[3])
        ys.append(N1 * qa[1] - N2 * qa[2] + N3 * qb[1] - N4 * qb[2])
        zs.append(z0[k] + s * L)
    return np.concatenate(zs), np.concatenate(xs), np.concatenate(ys)


def plot_unbalance_response(response, parts=("disc1", "disc2"), ax=None, rpm: bool = False, log: bool = True):
    """Semi-major axis of the unbalance orbit of each part against speed, in micrometres."""
    ax = _axes(ax)
    s = response.speeds * (60 / (2 * np.pi) if rpm else 1.0)
    for p in parts:
        ax.plot(s, response.major_axis(p) * 1e6, label=p)
    if log:
        ax.set_yscale("log")
    ax.set_xlabel("speed (r/min)" if rpm else r"speed $\Omega$ (rad/s)")
    ax.set_ylabel(r"orbit semi-major axis ($\mu$m)")
    ax.legend()
    ax.grid(alpha=0.3, which="both")
    return ax


def plot_orbit(orbit, ax=None, scale: float = 1e6, **kw):
    """Axis trajectory ``y`` against ``x``."""
    ax = _axes(ax, figsize=(4.5, 4.5))
    ax.plot(orbit.x * scale, orbit.y * scale, lw=kw.pop("lw", 0.8), **kw)
    unit = "µm" if scale == 1e6 else "m"
    ax.set_xlabel(f"{orbit.part} x ({unit})")
    ax.set_ylabel(f"{orbit.part} y ({unit})")
    ax.set_aspect("equal", adjustable="datalim")
    return ax
