"""The controls every explorer shares: named ipywidgets sliders and one ``redraw``.

:class:`ControlPanel` is the base of both kinds of explorer: the matplotlib
:class:`rotorlab.figures.widgets.Explorer` of the core-course chapters and the Bokeh
:class:`rotorlab.figures.explorers_web.LiveExplorer` of the model and study chapters (and its
:class:`rotorlab.figures.widgets.ModalExplorer` and
:class:`rotorlab.figures.explorers_study.StudyExplorer`). It sits below both so that neither
imports the other.

Examples
--------
>>> speed = slider(widgets.FloatSlider, "speed (rad/s)", value=1.0, min=0.0, max=2.0)
>>> speed.continuous_update               # an explorer recomputes on release
False
"""
from __future__ import annotations

import ipywidgets as widgets

from .. import _checks

#: Style and width shared by every explorer's controls.
CONTROL_STYLE = {"description_width": "initial"}
CONTROL_LAYOUT = widgets.Layout(width="360px")


def slider(kind, description, **kw):
    """An explorer control of ipywidgets class ``kind``: shared style and width, updated on release."""
    return kind(description=description, style=CONTROL_STYLE, layout=CONTROL_LAYOUT, continuous_update=False, **kw)


class ControlPanel:
    """Named controls and one :meth:`redraw`: what every explorer shares.

    Setting a control's ``value`` redraws; :meth:`update` sets several at once, each
    checked against its slider's range, and redraws once. Used by :class:`rotorlab.figures.widgets.Explorer`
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
