"""The model chapters' explorers, driven as a reader drives them: set a slider, read the figure.

Oracles:

* bearing: the bars are the Hertz law of each ball computed here from the geometry; their
  resultant is the bearing force of :class:`rotorlab.BallBearing`; the force is linear in
  the contact stiffness; a larger clearance lowers the force at every displacement; an
  offset inside the clearance loads no ball; the curves agree with ``BallBearing.force``
  and ``tangent_stiffness`` point by point.
* maneuver: the deflected lines are :func:`rotorlab.static_equilibrium` computed here
  independently; ``H > 0`` moves the shaft and the orbit towards ``-x``; a larger yaw rate
  changes the vertical line (gyroscopic moment) but, at the same ``H``, hardly the horizontal one.
* Newmark: the error line is ``|u - cos(omega t)|``; halving the step divides the error by
  four (second order); ``gamma = 1/2`` keeps the amplitude, ``gamma > 1/2`` loses it; a
  conditionally stable ``beta`` blows up below its critical step.
"""
import numpy as np
import pytest

import rotorlab as rl
from rotorlab.bearing import BallBearing
from rotorlab.equilibrium import static_equilibrium
from rotorlab.figures.explorers_model import BearingExplorer, LevelTurnExplorer, NewmarkExplorer, ball_loads

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


# ------------------------------------------------------------------ bearing
@pytest.fixture(scope="module")
def bearing_explorer():
    return BearingExplorer()


def _bar_heights(ex):
    return np.array([bar.get_height() for bar in ex.bars])


def test_bars_are_the_hertz_loads_of_each_ball(bearing_explorer):
    ex = bearing_explorer
    ex.update(clearance=2e-5, n_balls=12, contact_stiffness=2e9, offset=5e-5, cage_angle_deg=10.0)
    theta = np.radians(10.0) + 2 * np.pi * np.arange(12) / 12
    delta = -5e-5 * np.sin(theta) - 2e-5                        # shaft pushed down by 50 um
    expected = 2e9 * np.clip(delta, 0, None) ** 1.5
    np.testing.assert_allclose(_bar_heights(ex), expected, rtol=1e-12, atol=1e-12)
    # their resultant is the force of the public BallBearing
    resultant = -np.array([np.sum(expected * np.cos(theta)), np.sum(expected * np.sin(theta))])
    np.testing.assert_allclose(ex.force, resultant, rtol=1e-12, atol=1e-9)
    assert ex.force[1] > 0                                       # pushed down, pushes up
    assert ex.png().startswith(PNG_SIGNATURE)


def test_ball_number_slider_changes_the_number_of_bars(bearing_explorer):
    ex = bearing_explorer
    ex.update(n_balls=9)
    assert len(ex.bars) == 9
    ex.controls["n_balls"].value = 20
    assert len(ex.bars) == 20
    assert ex.bearing.n_balls == 20


def test_force_is_linear_in_the_contact_stiffness(bearing_explorer):
    ex = bearing_explorer
    ex.update(clearance=5e-5, n_balls=9, contact_stiffness=1e9, offset=8e-5, cage_angle_deg=0.0)
    loads, force_curve = _bar_heights(ex), np.array(ex.force_line.get_ydata())
    ex.update(contact_stiffness=4e9)
    np.testing.assert_allclose(_bar_heights(ex), 4 * loads, rtol=1e-12)
    np.testing.assert_allclose(ex.force_line.get_ydata(), 4 * force_curve, rtol=1e-12, atol=1e-12)


def test_larger_clearance_lowers_the_force_curve(bearing_explorer):
    ex = bearing_explorer
    ex.update(clearance=2e-5, n_balls=9, contact_stiffness=5e9, offset=6e-5, cage_angle_deg=0.0)
    tight = np.array(ex.force_line.get_ydata())
    ex.controls["clearance"].value = 6e-5
    loose = np.array(ex.force_line.get_ydata())
    assert np.all(loose <= tight + 1e-12)
    assert np.any(loose < tight - 1.0)
    # inside the clearance no ball is loaded and the force vanishes
    d = ex.displacements
    assert np.all(loose[d < 6e-5] == 0.0)
    assert np.all(_bar_heights(ex) == 0.0) and np.all(ex.force == 0.0)


def test_offset_slider_loads_the_balls_more(bearing_explorer):
    ex = bearing_explorer
    ex.update(clearance=5e-5, n_balls=9, contact_stiffness=5e9, offset=6e-5, cage_angle_deg=0.0)
    light = ex.force[1]
    ex.controls["offset"].value = 1e-4
    assert ex.force[1] > light > 0
    np.testing.assert_allclose(ex.force_marker.get_xdata(), [100.0])      # the dot at the offset, um
    np.testing.assert_allclose(ex.force_marker.get_ydata(), [ex.force[1]])


def test_curves_match_the_public_bearing_point_by_point(bearing_explorer):
    ex = bearing_explorer
    ex.update(clearance=3e-5, n_balls=7, contact_stiffness=3e9, offset=5e-5, cage_angle_deg=25.0)
    b = BallBearing(1, "ring1", 7, 3e9, 3e-5, 0.0201, 0.0439)
    cage = np.radians(25.0)
    d = ex.displacements[::10]
    force = [b.force(0.0, -s, cage_angle=cage)[1] for s in d]
    stiffness = [b.tangent_stiffness(0.0, -s, cage_angle=cage)[1, 1] for s in d]
    np.testing.assert_allclose(np.asarray(ex.force_line.get_ydata())[::10], force, rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(np.asarray(ex.stiffness_line.get_ydata())[::10], stiffness, rtol=1e-10, atol=1e-3)


def test_ball_loads_helper_matches_the_force():
    b = BallBearing(1, "ring1", 9, 5e9, 5e-5, 0.0201, 0.0439)
    theta, Q = ball_loads(b, 2e-5, -6e-5, 0.3)
    F = -np.array([np.sum(Q * np.cos(theta)), np.sum(Q * np.sin(theta))])
    np.testing.assert_allclose(F, b.force(2e-5, -6e-5, cage_angle=0.3), rtol=1e-12)


def test_bearing_explorer_rejects_out_of_range_values(bearing_explorer):
    with pytest.raises(ValueError, match="clearance"):
        bearing_explorer.update(clearance=-1e-6)
    with pytest.raises(ValueError, match="n_balls"):
        BearingExplorer(n_balls=3)


# ----------------------------------------------------------------- maneuver
@pytest.fixture(scope="module")
def maneuver_explorer():
    # a short run keeps the test fast; the book uses 200 revolutions
    return LevelTurnExplorer(H=0.0, yaw_rate=0.05, speed=1500.0, revolutions=12, discard=6)


def test_lines_are_the_static_equilibrium(maneuver_explorer):
    ex = maneuver_explorer
    ex.update(H=1.0, yaw_rate=0.05)
    eq = static_equilibrium(rl.paper_rotor("table3"), H=1.0, speed=1500.0, yaw_rate=0.05)
    nodes = [f"node{i}" for i in range(1, 7)]
    np.testing.assert_allclose(ex.x_line.get_ydata(), [eq.displacement(n, "x") * 1e6 for n in nodes], rtol=1e-9)
    np.testing.assert_allclose(ex.y_line.get_ydata(), [eq.displacement(n, "y") * 1e6 for n in nodes], rtol=1e-9)
    np.testing.assert_allclose(ex.x_line.get_xdata(), [0.0, 0.1, 0.3, 0.45, 0.5, 0.6])
    assert ex.png().startswith(PNG_SIGNATURE)


def test_load_factor_moves_shaft_and_orbit_towards_minus_x(maneuver_explorer):
    ex = maneuver_explorer
    ex.update(H=0.0, yaw_rate=0.05)
    x_line, orbit_x = np.array(ex.x_line.get_ydata()), np.mean(ex.orbit_line.get_xdata())
    ex.controls["H"].value = 2.0
    assert np.all(np.array(ex.x_line.get_ydata()) < x_line - 10.0)     # every node > 10 um further
    assert np.mean(ex.orbit_line.get_xdata()) < orbit_x - 10.0
    assert ex.response.H == 2.0


def test_yaw_rate_changes_the_vertical_line_through_the_gyroscopic_moment(maneuver_explorer):
    ex = maneuver_explorer
    ex.update(H=1.0, yaw_rate=0.05)
    x_slow, y_slow = np.array(ex.x_line.get_ydata()), np.array(ex.y_line.get_ydata())
    ex.controls["yaw_rate"].value = 0.5
    y_fast = np.array(ex.y_line.get_ydata())
    assert np.max(np.abs(y_fast - y_slow)) > 5.0                       # the moment grows tenfold
    # the side load m H g is the same, so the horizontal line moves much less than the vertical one
    assert np.max(np.abs(np.array(ex.x_line.get_ydata()) - x_slow)) < np.max(np.abs(y_fast - y_slow))
    assert ex.equilibrium.yaw_rate == 0.5


def test_maneuver_explorer_rejects_out_of_range_values(maneuver_explorer):
    with pytest.raises(ValueError, match="yaw_rate"):
        maneuver_explorer.update(yaw_rate=0.0)
    with pytest.raises(ValueError, match="H must"):
        LevelTurnExplorer(H=5.0)


# ------------------------------------------------------------------ Newmark
@pytest.fixture(scope="module")
def newmark_explorer():
    return NewmarkExplorer()


def test_error_line_is_the_distance_to_the_closed_form(newmark_explorer):
    ex = newmark_explorer
    ex.update(beta=0.25, gamma=0.5, steps_per_period=40)
    t, err = np.asarray(ex.error_line.get_xdata()), np.asarray(ex.error_line.get_ydata())
    u_at_t = ex.u[1:]
    np.testing.assert_allclose(t, ex.t[1:])
    np.testing.assert_allclose(err, np.maximum(np.abs(u_at_t - np.cos(2 * np.pi * t)), 1e-17), rtol=1e-12)
    assert ex.png().startswith(PNG_SIGNATURE)


def test_halving_the_step_quadruples_the_error(newmark_explorer):
    ex = newmark_explorer
    ex.update(beta=0.25, gamma=0.5, steps_per_period=128)
    fine = ex.error.max()
    ex.controls["steps_per_period"].value = 64
    assert 3.7 < ex.error.max() / fine < 4.3


def test_gamma_above_half_dissipates_and_half_conserves(newmark_explorer):
    ex = newmark_explorer
    ex.update(beta=0.25, gamma=0.5, steps_per_period=16)
    assert abs(ex.amplitude - 1.0) < 1e-12                              # |lambda| = 1 exactly
    ex.controls["gamma"].value = 0.7
    assert ex.amplitude < 0.5                                           # 20 periods of numerical damping
    ex.update(beta=0.25, gamma=0.5, steps_per_period=16)                # period elongation: a lag, not a lead
    assert ex.phase_lag > 0


def test_conditionally_stable_beta_blows_up_below_its_critical_step(newmark_explorer):
    ex = newmark_explorer
    # gamma = 1/2, beta = 0.1: Omega_crit = 1 / sqrt(0.25 - 0.1) = 2.58, i.e. 2.43 steps per period
    ex.update(beta=0.1, gamma=0.5, steps_per_period=3)
    assert np.max(np.abs(ex.u)) < 1.5
    ex.controls["steps_per_period"].value = 2
    assert np.max(np.abs(ex.u)) > 1e6


def test_newmark_explorer_rejects_out_of_range_values(newmark_explorer):
    with pytest.raises(ValueError, match="gamma"):
        newmark_explorer.update(gamma=0.4)
    with pytest.raises(ValueError, match="steps_per_period"):
        NewmarkExplorer(steps_per_period=1)


# ------------------------------------------------------ the book's web explorers (their state functions)
def test_level_turn_explorer_names_the_class_of_the_motion_it_draws(maneuver_explorer):
    ex = maneuver_explorer
    ex.update(H=1.0, yaw_rate=0.05)
    assert ex.motion.label == rl.classify_response(ex.response, "disc1").label
    assert ex.ax_orbit.get_title().endswith(ex.motion.label)


def test_web_maneuver_state_names_its_class_and_the_meaning_of_h_zero():
    from rotorlab.figures.explorers_states import maneuver_state, maneuvers_state

    state = maneuver_state(0.0, 0.05, revolutions=12, discard=6)
    resp = rl.simulate(rl.paper_rotor("table3"), 1500.0, H=0.0, yaw_rate=0.05, revolutions=12, discard=6,
                       initial_state=static_equilibrium(rl.paper_rotor("table3"), H=0.0, speed=1500.0,
                                                        yaw_rate=0.05).state, record=["disc1"])
    assert f"motion: {rl.classify_response(resp, 'disc1').label}" in state["texts"]["heading"]
    assert "yaw on the spot" in state["texts"]["heading"]
    # the two explorers' H = 0 differ, and both say so: the level-turn one keeps the gyroscopic moment
    spot = static_equilibrium(rl.paper_rotor("table3"), H=0.0, speed=1000.0, yaw_rate=0.05)
    straight = static_equilibrium(rl.paper_rotor("table3"), speed=1000.0, maneuver=rl.level_turn(0.0, 0.05))
    assert not np.allclose(spot.contact_forces["bearing1"], straight.contact_forces["bearing1"], atol=1.0)
    other = maneuvers_state("level_turn", 0.0, 0.05, 1000.0)
    np.testing.assert_allclose(other["series"]["load_y"]["top"][0], straight.contact_forces["bearing1"][1])
    assert "yaw on the spot" in other["texts"]["heading"] and "no motion class" in other["texts"]["heading"]


def test_web_newmark_grid_reaches_the_step_where_beta_one_tenth_explodes():
    from rotorlab.figures.explorers_states import SPECS, newmark_state

    steps = SPECS["newmark"]().axes[2].values
    critical = 2 * np.pi * np.sqrt(0.25 - 0.1)          # steps per period at Omega_crit = 1/sqrt(gamma/2 - beta)
    assert min(steps) < critical < 3 and 3 in steps
    assert np.max(np.abs(newmark_state(0.1, 0.5, 2)["series"]["computed"]["y"])) > 1e3
    assert np.max(np.abs(newmark_state(0.1, 0.5, 3)["series"]["computed"]["y"])) < 1.5
    # the most unstable corner of the grid still fits the page's float32 arrays (no overflow warning)
    worst = newmark_state(min(SPECS["newmark"]().axes[0].values), 1.0, 2)
    for series in worst["series"].values():
        for column in series.values():
            assert np.all(np.isfinite(np.asarray(column, dtype=np.float32)))


def test_web_bearing_stiffness_is_shown_in_mn_per_m():
    from rotorlab.figures.explorers_states import SPECS, bearing_state

    state = bearing_state(5e-5, 9, 6e-5)
    b = BallBearing(1, "ring1", 9, 5e9, 5e-5, 0.0201, 0.0439)
    k = b.tangent_stiffness(0.0, -6e-5)[1, 1]
    assert state["texts"]["stiffness"] == f"k_yy = {k / 1e6:.0f} MN/m"
    panel = next(p for p in SPECS["bearing"]().panels if p.name == "stiffness")
    assert panel.y_tick_scale == 1e6 and "MN/m" in panel.y_label
