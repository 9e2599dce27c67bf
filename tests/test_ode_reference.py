"""rotorlab's Newmark solver against scipy's Radau on the same equations of motion.

Oracle: an independent, adaptive, stiff ODE integrator (``solve_ivp``, Radau IIA of
order 5) on the first-order form of the equations (:mod:`rotorlab.ode_reference`),
with the cage angles as states. Both start from one state already on the attractor
(the end of a Newmark run) and integrate one revolution; the orbit radius and the
Poincare points of disc 1 must agree within 0.5 %, and Newmark's error must fall at
second order as its step shrinks.
"""
import numpy as np
import pytest

import rotorlab as rl
from rotorlab.classify_rotor import classify_response
from rotorlab.ode_reference import first_order_system, integrate_revolutions

ROTOR = rl.paper_rotor("table3", clearance=5e-6)
#: Regular operating points of the studies' rotor (speed rad/s, H): VC tori, rotorlab's period-1.
POINTS = [(500.0, 0.0), (700.0, 0.0), (800.0, 1.0)]
REVS, SAMPLES = 1, 64


def _on_attractor(speed, H):
    r = rl.simulate(ROTOR, speed, H=H, revolutions=300, discard=200, steps_per_rev=256, record=["disc1"])
    return r


def _radius(xy):
    return np.max(np.linalg.norm(xy - xy.mean(axis=0), axis=1))


@pytest.mark.parametrize("speed,H", POINTS)
def test_newmark_agrees_with_radau(speed, H):
    warm = _on_attractor(speed, H)
    assert classify_response(warm, "disc1").label == "vc-quasi-periodic"   # regular: the VC torus
    eom = rl.equations_of_motion(ROTOR, speed, H=H)
    t, q, v, sol = integrate_revolutions(eom, warm.final_state, REVS, SAMPLES, "Radau", rtol=1e-7)
    dofs = [ROTOR.dofs.index("disc1", d) for d in ("x", "y")]
    ivp_xy = q[:, dofs]
    nm = rl.simulate(ROTOR, speed, H=H, revolutions=REVS, discard=0, steps_per_rev=1024, decimate=1024 // SAMPLES,
                     initial_state=warm.final_state, record=["disc1"])
    nm_xy = np.stack([nm.displacement("disc1", d) for d in ("x", "y")], axis=1)
    assert nm_xy.shape[0] == ivp_xy.shape[0] - 1                    # Newmark's record stops one step short
    r_ivp, r_nm = _radius(ivp_xy[:-1]), _radius(nm_xy)
    assert abs(r_nm / r_ivp - 1) < 5e-3
    # Poincare points after each revolution
    p_nm = np.array([nm.final_state.q[dofs]])
    p_ivp = ivp_xy[-1:]
    assert np.all(np.linalg.norm(p_nm - p_ivp, axis=1) / np.linalg.norm(p_ivp, axis=1) < 5e-3)
    assert np.all(np.linalg.norm(nm_xy[SAMPLES::SAMPLES] - ivp_xy[SAMPLES:-1:SAMPLES], axis=1)
                  / np.linalg.norm(ivp_xy[SAMPLES:-1:SAMPLES], axis=1) < 5e-3)


def test_newmark_converges_at_second_order_to_radau():
    speed, H = POINTS[0]
    warm = _on_attractor(speed, H)
    eom = rl.equations_of_motion(ROTOR, speed, H=H)
    _, q, _, _ = integrate_revolutions(eom, warm.final_state, 1, 1, "Radau", rtol=1e-7)
    ref = q[-1]
    errs = []
    for spr in (256, 512, 1024):
        nm = rl.simulate(ROTOR, speed, H=H, revolutions=1, discard=0, steps_per_rev=spr,
                         initial_state=warm.final_state, record=["disc1"])
        errs.append(np.linalg.norm(nm.final_state.q - ref) / np.linalg.norm(ref))
    order = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(order - 2.0) < 0.3), (errs, order)


def test_rhs_is_the_newmark_residual():
    """The ODE's acceleration is the one Newmark's equilibrium solves for: M a + C v + K q = f + f_c."""
    eom = rl.equations_of_motion(ROTOR, 800.0, H=1.0)
    rhs, jac = first_order_system(eom)
    rng = np.random.default_rng(1)
    n = ROTOR.n_dof
    q, v, cage = 1e-5 * rng.standard_normal(n), 1e-3 * rng.standard_normal(n), np.array([0.3, 0.7])
    t = 1e-3
    a = rhs(t, np.concatenate([q, v, cage]))[n:2 * n]
    resid = eom.M @ a + eom.C @ v + eom.K @ q - eom.external_force(t) - eom.contact(q, 0.0, cage)[0]
    assert np.linalg.norm(resid) < 1e-9 * np.linalg.norm(eom.K @ q)
    # Jacobian block against finite differences of the right-hand side
    y = np.concatenate([q, v, cage])
    J = jac(t, y)
    h = 1e-12
    for k in (0, 5, 17):
        e = np.zeros_like(y)
        e[k] = h
        fd = (rhs(t, y + e) - rhs(t, y - e)) / (2 * h)
        np.testing.assert_allclose(J[:, k], fd, rtol=1e-5, atol=1e-6 * np.abs(fd).max())
