"""The study chapters' explorer, driven as a reader drives it: set a slider, read the figure's data.

Oracles:

* the orbit and the Poincare points drawn are those of an independent call of the public
  solver (:func:`rotorlab.simulate` on ``paper_rotor("table3", ...)`` with the slider values),
  and the title names the class :func:`rotorlab.classify_response` gives that response;
* unbalance drives the rotor at the rotation frequency: below the period doubling the largest
  spectral line sits at ``f / f_r = 1``;
* the maneuver load is a static lateral load along ``-x``: raising ``H`` moves the orbit's
  centre towards ``-x`` by about the change of the static deflection
  (:func:`rotorlab.static_equilibrium`, computed here);
* a larger clearance or a softer Hertz contact lets the shaft sink further under gravity:
  the orbit's centre drops by a good part of the static drop (the mean of a non-linear
  vibration is not its static position, so only loosely);
* the VC lines marked on the spectrum are ``|m +- N_b R_i / (R_i + R_o)|`` with the paper's
  raceway radii (20.1 and 43.9 mm), for any ball number;
* a run whose verdict is still settling runs on from its own final state: the response kept is
  that of the public solver started again from the first run's end, and its verdict says how
  many revolutions were added.
"""
import numpy as np
import pytest

import rotorlab as rl
from rotorlab.figures.explorers_study import StudyExplorer
from rotorlab.figures.explorers_web import LIVE_ONLY_NOTE

UM = 1e6
R_INNER, R_OUTER = 0.0201, 0.0439          # Table 3
REVOLUTIONS, DISCARD = 120, 60              # shorter than the default: the tests only compare


@pytest.fixture(scope="module")
def explorer():
    # run_on=0: one run per update, so that the oracles below can repeat it with one call
    return StudyExplorer(speed=800.0, H=0.0, clearance=5e-6, revolutions=REVOLUTIONS, discard=DISCARD, run_on=0)


def _series(ex, name):
    """Series ``name`` of the drawn state, as (x, y) in micrometres."""
    data = ex.state["series"][name]
    return np.asarray(data["x"]), np.asarray(data["y"])


def _centre(ex):
    x, y = _series(ex, "orbit")
    return np.mean(x) / UM, np.mean(y) / UM


def _static(speed, H, **overrides):
    eq = rl.static_equilibrium(rl.paper_rotor("table3", **overrides), speed, H=H)
    return eq.displacement("disc1", "x"), eq.displacement("disc1", "y")


def test_figure_shows_the_public_solver_and_classifier(explorer):
    ex = explorer
    ex.update(speed=1100.0, H=0.2, clearance=8e-6, contact_stiffness=3e9, n_balls=11)
    rotor = rl.paper_rotor("table3", clearance=8e-6, contact_stiffness=3e9, n_balls=11)
    resp = rl.simulate(rotor, 1100.0, H=0.2, revolutions=REVOLUTIONS, discard=DISCARD, record=["disc1"])
    n = 10 * resp.steps_per_rev                                 # the orbit panel: last 10 revolutions,
    step = resp.steps_per_rev // 64                             # 64 points per revolution
    x, y = _series(ex, "orbit")
    np.testing.assert_array_equal(x, resp.displacement("disc1", "x")[-n:][::step] * UM)
    np.testing.assert_array_equal(y, resp.displacement("disc1", "y")[-n:][::step] * UM)
    sx, sy = _series(ex, "section")
    np.testing.assert_array_equal(np.c_[sx, sy], resp.poincare("disc1") * UM)
    np.testing.assert_allclose(ex.sources["section"].data["x"], sx, rtol=1e-6)     # what the browser draws
    label = rl.classify_response(resp, "disc1", lyapunov=True).label
    assert ex.motion.label == label and label in ex.heading.text


def test_unbalance_line_dominates_the_spectrum_below_the_period_doubling(explorer):
    ex = explorer
    ex.update(speed=700.0, H=0.0, clearance=5e-6, contact_stiffness=5e9, n_balls=9)
    assert ex.response.speed == 700.0
    order, amplitude = _series(ex, "spectrum")
    assert order[np.argmax(amplitude)] == pytest.approx(1.0, abs=0.5 / (REVOLUTIONS - DISCARD))
    ex.update(speed=900.0)
    order2, _ = _series(ex, "spectrum")
    assert ex.response.speed == 900.0 and order2.shape == order.shape   # same record length in orders


def test_load_factor_moves_the_orbit_along_minus_x(explorer):
    ex = explorer
    ex.update(speed=800.0, H=0.0, clearance=5e-6, contact_stiffness=5e9, n_balls=9)
    x0, y0 = _centre(ex)
    ex.update(H=1.0)
    x1, y1 = _centre(ex)
    static_shift = _static(800.0, 1.0, clearance=5e-6)[0] - _static(800.0, 0.0, clearance=5e-6)[0]
    assert static_shift < -20e-6                                 # ~ -31 um: a real lateral load
    assert x1 - x0 == pytest.approx(static_shift, rel=0.15)
    assert abs(y1 - y0) < 0.2 * abs(static_shift)               # lateral, not vertical


@pytest.mark.parametrize("change", [{"clearance": 1.5e-5}, {"contact_stiffness": 1e9}])
def test_larger_clearance_or_softer_contact_lets_the_shaft_sink(explorer, change):
    ex = explorer
    base = dict(speed=800.0, H=0.0, clearance=5e-6, contact_stiffness=5e9, n_balls=9)
    ex.update(**base)
    _, y0 = _centre(ex)
    ex.update(**change)
    _, y1 = _centre(ex)
    assert getattr(ex.rotor.ball_bearings[0], next(iter(change))) == next(iter(change.values()))
    bearing = {k: v for k, v in {**base, **change}.items() if k not in ("speed", "H")}
    reference = {k: v for k, v in base.items() if k not in ("speed", "H")}
    static_drop = _static(800.0, 0.0, **bearing)[1] - _static(800.0, 0.0, **reference)[1]
    assert static_drop < -5e-6
    # The mean of a non-linear vibration is not the static position, but it sinks with it:
    # by 45-110 % of the static drop at the speeds we looked at (800-2200 rad/s).
    assert 1.5 * static_drop < y1 - y0 < 0.3 * static_drop


@pytest.mark.parametrize("n_balls", [4, 9, 30])
def test_vc_lines_follow_the_ball_number(explorer, n_balls):
    ex = explorer
    ex.update(speed=1000.0, H=0.0, clearance=5e-6, contact_stiffness=5e9, n_balls=n_balls)
    ratio = n_balls * R_INNER / (R_INNER + R_OUTER)
    assert ex.vc_ratio == pytest.approx(ratio, rel=1e-12)
    x, _ = _series(ex, "vc")                                     # vertical lines, NaN between them
    drawn = np.unique(x[np.isfinite(x)])
    m = np.arange(-40, 41)
    expected = sorted(o for o in np.abs(np.r_[m + ratio, m - ratio]) if 0 < o <= 5.0)
    np.testing.assert_allclose(drawn, np.unique(np.round(expected, 12)), atol=1e-9)
    assert ex.response.steps_per_rev >= rl.min_steps_per_rev(ex.rotor)


def test_a_static_page_gets_the_live_kernel_note(explorer):
    bundle = explorer._repr_mimebundle_()
    assert LIVE_ONLY_NOTE in bundle["text/html"]
    assert "application/vnd.jupyter.widget-view+json" in bundle
    # the checkbox is shown beside the sliders
    assert explorer.controls["continuation"] in explorer.widget().children[0].children


def test_bad_values_are_value_errors_naming_the_parameter(explorer):
    with pytest.raises(ValueError, match="speed"):
        explorer.update(speed=3000.0)
    with pytest.raises(ValueError, match="clearance"):
        StudyExplorer(clearance=-1e-6)
    with pytest.raises(ValueError, match="n_balls"):
        StudyExplorer(n_balls=3)
    with pytest.raises(ValueError, match="discard"):
        StudyExplorer(revolutions=50, discard=40)


def test_continuation_starts_from_the_last_final_state(explorer):
    ex = explorer
    ex.update(speed=1000.0, H=0.0, clearance=5e-6, contact_stiffness=5e9, n_balls=9, continuation=True)
    previous = ex.response.final_state
    ex.update(speed=1025.0)
    rotor = rl.paper_rotor("table3", clearance=5e-6)
    resp = rl.simulate(rotor, 1025.0, revolutions=REVOLUTIONS, discard=DISCARD, initial_state=previous,
                       record=["disc1"])
    sx, sy = _series(ex, "section")
    np.testing.assert_array_equal(np.c_[sx, sy], resp.poincare("disc1") * UM)
    ex.update(continuation=False)                 # back to the static equilibrium: a fresh run
    fresh = rl.simulate(rotor, 1025.0, revolutions=REVOLUTIONS, discard=DISCARD, record=["disc1"])
    np.testing.assert_array_equal(ex.response.poincare("disc1"), fresh.poincare("disc1"))


def test_an_unsettled_run_runs_on_from_its_own_end():
    """At 1325 rad/s, 5 um, the free whirl from the equilibrium is still settling after 300 revolutions
    (its verdict is transient); the explorer runs on, and what it keeps is the public solver restarted
    from the first run's final state, once per 300 added revolutions."""
    rotor = rl.paper_rotor("table3", clearance=5e-6)
    first = rl.simulate(rotor, 1325.0, revolutions=300, discard=200, record=["disc1"])
    assert rl.classify_response(first, "disc1", lyapunov=True, settling_only=True).transient
    ex = StudyExplorer(speed=1325.0, clearance=5e-6, run_on=300)
    assert ex.motion.extension == 300
    again = rl.simulate(rotor, 1325.0, revolutions=300, discard=200, record=["disc1"],
                        initial_state=first.final_state)
    np.testing.assert_array_equal(ex.response.poincare("disc1"), again.poincare("disc1"))
    assert "revolutions 500-600" in ex.heading.text


def test_motion_words_name_every_class_and_hide_no_long_period():
    from rotorlab.figures.explorers_states import motion_words

    assert "period-1" in motion_words(rl.MotionClass("vc-quasi-periodic", period=1))
    assert "not a period of the rotor" in motion_words(rl.MotionClass("periodic", period=26))
    assert motion_words(rl.MotionClass("periodic", period=2)) == "periodic, repeats every 2 revolutions"
    assert motion_words(rl.MotionClass("unsettled", extension=600), revolutions=300) == \
        "still settling after 900 revolutions"
    for kind in ("quasi-periodic", "chaotic", "indeterminate"):
        assert motion_words(rl.MotionClass(kind))
