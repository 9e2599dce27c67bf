"""rotorlab.paper: the encoding of the paper's claims, and the verdict rule on sweeps whose answer is known."""
from __future__ import annotations

import re
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from rotorlab import MotionClass, paper
from rotorlab.spectrum import Peak

PAPER_TEXT = Path("/work/shared/paper/seed-paper.txt")


# --- the encoding ------------------------------------------------------------------------------

@pytest.mark.skipif(not PAPER_TEXT.exists(), reason="the paper's text is not on this machine")
def test_every_printed_number_is_in_the_paper():
    text = re.sub(r"\s+", " ", PAPER_TEXT.read_text())
    missing = [(c.key, s) for c in paper.CLAIMS for s in c.printed if re.sub(r"\s+", " ", s) not in text]
    assert not missing


def test_figs_7_and_8_as_transcribed_independently():
    # The reading notes of the project (NOTES.md, item 7) transcribe the same text by hand.
    def span(key):
        c = paper.claim(key)
        return c.low, c.high

    assert paper.claim("F7-resonance").low == 625.0
    assert span("F7-p1") == (700.0, 1025.0)
    assert span("F7-doubling") == (1050.0, 1150.0)
    assert span("F7-mixed") == (1225.0, 1800.0)
    assert set(paper.claim("F7-mixed").kinds) == {"quasi-periodic", "period-1"}
    assert span("F7-p3-1800") == (1800.0, 1800.0) and paper.claim("F7-p3-1800").kinds == ("period-3",)
    assert span("F8-p1-low") == (500.0, 675.0) and span("F8-p1-high") == (825.0, 1025.0)
    assert span("F8-qp") == (1450.0, 1900.0)
    assert paper.claim("F8-p2").low == 1925.0 and paper.claim("F8-qp-above").low == 2250.0


def test_table_4_tiles_each_speed_range_without_gaps():
    for H, n_bands in ((0.0, 9), (0.4, 9), (1.0, 10), (1.5, 10)):
        bands = paper.claims(source="Table 4", H=H)
        assert len(bands) == n_bands
        assert bands[0].low == 1000.0 and bands[-1].high == 2000.0 and bands[-1].high_closed
        assert all(a.high == b.low for a, b in zip(bands[:-1], bands[1:]))
        # the half-frequency sub-harmonic that the text of Fig. 10 describes is in every H's table
        assert any(b.lines == (0.5,) for b in bands)


def test_tables_5_to_7_lie_in_the_paper_sweep_ranges_and_are_ordered():
    ranges = {"Table 5": (0.1e9, 8e9), "Table 6": (0.0, 2e-5), "Table 7": (4, 30)}
    for source, (lo, hi) in ranges.items():
        rows = [c for c in paper.claims(source=source) if c.how == "region"]
        assert rows
        assert all(lo <= c.low <= c.high <= hi for c in rows), source
    # Table 5 and 7 at H = 0 and 1 / 1.5: the published counts of intervals
    assert len(paper.claims(source="Table 5", H=0.0)) == 8 and len(paper.claims(source="Table 5", H=1.0)) == 4
    assert [c.how for c in paper.claims(source="Table 6", H=2.0)] == ["region", "absent", "region"]
    assert paper.claim("T7-H0-p1-1").low == paper.claim("T7-H0-p1-1").high == 5.0


def test_every_result_figure_and_table_has_claims():
    sources = {c.source for c in paper.CLAIMS}
    assert sources == {f"Fig. {n}" for n in range(7, 20)} | {f"Table {n}" for n in range(4, 8)}


def test_bad_keys_and_kinds_are_refused():
    with pytest.raises(ValueError, match="key"):
        paper.claim("F99")
    with pytest.raises(ValueError, match="how"):
        paper.Claim("x", "Fig. 7", 0.0, "speed", 1.0, 2.0, ("period-1",), "somehow", "")
    with pytest.raises(ValueError, match="kind"):
        paper.Claim("x", "Fig. 7", 0.0, "speed", 1.0, 2.0, ("wobbly",), "region", "")


# --- the verdict rule on synthetic sweeps --------------------------------------------------------

class FakeSpectrum:
    def __init__(self, orders):
        self.orders = orders

    def peaks(self, level):
        return [Peak(o, o * 100.0, 1.0) for o in self.orders]


def sweep(values, kinds, parameter="speed", lines=None, radius=None):
    """A stand-in for a Bifurcation: ``kinds`` are rotorlab labels ("period-2", "chaotic", ...)."""
    motion = []
    for k in kinds:
        if k.startswith("period-"):
            motion.append(MotionClass("vc-quasi-periodic", period=int(k.split("-")[1]), vc_ratio=2.8266))
        else:
            motion.append(MotionClass(k, vc_ratio=2.8266))
    spectra = [FakeSpectrum((1.0,) + tuple(x)) for x in (lines or [()] * len(values))]
    return SimpleNamespace(parameter=parameter, values=np.asarray(values, dtype=float), motion=motion,
                           settings={"revolutions": 300, "discard": 200},
                           radius={"disc1": np.ones(len(values)) if radius is None else np.asarray(radius)},
                           spectrum_at=lambda i: spectra[i])


SPEEDS = np.arange(500.0, 2501.0, 25.0)
DOUBLING = paper.claim("F7-doubling")              # multi-period at 1050-1150 rad/s


def doubled(low, high):
    return sweep(SPEEDS, ["period-2" if low <= v <= high else "period-1" for v in SPEEDS])


def claim_(low, high, kind="period-2", how="region", **kw):
    """A claim over the speed written for a test (not one of the paper's)."""
    return paper.Claim("test", "Fig. 7", 0.0, "speed", low, high, (kind,) if isinstance(kind, str) else kind,
                       how, "a test claim", **kw)


def at(values, kind, where, other="period-1", parameter="speed"):
    """A sweep of ``other`` with ``kind`` at the values ``where`` holds."""
    return sweep(values, [kind if where(v) else other for v in values], parameter)


# --- inside and core -----------------------------------------------------------------------------

def test_exact_match_agrees():
    v = paper.compare(doubled(1050, 1150), DOUBLING)
    # inside 1050-1150 (5 values), core 1075-1125: one 25 rad/s step in from each edge
    assert v.verdict == "agrees" and v.found["n_ok"] == v.found["n_values"] == 3 and v.found["share"] == 1.0


def test_an_edge_off_by_one_grid_step_agrees():
    assert paper.compare(doubled(1075, 1150), DOUBLING).verdict == "agrees"
    assert paper.compare(doubled(1050, 1125), DOUBLING).verdict == "agrees"
    assert paper.compare(doubled(1075, 1125), DOUBLING).verdict == "agrees"


def test_outside_values_give_no_credit():
    # the kind just outside the interval, on both sides: nothing inside matches
    for low, high in ((1175, 1300), (900, 1025), (1000, 1025)):
        v = paper.compare(doubled(low, high), DOUBLING)
        assert v.verdict == "disagrees" and v.found["share"] == 0.0, (low, high)
    # the edge values are inside but not in the core: a match there alone does not count
    v = paper.compare(sweep(SPEEDS, ["period-2" if v in (1050, 1150) else "period-1" for v in SPEEDS]), DOUBLING)
    assert v.verdict == "disagrees"


def test_open_ends_are_respected():
    # [1000, 1050) holds 1000 and 1025 of a 25 rad/s grid (too few); [1000, 1050] also 1050
    closed = paper.compare(doubled(1000, 1050), claim_(1000.0, 1050.0))
    opened = paper.compare(doubled(1000, 1050), claim_(1000.0, 1050.0, high_closed=False))
    assert closed.verdict == "agrees" and opened.verdict == "under-resolved" and opened.found["n_values"] == 2


# --- the share -------------------------------------------------------------------------------------

def test_one_matching_value_in_five_disagrees():
    claim = claim_(1050.0, 1200.0)                       # core 1075-1175: five values
    for matching, expected in (((1100,), "disagrees"), ((1075, 1100), "disagrees"),
                               ((1075, 1100, 1125), "partly"), ((1075, 1100, 1125, 1150), "partly"),
                               ((1075, 1100, 1125, 1150, 1175), "agrees")):
        v = paper.compare(at(SPEEDS, "period-2", lambda x: x in matching), claim)
        assert v.found["n_values"] == 5 and v.found["share"] == pytest.approx(len(matching) / 5)
        assert v.verdict == expected, matching


def test_ninety_percent_of_a_core_of_ten_agrees():
    claim = claim_(1000.0, 1275.0)                       # core 1025-1250: ten values
    nine = paper.compare(at(SPEEDS, "period-2", lambda x: 1025 <= x <= 1225), claim)
    assert nine.found["n_values"] == 10 and nine.found["share"] == pytest.approx(0.9) and nine.verdict == "agrees"
    eight = paper.compare(at(SPEEDS, "period-2", lambda x: 1025 <= x <= 1200), claim)
    assert eight.verdict == "partly"
    # a core of nine: eight of nine (89 %) is not all of it
    small = paper.compare(at(SPEEDS, "period-2", lambda x: 1025 <= x <= 1200), claim_(1000.0, 1250.0))
    assert small.found["n_values"] == 9 and small.verdict == "partly"


def test_a_wrong_kind_disagrees():
    v = paper.compare(sweep(SPEEDS, ["chaotic"] * SPEEDS.size), DOUBLING)
    assert v.verdict == "disagrees" and "chaotic" in v.reason


def test_chaos_is_the_papers_quasi_periodic_band():
    qp = paper.claim("F8-qp")                        # quasi-periodic at 1450-1900 rad/s
    kinds = ["chaotic" if 1450 <= v <= 1900 else "period-1" for v in SPEEDS]
    assert paper.compare(sweep(SPEEDS, kinds), qp).verdict == "agrees"
    kinds = ["indeterminate" if 1450 <= v <= 1900 else "period-1" for v in SPEEDS]
    assert paper.compare(sweep(SPEEDS, kinds), qp).verdict == "disagrees"


# --- mixed claims ----------------------------------------------------------------------------------

MIXED = paper.claim("F7-mixed")                          # quasi-periodic and period-1 at 1225-1800 rad/s
CORE_MIXED = [v for v in SPEEDS if 1250 <= v <= 1775]    # 22 values


def mixed(kind_of):
    return sweep(SPEEDS, [kind_of(v) if 1250 <= v <= 1775 else "chaotic" for v in SPEEDS])


def test_mixed_needs_each_kind():
    assert len(CORE_MIXED) == 22
    alternating = paper.compare(mixed(lambda v: "quasi-periodic" if (v // 25) % 2 else "period-1"), MIXED)
    assert alternating.verdict == "agrees" and alternating.found["n_values"] == 22
    only_p1 = paper.compare(mixed(lambda v: "period-1"), MIXED)
    assert only_p1.verdict == "disagrees" and only_p1.found["share"] == 0.0 and "not every kind" in only_p1.reason


def test_mixed_kind_below_a_fifth_is_partly():
    three = CORE_MIXED[:3]                               # 3 of 22 quasi-periodic: 14 %
    v = paper.compare(mixed(lambda x: "quasi-periodic" if x in three else "period-1"), MIXED)
    assert v.verdict == "partly" and v.found["each"]["quasi-periodic"] == pytest.approx(3 / 22)
    five = CORE_MIXED[:5]                                # 5 of 22 (23 %), one speed undecided: 21 of 22 together
    v = paper.compare(mixed(lambda x: "quasi-periodic" if x in five else "indeterminate" if x == 1775
                            else "period-1"), MIXED)
    assert v.verdict == "agrees"


def test_mixed_together_below_ninety_or_fifty_percent():
    undecided = CORE_MIXED[::2]                          # 11 of 22 undecided: together 50 %
    kinds = {x: "indeterminate" if x in undecided else "quasi-periodic" if x in CORE_MIXED[1:6:2]
             else "period-1" for x in CORE_MIXED}
    assert paper.compare(mixed(kinds.get), MIXED).verdict == "partly"
    kinds[CORE_MIXED[-1]] = "indeterminate"              # 10 of 22 left: 45 %
    assert paper.compare(mixed(kinds.get), MIXED).verdict == "disagrees"


# --- point, peak and change claims --------------------------------------------------------------

def test_single_value_claims_use_the_neighbours_for_partly():
    balls = np.arange(4.0, 31.0)
    five = paper.claim("T7-H0-p1-1")                 # period-1 at 5 balls
    at_ = ["period-1" if n == 5 else "quasi-periodic" for n in balls]
    assert paper.compare(sweep(balls, at_, "n_balls"), five).verdict == "agrees"
    beside = ["period-1" if n == 6 else "quasi-periodic" for n in balls]
    assert paper.compare(sweep(balls, beside, "n_balls"), five).verdict == "partly"
    far = ["period-1" if n == 8 else "quasi-periodic" for n in balls]
    assert paper.compare(sweep(balls, far, "n_balls"), five).verdict == "disagrees"


def test_point_between_grid_values():
    claim = claim_(1460.0, 1460.0)                   # period-2 at 1460 rad/s: nearest 1450 (10 away)
    assert paper.compare(at(SPEEDS, "period-2", lambda v: v == 1450), claim).verdict == "agrees"
    assert paper.compare(at(SPEEDS, "period-2", lambda v: v == 1475), claim).verdict == "partly"    # 15 away
    assert paper.compare(at(SPEEDS, "period-2", lambda v: v == 1425), claim).verdict == "disagrees"  # 35 away


def test_peak_at_the_nearest_grid_value():
    resonance = paper.claim("F7-resonance")          # 625 rad/s, on the grid
    for peak, expected in ((625.0, "agrees"), (650.0, "partly"), (600.0, "partly"), (675.0, "disagrees")):
        radius = 1.0 / (1.0 + ((SPEEDS - peak) / 30.0) ** 2)
        v = paper.compare(sweep(SPEEDS, ["period-1"] * SPEEDS.size, radius=radius), resonance)
        assert v.verdict == expected, peak


def test_change_of_class_near_the_stated_value():
    change = paper.claim("F8-bifurcation")           # at 1850 rad/s

    def changed(first, second, at_):
        return paper.compare(sweep(SPEEDS, [first if v < at_ else second for v in SPEEDS]), change).verdict

    assert changed("period-1", "period-2", 1875) == "agrees"           # between 1850 and 1875
    assert changed("period-1", "period-2", 1850) == "agrees"           # between 1825 and 1850
    assert changed("period-1", "period-2", 1900) == "partly"           # next to 1875, one step away
    assert changed("period-1", "period-2", 1925) == "disagrees"
    assert changed("quasi-periodic", "period-3", 1875) == "agrees"     # a band to a period of three
    assert changed("period-2", "period-3", 1875) == "disagrees"        # both periods of two or more
    assert changed("quasi-periodic", "chaotic", 1875) == "disagrees"   # both bands
    assert changed("period-1", "indeterminate", 1875) == "disagrees"
    assert changed("unsettled", "period-2", 1875) == "disagrees"


# --- absent claims ---------------------------------------------------------------------------------

def test_missing_region_of_an_absent_claim():
    values = np.arange(0.0, 2.001e-5, 0.625e-6)
    none = paper.claim("T6-H2-p2-none")             # no double periodic region at H = 2
    assert paper.compare(sweep(values, ["period-1"] * values.size, "clearance"), none).verdict == "agrees"
    one = ["period-2" if i == 10 else "period-1" for i in range(values.size)]
    assert paper.compare(sweep(values, one, "clearance"), none).verdict == "partly"
    two = ["period-2" if i in (10, 11) else "period-1" for i in range(values.size)]
    assert paper.compare(sweep(values, two, "clearance"), none).verdict == "disagrees"


def test_one_value_is_a_region_where_the_table_reports_such_regions():
    assert paper.ONE_VALUE_SOURCES == {"Table 7"}    # its "[4]" and "[5]"
    balls = np.arange(4.0, 31.0)
    none = paper.claim("T7-H0-p2-none")
    one = ["period-2" if n == 12 else "period-1" for n in balls]
    assert paper.compare(sweep(balls, one, "n_balls"), none).verdict == "disagrees"
    assert paper.compare(sweep(balls, ["period-1"] * balls.size, "n_balls"), none).verdict == "agrees"


# --- under-resolved ----------------------------------------------------------------------------

def test_a_sweep_that_misses_the_interval_is_under_resolved():
    high = np.arange(1000.0, 2001.0, 25.0)
    p1 = sweep(high, ["period-1"] * high.size)
    for key in ("F7-p1", "F8-qp-above", "F7-resonance", "F7-p1-low"):
        v = paper.compare(p1, paper.claim(key))
        assert v.verdict == "under-resolved" and v.found["share"] is None, key
    # within half a step of the sweep's end still covers
    assert paper.compare(p1, claim_(990.0, 1100.0, "period-1")).verdict == "agrees"


def test_fewer_than_three_values_inside_is_under_resolved():
    band = paper.claim("T4-H0.4-6")                  # 1450-1475 rad/s, both ends closed: two values
    assert (band.low, band.high) == (1450.0, 1475.0)
    values = np.arange(1000.0, 2001.0, 25.0)
    v = paper.compare(sweep(values, ["period-1"] * values.size), band)
    assert v.verdict == "under-resolved" and v.found["n_values"] == 2
    stiff = paper.claim("T5-H0-p2-1")                # [1e9, 1.1e9] on a 0.25e9 grid: one value
    k = np.round(np.r_[0.1e9, np.arange(0.25e9, 8.01e9, 0.25e9)], 3)
    assert paper.compare(sweep(k, ["period-2"] * k.size, "contact_stiffness"), stiff).verdict == "under-resolved"


def test_a_whole_number_interval_is_resolved_when_it_holds_every_whole_number():
    band = paper.claim("T7-H1.5-qp-1")               # [4, 5] balls: two whole numbers, both on the grid
    assert (band.low, band.high, band.parameter) == (4.0, 5.0, "n_balls")
    balls = np.arange(4.0, 31.0)
    v = paper.compare(sweep(balls, ["quasi-periodic"] * balls.size, "n_balls"), band)
    assert v.verdict == "agrees" and v.found["n_values"] == 2
    gappy = np.r_[4.0, np.arange(6.0, 31.0)]          # 5 missing: one whole number of two
    assert paper.compare(sweep(gappy, ["quasi-periodic"] * gappy.size, "n_balls"), band).verdict == "under-resolved"


# --- lines, input checks, the legacy rule ------------------------------------------------------

def test_table_4_lines_within_one_bin_and_the_papers_rounding():
    band = paper.claim("T4-H1.5-4")                  # 0.37 and 0.63 f_r at 1400-1450 rad/s
    values = np.arange(1000.0, 2001.0, 25.0)
    tol = 1 / 100 + 0.005
    assert paper.line_tolerance(sweep(values, ["period-1"] * values.size)) == pytest.approx(tol)

    def lines(pair):
        return [pair if 1400 <= v <= 1450 else () for v in values]

    kinds = ["quasi-periodic"] * values.size
    close = sweep(values, kinds, lines=lines((0.37 + 0.014, 0.63 - 0.014)))
    assert paper.compare(close, band).verdict == "agrees"
    off = sweep(values, kinds, lines=lines((0.37 + 0.02, 0.63)))
    assert paper.compare(off, band).verdict == "disagrees"
    extra = sweep(values, kinds, lines=lines((0.37, 0.5, 0.63)))
    assert paper.compare(extra, band).verdict == "disagrees"
    # a line at a VC order |m ± f_vc/f_r| is the bearing's and is left out
    vc = sweep(values, kinds, lines=lines((0.37, 0.63, round(3 - 2.8266, 4))))
    assert paper.compare(vc, band).verdict == "agrees"


def test_compare_refuses_trends_and_the_wrong_parameter():
    with pytest.raises(ValueError, match="trend"):
        paper.compare(doubled(1050, 1150), paper.claim("F9-amplitude"))
    with pytest.raises(ValueError, match="bif must be a sweep over 'clearance'"):
        paper.compare(doubled(1050, 1150), paper.claim("T6-H0-p1-2"))


def test_compare_refuses_bad_input():
    good = doubled(1050, 1150)
    with pytest.raises(ValueError, match="bif.values must be a non-empty"):
        paper.compare(sweep([], []), DOUBLING)
    short = SimpleNamespace(**{**good.__dict__, "motion": good.motion[:-1]})
    with pytest.raises(ValueError, match="bif.motion must hold one motion per value"):
        paper.compare(short, DOUBLING)
    nan = SimpleNamespace(**{**good.__dict__, "values": np.r_[good.values[:-1], np.nan]})
    with pytest.raises(ValueError, match="bif.values must be finite"):
        paper.compare(nan, DOUBLING)
    with pytest.raises(ValueError, match=r"claim must be a Claim, not its key string; use paper.claim\('F7-doubling'\)"):
        paper.compare(good, "F7-doubling")
    for scale in (np.nan, np.inf):
        with pytest.raises(ValueError, match="scale must be finite"):
            paper.compare(good, DOUBLING, scale=scale)
    with pytest.raises(ValueError, match="rule must be one of"):
        paper.compare(good, DOUBLING, rule="lenient")
    with pytest.raises(ValueError, match="bif.values|bif.motion|claim|scale"):   # every check before any work
        paper.compare(sweep([], []), "F7-doubling", scale=np.nan)


def test_the_legacy_rule_gave_partly_for_one_value_of_the_widened_interval():
    # the rule before the share rule, kept for the audit's old totals
    assert paper.compare(doubled(1175, 1300), DOUBLING, rule="legacy").verdict == "partly"
    assert paper.compare(doubled(1200, 1300), DOUBLING, rule="legacy").verdict == "disagrees"
    only_p1 = paper.compare(sweep(SPEEDS, ["period-1"] * SPEEDS.size), MIXED, rule="legacy")
    assert only_p1.verdict == "partly"


def test_tally_and_figure_verdict():
    assert paper.tally(["agrees", "partly", "agrees", "under-resolved"]) == {
        "agrees": 2, "partly": 1, "disagrees": 0, "under-resolved": 1}
    # shares 1, 0.2 (one of five) and a trend's "partly" (0.5): mean 0.567
    claim = claim_(1050.0, 1200.0)
    one_in_five = paper.compare(at(SPEEDS, "period-2", lambda x: x == 1100), claim)
    fig = paper.figure_verdict([paper.compare(doubled(1050, 1150), DOUBLING), one_in_five, "partly",
                                "under-resolved"])
    assert fig["mean"] == pytest.approx((1 + 0.2 + 0.5) / 3) and fig["verdict"] == "partly"
    assert fig["counts"] == {"agrees": 1, "partly": 1, "disagrees": 1, "under-resolved": 1}
    assert paper.figure_verdict(["under-resolved"])["verdict"] == "under-resolved"
    assert paper.figure_verdict(["agrees"] * 9 + ["disagrees"])["verdict"] == "agrees"


def test_mixed_reason_names_every_kind_it_counts():
    # F7-mixed allows multiple periods besides its two kinds: period-2 values count, so the reason names them
    assert MIXED.also == ("multi-period",)
    kinds = ["quasi-periodic", "period-1", "period-2", "chaotic", "period-1", "indeterminate"]
    at_ = [kinds[i % len(kinds)] for i in range(SPEEDS.size)]
    v = paper.compare(sweep(SPEEDS, at_), MIXED)
    assert "a period of two or more" in v.reason and "period-1" in v.reason
    n_ok, n_ref = v.found["n_ok"], v.found["n_ref"]
    assert v.reason.startswith(f"{n_ok} of {n_ref} ")
    head = v.reason.split("; ")[0]                     # "n of m core values ... show ... (counts)"
    counts = head[head.rindex("(") + 1:head.rindex(")")].split(", ")
    counts = [int(part.split("×")[1]) if "×" in part else int(part.split()[0]) for part in counts]
    assert sum(counts) == n_ref                       # the counts in brackets cover every value read
