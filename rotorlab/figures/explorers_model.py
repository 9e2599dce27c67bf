"""Explorers of the model chapters: the ball bearing, the maneuver load, Newmark-beta.

Each class is a :class:`rotorlab.figures.widgets.Explorer`: sliders, one matplotlib figure,
redrawn whenever a slider moves, and a PNG of the initial figure for the static book.

* :class:`BearingExplorer` - clearance, ball number, contact stiffness, shaft offset
  and cage angle -> the load on each ball (polar bars) and the bearing's force and
  tangent stiffness against the shaft's displacement.
* :class:`LevelTurnExplorer` - load factor ``H`` and yaw rate ``omega_y`` -> the
  shaft's static deflected line in ``x`` and ``y`` and the orbit of disc 1.
* :class:`NewmarkExplorer` - ``beta``, ``gamma`` and steps per period -> the
  Newmark solution of an undamped oscillator against its closed form ``cos(omega t)``.

Examples
--------
>>> ex = BearingExplorer()
>>> ex.update(offset=1e-4)
>>> int((ex.ball_loads > 0).sum())          # balls in contact at a 100 um offset
3
"""
from __future__ import annotations

import numpy as np
import ipywidgets as widgets

from .. import _checks
from ..operating_point import DEFAULT_BETA, DEFAULT_GAMMA
from ..bearing import BallBearing
from ..classify_rotor import classify_response
from ..equilibrium import static_equilibrium
from ..loads import flight_speed
from ..newmark import RecordPlan, oscillator_equations
from ..newmark_fast import newmark_fast
from ..presets import paper_rotor, preset_parameters
from ..simulate import simulate
from .widgets import CONTROL_LAYOUT, CONTROL_STYLE, Explorer
from .widgets import slider as _slider

_STYLE, _LAYOUT = CONTROL_STYLE, CONTROL_LAYOUT
UM = 1e6   # metres -> micrometres, for the axes



def ball_loads(bearing: BallBearing, x: float, y: float, cage_angle: float = 0.0):
    """Angles (rad) and Hertz loads (N) of the balls for shaft-minus-ring displacement ``(x, y)``, m.

    Ball ``j`` carries ``Q_j = k_c max(x cos theta_j + y sin theta_j - delta_0, 0)^1.5``
    (the terms that :func:`rotorlab.bearing.hertz_contact_force` sums), at ``t = 0``.

    Examples
    --------
    >>> b = BallBearing(1, "ring1", 4, 1e9, 1e-5, 0.02, 0.04)
    >>> angles, loads = ball_loads(b, 1.5e-5, 0.0)
    >>> np.round(loads, 4).tolist()                  # only the ball at theta = 0 is compressed
    [11.1803, 0.0, 0.0, 0.0]
    """
    return bearing.ball_loads(x, y, cage_angle=cage_angle)


class BearingExplorer(Explorer):
    """One ball bearing pressed downwards: ball loads, force and stiffness.

    The shaft sits ``offset`` below the centre of its outer ring (the direction
    gravity pushes it). Left: the load on each ball as a polar bar at the ball's
    angle. Right: the bearing's vertical force and tangent stiffness ``k_yy``
    against the downward displacement, at the current cage angle (line) and their
    range over all cage angles (band: the varying compliance), with the current
    offset marked. Raceway radii are the paper's (Table 3).

    Parameters
    ----------
    clearance : float
        Radial clearance ``delta_0``, m, in ``[0, 1e-4]``.
    n_balls : int
        Number of balls, in ``[4, 30]``.
    contact_stiffness : float
        Hertz contact constant ``k_c``, N/m^1.5, in ``[1e8, 1e10]``.
    offset : float
        Downward shaft-minus-ring displacement, m, in ``[0, 1.5e-4]``.
    cage_angle_deg : float
        Angle of ball 1 from ``+x``, degrees, in ``[0, 90]``.

    Attributes
    ----------
    bearing : BallBearing
    ball_angles, ball_loads : ndarray
        Angle (rad) and load (N) of each ball at the current offset.
    force : ndarray, shape (2,)
        Bearing force on the shaft, N.
    force_line, stiffness_line, force_marker, stiffness_marker, bars
        The artists drawn (the tests read their data).

    Examples
    --------
    >>> ex = BearingExplorer(clearance=0.0, offset=1e-5)
    >>> bool(ex.force[1] > 0)                       # pushed down, the bearing pushes up
    True
    """

    N_POINTS = 121
    N_CAGE = 16

    def __init__(self, clearance: float = 5e-5, n_balls: int = 9, contact_stiffness: float = 5e9,
                 offset: float = 6e-5, cage_angle_deg: float = 0.0):
        p = preset_parameters("table3")
        self.race_radii = (p["inner_race_radius"], p["outer_race_radius"])
        _checks.in_range("clearance", clearance, 0.0, 1e-4)
        _checks.integer("n_balls", n_balls, minimum=4, maximum=30)
        _checks.in_range("contact_stiffness", contact_stiffness, 1e8, 1e10)
        _checks.in_range("offset", offset, 0.0, 1.5e-4)
        _checks.in_range("cage_angle_deg", cage_angle_deg, 0.0, 90.0)
        controls = {
            "clearance": _slider(widgets.FloatSlider, "clearance δ₀ (m)", value=clearance, min=0.0,
                                 max=1e-4, step=1e-6, readout_format=".1e"),
            "n_balls": _slider(widgets.IntSlider, "balls N_b", value=n_balls, min=4, max=30),
            "contact_stiffness": _slider(widgets.FloatLogSlider, "contact constant k_c (N/m^1.5)",
                                         value=contact_stiffness, base=10, min=8, max=10, step=0.05,
                                         readout_format=".2e"),
            "offset": _slider(widgets.FloatSlider, "shaft offset, down (m)", value=offset, min=0.0,
                              max=1.5e-4, step=1e-6, readout_format=".1e"),
            "cage_angle_deg": _slider(widgets.FloatSlider, "cage angle (deg)", value=cage_angle_deg,
                                      min=0.0, max=90.0, step=1.0, readout_format=".0f"),
        }
        super().__init__(controls, figsize=(11.0, 4.6))
        grid = self.figure.add_gridspec(2, 2, width_ratios=(1.0, 1.25))
        self.ax_balls = self.figure.add_subplot(grid[:, 0], projection="polar")
        self.ax_force = self.figure.add_subplot(grid[0, 1])
        self.ax_stiffness = self.figure.add_subplot(grid[1, 1], sharex=self.ax_force)
        self.displacements = np.linspace(0.0, 1.5e-4, self.N_POINTS)
        self.redraw()

    def _curves(self, cage_angles):
        """Vertical force (N, up) and ``k_yy`` (N/m) over ``self.displacements`` for each cage angle.

        :meth:`rotorlab.bearing.BallBearing.vertical_curves`; two arrays of shape
        ``(len(cage_angles), N_POINTS)``.
        """
        return self.bearing.vertical_curves(self.displacements, cage_angles)

    def draw(self, clearance, n_balls, contact_stiffness, offset, cage_angle_deg):
        """Redraw for the given bearing and offset (SI units, cage angle in degrees)."""
        self.bearing = BallBearing(1, "ring1", int(n_balls), contact_stiffness, clearance, *self.race_radii)
        cage0 = np.radians(cage_angle_deg)
        self.ball_angles, self.ball_loads = ball_loads(self.bearing, 0.0, -offset, cage0)
        self.force = np.asarray(self.bearing.force(0.0, -offset, cage_angle=cage0))
        k_now = self.bearing.tangent_stiffness(0.0, -offset, cage_angle=cage0)[1, 1]

        ax = self.ax_balls
        ax.clear()
        width = 0.6 * 2 * np.pi / n_balls
        self.bars = ax.bar(self.ball_angles, self.ball_loads, width=width, color="tab:orange",
                           edgecolor="k", lw=0.6)
        top = max(float(self.ball_loads.max()), 1.0)
        ax.plot(self.ball_angles, np.full(len(self.ball_angles), 1.08 * top), "o", ms=5, mfc="w",
                mec="k", clip_on=False)
        ax.set_ylim(0.0, 1.15 * top)
        ax.set_rlabel_position(200)
        ax.tick_params(labelsize=7)
        n_loaded = int((self.ball_loads > 0).sum())
        ax.set_title(f"ball loads (N): {n_loaded} of {n_balls} balls in contact\n"
                     f"bearing force {self.force[1]:.0f} N up, $k_{{yy}}$ = {k_now:.2e} N/m", fontsize=9)

        pitch = 2 * np.pi / n_balls
        force, stiffness = self._curves(cage0 + pitch * np.arange(self.N_CAGE + 1) / self.N_CAGE)
        d_um = self.displacements * UM
        for axis, values, now, label in ((self.ax_force, force, self.force[1], "force $F_y$ (N)"),
                                         (self.ax_stiffness, stiffness, k_now, "stiffness $k_{yy}$ (N/m)")):
            axis.clear()
            axis.axvspan(0.0, clearance * UM, color="0.88", lw=0, label="inside the clearance")
            axis.fill_between(d_um, values.min(axis=0), values.max(axis=0), color="tab:blue", alpha=0.25,
                              lw=0, label="range over cage angles")
            line, = axis.plot(d_um, values[0], color="tab:blue", label="this cage angle")
            marker, = axis.plot([offset * UM], [now], "o", color="k", ms=4)
            axis.axvline(offset * UM, color="k", ls=":", lw=0.9)
            axis.set_ylabel(label, fontsize=9)
            axis.grid(alpha=0.3)
            axis.tick_params(labelsize=8)
            if axis is self.ax_force:
                self.force_line, self.force_marker = line, marker
            else:
                self.stiffness_line, self.stiffness_marker = line, marker
        self.ax_force.legend(fontsize=7, loc="upper left")
        self.ax_force.tick_params(labelbottom=False)
        self.ax_stiffness.set_xlabel("downward shaft displacement relative to the ring (µm)", fontsize=9)
        self.ax_force.set_title(f"$k_c$ = {contact_stiffness:.2e} N/m$^{{1.5}}$, "
                                f"δ₀ = {clearance * UM:.0f} µm, {n_balls} balls", fontsize=9)


class LevelTurnExplorer(Explorer):
    """Load factor and yaw rate -> the static deflection and the orbit of disc 1.

    The rotor is ``paper_rotor("table3")`` spinning at ``speed``. Left: the static
    equilibrium (:func:`rotorlab.static_equilibrium`) under gravity and the maneuver
    load, as the deflected line of the shaft in ``x`` and in ``y``. Right: the orbit
    of disc 1 from a short run (:func:`rotorlab.simulate`) that starts at that
    equilibrium, with its once-per-revolution points.

    Parameters
    ----------
    H : float
        Load factor ``omega_y V / g``, in ``[0, 3]``. ``H = 0`` keeps the yaw rate: a yaw on the
        spot (``V = 0``), gyroscopic moment and no side load; the Other-maneuvers explorer
        (:class:`rotorlab.figures.explorers_maneuver.GeneralManeuverExplorer`) makes ``H = 0``
        straight flight.
    yaw_rate : float
        ``omega_y``, rad/s, in ``[0.01, 0.5]``.
    speed : float
        Spin speed, rad/s (> 0).
    revolutions, discard : int
        Length of the run and the revolutions left out as transient (at 1500 rad/s the
        transient from the static equilibrium lasts some 150 revolutions).

    Attributes
    ----------
    equilibrium : Equilibrium
    response : TimeResponse
    motion : Motion
        The class of the drawn motion (:func:`rotorlab.classify_response` of disc 1).
    x_line, y_line, orbit_line
        The artists drawn (the tests read their data).

    Examples
    --------
    >>> ex = LevelTurnExplorer(revolutions=20, discard=10)
    >>> x0 = ex.equilibrium.displacement("disc1", "x")
    >>> ex.update(H=2.0)
    >>> bool(ex.equilibrium.displacement("disc1", "x") < x0)      # H > 0 pushes along -x
    True
    """

    def __init__(self, H: float = 0.4, yaw_rate: float = 0.05, speed: float = 1500.0,
                 revolutions: int = 200, discard: int = 160):
        _checks.in_range("H", H, 0.0, 3.0)
        _checks.in_range("yaw_rate", yaw_rate, 0.01, 0.5)
        self.speed = _checks.positive("speed", speed, "rad/s")
        self.revolutions = _checks.integer("revolutions", revolutions, minimum=2)
        self.discard = _checks.integer("discard", discard, minimum=0, maximum=self.revolutions - 1)
        self.rotor = paper_rotor("table3")
        controls = {
            "H": _slider(widgets.FloatSlider, "load factor H", value=H, min=0.0, max=3.0, step=0.05,
                         readout_format=".2f"),
            "yaw_rate": _slider(widgets.FloatSlider, "yaw rate ω_y (rad/s)", value=yaw_rate, min=0.01,
                                max=0.5, step=0.01, readout_format=".2f"),
        }
        super().__init__(controls, figsize=(11.0, 4.4))
        grid = self.figure.add_gridspec(2, 2, width_ratios=(1.4, 1.0))
        self.ax_x = self.figure.add_subplot(grid[0, 0])
        self.ax_y = self.figure.add_subplot(grid[1, 0], sharex=self.ax_x)
        self.ax_orbit = self.figure.add_subplot(grid[:, 1])
        self.redraw()

    def draw(self, H, yaw_rate):
        """Redraw for load factor ``H`` and yaw rate ``yaw_rate`` (rad/s)."""
        rotor = self.rotor
        self.equilibrium = eq = static_equilibrium(rotor, H=H, speed=self.speed, yaw_rate=yaw_rate)
        self.response = simulate(rotor, self.speed, H=H, revolutions=self.revolutions, discard=self.discard,
                                 yaw_rate=yaw_rate, initial_state=eq.state, record=["disc1"])
        z = rotor.node_positions
        nodes = [f"node{i}" for i in range(1, rotor.n_nodes + 1)]
        for axis, direction in ((self.ax_x, "x"), (self.ax_y, "y")):
            axis.clear()
            line, = axis.plot(z, [eq.displacement(n, direction) * UM for n in nodes], "o-", color="tab:blue",
                              ms=4, label="shaft")
            rings = [(z[r.node - 1], eq.displacement(r.name, direction) * UM) for r in rotor.rings]
            axis.plot(*zip(*rings), "s", color="tab:orange", ms=6, label="outer rings")
            for d in rotor.discs:
                axis.annotate(d.name, (z[d.node - 1], eq.displacement(d.name, direction) * UM),
                              xytext=(0, 6), textcoords="offset points", ha="center", fontsize=7)
            axis.axhline(0.0, color="0.6", lw=0.6)
            axis.set_ylabel(f"static {direction} (µm)", fontsize=9)
            axis.grid(alpha=0.3)
            axis.tick_params(labelsize=8)
            setattr(self, f"{direction}_line", line)
        self.ax_x.legend(fontsize=7, loc="best")
        self.ax_x.tick_params(labelbottom=False)
        self.ax_y.set_xlabel("z (m)", fontsize=9)
        V = flight_speed(H, yaw_rate, rotor.gravity)
        spot = " (H = 0: a yaw on the spot)" if H == 0 else ""
        self.ax_x.set_title(f"H = {H:.2f}, ω_y = {yaw_rate:.2f} rad/s: flight speed V = Hg/ω_y = {V:.0f} m/s{spot}",
                            fontsize=9)

        ax = self.ax_orbit
        ax.clear()
        x, y = self.response.orbit("disc1")
        self.orbit_line, = ax.plot(x * UM, y * UM, lw=0.6, color="tab:blue", label="orbit")
        p = self.response.poincare("disc1") * UM
        ax.plot(p[:, 0], p[:, 1], "o", ms=3, color="tab:red", label="once per revolution")
        ax.plot(eq.displacement("disc1", "x") * UM, eq.displacement("disc1", "y") * UM, "k+", ms=10,
                label="static equilibrium")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("disc 1: x (µm)", fontsize=9)
        ax.set_ylabel("y (µm)", fontsize=9)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=8)
        ax.legend(fontsize=7, loc="upper right")
        self.motion = classify_response(self.response, "disc1")
        ax.set_title(f"disc 1 at Ω = {self.speed:.0f} rad/s, revolutions {self.discard}-{self.revolutions}: "
                     f"{self.motion.label}", fontsize=9)


class NewmarkExplorer(Explorer):
    """Newmark parameters and time step -> the error against the closed-form solution.

    The undamped oscillator ``u'' + omega^2 u = 0`` (period 1 s) starts from
    ``u = 1, u' = 0``; its exact motion is ``cos(omega t)``. Newmark-beta
    (:func:`rotorlab.newmark_fast.newmark_fast`, the same steps as the reference
    solver) integrates it over ``n_periods`` periods. Left: the last two periods,
    exact and computed. Right: the error ``|u_n - cos(omega t_n)|`` over the run.

    Parameters
    ----------
    beta : float
        In ``(0, 0.5]``; the slider starts at 0.01.
    gamma : float
        In ``[0.5, 1]``.
    steps_per_period : int
        In ``[2, 200]``.
    n_periods : int
        Length of the run (>= 2).

    Attributes
    ----------
    t, u : ndarray
        Times (s) and computed displacements.
    error : ndarray
        ``|u - cos(omega t)|``.
    amplitude, phase_lag : float
        Amplitude ``sqrt(u^2 + (u'/omega)^2)`` and phase lag (rad) at the end of the run.
    error_line, computed_line
        The artists drawn.

    Examples
    --------
    >>> ex = NewmarkExplorer(steps_per_period=64)
    >>> e64 = ex.error.max()
    >>> ex.update(steps_per_period=32)
    >>> bool(3.5 < ex.error.max() / e64 < 4.5)       # second order: half the steps, four times the error
    True
    """

    OMEGA = 2.0 * np.pi

    def __init__(self, beta: float = DEFAULT_BETA, gamma: float = DEFAULT_GAMMA, steps_per_period: int = 20,
                 n_periods: int = 20):
        _checks.in_range("beta", beta, 0.01, 0.5)
        _checks.in_range("gamma", gamma, 0.5, 1.0)
        _checks.integer("steps_per_period", steps_per_period, minimum=2, maximum=200)
        self.n_periods = _checks.integer("n_periods", n_periods, minimum=2)
        self.equations = oscillator_equations(mass=1.0, damping=0.0, stiffness=self.OMEGA**2)
        controls = {
            "beta": _slider(widgets.FloatSlider, "β", value=beta, min=0.01, max=0.5, step=0.01,
                            readout_format=".3f"),
            "gamma": _slider(widgets.FloatSlider, "γ", value=gamma, min=0.5, max=1.0, step=0.01,
                             readout_format=".2f"),
            "steps_per_period": _slider(widgets.IntSlider, "steps per period", value=steps_per_period,
                                        min=2, max=200),
        }
        super().__init__(controls, figsize=(11.0, 4.0))
        self.ax_u, self.ax_error = self.figure.subplots(1, 2)
        self.redraw()

    def draw(self, beta, gamma, steps_per_period):
        """Redraw for the Newmark parameters and the number of steps per period."""
        n = int(steps_per_period)
        dt = 2.0 * np.pi / self.OMEGA / n
        plan = RecordPlan(n_steps=self.n_periods * n, start=0, decimate=1, steps_per_rev=n, first_rev=0)
        out = newmark_fast(self.equations, np.array([1.0]), np.array([0.0]), 0.0, dt, plan, beta, gamma)
        self.t = dt * np.arange(plan.n_steps + 1)
        self.u = np.append(out.q_record[:, 0], out.q[0])
        exact = np.cos(self.OMEGA * self.t)
        self.error = np.abs(self.u - exact)
        self.amplitude = float(np.hypot(out.q[0], out.v[0] / self.OMEGA))
        self.phase_lag = float(np.arctan2(out.v[0] / self.OMEGA, out.q[0]))   # exact: 0 at t = n T

        ax = self.ax_u
        ax.clear()
        fine = np.linspace(self.n_periods - 2.0, self.n_periods, 400)
        ax.plot(fine, np.cos(self.OMEGA * fine), color="0.3", lw=1.0, label="exact $\\cos\\omega t$")
        last = self.t >= self.n_periods - 2.0 - 1e-12
        self.computed_line, = ax.plot(self.t[last], self.u[last], "o-", color="tab:red", ms=3, lw=0.8,
                                      label="Newmark")
        bound = max(1.2, min(float(np.max(np.abs(self.u[last]))) * 1.1, 1e12))
        ax.set_ylim(-bound, bound)
        ax.set_xlabel("t (s)", fontsize=9)
        ax.set_ylabel("u", fontsize=9)
        ax.legend(fontsize=7, loc="lower left")
        ax.grid(alpha=0.3)
        ax.set_title(f"β = {beta:.3f}, γ = {gamma:.2f}, ωΔt = {self.OMEGA * dt:.3f}: "
                     f"after {self.n_periods} periods amplitude {self.amplitude:.4g}, "
                     f"phase lag {np.degrees(self.phase_lag):.1f}°", fontsize=9)

        ax = self.ax_error
        ax.clear()
        self.error_line, = ax.semilogy(self.t[1:], np.maximum(self.error[1:], 1e-17), color="tab:red", lw=0.8)
        ax.set_xlabel("t (s)", fontsize=9)
        ax.set_ylabel("error $|u_n - \\cos\\omega t_n|$", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.set_title(f"largest error {self.error.max():.2e}", fontsize=9)
