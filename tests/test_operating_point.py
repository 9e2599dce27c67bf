"""One operating point through every solver: nothing a run depends on is dropped on the way.

Oracles: the point a rerun receives is the point of the first run, field for field; a sweep's
cache entry is recomputed when any field of its points changes; the H shorthand assembles
bitwise the loads of the closed-form level-turn functions (``maneuver_load``,
``maneuver_matrices``); a roll-rate sweep equals the direct runs it is made of.
"""
import dataclasses

import numpy as np
import pytest

import rotorlab as rl
import rotorlab.chaos as chaos
import rotorlab.classify_rotor as classify_rotor
from rotorlab import _checks
from rotorlab.cache import Cache

ROTOR = rl.paper_rotor("table3")


# ------------------------------------------------------------ the rerun keeps every setting
def test_a_reclassified_response_reruns_its_lyapunov_estimate_at_exactly_its_point(monkeypatch):
    import importlib
    simulate_module = importlib.import_module("rotorlab.simulate")      # the module, not the function

    point = rl.OperatingPoint(ROTOR, 1000.0, rl.level_turn(1.0, yaw_rate=0.1, gravity=ROTOR.gravity),
                              steps_per_rev=128, beta=0.3, gamma=0.6, maneuver_on_shaft=True)
    resp = rl.simulate(ROTOR, 1000.0, H=1.0, yaw_rate=0.1, steps_per_rev=128, beta=0.3, gamma=0.6,
                       maneuver_on_shaft=True, revolutions=60, discard=20)
    assert resp.operating_point == point                  # the loose call built the same point
    assert (resp.beta, resp.gamma, resp.steps_per_rev, resp.maneuver_on_shaft, resp.yaw_rate) == \
        (0.3, 0.6, 128, True, 0.1)
    received, ran = [], []
    original, original_run = classify_rotor.rotor_lyapunov, simulate_module.simulate_at

    def spy(*args, **kw):
        received.append((args, kw))
        return original(*args, **kw)

    def spy_run(p, *args, **kw):
        ran.append(p)
        return original_run(p, *args, **kw)

    monkeypatch.setattr(classify_rotor, "rotor_lyapunov", spy)
    monkeypatch.setattr(simulate_module, "simulate_at", spy_run)
    monkeypatch.setattr(chaos, "simulate_at", spy_run)          # the run to the start of the estimate
    looped = []

    def spy_loop(eom, *args, **kw):
        looped.append((eom, kw))
        return original_loop(eom, *args, **kw)

    original_loop = chaos.lyapunov_growth
    monkeypatch.setattr(chaos, "lyapunov_growth", spy_loop)   # the compiled loop gets the point's equations
    m = rl.classify_response(resp, "disc1", lyapunov=True, lyapunov_revolutions=10)
    assert received, f"the verdict ({m.kind}) did not ask for the exponent"
    for args, kw in received:
        assert args == (resp.operating_point,)          # the point itself, nothing loose beside it
        assert not set(kw) & {"speed", "H", "yaw_rate", "maneuver", "steps_per_rev", "solver", "beta",
                              "gamma", "maneuver_on_shaft"}
    assert ran and all(p is resp.operating_point for p in ran)   # every run at that point
    own = resp.rotor.equations_at(resp.operating_point)
    assert looped and all(np.array_equal(e.K, own.K) and np.array_equal(e.C, own.C) and
                          np.array_equal(e.f_static, own.f_static) and kw == dict(beta=0.3, gamma=0.6)
                          for e, kw in looped)
    assert m.lyapunov is not None


def test_a_ramped_maneuver_reruns_its_final_steady_point():
    entry = rl.entering_turn(1.0, yaw_rate=0.05, ramp_time=0.01)
    point = rl.OperatingPoint(ROTOR, 1000.0, entry, steps_per_rev=128, beta=0.3, gamma=0.6)
    final = point.at(float("inf"))
    assert final.maneuver.is_steady and final.maneuver.angular_velocity == entry.angular_velocity
    assert (final.steps_per_rev, final.beta, final.gamma, final.speed) == (128, 0.3, 0.6, 1000.0)
    resp = rl.simulate(point, revolutions=4, discard=1)
    assert resp.operating_point is point and resp.H == pytest.approx(1.0)


# ------------------------------------------------------------ the cache key is the point
CHANGES = {      # one change of every field of an OperatingPoint, from OperatingPoint(ROTOR, 1000.0)
    "rotor": dict(rotor=rl.paper_rotor("table3", clearance=4e-5)),
    "speed": dict(speed=1001.0),
    "maneuver": dict(maneuver=rl.level_turn(0.5)),
    "steps_per_rev": dict(steps_per_rev=128),
    "solver": dict(solver="reference"),
    "beta": dict(beta=0.3),
    "gamma": dict(gamma=0.6),
    "maneuver_on_shaft": dict(maneuver=rl.level_turn(0.5), maneuver_on_shaft=True),
    "cage": dict(cage="frozen"),
}
MANEUVER_CHANGES = dict(angular_velocity=(0.0, 0.05, 0.01), flight_speed=10.0, rotation_centre_z=0.1,
                        ramp_time=0.5, kind="level_turn", gravity=9.81, angular_acceleration=(0.0, 0.0, 1e-3))


def test_the_key_of_a_point_changes_with_every_field():
    assert set(CHANGES) == {f.name for f in dataclasses.fields(rl.OperatingPoint)}   # none forgotten
    assert set(MANEUVER_CHANGES) == {f.name for f in dataclasses.fields(rl.Maneuver)}
    store = Cache("/nonexistent-never-written")
    base = rl.OperatingPoint(ROTOR, 1000.0)
    keys = {"base": store.key({"point": base})}
    for name, change in CHANGES.items():
        keys[name] = store.key({"point": dataclasses.replace(base, **change)})
    for name, value in MANEUVER_CHANGES.items():
        if name == "ramp_time":
            m = rl.Maneuver(ramp_time=value)
        else:
            m = rl.Maneuver(**{name: value})
        keys["maneuver." + name] = store.key({"point": dataclasses.replace(base, maneuver=m)})
    assert len(set(keys.values())) == len(keys)
    assert store.key({"point": rl.OperatingPoint(rl.paper_rotor("table3"), 1000.0)}) == keys["base"]


@pytest.mark.parametrize("change", [dict(beta=0.3), dict(gamma=0.6), dict(steps_per_rev=128),
                                    dict(H=1.0, maneuver_on_shaft=True), dict(H=1.0, rate=0.1),
                                    dict(H=1.0, maneuver="pull_up"), dict(maneuver="roll", rate=1.0)],
                         ids=lambda c: ",".join(c))
def test_a_sweep_recomputes_when_a_setting_of_its_points_changes(tmp_path, change):
    run = dict(revolutions=30, discard=10, n_jobs=1, cache=tmp_path, progress=False, max_extension=0)
    base = dict(H=1.0) if "maneuver_on_shaft" in change or "rate" in change and "maneuver" not in change \
        or change.get("maneuver") == "pull_up" else {}
    first = rl.bifurcation(ROTOR, "speed", [1000.0], **base, **run)
    again = rl.bifurcation(ROTOR, "speed", [1000.0], **base, **run)
    other = rl.bifurcation(ROTOR, "speed", [1000.0], **change, **run)
    assert (first.n_computed, again.n_computed, other.n_computed) == (1, 0, 1)
    assert np.array_equal(first.points["disc1"]["x"], again.points["disc1"]["x"])
    assert not np.array_equal(first.points["disc1"]["x"], other.points["disc1"]["x"])
    p = other.points_at[0]
    assert p.speed == 1000.0 and p.rotor == ROTOR
    for name in ("beta", "gamma", "steps_per_rev", "maneuver_on_shaft"):
        if name in change:
            assert getattr(p, name) == change[name]
    if "rate" in change:
        assert max(abs(w) for w in p.maneuver.angular_velocity) == change["rate"]


# ------------------------------------------------------------ sweeps over maneuver rates
def test_a_roll_rate_sweep_is_the_direct_runs_it_is_made_of():
    rates = [0.5, 2.0]
    bif = rl.bifurcation(ROTOR, "roll_rate", rates, maneuver="roll", speed=1000.0, revolutions=40, discard=20,
                         n_jobs=1, chunk_size=2, cache=False, progress=False, max_extension=0)
    state = None
    for k, w in enumerate(rates):       # the same continuation, run by hand
        resp = rl.simulate(ROTOR, 1000.0, maneuver=rl.roll(w), revolutions=40, discard=20, initial_state=state,
                           record=["disc1"])
        state = resp.final_state
        for d in ("x", "y"):
            assert np.array_equal(bif.points["disc1"][d][k], resp.poincare("disc1", (d,))[:, 0])
        assert bif.points_at[k].maneuver == rl.roll(w)
    # the two rates do move the disc: the roll's Coriolis C_b is not a no-op
    assert not np.allclose(bif.points["disc1"]["x"][0], bif.points["disc1"]["x"][1])
    with pytest.raises(ValueError, match="roll"):
        rl.bifurcation(ROTOR, "roll_rate", rates, speed=1000.0, cache=False, progress=False)
    with pytest.raises(ValueError, match="H must be 0"):
        rl.bifurcation(ROTOR, "roll_rate", rates, maneuver="roll", H=1.0, speed=1000.0, cache=False,
                       progress=False)


def test_a_yaw_rate_sweep_is_a_load_case_not_a_rotor_parameter():
    bif = rl.bifurcation(ROTOR, "yaw_rate", [0.05, 0.1], H=1.0, speed=1000.0, revolutions=30, discard=10,
                         n_jobs=1, cache=False, progress=False, max_extension=0)
    assert [p.maneuver for p in bif.points_at] == [rl.level_turn(1.0, 0.05), rl.level_turn(1.0, 0.1)]
    assert all(p.rotor == ROTOR for p in bif.points_at)


# ------------------------------------------------------------ validated once, old calls kept
def test_H_is_validated_once_per_call(monkeypatch):
    seen = []
    real = _checks.plausible

    def counted(name, value, *args, **kw):
        seen.append(name)
        return real(name, value, *args, **kw)

    monkeypatch.setattr(_checks, "plausible", counted)
    rl.simulate(ROTOR, 1000.0, H=0.4, revolutions=2, discard=0)
    assert seen.count("H") == 1
    seen.clear()
    rl.static_equilibrium(ROTOR, 1000.0, H=0.4)
    assert seen.count("H") == 1


def test_old_calls_and_the_point_give_bitwise_the_same_results():
    point = rl.OperatingPoint.build(ROTOR, 1000.0, H=1.0)
    assert point == rl.OperatingPoint(ROTOR, 1000.0, rl.level_turn(1.0, rl.DEFAULT_YAW_RATE, gravity=9.8))
    old = rl.static_equilibrium(ROTOR, 1000.0, H=1.0)            # the old argument order (rotor, H, speed)
    for eq in (rl.static_equilibrium(point), rl.static_equilibrium(ROTOR, H=1.0, speed=1000.0),
               rl.static_equilibrium(point, cage_angle=0.0)):
        assert np.array_equal(eq.q, old.q) and eq.operating_point == point
    a = rl.simulate(ROTOR, 1000.0, H=1.0, revolutions=3, discard=1)
    b = rl.simulate(point, revolutions=3, discard=1)
    c = rl.simulate(ROTOR, 1000.0, maneuver=point.maneuver, revolutions=3, discard=1)
    assert np.array_equal(a.q_record, b.q_record) and np.array_equal(a.q_record, c.q_record)
    assert a.operating_point == b.operating_point == c.operating_point == point
    with pytest.raises(ValueError, match="not both"):
        rl.simulate(point, 1000.0, revolutions=2, discard=0)
    with pytest.raises(ValueError, match="not both"):
        rl.simulate(point, beta=0.3, revolutions=2, discard=0)
    with pytest.raises(ValueError, match="not both"):
        rl.static_equilibrium(point, H=1.0)
    with pytest.raises(ValueError, match="> 0"):
        rl.simulate(ROTOR, 0.0, revolutions=2, discard=0)


@pytest.mark.parametrize("on_shaft", [False, True])
@pytest.mark.parametrize("H, yaw", [(0.0, None), (0.0, 0.05), (1.0, None), (-2.0, -0.1)])
def test_the_general_terms_of_a_level_turn_equal_the_closed_forms_bitwise(H, yaw, on_shaft):
    eom = rl.equations_of_motion(ROTOR, 1000.0, H=H, yaw_rate=yaw, maneuver_on_shaft=on_shaft)
    C_b, K_b = rl.maneuver_matrices(ROTOR, yaw_rate=0.0 if H == 0 and yaw is None else yaw, maneuver_on_shaft=on_shaft)
    F_h = rl.maneuver_load(ROTOR, 1000.0, H=H, yaw_rate=0.0 if H == 0 and yaw is None else yaw, maneuver_on_shaft=on_shaft)
    assert np.array_equal(eom.f_static, ROTOR.gravity_vector() + F_h)
    assert np.array_equal(eom.K, ROTOR.K + K_b)
    assert np.array_equal(eom.C, ROTOR.damping_matrix(1000.0) + C_b)


def test_maneuver_on_shaft_needs_a_level_turn():
    with pytest.raises(ValueError, match="maneuver_on_shaft"):
        rl.OperatingPoint(ROTOR, 1000.0, rl.roll(1.0), maneuver_on_shaft=True)
    with pytest.raises(ValueError, match="maneuver_on_shaft"):
        rl.simulate(ROTOR, 1000.0, maneuver=rl.pull_up(1.0), maneuver_on_shaft=True)


# ------------------------------------------------------------ the yaw rate left the rotor
def test_the_yaw_rate_is_the_maneuvers_and_old_rotor_calls_say_where_it_went():
    assert rl.DEFAULT_YAW_RATE == 0.05
    assert rl.level_turn(1.0) == rl.level_turn(1.0, yaw_rate=0.05)
    assert rl.simulate(ROTOR, 1000.0, H=1.0, revolutions=2, discard=0).yaw_rate == 0.05
    with pytest.raises(TypeError, match="level_turn"):
        rl.Rotor(elements=ROTOR.elements, linear_bearings=(rl.LinearBearing(1, 1e6), rl.LinearBearing(6, 1e6)),
                 yaw_rate=0.05)
    with pytest.raises(ValueError, match="maneuver"):
        rl.paper_rotor("table3", yaw_rate=0.1)
    with pytest.raises(ValueError, match="yaw rate used to be"):      # the old positional place of yaw_rate
        rl.Rotor(ROTOR.elements, (), (rl.LinearBearing(1, 1e6), rl.LinearBearing(6, 1e6)), (), (), (0.02, 0.04),
                 "supports", 9.8, False, 0.05)
    with pytest.raises(AttributeError, match="DEFAULT_YAW_RATE"):
        ROTOR.yaw_rate
    with pytest.raises(ValueError, match="maneuver"):
        ROTOR.with_parameter("yaw_rate", 0.1)
    assert "yaw_rate" not in {f.name for f in dataclasses.fields(rl.Rotor)}
    assert not hasattr(ROTOR, "no_such_attribute")


def test_the_rotors_derived_fields_are_declared_and_not_compared():
    derived = {f.name for f in dataclasses.fields(rl.Rotor) if not f.init}
    assert {"dofs", "M", "M_rotor", "K_shaft", "K", "G", "C", "rayleigh_alpha", "rayleigh_beta",
            "damping_fit_frequencies"} <= derived
    assert all(not f.compare for f in dataclasses.fields(rl.Rotor) if not f.init)
    other = rl.paper_rotor("table3")
    assert other == ROTOR and other.K is not ROTOR.K and np.array_equal(other.K, ROTOR.K)
    changed = ROTOR.with_parameter("support_stiffness", 3e6)
    assert changed != ROTOR and not np.array_equal(changed.K, ROTOR.K)


def test_a_sweep_from_a_point_keeps_its_maneuver_and_settings():
    point = rl.OperatingPoint(ROTOR, 1000.0, rl.pull_up(1.0, 0.1), steps_per_rev=128, beta=0.3, gamma=0.6)
    run = dict(revolutions=30, discard=10, n_jobs=1, cache=False, progress=False, max_extension=0)
    bif = rl.bifurcation(point, "clearance", [4e-5, 5e-5], chunk_size=1, **run)
    assert bif.points_at == [dataclasses.replace(point, rotor=ROTOR.with_parameter("clearance", c))
                             for c in (4e-5, 5e-5)]
    direct = rl.simulate(bif.points_at[1], revolutions=30, discard=10, record=["disc1"])
    assert np.array_equal(bif.points["disc1"]["y"][1], direct.poincare("disc1", ("y",))[:, 0])
    speeds = rl.bifurcation(point, "speed", [900.0, 1000.0], chunk_size=1, **run)
    assert speeds.points_at == [dataclasses.replace(point, speed=s) for s in (900.0, 1000.0)]
    with pytest.raises(ValueError, match="not both"):
        rl.bifurcation(point, "speed", [900.0], beta=0.25 + 1e-3, **run)
    with pytest.raises(ValueError, match="maneuver"):
        rl.bifurcation(point, "H", [0.0, 1.0], **run)
