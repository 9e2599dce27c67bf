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


def test_exact_match_agrees():
    v = paper.compare(doubled(1050, 1150), DOUBLING)
    assert v.verdict == "agrees" and v.found["n_ok"] == v.found["n_ref"] == 3     # core 1075-1125


def test_an_edge_shifted_by_one_grid_step_agrees():
    assert paper.compare(doubled(1075, 1150), DOUBLING).verdict == "agrees"
    assert paper.compare(doubled(1050, 1125), DOUBLING).verdict == "agrees"
    assert paper.compare(doubled(1075, 1125), DOUBLING).verdict == "agrees"


def test_an_edge_shifted_by_two_grid_steps_is_partly():
    assert paper.compare(doubled(1100, 1150), DOUBLING).verdict == "partly"
    # the region just outside the claimed interval, within the one-step widening
    assert paper.compare(doubled(1175, 1300), DOUBLING).verdict == "partly"


def test_a_wrong_kind_disagrees():
    v = paper.compare(sweep(SPEEDS, ["chaotic"] * SPEEDS.size), DOUBLING)
    assert v.verdict == "disagrees" and "chaotic" in v.reason


def test_a_region_two_steps_away_disagrees():
    assert paper.compare(doubled(1200, 1300), DOUBLING).verdict == "disagrees"


def test_chaos_is_the_papers_quasi_periodic_band():
    qp = paper.claim("F8-qp")                        # quasi-periodic at 1450-1900 rad/s
    kinds = ["chaotic" if 1450 <= v <= 1900 else "period-1" for v in SPEEDS]
    assert paper.compare(sweep(SPEEDS, kinds), qp).verdict == "agrees"
    kinds = ["indeterminate" if 1450 <= v <= 1900 else "period-1" for v in SPEEDS]
    assert paper.compare(sweep(SPEEDS, kinds), qp).verdict == "disagrees"


def test_missing_region_of_an_absent_claim():
    values = np.arange(0.0, 2.001e-5, 0.625e-6)
    none = paper.claim("T6-H2-p2-none")             # no double periodic region at H = 2
    assert paper.compare(sweep(values, ["period-1"] * values.size, "clearance"), none).verdict == "agrees"
    one = ["period-2" if i == 10 else "period-1" for i in range(values.size)]
    assert paper.compare(sweep(values, one, "clearance"), none).verdict == "partly"
    two = ["period-2" if i in (10, 11) else "period-1" for i in range(values.size)]
    assert paper.compare(sweep(values, two, "clearance"), none).verdict == "disagrees"


def test_single_value_claims_use_the_neighbours_for_partly():
    balls = np.arange(4.0, 31.0)
    five = paper.claim("T7-H0-p1-1")                 # period-1 at 5 balls
    at = ["period-1" if n == 5 else "quasi-periodic" for n in balls]
    assert paper.compare(sweep(balls, at, "n_balls"), five).verdict == "agrees"
    beside = ["period-1" if n == 6 else "quasi-periodic" for n in balls]
    assert paper.compare(sweep(balls, beside, "n_balls"), five).verdict == "partly"
    far = ["period-1" if n == 8 else "quasi-periodic" for n in balls]
    assert paper.compare(sweep(balls, far, "n_balls"), five).verdict == "disagrees"


def test_mixed_needs_each_kind():
    mixed = paper.claim("F7-mixed")
    alternating = ["quasi-periodic" if (v // 25) % 2 else "period-1" for v in SPEEDS]
    assert paper.compare(sweep(SPEEDS, alternating), mixed).verdict == "agrees"
    only_p1 = paper.compare(sweep(SPEEDS, ["period-1"] * SPEEDS.size), mixed)
    assert only_p1.verdict == "partly" and "not every kind" in only_p1.reason


def test_peak_within_one_grid_step():
    resonance = paper.claim("F7-resonance")
    for peak, expected in ((650.0, "agrees"), (600.0, "agrees"), (675.0, "disagrees")):
        radius = 1.0 / (1.0 + ((SPEEDS - peak) / 30.0) ** 2)
        assert paper.compare(sweep(SPEEDS, ["period-1"] * SPEEDS.size, radius=radius), resonance).verdict == expected


def test_change_of_kind_near_the_stated_value():
    change = paper.claim("F8-bifurcation")           # at 1850 rad/s
    at = ["period-1" if v < 1875 else "period-2" for v in SPEEDS]
    assert paper.compare(sweep(SPEEDS, at), change).verdict == "agrees"
    late = ["period-1" if v < 1925 else "period-2" for v in SPEEDS]
    assert paper.compare(sweep(SPEEDS, late), change).verdict == "disagrees"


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


def test_tally():
    assert paper.tally(["agrees", "partly", "agrees"]) == {"agrees": 2, "partly": 1, "disagrees": 0}


def test_mixed_reason_names_every_kind_it_counts():
    # F7-mixed allows multiple periods besides its two kinds: period-2 values count, so the reason names them
    mixed = paper.claim("F7-mixed")
    assert mixed.also == ("multi-period",)
    kinds = ["quasi-periodic", "period-1", "period-2", "chaotic", "period-1", "indeterminate"]
    at = [kinds[i % len(kinds)] for i in range(SPEEDS.size)]
    v = paper.compare(sweep(SPEEDS, at), mixed)
    assert "a period of two or more" in v.reason and "period-1" in v.reason
    n_ok, n_ref = v.found["n_ok"], v.found["n_ref"]
    assert v.reason.startswith(f"{n_ok} of {n_ref} ")
    counts = [int(part.split("×")[1]) if "×" in part else int(part.split()[0])
              for part in v.reason[v.reason.rindex("(") + 1:v.reason.rindex(")")].split(", ")]
    assert sum(counts) == n_ref                       # the counts in brackets cover every value read
