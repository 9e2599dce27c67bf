"""The explorers of the core rotordynamics chapters: rigid rotor, rotating damping, run-up, full spectra.

Each is a :class:`rotorlab.figures.widgets.Explorer`: sliders that recompute with rotorlab and
redraw one matplotlib figure (a test or a reader moves them with :meth:`~rotorlab.figures.explorers_controls.ControlPanel.update`).

- :class:`RigidRotorExplorer`: the inertia ratio ``J_p / J_d`` and the stiffness ratio of the two
  supports -> the closed-form Campbell diagram of the rigid rotor and its critical speeds.
- :class:`InternalDampingExplorer`: the rotating damping and the speed -> the growth rate of the
  least stable mode over speed, and a free run at that speed.
- :class:`RunupExplorer`: the angular acceleration and the damping ratio -> the run-up amplitude
  against the steady unbalance response.
- :class:`DirectionalExplorer`: the anisotropy of the supports and the speed -> the unbalance orbit and
  its forward and backward circles from the full spectrum.

Examples
--------
>>> ex = RigidRotorExplorer()
>>> ex.update(inertia_ratio=1.5)
>>> len(ex.rotor.critical_speeds("forward"))       # no conical forward critical when J_p > J_d
1
"""
from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from .. import _checks
from ..jeffcott import JeffcottRotor, paper_jeffcott
from ..presets import paper_rotor
from ..response import State
from ..rigid_rotor import RigidRotor
from ..runup import runup
from ..simulate import simulate
from ..spectrum import response_directional_spectrum
from .widgets import Explorer
from .widgets import slider as _slider

#: Okabe-Ito colours (colour-blind safe) used by these explorers and those of :mod:`rotorlab.figures.explorers_design`.
OKABE_ITO = {"orange": "#E69F00", "sky": "#56B4E9", "green": "#009E73", "yellow": "#F0E442",
             "blue": "#0072B2", "vermillion": "#D55E00", "purple": "#CC79A7", "black": "#000000"}
UM = 1e6   # metres -> micrometres
HZ = 1.0 / (2.0 * np.pi)


def paper_rigid_rotor() -> RigidRotor:
    """The rigid-body properties of ``paper_rotor("table1")`` (:meth:`RigidRotor.from_rotor`).

    Examples
    --------
    >>> round(paper_rigid_rotor().inertia_ratio, 3)
    0.266
    """
    return RigidRotor.from_rotor(paper_rotor("table1"), name="rigid paper rotor")


class RigidRotorExplorer(Explorer):
    """The rigid paper rotor with a chosen ``J_p / J_d`` and support stiffness ratio: its Campbell diagram.

    Parameters
    ----------
    inertia_ratio : float
        ``J_p / J_d`` in ``[0, 2]`` (the paper rotor: about 0.27).
    stiffness_ratio : float
        ``k_2 / k_1`` in ``[0.2, 5]``, with ``k_1 + k_2`` kept at the paper's ``5e6`` N/m.
    max_speed : float
        Top of the Campbell diagram, rad/s (> 0).

    Attributes
    ----------
    rotor : RigidRotor
    frequencies : ndarray, shape (n_speeds, 4)
        Signed whirl frequencies, rad/s (:meth:`RigidRotor.campbell`).
    critical_markers
        The artist of the forward critical speeds.
    """

    def __init__(self, inertia_ratio: float = None, stiffness_ratio: float = 1.0, max_speed: float = 1500.0):
        self.base = paper_rigid_rotor()
        if inertia_ratio is None:
            inertia_ratio = self.base.inertia_ratio
        _checks.in_range("inertia_ratio", inertia_ratio, 0.0, 2.0)
        _checks.in_range("stiffness_ratio", stiffness_ratio, 0.2, 5.0)
        self.speeds = np.linspace(0.0, _checks.positive("max_speed", max_speed, "rad/s"), 121)
        controls = {
            "inertia_ratio": _slider(widgets.FloatSlider, "inertia ratio J_p/J_d", value=inertia_ratio,
                                     min=0.0, max=2.0, step=0.01, readout_format=".2f"),
            "stiffness_ratio": _slider(widgets.FloatLogSlider, "support stiffness ratio k₂/k₁",
                                       value=stiffness_ratio, base=10, min=np.log10(0.2), max=np.log10(5.0),
                                       step=0.02, readout_format=".2f"),
        }
        super().__init__(controls, figsize=(8.0, 4.2))
        self.ax = self.figure.subplots()
        self.redraw()

    def draw(self, inertia_ratio, stiffness_ratio):
        """The closed-form Campbell diagram for these ratios."""
        b = self.base
        k_total = sum(b.support_stiffnesses)
        k1 = k_total / (1.0 + stiffness_ratio)
        self.rotor = RigidRotor(b.mass, b.transverse_inertia, inertia_ratio * b.transverse_inertia,
                                (k1, k_total - k1), b.support_positions, name="rigid paper rotor")
        self.frequencies = self.rotor.campbell(self.speeds)
        ax = self.ax
        ax.clear()
        styles = [("FW", OKABE_ITO["blue"], "-"), ("FW", OKABE_ITO["blue"], "-"),
                  ("BW", OKABE_ITO["vermillion"], "--"), ("BW", OKABE_ITO["vermillion"], "--")]
        for k, (label, colour, ls) in enumerate(styles):
            ax.plot(self.speeds, np.abs(self.frequencies[:, k]) * HZ, ls, color=colour, lw=1.4,
                    label=label if k in (0, 2) else None)
        ax.plot(self.speeds, self.speeds * HZ, ":", color="0.3", lw=1, label="1× (Ω)")
        fw = np.array(self.rotor.critical_speeds("forward"))
        bw = np.array(self.rotor.critical_speeds("backward"))
        (self.critical_markers,) = ax.plot(fw, fw * HZ, "o", ms=8, mfc="none", mec=OKABE_ITO["blue"],
                                           mew=1.6, label="forward critical speeds")
        ax.plot(bw, bw * HZ, "s", ms=6, mfc="none", mec=OKABE_ITO["vermillion"], mew=1.4,
                label="backward critical speeds")
        ax.set_xlim(self.speeds[0], self.speeds[-1])
        ax.set_ylim(0, 1.05 * np.nanmax(np.abs(self.frequencies)) * HZ)
        ax.set_xlabel("spin speed Ω (rad/s)")
        ax.set_ylabel("natural frequency (Hz)")
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
        ax.set_title(f"rigid rotor: J_p/J_d = {inertia_ratio:.2f}, k₂/k₁ = {stiffness_ratio:.2f}; "
                     f"forward critical speeds {', '.join(f'{w:.0f}' for w in fw)} rad/s", fontsize=9)


class InternalDampingExplorer(Explorer):
    """Jeffcott rotor with rotating damping: growth rate over speed and a free run at one speed.

    The rotor: ``m = 10`` kg, ``k = 1e6`` N/m (``omega_n = 316`` rad/s), ``zeta = 0.01`` of
    non-rotating damping (``c_n = 63`` N s/m).

    Parameters
    ----------
    rotating_damping : float
        ``c_r``, N s/m, in ``[5, 500]``.
    speed_ratio : float
        ``Omega / omega_n`` of the free run, in ``[0.2, 4]``.

    Attributes
    ----------
    rotor : JeffcottRotor
    response : TimeResponse
        The free run from a displaced start.
    growth_line, radius_line
        The artists drawn.
    """

    def __init__(self, rotating_damping: float = 100.0, speed_ratio: float = 1.2):
        _checks.in_range("rotating_damping", rotating_damping, 5.0, 500.0)
        _checks.in_range("speed_ratio", speed_ratio, 0.2, 4.0)
        controls = {
            "rotating_damping": _slider(widgets.FloatLogSlider, "rotating damping c_r (N s/m)",
                                        value=rotating_damping, base=10, min=np.log10(5.0), max=np.log10(500.0),
                                        step=0.02, readout_format=".0f"),
            "speed_ratio": _slider(widgets.FloatSlider, "speed Ω/ω_n", value=speed_ratio, min=0.2, max=4.0,
                                   step=0.05, readout_format=".2f"),
        }
        super().__init__(controls, figsize=(10.0, 3.8))
        self.ax_growth, self.ax_run = self.figure.subplots(1, 2)
        self.redraw()

    def draw(self, rotating_damping, speed_ratio):
        """The growth rate of the least stable mode over speed, and the run at ``speed_ratio``."""
        self.rotor = JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.01, eccentricity=0.0,
                                   rotating_damping=rotating_damping)
        wn = self.rotor.natural_frequencies()[0]
        ratios = np.linspace(0.0, 4.0, 161)
        growth = np.array([self.rotor.eigenvalues(r * wn)[0].real for r in ratios])
        threshold = self.rotor.stability_threshold() / wn
        ax = self.ax_growth
        ax.clear()
        (self.growth_line,) = ax.plot(ratios, growth, color=OKABE_ITO["blue"], lw=1.5, label="largest Re λ")
        ax.axhline(0.0, color="0.3", lw=0.8)
        ax.axvline(threshold, color=OKABE_ITO["vermillion"], ls="--", lw=1.2,
                   label=f"ω_n (1 + c_n/c_r) = {threshold:.2f} ω_n")
        ax.plot([speed_ratio], [self.rotor.eigenvalues(speed_ratio * wn)[0].real], "D", ms=7,
                color=OKABE_ITO["orange"], label="run shown")
        ax.set_xlabel("speed Ω / ω_n")
        ax.set_ylabel("growth rate Re λ (1/s)")
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
        speed = speed_ratio * wn
        start = State(np.array([1e-5, 0.0]), np.zeros(2))
        self.response = simulate(self.rotor, speed, revolutions=80, discard=0, steps_per_rev=64,
                                 initial_state=start)
        radius = np.hypot(self.response.displacement("disc", "x"), self.response.displacement("disc", "y"))
        ax = self.ax_run
        ax.clear()
        (self.radius_line,) = ax.semilogy(self.response.t, radius * UM, color=OKABE_ITO["green"], lw=1)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("orbit radius (µm)")
        ax.grid(alpha=0.3)
        state = "grows" if speed_ratio > threshold else "decays"
        ax.set_title(f"free run at Ω = {speed_ratio:.2f} ω_n: the whirl {state}", fontsize=9)


class RunupExplorer(Explorer):
    """The linear stand-in Jeffcott rotor run up through its critical speed, against the steady response.

    The rotor: :func:`rotorlab.paper_jeffcott` without its bearing and gravity (``omega_n`` = 587 rad/s,
    ``e`` = 20 µm), run up from ``0.5 omega_n`` to ``1.6 omega_n``.

    Parameters
    ----------
    acceleration : float
        ``alpha``, rad/s^2, in ``[50, 5000]``.
    damping_ratio : float
        ``zeta`` in ``[0.005, 0.2]``.

    Attributes
    ----------
    run : RunUp
    peak : rotorlab.runup.Peak
    runup_line
        The artist of the run-up amplitude.
    """

    def __init__(self, acceleration: float = 500.0, damping_ratio: float = 0.02):
        _checks.in_range("acceleration", acceleration, 50.0, 5000.0)
        _checks.in_range("damping_ratio", damping_ratio, 0.005, 0.2)
        controls = {
            "acceleration": _slider(widgets.FloatLogSlider, "angular acceleration α (rad/s²)",
                                    value=acceleration, base=10, min=np.log10(50.0), max=np.log10(5000.0),
                                    step=0.05, readout_format=".0f"),
            "damping_ratio": _slider(widgets.FloatSlider, "damping ratio ζ", value=damping_ratio,
                                     min=0.005, max=0.2, step=0.005, readout_format=".3f"),
        }
        super().__init__(controls, figsize=(8.0, 4.0))
        self.ax = self.figure.subplots()
        self.redraw()

    def draw(self, acceleration, damping_ratio):
        """Run up at ``acceleration`` and redraw."""
        rotor = paper_jeffcott(bearing=None, gravity=0.0, damping_ratio=damping_ratio)
        wn = rotor.natural_frequencies()[0]
        self.run = runup(rotor, 0.5 * wn, 1.6 * wn, acceleration, steps_per_rev=48)
        self.peak = self.run.peak("disc")
        grid = np.linspace(0.5 * wn, 1.6 * wn, 1101)
        steady = np.abs(rotor.unbalance_response(grid)[0])
        e = rotor.eccentricity
        ax = self.ax
        ax.clear()
        ax.plot(grid / wn, steady / e, "--", color=OKABE_ITO["vermillion"], lw=1.4, label="steady unbalance response")
        (self.runup_line,) = ax.plot(self.run.speed / wn, self.run.radius("disc") / e, color=OKABE_ITO["blue"],
                                     lw=0.9, label="run-up")
        ax.plot([self.peak.speed / wn], [self.peak.amplitude / e], "o", ms=8, mfc="none", mec=OKABE_ITO["black"],
                label="run-up peak")
        ax.axvline(1.0, color="0.4", ls=":", lw=0.8)
        ax.set_xlabel("speed Ω / ω_n")
        ax.set_ylabel("orbit radius / e")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        ax.set_title(f"α = {acceleration:.0f} rad/s² (η = α/ω_n² = {acceleration / wn**2:.1e}), ζ = {damping_ratio:.3f}: "
                     f"peak {self.peak.amplitude / e:.1f} e at {self.peak.speed / wn:.3f} ω_n", fontsize=9)


class DirectionalExplorer(Explorer):
    """An anisotropic Jeffcott rotor's unbalance orbit and its forward and backward circles.

    The rotor: ``m = 10`` kg, ``k_x = 1e6`` N/m, ``k_y`` = ratio ``k_x``, ``zeta = 0.03``,
    ``e = 20`` µm. The orbit is integrated (:func:`rotorlab.simulate`) and split by the full spectrum
    (:func:`rotorlab.response_directional_spectrum`).

    Parameters
    ----------
    stiffness_ratio : float
        ``k_y / k_x`` in ``[1, 3]``.
    speed : float
        Spin speed, rad/s, in ``[100, 800]``.

    Attributes
    ----------
    rotor : JeffcottRotor
    spectrum : DirectionalSpectrum
    forward_radius, backward_radius : float
        The 1x forward and backward radii, m.
    orbit_line
        The artist of the orbit.
    """

    def __init__(self, stiffness_ratio: float = 1.5, speed: float = 350.0):
        _checks.in_range("stiffness_ratio", stiffness_ratio, 1.0, 3.0)
        _checks.in_range("speed", speed, 100.0, 800.0)
        controls = {
            "stiffness_ratio": _slider(widgets.FloatSlider, "anisotropy k_y/k_x", value=stiffness_ratio,
                                       min=1.0, max=3.0, step=0.05, readout_format=".2f"),
            "speed": _slider(widgets.FloatSlider, "speed Ω (rad/s)", value=speed, min=100.0, max=800.0,
                             step=5.0, readout_format=".0f"),
        }
        super().__init__(controls, figsize=(10.0, 4.0))
        self.ax_orbit, self.ax_spectrum = self.figure.subplots(1, 2)
        self.redraw()

    def draw(self, stiffness_ratio, speed):
        """Integrate at these settings; draw the orbit with its two circles and the full spectrum."""
        self.rotor = JeffcottRotor(mass=10.0, stiffness=1e6, stiffness_y=stiffness_ratio * 1e6,
                                   damping_ratio=0.03, eccentricity=2e-5)
        resp = simulate(self.rotor, speed, revolutions=120, discard=56, steps_per_rev=64)
        self.spectrum = response_directional_spectrum(resp, "disc")
        k = int(np.argmin(np.abs(self.spectrum.forward.order - 1.0)))
        self.forward_radius = float(self.spectrum.forward.amplitude[k])
        self.backward_radius = float(self.spectrum.backward.amplitude[k])
        x, y = resp.displacement("disc", "x"), resp.displacement("disc", "y")
        last = slice(-65, None)       # one whole revolution, closed
        ax = self.ax_orbit
        ax.clear()
        (self.orbit_line,) = ax.plot(x[last] * UM, y[last] * UM, color=OKABE_ITO["black"], lw=1.5, label="orbit")
        theta = np.linspace(0, 2 * np.pi, 200)
        for r, colour, ls, name in ((self.forward_radius, OKABE_ITO["blue"], "--", "forward circle"),
                                    (self.backward_radius, OKABE_ITO["vermillion"], ":", "backward circle")):
            ax.plot(r * np.cos(theta) * UM, r * np.sin(theta) * UM, ls, color=colour, lw=1.2, label=name)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("disc x (µm)")
        ax.set_ylabel("disc y (µm)")
        ax.legend(fontsize=7, loc="upper right")
        sense = self.spectrum.whirl(1.0)
        ax.set_title(f"orbit at Ω = {speed:.0f} rad/s whirls {sense}", fontsize=9)
        ax = self.ax_spectrum
        ax.clear()
        self.spectrum.plot(ax=ax, max_order=3.0)
        wx, wy = self.rotor.critical_speeds()
        ax.set_title(f"full spectrum; critical speeds {wx:.0f} and {wy:.0f} rad/s", fontsize=9)
