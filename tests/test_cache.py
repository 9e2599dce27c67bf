"""The one-file npz cache: exact round trips, keys that see every input, corrupt entries, no pickle.

The faults of issue 14 (edited metadata, unwritable caches, concurrent writers) are in
tests/test_reliability.py."""
from __future__ import annotations

import json
import math
import shutil
import zipfile

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import cache as cache_module
from rotorlab.cache import Cache, CacheWarning, canonical


def test_round_trip_is_exact(tmp_path):
    c = Cache(tmp_path, namespace="t")
    arrays = {"points": np.random.default_rng(0).standard_normal((4, 7)), "n": np.arange(5),
              "empty": np.zeros((0, 3))}
    key = c.key({"a": 1.0})
    c.save(key, arrays, meta={"motions": [{"kind": "periodic", "period": 2}]}, inputs={"a": 1.0})
    assert key in c
    loaded, meta = c.load(key)
    assert set(loaded) == set(arrays)
    for k in arrays:
        assert loaded[k].dtype == arrays[k].dtype and np.array_equal(loaded[k], arrays[k])
    assert meta == {"motions": [{"kind": "periodic", "period": 2}]}
    assert not list(tmp_path.rglob("*.tmp"))                       # atomic writes leave nothing behind
    with np.load(c.path(key), allow_pickle=False) as data:        # plain arrays, no pickle inside
        assert sorted(data.files) == sorted([*arrays, cache_module.RECORD])


def test_key_sees_every_input_and_nothing_else(tmp_path):
    c = Cache(tmp_path)
    base = {"speed": 1000.0, "values": np.arange(3.0), "rotor": rl.paper_rotor("table3"), "parts": ["disc1"]}
    key = c.key(base)
    assert c.key(dict(reversed(list(base.items())))) == key                    # order of keys: irrelevant
    assert c.key(dict(base, rotor=rl.paper_rotor("table3"))) == key             # equal rotor: same key
    changed = [dict(base, speed=math.nextafter(1000.0, 2000.0)),               # one ulp
               dict(base, values=np.arange(3.0) + 1e-15),
               dict(base, values=np.arange(3)),                                # dtype
               dict(base, rotor=rl.paper_rotor("table3", clearance=4.9e-5)),
               dict(base, rotor=rl.paper_rotor("table3").with_parameter("n_balls", 10)),
               dict(base, parts=["disc2"])]
    keys = {c.key(d) for d in changed}
    assert key not in keys and len(keys) == len(changed)
    assert Cache(tmp_path, namespace="other").key(base) != key


def test_key_includes_version_and_code(tmp_path, monkeypatch):
    c = Cache(tmp_path)
    key = c.key({"a": 1})
    monkeypatch.setattr(rl._version, "__version__", "99.0")
    assert c.key({"a": 1}) != key
    monkeypatch.undo()
    fingerprint = cache_module.code_fingerprint()
    assert len(fingerprint) == 64
    monkeypatch.setattr(cache_module, "code_fingerprint", lambda: "an edited module")
    assert c.key({"a": 1}) != key


def test_canonical_descriptions():
    assert canonical({"b": (1, 2.5), "a": np.float64(0.1)}) == {"a": 0.1, "b": [1, 2.5]}
    assert canonical(float("nan")) == {"__float__": "nan"}
    assert canonical(np.ones(2))["shape"] == [2]
    assert canonical(len) == {"__callable__": "builtins.len"}
    json.dumps(canonical(rl.paper_rotor("table3")), allow_nan=False)
    with pytest.raises(ValueError, match="cannot build a cache key"):
        canonical(object())
    with pytest.raises(ValueError, match="object array"):
        canonical(np.array([None, 1]))


def _entry(tmp_path):
    c = Cache(tmp_path)
    key = c.key({"x": 1})
    c.save(key, {"x": np.linspace(0, 1, 1000)}, inputs={"x": 1})
    return c, key


def _rewrite(npz, edit):
    """Rewrite the entry's zip members through ``edit(members)`` (a valid zip, our checksum untouched)."""
    with zipfile.ZipFile(npz) as z:
        members = {n: z.read(n) for n in z.namelist()}
    edit(members)
    with zipfile.ZipFile(npz, "w") as z:
        for name, data in members.items():
            z.writestr(name, data)


@pytest.mark.parametrize("damage", ["flip npz byte", "truncate npz", "garble record", "array renamed",
                                    "other entry"])
def test_damaged_entries_are_reported_deleted_and_missing(tmp_path, damage):
    c, key = _entry(tmp_path)
    npz = c.path(key)
    if damage == "flip npz byte":
        b = bytearray(npz.read_bytes())
        b[300] ^= 0x01
        npz.write_bytes(bytes(b))
    elif damage == "truncate npz":
        npz.write_bytes(npz.read_bytes()[:100])
    elif damage == "garble record":
        _rewrite(npz, lambda m: m.update({cache_module.RECORD + ".npy": b"{not an array"}))
    elif damage == "array renamed":                        # valid file, wrong content
        _rewrite(npz, lambda m: m.update({"y.npy": m.pop("x.npy")}))
    else:                                                  # another entry's file under this key
        other = c.key({"x": 2})
        c.save(other, {"x": np.zeros(3)}, inputs={"x": 2})
        shutil.copy(c.path(other), npz)
    with pytest.warns(CacheWarning, match="recomputing"):
        assert c.load(key) is None
    assert not npz.exists()
    assert c.load(key) is None                             # now simply missing, no warning


def test_save_rejects_object_arrays_and_mismatched_inputs(tmp_path):
    c = Cache(tmp_path)
    with pytest.raises(ValueError, match="numeric"):
        c.save(c.key({}), {"bad": np.array([{"a": 1}], dtype=object)})
    with pytest.raises(ValueError, match="hash"):
        c.save(c.key({"x": 1}), {"x": np.ones(1)}, inputs={"x": 2})
    with pytest.raises(ValueError, match="namespace"):
        Cache(tmp_path, namespace="../up")


def test_directory_from_environment_or_home(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path / "env"))
    assert Cache().directory == tmp_path / "env" / "bifurcation"
    monkeypatch.delenv("ROTORLAB_CACHE_DIR")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert cache_module.default_directory() == tmp_path / "home" / ".cache" / "rotorlab"


def test_clear(tmp_path):
    c, key = _entry(tmp_path)
    assert c.clear() == 1 and c.load(key) is None and not list(c.directory.iterdir())


def test_fingerprint_ignores_the_modules_that_only_read_sweeps(tmp_path, monkeypatch):
    from pathlib import Path

    def fingerprint():
        cache_module.code_fingerprint.cache_clear()
        return cache_module.code_fingerprint()

    shutil.copytree(Path(cache_module.__file__).parent, tmp_path, dirs_exist_ok=True,
                    ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(cache_module, "__file__", str(tmp_path / "cache.py"))
    try:
        before = fingerprint()
        for name in ("paper.py", "exercises.py", "figures/booktables.py", "figures/plotting.py",
                     "figures/explorers_web.py"):
            (tmp_path / name).write_text((tmp_path / name).read_text() + "\n# an edit\n")
        (tmp_path / "a_new_chapter_model.py").write_text("from . import _checks\n")   # imported by no computation
        assert fingerprint() == before
        for name in ("bearing.py", "assembly.py", "sweeps.py"):   # the model and the sweeps
            edited = (tmp_path / name).read_text()
            (tmp_path / name).write_text(edited + "\n# an edit\n")
            assert fingerprint() != before
            (tmp_path / name).write_text(edited)
            assert fingerprint() == before
        (tmp_path / "bearing.py").write_text((tmp_path / "bearing.py").read_text() + "\nfrom . import extra\n")
        (tmp_path / "extra.py").write_text("x = 1\n")   # now in the closure: its edits count
        with_extra = fingerprint()
        (tmp_path / "extra.py").write_text("x = 2\n")
        assert fingerprint() != with_extra
    finally:
        monkeypatch.undo()
        cache_module.code_fingerprint.cache_clear()


# ----------------------------------------------------------------- the memo (Cache.memo, cached)
def _counting(calls, n=5):
    def compute():
        calls.append(n)
        return {"x": np.arange(float(n)) ** 2, "n": np.int64(n)}
    return compute


def test_memo_hit_returns_the_same_arrays_without_computing(tmp_path):
    calls = []
    expect = {"x": (5,), "n": ()}
    first = cache_module.cached("memo", {"n": 5}, _counting(calls), expect=expect, directory=tmp_path)
    again = cache_module.cached("memo", {"n": 5}, _counting(calls), expect=expect, directory=tmp_path)
    assert calls == [5]
    assert set(again) == {"x", "n"} and all(np.array_equal(first[k], again[k]) and first[k].dtype == again[k].dtype
                                            for k in first)
    arrays, meta = Cache(tmp_path, "memo").memo({"n": 6}, lambda: (_counting(calls, 6)(), {"note": "six"}),
                                                 meta=True)
    assert meta == {"note": "six"}
    assert Cache(tmp_path, "memo").memo({"n": 6}, lambda: None, meta=True)[1] == {"note": "six"}   # a hit


def test_memo_changed_input_misses(tmp_path):
    calls = []
    for inputs in ({"n": 5}, {"n": 5.0 + 1e-15}, {"n": 5, "rtol": 1e-9}):
        cache_module.cached("memo", inputs, _counting(calls), directory=tmp_path)
    assert calls == [5, 5, 5]
    cache_module.cached("other", {"n": 5}, _counting(calls), directory=tmp_path)     # another namespace
    assert len(calls) == 4


def test_memo_recomputes_a_wrong_shape_entry_with_a_warning(tmp_path):
    c = Cache(tmp_path, "memo")
    key = c.key({"n": 5})
    c.save(key, {"x": np.zeros(3), "n": np.int64(5)}, inputs={"n": 5})          # a stale layout
    calls = []
    with pytest.warns(CacheWarning, match="expects"):
        out = c.memo({"n": 5}, _counting(calls), expect={"x": (5,), "n": ()})
    assert calls == [5] and out["x"].shape == (5,)
    assert c.load(key)[0]["x"].shape == (5,)                                      # replaced on disk
    c.save(key, {"y": np.zeros(5)}, inputs={"n": 5})                              # a wrong name
    with pytest.warns(CacheWarning, match="names"):
        c.memo({"n": 5}, _counting(calls), expect={"x": (None,), "n": ()})
    assert calls == [5, 5]
    with pytest.raises(ValueError, match="expect"):                               # the caller's own error
        c.memo({"n": 7}, _counting(calls, 7), expect={"x": (5,), "n": ()})


def test_memo_stores_no_pickle_and_off_computes_only(tmp_path):
    c = Cache(tmp_path, "memo")
    c.memo({"n": 5}, _counting([]), meta=False)
    (path,) = c.directory.glob("*.npz")
    with np.load(path, allow_pickle=False) as data:                               # would raise on a pickle
        assert sorted(data.files) == sorted(["x", "n", cache_module.RECORD])
        assert all(data[k].dtype != object for k in data.files)
    with zipfile.ZipFile(path) as z:
        assert all(b"pickle" not in z.read(n) for n in z.namelist())
    with pytest.raises(ValueError, match="numeric"):
        c.memo({"n": "object"}, lambda: {"x": np.array([object()])})
    calls = []
    cache_module.cached("off", {"n": 5}, _counting(calls), directory=tmp_path, enabled=False)
    assert calls == [5] and not (tmp_path / "off").exists()


def test_simulate_cache_returns_the_same_response(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    rotor = rl.paper_rotor("table3")
    fresh = rl.simulate(rotor, 1000.0, revolutions=6, discard=3, record=["disc1"], decimate=4)
    stored = rl.simulate(rotor, 1000.0, revolutions=6, discard=3, record=["disc1"], decimate=4, cache=True)
    hit = rl.simulate(rotor, 1000.0, revolutions=6, discard=3, record=["disc1"], decimate=4, cache=True)
    assert len(list((tmp_path / "simulate").glob("*.npz"))) == 1
    for resp in (stored, hit):
        for name in ("t", "dof_indices", "q_record", "v_record", "q_per_rev", "v_per_rev"):
            assert np.array_equal(getattr(resp, name), getattr(fresh, name))
        assert np.array_equal(resp.final_state.q, fresh.final_state.q)
        assert resp.final_state.cage_angle == fresh.final_state.cage_angle
        assert resp.parts == fresh.parts and resp.operating_point == fresh.operating_point
        assert np.array_equal(resp.poincare("disc1"), fresh.poincare("disc1"))
    go_on = rl.simulate(rotor, 1000.0, revolutions=2, discard=0, initial_state=hit.final_state, cache=True)
    assert len(list((tmp_path / "simulate").glob("*.npz"))) == 2                   # the start is part of the key
    assert np.array_equal(go_on.final_state.q, rl.simulate(rotor, 1000.0, revolutions=2, discard=0,
                                                           initial_state=fresh.final_state).final_state.q)


def test_floquet_and_ode_reference_caches_return_the_same_results(tmp_path, monkeypatch):
    from rotorlab.floquet import follow, lyapunov_exponents, period_map, shoot
    from rotorlab.newmark import oscillator_equations
    from rotorlab.ode_reference import integrate_revolutions

    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    eom = oscillator_equations(1.0, 0.1, 4.0, force=1.0, frequency=1.5)
    for _ in range(2):                                            # a miss, then a hit
        z, Phi = period_map(eom, [0.1, 0.0], steps_per_rev=32, cache=True)
        assert np.array_equal(z, period_map(eom, [0.1, 0.0], steps_per_rev=32)[0])
        assert np.array_equal(Phi, period_map(eom, [0.1, 0.0], steps_per_rev=32)[1])
        assert period_map(eom, [0.1, 0.0], steps_per_rev=32, jacobian=False, cache=True)[1] is None
        o, fresh = shoot(eom, [0.0, 0.0], steps_per_rev=32, cache=True), shoot(eom, [0.0, 0.0], steps_per_rev=32)
        assert np.array_equal(o.z, fresh.z) and np.array_equal(o.multipliers, fresh.multipliers)
        assert (o.converged, o.iterations, o.residual, o.speed, o.periods) == \
            (fresh.converged, fresh.iterations, fresh.residual, fresh.speed, fresh.periods)
        make = lambda w: oscillator_equations(1.0, 0.1, 4.0, force=1.0, frequency=w)     # noqa: E731
        branch = follow(make, [1.0, 1.5], np.zeros(2), steps_per_rev=32, cache=True)
        assert np.array_equal(branch.multipliers, follow(make, [1.0, 1.5], np.zeros(2), steps_per_rev=32).multipliers)
        spec = lyapunov_exponents(eom, [0.0], [0.0], revolutions=5, steps_per_rev=32, cache=True)
        assert np.array_equal(spec.running, lyapunov_exponents(eom, [0.0], [0.0], revolutions=5,
                                                               steps_per_rev=32).running)
    assert len(list((tmp_path / "floquet").glob("*.npz"))) == 6
    rotor = rl.paper_rotor("table3", clearance=5e-6)
    warm = rl.simulate(rotor, 500.0, revolutions=3, discard=2, record=["disc1"])
    eom_r = rl.equations_of_motion(rotor, 500.0)
    fresh = integrate_revolutions(eom_r, warm.final_state, 1, 2, "Radau", rtol=1e-4)
    for _ in range(2):
        t, q, v, sol = integrate_revolutions(eom_r, warm.final_state, 1, 2, "Radau", rtol=1e-4, cache=True)
        assert np.array_equal(q, fresh[1]) and np.array_equal(v, fresh[2]) and sol.nfev == fresh[3].nfev


def test_classify_response_cache_keeps_the_lyapunov_verdict(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    resp = rl.simulate(rl.paper_rotor("table3"), 1500.0, revolutions=60, discard=30, record=["disc1"])
    fresh = rl.classify_response(resp, "disc1", lyapunov=True, lyapunov_revolutions=10)
    for _ in range(2):
        hit = rl.classify_response(resp, "disc1", lyapunov=True, lyapunov_revolutions=10, cache=True)
        assert hit == fresh and hit.lyapunov is not None
    assert len(list((tmp_path / "lyapunov").glob("*.npz"))) == 1


def test_derivations_are_stored_as_text_and_read_without_eval(tmp_path, monkeypatch):
    import sympy as sp

    from rotorlab import maneuver_derivation as md

    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    fresh = md.general_point_mass_terms.__wrapped__.__wrapped__()          # neither lru_cache nor disk
    for _ in range(2):                                                     # a miss, then a hit
        stored = md.general_point_mass_terms.__wrapped__()
        assert all(a == b for a, b in zip(stored, fresh))
    (entry,) = (tmp_path / "derivation").glob("*.npz")
    with np.load(entry, allow_pickle=False) as data:
        assert data.files == [cache_module.RECORD]                         # text only
    x = sp.Symbol("x", real=True)
    for e in (sp.Matrix([[x ** 2 / 3, sp.pi * x], [sp.Float(0.1), -sp.I]]), sp.Function("f")(x).diff(x)):
        assert md._from_srepr(sp.srepr(e)) == e
    for bad in ("__import__('os')", "Add('x + 1', Integer(1))", "sympify(Integer(1))", "Symbol('x').evalf()",
                "Matrix([[lambda: 1]])", "Symbol('x', **{'real': True})"):
        with pytest.raises((ValueError, SyntaxError)):
            md._from_srepr(bad)


def test_the_import_scan_finds_what_the_syntax_tree_finds(tmp_path):
    """The cache key's closure reads imports by a line scan; the AST reading is the reference."""
    from pathlib import Path
    from rotorlab.cache import _imports, _imports_by_ast
    package = Path(rl.__file__).parent
    for path in sorted(package.glob("*.py")) + sorted((package / "figures").glob("*.py")):
        assert _imports(path) == _imports_by_ast(path), path.name
    odd = tmp_path / "odd.py"
    odd.write_text("from . import (alpha,\n    beta as b,  # a comment\n)\nfrom .gamma.sub import x\n"
                   "def f():\n    from . import delta\n    from ..up import nothing\n")
    assert _imports(odd) == _imports_by_ast(odd) == {"alpha", "beta", "gamma", "delta"}
