"""The Jeffcott chapter's explorer: speed, clearance and damping -> orbit, spectrum and Poincare section.

:class:`JeffcottExplorer` is a :class:`rotorlab.figures.widgets.Explorer` on
:func:`rotorlab.jeffcott.paper_jeffcott` (the paper's bearing under a Jeffcott
rotor). Each change of a slider integrates the rotor with the fast Newmark solver,
classifies the motion with :func:`rotorlab.classify_response` and redraws three
panels: the disc's orbit (last revolutions), the amplitude spectrum of its
vertical motion on the order axis, and the once-per-revolution Poincare section.

Examples
--------
>>> ex = JeffcottExplorer(speed=500.0, clearance=5e-6, revolutions=200, discard=150)
>>> ex.motion.label
'period-1'
>>> ex.update(speed=300.0)
>>> round(ex.values()["speed"])
300
"""
from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from .. import _checks
from ..classify import MIN_SAMPLES
from ..classify_rotor import classify_response
from ..jeffcott import CAGES, paper_jeffcott
from ..simulate import simulate
from ..spectrum import orbit, spectrum
from .widgets import CONTROL_LAYOUT, CONTROL_STYLE, Explorer
from .widgets import slider as _slider

_STYLE, _LAYOUT = CONTROL_STYLE, CONTROL_LAYOUT
UM = 1e6   # metres -> micrometres, for the axes



class JeffcottExplorer(Explorer):
    """The Jeffcott rotor on the paper's ball bearing, at one speed: orbit, spectrum, Poincare section.

    Parameters
    ----------
    speed : float
        Spin speed, rad/s, in ``[100, 2500]``.
    clearance : float
        Radial clearance of the bearing, m, in ``[0, 1e-4]``.
    damping_ratio : float
        ``zeta`` of the shaft, in ``[0.005, 0.2]``.
    cage : {"running", "frozen"}
        Whether the balls roll (varying compliance) or stay put.
    revolutions, discard : int
        Length of each run and the revolutions left out as transient.

    Attributes
    ----------
    rotor : JeffcottRotor
    response : TimeResponse
    motion : MotionClass
        The class of the disc's motion.
    orbit_line, section_points, spectrum_line
        The artists drawn (the tests read their data).
    """

    def __init__(self, speed: float = 1000.0, clearance: float = 5e-6, damping_ratio: float = 0.02,
                 cage: str = "running", revolutions: int = 300, discard: int = 200):
        _checks.in_range("speed", speed, 100.0, 2500.0)
        _checks.in_range("clearance", clearance, 0.0, 1e-4)
        _checks.in_range("damping_ratio", damping_ratio, 0.005, 0.2)
        _checks.choice("cage", cage, CAGES)
        self.revolutions = _checks.integer("revolutions", revolutions, minimum=20)
        self.discard = _checks.integer("discard", discard, minimum=0, maximum=self.revolutions - MIN_SAMPLES)
        controls = {
            "speed": _slider(widgets.FloatSlider, "speed Ω (rad/s)", value=speed, min=100.0, max=2500.0,
                             step=10.0, readout_format=".0f"),
            "clearance": _slider(widgets.FloatSlider, "clearance δ₀ (m)", value=clearance, min=0.0,
                                 max=1e-4, step=1e-6, readout_format=".1e"),
            "damping_ratio": _slider(widgets.FloatSlider, "damping ratio ζ", value=damping_ratio,
                                     min=0.005, max=0.2, step=0.005, readout_format=".3f"),
            "cage": widgets.ToggleButtons(options=list(CAGES), value=cage, description="cage",
                                          style=_STYLE),
        }
        super().__init__(controls, figsize=(10.0, 3.6))
        self.ax_orbit, self.ax_spectrum, self.ax_section = self.figure.subplots(1, 3)
        self.redraw()

    def draw(self, speed, clearance, damping_ratio, cage):
        """Integrate at these settings and redraw the three panels."""
        self.rotor = paper_jeffcott(clearance=clearance, damping_ratio=damping_ratio)
        self.response = simulate(self.rotor, speed, revolutions=self.revolutions, discard=self.discard,
                                            cage=cage)
        self.motion = classify_response(self.response, "disc")
        ax = self.ax_orbit
        ax.clear()
        o = orbit(self.response, "disc", revolutions=min(16, self.revolutions - self.discard))
        (self.orbit_line,) = ax.plot(o.x * UM, o.y * UM, lw=0.6)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("disc x (µm)")
        ax.set_ylabel("disc y (µm)")
        ax.set_title(f"orbit: {self.motion.label}", fontsize=9)

        ax = self.ax_spectrum
        ax.clear()
        s = spectrum(self.response, "disc", "y")
        keep = s.order <= 5.0
        (self.spectrum_line,) = ax.semilogy(s.order[keep], np.maximum(s.amplitude[keep], 1e-12) * UM, lw=0.7)
        ax.set_xlabel("order (f / f_r)")
        ax.set_ylabel("amplitude of y (µm)")
        ax.set_title("spectrum", fontsize=9)
        ax.grid(alpha=0.3)

        ax = self.ax_section
        ax.clear()
        p = self.response.poincare("disc")
        (self.section_points,) = ax.plot(p[:, 0] * UM, p[:, 1] * UM, ".", ms=3)
        ax.set_xlabel("disc x at t = kT (µm)")
        ax.set_ylabel("disc y at t = kT (µm)")
        ax.set_title("Poincaré section", fontsize=9)
        self.figure.suptitle(f"Jeffcott rotor on the paper's bearing: Ω = {speed:.0f} rad/s, "
                             f"δ₀ = {clearance * UM:.1f} µm, ζ = {damping_ratio:.3f}, cage {cage}", fontsize=10)
