"""The browser explorers (rotorlab.figures.explorers_web) hold what the book's explorers draw.

Each grid state, computed through the cache, is checked at a few grid points
against a direct call of its state function or an independent computation with the public
solvers, and against closed forms where there is one. The packing for the browser must give
back every state, and the live figure must draw the direct state of its sliders.
"""
import json
import re

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.figures.explorers_states import bearing_state, jeffcott_state, newmark_state
from rotorlab.figures.explorers_study import StudyExplorer
from rotorlab.figures.explorers_web import STATIC_NOTE, web_explorer


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("web_cache")


def _unpacked(ex, i):
    """State ``i`` rebuilt from the packed arrays, as the browser's callback rebuilds it."""
    out = {}
    for name, p in ex.packed().items():
        r = p["rows"][i]
        out[name] = {c: a[p["offsets"][r]:p["offsets"][r + 1]] for c, a in p["columns"].items()}
    return out


def test_newmark_states_match_the_explorer_and_the_closed_form(cache_dir):
    grid = {"beta": [0.25, 1 / 6], "gamma": [0.5, 0.6], "steps_per_period": [8, 20]}
    ex = web_explorer("newmark", grid=grid, cache=cache_dir, beta=0.25, gamma=0.5, steps_per_period=20)
    assert ex.n_states == 8
    for beta, gamma, n in ((0.25, 0.5, 20), (1 / 6, 0.6, 8)):
        state = ex.state_data(beta=beta, gamma=gamma, steps_per_period=n)
        direct = newmark_state(beta, gamma, n, max_points=10**6)        # every step's error
        np.testing.assert_allclose(state["series"]["computed"]["y"], direct["series"]["computed"]["y"], rtol=1e-12)
        t, u = (np.asarray(state["series"]["computed"][c]) for c in ("x", "y"))   # the error: to cos(2 pi t)
        np.testing.assert_allclose(np.asarray(direct["series"]["error"]["y"])[-len(t):],
                                   np.maximum(np.abs(u - np.cos(2 * np.pi * t)), 1e-17), rtol=1e-9, atol=1e-15)
        # the envelope keeps the largest error of every block, so its maximum is the run's
        assert max(state["series"]["error"]["y"]) == pytest.approx(max(direct["series"]["error"]["y"]), rel=1e-12)
    # beta = 1/4, gamma = 1/2 conserves the oscillator's energy: amplitude 1 after 20 periods
    assert "amplitude 1," in ex.state_data(beta=0.25, gamma=0.5, steps_per_period=8)["texts"]["heading"]


def test_bearing_states_match_the_explorer(cache_dir):
    grid = {"clearance": [0.0, 5e-5], "n_balls": [9, 12], "offset": [2e-5, 6e-5]}
    ex = web_explorer("bearing", grid=grid, cache=cache_dir, clearance=5e-5, n_balls=9, offset=6e-5)
    for clearance, n_balls, offset in ((5e-5, 9, 6e-5), (0.0, 12, 2e-5)):
        state = ex.state_data(clearance=clearance, n_balls=n_balls, offset=offset)
        bearing = rl.BallBearing(1, "ring1", n_balls, 5e9, clearance, 0.0201, 0.0439)
        assert state["series"]["force_now"]["y"][0] == pytest.approx(bearing.force(0.0, -offset)[1], rel=1e-12)
        direct = bearing_state(clearance, n_balls, offset)
        for name in ("force", "stiffness"):
            np.testing.assert_allclose(state["series"][name]["y"], direct["series"][name]["y"], rtol=1e-12)
        n_loaded = int((bearing.ball_loads(0.0, -offset)[1] > 0).sum())
        assert state["texts"]["balls"].startswith(f"{n_loaded} of {n_balls} balls loaded")
    # inside the clearance no ball touches: zero force
    assert ex.state_data(clearance=5e-5, n_balls=12, offset=2e-5)["series"]["force_now"]["y"][0] == 0.0


def test_modal_states_match_the_explorer(cache_dir):
    grid = {"support_stiffness": [2.5e6, 1e8], "speed": [0.0, 1000.0]}
    ex = web_explorer("modal", grid=grid, cache=cache_dir, support_stiffness=2.5e6, speed=1000.0)
    for k_b, speed in ((2.5e6, 1000.0), (1e8, 0.0)):
        state = ex.state_data(support_stiffness=k_b, speed=speed)
        rotor = rl.paper_rotor("table1", support_stiffness=k_b)
        modes = rl.modal(rotor, speed, n_modes=6)
        np.testing.assert_allclose(state["series"]["markers"]["y"], modes.frequencies_hz, rtol=1e-10)
        # the first shape at the nodes (the start of each element's 11 points): the real part of the mode's x
        # turned by one phase, so never above its modulus, and (a nearly real mode) reaching it at the peak
        ix = [rotor.dofs.index(f"node{i}", "x") for i in range(1, rotor.n_nodes)]
        x, drawn = np.abs(modes.shapes[ix, 0]), np.abs(state["series"]["shape0"]["x"][::11])
        assert np.all(drawn <= x * (1 + 1e-9) + 1e-12)
        assert drawn.max() == pytest.approx(x.max(), rel=1e-3)


def test_maneuver_states_match_the_explorer(cache_dir):
    grid = {"H": [0.0, 2.0], "yaw_rate": [0.05]}
    ex = web_explorer("maneuver", grid=grid, cache=cache_dir, H=0.0, yaw_rate=0.05)
    state = ex.state_data(H=2.0, yaw_rate=0.05)
    rotor = rl.paper_rotor("table3")
    eq = rl.static_equilibrium(rotor, H=2.0, speed=1500.0, yaw_rate=0.05)
    for d in ("x", "y"):
        np.testing.assert_allclose(state["series"][f"shaft_{d}"]["y"],
                                   [eq.displacement(f"node{i}", d) * 1e6 for i in range(1, 7)], rtol=1e-9)
    resp = rl.simulate(rotor, 1500.0, H=2.0, yaw_rate=0.05, revolutions=200, discard=160, initial_state=eq.state,
                       record=["disc1"])
    orbit_x = resp.orbit("disc1")[0] * 1e6
    step = len(orbit_x) // (len(state["series"]["orbit"]["x"]))
    np.testing.assert_allclose(state["series"]["orbit"]["x"], orbit_x[::step], rtol=1e-9)
    # H > 0 pushes the shaft along -x (the side load of the maneuver)
    assert np.mean(state["series"]["shaft_x"]["y"]) < np.mean(ex.state_data(H=0.0)["series"]["shaft_x"]["y"])


def test_study_states_match_the_explorer_and_the_grid_is_the_union_of_its_blocks(cache_dir):
    grid = {"speed": [1000.0, 1100.0], "H": [0.0, 0.4], "clearance": [5e-6, 5e-5], "contact_stiffness": [5e9],
            "n_balls": [9]}
    ex = web_explorer("study", study=1, grid=grid, cache=cache_dir)
    assert ex.n_states == 2 * 2 + 2 * 2 - 2      # speed x H, and clearance x H at the base speed (2 shared)
    for values in ({"speed": 1100.0}, {"clearance": 5e-5, "H": 0.4}):
        state = ex.state_data(**values)
        direct = StudyExplorer(**{"speed": 1000.0, "clearance": 5e-6, **values})
        np.testing.assert_allclose(state["series"]["section"]["x"], direct.response.poincare("disc1")[:, 0] * 1e6,
                                   rtol=1e-9)
        assert state["texts"] == direct.state["texts"]
        assert state["texts"]["kind"] == direct.motion.kind
        assert direct.motion.label in state["texts"]["heading"]
    with pytest.raises(ValueError, match="not a point of the grid"):
        ex.index(speed=1100.0, clearance=5e-5)
    with pytest.raises(ValueError, match="grid values"):
        ex.index(speed=1050.0)


def test_each_study_crosses_its_bearing_parameters_with_the_load_factor_at_nine_balls():
    """The planes the chapters' texts use (issue 21): every bearing parameter of Study 3 with every H,
    at the paper's 9 balls; Study 2's speed x H x clearance, 5 and 50 um; the values in the book's units."""
    from rotorlab.figures.explorers_states import STUDY_PLANES, study_spec
    from rotorlab.figures.explorers_web import _grid_points, _values_at

    three = study_spec(study=3, speed=1325.0)
    assert {a.name: a.base for a in three.axes}["n_balls"] == 9
    points = [_values_at(three, p) for p in _grid_points(three)]
    for name in ("clearance", "contact_stiffness", "n_balls"):
        for v in STUDY_PLANES[3]["grid"][name]:
            for H in STUDY_PLANES[3]["grid"]["H"]:
                assert any(p[name] == pytest.approx(v) and p["H"] == H and p["speed"] == 1325.0 for p in points)
    two = study_spec(study=2, speed=1200.0, H=1.5)
    points = [_values_at(two, p) for p in _grid_points(two)]
    assert len(points) == len(two.axes[0].values) * 4 * 2
    assert any(p["clearance"] == 5e-5 and p["H"] == 0.0 and p["speed"] == 1200.0 for p in points)
    labels = {a.name: a.labels() for a in two.axes}
    assert labels["clearance"] == ["5", "50"] and "µm" in two.axes[2].label
    assert study_spec(study=3).axes[3].labels() == ["0.1", "0.3", "1", "2", "5", "10"]
    assert "10⁹" in three.axes[3].label
    with pytest.raises(ValueError, match="study"):
        study_spec(study=4)


def test_study_live_sliders_show_the_books_units_and_take_si(cache_dir):
    grid = {"speed": [1000.0], "H": [0.0], "clearance": [5e-6, 5e-5], "contact_stiffness": [5e9], "n_balls": [9]}
    ex = web_explorer("study", study=1, grid=grid, cache=cache_dir)
    live = ex.live()
    assert live.controls["clearance"].value == pytest.approx(5.0)            # µm, not 5.0e-06
    live.update(clearance=5e-5)                                                # SI in, the stored state out
    assert live.controls["clearance"].value == pytest.approx(50.0)
    assert live.state is ex.state_data(clearance=5e-5)
    assert "δ₀ = 50 µm" in live.state["texts"]["heading"] and "k_c = 5·10⁹" in live.state["texts"]["heading"]
    # the one-valued axes keep their controls (the state gets every value) but show no slider
    assert live.fixed == {"speed", "H", "contact_stiffness", "n_balls"}
    shown = live.widget().children[0].children
    assert list(shown) == [live.controls["clearance"]]


def test_cache_returns_the_same_states_and_packing_loses_nothing(cache_dir):
    grid = {"beta": [0.25, 0.3], "gamma": [0.5], "steps_per_period": [8, 16]}
    first = web_explorer("newmark", grid=grid, cache=cache_dir)
    again = web_explorer("newmark", grid=grid, cache=cache_dir)
    for a, b in zip(first.states, again.states):
        assert a["texts"] == b["texts"]
        for name in a["series"]:
            for c in a["series"][name]:
                np.testing.assert_array_equal(a["series"][name][c], b["series"][name][c])
    for i, st in enumerate(first.states):
        for name, cols in _unpacked(first, i).items():
            for c, values in cols.items():
                np.testing.assert_allclose(values, np.asarray(st["series"][name][c], dtype=np.float32))


def test_static_html_holds_the_data_but_no_library(cache_dir):
    ex = web_explorer("newmark", grid={"beta": [0.25], "gamma": [0.5, 0.6], "steps_per_period": [8, 16]},
                      cache=cache_dir)
    page = ex.html()
    assert "rotorlab-web-explorer" in page and 'data-states="4"' in page
    assert not re.search(r"<script[^>]+src=", page)            # BokehJS comes from the book's _static
    assert "cdn" not in page.lower()
    item = json.loads(re.search(r'type="application/json" id="[^"]+">(.*?)</script>', page, re.S)
                      .group(1).replace("<\\/", "</"))
    assert item["doc"]["roots"]
    assert STATIC_NOTE.split(":")[0].format(n=4) in page


def test_live_figure_draws_the_direct_state_of_its_sliders(cache_dir):
    ex = web_explorer("newmark", grid={"beta": [0.25, 0.5], "gamma": [0.5], "steps_per_period": [8, 64]},
                      cache=cache_dir, steps_per_period=8)
    live = ex.live()
    live.update(steps_per_period=37, beta=0.3)          # off the grid: computed directly
    direct = newmark_state(0.3, 0.5, 37)
    np.testing.assert_allclose(live.sources["computed"].data["y"], direct["series"]["computed"]["y"], rtol=1e-6)
    assert live.heading.text.startswith("β = 0.300")
    with pytest.raises(ValueError, match="steps_per_period"):
        live.update(steps_per_period=500)


def test_jeffcott_states_match_the_explorer_and_the_cage_is_a_choice(cache_dir):
    grid = {"speed": [500.0, 750.0], "clearance": [2e-5], "damping_ratio": [0.02]}
    ex = web_explorer("jeffcott", grid=grid, cache=cache_dir, speed=750.0, clearance=2e-5, cage="frozen")
    assert ex.n_states == 2 + 1                    # speed x clearance, then the other cage
    for speed, cage in ((750.0, "frozen"), (750.0, "running"), (500.0, "frozen")):
        state = ex.state_data(speed=speed, cage=cage)
        resp = rl.simulate(rl.paper_jeffcott(clearance=2e-5, damping_ratio=0.02), speed, revolutions=300,
                           discard=200, cage=cage)
        np.testing.assert_allclose(state["series"]["section"]["x"], resp.poincare("disc")[:, 0] * 1e6, rtol=1e-9)
        assert state["texts"]["orbit"] == f"orbit: {rl.classify_response(resp, 'disc').label}"
    live = ex.live()
    live.update(cage="running", speed=740.0)           # off the grid: computed directly
    direct = jeffcott_state(740.0, 2e-5, 0.02, "running")
    np.testing.assert_allclose(live.sources["section"].data["y"], direct["series"]["section"]["y"], rtol=1e-6)
    assert live.titles["orbit"].text == direct["texts"]["orbit"]


def test_maneuvers_states_match_the_explorer(cache_dir):
    grid = {"kind": ["level_turn", "pull_up", "roll"], "H": [0.0, 2.0], "rate": [0.05], "speed": [1000.0]}
    ex = web_explorer("maneuvers", grid=grid, cache=cache_dir, kind="pull_up", H=2.0, rate=0.05, speed=1000.0)
    assert ex.n_states == 3 * 2
    rotor = rl.paper_rotor("table3")
    for kind, H in (("pull_up", 2.0), ("level_turn", 0.0), ("roll", 2.0)):
        maneuver = {"pull_up": rl.pull_up(H, pitch_rate=0.05), "level_turn": rl.level_turn(H, yaw_rate=0.05),
                    "roll": rl.roll(0.05)}[kind]
        state = ex.state_data(kind=kind, H=H)
        forces = np.array(list(rl.static_equilibrium(rotor, speed=1000.0, maneuver=maneuver).contact_forces.values()))
        np.testing.assert_allclose(state["series"]["load_y"]["top"], forces[:, 1], rtol=1e-12)
        np.testing.assert_allclose(state["series"]["load_x"]["top"], forces[:, 0], rtol=1e-12, atol=1e-9)
    # a pull-up at H = 2 loads the bearings (1 + H) = 3 times as much as straight flight would
    pull = ex.state_data(kind="pull_up", H=2.0)["series"]["load_y"]["top"]
    assert pull[0] == pytest.approx(465.5, abs=0.05)       # the explorer module's documented value
    with pytest.raises(ValueError, match="kind"):
        ex.index(kind="barrel_roll")


def test_bad_name_is_a_value_error():
    with pytest.raises(ValueError, match="name"):
        web_explorer("campbell")


def test_live_move_sends_all_its_changes_as_one_patch(cache_dir):
    ex = web_explorer("newmark", grid={"beta": [0.25, 0.5], "gamma": [0.5], "steps_per_period": [8, 64]},
                      cache=cache_dir, steps_per_period=8)
    live = ex.live()
    live.widget()
    sent = []
    live.model._send_patch = sent.append
    live.update(steps_per_period=37)                     # new computed, error and heading; exact unchanged
    assert len(sent) == 1
    events = json.loads(sent[0].content_json)["events"]
    changed = {e["model"]["id"] for e in events}
    assert changed == {live.sources["computed"].id, live.sources["error"].id, live.heading.id}
    live.update(steps_per_period=37)                     # nothing changes: nothing is sent
    assert len(sent) == 1


@pytest.mark.parametrize("fault", ["no texts", "half a column", "texts of fewer states"])
def test_a_grid_entry_that_does_not_hold_the_grid_is_recomputed(tmp_path, fault):
    """A cache entry with a valid checksum but the wrong layout (no texts, a short column, too few
    states) is reported and recomputed, not read into a KeyError or a misaligned figure."""
    import warnings

    from rotorlab.cache import Cache, CacheWarning
    from rotorlab.figures import explorers_web as ew

    grid = {"beta": [0.25, 1 / 6], "gamma": [0.5], "steps_per_period": [8]}
    kw = dict(grid=grid, cache=tmp_path, beta=0.25, gamma=0.5, steps_per_period=8)
    good = web_explorer("newmark", **kw)
    store = Cache(tmp_path, namespace="web_explorer")
    spec = good.spec
    values = [ew._values_at(spec, p) for p in good.points]
    key = store.key(ew._grid_inputs(spec, values))
    arrays, meta = store.load(key)
    if fault == "no texts":
        meta = {k: v for k, v in meta.items() if k != "texts"}
    elif fault == "half a column":
        name = next(iter(meta["columns"]))
        c = meta["columns"][name][0]
        arrays = dict(arrays, **{f"{name}/{c}": arrays[f"{name}/{c}"][: arrays[f"{name}/{c}"].size // 2]})
    else:
        meta = dict(meta, texts=meta["texts"][:1])
    store.save(key, arrays, meta, inputs=ew._grid_inputs(spec, values))     # a valid checksum, a wrong layout
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        again = web_explorer("newmark", **kw)
    assert any(issubclass(w.category, CacheWarning) for w in caught)
    for i in range(good.n_states):
        assert again.states[i]["texts"] == good.states[i]["texts"]
        for name, cols in good.states[i]["series"].items():
            for c, v in cols.items():
                np.testing.assert_array_equal(again.states[i]["series"][name][c], v)


def test_a_one_state_explorer_must_start_on_its_grid():
    from rotorlab.figures.explorers_states import newmark_spec
    from rotorlab.figures.explorers_web import single_state

    web = single_state(newmark_spec(steps_per_period=37), newmark_state(0.25, 0.5, 37))
    live = web.live()
    assert live.state is web.states[0] and live.controls["steps_per_period"].value == 37
    with pytest.raises(ValueError, match="base steps_per_period"):
        single_state(newmark_spec(steps_per_period=37, grid={"steps_per_period": [8, 16]}), newmark_state(0.25, 0.5, 37))
