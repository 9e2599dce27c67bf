"""Bifurcation sweeps: continuation, hysteresis, chunking, n_jobs independence, cache and resume, Dask.

The sweep machinery is tested on a cheap stand-in for ``rotorlab.simulate``: a forced
Duffing oscillator ``x'' + 2 zeta x' + k x + alpha x^3 = F cos(speed t) + H`` integrated
by fixed-step RK4 (``steps_per_rev`` steps per forcing period). The oracles are
independent of the sweep code: the harmonic-balance amplitudes of the hardening
Duffing oscillator (both branches of its bistable range) and, for Ueda's oscillator
``x'' + 0.05 x' + x^3 = B cos t``, the period doubling near B = 4.75 found with
scipy's ``solve_ivp`` on the branch continued from B = 4.5 (tests/test_classify.py).
"""
from __future__ import annotations

import importlib
import math
import shutil
import warnings
from dataclasses import dataclass, replace

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import sweeps
from rotorlab.cache import Cache, CacheWarning

sim_module = importlib.import_module("rotorlab.simulate")


# ----------------------------------------------------------------- stand-in model
@dataclass(frozen=True)
class FakeRotor:
    stiffness: float = 1.0
    cubic: float = 0.2
    damping_ratio: float = 0.05
    forcing: float = 0.3
    PARAMETERS = {"forcing": "", "damping_ratio": ""}
    # what an OperatingPoint asks of a model: DOFs (none named here), no ball bearings, a gravity for H
    dofs, n_dof, ball_bearings, gravity = None, 1, (), 9.8

    def with_parameter(self, name, value):
        return replace(self, **{name: float(value)})


@dataclass(frozen=True)
class FakeState:
    x: float
    v: float


class FakeResponse:
    def __init__(self, rotor, speed, xs, vs, steps_per_rev, revolutions, discard, final_state):
        self.rotor, self.speed, self.steps_per_rev, self.decimate = rotor, speed, steps_per_rev, 1
        self.revolutions, self.discard, self.final_state = revolutions, discard, final_state
        self.dt = 2 * math.pi / speed / steps_per_rev
        start = discard * steps_per_rev
        self.t = self.dt * np.arange(start, revolutions * steps_per_rev)
        self._x, self._v = np.array(xs[start:-1]), np.array(vs[start:-1])
        a = -2 * rotor.damping_ratio * self._v - rotor.stiffness * self._x - rotor.cubic * self._x ** 3
        self._a = a + rotor.forcing * np.cos(speed * self.t)

    def displacement(self, part, direction="x"):
        return self._x if direction == "x" else self._v / self.speed

    def velocity(self, part, direction="x"):
        return self._v if direction == "x" else self._a / self.speed

    def poincare(self, part, directions=("x", "y"), quantity="displacement"):
        get = self.displacement if quantity == "displacement" else self.velocity
        return np.stack([get(part, d)[::self.steps_per_rev] for d in directions], axis=1)


def fake_simulate(point, revolutions=300, discard=200, initial_state=None, record=None, **kw):
    """A sweep's simulate: called with the value's OperatingPoint (H: the load factor of its level turn)."""
    rotor, speed, steps_per_rev = point.rotor, point.speed, point.steps_per_rev
    H = round(point.H, 12)
    if speed == fake_simulate.fail_at:
        raise RuntimeError("killed")
    fake_simulate.calls.append((float(speed), float(H), rotor.forcing, initial_state is None))
    z, k, a, F = rotor.damping_ratio, rotor.stiffness, rotor.cubic, rotor.forcing
    if initial_state is None:                       # static equilibrium k x + a x^3 = H, at rest
        roots = np.roots([a, 0.0, k, -H]) if a else np.array([H / k])
        x, v = float(np.real(roots[np.argmin(np.abs(roots.imag))])), 0.0
    else:
        x, v = initial_state.x, initial_state.v
    h = 2 * math.pi / speed / steps_per_rev
    cos = math.cos

    def acc(t, x, v):
        return F * cos(speed * t) + H - 2 * z * v - k * x - a * x * x * x

    xs, vs = [x], [v]
    for n in range(revolutions * steps_per_rev):
        t = n * h
        k1x, k1v = v, acc(t, x, v)
        k2x, k2v = v + 0.5 * h * k1v, acc(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v)
        k3x, k3v = v + 0.5 * h * k2v, acc(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v)
        k4x, k4v = v + h * k3v, acc(t + h, x + h * k3x, v + h * k3v)
        x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        xs.append(x)
        vs.append(v)
    return FakeResponse(rotor, speed, xs, vs, steps_per_rev, revolutions, discard, FakeState(x, v))


fake_simulate.calls = []
fake_simulate.fail_at = None        # a speed at which the run "is killed"


@pytest.fixture
def fake(monkeypatch):
    monkeypatch.setattr(sim_module, "simulate", fake_simulate)
    fake_simulate.calls.clear()
    yield fake_simulate
    fake_simulate.fail_at = None


def harmonic_balance(w, z=0.05, a=0.2, F=0.3):
    """First-harmonic amplitudes of x'' + 2 z x' + x + a x^3 = F cos(w t), ascending."""
    c, b = 1 - w * w, 0.75 * a
    r = np.roots([b * b, 2 * c * b, c * c + 4 * z * z * w * w, -F * F])
    r = r[np.abs(r.imag) < 1e-9].real
    return np.sqrt(np.sort(r[r > 0]))


FAST = dict(revolutions=80, discard=40, steps_per_rev=32, progress=False)
SPEEDS = [0.9, 1.0, 1.1, 1.16, 1.22, 1.26, 1.30, 1.36, 1.45, 1.55]     # bistable in [1.194, 1.330]


# ----------------------------------------------------------------- continuation
def test_up_and_down_sweeps_follow_both_harmonic_balance_branches(fake, tmp_path):
    bif = rl.bifurcation(FakeRotor(), "speed", SPEEDS, sweep="both", chunk_size=len(SPEEDS),
                         n_jobs=1, cache=tmp_path, **FAST)
    assert bif.sweep == "up" and bif.down.sweep == "down"
    k1 = int(np.argmin(np.abs(bif.orders - 1.0)))
    assert bif.orders[k1] == 1.0
    bistable = []
    for i, w in enumerate(SPEEDS):
        branches = harmonic_balance(w)
        up = bif.spectra["disc1"]["x"][i, k1]
        down = bif.down.spectra["disc1"]["x"][i, k1]
        assert up == pytest.approx(branches[-1], rel=0.03)       # upper branch going up
        assert down == pytest.approx(branches[0], rel=0.03)      # lower branch coming down
        if len(branches) == 3:
            bistable.append(w)
    assert bistable == [1.22, 1.26, 1.30]
    assert bif.coexistence() == bistable
    assert all(m.label == "period-1" for m in bif.motion + bif.down.motion)


def test_chunks_restart_from_equilibrium_and_do_not_depend_on_n_jobs(fake):
    assert sweeps.default_chunk_size(81) == 9 and sweeps.default_chunk_size(10) == 10
    assert sweeps.default_chunk_size(11) == 6 and sweeps.default_chunk_size(1) == 1
    rl.bifurcation(FakeRotor(), "speed", SPEEDS[::-1], chunk_size=4, n_jobs=1, cache=False, **FAST)
    starts = [c[0] for c in fake.calls if c[3]]
    assert [c[0] for c in fake.calls] == sorted(SPEEDS)           # up sweep, ascending
    assert starts == [SPEEDS[0], SPEEDS[4], SPEEDS[8]]


def test_n_jobs_1_and_2_are_bitwise_identical(fake):
    runs = [rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=3, n_jobs=n, cache=False, **FAST)
            for n in (1, 2)]
    a, b = runs
    for d in ("x", "y"):
        assert np.array_equal(a.points["disc1"][d], b.points["disc1"][d])
        assert np.array_equal(a.spectra["disc1"][d], b.spectra["disc1"][d])
    assert np.array_equal(a.radius["disc1"], b.radius["disc1"])
    assert [m.to_dict() for m in a.motion] == [m.to_dict() for m in b.motion]


# ----------------------------------------------------------------- cache
def test_rerun_loads_every_chunk_from_the_cache(fake, tmp_path):
    first = rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=4, n_jobs=1, cache=tmp_path, **FAST)
    n_calls = len(fake.calls)
    again = rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=4, n_jobs=1, cache=tmp_path, **FAST)
    assert len(fake.calls) == n_calls == len(SPEEDS)
    assert (first.n_computed, again.n_computed, again.n_chunks) == (3, 0, 3)
    assert np.array_equal(first.points["disc1"]["x"], again.points["disc1"]["x"])
    other = rl.bifurcation(replace(FakeRotor(), forcing=0.31), "speed", SPEEDS, chunk_size=4, n_jobs=1,
                           cache=tmp_path, **FAST)
    assert other.n_computed == 3                                   # another rotor, another key


def test_killed_sweep_resumes_without_recomputing_finished_chunks(fake, tmp_path):
    reference = rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=3, n_jobs=1, cache=False, **FAST)

    fake.fail_at = 1.30                                            # inside the third chunk
    with pytest.raises(RuntimeError, match="killed"):
        rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=3, n_jobs=1, cache=tmp_path, **FAST)
    assert len(list((tmp_path / "bifurcation").glob("*.npz"))) == 2    # chunks 1 and 2 finished
    fake.fail_at = None
    fake.calls.clear()
    resumed = rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=3, n_jobs=1, cache=tmp_path, **FAST)
    assert [c[0] for c in fake.calls] == SPEEDS[6:]                # only the unfinished chunks
    assert resumed.n_computed == 2
    for d in ("x", "y"):
        assert np.array_equal(resumed.points["disc1"][d], reference.points["disc1"][d])
    assert [m.to_dict() for m in resumed.motion] == [m.to_dict() for m in reference.motion]


def test_corrupt_entry_is_detected_and_recomputed(fake, tmp_path):
    first = rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=5, n_jobs=1, cache=tmp_path, **FAST)
    files = sorted((tmp_path / "bifurcation").glob("*.npz"))
    data = bytearray(files[0].read_bytes())
    data[len(data) // 2] ^= 0xFF
    files[0].write_bytes(bytes(data))
    store = Cache(tmp_path)                                        # another entry's file under this key
    store.save(store.key({"x": 2}), {"x": np.zeros(3)}, inputs={"x": 2})
    shutil.copy(store.path(store.key({"x": 2})), files[1])
    fake.calls.clear()
    with pytest.warns(CacheWarning):
        again = rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=5, n_jobs=1, cache=tmp_path, **FAST)
    assert len(fake.calls) == len(SPEEDS) and again.n_computed == 2
    assert np.array_equal(first.points["disc1"]["y"], again.points["disc1"]["y"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        third = rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=5, n_jobs=1, cache=tmp_path, **FAST)
    assert third.n_computed == 0


@pytest.mark.parametrize("fault", ["half a spectrum", "short points", "no compute_seconds"])
def test_an_entry_with_a_valid_checksum_but_the_wrong_shapes_is_recomputed(fake, tmp_path, fault):
    """The checksum proves the bytes, not what they hold: an entry whose arrays have the wrong
    shapes for this sweep is reported and recomputed, and the sweep is the one computed afresh."""
    first = rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=5, n_jobs=1, cache=tmp_path, **FAST)
    store = Cache(tmp_path)
    path = sorted((tmp_path / "bifurcation").glob("*.npz"))[0]
    key = path.stem
    arrays, meta = store.load(key)
    name = {"half a spectrum": "spectrum__disc1__x", "short points": "points__disc1__y"}.get(fault)
    if name is None:
        arrays = {k: v for k, v in arrays.items() if k != "compute_seconds"}
    else:
        arrays = dict(arrays, **{name: arrays[name][:, : arrays[name].shape[1] // 2]})
    store.save(key, arrays, meta)                                   # a valid checksum over the wrong shapes
    fake.calls.clear()
    with pytest.warns(CacheWarning, match="does not hold"):
        again = rl.bifurcation(FakeRotor(), "speed", SPEEDS, chunk_size=5, n_jobs=1, cache=tmp_path, **FAST)
    assert again.n_computed == 1 and len(fake.calls) == 5
    for d in ("x", "y"):
        assert np.array_equal(first.points["disc1"][d], again.points["disc1"][d])
        assert np.array_equal(first.spectra["disc1"][d], again.spectra["disc1"][d])


def test_cache_true_uses_rotorlab_cache_dir(fake, monkeypatch, tmp_path):
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path / "env"))
    rl.bifurcation(FakeRotor(), "speed", SPEEDS[:2], n_jobs=1, cache=True, **FAST)
    assert len(list((tmp_path / "env" / "bifurcation").glob("*.npz"))) == 1


# ----------------------------------------------------------------- other parameters
def test_regions_of_ueda_period_doubling_sweep(fake):
    ueda = FakeRotor(stiffness=0.0, cubic=1.0, damping_ratio=0.025, forcing=4.5)
    values = [4.5, 4.6, 4.7, 4.85, 4.95, 5.05]
    bif = rl.bifurcation(ueda, "forcing", values, speed=1.0, revolutions=150, discard=110,
                         steps_per_rev=96, chunk_size=len(values), n_jobs=1, cache=False, progress=False)
    assert bif.labels() == ["period-1"] * 3 + ["period-2"] * 3
    table = bif.regions()
    assert [(r.label, r.start, r.stop) for r in table.rows] == [("period-1", 4.5, 4.7), ("period-2", 4.85, 5.05)]
    # period doubling puts lines at half orders: (2k + 1) f_r / 2
    assert 1.0 in table.rows[0].orders and all(o == round(o) for o in table.rows[0].orders)
    assert 1.0 in table.rows[1].orders and any(o % 1 == 0.5 for o in table.rows[1].orders)
    assert table.summary() == {"period-1": [(4.5, 4.7)], "period-2": [(4.85, 5.05)]}
    text = table.to_markdown()
    assert "| [4.5, 4.7] | period-1 | f_r, 2 f_r" in text and "| [4.85, 5.05] | period-2 | f_r" in text
    assert "2.5 f_r" in text
    # the two period-2 points straddle the period-1 branch
    x = bif.points["disc1"]["x"]
    assert np.ptp(x[3, :2]) > 0.2 and np.ptp(x[2]) < 1e-6
    cascade = rl.waterfall(bif, direction="x")
    assert cascade.amplitude.shape == (6, bif.orders.size) and cascade.parameter == "forcing"


def test_H_sweep_and_input_errors(fake):
    bif = rl.bifurcation(FakeRotor(), "H", [0.0, 0.2], speed=0.9, n_jobs=1, cache=False, **FAST)
    assert [c[1] for c in fake.calls] == [0.0, 0.2] and bif.parameter == "H"
    assert np.mean(bif.points["disc1"]["x"][1]) > np.mean(bif.points["disc1"]["x"][0])
    with pytest.raises(ValueError, match="speed"):
        rl.bifurcation(FakeRotor(), "H", [0.0, 0.2], cache=False, **FAST)
    with pytest.raises(ValueError, match="speed must be None"):
        rl.bifurcation(FakeRotor(), "speed", [1.0, 1.1], speed=1.0, cache=False, **FAST)
    with pytest.raises(ValueError, match="parameter"):
        rl.bifurcation(FakeRotor(), "gyroscopy", [1.0], speed=1.0, cache=False, **FAST)
    with pytest.raises(ValueError, match="distinct"):
        rl.bifurcation(FakeRotor(), "speed", [1.0, 1.0], cache=False, **FAST)
    with pytest.raises(ValueError, match="sweep"):
        rl.bifurcation(FakeRotor(), "speed", [1.0], sweep="sideways", cache=False, **FAST)
    with pytest.raises(ValueError, match="n_jobs"):
        rl.bifurcation(FakeRotor(), "speed", [1.0], n_jobs=0, cache=False, **FAST)
    with pytest.raises(ValueError, match="discard"):
        rl.bifurcation(FakeRotor(), "speed", [1.0], revolutions=50, discard=40, cache=False, progress=False)


def test_progress_bar_and_plot(fake, capsys):
    bif = rl.bifurcation(FakeRotor(), "speed", SPEEDS[:3], n_jobs=1, cache=False, revolutions=60, discard=40,
                         steps_per_rev=32, progress=True)
    assert "speed sweep" in capsys.readouterr().err
    ax = bif.plot(direction="x")
    n_points = sum(line.get_xdata().size for line in ax.get_lines())
    assert n_points == 3 * 20


# ----------------------------------------------------------------- Dask
def test_dask_backend_gives_the_same_sweep(fake):
    distributed = pytest.importorskip("distributed")
    import joblib

    local = rl.bifurcation(FakeRotor(), "speed", SPEEDS[:6], chunk_size=2, n_jobs=1, cache=False, **FAST)
    with distributed.Client(processes=False, n_workers=1, threads_per_worker=2, dashboard_address=None):
        with joblib.parallel_config(backend="dask"):
            from joblib._dask import DaskDistributedBackend

            assert isinstance(joblib.parallel.get_active_backend()[0], DaskDistributedBackend)
            remote = rl.bifurcation(FakeRotor(), "speed", SPEEDS[:6], chunk_size=2, n_jobs=2, cache=False,
                                    **FAST)
    assert np.array_equal(local.points["disc1"]["x"], remote.points["disc1"]["x"])
    assert [m.label for m in local.motion] == [m.label for m in remote.motion]


# ----------------------------------------------------------------- the real rotor
def test_linear_rotor_is_period_1_at_every_speed():
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    bif = rl.bifurcation(rotor, "speed", np.arange(300.0, 2501.0, 200.0), revolutions=300, discard=200,
                         n_jobs=2, cache=False, progress=False)
    assert bif.labels() == ["period-1"] * bif.values.size
    k1 = int(np.argmin(np.abs(bif.orders - 1.0)))
    assert all(bif.spectrum_at(i).peaks(threshold=0.05)[0].order == pytest.approx(1.0, abs=1e-3)
               for i in range(bif.values.size))
    assert np.all(bif.spectra["disc1"]["x"][:, k1] > 0)


def test_table3_sweep_is_bitwise_identical_for_n_jobs_1_and_2():
    rotor = rl.paper_rotor("table3")
    runs = [rl.bifurcation(rotor, "speed", [900.0, 1000.0, 1100.0, 1200.0], H=0.4, revolutions=60,
                           discard=40, chunk_size=2, n_jobs=n, cache=False, progress=False) for n in (1, 2)]
    for d in ("x", "y"):
        assert np.array_equal(runs[0].points["disc1"][d], runs[1].points["disc1"][d])
    assert [m.to_dict() for m in runs[0].motion] == [m.to_dict() for m in runs[1].motion]
    assert all(m.kind in rl.classify.KINDS for m in runs[0].motion)


def test_max_extension_is_checked_and_counts_are_reported():
    rotor = rl.paper_rotor("table1", eccentricity=2e-5)
    with pytest.raises(ValueError, match="max_extension"):
        rl.bifurcation(rotor, "speed", [600.0], max_extension=-1, cache=False, progress=False, n_jobs=1)
    bif = rl.bifurcation(rotor, "speed", [400.0, 600.0], revolutions=100, discard=60, cache=False,
                         progress=False, n_jobs=1, max_extension=100)
    # the linear rotor is period-1 at once (closed form: tests/test_simulate.py): nothing to extend
    assert bif.settling_counts() == {"values": 2, "extended": 0, "unsettled": 0, "max_extension": 100}
    table = bif.regions()
    assert (table.values, table.extended, table.unsettled) == (2, 0, 0)
    assert "0 of 2 values had not settled" in table.to_markdown()


def test_skipping_the_exponent_of_a_value_that_runs_on_changes_no_verdict(monkeypatch):
    """While another extension may follow, a value already marked transient is run on without its
    Lyapunov exponent (classify_response(settling_only=True)); the sweep's verdicts, extensions and
    records must be those of the sweep that computes every exponent. 1325 rad/s at 5 um runs on to
    the cap (Study 1's table)."""
    import rotorlab.classify_rotor as classify_rotor
    import rotorlab.sweeps as sweeps_module

    rotor = rl.paper_rotor("table3", clearance=5e-6)
    args = dict(revolutions=300, discard=200, lyapunov=True, cache=False, n_jobs=1, progress=False)
    fast = rl.bifurcation(rotor, "speed", [1300.0, 1325.0], **args)
    real = classify_rotor.classify_response

    def always_full(*a, settling_only=False, **kw):
        return real(*a, **kw)

    monkeypatch.setattr(sweeps_module, "classify_response", always_full)
    full = rl.bifurcation(rotor, "speed", [1300.0, 1325.0], **args)
    assert [m.to_dict() for m in fast.motions["disc1"]] == [m.to_dict() for m in full.motions["disc1"]]
    assert np.array_equal(fast.points["disc1"]["x"], full.points["disc1"]["x"])
    assert max(m.extension for m in fast.motions["disc1"]) > 0          # a value did run on
