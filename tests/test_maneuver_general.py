"""The general base motion (any angular velocity W(t), flight speed V) of rotorlab.maneuver_derivation:
its level-turn special case, and an independent route: Newton-Euler in an inertial frame, with the
base's attitude integrated numerically and the kinematics differentiated by finite differences."""
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from rotorlab import maneuver_derivation as md


def test_general_terms_reduce_to_the_level_turn():
    level = {md.omega_x: 0, md.omega_z: 0, md.alpha_x: 0, md.alpha_y: 0, md.alpha_z: 0}
    for general, turn in ((md.general_disc_terms(), md.disc_terms()),
                          (md.general_point_mass_terms(), md.point_mass_terms())):
        for G, T in zip(general, turn):
            assert (G.subs(level) - T).applyfunc(sp.simplify).is_zero_matrix


def _skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def _rot(axis, a):
    c, s = np.cos(a), np.sin(a)
    if axis == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _base_motion(W0, alpha, V, times):
    """Attitude R(t) (R' = R [W(t)]x, W = W0 + alpha t) and origin O(t) (O' = R V e_z), R(0) = I."""
    def rhs(t, y):
        R = y[:9].reshape(3, 3)
        return np.concatenate([(R @ _skew(W0 + alpha * t)).ravel(), R @ np.array([0.0, 0.0, V])])

    y0 = np.concatenate([np.eye(3).ravel(), np.zeros(3)])
    out = {}
    for sign in (1.0, -1.0):
        ts = times[sign * times >= 0]
        ts = ts[np.argsort(np.abs(ts))]
        sol = solve_ivp(rhs, (0.0, ts[-1]), y0, t_eval=ts, method="DOP853", rtol=1e-13, atol=1e-15)
        for tk, yk in zip(ts, sol.y.T):
            out[round(tk, 14)] = yk
    return [out[round(tk, 14)] for tk in times]


# 7-point central stencils (sixth order)
D1 = np.array([-1, 9, -45, 0, 45, -9, 1]) / 60.0
D2 = np.array([2, -27, 270, -490, 270, -27, 2]) / 180.0


def _inertial_lhs(params, q, v, a, h=2e-3):
    """Generalised inertia forces d/dt dT/dq' - dT/dq of the disc, from Newton-Euler in inertial axes.

    Translation: ``m p''`` projected on the base's x, y (R(0) = I).  Rotation: the rate of the
    inertial angular momentum, projected on the axes of theta_x (e_x) and theta_y (R_x(theta_x) e_y).
    """
    m, Jd, Jp, Om, V, zd = (params[k] for k in ("m", "J_d", "J_p", "Omega", "V", "z_d"))
    W0, alpha = params["W"], params["alpha"]
    k7 = np.arange(-3, 4)
    times = np.arange(-6, 7) * h
    base = dict(zip(np.round(times, 14), _base_motion(W0, alpha, V, times)))

    def state(tk):
        y = base[round(tk, 14)]
        R, O = y[:9].reshape(3, 3), y[9:]
        c = q + v * tk + a * tk**2 / 2
        p = O + R @ np.array([c[0], c[1], zd])
        Q = R @ _rot("x", c[2]) @ _rot("y", c[3]) @ _rot("z", Om * tk)
        return p, Q

    P = {round(tk, 14): state(tk) for tk in times}
    p_dd = sum(w * P[round(k * h, 14)][0] for w, k in zip(D2, k7)) / h**2
    f = m * p_dd[:2]

    def momentum(tk):          # L = Q I w_body, [w_body]x = Q^T Q'
        Qd = sum(w * P[round(tk + k * h, 14)][1] for w, k in zip(D1, k7)) / h
        Q = P[round(tk, 14)][1]
        S = Q.T @ Qd
        w_body = np.array([S[2, 1], S[0, 2], S[1, 0]])
        return Q @ (np.diag([Jd, Jd, Jp]) @ w_body)

    Ld = sum(w * momentum(k * h) for w, k in zip(D1, k7)) / h
    moment = np.array([Ld @ np.array([1.0, 0, 0]), Ld @ (_rot("x", q[2]) @ np.array([0, 1.0, 0]))])
    return np.concatenate([f, moment])


def _symbolic(params):
    vals = dict(m=params["m"], J_d=params["J_d"], J_p=params["J_p"], Omega=params["Omega"], V=params["V"],
                z_d=params["z_d"], omega_x=params["W"][0], omega_y=params["W"][1], omega_z=params["W"][2],
                alpha_x=params["alpha"][0], alpha_y=params["alpha"][1], alpha_z=params["alpha"][2])
    return [md.numeric(X, **vals) for X in md.general_disc_equations()]


@pytest.mark.parametrize("W, alpha", [((0.0, 0.0, 1.0), (0.0, 0.0, 0.0)),          # roll
                                      ((-0.3, 0.0, 0.0), (0.0, 0.0, 0.0)),         # pull-up
                                      ((0.4, -0.7, 0.9), (0.5, -0.2, 0.8))])       # all at once, W(t)
def test_general_disc_equations_match_newton_euler_in_inertial_axes(W, alpha):
    params = dict(m=15.0, J_d=0.0375, J_p=0.075, Omega=30.0, V=50.0, z_d=0.35,
                  W=np.array(W, float), alpha=np.array(alpha, float))
    M, C, K, F = _symbolic(params)
    zero = np.zeros(4)
    lhs0 = _inertial_lhs(params, zero, zero, zero)
    scale = np.abs(F).max() + 1.0
    assert np.allclose(-lhs0, F.ravel(), rtol=0, atol=1e-7 * scale)
    eps = 1e-5
    for name, X in (("q", K), ("v", C), ("a", M)):
        J = np.zeros((4, 4))
        for j in range(4):
            d = np.zeros(4)
            d[j] = eps
            args = {"q": zero, "v": zero, "a": zero}
            plus = dict(args, **{name: d})
            minus = dict(args, **{name: -d})
            J[:, j] = (_inertial_lhs(params, **plus) - _inertial_lhs(params, **minus)) / (2 * eps)
        assert np.allclose(J, X, rtol=0, atol=1e-6 * (np.abs(X).max() + 1.0)), (name, J - X)


# ------------------------------------------------------------ rl.Maneuver and rl.maneuver_terms
import rotorlab as rl  # noqa: E402
from rotorlab import maneuvers as mv  # noqa: E402
from rotorlab.loads import maneuver_load, maneuver_matrices  # noqa: E402


@pytest.mark.parametrize("W, dW, z, V", [((0.4, -0.7, 0.9), (0.5, -0.2, 0.8), 0.35, 50.0),
                                         ((0.0, 0.0, 1.0), (0.0, 0.0, 0.0), -0.2, 0.0)])
def test_closed_forms_equal_the_general_derivation(W, dW, z, V):
    vals = dict(m=15.0, J_d=0.0375, J_p=0.075, Omega=800.0, V=V, z_d=z, omega_x=W[0], omega_y=W[1],
                omega_z=W[2], alpha_x=dW[0], alpha_y=dW[1], alpha_z=dW[2])
    F, C, K = (md.numeric(X, **vals) for X in md.general_disc_terms())
    f_t, C_t, K_t = mv.point_mass_terms(15.0, z, W, dW, V)
    f_r, C_r, K_r = mv.disc_rotation_terms(0.0375, 0.075, 800.0, W, dW)
    assert np.allclose(F.ravel(), np.concatenate([f_t, f_r]), rtol=1e-13, atol=1e-12)
    for X, (A, B) in ((C, (C_t, C_r)), (K, (K_t, K_r))):
        assert np.allclose(X[:2, :2], A, rtol=1e-13, atol=1e-12)
        assert np.allclose(X[2:, 2:], B, rtol=1e-13, atol=1e-12)
        assert np.all(X[:2, 2:] == 0) and np.all(X[2:, :2] == 0)


@pytest.mark.parametrize("H, yaw", [(1.0, 0.05), (-0.7, 0.2), (0.0, 0.05)])
def test_level_turn_terms_equal_the_loads_module(H, yaw):
    rotor = rl.paper_rotor("table3")
    terms = rl.maneuver_terms(rotor, rl.level_turn(H, yaw_rate=yaw, gravity=rotor.gravity), 1000.0)
    w = yaw if H != 0 else 0.0
    C_b, K_b = maneuver_matrices(rotor, yaw_rate=w)
    assert np.allclose(terms.force, maneuver_load(rotor, 1000.0, H=H, yaw_rate=w), rtol=1e-13, atol=1e-12)
    assert np.allclose(terms.stiffness, K_b, rtol=1e-13, atol=1e-15)
    assert np.array_equal(terms.damping, C_b)


def test_pull_up_loads_along_gravity_and_roll_has_skew_damping():
    rotor = rl.paper_rotor("table3")
    up = rl.maneuver_terms(rotor, rl.pull_up(2.0, pitch_rate=0.05), 1000.0)
    g = rotor.gravity_vector()
    loaded = g != 0
    # the weight of the discs and rings is -m g along y: the pull-up adds -m H g, i.e. H times the weight
    assert np.allclose(up.force[loaded], 2.0 * g[loaded], rtol=1e-12)
    C = rl.maneuver_terms(rotor, rl.roll(1.0), 1000.0).damping
    assert np.allclose(C, -C.T) and np.abs(C).max() > 0


def test_entering_turn_rates_and_bad_input():
    m = rl.entering_turn(1.0, yaw_rate=0.05, ramp_time=0.5)
    # W' is the derivative of W (central difference), and W reaches the final rate at the ramp's end
    for t in (0.1, 0.25, 0.4):
        h = 1e-6
        dW = (m.rates(t + h)[0] - m.rates(t - h)[0]) / (2 * h)
        assert np.allclose(dW, m.rates(t)[1], rtol=1e-7, atol=1e-12)
    assert np.allclose(m.rates(0.5)[0], (0.0, 0.05, 0.0)) and not m.is_steady
    assert m.frozen(1.0) .is_steady and np.isclose(m.load_factor, 1.0)
    with pytest.raises(ValueError, match="angular_velocity"):
        rl.Maneuver(angular_velocity=(0.0, 1.0))
    with pytest.raises(ValueError, match="ramp_time"):
        rl.entering_turn(1.0, ramp_time=0.0)
    with pytest.raises(ValueError, match="pitch_rate"):
        rl.pull_up(1.0, pitch_rate=0.0)


# ------------------------------------------------------------ the solvers take a maneuver
def test_H_is_shorthand_for_a_level_turn_in_every_solver():
    rotor = rl.paper_rotor("table3")
    turn = rl.level_turn(1.0, yaw_rate=rl.maneuvers.DEFAULT_YAW_RATE, gravity=rotor.gravity)
    a = rl.static_equilibrium(rotor, H=1.0, speed=1000.0)
    b = rl.static_equilibrium(rotor, speed=1000.0, maneuver=turn)
    assert np.allclose(a.q, b.q, rtol=1e-12, atol=1e-15) and b.maneuver is turn
    r1 = rl.simulate(rotor, 1000.0, H=1.0, revolutions=4, discard=2)
    r2 = rl.simulate(rotor, 1000.0, maneuver=turn, revolutions=4, discard=2)
    assert np.allclose(r1.q_record, r2.q_record, rtol=1e-12, atol=1e-15)
    assert r2.maneuver is turn and r2.H == pytest.approx(1.0) and r2.yaw_rate == rl.maneuvers.DEFAULT_YAW_RATE
    with pytest.raises(ValueError, match="either"):
        rl.simulate(rotor, 1000.0, H=1.0, maneuver=turn, revolutions=2, discard=0)


def test_pull_up_equilibrium_adds_H_times_the_weight_to_the_bearings():
    # load along gravity: the bearing forces of a pull-up at H are (1 + H) times those of level flight
    rotor = rl.paper_rotor("table3")
    level = rl.static_equilibrium(rotor, speed=0.0)
    up = rl.static_equilibrium(rotor, speed=0.0, maneuver=rl.pull_up(1.0, pitch_rate=0.05,
                                                                      gravity=rotor.gravity))
    for name, (fx, fy) in level.contact_forces.items():
        ux, uy = up.contact_forces[name]
        # K_b of the pitch (-m omega_x^2 on y) is 1e-3 of the ring mass: the load doubles to 1e-5
        assert uy == pytest.approx(2.0 * fy, rel=1e-5) and abs(ux) < 1e-9 * abs(uy)


def test_a_steady_maneuver_run_in_chunks_equals_one_run():
    from rotorlab.transient import simulate_transient
    rotor = rl.paper_rotor("table3")
    turn = rl.level_turn(1.0, gravity=rotor.gravity)
    whole = rl.simulate(rotor, 1000.0, maneuver=turn, revolutions=5, discard=2)
    parts = simulate_transient(rotor, 1000.0, turn, revolutions=5, discard=2)
    assert np.allclose(whole.t, parts.t, rtol=1e-12)
    assert np.allclose(whole.q_record, parts.q_record, rtol=1e-9, atol=1e-14)
    assert np.allclose(whole.q_per_rev, parts.q_per_rev, rtol=1e-9, atol=1e-14)


def test_operating_point_round_trips_through_a_run_and_validates_once():
    rotor = rl.paper_rotor("table3")
    for op in (rl.OperatingPoint(rotor, 1000.0, rl.roll(1.0), steps_per_rev=128, beta=0.3, gamma=0.55),
               rl.OperatingPoint(rotor, 900.0, rl.entering_turn(1.0, 0.05, ramp_time=0.01)),
               rl.OperatingPoint.level_turn(rotor, 1000.0, H=0.4)):
        resp = rl.simulate(op, revolutions=3, discard=1)
        assert rl.OperatingPoint.from_response(resp) == op
    # an H run of today reads back as the level turn it is
    resp = rl.simulate(rotor, 1000.0, H=0.4, revolutions=3, discard=1)
    assert rl.OperatingPoint.from_response(resp).maneuver == rl.level_turn(0.4, rl.maneuvers.DEFAULT_YAW_RATE, gravity=rotor.gravity)
    with pytest.raises(ValueError, match="steps_per_rev"):
        rl.OperatingPoint(rotor, 1000.0, steps_per_rev=4)
    with pytest.raises(ValueError, match="speed"):
        rl.OperatingPoint(rotor, -1.0)
    with pytest.raises(ValueError, match="OperatingPoint or H, not both"):
        rl.simulate(rl.OperatingPoint(rotor, 1000.0), revolutions=2, discard=0, H=1.0)


def test_revolution_by_revolution_run_converges_to_a_continuous_ramp():
    """Oracle: the linear rotor under the continuously varying W(t), integrated by scipy's Radau."""
    from rotorlab.transient import simulate_transient
    rotor, speed, revolutions = rl.paper_rotor("table1"), 1000.0, 16
    entry = rl.entering_turn(2.0, 0.05, ramp_time=0.05)        # a fast entry: 8 revolutions
    eom = rl.equations_of_motion(rotor, speed)
    n, M_inv = eom.n_dof, np.linalg.inv(eom.M)

    def rhs(t, y):
        terms = rl.maneuver_terms(rotor, entry, speed, t)
        q, v = y[:n], y[n:]
        f = eom.external_force(t) + terms.force - (eom.C + terms.damping) @ v - (eom.K + terms.stiffness) @ q
        return np.concatenate([v, M_inv @ f])

    q0 = rl.static_equilibrium(rotor, speed=speed, maneuver=entry.frozen(0.0)).q
    runs = {c: simulate_transient(rotor, speed, entry, revolutions=revolutions, chunk_revolutions=c)
            for c in (1, 2, 4)}
    t = runs[1].t[::16]
    ref = solve_ivp(rhs, (0.0, t[-1]), np.concatenate([q0, np.zeros(n)]), method="Radau", rtol=1e-8,
                    atol=1e-12, t_eval=t).y[rotor.dofs.index("disc1", "x")]
    k = list(runs[1].dof_indices).index(rotor.dofs.index("disc1", "x"))
    err = {c: np.abs(r.q_record[::16, k] - ref).max() for c, r in runs.items()}
    assert err[1] < 0.02 * np.abs(ref).max()
    assert err[2] > 4 * err[1] and err[4] > 4 * err[2]        # converges as the hold gets shorter


def test_bifurcation_sweeps_a_pull_ups_pitch_rate_as_the_runs_it_is_made_of():
    rotor = rl.paper_rotor("table3")
    rates = [0.05, 0.1]
    bif = rl.bifurcation(rotor, "pitch_rate", rates, H=1.0, maneuver="pull_up", speed=1000.0,
                         revolutions=40, discard=20, n_jobs=1, chunk_size=2, cache=False, progress=False,
                         max_extension=0)
    state = None
    for k, w in enumerate(rates):       # the same continuation, run by hand
        resp = rl.simulate(rotor, 1000.0, maneuver=rl.pull_up(1.0, w, gravity=rotor.gravity), revolutions=40,
                           discard=20, initial_state=state, record=["disc1"])
        state = resp.final_state
        assert np.allclose(bif.points["disc1"]["y"][k], resp.poincare("disc1", ("y",))[:, 0], rtol=1e-12)
    # H keeps meaning the rotor's level turn, and a rate parameter needs its maneuver
    with pytest.raises(ValueError, match="pull_up"):
        rl.bifurcation(rotor, "pitch_rate", rates, H=1.0, speed=1000.0, cache=False, progress=False)
    with pytest.raises(ValueError, match="pitch_rate"):
        rl.bifurcation(rotor, "pitch_rate", [0.0, 0.1], H=1.0, maneuver="pull_up", speed=1000.0,
                       cache=False, progress=False)


def test_lyapunov_verdict_reruns_the_maneuver_of_the_response():
    rotor = rl.paper_rotor("table3")
    up = rl.pull_up(1.0, 0.05, gravity=rotor.gravity)
    resp = rl.simulate(rotor, 1000.0, maneuver=up, revolutions=60, discard=20, beta=0.3, gamma=0.55)
    seen = []
    import rotorlab.classify_rotor as cr
    original = cr.rotor_lyapunov

    def spy(*args, **kw):
        seen.append((args, kw))
        return original(*args, **kw)

    cr.rotor_lyapunov = spy
    try:
        rl.classify_response(resp, "disc1", lyapunov=True, lyapunov_revolutions=10)
    finally:
        cr.rotor_lyapunov = original
    assert seen     # not periodic at 1000 rad/s: the verdict asks for the exponent
    # the rerun gets the run's own operating point: the maneuver, beta, gamma, steps and solver
    assert all(args == (resp.operating_point,) and args[0].maneuver is up and args[0].beta == 0.3
               and args[0].gamma == 0.55 for args, kw in seen)
    assert all(not set(kw) & {"H", "yaw_rate", "maneuver", "beta", "gamma", "speed"} for _, kw in seen)


def test_bifurcation_takes_a_maneuver_as_the_same_load_case_its_name_and_H_make():
    rotor = rl.paper_rotor("table3")
    run = dict(revolutions=40, discard=20, n_jobs=1, chunk_size=2, cache=False, progress=False, max_extension=0)
    by_name = rl.bifurcation(rotor, "speed", [900.0, 1000.0], H=1.0, maneuver="pull_up", rate=0.1, **run)
    given = rl.pull_up(1.0, 0.1, gravity=rotor.gravity)
    by_value = rl.bifurcation(rotor, "speed", [900.0, 1000.0], maneuver=given, **run)
    for a, b in zip(by_value.points_at, by_name.points_at):
        assert a == b and a.maneuver == given
    np.testing.assert_array_equal(by_value.points["disc1"]["y"][1], by_name.points["disc1"]["y"][1])
    # a Maneuver fixes H and the rates: sweeping one of them, or giving H beside it, is refused
    with pytest.raises(ValueError, match="kind by name"):
        rl.bifurcation(rotor, "H", [0.0, 1.0], maneuver=given, speed=1000.0, **run)
    with pytest.raises(ValueError, match="own load factor"):
        rl.bifurcation(rotor, "speed", [900.0], maneuver=given, H=2.0, **run)
    with pytest.raises(TypeError, match="by keyword"):
        rl.bifurcation(rotor, "speed", [900.0], 1.0)
