"""The explorer bases for the book, and the modal chapter's explorer.

:class:`Explorer` holds its controls (ipywidgets), one matplotlib
:class:`~matplotlib.figure.Figure` and an image widget that shows the rendered
figure: the core-course chapters' explorers (:mod:`rotorlab.figures.explorers_core`,
:mod:`rotorlab.figures.explorers_design`) are explorers of this kind. Changing a control
recomputes the model with rotorlab and redraws the figure in place, so a test can drive an
explorer exactly as a reader does: set a control's ``value``, then read the figure's artists.

Displayed in a notebook, such an explorer offers two views of itself: the live widget
(JupyterLab shows it when a kernel is running), and its current figure as a PNG
with the sentence :data:`LIVE_KERNEL_NOTE` under it, which the static HTML book
shows instead (``nb_mime_priority_overrides`` in ``_config.yml`` ranks the
widget view below HTML and PNG there). Moving the sliders needs a live kernel:
``make lab``.

The explorers of the model and study chapters are described once, as state functions and
Bokeh layouts (:mod:`rotorlab.figures.explorers_states`), and drawn by
:mod:`rotorlab.figures.explorers_web`; :class:`ModalExplorer` is the modal chapter's, driven
from code: the live Bokeh explorer of :func:`rotorlab.figures.explorers_states.modal_state`.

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
from .explorers_controls import CONTROL_LAYOUT, CONTROL_STYLE, ControlPanel, slider  # noqa: F401  (the bases)
from .explorers_states import _log_values, _with, modal_spec, modal_state
from .explorers_web import LiveExplorer, single_state

#: The sentence an explorer shows under its figure in the static book (HTML).
LIVE_KERNEL_NOTE = ("This is the explorer's initial figure. Moving its sliders needs a live "
                    "Python kernel: run this notebook with <code>make lab</code>.")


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


class ModalExplorer(LiveExplorer):
    """Support stiffness and spin speed -> Campbell diagram and the first four mode shapes.

    The rotor is the paper's modal-verification rotor (``paper_rotor("table1")``) with both
    bearing supports set to the slider's stiffness. The figure is that of
    ``web_explorer("modal")``, computed by the same state function
    (:func:`rotorlab.figures.explorers_states.modal_state`), without a precomputed grid: every
    move computes the state of its slider values. Top: the Campbell diagram over
    ``0 ... max_speed`` with the modes at the chosen speed marked; below it, the first four
    mode shapes at that speed.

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
    state : dict
        What the figure draws (:func:`rotorlab.figures.explorers_states.modal_state`).
    frequencies_hz : ndarray
        The damped natural frequencies at the current speed (the marked modes), Hz.

    Examples
    --------
    >>> ex = ModalExplorer(n_speeds=5)
    >>> f_soft = ex.frequencies_hz[0]
    >>> ex.controls["support_stiffness"].value = 1e8
    >>> bool(ex.frequencies_hz[0] > f_soft)
    True
    """

    N_SHAPES = 4

    def __init__(self, support_stiffness: float = 2.5e6, speed: float = 2000 * 2 * np.pi / 60,
                 max_speed: float = 2500.0, n_speeds: int = 26, n_modes: int = 6):
        max_speed = _checks.positive("max_speed", max_speed, "rad/s")
        support_stiffness = _checks.in_range("support_stiffness", support_stiffness, 1e6, 1e9)
        speed = _checks.in_range("speed", speed, 0.0, max_speed)
        self.options = {"max_speed": max_speed, "n_speeds": _checks.integer("n_speeds", n_speeds, minimum=2),
                        "n_modes": _checks.integer("n_modes", n_modes, minimum=self.N_SHAPES)}
        spec = modal_spec(support_stiffness, speed,
                          grid={"support_stiffness": _with(_log_values(6, 9, 4), support_stiffness),
                                "speed": _with(np.linspace(0.0, max_speed, 26), speed)})
        super().__init__(single_state(spec, self.compute({"support_stiffness": support_stiffness, "speed": speed})))

    def compute(self, values: dict) -> dict:
        """The state of :func:`rotorlab.figures.explorers_states.modal_state` at ``values``, with this
        explorer's ``max_speed``, ``n_speeds`` and ``n_modes``."""
        return modal_state(values["support_stiffness"], values["speed"], **self.options)

    @property
    def frequencies_hz(self) -> np.ndarray:
        return np.asarray(self.state["series"]["markers"]["y"], dtype=float)
