"""The model chapters' explorers: what their state functions give for slider values, against oracles.

Each explorer of the bearing, maneuver, Newmark, Jeffcott and Other-maneuvers chapters is one
state function (:mod:`rotorlab.figures.explorers_states`), which the static book's grid and the
live explorer both draw (:mod:`rotorlab.figures.explorers_web`). Oracles:

* bearing: the ball loads are the Hertz law of each ball computed here from the geometry; their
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
* Jeffcott: the panels are the public solver's response; a frozen cage has only rotation
  orders, a running one the VC line ``N_b R_i / (R_i + R_o)``; damping shrinks the resonant orbit.
* Other maneuvers: the bearing loads are :func:`rotorlab.static_equilibrium` under the maneuver;
  a roll about the shaft axis adds no load.
"""
import re

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.bearing import BallBearing
from rotorlab.equilibrium import static_equilibrium
from rotorlab.figures.explorers_states import (SPECS, bearing_state, jeffcott_state, maneuver_state,
                                               maneuvers_state, newmark_state)
from rotorlab.figures.explorers_web import web_explorer
from rotorlab.jeffcott import paper_jeffcott

UM = 1e6
R_INNER, R_OUTER = 0.0201, 0.0439          # Table 3


# ------------------------------------------------------------------ bearing
def _loads(state):
    return np.asarray(state["series"]["balls"]["load"])


def test_ball_loads_are_the_hertz_law_of_each_ball_and_sum_to_the_force():
    state = bearing_state(2e-5, 12, 5e-5, contact_stiffness=2e9, cage_angle_deg=10.0)
    theta = np.radians(10.0) + 2 * np.pi * np.arange(12) / 12
    delta = -5e-5 * np.sin(theta) - 2e-5                        # shaft pushed down by 50 um
    expected = 2e9 * np.clip(delta, 0, None) ** 1.5
    np.testing.assert_allclose(_loads(state), expected, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(state["series"]["balls"]["x"], np.cos(theta), atol=1e-12)
    # their resultant is the force of the public BallBearing, and it pushes up
    resultant = -np.array([np.sum(expected * np.cos(theta)), np.sum(expected * np.sin(theta))])
    assert state["series"]["force_now"]["y"][0] == pytest.approx(resultant[1], rel=1e-12)
    assert resultant[1] > 0
    n_loaded = int((expected > 0).sum())
    assert state["texts"]["balls"].startswith(f"{n_loaded} of 12 balls loaded")
    # the spokes are drawn out to 1 + Q / Q_max, one per ball
    tips = np.hypot(state["series"]["spokes"]["x"][1::3], state["series"]["spokes"]["y"][1::3])
    np.testing.assert_allclose(tips, 1 + expected / expected.max(), rtol=1e-12)


@pytest.mark.parametrize("n_balls", [9, 20])
def test_one_ball_per_ball(n_balls):
    state = bearing_state(5e-5, n_balls, 6e-5)
    assert len(state["series"]["balls"]["x"]) == len(_loads(state)) == n_balls


def test_force_is_linear_in_the_contact_stiffness():
    soft, stiff = bearing_state(5e-5, 9, 8e-5, contact_stiffness=1e9), bearing_state(5e-5, 9, 8e-5, contact_stiffness=4e9)
    np.testing.assert_allclose(_loads(stiff), 4 * _loads(soft), rtol=1e-12)
    np.testing.assert_allclose(stiff["series"]["force"]["y"], 4 * soft["series"]["force"]["y"], rtol=1e-12, atol=1e-12)


def test_larger_clearance_lowers_the_force_curve_and_inside_it_no_ball_is_loaded():
    tight = np.asarray(bearing_state(2e-5, 9, 6e-5)["series"]["force"]["y"])
    state = bearing_state(6e-5, 9, 6e-5)
    loose = np.asarray(state["series"]["force"]["y"])
    assert np.all(loose <= tight + 1e-12)
    assert np.any(loose < tight - 1.0)
    d = np.asarray(state["series"]["force"]["x"]) / UM
    assert np.all(loose[d < 6e-5] == 0.0)
    assert np.all(_loads(state) == 0.0) and state["series"]["force_now"]["y"][0] == 0.0


def test_offset_loads_the_balls_more():
    light, heavy = bearing_state(5e-5, 9, 6e-5), bearing_state(5e-5, 9, 1e-4)
    assert heavy["series"]["force_now"]["y"][0] > light["series"]["force_now"]["y"][0] > 0
    np.testing.assert_allclose(heavy["series"]["force_now"]["x"], [100.0])      # the dot at the offset, um


def test_curves_match_the_public_bearing_point_by_point_and_the_band_holds_every_cage_angle():
    state = bearing_state(3e-5, 7, 5e-5, contact_stiffness=3e9, cage_angle_deg=25.0)
    b = BallBearing(1, "ring1", 7, 3e9, 3e-5, R_INNER, R_OUTER)
    cage = np.radians(25.0)
    d = np.asarray(state["series"]["force"]["x"])[::10] / UM
    force = [b.force(0.0, -s, cage_angle=cage)[1] for s in d]
    stiffness = [b.tangent_stiffness(0.0, -s, cage_angle=cage)[1, 1] for s in d]
    np.testing.assert_allclose(np.asarray(state["series"]["force"]["y"])[::10], force, rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(np.asarray(state["series"]["stiffness"]["y"])[::10], stiffness, rtol=1e-10, atol=1e-3)
    # any cage angle's force lies in the band
    other = [b.force(0.0, -s, cage_angle=cage + 0.3)[1] for s in d]
    lo, hi = (np.asarray(state["series"]["force"][c])[::10] for c in ("lo", "hi"))
    assert np.all(lo - 1e-6 <= other) and np.all(other <= hi + 1e-6)


def test_the_cage_angle_makes_the_loaded_balls_trade_places():
    """Cage angle -10 deg puts a ball of the 9 at the bottom (270 deg): just below the clearance's edge
    it alone carries the load."""
    bottom = bearing_state(5e-5, 9, 5.5e-5, cage_angle_deg=-10.0)
    loads = _loads(bottom)
    assert (loads > 0).sum() == 1
    theta = np.arctan2(bottom["series"]["balls"]["y"], bottom["series"]["balls"]["x"])[np.argmax(loads)]
    assert np.degrees(theta) == pytest.approx(-90.0)
    assert loads.max() == pytest.approx(5e9 * (0.5e-5) ** 1.5, rel=1e-12)
    # at +10 deg two balls straddle the bottom (at -70 and -110 deg) and share the load equally
    straddled = _loads(bearing_state(5e-5, 9, 5.5e-5, cage_angle_deg=10.0))
    np.testing.assert_allclose(straddled[straddled > 0], [5e9 * (5.5e-5 * np.cos(np.radians(20.0)) - 5e-5) ** 1.5] * 2,
                               rtol=1e-12)


def test_web_bearing_stiffness_is_shown_in_mn_per_m_and_every_slider_is_on_the_grid():
    state = bearing_state(5e-5, 9, 6e-5)
    b = BallBearing(1, "ring1", 9, 5e9, 5e-5, R_INNER, R_OUTER)
    k = b.tangent_stiffness(0.0, -6e-5)[1, 1]
    assert state["texts"]["stiffness"] == f"k_yy = {k / 1e6:.0f} MN/m"
    spec = SPECS["bearing"]()
    panel = next(p for p in spec.panels if p.name == "stiffness")
    assert panel.y_tick_scale == 1e6 and "MN/m" in panel.y_label
    assert [a.name for a in spec.axes] == ["clearance", "n_balls", "offset", "contact_stiffness", "cage_angle_deg"]
    assert -10.0 in spec.axes[4].values and spec.axes[3].labels()[spec.axes[3].base_index] == "5"


def test_live_bearing_explorer_has_the_cage_angle_and_contact_constant_sliders(tmp_path):
    grid = {"clearance": [5e-5], "n_balls": [9], "offset": [5.5e-5], "contact_stiffness": [1e9, 5e9],
            "cage_angle_deg": [-10.0, 0.0, 10.0]}
    live = web_explorer("bearing", grid=grid, cache=tmp_path, clearance=5e-5, offset=5.5e-5).live()
    assert live.controls["contact_stiffness"].value == pytest.approx(5.0)        # 10⁹ N/m^1.5
    live.update(cage_angle_deg=-7.0, contact_stiffness=2.5e9)                     # off the grid: computed
    expected = bearing_state(5e-5, 9, 5.5e-5, contact_stiffness=2.5e9, cage_angle_deg=-7.0)
    np.testing.assert_allclose(live.sources["balls"].data["load"], _loads(expected), rtol=1e-6)
    with pytest.raises(ValueError, match="clearance"):
        live.update(clearance=-1e-6)


# ----------------------------------------------------------------- maneuver
SHORT = dict(revolutions=12, discard=6)          # a short run keeps the test fast; the book uses 200


@pytest.fixture(scope="module")
def level_turns():
    return {(H, w): maneuver_state(H, w, **SHORT) for H, w in ((0.0, 0.05), (1.0, 0.05), (2.0, 0.05), (1.0, 0.5))}


def test_lines_are_the_static_equilibrium(level_turns):
    state = level_turns[1.0, 0.05]
    eq = static_equilibrium(rl.paper_rotor("table3"), H=1.0, speed=1500.0, yaw_rate=0.05)
    nodes = [f"node{i}" for i in range(1, 7)]
    for d in ("x", "y"):
        np.testing.assert_allclose(state["series"][f"shaft_{d}"]["y"], [eq.displacement(n, d) * UM for n in nodes],
                                   rtol=1e-9)
    np.testing.assert_allclose(state["series"]["shaft_x"]["x"], [0.0, 0.1, 0.3, 0.45, 0.5, 0.6])
    np.testing.assert_allclose(state["series"]["equilibrium"]["x"], [eq.displacement("disc1", "x") * UM])


def test_load_factor_moves_shaft_and_orbit_towards_minus_x(level_turns):
    still, loaded = level_turns[0.0, 0.05], level_turns[2.0, 0.05]
    assert np.all(np.asarray(loaded["series"]["shaft_x"]["y"]) < np.asarray(still["series"]["shaft_x"]["y"]) - 10.0)
    assert np.mean(loaded["series"]["orbit"]["x"]) < np.mean(still["series"]["orbit"]["x"]) - 10.0


def test_orbit_is_the_run_from_the_static_equilibrium(level_turns):
    rotor = rl.paper_rotor("table3")
    eq = static_equilibrium(rotor, H=2.0, speed=1500.0, yaw_rate=0.05)
    resp = rl.simulate(rotor, 1500.0, H=2.0, yaw_rate=0.05, initial_state=eq.state, record=["disc1"], **SHORT)
    state = level_turns[2.0, 0.05]
    np.testing.assert_allclose(np.c_[state["series"]["poincare"]["x"], state["series"]["poincare"]["y"]],
                               resp.poincare("disc1") * UM, rtol=1e-9)
    x = resp.orbit("disc1")[0] * UM
    step = len(x) // len(state["series"]["orbit"]["x"])
    np.testing.assert_allclose(state["series"]["orbit"]["x"], x[::step], rtol=1e-9)
    assert f"motion: {rl.classify_response(resp, 'disc1').label}" in state["texts"]["heading"]


def test_yaw_rate_changes_the_vertical_line_through_the_gyroscopic_moment(level_turns):
    slow, fast = level_turns[1.0, 0.05], level_turns[1.0, 0.5]
    y_change = np.asarray(fast["series"]["shaft_y"]["y"]) - np.asarray(slow["series"]["shaft_y"]["y"])
    x_change = np.asarray(fast["series"]["shaft_x"]["y"]) - np.asarray(slow["series"]["shaft_x"]["y"])
    assert np.max(np.abs(y_change)) > 5.0                       # the moment grows tenfold
    # the side load m H g is the same, so the horizontal line moves much less than the vertical one
    assert np.max(np.abs(x_change)) < np.max(np.abs(y_change))
    assert "ω_y = 0.50" in fast["texts"]["heading"]


def test_web_maneuver_state_names_the_meaning_of_h_zero(level_turns):
    assert "yaw on the spot" in level_turns[0.0, 0.05]["texts"]["heading"]
    # the two explorers' H = 0 differ, and both say so: the level-turn one keeps the gyroscopic moment
    spot = static_equilibrium(rl.paper_rotor("table3"), H=0.0, speed=1000.0, yaw_rate=0.05)
    straight = static_equilibrium(rl.paper_rotor("table3"), speed=1000.0, maneuver=rl.level_turn(0.0, 0.05))
    assert not np.allclose(spot.contact_forces["bearing1"], straight.contact_forces["bearing1"], atol=1.0)
    other = maneuvers_state("level_turn", 0.0, 0.05, 1000.0)
    np.testing.assert_allclose(other["series"]["load_y"]["top"][0], straight.contact_forces["bearing1"][1])
    assert "yaw on the spot" in other["texts"]["heading"] and "no motion class" in other["texts"]["heading"]


def test_live_maneuver_explorer_checks_its_slider_ranges(tmp_path):
    live = web_explorer("maneuver", grid={"H": [0.0, 0.4], "yaw_rate": [0.01, 0.05]}, cache=tmp_path).live()
    with pytest.raises(ValueError, match="yaw_rate"):
        live.update(yaw_rate=0.0)
    with pytest.raises(ValueError, match="H must"):
        live.update(H=5.0)


# ------------------------------------------------------------------ Newmark
def _newmark(beta, gamma, n):
    """The state with every step kept in the error line (no envelope)."""
    return newmark_state(beta, gamma, n, max_points=10**6)


def _amplitude_and_lag(state):
    m = re.search(r"amplitude ([-0-9.e+]+), phase lag ([-0-9.]+)°", state["texts"]["heading"])
    return float(m.group(1)), float(m.group(2))


def test_error_line_is_the_distance_to_the_closed_form():
    state = _newmark(0.25, 0.5, 40)
    t, err = np.asarray(state["series"]["error"]["x"]), np.asarray(state["series"]["error"]["y"])
    np.testing.assert_allclose(np.diff(t), 1 / 40)
    tc, uc = np.asarray(state["series"]["computed"]["x"]), np.asarray(state["series"]["computed"]["y"])
    tail = err[-len(tc):]                                          # the last two periods
    np.testing.assert_allclose(t[-len(tc):], tc, atol=1e-12)
    np.testing.assert_allclose(tail, np.maximum(np.abs(uc - np.cos(2 * np.pi * tc)), 1e-17), rtol=1e-9, atol=1e-15)


def test_the_envelope_keeps_the_largest_error_of_every_block():
    full, envelope = _newmark(0.25, 0.5, 40), newmark_state(0.25, 0.5, 40, max_points=100)
    assert len(envelope["series"]["error"]["y"]) <= 100
    assert max(envelope["series"]["error"]["y"]) == pytest.approx(max(full["series"]["error"]["y"]), rel=1e-12)


def test_halving_the_step_quadruples_the_error():
    fine = max(_newmark(0.25, 0.5, 128)["series"]["error"]["y"])
    coarse = max(_newmark(0.25, 0.5, 64)["series"]["error"]["y"])
    assert 3.7 < coarse / fine < 4.3


def test_gamma_above_half_dissipates_and_half_conserves():
    amplitude, lag = _amplitude_and_lag(newmark_state(0.25, 0.5, 16))
    assert amplitude == 1.0 and lag > 0                             # |lambda| = 1; period elongation: a lag
    assert _amplitude_and_lag(newmark_state(0.25, 0.7, 16))[0] < 0.5   # 20 periods of numerical damping


def test_web_newmark_grid_reaches_the_step_where_beta_one_tenth_explodes():
    steps = SPECS["newmark"]().axes[2].values
    critical = 2 * np.pi * np.sqrt(0.25 - 0.1)          # steps per period at Omega_crit = 1/sqrt(gamma/2 - beta)
    assert min(steps) < critical < 3 and 3 in steps
    assert np.max(np.abs(newmark_state(0.1, 0.5, 2)["series"]["computed"]["y"])) > 1e6
    assert np.max(np.abs(newmark_state(0.1, 0.5, 3)["series"]["computed"]["y"])) < 1.5
    # the most unstable corner of the grid still fits the page's float32 arrays (no overflow warning)
    worst = newmark_state(min(SPECS["newmark"]().axes[0].values), 1.0, 2)
    for series in worst["series"].values():
        for column in series.values():
            assert np.all(np.isfinite(np.asarray(column, dtype=np.float32)))


# ----------------------------------------------------------------- Jeffcott
JEFFCOTT = dict(revolutions=200, discard=150)


def _jeffcott(speed, clearance, damping_ratio, cage):
    return jeffcott_state(speed, clearance, damping_ratio, cage, **JEFFCOTT)


def test_jeffcott_panels_show_the_simulated_response():
    state = _jeffcott(500.0, 5e-6, 0.02, "frozen")
    resp = rl.simulate(paper_jeffcott(clearance=5e-6), 500.0, cage="frozen", **JEFFCOTT)
    np.testing.assert_allclose(state["series"]["section"]["x"], resp.poincare("disc")[:, 0] * UM, rtol=1e-12)
    x = np.asarray(state["series"]["orbit"]["x"])
    tail = resp.displacement("disc", "x")[-16 * resp.steps_per_rev:] * UM     # the last 16 revolutions
    step = len(tail) // len(x)
    np.testing.assert_allclose(x, tail[::step], rtol=1e-12)
    assert state["texts"]["orbit"] == f"orbit: {rl.classify_response(resp, 'disc').label}" == "orbit: period-1"
    # period-1: the Poincare points collapse onto one point (spread below a nanometre)
    assert np.ptp(state["series"]["section"]["x"]) < 1e-3


def test_frozen_cage_spectrum_has_only_rotation_orders():
    s = _jeffcott(500.0, 5e-6, 0.02, "frozen")["series"]["spectrum"]
    order, amp = np.asarray(s["x"]), np.asarray(s["y"])
    assert order[np.argmax(amp * (order > 0.5))] == pytest.approx(1.0)


def test_running_cage_shows_the_vc_line():
    s = _jeffcott(800.0, 0.0, 0.02, "running")["series"]["spectrum"]
    order, amp = np.asarray(s["x"]), np.asarray(s["y"])
    vc = paper_jeffcott(clearance=0.0).bearing.vc_ratio()
    assert vc == pytest.approx(9 * R_INNER / (R_INNER + R_OUTER), rel=1e-3)
    near_vc = np.abs(order - vc) < 0.05
    away = (np.abs(order - vc) > 0.2) & (np.abs(order - 1) > 0.2) & (order > 0.5)
    assert amp[near_vc].max() > 20 * np.median(amp[away])        # a line at N_b R_i / (R_i + R_o)


def test_more_damping_shrinks_the_resonant_orbit():
    def radius(state):
        x, y = (np.asarray(state["series"]["orbit"][c]) for c in ("x", "y"))
        return np.max(np.hypot(x - x.mean(), y - y.mean()))

    assert radius(_jeffcott(520.0, 0.0, 0.2, "frozen")) < radius(_jeffcott(520.0, 0.0, 0.01, "frozen"))


def test_live_jeffcott_explorer_checks_its_slider_ranges(tmp_path):
    grid = {"speed": [500.0, 750.0], "clearance": [2e-5], "damping_ratio": [0.02], "cage": ["frozen"]}
    live = web_explorer("jeffcott", grid=grid, cache=tmp_path, speed=750.0, clearance=2e-5, cage="frozen").live()
    with pytest.raises(ValueError, match="speed"):
        live.update(speed=10.0)


# ------------------------------------------------------------ other maneuvers
def test_maneuvers_state_matches_the_static_equilibrium_and_a_roll_adds_no_load():
    rotor = rl.paper_rotor("table3")
    state = maneuvers_state("level_turn", 2.0, 0.05, 1000.0)
    eq = rl.static_equilibrium(rotor, H=2.0, speed=1000.0)
    forces = np.array(list(eq.contact_forces.values()))
    np.testing.assert_allclose(state["series"]["load_y"]["top"], forces[:, 1], rtol=1e-10)
    np.testing.assert_allclose(state["series"]["load_x"]["top"], forces[:, 0], rtol=1e-10, atol=1e-9)
    # a roll about the shaft axis carries no load: only the weight is left on the bearings
    level = np.array(list(rl.static_equilibrium(rotor, speed=1000.0).contact_forces.values()))
    np.testing.assert_allclose(maneuvers_state("roll", 2.0, 1.0, 1000.0)["series"]["load_y"]["top"], level[:, 1],
                               rtol=1e-3)
    # a pull-up at H = 2 loads the bearings (1 + H) = 3 times as much as level flight
    pull = maneuvers_state("pull_up", 2.0, 0.05, 1000.0)["series"]["load_y"]["top"]
    np.testing.assert_allclose(pull, 3 * level[:, 1], rtol=1e-6)
