"""The solvers' contract (rotorlab.model.Model) and the one runner both models go through.

Oracles: the Newmark kernel called by hand on a model's own equations from its own rest state
(what the Jeffcott rotor's private runner did before it went), the static equilibrium as a fixed
point of the frozen-cage, balanced rotor, and the race gap's geometry.
"""
import importlib

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.jeffcott import JeffcottRotor, paper_jeffcott
from rotorlab.model import MEMBERS, Model, missing
from rotorlab.newmark import RecordPlan, newmark_reference
from rotorlab.newmark_fast import newmark_fast
from rotorlab.operating_point import CAGES, DEFAULT_STEPS_PER_REV, SOLVER_NAMES
from rotorlab.runner import SOLVERS

MODELS = [rl.paper_rotor("table3"), rl.paper_rotor("table1"), paper_jeffcott(),
          JeffcottRotor(mass=10.0, stiffness=1e6)]


@pytest.mark.parametrize("model", MODELS, ids=lambda m: m.name)
def test_both_models_fill_the_contract(model):
    assert isinstance(model, Model) and missing(model) == []
    point = rl.OperatingPoint(model, 800.0)
    eom = model.equations_at(point)
    assert eom.operating_point is point and eom.M.shape == (model.n_dof, model.n_dof)
    covered = sorted({int(k) for p in model.dofs.parts for k in model.dofs.indices(p)})   # parts may share a node
    assert covered == list(range(model.n_dof)) and isinstance(model.dofs.label(model.n_dof - 1), str)
    model.check_displacement(eom, np.zeros(model.n_dof))          # centred: within every gap


def test_the_jeffcott_rotor_and_the_contract_are_public():
    assert rl.paper_jeffcott is paper_jeffcott and rl.JeffcottRotor is JeffcottRotor and rl.Model is Model


def test_an_object_without_the_contract_is_told_what_it_lacks():
    assert missing(object()) == list(MEMBERS)
    assert not isinstance(object(), Model)


def _by_hand(rotor, speed, revolutions, discard, steps, cage="running", solver="fast"):
    """Today's Jeffcott runner, written out: its equations, its static state, the kernel."""
    eom = rotor.equations(speed, cage)
    start = rotor.static_state()
    dt = 2.0 * np.pi / speed / steps
    plan = RecordPlan(n_steps=revolutions * steps, start=discard * steps, decimate=1, steps_per_rev=steps,
                      first_rev=discard)
    run = newmark_fast if solver == "fast" else newmark_reference
    return run(eom, start.q, start.v, start.cage_angles(len(eom.contacts)), dt, plan, 0.25, 0.5)


@pytest.mark.parametrize("rotor, speed, kw", [
    (rl.paper_jeffcott(), 800.0, {}),                                          # the defaults: 300/200 at 128
    (paper_jeffcott(clearance=5e-6), 500.0, dict(revolutions=60, discard=50, cage="frozen")),
    (paper_jeffcott(), 900.0, dict(revolutions=4, discard=0, solver="reference")),
    (JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.05, eccentricity=1e-5), 150.0,
     dict(revolutions=50, discard=40)),
], ids=["default", "frozen", "reference", "linear"])
def test_rl_simulate_runs_the_jeffcott_rotor_bitwise_as_the_kernel(rotor, speed, kw):
    resp = rl.simulate(rotor, speed, **kw)
    assert resp.steps_per_rev == rotor.default_steps_per_rev == 128
    out = _by_hand(rotor, speed, kw.get("revolutions", 300), kw.get("discard", 200), 128,
                   kw.get("cage", "running"), kw.get("solver", "fast"))
    assert np.array_equal(resp.q_record, out.q_record) and np.array_equal(resp.v_record, out.v_record)
    assert np.array_equal(resp.q_per_rev, out.q_per_rev) and np.array_equal(resp.final_state.q, out.q)
    assert resp.operating_point.cage == kw.get("cage", "running") and resp.rotor is rotor


def test_the_cage_setting_is_part_of_the_point():
    rotor = rl.paper_rotor("table3", eccentricity=0.0)
    running = rl.OperatingPoint(rotor, 1000.0)
    frozen = rl.OperatingPoint(rotor, 1000.0, cage="frozen")
    assert running != frozen and running.cage == "running" and CAGES == ("running", "frozen")
    assert [c.cage_speed for c in rotor.equations_at(frozen).contacts] == [0.0, 0.0]
    assert [c.cage_speed for c in rotor.equations_at(running).contacts] == \
        [b.cage_speed(1000.0) for b in rotor.ball_bearings]
    # balanced, straight flight, balls held: the static equilibrium is a fixed point of the run
    resp = rl.simulate(frozen, revolutions=3, discard=0, record=["disc1"])
    assert np.ptp(resp.q_record, axis=0).max() < 1e-12
    with pytest.raises(ValueError, match="cage"):
        rl.OperatingPoint(rotor, 1000.0, cage="spinning")


def test_the_defaults_are_the_models_and_the_solvers_are_one_registry():
    assert rl.OperatingPoint(rl.paper_rotor("table3"), 1000.0).steps_per_rev == DEFAULT_STEPS_PER_REV == 256
    assert rl.OperatingPoint(paper_jeffcott(), 1000.0).steps_per_rev == 128
    assert tuple(SOLVERS) == SOLVER_NAMES
    with pytest.raises(ValueError, match="solver"):
        rl.OperatingPoint(paper_jeffcott(), 1000.0, solver="rk4")


def test_the_jeffcott_rotor_refuses_a_maneuver_it_has_no_terms_for():
    with pytest.raises(ValueError, match="straight flight"):
        rl.simulate(paper_jeffcott(), 800.0, H=1.0, revolutions=2, discard=0)


def test_the_jeffcott_race_gap_check_is_the_bearing_geometry():
    rotor = paper_jeffcott()
    gap = rotor.bearing.outer_race_radius - rotor.bearing.inner_race_radius
    q = np.zeros(6)
    q[2] = gap * (1 - 1e-9)                                   # the journal just inside the gap
    rotor.check_displacement(None, q)
    q[2] = gap * (1 + 1e-9)
    with pytest.raises(ValueError, match="race gap"):
        rotor.check_displacement(None, q, "at t = 1 s")
    JeffcottRotor(mass=1.0, stiffness=1.0).check_displacement(None, np.array([1e3, 1e3]))   # no bearing, no gap


def test_the_lyapunov_rerun_of_a_jeffcott_response_goes_through_the_shared_runner(monkeypatch):
    """Oracle: the largest exponent of the damped linear Jeffcott rotor is -zeta omega_n."""
    simulate_module = importlib.import_module("rotorlab.simulate")    # the module, not rl.simulate

    rotor = JeffcottRotor(mass=10.0, stiffness=1e6, damping_ratio=0.05, eccentricity=1e-5)
    est = rl.rotor_lyapunov(rotor, 150.0, revolutions=200, discard=1, steps_per_rev=256)   # O(dt^2) from -zeta omega_n
    assert est.exponent == pytest.approx(-rotor.damping_ratio * rotor.natural_frequencies()[0], rel=5e-3)
    ran, original = [], simulate_module.simulate_at

    def spy(point, *args, **kw):
        ran.append(point)
        return original(point, *args, **kw)

    monkeypatch.setattr(simulate_module, "simulate_at", spy)
    monkeypatch.setattr(rl.chaos, "simulate_at", spy)             # the run to the start of the estimate
    resp = rl.simulate(paper_jeffcott(), 800.0, revolutions=200, discard=150)
    m = rl.classify_response(resp, "disc", lyapunov=True, lyapunov_revolutions=20)
    assert m.lyapunov is not None and ran and all(p is resp.operating_point for p in ran)
