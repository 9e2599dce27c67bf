"""rotorlab.figures.booktables: the book's trend rules, Table 4's reading and the kind counts."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from rotorlab.figures import booktables as bt
from rotorlab import MotionClass


def test_trend_at_every_step_or_only_end_to_end():
    assert bt.trend([4, 3, 2, 1]) == "agrees"
    assert bt.trend([4, 5, 2, 1]) == "partly"
    assert bt.trend([1, 2, 3, 0.5]) == "partly"
    assert bt.trend([1, 2]) == "disagrees"
    assert bt.trend([1, 2, 3], rising=True) == "agrees"


def test_count_trend_takes_the_worst_case_of_undecided_values():
    # falls 10 -> 5 for sure; with 4 undecided at the last step it may not fall at every step
    assert bt.count_trend([10, 8, 5], [10, 8, 5]) == "agrees"
    assert bt.count_trend([10, 8, 5], [10, 11, 5]) == "partly"
    assert bt.count_trend([10, 8, 9], [10, 8, 11]) == "disagrees"


def test_table4_kind_reads_the_paper_bands():
    assert bt.table4_kind(0.0, 1000.0) == "period-1"
    assert bt.table4_kind(0.0, 1100.0) == "period-2"
    assert bt.table4_kind(0.0, 1575.0) == "period-3"
    assert bt.table4_kind(0.0, 1300.0) == "quasi-periodic"
    # 1200 <= w <= 1250 at H = 1 (0.23, 0.43 f_r) shares its printed end with the next band
    assert bt.table4_kind(1.0, 1250.0) == "quasi-periodic"
    assert bt.table4_kind(1.0, 1250.0, printed_ends=False) == "period-1"
    assert bt.table4_kind(1.5, 2000.0, printed_ends=False) == "period-2"
    with pytest.raises(ValueError, match="speed"):
        bt.table4_kind(0.0, 900.0)


def test_kind_counts_in_the_papers_words_and_new_kinds_get_a_column():
    motion = [MotionClass("vc-quasi-periodic", period=1), MotionClass("periodic", period=1),
              MotionClass("periodic", period=2), MotionClass("periodic", period=5), MotionClass("chaotic"),
              MotionClass("unsettled")]
    counts = bt.kind_counts(SimpleNamespace(motion=motion))
    assert counts["period-1"] == 2 and counts["period-2"] == 1 and counts["other periodic"] == 1
    assert counts["chaotic"] == 1 and counts["unsettled"] == 1 and counts["quasi-periodic"] == 0
    table = bt.kind_count_table({("a",): SimpleNamespace(motion=motion)}, ("case",))
    assert table.splitlines()[0].endswith("| unsettled |") and "| a | 2 | 1 | 1 | 0 | 1 | 0 | 1 |" in table


def test_describe_is_plain_words():
    assert bt.describe("period-1") == "periodic: repeats every revolution"
    assert "two branches" in bt.describe("vc-quasi-periodic, period-2")
    assert bt.describe("unsettled").startswith("unsettled")


def test_markdown_table_and_values():
    assert bt.markdown_table(("a", "b"), [(1, 2)]) == "| a | b |\n|---|---|\n| 1 | 2 |"
    assert bt.show_value("contact_stiffness", 5e8) == "0.5·10⁹ N/m$^{1.5}$"
    assert bt.show_value("clearance", 5e-6) == "5 µm" and bt.show_value("n_balls", 9.0) == "9"
    # grid values print exactly: the clearance grid's 0.625 µm steps, the stiffness grid's 0.25·10⁹
    assert bt.fmt_value("clearance", 8.125e-6) == "8.125" and bt.fmt_value("clearance", 1.0625e-5) == "10.625"
    assert bt.fmt_value("contact_stiffness", 6.25e9) == "6.25" and bt.fmt_value("clearance", 0.0) == "0"


def test_vc_ripple_falls_with_the_number_of_balls():
    load = 200.0
    few, many = bt.vc_ripple(load, n_balls=4), bt.vc_ripple(load, n_balls=30)
    assert few[1] > 10 * many[1]
    # the mean eccentricity exceeds the clearance (the balls are compressed) and falls with more balls
    assert few[0] > many[0] > bt.SMALL


def test_claims_table_and_tallies_count_every_verdict():
    from rotorlab import paper

    speeds = np.arange(1000.0, 2001.0, 25.0)
    sweep = SimpleNamespace(parameter="speed", values=speeds,
                            motion=[MotionClass("periodic", period=1) for _ in speeds])
    # F8-qp (quasi-periodic at 1450-1900 rad/s) is all period-1 here: disagrees; F8-p1-high (period-1 at
    # 825-1025 rad/s) starts below the sweep, which begins at 1000: under-resolved
    claims = [paper.claim(k) for k in ("F8-qp", "F8-p1-high")]
    _, verdicts = bt.claims_table(claims, {"A": {0.4: sweep}})
    assert bt.tallies(verdicts) == {"A": {"agrees": 0, "partly": 0, "disagrees": 1, "under-resolved": 1}}


def test_transmitted_loads_carry_the_discs_by_the_lever_rule():
    # Two supports make the static loads statically determinate: each bearing carries the weight of
    # each disc in proportion to the disc's distance from the other bearing (the shaft's own weight is
    # not applied, shaft_weight=False). At 400 rad/s the unbalance turns round and averages out over
    # the kept revolutions, so the mean vertical force is the static one.
    rotor = bt.paper_rotor("table3", clearance=bt.SMALL)
    assert rotor.shaft_weight is False
    x = rotor.node_positions
    x1, x2 = (x[b.node - 1] for b in rotor.ball_bearings)
    lever = [sum(d.mass * rotor.gravity * (x2 - x[d.node - 1]) / (x2 - x1) for d in rotor.discs),
             sum(d.mass * rotor.gravity * (x[d.node - 1] - x1) / (x2 - x1) for d in rotor.discs)]
    forces = bt.transmitted_loads(rotor, 400.0)
    mean = [f.mean(axis=0) for f in forces]
    np.testing.assert_allclose([m[1] for m in mean], lever, rtol=2e-3)
    assert all(abs(m[0]) < 1e-3 * abs(m[1]) for m in mean)         # no mean side load without a maneuver
    assert all(f.shape == (100 * 256, 2) for f in forces)          # revolutions 200-300, 256 steps each


def test_sum_resonance_speed_is_kept_in_the_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    rotor = bt.paper_rotor("table3", clearance=bt.SMALL)
    speeds = np.arange(1000.0, 1201.0, 25.0)
    calls = []
    compute = bt._sum_resonance_speed
    monkeypatch.setattr(bt, "_sum_resonance_speed", lambda *a: calls.append(a) or compute(*a))
    first = bt.sum_resonance_speed(rotor, 2, 2, speeds)
    again = bt.sum_resonance_speed(rotor, 2, 2, speeds)
    assert first == again == bt.sum_resonance_speed(rotor, 2, 2, speeds, cache=False) and len(calls) == 2
    # another rotor is another entry: 2 f_2 = f_r moves with the contact stiffness
    stiffer = bt.paper_rotor("table3", clearance=bt.SMALL, contact_stiffness=8e9)
    assert bt.sum_resonance_speed(stiffer, 2, 2, np.arange(1000.0, 1401.0, 25.0)) > first and len(calls) == 3


def test_transmitted_loads_from_the_cache_are_the_computed_ones(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORLAB_CACHE_DIR", str(tmp_path))
    rotor = bt.paper_rotor("table3", clearance=bt.SMALL)
    fresh = bt.transmitted_loads(rotor, 600.0, revolutions=40, discard=20, cache=False)
    stored = bt.transmitted_loads(rotor, 600.0, revolutions=40, discard=20)
    again = bt.transmitted_loads(rotor, 600.0, revolutions=40, discard=20)
    assert list((tmp_path / "transmitted-loads").glob("*.npz"))
    for a, b, c in zip(fresh, stored, again):
        assert np.array_equal(a, b) and np.array_equal(a, c)
