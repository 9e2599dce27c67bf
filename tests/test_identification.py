"""rotorlab.identification: the stored sweeps stand in for the computed ones in paper.compare, and
the committed results of `make identify` (book/data/identification.json) are what the code computes.

The oracle of the last two tests is a recomputation: the first chunk of a training sweep (9 speeds,
500-700 rad/s, from the static equilibrium) is a pure function of its inputs, so running it again
without the cache must give the committed motions, radii and lines, and the claims that lie inside
it (F7-p1-low at H = 0, F8-p1-low at H = 0.4) the committed verdicts.
"""
import json
from pathlib import Path

import numpy as np
import pytest

from rotorlab import identification as ident
from rotorlab import paper
from rotorlab.figures import booktables as bt

DATA = Path(__file__).resolve().parents[1] / "book" / "data" / "identification.json"
CHUNK = ident.TRAINING_SPEEDS[:9]


def test_the_sweeps_are_the_studies_sweeps():
    assert np.array_equal(ident.TRAINING_SPEEDS, bt.STUDY1_SPEEDS)
    assert ident.TRAINING_LOADS == bt.STUDY1_LOADS
    assert np.array_equal(ident.TABLE4_SPEEDS, bt.STUDY2_SPEEDS)
    assert ident.TABLE4_LOADS == bt.STUDY2_LOADS
    assert np.array_equal(ident.BALLS, bt.STUDIES["n_balls"]["values"])
    assert ident.BALL_LOADS == bt.STUDIES["n_balls"]["loads"]
    assert ident.BEARING_SPEEDS == (bt.STUDY3_SPEED, bt.STUDY3_ALT_SPEED)
    for k in ("revolutions", "discard", "steps_per_rev", "lyapunov"):
        assert ident.TRAINING_SWEEP[k] == bt.STUDY1_SWEEP[k]
    assert (ident.CALIBRATED["clearance"], ident.STATED["clearance"]) == (bt.SMALL, bt.STATED)
    # the first chunk of the whole sweep is exactly the 9 speeds the recomputation runs
    from rotorlab.sweeps import default_chunk_size
    assert default_chunk_size(ident.TRAINING_SPEEDS.size) == CHUNK.size


def test_setting_rotor_changes_only_its_setting():
    base = ident.setting_rotor(ident.CALIBRATED)
    r = ident.setting_rotor(dict(ident.CALIBRATED, damping_scale=2.0, polar_ratio=1.0, gravity=10.0))
    assert r.damping_ratios == tuple(2 * z for z in base.damping_ratios)
    assert [d.polar_inertia for d in r.discs] == [d.diametral_inertia for d in base.discs]
    assert r.gravity == 10.0 and base.gravity == 9.8
    assert ident.setting_rotor(ident.STATED).ball_bearings[0].clearance == 5e-5


@pytest.mark.parametrize("bad, name", [({"clearence": 1e-5}, "clearence"), ({"damping_scale": 0.0}, "damping_scale"),
                                       ({"polar_ratio": 2.5}, "polar_ratio"), ({"gravity": 98.0}, "gravity"),
                                       ({"clearance": float("nan")}, "clearance")])
def test_bad_settings_are_refused(bad, name):
    with pytest.raises(ValueError, match=name):
        ident.check_setting(bad)


def _stored(d):
    return ident.StoredSweep(json.loads(json.dumps(d)))


def test_a_stored_sweep_is_checked_for_shape():
    d = {"parameter": "speed", "values": [1.0, 2.0], "motions": [{"kind": "chaotic"}], "radius": [1.0, 1.0],
         "settings": {"revolutions": 300, "discard": 200, "lyapunov": True, "part": "disc1"},
         "peaks_x": [[], []], "compute_seconds": [1.0, 1.0]}
    with pytest.raises(ValueError, match="motions"):
        _stored(d)
    with pytest.raises(ValueError, match="peaks_x"):
        _stored({k: v for k, v in d.items() if k != "peaks_x"})
    with pytest.raises(ValueError, match="threshold"):
        ident.StoredSpectrum([[0.5, 1.0, 1e-6]]).peaks(0.001)


@pytest.fixture(scope="module")
def committed():
    if not DATA.is_file():
        pytest.fail(f"{DATA} is missing: run `make identify` and commit it")
    return ident.load(DATA)


@pytest.fixture(scope="module")
def recomputed():
    """The first chunk of the training sweeps at the calibrated setting (H = 0) and the stated one (H = 0.4)."""
    return {(sid, H): ident.training_sweep(setting, H, speeds=CHUNK, cache=False)
            for sid, setting, H in ((ident.setting_id(ident.CALIBRATED), ident.CALIBRATED, 0.0),
                                    (ident.setting_id(ident.STATED), ident.STATED, 0.4))}


def test_a_stored_sweep_gives_compare_the_same_verdicts(recomputed):
    for bif in recomputed.values():
        stored = _stored(ident.store(bif, H=0.0))
        for c in ident.training_claims():
            a, b = paper.compare(bif, c), paper.compare(stored, c)
            assert (a.verdict, a.reason, paper.share(a)) == (b.verdict, b.reason, paper.share(b)), c.key
        for i in range(CHUNK.size):
            assert paper.sub_lines(bif, i) == paper.sub_lines(stored, i)
            assert len(bif.spectrum_at(i, direction="x").peaks(0.05)) == len(stored.spectrum_at(i).peaks(0.05))


def test_the_committed_results_are_what_the_code_computes(committed, recomputed):
    assert {"anchors"} <= set(committed["stages"])
    for (sid, H), bif in recomputed.items():
        whole = committed["training"][sid]["sweeps"][H]
        n = CHUNK.size
        assert np.array_equal(whole.values[:n], bif.values)
        assert [m.label for m in whole.motion[:n]] == [m.label for m in bif.motion]
        np.testing.assert_allclose(whole.radius["disc1"][:n], bif.radius["disc1"], rtol=1e-9)
        for i in range(n):
            assert paper.sub_lines(whole, i) == paper.sub_lines(bif, i)
        key = "F7-p1-low" if H == 0.0 else "F8-p1-low"
        a, b = paper.compare(whole, paper.claim(key)), paper.compare(bif, paper.claim(key))
        assert (a.verdict, paper.share(a)) == (b.verdict, paper.share(b))


def test_the_committed_results_have_their_shape(committed):
    for entry in committed["training"].values():
        assert set(entry["sweeps"]) <= set(ident.TRAINING_LOADS)
        for H, sweep in entry["sweeps"].items():
            assert sweep.parameter == "speed" and np.array_equal(sweep.values, ident.TRAINING_SPEEDS)
    for entry in committed["heldout"].values():
        for sweep in entry["sweeps"]:
            grid = ident.TABLE4_SPEEDS if sweep.parameter == "speed" else ident.BALLS
            assert np.array_equal(sweep.values, grid)
    if "sensitivity" in committed["stages"]:
        assert set(committed["sensitivity"]) == set(ident.ALTERNATIVES)


def test_heldout_score_judges_each_table_on_its_own_sweeps(committed):
    # an independent derivation: the held-out claims of one table judged one by one with paper.compare,
    # each on the stored sweep of its load (and, for Table 7, of its speed)
    sid = ident.setting_id(ident.CALIBRATED)
    for source, speed in (("Table 4", None), ("Table 7", 1325.0), ("Table 7", 1000.0)):
        s = ident.heldout_score(committed, sid, source, speed=speed)
        assert s is not None
        grid = "speed" if source == "Table 4" else "n_balls"
        sweeps = {w.labels["H"]: w for w in committed["heldout"][sid]["sweeps"] if w.parameter == grid
                  and (grid == "speed" or w.labels.get("speed") == speed)}
        by_hand = [paper.compare(sweeps[c.H], c) for c in paper.claims(source=source) if c.how != "trend"]
        assert s["keys"] == [v.claim.key for v in by_hand]
        shares = [paper.share(v) for v in by_hand if paper.share(v) is not None]
        assert s["mean"] == pytest.approx(sum(shares) / len(shares), rel=1e-12)
    # a setting without held-out sweeps, or without one of the loads, has no score
    assert ident.heldout_score(committed, "no such setting", "Table 4") is None
    partial = {"heldout": {sid: {"sweeps": [w for w in committed["heldout"][sid]["sweeps"]
                                            if not (w.parameter == "speed" and w.labels["H"] == 1.5)]}}}
    assert ident.heldout_score(partial, sid, "Table 4") is None


def test_setting_and_counts_texts():
    assert [ident.setting_text(k, ident.CALIBRATED[k]) for k in ident.SETTINGS] == \
        ["5 µm", "1", "2", "0.05 rad/s", "9.8 m/s²"]
    assert ident.counts_text({"counts": {"agrees": 1, "partly": 0, "disagrees": 2, "under-resolved": 3}}) == \
        "1 agree, 0 partly, 2 disagree, 3 under-resolved"


@pytest.mark.parametrize("call, match", [
    (lambda: ident.setting_text("speed", 1.0), "name"),
    (lambda: ident.setting_text("clearance", float("nan")), "value"),
    (lambda: ident.heldout_score({"heldout": {}}, "x", "Table 5"), "source"),
    (lambda: ident.heldout_score({"heldout": {}}, "x", "Table 7", speed=1200.0), "speed"),
])
def test_bad_texts_and_tables_are_refused(call, match):
    with pytest.raises(ValueError, match=match):
        call()
