"""Amplification factor by the half-power method against the single-mode closed form; separation margins."""
import numpy as np
import pytest

import rotorlab as rl
from rotorlab.design_margins import (amplification_factor, half_power_band, required_separation_margin,
                                     separation_check, separation_margin)


def sdof(r, zeta):
    return 1.0 / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)


@pytest.mark.parametrize("zeta", [0.01, 0.02, 0.05, 0.1, 0.2])
def test_half_power_against_the_single_mode_closed_form(zeta):
    r = np.linspace(0.3, 1.7, 40001)
    band = half_power_band(r, sdof(r, zeta))
    # exact: peak at sqrt(1 - 2 zeta^2), half-power points r^2 = 1 - 2 zeta^2 -+ 2 zeta sqrt(1 - zeta^2)
    root = 2 * zeta * np.sqrt(1 - zeta**2)
    r1, r2 = np.sqrt(1 - 2 * zeta**2 - root), np.sqrt(1 - 2 * zeta**2 + root)
    assert band.lower == pytest.approx(r1, rel=1e-6) and band.upper == pytest.approx(r2, rel=1e-6)
    af_exact = np.sqrt(1 - 2 * zeta**2) / (r2 - r1)
    assert band.amplification_factor == pytest.approx(af_exact, rel=1e-4)
    # first order: AF = 1 / (2 zeta), the error of second order in zeta (about 2 zeta^2)
    assert abs(band.amplification_factor * 2 * zeta - 1) < 3 * zeta**2


def test_peak_choice_and_coarse_grid():
    r = np.linspace(0.3, 3.5, 3201)
    two = sdof(r, 0.05) + 0.5 * sdof(r / 2.5, 0.02)
    assert half_power_band(r, two, near=1.0).peak == pytest.approx(1.0, abs=0.01)
    assert half_power_band(r, two, near=2.5).peak == pytest.approx(2.5, abs=0.01)
    coarse = np.linspace(0.5, 1.5, 201)          # linear interpolation, a coarse grid: still within 1 %
    root = 2 * 0.05 * np.sqrt(1 - 0.05**2)
    exact = np.sqrt(1 - 2 * 0.05**2) / (np.sqrt(1 - 2 * 0.05**2 + root) - np.sqrt(1 - 2 * 0.05**2 - root))
    assert amplification_factor(coarse, sdof(coarse, 0.05)) == pytest.approx(exact, rel=0.01)


def test_bad_input():
    with pytest.raises(ValueError, match="both sides"):
        half_power_band([0.9, 1.0, 1.1], [0.9, 1.0, 0.95])
    with pytest.raises(ValueError, match="ascending"):
        half_power_band([1.0, 3.0, 2.0], [0.1, 1.0, 0.1])
    with pytest.raises(ValueError, match="af"):
        required_separation_margin(-1.0)
    with pytest.raises(ValueError, match="operating_range"):
        separation_margin(100.0, (200.0, 100.0))


def test_required_margin():
    assert required_separation_margin(2.4) == 0.0
    assert required_separation_margin(2.5) == pytest.approx(0.0, abs=1e-12)      # continuous at 2.5
    af = np.linspace(2.5, 100, 500)
    below = [required_separation_margin(a) for a in af]
    above = [required_separation_margin(a, side="above") for a in af]
    assert np.all(np.diff(below) >= 0) and max(below) == 16.0 and max(above) == 26.0
    assert np.allclose(np.minimum(np.array(below) + 10, 26.0), above)


def test_separation_margin():
    assert separation_margin(500.0, (1000.0, 2000.0)) == pytest.approx(50.0)
    assert separation_margin(3000.0, (1000.0, 2000.0)) == pytest.approx(50.0)
    assert separation_margin(1500.0, (1000.0, 2000.0)) == pytest.approx(-25.0)
    assert not separation_check(1500.0, 2.0, (1000.0, 2000.0)).required


def test_paper_rotor_peak_is_at_its_critical_speed():
    """The half-power peak of the paper's linear rotor sits at its first forward critical speed."""
    rotor = rl.paper_rotor("table1")
    fw = [c for c in rl.critical_speeds(rotor, (50.0, 800.0), n_modes=4) if c["whirl"] == "FW"][0]["speed"]
    speeds = np.linspace(150.0, 500.0, 1401)
    resp = rl.unbalance_response(rotor, speeds, eccentricity=1e-5)
    band = half_power_band(speeds, resp.major_axis("disc1"), near=fw)
    assert band.peak == pytest.approx(fw, rel=0.01)
    # the equivalent damping ratio is the mode's own at the critical speed (lightly damped: ~5 %)
    m = rl.modal(rotor, fw, n_modes=4)
    k = int(np.argmin(np.abs(m.frequencies_hz * 2 * np.pi - fw)))
    assert band.damping_ratio == pytest.approx(m.damping_ratios[k], rel=0.15)
