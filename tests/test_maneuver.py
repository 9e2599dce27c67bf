"""Maneuver loads: closed forms against the sympy derivation and against Newton-Euler mechanics;
static equilibrium of the linear and the nonlinear rotor under gravity and the maneuver."""
import numpy as np
import pytest

import rotorlab as rl
from rotorlab import maneuver_derivation as md
from rotorlab.loads import maneuver_load, maneuver_matrices

YAW, SPEED = 0.05, 1200.0


def numeric(expr, **values):
    return md.numeric(expr, **values)


# --------------------------------------------------------------- sympy vs closed forms
def test_disc_and_ring_terms_equal_the_sympy_derivation():
    rotor = rl.paper_rotor("table3")
    H = 0.7
    V = rl.flight_speed(H, YAW, rotor.gravity)
    F_h = maneuver_load(rotor, SPEED, H=H, yaw_rate=YAW)
    C_b, K_b = maneuver_matrices(rotor, yaw_rate=YAW)
    F_sym, C_sym, K_sym = md.disc_terms()
    for d in rotor.discs:
        idx = rotor.dofs.indices(d.name)
        vals = dict(m=d.mass, J_d=d.diametral_inertia, J_p=d.polar_inertia, V=V, omega_y=YAW, Omega=SPEED,
                    z_d=0.3)
        assert np.allclose(F_h[idx], numeric(F_sym, **vals).ravel(), rtol=1e-12, atol=0)
        assert np.allclose(K_b[np.ix_(idx, idx)], numeric(K_sym, **vals), rtol=1e-12, atol=0)
        assert np.allclose(C_b[np.ix_(idx, idx)], numeric(C_sym, **vals), rtol=1e-12, atol=0)
    F_sym, C_sym, K_sym = md.point_mass_terms()
    for r in rotor.rings:
        idx = rotor.dofs.indices(r.name)
        vals = dict(m=r.mass, V=V, omega_y=YAW, z_d=0.0)
        assert np.allclose(F_h[idx], numeric(F_sym, **vals).ravel(), rtol=1e-12, atol=0)
        assert np.allclose(K_b[np.ix_(idx, idx)], numeric(K_sym, **vals), rtol=1e-12, atol=0)
    # nothing else is loaded (the paper leaves the shaft out)
    loaded = np.concatenate([rotor.dofs.indices(p.name) for p in rotor.discs + rotor.rings])
    others = np.setdiff1d(np.arange(rotor.n_dof), loaded)
    assert not F_h[others].any() and not K_b[others].any() and not K_b[:, others].any()


def test_shaft_terms_equal_the_galerkin_sympy_derivation():
    rotor = rl.paper_rotor("table3")
    H = 1.3
    V = rl.flight_speed(H, YAW, rotor.gravity)
    extra_F = maneuver_load(rotor, SPEED, H=H, yaw_rate=YAW, maneuver_on_shaft=True) - maneuver_load(rotor, SPEED, H=H, yaw_rate=YAW)
    C1, K1 = maneuver_matrices(rotor, yaw_rate=YAW, maneuver_on_shaft=True)
    C0, K0 = maneuver_matrices(rotor, yaw_rate=YAW)
    F_e, C_e, K_e = md.shaft_element_terms()
    F_expect = np.zeros(rotor.n_dof)
    K_expect = np.zeros((rotor.n_dof, rotor.n_dof))
    for k, el in enumerate(rotor.elements):
        vals = dict(rho=el.density, A=el.area, I=el.second_moment, I_p=el.polar_moment, l=el.length, V=V,
                    omega_y=YAW, Omega=SPEED)
        sl = slice(4 * k, 4 * k + 8)
        F_expect[sl] += numeric(F_e, **vals).ravel()
        K_expect[sl, sl] += numeric(K_e, **vals)
        assert not numeric(C_e, **vals).any()
    assert np.allclose(extra_F, F_expect, rtol=1e-12, atol=1e-12 * np.abs(F_expect).max())
    assert np.allclose(K1 - K0, K_expect, rtol=1e-12, atol=1e-12 * np.abs(K_expect).max())
    assert not C1.any()
    # the element's lateral load adds up to rho A l H g per element
    total_x = sum(el.density * el.area * el.length for el in rotor.elements) * H * rotor.gravity
    assert extra_F[0::4][:rotor.n_nodes].sum() == pytest.approx(-total_x, rel=1e-12)


def test_gyroscopic_moment_is_jp_omega_omega_y():
    rotor = rl.paper_rotor("table3")
    for speed, yaw in ((500.0, 0.05), (2000.0, -0.12), (1000.0, 0.3)):
        F_h = maneuver_load(rotor, speed, H=0.0, yaw_rate=yaw)
        for d in rotor.discs:
            assert F_h[rotor.dofs.index(d.name, "theta_x")] == pytest.approx(-d.polar_inertia * speed * yaw,
                                                                               rel=1e-14)
            assert F_h[rotor.dofs.index(d.name, "theta_y")] == 0.0
    moment = maneuver_load(rotor, 1000.0, H=0.0, yaw_rate=0.05)[rotor.dofs.index("disc2", "theta_x")]
    assert moment == pytest.approx(-20.0)          # 0.4 kg m^2 x 1000 rad/s x 0.05 rad/s


def test_coriolis_coupling_is_axial():
    """With an axial DOF the derivation shows 2 m omega_y between x and z; laterally C_b = 0."""
    F, C, K = md.point_mass_terms(with_axial=True)
    C = numeric(C, m=2.0, omega_y=0.1)
    assert np.allclose(C, [[0, 0, 0.4], [0, 0, 0], [-0.4, 0, 0]])
    assert not numeric(md.disc_terms()[1], m=1.0, J_d=1.0, J_p=2.0, omega_y=0.1, Omega=100.0, V=1.0).any()


def test_lateral_load_is_m_h_g_along_minus_x():
    assert md.in_terms_of_H(md.disc_terms()[0])[0] == -md.H * md.g * md.m
    rotor = rl.paper_rotor("table3")
    for H in (0.4, 1.0, -0.5):
        for yaw in (0.05, -0.2):
            F_h = maneuver_load(rotor, 0.0, H=H, yaw_rate=yaw)
            for part in rotor.discs + rotor.rings:
                assert F_h[rotor.dofs.index(part.name, "x")] == pytest.approx(-part.mass * H * rotor.gravity)
                assert F_h[rotor.dofs.index(part.name, "y")] == 0.0


# --------------------------------------------------------------- independent mechanics
def _rot_x(a):
    return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])


def _rot_y(a):
    return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])


@pytest.mark.parametrize("theta_x, theta_y", [(1e-6, 0.0), (-2e-6, 0.0), (0.0, 1.5e-6), (1e-6, -1e-6)])
def test_disc_moment_from_euler_equations(theta_x, theta_y):
    """A disc held at a fixed tilt in the yawing base: the moment it needs, from dH/dt = omega_y x H
    in plain numpy, equals the linearised equation's -F_h + K_b theta."""
    J_d, J_p, Omega, w = 0.2, 0.4, 1500.0, 0.07
    R = _rot_x(theta_x) @ _rot_y(theta_y)
    e_x, e_y, e_z = np.eye(3)
    omega = w * e_y + Omega * (R @ e_z)                 # absolute angular velocity, base coordinates
    inertia = R @ np.diag([J_d, J_d, J_p]) @ R.T
    moment = np.cross(w * e_y, inertia @ omega)         # H is constant in the base frame
    q_x, q_y = moment @ e_x, moment @ (_rot_x(theta_x) @ e_y)   # generalised forces on theta_x, theta_y
    F, C, K = md.disc_terms()
    vals = dict(m=1.0, J_d=J_d, J_p=J_p, Omega=Omega, omega_y=w, V=0.0, z_d=0.0)
    F, K = numeric(F, **vals).ravel(), numeric(K, **vals)
    predicted = -F[2:] + K[2:, 2:] @ np.array([theta_x, theta_y])
    assert q_x == pytest.approx(predicted[0], rel=1e-9)
    assert abs(q_y - predicted[1]) <= 1e-9 * abs(q_x) + 1e-12


def test_point_mass_force_from_newton_second_law():
    """A mass fixed at x0 in the turning base needs m (omega_y V - omega_y^2 x0) along x."""
    m, V, w = 2.0, 150.0, 0.08
    for x0 in (0.0, 3e-5, -1e-3):
        # origin on a circle of radius V / w about the turn centre: acceleration w V towards +x,
        # and the point's own centripetal acceleration -w^2 x0
        force_x = m * (w * V - w**2 * x0)
        F, C, K = md.point_mass_terms()
        vals = dict(m=m, V=V, omega_y=w, z_d=0.0)
        predicted = -numeric(F, **vals).ravel()[0] + numeric(K, **vals)[0, 0] * x0
        assert force_x == pytest.approx(predicted, rel=1e-12)


# --------------------------------------------------------------- static equilibrium
def test_linear_rotor_static_deflection_equals_the_linear_solve():
    rotor = rl.paper_rotor("table1")
    H, yaw, speed = 1.0, 0.05, 800.0
    eq = rl.static_equilibrium(rotor, H=H, speed=speed, yaw_rate=yaw)
    # independent assembly of the loads from the masses
    f = np.zeros(rotor.n_dof)
    K = rotor.K.copy()
    for d in rotor.discs:
        f[rotor.dofs.index(d.name, "y")] -= d.mass * rotor.gravity
        f[rotor.dofs.index(d.name, "x")] -= d.mass * H * rotor.gravity
        f[rotor.dofs.index(d.name, "theta_x")] -= d.polar_inertia * speed * yaw
        i = rotor.dofs.index(d.name, "x")
        K[i, i] -= d.mass * yaw**2
        j = rotor.dofs.index(d.name, "theta_x")
        K[j, j] += (d.diametral_inertia - d.polar_inertia) * yaw**2
    assert np.allclose(eq.q, np.linalg.solve(K, f), rtol=1e-10, atol=1e-16)


def test_linear_rotor_h_one_deflects_sideways_as_gravity_deflects_down():
    """The isotropic linear rotor: the x deflection at H = 1 (at rest) equals the y sag under gravity."""
    rotor = rl.paper_rotor("table1")
    sideways = rl.static_equilibrium(rotor, H=1.0)
    sag = rl.static_equilibrium(rotor, H=0.0)
    for part in ("disc1", "disc2", "bearing1"):
        # -m omega_y^2 softens x by ~1e-8 relative, nothing else differs
        assert sideways.displacement(part, "x") == pytest.approx(sag.displacement(part, "y"), rel=1e-6)
        assert sag.displacement(part, "x") == 0.0
    assert sideways.displacement("disc1", "x") < 0


@pytest.mark.parametrize("H, speed", [(0.0, 0.0), (1.0, 0.0), (0.4, 1500.0), (-2.0, 800.0)])
def test_nonlinear_equilibrium_balances_forces_and_moments(H, speed):
    rotor = rl.paper_rotor("table3")
    eq = rl.static_equilibrium(rotor, H=H, speed=speed)
    g = rotor.gravity
    shaft_mass = sum(d.mass for d in rotor.discs)
    contact = np.array([eq.contact_forces[b.name] for b in rotor.ball_bearings])   # on the shaft
    w = eq.yaw_rate   # 0 in straight flight (H = 0), else the preset yaw rate
    assert contact[:, 1].sum() == pytest.approx(shaft_mass * g, rel=1e-8)
    # x: the lateral load m H g, less the centrifugal pull m omega_y^2 x of the displaced discs
    expected_x = sum(d.mass * (H * g - w**2 * eq.displacement(d.name, "x")) for d in rotor.discs)
    assert contact[:, 0].sum() == pytest.approx(expected_x, rel=1e-8, abs=1e-9)
    # moment about x at z = 0: -z F_y of every force, plus the gyroscopic (and tiny tilt) moments
    z = rotor.node_positions
    m_x = sum(-z[b.node - 1] * f[1] for b, f in zip(rotor.ball_bearings, contact))
    m_x += sum(z[d.node - 1] * d.mass * g - d.polar_inertia * speed * w
               - (d.diametral_inertia - d.polar_inertia) * w**2 * eq.displacement(d.name, "theta_x")
               for d in rotor.discs)
    assert abs(m_x) < 1e-8 * shaft_mass * g
    # each ring sits on its support: k_b times its displacement carries the contact force and its weight
    for b, f in zip(rotor.ball_bearings, contact):
        ring = rotor.ring(b.ring)
        k = ring.support_stiffness
        assert k * eq.displacement(b.ring, "y") == pytest.approx(-f[1] - ring.mass * g, rel=1e-8)
    assert eq.residual < 1e-6
    assert np.all(np.isfinite(eq.q))


def test_sign_convention_positive_h_pushes_along_minus_x():
    rotor = rl.paper_rotor("table3")
    eq0, eq1 = rl.static_equilibrium(rotor, H=0.0), rl.static_equilibrium(rotor, H=1.0)
    for part in ("disc1", "disc2", "bearing1", "ring1"):
        assert eq1.displacement(part, "x") < eq0.displacement(part, "x") - 1e-6
    # the shaft sags beyond the clearance under its weight
    assert eq0.displacement("bearing1", "y") - eq0.displacement("ring1", "y") < -5e-5


def test_equilibrium_state_and_bad_input():
    rotor = rl.paper_rotor("table3")
    eq = rl.static_equilibrium(rotor)
    assert eq.state.v.shape == (28,) and not eq.state.v.any()
    with pytest.raises(ValueError, match="yaw_rate"):
        rl.static_equilibrium(rotor, H=1.0, yaw_rate=0.0)
    with pytest.raises(ValueError, match="H"):
        rl.static_equilibrium(rotor, H=float("nan"))
    with pytest.raises(ValueError, match="speed"):
        rl.static_equilibrium(rotor, speed=-1.0)
    with pytest.raises(ValueError, match="cage_angle"):
        rl.static_equilibrium(rotor, cage_angle=float("inf"))
    with pytest.raises(ValueError, match="yaw_rate"):
        maneuver_load(rotor, 0.0, H=0.5, yaw_rate=float("nan"))
    assert rl.flight_speed(0.5, 0.05, 9.8) == pytest.approx(98.0)
    assert rl.flight_speed(0.0, 0.0, 9.8) == 0.0
