"""rotorlab.paper_audit: the audit's bookkeeping, on stand-in sweeps whose verdicts are known by hand."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from rotorlab import MotionClass, paper, paper_audit as audit

SPEEDS = np.arange(500.0, 2501.0, 25.0)


def sweep(kind_at, values=SPEEDS, parameter="speed"):
    """A stand-in for a Bifurcation: ``kind_at(value)`` is a word of the paper ("period-2", "chaotic")."""
    motion = []
    for v in values:
        k = kind_at(v)
        motion.append(MotionClass("periodic", period=int(k.split("-")[1])) if k.startswith("period-")
                      else MotionClass(k))
    return SimpleNamespace(parameter=parameter, values=np.asarray(values, float), motion=motion,
                           settings={"revolutions": 300, "discard": 200},
                           radius={"disc1": np.ones(len(values))})


FIG7_REGIONS = [paper.claim(k) for k in ("F7-p1-low", "F7-p1", "F7-doubling")]


def test_a_sweep_as_the_paper_describes_it_agrees_and_one_without_the_doubling_does_not():
    as_printed = sweep(lambda v: "period-2" if 1050 <= v <= 1150 else "period-1")
    judged = audit.judge_claims(lambda c: as_printed, None, claims=FIG7_REGIONS)
    assert {k: v.verdict for k, v in judged.items()} == dict.fromkeys(judged, "agrees")
    flat = sweep(lambda v: "period-1")
    judged = audit.judge_claims(lambda c: flat, None, claims=FIG7_REGIONS)
    assert [judged[c.key].verdict for c in FIG7_REGIONS] == ["agrees", "agrees", "disagrees"]
    # by hand: the doubling's core 1075-1125 holds three speeds, none of them doubled
    assert judged["F7-doubling"].found["share"] == 0.0 and judged["F7-doubling"].found["n_values"] == 3


def test_judge_prints_the_reason_in_the_papers_units():
    stiffness = np.arange(0.5e9, 8.01e9, 0.5e9)
    c = next(c for c in paper.claims(source="Table 5", H=0.0) if c.how == "region")
    v = audit.judge(sweep(lambda k: "period-1", stiffness, "contact_stiffness"), c)
    # the values in the reason are in 10^9 N/m^1.5, as Table 5 prints them: no "e+09" in it
    assert "e+09" not in v.reason and "e+9" not in v.reason
    assert v.verdict == paper.compare(sweep(lambda k: "period-1", stiffness, "contact_stiffness"), c, 1e-9).verdict


def test_trend_claims_take_check_trend_or_the_chapters_rows():
    trend = paper.claim("F9-amplitude")                  # decided by a chapter's check, not check_trend
    assert trend.how == "trend" and trend.key not in paper.TREND_CHECKS
    rows = [("F9-amplitude", "median orbit radius 40, 38 µm", "partly"),
            ("F7-p1", "ignored: not a trend claim", "disagrees")]
    judged = audit.judge_claims(lambda c: sweep(lambda v: "period-1"), None, rows, claims=[trend, paper.claim("F7-p1")])
    assert judged["F9-amplitude"].verdict == "partly" and judged["F9-amplitude"].found["share"] == 0.5
    assert judged["F7-p1"].verdict == "agrees"           # the rule, not the row
    with pytest.raises(ValueError, match="F9-amplitude"):
        audit.judge_claims(lambda c: None, None, [], claims=[trend])


def test_figure_summary_is_the_mean_share_counted_by_hand():
    keys = [c.key for c in audit.claims_of("Fig. 10")]
    words = ["agrees", "partly", "disagrees"]
    judged = {k: audit.as_verdict(paper.claim(k), words[i % 3], "") for i, k in enumerate(keys)}
    n = {w: sum(words[i % 3] == w for i in range(len(keys))) for w in words}
    mean = (n["agrees"] + 0.5 * n["partly"]) / len(keys)
    word, reason = audit.figure_summary(judged, "Fig. 10")
    assert word == ("reproduced" if mean >= 0.9 else "partly" if mean >= 0.5 else "not")
    assert reason == (f"mean share {100 * mean:.0f} %; {n['agrees']} agree, {n['partly']} partly, "
                      f"{n['disagrees']} disagree of {len(keys)}")


def test_legacy_rule_gave_partly_to_one_value_just_outside_the_interval():
    # period-2 only at 1175 rad/s: outside 1050-1150, inside it widened by one step
    one_outside = sweep(lambda v: "period-2" if v == 1175 else "period-1")
    judged = audit.judge_claims(lambda c: one_outside, None, claims=FIG7_REGIONS)
    old = audit.legacy_verdicts(judged, lambda c: one_outside)
    assert judged["F7-doubling"].verdict == "disagrees" and old["F7-doubling"] == "partly"
    assert old["F7-p1"] == judged["F7-p1"].verdict == "agrees"


def test_every_claim_is_shown_with_exactly_one_figure_or_table():
    shown = [c.key for s in audit.SOURCES for c in audit.claims_of(s)]
    assert sorted(shown) == sorted(c.key for c in paper.CLAIMS)
    assert sum(len(audit.claims_of(s)) for s in audit.CLAIM_SOURCES) == len(paper.CLAIMS)
    assert {c.key for c in audit.claims_of("Fig. 8")} >= {c.key for c in paper.CLAIMS if c.source == "Figs. 7-8"}


def test_claim_text_gives_the_papers_print_and_the_books_reading():
    c = paper.Claim("x", "Fig. 9", 0.0, "speed", 500.0, 700.0, ("period-1",), "region", "a | b",
                    printed=("500 \\sim 700 \\omega",), note="read as", inference=True)
    text = audit.claim_text(c)
    assert text == "a / b — printed: “500 ~ 700 ω” — *our inference, not the paper's sentence* — *note: read as*"
    assert audit.claim_text(paper.claim("F7-p1")).endswith("*in-sample at 5 µm*")     # Fig. 7 chose 5 µm


def test_undecided_reasons_are_read_from_the_classifiers_sentences():
    said = {
        "λ = 0.002 ± 0.003: consistent with 0, but no free line, and the points are no VC torus":
            "λ within 2σ of 0, but no free line and no VC torus",
        "λ = 0.001 ± 0.004: consistent with 0, but the samples say chaotic (spread)":
            "λ within 2σ of 0, but the samples say chaotic",
        "λ = -0.01 ± 0.001, which says locked, but a free line at 0.25 f_r, where": "λ < 0 (locked), but a steady line at 0.25 f_r",
        "λ = 0.01 ± 0.004: neither consistent with 0 nor beyond the margin; a line": "λ between 2σ and 3σ from 0",
        "the run has not settled": "other",
    }
    for reason, short in said.items():
        assert audit.undecided_reason(MotionClass("indeterminate", reason=reason)) == short
    assert audit.undecided_reason(MotionClass("indeterminate")) == "other"


def test_share_text():
    v = audit.as_verdict(paper.claim("F9-amplitude"), "agrees", "")
    assert audit.share_text(v) == "100 %"
    judged = audit.judge_claims(lambda c: sweep(lambda v: "period-1"), None, claims=FIG7_REGIONS)
    assert audit.share_text(judged["F7-doubling"]) == "0 % (3)"


@pytest.mark.parametrize("call, match", [
    (lambda: audit.judge(sweep(lambda v: "period-1"), "F7-p1"), "claim must be a rotorlab.paper.Claim"),
    (lambda: audit.as_verdict(paper.claim("F9-amplitude"), "maybe", ""), "verdict"),
    (lambda: audit.as_verdict(paper.claim("F9-amplitude"), "under-resolved", ""), "verdict"),
    (lambda: audit.claims_of("Fig. 99"), "source"),
    (lambda: audit.judge_claims(lambda c: None, None, claims=["F7-p1"]), "claim must be"),
])
def test_bad_input_is_refused_with_the_parameter_named(call, match):
    with pytest.raises(ValueError, match=match):
        call()
