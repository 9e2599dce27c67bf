"""The public boundary, module by module: every hostile input of issue 19's classes gets a
``ValueError`` that names the parameter (and, for a range, states it), and no entry point accepts
what another refuses.

``BOUNDARY`` maps a module to its cases ``(case, call, name the message must contain)``;
``benchmarks/probe_inputs.py`` counts the same table (clear / unclear / silent / hang).
"""
from __future__ import annotations

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import cache as cache_module
from rotorlab import classify_rotor, elements, floquet, identification, maneuvers, ode_reference, paper_audit
from rotorlab._checks import angles
from rotorlab.assembly import rayleigh_coefficients
from rotorlab.modal import contact_linearization
from rotorlab.newmark import oscillator_equations


def t3(**kw):
    return rl.paper_rotor("table3", **kw)


class HalfModel:
    """An object with a DOF map and nothing else: not a model."""
    dofs = None
    n_dof = 3


def _duffing():
    return oscillator_equations(mass=1.0, damping=0.1, stiffness=1.0, force=1.0, frequency=1.0)


def _web(name, **kw):
    from rotorlab.figures.explorers_web import web_explorer
    return web_explorer(name, **kw)


Z1 = np.array([0.0, 0.0])
STATE1 = rl.State(np.zeros(1), np.zeros(1))
TURN = rl.level_turn(0.5)

BOUNDARY = {
    "maneuvers": [
        ("level_turn yaw_rate=500 (simulate refuses it too)", lambda: rl.level_turn(0.5, yaw_rate=500.0), "yaw_rate"),
        ("level_turn yaw_rate as a string", lambda: rl.level_turn(0.5, yaw_rate="0.1"), "yaw_rate"),
        ("level_turn yaw_rate=True", lambda: rl.level_turn(0.5, yaw_rate=True), "yaw_rate"),
        ("level_turn gravity NaN, named as gravity", lambda: rl.level_turn(0.5, gravity=float("nan")), "gravity"),
        ("pull_up pitch_rate=-300", lambda: rl.pull_up(0.5, pitch_rate=-300.0), "pitch_rate"),
        ("roll rate as a string", lambda: rl.roll("1"), "rate"),
        ("entering_turn ramp_time as a string", lambda: rl.entering_turn(0.5, ramp_time="1"), "ramp_time"),
        ("entering_turn ramp_time NaN", lambda: rl.entering_turn(0.5, ramp_time=float("nan")), "ramp_time"),
        ("Maneuver angular_velocity of 500 rad/s", lambda: rl.Maneuver((0.0, 500.0, 0.0)), "angular_velocity[y]"),
        ("Maneuver flight_speed NaN", lambda: rl.Maneuver(flight_speed=float("nan")), "flight_speed"),
        ("Maneuver ramp_time=True", lambda: rl.Maneuver(ramp_time=True), "ramp_time"),
        ("maneuver_terms at speed -5", lambda: rl.maneuver_terms(t3(), TURN, -5.0), "speed"),
        ("maneuver_terms at speed 1e9", lambda: rl.maneuver_terms(t3(), TURN, 1e9), "speed"),
        ("maneuver_terms on a half model", lambda: rl.maneuver_terms(HalfModel(), TURN, 1000.0), "rotor"),
    ],
    "operating_point / simulate": [
        ("simulate on an object that is not a model", lambda: rl.simulate(HalfModel(), 1000.0), "rotor"),
        ("static_equilibrium on an object that is not a model", lambda: rl.static_equilibrium(HalfModel(), 1000.0),
         "rotor"),
        ("simulate yaw_rate as a string", lambda: rl.simulate(t3(), 1000.0, H=0.5, yaw_rate="0.05"), "yaw_rate"),
        ("simulate initial_state of the wrong type", lambda: rl.simulate(t3(), 1000.0, initial_state="rest"),
         "initial_state"),
    ],
    "elements / assembly": [
        ("ShaftElement of absurd size", lambda: rl.ShaftElement(length=1e200, outer_radius=1e200), "length"),
        ("ShaftElement outer_radius 1e200", lambda: rl.ShaftElement(length=0.1, outer_radius=1e200), "outer_radius"),
        ("ShaftElement youngs_modulus 1e300", lambda: rl.ShaftElement(0.1, 0.02, youngs_modulus=1e300),
         "youngs_modulus"),
        ("cowper_shear_coefficient inner > outer", lambda: elements.cowper_shear_coefficient(0.01, 0.02),
         "inner_radius"),
        ("cowper_shear_coefficient outer as a string", lambda: elements.cowper_shear_coefficient("0.02"),
         "outer_radius"),
        ("rayleigh_coefficients at 1e308 rad/s", lambda: rayleigh_coefficients(0.02, 0.02, 1e308, 2e308), "omega_1"),
        ("damping_basis of 1e308 rad/s", lambda: t3(damping_basis=(1e308, 2e308)), "damping_basis"),
    ],
    "response": [
        ("a State with three cage angles on two bearings", lambda: rl.State(np.zeros(2), np.zeros(2),
                                                                           (0.1, 0.2, 0.3)).cage_angles(2),
         "cage_angle"),
    ],
    "classify_rotor": [
        ("classify_strobe negative rtol", lambda: rl.classify_strobe(np.random.default_rng(0).random((200, 2)),
                                                                     rtol=-1.0), "rtol"),
        ("classify_strobe vc='yes'", lambda: rl.classify_strobe(np.ones((200, 2)), vc="yes"), "vc"),
        ("classify_strobe negative vc_tolerance", lambda: rl.classify_strobe(np.ones((200, 2)), vc_ratio=2.8,
                                                                             vc_tolerance=-0.1), "vc_tolerance"),
        ("classify_strobe vc_ratio 0", lambda: rl.classify_strobe(np.ones((200, 2)), vc_ratio=0.0), "vc_ratio"),
    ],
    "floquet": [
        ("period_map with three cage angles for no bearing", lambda: floquet.period_map(_duffing(), Z1,
                                                                                       cage_angles=[0.1, 0.2, 0.3]),
         "cage_angles"),
        ("period_map jacobian='no'", lambda: floquet.period_map(_duffing(), Z1, jacobian="no"), "jacobian"),
        ("lyapunov_exponents with a short q0", lambda: floquet.lyapunov_exponents(_duffing(), [0.0, 1.0], [0.0],
                                                                                 revolutions=2), "q0"),
        ("lyapunov_exponents with an unknown solver", lambda: floquet.lyapunov_exponents(_duffing(), [0.0], [0.0],
                                                                                        solver="rk4"), "solver"),
        ("newmark_tangent with a path of the wrong width", lambda: floquet.newmark_tangent(
            _duffing(), np.zeros((3, 2)), 1e-2, np.eye(2)), "q_path"),
        ("newmark_tangent at dt = 0 (a ZeroDivisionError before)", lambda: floquet.newmark_tangent(
            _duffing(), np.zeros((3, 1)), 0.0, np.eye(2)), "dt"),
        ("newmark_tangent with vectors of the wrong height", lambda: floquet.newmark_tangent(
            _duffing(), np.zeros((3, 1)), 1e-2, np.eye(3)), "vectors"),
        ("period_map given a Rotor, not its equations", lambda: floquet.period_map(t3(), np.zeros(56)), "eom"),
        ("lyapunov_exponents given a Rotor", lambda: floquet.lyapunov_exponents(t3(), np.zeros(28), np.zeros(28)),
         "eom"),
        ("follow no values", lambda: floquet.follow(lambda s: _duffing(), [], Z1), "values"),
        ("name_crossing of NaN", lambda: floquet.name_crossing(complex(np.nan, 0.0)), "multiplier"),
        ("name_crossing of a string", lambda: floquet.name_crossing("x"), "multiplier"),
    ],
    "ode_reference": [
        ("integrate_revolutions from a string", lambda: ode_reference.integrate_revolutions(_duffing(), "rest", 1),
         "state"),
        ("integrate_revolutions from a state of the wrong size", lambda: ode_reference.integrate_revolutions(
            _duffing(), rl.State(np.zeros(3), np.zeros(3)), 1), "state"),
        ("integrate_revolutions unknown method", lambda: ode_reference.integrate_revolutions(
            _duffing(), STATE1, 1, method="rk4"), "method"),
        ("integrate_revolutions cache='yes'", lambda: ode_reference.integrate_revolutions(
            _duffing(), STATE1, 1, cache="yes"), "cache"),
    ],
    "sweeps / cache": [
        ("bifurcation(cache=123)", lambda: rl.bifurcation(t3(), "speed", [1000.0], revolutions=40, discard=20,
                                                          cache=123, n_jobs=1, progress=False), "cache"),
        ("Cache(directory=5)", lambda: rl.Cache(5), "directory"),
        ("store_for(2.5)", lambda: cache_module.store_for(2.5), "cache"),
    ],
    "figures.explorers_web": [
        ("web_explorer of an unknown kind", lambda: _web("nope"), "name"),
        ("web_explorer with a misspelt grid name", lambda: _web("modal", grid={"speeds": [1.0, 2.0]}), "grid key"),
        ("web_explorer with an empty grid", lambda: _web("modal", grid={"speed": []}), "grid['speed']"),
    ],
    "paper_audit": [
        ("judge with a claim's key", lambda: paper_audit.judge(None, "F7-p1"), "claim"),
        ("as_verdict of an unknown verdict", lambda: paper_audit.as_verdict(paper_audit.claims_of("Fig. 7")[0], "maybe",
                                                                             ""), "verdict"),
        ("claims_of an unknown figure", lambda: paper_audit.claims_of("Fig. 20"), "source"),
    ],
    "identification": [
        ("setting_text of an unknown setting", lambda: identification.setting_text("speed", 1.0), "name"),
        ("setting_text of NaN", lambda: identification.setting_text("gravity", float("nan")), "value"),
        ("heldout_score of a table not held out", lambda: identification.heldout_score({"heldout": {}}, "x", "Table 5"),
         "source"),
        ("heldout_score of Table 7 at an unknown speed",
         lambda: identification.heldout_score({"heldout": {}}, "x", "Table 7", speed=1200.0), "speed"),
    ],
    "_checks": [
        ("angles of shape (2, 2)", lambda: angles("cage_angles", np.zeros((2, 2)), 2), "cage_angles"),
        ("angles NaN", lambda: angles("cage_angles", float("nan"), 2), "cage_angles"),
    ],
}

CASES = [(module, *case) for module, cases in BOUNDARY.items() for case in cases]


@pytest.mark.parametrize("module,case,call,name", CASES, ids=[f"{c[0]}: {c[1]}" for c in CASES])
def test_hostile_input_gets_a_value_error_naming_the_parameter(module, case, call, name):
    with pytest.raises(ValueError) as info:
        call()
    assert name in str(info.value), str(info.value)
    if "plausible range" in str(info.value):
        assert " must lie in [" in str(info.value)          # ... and its allowed range


def test_one_range_for_a_rate_whichever_entry_point():
    """level_turn, pull_up, roll, Maneuver and simulate accept and refuse the same rates."""
    low, high = rl._checks.PLAUSIBLE["rate"][:2]
    assert rl._checks.PLAUSIBLE["yaw_rate"][:2] == (low, high)
    for rate, ok in ((0.99 * high, True), (1.01 * high, False), (0.99 * low, True), (1.01 * low, False)):
        makers = [lambda: rl.level_turn(0.5, yaw_rate=rate), lambda: rl.pull_up(0.5, pitch_rate=rate),
                  lambda: rl.roll(rate), lambda: rl.Maneuver((rate, 0.0, 0.0)),
                  lambda: rl.OperatingPoint.build(t3(), 1000.0, H=0.5, yaw_rate=rate)]
        for make in makers:
            if ok:
                make()
            else:
                with pytest.raises(ValueError, match=r"rate|angular_velocity"):
                    make()


def test_strings_are_not_numbers_anywhere():
    for call in (lambda: rl.level_turn("0.5"), lambda: t3(clearance="5e-6"),
                 lambda: rl.simulate(t3(), "1000", revolutions=20, discard=10)):
        with pytest.raises(ValueError, match="real number"):
            call()


def test_the_models_pass_the_boundary():
    """The boundary refuses what lacks the model contract, never a model."""
    rl._checks.rotor("rotor", t3())
    rl._checks.rotor("rotor", rl.paper_jeffcott())
    with pytest.raises(ValueError, match="lacks ball_bearings"):
        rl._checks.rotor("rotor", HalfModel())


def test_store_for_resolves_every_legitimate_cache_option(tmp_path):
    assert cache_module.store_for(False) is None and cache_module.store_for(None) is None
    assert cache_module.store_for(True).root == cache_module.default_directory()
    assert cache_module.store_for(str(tmp_path)).root == tmp_path
    c = rl.Cache(tmp_path)
    assert cache_module.store_for(c) is c


@pytest.mark.parametrize("call, example", [
    (lambda: rl.simulate(t3(), 1000.0, 0.4), "simulate(rotor, 1000.0, H=0.5"),
    (lambda: rl.static_equilibrium(t3(), 0.4, 1000.0), "static_equilibrium(rotor, 1000.0, H=0.5)"),
    (lambda: rl.maneuver_load(t3(), 0.4, 1000.0), "maneuver_load(rotor, 1000.0, H=0.5)"),
    (lambda: rl.equations_of_motion(t3(), 1000.0, 0.4), "equations_of_motion(rotor, 1000.0, H=0.5)"),
    (lambda: rl.maneuver_matrices(t3(), 0.05), "maneuver_matrices(rotor, yaw_rate=0.05)"),
    (lambda: contact_linearization(t3(), 0.4, 1000.0), "contact_linearization(rotor, 1000.0, H=0.5)"),
])
def test_an_old_positional_call_is_told_how_to_call_now(call, example):
    """The options after the model and the speed are keyword-only, in one order everywhere."""
    with pytest.raises(TypeError, match="by position and every option by keyword") as info:
        call()
    assert example in str(info.value)


def test_the_new_order_is_the_same_everywhere():
    """simulate, static_equilibrium, maneuver_load, equations_of_motion and contact_linearization:
    (model, speed, *, H=...) -- the same equilibrium whichever way it is reached."""
    rotor = t3()
    a = rl.static_equilibrium(rotor, 1000.0, H=0.4)
    b = rl.static_equilibrium(rl.OperatingPoint.build(rotor, 1000.0, H=0.4))
    assert np.array_equal(a.q, b.q)
    f = rl.maneuver_load(rotor, 1000.0, H=0.4)              # f_static = gravity + the maneuver load
    turn, straight = rl.equations_of_motion(rotor, 1000.0, H=0.4), rl.equations_of_motion(rotor, 1000.0)
    assert np.allclose(turn.f_static - straight.f_static, f, rtol=1e-12, atol=1e-12)
    assert np.abs(f).max() > 1.0


def test_all_names_the_public_api_exactly():
    """``rotorlab.__all__`` lists every public name the package imports at its top, and nothing else."""
    import inspect
    public = {name for name, value in vars(rl).items()
              if not name.startswith("_") and not inspect.ismodule(value)}
    listed_modules = {name for name in rl.__all__ if inspect.ismodule(getattr(rl, name))}
    assert listed_modules == {"plotting"}                     # the one sub-module the face names
    assert set(rl.__all__) - {"__version__"} - listed_modules == public
    assert len(rl.__all__) == len(set(rl.__all__))
    assert all(hasattr(rl, name) for name in rl.__all__)


def test_modal_takes_an_operating_point_and_the_speed_sweeps_say_why_not():
    rotor = t3()
    point = rl.OperatingPoint.build(rotor, 1000.0, H=0.4)
    a, b = rl.modal(point, n_modes=4), rl.modal(rotor, 1000.0, n_modes=4, H=0.4)
    assert np.array_equal(a.eigenvalues, b.eigenvalues)
    with pytest.raises(ValueError, match="operating point alone"):
        rl.modal(point, 1000.0)
    with pytest.raises(ValueError, match="level turn at the default yaw rate"):
        rl.modal(rl.OperatingPoint.build(rotor, 1000.0, maneuver=rl.pull_up(0.5)))
    with pytest.raises(TypeError, match="call it as modal"):
        rl.modal(rotor, 1000.0, 4)
    for f in (rl.campbell, rl.critical_speeds, rl.unbalance_response):
        assert "not an :class:`rotorlab.OperatingPoint`" in f.__doc__
    with pytest.raises(TypeError, match="by keyword"):
        rl.campbell(rotor, [0.0, 100.0], 4)
