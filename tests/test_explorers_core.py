"""The core chapters' explorers: moving a slider recomputes with rotorlab and changes the figure."""
import numpy as np
import pytest

from rotorlab.figures.explorers_core import (DirectionalExplorer, InternalDampingExplorer, RigidRotorExplorer,
                                             RunupExplorer)


def test_rigid_rotor_explorer_loses_the_conical_forward_critical_above_unit_inertia_ratio():
    ex = RigidRotorExplorer()
    assert len(ex.rotor.critical_speeds("forward")) == 2
    before = ex.png()
    ex.update(inertia_ratio=1.4)
    assert len(ex.rotor.critical_speeds("forward")) == 1
    assert len(ex.critical_markers.get_xdata()) == 1
    assert ex.png() != before
    with pytest.raises(ValueError, match="inertia_ratio"):
        ex.update(inertia_ratio=3.0)


def test_internal_damping_explorer_run_grows_above_the_threshold():
    ex = InternalDampingExplorer(rotating_damping=100.0, speed_ratio=0.8)
    r = ex.radius_line.get_ydata()
    assert r[-1] < r[0]
    ex.update(speed_ratio=1.6)                      # threshold 1 + c_n/c_r = 1.63 at c_r = 100
    ex.update(rotating_damping=300.0)               # threshold 1.21: now unstable
    r = ex.radius_line.get_ydata()
    assert r[-1] > r[0]
    assert ex.rotor.stability_threshold() < 1.6 * ex.rotor.natural_frequencies()[0]


def test_runup_explorer_peak_falls_with_acceleration():
    ex = RunupExplorer(acceleration=100.0)
    slow = ex.peak
    ex.update(acceleration=3000.0)
    fast = ex.peak
    wn = 587.168
    assert fast.amplitude < slow.amplitude and fast.speed > slow.speed > wn
    assert not np.array_equal(ex.runup_line.get_xdata()[:10], [])


def test_directional_explorer_backward_between_the_criticals():
    ex = DirectionalExplorer(stiffness_ratio=1.5, speed=200.0)
    assert ex.spectrum.whirl(1.0) == "forward"
    wx, wy = ex.rotor.critical_speeds()
    ex.update(speed=round((wx + wy) / 2))
    assert ex.spectrum.whirl(1.0) == "backward" == ex.rotor.whirl(ex.values()["speed"])
    ex.update(stiffness_ratio=1.0, speed=300.0)
    assert ex.backward_radius < 1e-3 * ex.forward_radius       # isotropic: a forward circle
