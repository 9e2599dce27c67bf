"""The book's explorers, driven as a reader drives them: set a slider, read the figure.

Oracles: the figure must show what rotorlab's modal analysis gives for the slider
values (computed here independently of the explorer), the Campbell curves must
move with the support stiffness and stay put when only the speed moves, and a
stiffer support must raise the first natural frequency (Rayleigh's quotient: K
grows, M does not).
"""
import base64

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.figures.widgets import ModalExplorer

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def explorer():
    return ModalExplorer(support_stiffness=2.5e6, speed=200.0, n_speeds=6)


def _campbell_ydata(ex):
    """The Campbell curves, without the marks of the current speed."""
    return [np.array(line.get_ydata(), dtype=float) for line in ex.ax_campbell.lines
            if line is not ex.markers and line is not ex.speed_line]


def _shape_ydata(ex):
    return [np.array(line.get_ydata(), dtype=float) for ax in ex.ax_shapes for line in ax.lines]


def test_initial_figure_shows_the_modes_of_the_slider_values(explorer):
    expected = rl.modal(rl.paper_rotor("table1", support_stiffness=2.5e6), 200.0,
                        n_modes=explorer.n_modes).frequencies_hz
    np.testing.assert_allclose(explorer.markers.get_ydata(), expected, rtol=1e-9)
    np.testing.assert_allclose(explorer.markers.get_xdata(), 200.0)
    assert explorer.png().startswith(PNG_SIGNATURE)


def test_support_stiffness_slider_redraws_campbell_and_shapes(explorer):
    explorer.update(support_stiffness=2.5e6, speed=200.0)
    campbell_before, shapes_before, png_before = (_campbell_ydata(explorer), _shape_ydata(explorer),
                                                  explorer.png())
    f1_before = explorer.markers.get_ydata()[0]

    explorer.controls["support_stiffness"].value = 2.5e7

    campbell_after = _campbell_ydata(explorer)
    assert len(campbell_after) == len(campbell_before)
    assert any(not np.allclose(a, b, equal_nan=True) for a, b in zip(campbell_before, campbell_after))
    assert any(not np.allclose(a, b, equal_nan=True) for a, b in zip(shapes_before, _shape_ydata(explorer)))
    assert explorer.png() != png_before
    expected = rl.modal(rl.paper_rotor("table1", support_stiffness=2.5e7), 200.0,
                        n_modes=explorer.n_modes).frequencies_hz
    np.testing.assert_allclose(explorer.markers.get_ydata(), expected, rtol=1e-9)
    assert explorer.markers.get_ydata()[0] > f1_before


def test_speed_slider_moves_the_marker_but_not_the_campbell_curves(explorer):
    explorer.update(support_stiffness=2.5e6, speed=200.0)
    campbell_before, shapes_before = _campbell_ydata(explorer), _shape_ydata(explorer)

    explorer.controls["speed"].value = 1500.0

    np.testing.assert_allclose(explorer.speed_line.get_xdata(), 1500.0)
    for a, b in zip(campbell_before, _campbell_ydata(explorer)):
        np.testing.assert_array_equal(a, b)
    assert any(not np.allclose(a, b) for a, b in zip(shapes_before, _shape_ydata(explorer)))
    expected = rl.modal(rl.paper_rotor("table1", support_stiffness=2.5e6), 1500.0,
                        n_modes=explorer.n_modes).frequencies_hz
    np.testing.assert_allclose(explorer.markers.get_ydata(), expected, rtol=1e-9)


def test_mode_shapes_drawn_at_their_peak_deflection(explorer):
    """Each x-z curve reaches the normalised peak |x| of its mode (not a zero crossing)."""
    explorer.update(support_stiffness=2.5e6, speed=200.0)
    rotor, modes = explorer.rotor, explorer.modes
    ix = [rotor.dofs.index(f"node{i}", "x") for i in range(1, rotor.n_nodes + 1)]
    for k, ax in enumerate(explorer.ax_shapes):
        x_curve = np.array(ax.lines[0].get_ydata(), dtype=float)
        peak = np.max(np.abs(modes.shapes[ix, k]))
        assert np.max(np.abs(x_curve)) >= 0.999 * peak


def test_mimebundle_offers_the_live_widget_and_the_static_png(explorer):
    bundle = explorer._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert base64.b64decode(bundle["image/png"]) == explorer.png()
    assert bundle["image/png"] in bundle["text/html"]
    assert "make lab" in bundle["text/html"]


def test_update_rejects_values_outside_the_slider_range(explorer):
    with pytest.raises(ValueError, match="speed"):
        explorer.update(speed=-1.0)
    with pytest.raises(ValueError, match="support_stiffness"):
        explorer.update(support_stiffness=1e12)
    with pytest.raises(ValueError, match="control name"):
        explorer.update(clearance=1e-5)


def test_constructor_validates_its_arguments():
    with pytest.raises(ValueError, match="support_stiffness"):
        ModalExplorer(support_stiffness=10.0)
    with pytest.raises(ValueError, match="n_speeds"):
        ModalExplorer(n_speeds=1)


def test_mode_shape_axes_are_symmetric_and_the_same_for_every_mode(explorer):
    # a rigid bounce (all nodes in phase, one sign) must not fill the axis like a bending mode:
    # every shape panel has the same symmetric range, and the normalised shapes stay inside it
    explorer.update(support_stiffness=1e6, speed=0.0)
    limits = {ax.get_ylim() for ax in explorer.ax_shapes}
    assert limits == {(-1.15, 1.15)}
    assert all(np.max(np.abs(y)) <= 1.15 for y in _shape_ydata(explorer))
    # the web explorer's shape panels share that range
    from rotorlab.figures.explorers_states import SPECS

    spec = SPECS["modal"]()
    assert {p.y_range for p in spec.panels if p.name.startswith("shape")} == {(-1.15, 1.15)}
