"""Interactive explorers for the book: sliders that redraw a matplotlib figure.

An explorer holds its controls (ipywidgets), one matplotlib
:class:`~matplotlib.figure.Figure` and an image widget that shows the rendered
figure. Changing a control recomputes the model with rotorlab and redraws the
figure in place, so a test can drive an explorer exactly as a reader does: set a
control's ``value``, then read the figure's artists.

Displayed in a notebook, an explorer offers two views of itself: the live widget
(JupyterLab shows it when a kernel is running), and its current figure as a PNG
with the sentence :data:`LIVE_KERNEL_NOTE` under it, which the static HTML book
shows instead (``nb_mime_priority_overrides`` in ``_config.yml`` ranks the
widget view below HTML and PNG there). Moving the sliders needs a live kernel:
``make lab``.

Examples
--------
>>> from rotorlab.figures.widgets import ModalExplorer
>>> ex = ModalExplorer(n_speeds=5)
>>> ex.update(support_stiffness=2.5e7, speed=500.0)
>>> round(ex.values()["speed"])
500
"""
from __future__ import annotations

import base64
import io

import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

from .. import _checks
from ..modal import campbell, modal
from .plotting import plot_campbell, plot_mode_shape
from ..presets import paper_rotor

#: Style and width shared by every explorer's controls.
CONTROL_STYLE = {"description_width": "initial"}
CONTROL_LAYOUT = widgets.Layout(width="360px")


def slider(kind, description, **kw):
    """An explorer control of ipywidgets class ``kind``: shared style and width, updated on release."""
    return kind(description=description, style=CONTROL_STYLE, layout=CONTROL_LAYOUT, continuous_update=False, **kw)

#: The sentence an explorer shows under its figure in the static book (HTML).
LIVE_KERNEL_NOTE = ("This is the explorer's initial figure. Moving its sliders needs a live "
                    "Python kernel: run this notebook with <code>make lab</code>.")


class ControlPanel:
    """Named controls and one :meth:`redraw`: what every explorer shares.

    Setting a control's ``value`` redraws; :meth:`update` sets several at once, each
    checked against its slider's range, and redraws once. Used by :class:`Explorer`
    (matplotlib) and :class:`rotorlab.figures.explorers_web.LiveExplorer` (Bokeh, in place).

    Parameters
    ----------
    controls : dict
        The controls (ipywidgets value widgets), keyed by parameter name.

    Examples
    --------
    >>> class Doubler(ControlPanel):
    ...     def redraw(self):
    ...         self.out = 2 * self.controls["x"].value
    >>> d = Doubler({"x": widgets.FloatSlider(value=1.0, min=0.0, max=3.0)})
    >>> d.update(x=2.5)
    >>> d.out
    5.0
    >>> d.update(x=4.0)
    Traceback (most recent call last):
    ...
    ValueError: x must lie in [0, 3], got 4.0
    """

    def __init__(self, controls: dict):
        self.controls = dict(controls)
        self._holding = False
        for control in self.controls.values():
            control.observe(self._on_change, names="value")

    def values(self) -> dict:
        """Current value of every control, by name."""
        return {name: c.value for name, c in self.controls.items()}

    def update(self, **values) -> None:
        """Set several controls at once and redraw once.

        Each value must lie within its slider's range (ipywidgets would clip it
        silently; here it is a ValueError naming the control and the range).
        """
        for name, value in values.items():
            _checks.choice("control name", name, set(self.controls))
            c = self.controls[name]
            if hasattr(c, "min") and hasattr(c, "max"):
                lo, hi = self._range(c)
                _checks.in_range(name, value, lo, hi)
        self._holding = True
        try:
            for name, value in values.items():
                self.controls[name].value = value
        finally:
            self._holding = False
        self.redraw()

    def redraw(self) -> None:  # pragma: no cover - abstract
        """Recompute and redraw from the current control values (subclasses)."""
        raise NotImplementedError

    @staticmethod
    def _range(control):
        if isinstance(control, widgets.FloatLogSlider):
            return control.base ** control.min, control.base ** control.max
        return control.min, control.max

    def _on_change(self, change):
        if not self._holding:
            self.redraw()


class Explorer(ControlPanel):
    """Base class: named controls, one matplotlib figure, redrawn whenever a control changes.

    Subclasses pass their controls (a dict of ipywidgets value widgets) and a
    figure size, and implement :meth:`draw`, which receives the current control
    values as keyword arguments and redraws ``self.figure``.

    Parameters
    ----------
    controls : dict
        The sliders (ipywidgets value widgets), keyed by the parameter name that
        :meth:`draw` receives.
    figsize : (float, float)
        Figure size, inches.
    dpi : int
        Resolution of the rendered PNG.
    """

    def __init__(self, controls: dict, figsize=(10.0, 4.5), dpi: int = 100):
        self.figure = Figure(figsize=figsize, layout="constrained")
        self.dpi = _checks.integer("dpi", dpi, minimum=20)
        self.image = widgets.Image(format="png")
        self._widget = None
        super().__init__(controls)

    # ------------------------------------------------------------ interface
    def redraw(self) -> None:
        """Recompute and redraw the figure from the current control values."""
        self.draw(**self.values())
        self._render()

    def draw(self, **values) -> None:  # pragma: no cover - abstract
        """Redraw ``self.figure`` for the control values given as keywords (subclasses)."""
        raise NotImplementedError

    def png(self) -> bytes:
        """The current figure as PNG bytes."""
        return bytes(self.image.value)

    def widget(self) -> widgets.Widget:
        """The live widget: the controls above the figure."""
        if self._widget is None:
            controls = widgets.HBox(list(self.controls.values()),
                                    layout=widgets.Layout(flex_flow="row wrap"))
            self._widget = widgets.VBox([controls, self.image])
        return self._widget

    def _repr_mimebundle_(self, include=None, exclude=None):
        """The live widget for a running kernel, the figure and a note for static pages."""
        bundle = self.widget()._repr_mimebundle_()
        png = base64.b64encode(self.png()).decode("ascii")
        bundle["image/png"] = png
        bundle["text/html"] = (f'<figure class="rotorlab-explorer"><img src="data:image/png;base64,{png}" '
                               f'alt="{type(self).__name__}" style="max-width:100%"/>'
                               f"<figcaption><em>{LIVE_KERNEL_NOTE}</em></figcaption></figure>")
        bundle["text/plain"] = f"<{type(self).__name__}: {self.values()}>"
        return bundle

    # ------------------------------------------------------------- plumbing
    def _render(self):
        buffer = io.BytesIO()
        self.figure.savefig(buffer, format="png", dpi=self.dpi)
        self.image.value = buffer.getvalue()


class ModalExplorer(Explorer):
    """Support stiffness and spin speed -> Campbell diagram and the first mode shapes.

    The rotor is the paper's modal-verification rotor (``paper_rotor("table1")``)
    with both bearing supports set to the slider's stiffness. The top panel is
    the Campbell diagram over ``0 ... max_speed`` with the modes at the chosen
    speed marked; below it are the first four mode shapes at that speed.

    Parameters
    ----------
    support_stiffness : float
        Initial support stiffness, N/m, in ``[1e6, 1e9]``.
    speed : float
        Initial spin speed, rad/s, in ``[0, max_speed]``.
    max_speed : float
        Top of the speed slider and of the Campbell diagram, rad/s (> 0).
    n_speeds : int
        Speeds of the Campbell diagram (>= 2); more is smoother and slower.
    n_modes : int
        Modes followed in the Campbell diagram (>= 4).

    Attributes
    ----------
    rotor : Rotor
        The rotor on the current support stiffness.
    campbell : CampbellResult
        The Campbell diagram drawn on the left.
    modes : ModalResult
        The modes at the current speed.

    Examples
    --------
    >>> ex = ModalExplorer(n_speeds=5)
    >>> f_soft = ex.modes.frequencies_hz[0]
    >>> ex.controls["support_stiffness"].value = 1e8
    >>> bool(ex.modes.frequencies_hz[0] > f_soft)
    True
    """

    N_SHAPES = 4

    def __init__(self, support_stiffness: float = 2.5e6, speed: float = 2000 * 2 * np.pi / 60,
                 max_speed: float = 2500.0, n_speeds: int = 26, n_modes: int = 6):
        max_speed = _checks.positive("max_speed", max_speed, "rad/s")
        _checks.in_range("support_stiffness", support_stiffness, 1e6, 1e9)
        _checks.in_range("speed", speed, 0.0, max_speed)
        self.n_speeds = _checks.integer("n_speeds", n_speeds, minimum=2)
        self.n_modes = _checks.integer("n_modes", n_modes, minimum=self.N_SHAPES)
        self.speeds = np.linspace(0.0, max_speed, self.n_speeds)
        style = {"description_width": "initial"}
        layout = widgets.Layout(width="420px")
        controls = {
            "support_stiffness": widgets.FloatLogSlider(
                value=support_stiffness, base=10, min=6, max=9, step=0.05, readout_format=".2e",
                description="support stiffness k_s (N/m)", style=style, layout=layout,
                continuous_update=False),
            "speed": widgets.FloatSlider(
                value=speed, min=0.0, max=max_speed, step=10.0, readout_format=".0f",
                description="spin speed Ω (rad/s)", style=style, layout=layout,
                continuous_update=False),
        }
        super().__init__(controls, figsize=(9.0, 8.0))
        grid = self.figure.add_gridspec(3, 2, height_ratios=(1.4, 1.0, 1.0))
        self.ax_campbell = self.figure.add_subplot(grid[0, :])
        self.ax_shapes = [self.figure.add_subplot(grid[1 + i, j]) for i in range(2) for j in range(2)]
        self._stiffness_drawn = None
        self.redraw()

    def draw(self, support_stiffness: float, speed: float) -> None:
        """Redraw for one support stiffness (N/m) and speed (rad/s)."""
        if support_stiffness != self._stiffness_drawn:
            self.rotor = paper_rotor("table1", support_stiffness=support_stiffness)
            self.campbell = campbell(self.rotor, self.speeds, n_modes=self.n_modes)
            self._stiffness_drawn = support_stiffness
        self.modes = modal(self.rotor, speed, n_modes=self.n_modes)

        ax = self.ax_campbell
        ax.clear()
        plot_campbell(self.campbell, ax=ax)
        f = self.modes.frequencies_hz
        self.speed_line = ax.axvline(speed, color="0.4", lw=0.8, ls=":")
        (self.markers,) = ax.plot(np.full(len(f), speed), f, "o", mfc="none", mec="k", ms=6)
        ax.set_title(f"Campbell diagram, $k_s$ = {support_stiffness:.2e} N/m", fontsize=10)

        shown = self.modes
        for k, ax in enumerate(self.ax_shapes):
            ax.clear()
            plot_mode_shape(shown, k, ax=ax)
            ax.set_ylim(-1.15, 1.15)        # symmetric and fixed: a rigid bounce must not look like bending
            ax.set_title(f"mode {k + 1}: {f[k]:.1f} Hz {self.modes.whirl[k]}", fontsize=9)
            ax.tick_params(labelsize=7)
            ax.xaxis.label.set_size(8)
            ax.yaxis.label.set_size(8)
            legend = ax.get_legend()
            if legend is not None and k > 0:
                legend.remove()
        self.figure.suptitle(f"paper_rotor('table1') at {speed:.0f} rad/s "
                             f"({speed * 60 / (2 * np.pi):.0f} r/min)", fontsize=10)
