"""The design explorers: moving a slider recomputes the model and redraws (read back from the artists)."""
import numpy as np
import pytest

from rotorlab.figures.explorers_design import BalancingExplorer, FluidFilmExplorer, MarginExplorer


def test_fluid_film_explorer_onset_moves_with_the_oil():
    ex = FluidFilmExplorer(n_speeds=25)
    thin = ex.onset
    assert thin is not None and np.all(ex.whirl_ratio[ex.growth > 0] < 0.55)
    ex.update(radial_clearance=1e-4)     # a looser bearing: a softer film, an earlier onset
    assert ex.onset is not None and ex.onset < thin
    ex.update(speed=600.0)
    assert ex.values()["speed"] == 600.0 and len(ex.png()) > 1000
    with pytest.raises(ValueError, match="speed"):
        ex.update(speed=5000.0)


def test_margin_explorer_damping_lowers_the_amplification():
    ex = MarginExplorer(n_speeds=300)
    af = ex.band.amplification_factor
    ex.update(support_damping=4000.0)
    assert ex.band.amplification_factor < af
    ex.update(minimum_speed=600.0, maximum_speed=1400.0)
    assert ex.check.side == "below" and ex.check.margin > 0
    assert np.allclose(ex.response_line.get_xdata(), ex.speeds)


def test_balancing_explorer_cancels_at_the_balancing_speed():
    ex = BalancingExplorer(n_speeds=121)
    k = int(np.argmin(np.abs(ex.speeds - 400.0)))
    assert ex.after[k] < 1e-9 * ex.before[k]
    ex.update(planes=1, balancing_speed=700.0)
    k = int(np.argmin(np.abs(ex.speeds - 700.0)))
    assert ex.after[k] < 1e-9 * ex.before[k]
    assert ex.after.max() > 1e-3 * ex.before.max()      # one plane leaves vibration elsewhere
