"""Run-up through a critical speed: the slow run-up tends to the steady response, an independent
solve_ivp integration agrees, and the undamped passage follows the stationary-phase (Fresnel) estimate."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import rotorlab as rl
from rotorlab.jeffcott import JeffcottRotor
from rotorlab.runup import dimensionless_acceleration, runup, undamped_passage

E = 1e-3


def jeffcott(zeta=0.02):
    return JeffcottRotor(mass=1.0, stiffness=1e4, damping_ratio=zeta, eccentricity=E)


def test_slow_runup_tends_to_the_steady_peak():
    r = jeffcott(0.02)
    steady_peak = np.max(np.abs(r.unbalance_response(np.linspace(90, 110, 20001))[0]))
    errors = []
    for alpha in (8.0, 2.0, 0.5):
        peak = runup(r, 70.0, 130.0, alpha).peak("disc")
        errors.append(abs(peak.amplitude - steady_peak) / steady_peak)
        assert peak.amplitude < steady_peak
        assert peak.speed > 100.0                     # the peak comes late
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.01


def test_slow_runup_follows_the_steady_amplitude_away_from_resonance():
    r = jeffcott(0.05)
    run = runup(r, 20.0, 300.0, 6.0, steps_per_rev=32, record_every=16)
    far = (run.speed > 50) & (run.speed < 70) | (run.speed > 200)
    steady = np.abs(r.unbalance_response(run.speed[far])[0])
    assert np.allclose(run.radius("disc")[far], steady, rtol=0.02)


def test_peak_falls_and_comes_later_as_the_acceleration_rises():
    r = jeffcott(0.02)
    peaks = [runup(r, 60.0, 160.0, a).peak("disc") for a in (2.0, 10.0, 50.0)]
    assert peaks[0].amplitude > peaks[1].amplitude > peaks[2].amplitude
    assert 100.0 < peaks[0].speed < peaks[1].speed < peaks[2].speed


def test_solve_ivp_agrees():
    m, k, zeta = 1.0, 1e4, 0.03
    r = JeffcottRotor(mass=m, stiffness=k, damping_ratio=zeta, eccentricity=E)
    c = 2 * zeta * math.sqrt(k * m)
    w0, alpha = 60.0, 30.0

    def rhs(t, s):
        x, y, vx, vy = s
        W, phi = w0 + alpha * t, w0 * t + alpha * t * t / 2
        f = m * E * (W * W - 1j * alpha) * np.exp(1j * phi)       # F_x + i F_y
        return [vx, vy, (f.real - c * vx - k * x) / m, (f.imag - c * vy - k * y) / m]

    run = runup(r, w0, 140.0, alpha, steps_per_rev=256, record_every=1)
    ref = solve_ivp(rhs, (0, run.time[-1]), np.zeros(4), t_eval=run.time, method="DOP853", rtol=1e-10, atol=1e-13)
    err = np.max(np.abs(run.displacement("disc", "x") - ref.y[0])) / np.max(np.abs(ref.y[0]))
    assert err < 2e-3


def test_newmark_converges_at_second_order():
    r = jeffcott(0.03)
    final = {n: runup(r, 60.0, 140.0, 30.0, steps_per_rev=n, record_every=1).q[-1] for n in (64, 128, 512)}
    e64, e128 = (np.linalg.norm(final[n] - final[512]) for n in (64, 128))
    assert 3.0 < e64 / e128 < 5.0


@pytest.mark.parametrize("alpha", [10.0, 40.0])
def test_undamped_passage_follows_the_fresnel_estimate(alpha):
    r = jeffcott(0.0)
    wn = 100.0
    est = undamped_passage(E, wn, alpha)
    run = runup(r, 50.0, 160.0, alpha, steps_per_rev=128)
    peak = run.peak("disc")
    assert peak.amplitude == pytest.approx(est["peak"], rel=0.03)
    assert peak.speed == pytest.approx(est["peak_speed"], rel=0.01)
    # after the passage: the free whirl left behind, once the quasi-steady forced orbit is taken away
    z = run.displacement("disc", "x") + 1j * run.displacement("disc", "y")
    end = run.speed > 150.0
    forced = E * (run.speed / wn) ** 2 / (1 - (run.speed / wn) ** 2) * np.exp(1j * run.angle)
    free = np.abs(z - forced)[end]
    assert np.mean(free) == pytest.approx(est["after"], rel=0.03)
    assert dimensionless_acceleration(alpha, wn) == alpha / wn**2


def test_the_fe_rotor_runs_up_to_its_steady_response():
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    speeds = np.linspace(200.0, 450.0, 501)
    steady = rl.unbalance_response(rotor, speeds).major_axis("disc1")
    run = runup(rotor, 200.0, 450.0, 5.0, steps_per_rev=32, record_every=8)
    peak = run.peak("disc1")
    assert peak.amplitude == pytest.approx(steady.max(), rel=0.03)
    assert peak.speed > speeds[np.argmax(steady)]


def test_bad_input():
    r = jeffcott()
    with pytest.raises(ValueError, match="end_speed"):
        runup(r, 100.0, 50.0, 1.0)
    with pytest.raises(ValueError, match="acceleration"):
        runup(r, 10.0, 50.0, 0.0)
    with pytest.raises(ValueError, match="linear"):
        runup(rl.paper_jeffcott(), 10.0, 50.0, 10.0)


def test_a_cached_runup_is_the_run_it_stored(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    rotor = JeffcottRotor(mass=1.0, stiffness=1e4, damping_ratio=0.05, eccentricity=1e-3)
    plain = runup(rotor, 50.0, 150.0, 100.0)
    first = runup(rotor, 50.0, 150.0, 100.0, cache=True)
    again = runup(rotor, 50.0, 150.0, 100.0, cache=True)
    assert list(tmp_path.rglob("*")), "nothing was stored"
    for run in (first, again):
        assert np.array_equal(run.q, plain.q) and np.array_equal(run.time, plain.time)
        assert np.array_equal(run.speed, plain.speed) and run.model is rotor
    other = runup(rotor, 50.0, 150.0, 200.0, cache=True)          # another acceleration: another entry
    assert other.q.shape != plain.q.shape or not np.array_equal(other.q, plain.q)
    with pytest.raises(ValueError, match="cache"):
        runup(rotor, 50.0, 150.0, 100.0, cache="yes")
