"""Explorer of the book's chapter "Other maneuvers": the maneuver type and its rates -> the static
deflection of the shaft and the bearing loads (:func:`rotorlab.static_equilibrium` under a
:class:`rotorlab.Maneuver`).

Examples
--------
>>> ex = GeneralManeuverExplorer()
>>> ex.update(kind="pull_up", H=2.0)
>>> round(ex.equilibrium.contact_forces["bearing1"][1], 3)      # (1 + H) times the weight it carries
465.5
"""
from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from ..equilibrium import static_equilibrium
from ..maneuvers import level_turn, pull_up, roll
from ..presets import paper_rotor
from .widgets import Explorer

KINDS = {"level turn": "level_turn", "pull-up": "pull_up", "roll": "roll"}


class GeneralManeuverExplorer(Explorer):
    """Maneuver type, load factor, rate and spin speed -> shaft deflection and bearing loads.

    ``rate`` is the yaw rate of a level turn, the pitch rate of a pull-up or the roll rate
    (rad/s); ``H`` is ignored by a roll (a roll about the shaft axis has no load). ``H = 0`` is
    straight flight whatever the rate, unlike the level-turn explorer of the maneuver chapter
    (:class:`rotorlab.figures.explorers_model.LevelTurnExplorer`), whose ``H = 0`` keeps the yaw
    rate. The explorer draws the static equilibrium only: no vibration, so no motion class.
    """

    def __init__(self, kind: str = "level_turn", H: float = 1.0, rate: float = 0.05,
                 speed: float = 1000.0):
        self.rotor = paper_rotor("table3")
        controls = {
            "kind": widgets.Dropdown(options=[(k, v) for k, v in KINDS.items()], value=kind,
                                     description="maneuver"),
            "H": widgets.FloatSlider(value=H, min=0.0, max=3.0, step=0.1, description="H"),
            "rate": widgets.FloatLogSlider(value=rate, base=10, min=-2, max=1, description="rate (rad/s)"),
            "speed": widgets.FloatSlider(value=speed, min=0.0, max=2500.0, step=50.0,
                                         description="Ω (rad/s)"),
        }
        super().__init__(controls, figsize=(10.0, 3.8))
        self.redraw()

    def maneuver(self, kind, H, rate):
        g = self.rotor.gravity
        if kind == "level_turn":
            return level_turn(H, yaw_rate=rate, gravity=g)
        if kind == "pull_up":
            return pull_up(H, pitch_rate=rate, gravity=g)
        return roll(rate)

    def draw(self, kind, H, rate, speed):
        self.equilibrium = static_equilibrium(self.rotor, speed=speed, maneuver=self.maneuver(kind, H, rate))
        z = self.rotor.node_positions
        q = self.equilibrium.q
        fig = self.figure
        fig.clear()
        ax, bx = fig.subplots(1, 2, width_ratios=(2, 1))
        for d, style in (("x", "-o"), ("y", "-s")):
            w = [q[self.rotor.dofs.index(f"node{i + 1}", d)] * 1e6 for i in range(len(z))]
            ax.plot(z, w, style, label=d)
        ax.axhline(0.0, color="0.7", lw=0.8)
        ax.set(xlabel="z (m)", ylabel="static displacement (µm)", title=f"{kind.replace('_', ' ')}: static equilibrium ({'straight flight' if H == 0 and kind != 'roll' else 'loaded'})")
        ax.legend()
        names = list(self.equilibrium.contact_forces)
        f = np.array([self.equilibrium.contact_forces[n] for n in names])
        pos = np.arange(len(names))
        bx.bar(pos - 0.2, f[:, 0], 0.4, label="$F_x$")
        bx.bar(pos + 0.2, f[:, 1], 0.4, label="$F_y$")
        bx.set(xticks=pos, xticklabels=names, ylabel="force on the shaft (N)", title="bearing loads")
        bx.legend()
