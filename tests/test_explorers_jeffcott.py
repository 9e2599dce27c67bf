"""The Jeffcott explorer, driven as a reader drives it: the panels are the model's response."""
import numpy as np
import pytest

import rotorlab as rl
from rotorlab.figures.explorers_jeffcott import UM, JeffcottExplorer
from rotorlab.jeffcott import paper_jeffcott


@pytest.fixture(scope="module")
def explorer():
    return JeffcottExplorer(speed=500.0, clearance=5e-6, revolutions=200, discard=150)


def test_panels_show_the_simulated_response(explorer):
    ex = explorer
    ex.update(speed=500.0, clearance=5e-6, damping_ratio=0.02, cage="frozen")
    resp = rl.simulate(paper_jeffcott(clearance=5e-6), 500.0, revolutions=200, discard=150, cage="frozen")
    np.testing.assert_allclose(ex.section_points.get_xdata(), resp.poincare("disc")[:, 0] * UM, rtol=1e-12)
    x, y = ex.orbit_line.get_data()
    assert np.max(np.abs(x - resp.displacement("disc", "x")[-len(x):] * UM)) < 1e-9
    assert ex.motion.label == "period-1"
    # period-1: the Poincare points collapse onto one point (spread below a nanometre)
    assert np.ptp(ex.section_points.get_xdata()) < 1e-3


def test_frozen_cage_spectrum_has_only_rotation_orders(explorer):
    ex = explorer
    ex.update(cage="frozen", speed=500.0)
    order, amp = ex.spectrum_line.get_data()
    assert order[np.argmax(amp * (order > 0.5))] == pytest.approx(1.0)


def test_running_cage_shows_the_vc_line(explorer):
    ex = explorer
    ex.update(cage="running", speed=800.0, clearance=0.0)
    order, amp = ex.spectrum_line.get_data()
    vc = ex.rotor.bearing.vc_ratio()
    near_vc = np.abs(order - vc) < 0.05
    away = (np.abs(order - vc) > 0.2) & (np.abs(order - 1) > 0.2) & (order > 0.5)
    assert amp[near_vc].max() > 20 * np.median(amp[away])        # a line at N_b R_i / (R_i + R_o)


def test_more_damping_shrinks_the_resonant_orbit(explorer):
    ex = explorer
    ex.update(cage="frozen", clearance=0.0, speed=520.0, damping_ratio=0.01)
    small_damping = rl.orbit(ex.response, "disc").radius
    ex.update(damping_ratio=0.2)
    assert rl.orbit(ex.response, "disc").radius < small_damping


def test_out_of_range_slider_value_is_a_value_error(explorer):
    with pytest.raises(ValueError, match="clearance"):
        explorer.update(clearance=1.0)
    with pytest.raises(ValueError, match="speed"):
        JeffcottExplorer(speed=10.0)
