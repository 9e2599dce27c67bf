"""Accessibility of the book's figures (issue 21 section 4): colour, marker shapes, alt text.

* The motion kinds' colours stay apart for readers with red-green colour blindness: each colour is
  passed through the Machado, Oliveira & Fernandes (2009) simulation of protanopia and deuteranopia
  (severity 1) and every pair of kinds must then differ by at least :data:`MIN_DELTA_E` (CIE76,
  in CIELAB under D65). The old matplotlib ``tab10`` colours fail the same check.
* The kinds differ by marker shape as well as colour, in the matplotlib figures and the explorers.
* Every ``{glue:figure}`` and ``{figure}`` of the notebooks has an ``:alt:`` text.

The browser side (axe-core on every built page, keyboard, print) is ``browser_tests/test_a11y_browser.py``.
"""
from __future__ import annotations

import itertools
import json
import re
from pathlib import Path

import numpy as np
import pytest
from matplotlib.colors import to_rgb

from rotorlab.classify import KINDS

BOOK = Path(__file__).resolve().parents[1] / "book"

#: Machado et al. (2009), Table 1, severity 1.0: linear-RGB matrices of the dichromat's view.
MACHADO = {
    "protanopia": np.array([[0.152286, 1.052583, -0.204868],
                            [0.114503, 0.786281, 0.099216],
                            [-0.003882, -0.048116, 1.051998]]),
    "deuteranopia": np.array([[0.367322, 0.860646, -0.227968],
                              [0.280085, 0.672501, 0.047413],
                              [-0.011820, 0.042940, 0.968881]]),
}
#: Smallest CIE76 distance between two kinds' colours, for normal vision and after each simulation.
#: (About 2.3 is a just-noticeable difference; 15 keeps small markers apart.)
MIN_DELTA_E = 15.0


def _linear(rgb):
    rgb = np.asarray(rgb, dtype=float)
    return np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)


def _lab(linear_rgb):
    """CIELAB (D65 white) of a linear-RGB colour (sRGB primaries)."""
    xyz = np.array([[0.4124564, 0.3575761, 0.1804375],
                    [0.2126729, 0.7151522, 0.0721750],
                    [0.0193339, 0.1191920, 0.9503041]]) @ np.clip(linear_rgb, 0.0, 1.0)
    t = xyz / np.array([0.95047, 1.0, 1.08883])
    d = 6 / 29
    f = np.where(t > d ** 3, np.cbrt(t), t / (3 * d * d) + 4 / 29)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def simulated_lab(color, deficiency=None):
    """The CIELAB colour that a reader with ``deficiency`` (a key of :data:`MACHADO`, or None) sees."""
    lin = _linear(to_rgb(color))
    if deficiency is not None:
        lin = MACHADO[deficiency] @ lin
    return _lab(lin)


def closest_pair(colors: dict, deficiency=None):
    """The smallest CIE76 distance between two of ``colors`` as seen with ``deficiency``, and the pair."""
    lab = {k: simulated_lab(c, deficiency) for k, c in colors.items()}
    return min((float(np.linalg.norm(lab[a] - lab[b])), a, b) for a, b in itertools.combinations(lab, 2))


def test_the_simulation_keeps_greys_and_merges_red_with_green():
    # white and black are L* = 100 and 0 with a* = b* = 0; a dichromat sees every grey unchanged
    assert np.allclose(simulated_lab("white"), [100, 0, 0], atol=0.05)
    assert np.allclose(simulated_lab("black"), [0, 0, 0], atol=1e-9)
    for deficiency in MACHADO:
        for grey in ("white", "0.25", "0.5", "0.75"):
            assert np.allclose(simulated_lab(grey, deficiency), simulated_lab(grey), atol=0.3)
    # the confusion a deuteranope is named for: a red and a green of like lightness come close,
    # while blue against yellow, the axis the dichromat keeps, stays far apart
    red, green = "#c0392b", "#6f8f00"
    assert np.linalg.norm(simulated_lab(red) - simulated_lab(green)) > 50
    assert np.linalg.norm(simulated_lab(red, "deuteranopia") - simulated_lab(green, "deuteranopia")) < MIN_DELTA_E
    assert np.linalg.norm(simulated_lab("#0072B2", "deuteranopia") - simulated_lab("#F0E442", "deuteranopia")) > 60


@pytest.mark.parametrize("deficiency", [None, *MACHADO])
def test_motion_kind_colours_stay_apart_with_colour_blindness(deficiency):
    from rotorlab.figures.plotting_nonlinear import KIND_COLORS

    assert set(KIND_COLORS) == set(KINDS)
    distance, a, b = closest_pair(KIND_COLORS, deficiency)
    assert distance >= MIN_DELTA_E, f"{a} and {b} differ by only {distance:.1f} (CIE76) with {deficiency}"


def test_the_old_tab10_kind_colours_fail_the_same_check():
    """The check can fail: matplotlib's default colours, which the kinds had, merge for a protanope."""
    old = {"periodic": "tab:blue", "quasi-periodic": "tab:orange", "vc-quasi-periodic": "tab:green",
           "chaotic": "tab:red", "indeterminate": "0.5", "unsettled": "tab:purple"}
    worst = min(closest_pair(old, d)[0] for d in MACHADO)
    assert worst < MIN_DELTA_E / 2


def test_kinds_differ_by_marker_shape_in_figures_and_explorers():
    from matplotlib.markers import MarkerStyle
    from bokeh.core.enums import MarkerType

    from rotorlab.figures.explorers_states import KIND_COLORS as BOKEH_COLORS, KIND_MARKERS as BOKEH_MARKERS
    from rotorlab.figures.plotting_nonlinear import KIND_COLORS, KIND_MARKERS, KIND_MARKERS_BOKEH

    for markers in (KIND_MARKERS, KIND_MARKERS_BOKEH, BOKEH_MARKERS):
        assert set(markers) == set(KINDS)
        assert len(set(markers.values())) == len(KINDS), f"two kinds share a marker: {markers}"
    for marker in KIND_MARKERS.values():           # a filled shape, not a point or a pixel
        assert MarkerStyle(marker).is_filled() and marker not in (".", ","), marker
    assert all(m in MarkerType for m in BOKEH_MARKERS.values())
    # the explorers draw with the figures' colours
    assert all(to_rgb(BOKEH_COLORS[k]) == pytest.approx(to_rgb(KIND_COLORS[k])) for k in KINDS)


def test_a_bifurcation_diagram_marks_each_kind_by_its_shape():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rotorlab.classify import MotionClass
    from rotorlab.figures.plotting_nonlinear import KIND_COLORS, KIND_MARKERS, plot_bifurcation

    class Fake:                                    # the fields plot_bifurcation reads
        parameter, down = "speed", None
        values = np.array([1.0, 2.0, 3.0])
        points = {"disc1": {"x": np.arange(6.0).reshape(3, 2) * 1e-6}}
        motions = {"disc1": [MotionClass(kind=k, n_samples=16) for k in ("periodic", "chaotic", "periodic")]}

    ax = plot_bifurcation(Fake(), "disc1", "x")
    drawn = {line.get_label(): (line.get_marker(), line.get_color()) for line in ax.get_lines()}
    assert drawn == {k: (KIND_MARKERS[k], KIND_COLORS[k]) for k in ("periodic", "chaotic")}
    plt.close(ax.figure)


# ------------------------------------------------------------------------------------------ alt text
_FIGURE = re.compile(r"^(?P<fence>`{3,}|:{3,})\{(?P<kind>glue:figure|figure)\}[^\n]*\n(?P<body>.*?)^(?P=fence)\s*$",
                     re.M | re.S)


def figures_without_alt(notebook: Path):
    """The ``{glue:figure}`` and ``{figure}`` directives of a notebook's Markdown cells that lack ``:alt:``."""
    cells = json.loads(notebook.read_text(encoding="utf-8"))["cells"]
    missing = []
    for cell in cells:
        if cell["cell_type"] != "markdown":
            continue
        text = "".join(cell["source"])
        for m in _FIGURE.finditer(text):
            options = [line.strip() for line in m.group("body").splitlines()]
            if not any(re.match(r":alt:\s*\S", line) for line in options):
                head = text[m.start():].splitlines()[0]
                missing.append(head)
    return missing


def test_the_alt_text_check_reads_directives():
    import tempfile

    cell = {"cell_type": "markdown", "metadata": {}, "source": [
        "```{glue:figure} a\n:name: fig-a\n\nCaption.\n```\n\n",
        "````{figure} b.png\n:alt: A drawing of b.\n:name: fig-b\n\nCaption.\n````\n",
        ":::{glue:figure} c\n:alt:\n:::\n"]}
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "x.ipynb"
        path.write_text(json.dumps({"cells": [cell]}))
        assert figures_without_alt(path) == ["```{glue:figure} a", ":::{glue:figure} c"]


def test_every_figure_of_the_book_has_alt_text():
    missing = {nb.stem: figures_without_alt(nb) for nb in sorted(BOOK.glob("*.ipynb"))}
    missing = {k: v for k, v in missing.items() if v}
    assert not missing, "figures without :alt: per notebook: " + json.dumps(
        {k: len(v) for k, v in missing.items()})
