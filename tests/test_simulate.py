"""rl.simulate: against the frequency-domain solution, reference vs fast, convergence in the step,
continuation, records, failures and bad input."""
import numpy as np
import pytest

import rotorlab as rl
import rotorlab.newmark as newmark
import rotorlab.newmark_fast as newmark_fast


@pytest.fixture(scope="module")
def table3():
    return rl.paper_rotor("table3")


def test_linear_rotor_steady_state_matches_the_unbalance_response():
    rotor = rl.paper_rotor("table1", eccentricity=2e-5, eccentricity_phases=(0.0, 1.0))
    for speed in (250.0, 700.0):
        resp = rl.simulate(rotor, speed, H=0.0, revolutions=120, discard=100)
        static = rl.static_equilibrium(rotor, H=0.0, speed=speed)       # includes the yaw's gyro moment
        Q = rl.unbalance_response(rotor, [speed]).amplitudes[0]
        for part in ("disc1", "disc2", "bearing2"):
            for d in ("x", "y"):
                k = rotor.dofs.index(part, d)
                expected = static.q[k] + np.real(Q[k] * np.exp(1j * speed * resp.t))
                assert np.max(np.abs(resp.displacement(part, d) - expected)) < 0.01 * abs(Q[k])
    # a wrong phase convention would fail: shifting the prediction by a quarter turn is far off
    k = rotor.dofs.index("disc1", "y")
    shifted = static.q[k] + np.real(1j * Q[k] * np.exp(1j * speed * resp.t))
    assert np.max(np.abs(resp.displacement("disc1", "y") - shifted)) > 0.5 * abs(Q[k])


def test_reference_and_fast_agree_on_the_nonlinear_rotor(table3):
    """Over 50 revolutions at 1500 rad/s and H = 1: a regular response (a varying-compliance torus).

    Where the motion is chaotic (e.g. H = 0 at this speed) round-off differences grow
    exponentially, and no two correct solvers agree to 1e-9 for long."""
    kw = dict(speed=1500.0, H=1.0, revolutions=50, discard=0, record=["disc1", "disc2", "bearing1", "ring2"])
    ref = rl.simulate(table3, solver="reference", **kw)
    fast = rl.simulate(table3, solver="fast", **kw)
    scale = np.max(np.abs(ref.q_record), axis=0)
    assert np.max(np.abs(ref.q_record - fast.q_record) / scale) < 1e-9
    vscale = np.max(np.abs(ref.v_record), axis=0)
    assert np.max(np.abs(ref.v_record - fast.v_record) / vscale) < 1e-9
    assert np.max(np.abs(ref.final_state.q - fast.final_state.q)) < 1e-9 * np.max(np.abs(ref.final_state.q))
    assert 1 <= fast.n_newton_max <= 10 and ref.n_newton_max <= 10


def test_second_order_convergence_as_steps_per_revolution_double(table3):
    finals = {}
    for spr in (64, 128, 256, 512, 2048):
        resp = rl.simulate(table3, 1000.0, H=0.4, revolutions=5, discard=0, steps_per_rev=spr,
                           record=["disc1"])
        finals[spr] = resp.final_state.q
    scale = np.max(np.abs(finals[2048]))
    err = [np.max(np.abs(finals[s] - finals[2048])) / scale for s in (64, 128, 256, 512)]
    ratios = np.array(err[:-1]) / np.array(err[1:])
    assert np.all(ratios > 3.5) and np.all(ratios < 5.0), ratios
    assert err[2] < 2e-3            # the book's 256 steps per revolution


def test_continuation_from_final_state_equals_one_long_run(table3):
    kw = dict(speed=1500.0, H=0.4, discard=0, record=["disc1"])
    whole = rl.simulate(table3, revolutions=12, **kw)
    first = rl.simulate(table3, revolutions=5, **kw)
    rest = rl.simulate(table3, revolutions=7, initial_state=first.final_state, **kw)
    joined = np.concatenate([first.q_record, rest.q_record])
    assert np.max(np.abs(joined - whole.q_record)) < 1e-8 * np.max(np.abs(whole.q_record))
    cage = table3.ball_bearings[0].cage_speed(1500.0) * 12 * 2 * np.pi / 1500.0
    assert np.cos(rest.final_state.cage_angle) == pytest.approx(np.cos(cage), abs=1e-9)


def test_records_poincare_decimation_and_parts(table3):
    spr = 64
    resp = rl.simulate(table3, 1200.0, H=1.0, revolutions=8, discard=3, steps_per_rev=spr)
    assert len(resp.t) == 5 * spr
    assert resp.t[0] == pytest.approx(3 * 2 * np.pi / 1200.0)
    assert np.allclose(np.diff(resp.t), resp.dt)
    p = resp.poincare("disc2", directions=("x", "y"))
    assert p.shape == (5, 2)
    assert np.array_equal(p[:, 0], resp.displacement("disc2", "x")[::spr])
    assert np.array_equal(resp.strobe("disc2", every=2)[:, 1], p[::2, 1])
    assert np.array_equal(resp.poincare("disc2", ("y",), quantity="velocity")[:, 0],
                          resp.velocity("disc2", "y")[::spr])
    assert np.array_equal(resp.displacement("node5", "theta_x"), resp.displacement("disc2", "theta_x"))
    thin = rl.simulate(table3, 1200.0, H=1.0, revolutions=8, discard=3, steps_per_rev=spr, decimate=5,
                       record=["disc2", "ring1"])
    assert np.array_equal(thin.displacement("disc2", "y"), resp.displacement("disc2", "y")[::5])
    assert np.array_equal(thin.poincare("disc2"), p)                     # kept regardless of decimation
    assert np.array_equal(thin.final_state.q, resp.final_state.q)
    assert thin.q_record.shape[1] == 6                                   # 4 node DOFs + 2 ring DOFs
    with pytest.raises(ValueError, match="not recorded"):
        thin.displacement("disc1", "x")


def test_linear_rotor_and_state_round_trip():
    rotor = rl.paper_rotor("table1", eccentricity=1e-5)
    resp = rl.simulate(rotor, 500.0, revolutions=3, discard=1, steps_per_rev=32)
    assert resp.n_newton_max == 0
    again = rl.simulate(rotor, 500.0, revolutions=2, discard=0, steps_per_rev=32,
                        initial_state=rl.State(resp.final_state.q, resp.final_state.v, 0.0))
    assert np.all(np.isfinite(again.q_record))


def test_newton_failure_raises_with_step_time_and_residual(table3, monkeypatch):
    monkeypatch.setattr(newmark_fast, "NEWTON_MAX_ITER", 1)
    with pytest.raises(rl.ConvergenceError, match=r"step 1 \(t = .* s\).*residual"):
        rl.simulate(table3, 1000.0, revolutions=2, discard=0)
    monkeypatch.setattr(newmark, "NEWTON_MAX_ITER", 1)
    with pytest.raises(rl.ConvergenceError, match=r"step 1 \(t = .* s\).*residual"):
        rl.simulate(table3, 1000.0, revolutions=1, discard=0, steps_per_rev=32, solver="reference")


def test_non_finite_state_raises_instead_of_returning_nan(table3):
    eq = rl.static_equilibrium(table3)
    v = np.zeros(table3.n_dof)
    v[table3.dofs.index("disc1", "x")] = 1e300                  # finite, but overflows at once
    for solver in ("fast", "reference"):
        with pytest.raises(rl.ConvergenceError, match="no longer finite"):
            rl.simulate(table3, 1000.0, revolutions=1, discard=0, steps_per_rev=32, solver=solver,
                        initial_state=rl.State(eq.q, v, 0.0))


@pytest.mark.parametrize("kwargs, name", [
    (dict(speed=0.0), "speed"),
    (dict(speed=-100.0), "speed"),
    (dict(speed=float("nan")), "speed"),
    (dict(speed=float("inf")), "speed"),
    (dict(H=float("nan")), "H"),
    (dict(H=1.0, yaw_rate=0.0), "yaw_rate"),
    (dict(yaw_rate=float("inf")), "yaw_rate"),
    (dict(steps_per_rev=16), "steps_per_rev"),          # below 8 steps per varying-compliance period
    (dict(steps_per_rev=100.5), "steps_per_rev"),
    (dict(revolutions=0), "revolutions"),
    (dict(revolutions=10, discard=10), "discard"),
    (dict(discard=-1), "discard"),
    (dict(decimate=0), "decimate"),
    (dict(solver="rk4"), "solver"),
    (dict(record=["disc9"]), "part"),
    (dict(beta=0.0), "beta"),
    (dict(gamma=0.3), "gamma"),
    (dict(initial_state=rl.State(np.zeros(3), np.zeros(3))), "initial_state"),
])
def test_bad_input_raises_value_error_naming_the_parameter(table3, kwargs, name):
    args = dict(speed=1000.0, H=0.0, revolutions=3, discard=1)
    args.update(kwargs)
    speed = args.pop("speed")
    with pytest.raises(ValueError, match=name):
        rl.simulate(table3, speed, **args)


def test_state_validation():
    with pytest.raises(ValueError, match="q"):
        rl.State(np.array([np.nan, 0.0]), np.zeros(2))
    with pytest.raises(ValueError, match="same shape"):
        rl.State(np.zeros(2), np.zeros(3))
    with pytest.raises(ValueError, match="cage_angle"):
        rl.State(np.zeros(2), np.zeros(2), float("nan"))
    assert rl.min_steps_per_rev(rl.paper_rotor("table3", n_balls=30)) == 76
