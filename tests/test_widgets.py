"""The modal chapter's explorer, driven as a reader drives it: set a slider, read the figure's data.

Oracles: the figure must show what rotorlab's modal analysis gives for the slider
values (computed here independently of the explorer), the Campbell curves must
move with the support stiffness and stay put when only the speed moves, and a
stiffer support must raise the first natural frequency (Rayleigh's quotient: K
grows, M does not). The explorer is the live Bokeh explorer of ``modal_state``: its figure's
data sources are what the browser draws.
"""
import numpy as np
import pytest

import rotorlab as rl
from rotorlab.figures.widgets import ModalExplorer


@pytest.fixture(scope="module")
def explorer():
    return ModalExplorer(support_stiffness=2.5e6, speed=200.0, n_speeds=6)


def _drawn(ex, name, column="y"):
    """The data of source ``name`` as the figure holds it (float32, what the browser gets)."""
    return np.asarray(ex.sources[name].data[column], dtype=float)


def _campbell(ex):
    return [_drawn(ex, "campbell_fw"), _drawn(ex, "campbell_bw")]


def _shapes(ex):
    return [_drawn(ex, f"shape{k}", c) for k in range(4) for c in ("x", "y")]


def _modes(support_stiffness, speed, n_modes=6):
    return rl.modal(rl.paper_rotor("table1", support_stiffness=support_stiffness), speed, n_modes=n_modes)


def test_initial_figure_shows_the_modes_of_the_slider_values(explorer):
    expected = _modes(2.5e6, 200.0).frequencies_hz
    np.testing.assert_allclose(explorer.frequencies_hz, expected, rtol=1e-9)
    np.testing.assert_allclose(_drawn(explorer, "markers"), expected, rtol=1e-6)      # float32 in the figure
    np.testing.assert_allclose(_drawn(explorer, "markers", "x"), 200.0)


def test_support_stiffness_slider_redraws_campbell_and_shapes(explorer):
    explorer.update(support_stiffness=2.5e6, speed=200.0)
    campbell_before, shapes_before = _campbell(explorer), _shapes(explorer)
    f1_before = explorer.frequencies_hz[0]

    explorer.controls["support_stiffness"].value = 2.5e7

    campbell_after = _campbell(explorer)
    assert any(not np.allclose(a, b, equal_nan=True) for a, b in zip(campbell_before, campbell_after))
    assert any(not np.allclose(a, b) for a, b in zip(shapes_before, _shapes(explorer)))
    np.testing.assert_allclose(explorer.frequencies_hz, _modes(2.5e7, 200.0).frequencies_hz, rtol=1e-9)
    assert explorer.frequencies_hz[0] > f1_before
    # the Campbell curves at speed 0 are the natural frequencies at rest of the new supports
    x, fw, bw = _drawn(explorer, "campbell_fw", "x"), _drawn(explorer, "campbell_fw"), _drawn(explorer, "campbell_bw")
    at_rest = np.where(np.isnan(fw), bw, fw)[x == 0.0]
    np.testing.assert_allclose(np.sort(at_rest), np.sort(_modes(2.5e7, 0.0).frequencies_hz), rtol=1e-6)


def test_speed_slider_moves_the_marker_but_not_the_campbell_curves(explorer):
    explorer.update(support_stiffness=2.5e6, speed=200.0)
    campbell_before, shapes_before = _campbell(explorer), _shapes(explorer)

    explorer.controls["speed"].value = 1500.0

    np.testing.assert_allclose(_drawn(explorer, "speed_line", "x"), 1500.0)
    for a, b in zip(campbell_before, _campbell(explorer)):
        np.testing.assert_array_equal(a, b)
    assert any(not np.allclose(a, b) for a, b in zip(shapes_before, _shapes(explorer)))
    np.testing.assert_allclose(explorer.frequencies_hz, _modes(2.5e6, 1500.0).frequencies_hz, rtol=1e-9)


def test_mode_shapes_drawn_at_their_peak_deflection(explorer):
    """Each x-z curve reaches the peak |x| of its mode at the nodes (not a zero crossing)."""
    explorer.update(support_stiffness=2.5e6, speed=200.0)
    rotor = rl.paper_rotor("table1", support_stiffness=2.5e6)
    modes = _modes(2.5e6, 200.0)
    ix = [rotor.dofs.index(f"node{i}", "x") for i in range(1, rotor.n_nodes + 1)]
    for k in range(4):
        peak = np.max(np.abs(modes.shapes[ix, k]))
        assert np.max(np.abs(_drawn(explorer, f"shape{k}", "x"))) >= 0.999 * peak


def test_mimebundle_offers_the_live_widget(explorer):
    bundle = explorer._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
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
    with pytest.raises(ValueError, match="speed"):
        ModalExplorer(speed=3000.0)


def test_mode_shape_axes_are_symmetric_and_the_same_for_every_mode(explorer):
    # a rigid bounce (all nodes in phase, one sign) must not fill the axis like a bending mode:
    # every shape panel has the same symmetric range, and the normalised shapes stay inside it
    explorer.update(support_stiffness=1e6, speed=0.0)
    limits = {(f.y_range.start, f.y_range.end) for name, f in explorer.figures.items() if name.startswith("shape")}
    assert limits == {(-1.15, 1.15)}
    assert all(np.max(np.abs(y)) <= 1.15 for y in _shapes(explorer))
