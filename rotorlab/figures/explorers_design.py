"""The explorers of the core chapters on bearings and design: fluid-film stability, margins, balancing.

Each is a :class:`rotorlab.figures.widgets.Explorer` (sliders that redraw one matplotlib figure):

- :class:`FluidFilmExplorer`: the paper's shaft and discs on two short journal bearings; oil
  viscosity, clearance and speed -> the growth rate and whirl ratio of the least stable mode over
  speed (the onset of oil whirl) and the journal's static locus in its clearance circle;
- :class:`MarginExplorer`: the paper's linear rotor; support damping and the operating range ->
  the unbalance response with the half-power band, the amplification factor and the API 617
  separation margin;
- :class:`BalancingExplorer`: the paper's linear rotor with an unbalance in both discs; the
  balancing speed, the number of planes and the phase between the unbalances -> the response
  before and after an influence-coefficient correction.

Examples
--------
>>> ex = MarginExplorer(n_speeds=200)
>>> ex.update(support_damping=2000.0)
>>> bool(ex.band.amplification_factor > 1.0)
True
"""
from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from .. import _checks
from ..balancing import correction_masses, influence_coefficients, readings, residual, with_unbalance
from ..design_margins import half_power_band, separation_check
from ..fluid_film import on_fluid_film_bearings
from ..modal import critical_speeds, modal, unbalance_response
from ..presets import paper_rotor
from .explorers_core import OKABE_ITO
from .widgets import Explorer, slider

UM = 1e6       # m -> micrometres


def least_stable(rotor, speed):
    """Growth rate (1/s, > 0 unstable) and whirl ratio (frequency / speed) of the least stable mode."""
    m = modal(rotor, speed, n_modes=8)
    k = int(np.argmax(m.eigenvalues.real))
    return float(m.eigenvalues[k].real), float(m.eigenvalues[k].imag / speed)


class FluidFilmExplorer(Explorer):
    """The paper's shaft and discs on two short journal bearings: stability over speed.

    Parameters
    ----------
    viscosity : float
        Oil viscosity, Pa s, in ``[0.005, 0.1]``.
    radial_clearance : float
        m, in ``[2e-5, 1.5e-4]``.
    speed : float
        The speed marked, rad/s, in ``[100, 2500]``.
    n_speeds : int
        Speeds of the scan (>= 5).

    Attributes
    ----------
    rotor : Rotor
    speeds, growth, whirl_ratio : ndarray
        The scan: growth rate of the least stable mode (1/s) and its frequency over the speed.
    onset : float or None
        The first speed of the scan at which the growth rate is positive (interpolated), rad/s.
    """

    def __init__(self, viscosity: float = 0.02, radial_clearance: float = 5e-5, speed: float = 1200.0,
                 n_speeds: int = 40, length: float = 0.02):
        _checks.in_range("viscosity", viscosity, 0.005, 0.1)
        _checks.in_range("radial_clearance", radial_clearance, 2e-5, 1.5e-4)
        _checks.in_range("speed", speed, 100.0, 2500.0)
        self.n_speeds = _checks.integer("n_speeds", n_speeds, minimum=5)
        self.length = _checks.positive("length", length, "m")
        self.speeds = np.linspace(100.0, 2500.0, self.n_speeds)
        controls = {
            "viscosity": slider(widgets.FloatSlider, "viscosity η (Pa s)", value=viscosity, min=0.005, max=0.1,
                                step=0.005, readout_format=".3f"),
            "radial_clearance": slider(widgets.FloatSlider, "clearance c (m)", value=radial_clearance, min=2e-5,
                                       max=1.5e-4, step=5e-6, readout_format=".1e"),
            "speed": slider(widgets.FloatSlider, "speed Ω (rad/s)", value=speed, min=100.0, max=2500.0, step=25.0,
                            readout_format=".0f"),
        }
        super().__init__(controls, figsize=(10.0, 3.8))
        self.ax_growth, self.ax_ratio, self.ax_locus = self.figure.subplots(1, 3)
        self._drawn = None
        self.redraw()

    def draw(self, viscosity, radial_clearance, speed):
        """Scan the speeds for this oil and clearance (once per change of them) and mark ``speed``."""
        if self._drawn != (viscosity, radial_clearance):
            self.rotor = on_fluid_film_bearings(paper_rotor("table1"), diameter=0.04, length=self.length,
                                                radial_clearance=radial_clearance, viscosity=viscosity)
            scan = np.array([least_stable(self.rotor, w) for w in self.speeds])
            self.growth, self.whirl_ratio = scan[:, 0], scan[:, 1]
            up = np.nonzero((self.growth[:-1] < 0) & (self.growth[1:] >= 0))[0]
            if up.size:
                i = up[0]
                g0, g1 = self.growth[i], self.growth[i + 1]
                self.onset = float(self.speeds[i] - g0 * (self.speeds[i + 1] - self.speeds[i]) / (g1 - g0))
            else:
                self.onset = None
            self._drawn = (viscosity, radial_clearance)
        g_now, ratio_now = least_stable(self.rotor, speed)
        blue, orange, verm = OKABE_ITO["blue"], OKABE_ITO["orange"], OKABE_ITO["vermillion"]

        ax = self.ax_growth
        ax.clear()
        (self.growth_line,) = ax.plot(self.speeds, self.growth, "-o", color=blue, ms=3)
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.plot([speed], [g_now], "s", color=verm, ms=7)
        if self.onset is not None:
            ax.axvline(self.onset, color=orange, ls="--", lw=1.0, label=f"onset {self.onset:.0f} rad/s")
            ax.legend(fontsize=8, loc="upper left")
        ax.set_xlabel("speed Ω (rad/s)")
        ax.set_ylabel("growth rate Re λ (1/s)")
        ax.set_title("least stable mode", fontsize=9)

        ax = self.ax_ratio
        ax.clear()
        ax.plot(self.speeds, self.whirl_ratio, "-^", color=blue, ms=3)
        ax.axhline(0.5, color=orange, ls=":", lw=1.0, label="half speed")
        ax.plot([speed], [ratio_now], "s", color=verm, ms=7)
        ax.set_ylim(0.0, 1.0)
        ax.set_xlabel("speed Ω (rad/s)")
        ax.set_ylabel("whirl frequency / speed")
        ax.legend(fontsize=8)
        ax.set_title("whirl ratio of that mode", fontsize=9)

        ax = self.ax_locus
        ax.clear()
        film = self.rotor.fluid_film_bearings[0].film
        pos = np.array([film.journal_position(w) for w in self.speeds]) / film.radial_clearance
        t = np.linspace(0, 2 * np.pi, 200)
        ax.plot(np.cos(t), np.sin(t), color="0.6", lw=0.8)
        ax.plot(pos[:, 0], pos[:, 1], "-o", color=blue, ms=3)
        here = film.journal_position(speed) / film.radial_clearance
        ax.plot([here[0]], [here[1]], "s", color=verm, ms=7)
        ax.set_aspect("equal")
        ax.set_xlabel("x / c")
        ax.set_ylabel("y / c")
        ax.set_title(f"journal locus (bearing 1), ε = {film.eccentricity_ratio(speed):.2f}", fontsize=9)
        self.figure.suptitle(f"paper's shaft on short journal bearings: η = {viscosity:.3f} Pa s, "
                             f"c = {radial_clearance * UM:.0f} µm, Ω = {speed:.0f} rad/s", fontsize=10)


class MarginExplorer(Explorer):
    """The paper's linear rotor: unbalance response, half-power band and API 617 separation margin.

    Parameters
    ----------
    support_damping : float
        Bearing damping, N s/m, in ``[200, 8000]``.
    minimum_speed, maximum_speed : float
        The operating range, rad/s, each in ``[100, 2500]``, minimum below maximum.
    n_speeds : int
        Speeds of the response (>= 50).

    Attributes
    ----------
    band : HalfPowerBand
        The first peak's half-power band (rad/s).
    check : SeparationCheck
    """

    def __init__(self, support_damping: float = 1050.0, minimum_speed: float = 500.0,
                 maximum_speed: float = 2500.0, n_speeds: int = 600):
        _checks.in_range("support_damping", support_damping, 200.0, 8000.0)
        _checks.in_range("minimum_speed", minimum_speed, 100.0, 2500.0)
        _checks.in_range("maximum_speed", maximum_speed, 100.0, 2500.0)
        self.n_speeds = _checks.integer("n_speeds", n_speeds, minimum=50)
        self.speeds = np.linspace(50.0, 1500.0, self.n_speeds)
        controls = {
            "support_damping": slider(widgets.FloatLogSlider, "support damping c_s (N s/m)", value=support_damping,
                                      base=10, min=np.log10(200.0), max=np.log10(8000.0), step=0.02,
                                      readout_format=".0f"),
            "minimum_speed": slider(widgets.FloatSlider, "min. operating speed (rad/s)", value=minimum_speed,
                                    min=100.0, max=2500.0, step=25.0, readout_format=".0f"),
            "maximum_speed": slider(widgets.FloatSlider, "max. continuous speed (rad/s)", value=maximum_speed,
                                    min=100.0, max=2500.0, step=25.0, readout_format=".0f"),
        }
        super().__init__(controls, figsize=(9.0, 4.0))
        self.ax = self.figure.subplots()
        self.redraw()

    def draw(self, support_damping, minimum_speed, maximum_speed):
        """Response, band and margin for this damping and operating range."""
        if not maximum_speed > minimum_speed:
            raise ValueError(f"maximum_speed must exceed minimum_speed, got {maximum_speed} <= {minimum_speed}")
        rotor = paper_rotor("table1", support_damping=support_damping)
        self.critical = [c for c in critical_speeds(rotor, (50.0, 1500.0), n_modes=4) if c["whirl"] == "FW"][0]
        resp = unbalance_response(rotor, self.speeds, eccentricity=1e-5)
        amp = resp.major_axis("disc1")
        self.band = half_power_band(self.speeds, amp, near=self.critical["speed"])
        self.check = separation_check(self.band.peak, self.band.amplification_factor, (minimum_speed, maximum_speed))
        ax = self.ax
        ax.clear()
        ax.axvspan(minimum_speed, maximum_speed, color=OKABE_ITO["sky"], alpha=0.25, label="operating range")
        (self.response_line,) = ax.plot(self.speeds, amp * UM, color=OKABE_ITO["blue"], label="disc 1, major axis")
        lvl = self.band.peak_amplitude / np.sqrt(2) * UM
        ax.plot([self.band.lower, self.band.upper], [lvl, lvl], "D-", color=OKABE_ITO["vermillion"], ms=5,
                label="half-power band")
        ax.axvline(self.critical["speed"], color=OKABE_ITO["orange"], ls="--", lw=1.0, label="1st FW critical")
        ax.set_xlabel("speed Ω (rad/s)")
        ax.set_ylabel("amplitude (µm)")
        ax.set_xlim(self.speeds[0], self.speeds[-1])
        ax.legend(fontsize=8, loc="upper right")
        c = self.check
        verdict = "passes" if c.passes else "fails"
        ax.set_title(f"AF = {self.band.amplification_factor:.1f}; critical {c.side} the range, margin "
                     f"{c.margin:.0f} %, required {c.required:.0f} %: {verdict}", fontsize=9)


class BalancingExplorer(Explorer):
    """The paper's linear rotor with unbalance in both discs: response before and after balancing.

    Parameters
    ----------
    balancing_speed : float
        rad/s, in ``[150, 1200]``.
    planes : int
        1: one plane (disc 2); 2: two planes (both discs).
    phase : float
        Angle of disc 2's unbalance from disc 1's, degrees, in ``[0, 360]``.
    n_speeds : int
        Speeds of the response curves (>= 20).

    Attributes
    ----------
    correction : ndarray of complex
        The correction unbalances, kg m.
    before, after : ndarray
        Amplitude at bearing 1 over ``speeds``, m.
    """

    UNBALANCE = (3e-4, 2e-4)      # kg m in disc 1 and disc 2

    def __init__(self, balancing_speed: float = 400.0, planes: int = 2, phase: float = 120.0, n_speeds: int = 241):
        _checks.in_range("balancing_speed", balancing_speed, 150.0, 1200.0)
        _checks.choice("planes", planes, {1, 2})
        _checks.in_range("phase", phase, 0.0, 360.0)
        self.n_speeds = _checks.integer("n_speeds", n_speeds, minimum=20)
        self.speeds = np.linspace(100.0, 1300.0, self.n_speeds)
        controls = {
            "balancing_speed": slider(widgets.FloatSlider, "balancing speed (rad/s)", value=balancing_speed,
                                      min=150.0, max=1200.0, step=10.0, readout_format=".0f"),
            "planes": widgets.ToggleButtons(options=[1, 2], value=planes, description="planes"),
            "phase": slider(widgets.FloatSlider, "phase of disc 2's unbalance (deg)", value=phase, min=0.0,
                            max=360.0, step=5.0, readout_format=".0f"),
        }
        super().__init__(controls, figsize=(9.0, 4.0))
        self.ax = self.figure.subplots()
        self.redraw()

    def draw(self, balancing_speed, planes, phase):
        """Balance at this speed with one or two planes and redraw both responses."""
        u1, u2 = self.UNBALANCE
        rotor = with_unbalance(paper_rotor("table1"), {"disc1": u1, "disc2": u2 * np.exp(1j * np.radians(phase))})
        plane_names = ("disc2",) if planes == 1 else ("disc1", "disc2")
        sensors = ("bearing1",) if planes == 1 else ("bearing1", "bearing2")
        A = influence_coefficients(rotor, [balancing_speed], planes=plane_names, sensors=sensors)
        self.correction = correction_masses(A, readings(rotor, [balancing_speed], sensors=sensors))
        self.before = np.abs(readings(rotor, self.speeds, sensors=("bearing1",)))
        self.after = np.abs(residual(rotor, self.correction, self.speeds, planes=plane_names, sensors=("bearing1",)))
        ax = self.ax
        ax.clear()
        ax.semilogy(self.speeds, self.before * UM, color=OKABE_ITO["vermillion"], label="as found")
        ax.semilogy(self.speeds, np.maximum(self.after, 1e-9 * self.before.max()) * UM, "--",
                    color=OKABE_ITO["blue"], label=f"after {planes}-plane correction")
        ax.axvline(balancing_speed, color=OKABE_ITO["orange"], ls=":", lw=1.2, label="balancing speed")
        ax.set_xlabel("speed Ω (rad/s)")
        ax.set_ylabel("bearing 1, |x| (µm)")
        ax.legend(fontsize=8, loc="lower right")
        ax.set_title(f"balancing at {balancing_speed:.0f} rad/s with {planes} plane(s)", fontsize=9)
