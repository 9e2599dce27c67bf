"""Matplotlib figures of the linear model: the rotor drawn to scale, Campbell diagram, mode shapes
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
    """Side view (``y``-``z`` plane) of the rotor, to scale, from its model data.

    The shaft elements (grey), each disc as a thin uniform disc of radius ``R = 2 sqrt(J_d / m)``
    (blue, the radius that gives its diametral inertia ``J_d = m R^2 / 4``), the balls and outer
    rings of the ball bearings (orange) on their support springs and dampers, labelled with their
    data; node numbers and element lengths on a dimension line; the axes, gravity and the spin.
    A linear bearing is drawn as a triangle under its node. The labels are placed for a rotor of
    the paper's size (a shaft some 0.6 m long and tens of mm thick).

    Parameters
    ----------
    rotor : Rotor
    ax : matplotlib Axes, optional
        Drawn on a new figure (10 x 5 in) if not given.

    Returns
    -------
    Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import rotorlab as rl
    >>> ax = plot_rotor(rl.paper_rotor("table3"))
    >>> len(ax.patches) > 10, ax.get_aspect()
    (True, 1.0)
    """
    from matplotlib.patches import Circle, FancyArrowPatch, Rectangle

    ax = _axes(ax, figsize=(10, 5))
    z = rotor.node_positions
    r = rotor.elements[0].outer_radius
    ground = -0.27
    for el, z0 in zip(rotor.elements, z[:-1]):
        ax.add_patch(Rectangle((z0, -el.outer_radius), el.length, 2 * el.outer_radius, fc="0.82", ec="0.3", lw=0.8))
    ax.plot([z[0] - 0.04, z[-1] + 0.04], [0, 0], "-.", color="0.5", lw=0.7)
    for d in rotor.discs:
        R = 2 * np.sqrt(d.diametral_inertia / d.mass)      # a thin uniform disc: J_d = m R^2 / 4
        zd = z[d.node - 1]
        ax.add_patch(Rectangle((zd - 0.012, -R), 0.024, 2 * R, fc="tab:blue", ec="k", lw=0.8, alpha=0.85))
        ax.annotate(f"{d.name}\n{d.mass:g} kg, node {d.node}", (zd, R), xytext=(0, 4), textcoords="offset points",
                    ha="center", va="bottom", fontsize=8)
    rings = {ring.name: ring for ring in rotor.rings}
    for b in rotor.ball_bearings:
        zb = z[b.node - 1]
        ring = rings[b.ring]
        ball = 0.008
        for s in (1, -1):
            ax.add_patch(Circle((zb, s * (r + ball)), ball, fc="w", ec="k", lw=0.8))
            y_ring = s * (r + 2 * ball) - (0.012 if s < 0 else 0)
            ax.add_patch(Rectangle((zb - 0.018, y_ring), 0.036, 0.012, fc="tab:orange", ec="k", lw=0.8))
        # spring and damper from the lower part of the ring to the housing
        top = -(r + 2 * ball + 0.012)
        ys = np.linspace(top, ground, 13)
        zig = np.array([0, 0] + [(-1) ** k for k in range(9)] + [0, 0])
        ax.plot(zb - 0.010 + 0.006 * zig, ys, color="k", lw=0.8)
        zd, mid = zb + 0.012, 0.5 * (top + ground)
        ax.plot([zd, zd], [top, mid + 0.012], color="k", lw=0.8)
        ax.plot([zd - 0.006, zd + 0.006], [mid + 0.012] * 2, color="k", lw=1.6)
        ax.plot([zd - 0.008, zd - 0.008, zd + 0.008, zd + 0.008], [mid + 0.022, mid - 0.005, mid - 0.005, mid + 0.022],
                color="k", lw=0.8)
        ax.plot([zd, zd], [mid - 0.005, ground], color="k", lw=0.8)
        ax.plot([zb - 0.03, zb + 0.03], [ground, ground], color="k", lw=1.2)
        for h in np.linspace(zb - 0.028, zb + 0.026, 7):
            ax.plot([h, h - 0.008], [ground, ground - 0.010], color="k", lw=0.6)
        side = -1 if b.node == 1 else 1
        label = (f"{b.name}: {b.n_balls} balls\n"
                 f"{ring.name}: {ring.mass:g} kg\n"
                 f"$k_s$ = {ring.support_stiffness:.1e} N/m\n"
                 f"$c_s$ = {ring.support_damping:g} N s/m")
        ax.annotate(label, (zb + side * 0.032, mid), va="center", ha="left" if side > 0 else "right", fontsize=7.5)
    for b in rotor.linear_bearings:
        zb = z[b.node - 1]
        ax.plot([zb], [-r - 0.02], marker="^", ms=12, color="k")
        ax.annotate(b.name, (zb, -r - 0.045), ha="center", va="top", fontsize=8)
    # node numbers and element lengths on a dimension line
    yd = ground - 0.05
    ax.plot([z[0], z[-1]], [yd, yd], color="0.3", lw=0.6)
    for i, zi in enumerate(z, 1):
        ax.plot([zi, zi], [yd - 0.008, yd + 0.008], color="0.3", lw=0.6)
        ax.annotate(str(i), (zi, yd + 0.012), ha="center", va="bottom", fontsize=8, color="tab:purple")
    for el, z0 in zip(rotor.elements, z[:-1]):
        ax.annotate(f"{el.length:g} m", (z0 + el.length / 2, yd - 0.012), ha="center", va="top", fontsize=7)
    # axes, gravity and spin
    o = np.array([z[0] - 0.02, 0.17])
    for tip in ([0.06, 0], [0, 0.06]):
        ax.add_patch(FancyArrowPatch(o, o + tip, arrowstyle="->", mutation_scale=10))
    ax.annotate("z", o + [0.064, 0], va="center", fontsize=9)
    ax.annotate("y", o + [0, 0.064], ha="center", fontsize=9)
    ax.plot(*o, marker="o", ms=7, mfc="w", mec="k")
    ax.plot(*o, marker="x", ms=5, color="k")
    ax.annotate("x (into page)", o, xytext=(-4, -10), ha="right", textcoords="offset points", fontsize=7)
    zg = z[-1] + 0.14
    ax.add_patch(FancyArrowPatch((zg, 0.20), (zg, 0.12), arrowstyle="->", mutation_scale=12))
    ax.annotate("$g$", (zg + 0.008, 0.16), fontsize=9)
    ax.annotate("spin $\\Omega$\nabout $+z$", (z[-1] + 0.035, 0.0), va="center", fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlim(z[0] - 0.19, z[-1] + 0.20)
    ax.set_ylim(ground - 0.09, 0.27)
    ax.axis("off")
    return ax


def plot_sparsity(rotor, matrix, ax=None, title: str = ""):
    """Where a global matrix of ``rotor`` is non-zero, on its DOF grid: red positive, blue negative.

    Entries below ``1e-12`` of the largest count as zero. Grey lines separate the shaft nodes (four
    DOFs each, labelled ``n1``...), an orange band holds the outer rings (``r1``...); the title
    ends with the number of non-zeros.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import rotorlab as rl
    >>> rotor = rl.paper_rotor("table3")
    >>> plot_sparsity(rotor, rotor.G, title="G").get_title()
    'G: 112 non-zeros'
    """
    A = np.asarray(matrix, dtype=float)
    if A.shape != (rotor.n_dof, rotor.n_dof):
        raise ValueError(f"matrix must be {rotor.n_dof} x {rotor.n_dof} (the rotor's DOFs), got shape {A.shape}")
    ax = _axes(ax, figsize=(4, 4))
    i, j = np.nonzero(np.abs(A) > 1e-12 * np.abs(A).max())
    for sign, color in ((1, "tab:red"), (-1, "tab:blue")):
        keep = np.sign(A[i, j]) == sign
        ax.scatter(j[keep], i[keep], s=16, marker="s", color=color, lw=0)
    n, n_shaft = A.shape[0], 4 * rotor.n_nodes
    for k in range(0, n_shaft + 1, 4):
        ax.axhline(k - 0.5, color="0.85", lw=0.6)
        ax.axvline(k - 0.5, color="0.85", lw=0.6)
    for span in (ax.axhspan, ax.axvspan):
        span(n_shaft - 0.5, n - 0.5, color="tab:orange", alpha=0.12, lw=0)
    ax.set_xlim(-0.5, n - 0.5)
    ax.set_ylim(n - 0.5, -0.5)
    ax.set_aspect("equal")
    ticks = list(range(0, n_shaft, 4)) + list(range(n_shaft, n, 2))
    labels = [f"n{k // 4 + 1}" for k in range(0, n_shaft, 4)] + [f"r{k + 1}" for k in range((n - n_shaft) // 2)]
    ax.set_xticks(ticks, labels, fontsize=8)
    ax.set_yticks(ticks, labels, fontsize=8)
    ax.set_title(f"{title}: {len(i)} non-zeros" if title else f"{len(i)} non-zeros", fontsize=10)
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
