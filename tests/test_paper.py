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
    assert sources == ({f"Fig. {n}" for n in range(7, 20)} | {f"Table {n}" for n in range(4, 8)}
                       | {"Figs. 7-8", "Conclusions"})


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


# --- issue 20, sections 3-5: the claims added, and the checks that test the paper's sentences ------

def test_new_claims_encode_the_paper_words():
    # "when the bearing stiffness is large, the system shows chaotic motion": Table 5's last band at H = 0
    c = paper.claim("F11-chaotic")
    assert (c.source, c.H, c.parameter, c.kinds, c.how) == ("Fig. 11", 0.0, "contact_stiffness", ("chaotic",), "region")
    assert (c.low, c.high) == (paper.claim("T5-H0-qp-3").low, paper.claim("T5-H0-qp-3").high) == (4.4e9, 8e9)
    # "single periodic motion when the number of balls is taken at a larger value": where both rows of Table 7 agree
    for key, H in (("F17-simpler", 0.0), ("F17-simpler-H1.5", 1.5)):
        c = paper.claim(key)
        assert (c.source, c.H, c.kinds, c.low, c.high) == ("Fig. 17", H, ("period-1",), 15.0, 30.0)
        assert all(t.low <= 15 and t.high == 30 for t in paper.claims(source="Table 7") if t.key in
                   ("T7-H0-p1-2", "T7-H1.5-p1-2"))
    # conclusion (1): between omega_c and 2 omega_c, and between 2 and 3 omega_c, omega_c = 625 rad/s (Fig. 7)
    assert paper.FIRST_CRITICAL == paper.claim("F7-resonance").low == 625.0
    c1, c2 = paper.claim("C1-periodic"), paper.claim("C1-rich")
    assert (c1.source, c1.H, c1.low, c1.high, set(c1.kinds), c1.how) == (
        "Conclusions", 0.4, 625.0, 1250.0, {"period-1", "multi-period"}, "region")
    assert (c2.low, c2.high, set(c2.kinds), c2.how) == (1250.0, 1875.0, {"period-1", "multi-period",
                                                                          "quasi-periodic"}, "mixed")
    # the statements of section 4 of issue 20, each a trend claim of the figure the paper states it for
    where = {"F8-stable-high": ("Figs. 7-8", 0.4), "F9-multi-share": ("Fig. 9", None),
             "F10-mainly-low": ("Fig. 10", None), "F10-freq-rises": ("Fig. 10", None),
             "F11-x-falls-p1": ("Fig. 11", 1.0), "F13-elliptical": ("Fig. 13", 1.0),
             "F14-fewer-types": ("Fig. 14", 2.0), "F16-p1-to-qp": ("Fig. 16", None),
             "F19-regular": ("Fig. 19", 1.5), "F19-round": ("Fig. 19", None), "F18-lines": ("Fig. 18", None)}
    for key, (source, H) in where.items():
        c = paper.claim(key)
        assert (c.source, c.H, c.how) == (source, H, "trend") and c.printed and c.note, key
    assert set(paper.TREND_CHECKS) <= {c.key for c in paper.claims(how="trend")}


def test_inference_and_readings_are_marked():
    assert [c.key for c in paper.CLAIMS if c.inference] == ["F8-gap"]
    assert paper.CALIBRATED_ON == {"Fig. 7"}
    t5 = paper.claim("T5-H0-qp-2")
    assert set(t5.printed) == {"[1.09,1.7e9]", "[1.e9,1.7e9]"} and "1.2" in t5.note and "10⁹ N/m^1.5" in t5.words
    t6 = paper.claim("T6-H0-p1-1")
    assert t6.printed == ("[0,0.3e-5]",) and "0-0.3 µm" in t6.note and t6.words.endswith("µm")
    assert (t6.low, t6.high) == (0.0, 0.3e-6)


ORDERS = np.round(np.arange(0.0, 5.001, 0.01), 2)


def spectral(values, kinds, x=None, y=None, lines=None, radius=None, parameter="speed"):
    """A stand-in sweep with amplitude spectra: ``x``, ``y`` map orders to amplitudes (same at every value)
    or are lists of such maps, one per value."""
    b = sweep(values, kinds, parameter, lines=lines, radius=radius)
    n = len(values)

    def array(spec):
        spec = spec if isinstance(spec, list) else [spec or {1.0: 1.0}] * n
        out = np.zeros((n, ORDERS.size))
        for i, s in enumerate(spec):
            for o, a in s.items():
                out[i, np.argmin(np.abs(ORDERS - o))] = a
        return out

    b.parts, b.orders = ["disc1"], ORDERS
    b.spectra = {"disc1": {"x": array(x), "y": array(y)}}
    return b


BALLS = np.arange(4.0, 31.0)
KS = np.round(np.arange(0.1e9, 8.001e9, 0.1e9), 3)


def test_fewer_lines_counts_sub_harmonic_lines_only():
    c = paper.claim("F12-fewer-lines")
    n = KS.size
    sub = {0.0: sweep(KS, ["period-2"] * n, "contact_stiffness", lines=[(0.5,)] * n),
           1.0: sweep(KS, ["period-1"] * n, "contact_stiffness")}
    assert paper.check_trend(c, sub).verdict == "agrees"
    # without the maneuver the only extra line is a harmonic (2 f_r), or a VC line (|3 - f_vc/f_r| = 0.1734)
    for extra in ((2.0,), (round(3 - 2.8266, 4),)):
        more = {0.0: sweep(KS, ["period-1"] * n, "contact_stiffness", lines=[extra] * n),
                1.0: sweep(KS, ["period-1"] * n, "contact_stiffness")}
        assert paper.check_trend(c, more).verdict == "disagrees", extra


def test_few_balls_give_more_lines():
    c = paper.claim("F18-lines")
    n = BALLS.size

    def load(few):
        return sweep(BALLS, ["chaotic"] * n, "n_balls", lines=[(0.3, 0.6) if (v < 17) == few else () for v in BALLS])

    assert paper.check_trend(c, {0.0: load(True), 1.5: load(True)}).verdict == "agrees"
    assert paper.check_trend(c, {0.0: load(True), 1.5: load(False)}).verdict == "partly"
    assert paper.check_trend(c, {0.0: load(False), 1.5: load(False)}).verdict == "disagrees"


def test_half_line_is_judged_at_twice_the_critical_speed_at_H0_only():
    c = paper.claim("F10-half")
    speeds = np.arange(1000.0, 2001.0, 12.5)

    def at(speed_lines):
        return sweep(speeds, ["period-2"] * speeds.size, lines=[speed_lines.get(v, ()) for v in speeds])

    assert paper.check_trend(c, {0.0: at({1250.0: (0.5,)})}).verdict == "agrees"
    assert paper.check_trend(c, {0.0: at({1262.5: (0.5,)})}).verdict == "partly"
    assert paper.check_trend(c, {0.0: at({1250.0: (0.33,)})}).verdict == "disagrees"
    # half lines at every speed of another load do not count
    with pytest.raises(KeyError):
        paper.check_trend(c, {0.4: at({v: (0.5,) for v in speeds})})


def test_x_and_y_displacements_are_told_apart():
    n = KS.size
    big, small = {1.0: 2.0}, {1.0: 1.0}
    x_smaller = {0.0: spectral(KS, ["period-1"] * n, x=big, y=small, parameter="contact_stiffness"),
                 1.0: spectral(KS, ["period-1"] * n, x=small, y=big, parameter="contact_stiffness")}
    # the orbit radius is the same with and without: only the direction decides
    assert paper.check_trend(paper.claim("F13-x-smaller"), x_smaller).verdict == "agrees"
    assert paper.check_trend(paper.claim("F19-y-smaller"), x_smaller).verdict == "disagrees"
    y_smaller = {0.0: x_smaller[1.0], 1.5: x_smaller[0.0]}
    assert paper.check_trend(paper.claim("F19-y-smaller"), y_smaller).verdict == "agrees"
    assert paper.check_trend(paper.claim("F13-x-smaller"), {0.0: y_smaller[0.0], 1.0: y_smaller[1.5]}).verdict == \
        "disagrees"
    # rms: one line of amplitude A is a sine of RMS A / sqrt(2)
    assert np.allclose(paper.rms(x_smaller[0.0], "x"), 2.0 / np.sqrt(2))


def test_chaotic_at_large_stiffness_and_single_periodic_with_many_balls():
    c = paper.claim("F11-chaotic")
    chaotic = at(KS, "chaotic", lambda v: v >= 4.4e9, parameter="contact_stiffness")
    banded = at(KS, "quasi-periodic", lambda v: v >= 4.4e9, parameter="contact_stiffness")
    assert paper.compare(chaotic, c).verdict == "agrees"
    assert paper.compare(banded, c).verdict == "disagrees"           # a band is not chaos here
    c = paper.claim("F17-simpler")
    assert paper.compare(at(BALLS, "period-1", lambda v: v >= 13, "chaotic", "n_balls"), c).verdict == "agrees"
    assert paper.compare(at(BALLS, "period-1", lambda v: v >= 25, "chaotic", "n_balls"), c).verdict == "disagrees"


def resonant(peak, speeds=np.arange(500.0, 1001.0, 25.0)):
    return sweep(speeds, ["period-1"] * speeds.size, radius=1.0 / (1.0 + ((speeds - peak) / 50.0) ** 2))


def test_resonance_rises_over_the_four_loads_within_a_grid_step():
    c = paper.claim("F9-resonance")

    def judge(peaks):
        return paper.check_trend(c, {H: resonant(p) for H, p in zip((0.0, 0.4, 1.0, 1.5), peaks)}).verdict

    assert judge((600, 625, 650, 700)) == "agrees"
    assert judge((600, 650, 625, 700)) == "agrees"          # a fall of one grid step is within the tolerance
    assert judge((600, 700, 550, 650)) == "partly"          # it rises from first to last only
    assert judge((600, 600, 600, 600)) == "disagrees"
    assert judge((600, 600, 600, 625)) == "disagrees"       # one grid step is no rise


def test_qp_onset_is_the_first_band_not_a_third_line():
    c = paper.claim("F9-qp-onset")
    speeds = np.arange(1000.0, 2001.0, 12.5)

    def load(p3_from, qp_from):
        kinds = ["quasi-periodic" if v >= qp_from else "period-3" if v >= p3_from else "period-1" for v in speeds]
        return sweep(speeds, kinds, lines=[(0.33,) if k == "period-3" else () for k in kinds])

    # period-3 (a 1/3 line) from 1100 rad/s at H = 0 moves no onset: the band starts at 1500, then at 1300
    assert paper.check_trend(c, {0.0: load(1100, 1500), 1.5: load(3000, 1300)}).verdict == "disagrees"
    assert paper.check_trend(c, {0.0: load(1100, 1300), 1.5: load(3000, 1500)}).verdict == "agrees"
    assert paper.check_trend(c, {0.0: load(3000, 1300), 1.5: load(3000, 3000)}).verdict == "agrees"   # no band


def test_round_orbits_need_an_axis_ratio():
    t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    c = paper.claim("F19-round")
    circles = {(n, H): (np.cos(t), np.sin(t)) for n in (20, 30) for H in (0.0, 1.5)}
    flat = {k: (x, 0.5 * y) for k, (x, y) in circles.items()}
    assert paper.check_trend(c, circles).verdict == "agrees"
    assert paper.check_trend(c, flat).verdict == "disagrees"
    # a circle drawn slanted is still round, a slanted line is not
    assert paper.axis_ratio(np.cos(t) + np.sin(t), np.cos(t) - np.sin(t)) == pytest.approx(1.0)
    assert paper.axis_ratio(np.cos(t), np.cos(t)) == pytest.approx(0.0, abs=1e-7)


def test_stable_and_small_at_high_speed():
    c = paper.claim("F8-stable-high")
    speeds = np.arange(500.0, 2501.0, 25.0)
    wild = sweep(speeds, ["chaotic"] * speeds.size, radius=np.full(speeds.size, 2.0))
    calm = sweep(speeds, ["period-1"] * speeds.size, radius=np.full(speeds.size, 1.0))
    calm_big = sweep(speeds, ["period-1"] * speeds.size, radius=np.full(speeds.size, 3.0))
    assert paper.check_trend(c, {0.0: wild, 0.4: calm}).verdict == "agrees"
    assert paper.check_trend(c, {0.0: wild, 0.4: calm_big}).verdict == "partly"
    assert paper.check_trend(c, {0.0: calm, 0.4: wild}).verdict == "disagrees"


def test_multi_periodic_share_rises():
    c = paper.claim("F9-multi-share")
    speeds = np.arange(1000.0, 2001.0, 12.5)

    def load(n_multi):
        return sweep(speeds, ["period-2" if i < n_multi else "period-1" for i in range(speeds.size)])

    assert paper.check_trend(c, {0.0: load(5), 0.4: load(10), 1.0: load(20), 1.5: load(30)}).verdict == "agrees"
    assert paper.check_trend(c, {0.0: load(30), 0.4: load(20), 1.0: load(10), 1.5: load(5)}).verdict == "disagrees"


def test_low_frequency_and_its_rise():
    speeds = np.arange(1000.0, 2001.0, 50.0)
    n = speeds.size

    def load(spec):
        return spectral(speeds, ["period-1"] * n, x=spec, y=spec)

    low = {H: load({0.5: 1.0, 1.0: 1.0}) for H in (0.0, 1.5)}
    high = {H: load({1.0: 0.5, 3.0: 1.0}) for H in (0.0, 1.5)}
    assert paper.check_trend(paper.claim("F10-mainly-low"), low).verdict == "agrees"
    assert paper.check_trend(paper.claim("F10-mainly-low"), high).verdict == "disagrees"
    rising = {0.0: load({0.5: 1.0, 1.0: 1.0}), 0.4: load({0.5: 0.5, 1.0: 1.0}), 1.5: load({1.0: 1.0})}
    c = paper.claim("F10-freq-rises")
    assert paper.check_trend(c, rising).verdict == "agrees"
    assert paper.check_trend(c, {H: rising[h] for H, h in zip((0.0, 0.4, 1.5), (1.5, 0.4, 0.0))}).verdict == \
        "disagrees"


def test_displacement_falls_with_stiffness_where_single_periodic():
    c = paper.claim("F11-x-falls-p1")
    kinds = ["period-1"] * KS.size
    falling = {1.0: sweep(KS, kinds, "contact_stiffness", radius=1.0 / KS)}
    rising = {1.0: sweep(KS, kinds, "contact_stiffness", radius=KS)}
    assert paper.check_trend(c, falling).verdict == "agrees"
    assert paper.check_trend(c, rising).verdict == "disagrees"
    # values that are not period-1 are not judged
    none = {1.0: sweep(KS, ["chaotic"] * KS.size, "contact_stiffness", radius=KS)}
    assert paper.check_trend(c, none).verdict == "under-resolved"


def test_elliptical_orbit_is_one_line_at_f_r():
    c = paper.claim("F13-elliptical")
    n = KS.size
    ellipse = {1.0: spectral(KS, ["period-1"] * n, x={1.0: 2.0}, y={1.0: 1.0, 2.0: 0.1}, parameter="contact_stiffness")}
    two = {1.0: spectral(KS, ["period-2"] * n, x={0.5: 1.0, 1.0: 1.0}, y={1.0: 1.0}, parameter="contact_stiffness")}
    assert paper.check_trend(c, ellipse).verdict == "agrees"
    assert paper.check_trend(c, two).verdict == "disagrees"


def test_fewer_bifurcation_types_and_single_to_quasi_periodic():
    cs = np.round(np.arange(0.0, 2.001e-5, 0.5e-6), 12)
    n = cs.size

    def load(kinds):
        return sweep(cs, kinds, "clearance")

    three = load(["period-1"] * 10 + ["period-2"] * 10 + ["quasi-periodic"] * (n - 20))
    two = load(["period-1"] * 20 + ["quasi-periodic"] * (n - 20))
    c = paper.claim("F14-fewer-types")
    assert paper.check_trend(c, {0.0: three, 2.0: two}).verdict == "agrees"
    assert paper.check_trend(c, {0.0: two, 2.0: two}).verdict == "disagrees"
    assert paper.check_trend(c, {0.0: two, 2.0: three}).verdict == "disagrees"
    c = paper.claim("F16-p1-to-qp")
    backwards = load(["quasi-periodic"] * 20 + ["period-1"] * (n - 20))
    assert paper.check_trend(c, {0.0: three, 2.0: two}).verdict == "agrees"
    assert paper.check_trend(c, {0.0: three, 2.0: backwards}).verdict == "partly"
    assert paper.check_trend(c, {0.0: backwards, 2.0: backwards}).verdict == "disagrees"


def test_more_regular_with_the_maneuver():
    c = paper.claim("F19-regular")
    n = BALLS.size
    irregular = sweep(BALLS, ["chaotic"] * n, "n_balls")
    regular = sweep(BALLS, ["period-1"] * n, "n_balls")
    assert paper.check_trend(c, {0.0: irregular, 1.5: regular}).verdict == "agrees"
    assert paper.check_trend(c, {0.0: regular, 1.5: irregular}).verdict == "disagrees"


def test_check_trend_refuses_what_it_cannot_judge():
    with pytest.raises(ValueError, match="trend claims"):
        paper.check_trend(paper.claim("F7-p1"), {0.0: doubled(1050, 1150)})
    with pytest.raises(ValueError, match="trend claims"):
        paper.check_trend("F19-regular", {0.0: doubled(1050, 1150)})
    with pytest.raises(ValueError, match="sweeps"):
        paper.check_trend(paper.claim("F19-regular"), {})
