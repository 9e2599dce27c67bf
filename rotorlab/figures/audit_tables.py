"""The audit's verdicts: every claim of the paper judged on the book's sweeps, at both clearances.

:func:`audit_verdicts` says which sweep decides each claim (:mod:`rotorlab.figures.study_sweeps`) and
judges it with :func:`rotorlab.paper_audit.judge_claims`, taking the chapters' own trend verdicts
(:func:`rotorlab.figures.booktables.load_factor_claims`, :func:`~rotorlab.figures.booktables.bearing_claims`)
where the general trend check does not decide. :func:`audit_judgement` keeps the verdicts of both
clearances in the cache, keyed on the judging code (:data:`JUDGING_MODULES`) as well as the sweeps'.
The audit appendix (``book/audit.ipynb``) reads them.

Examples
--------
>>> "figures/audit_tables.py" in JUDGING_MODULES and "paper_rule.py" in JUDGING_MODULES
True
"""
from __future__ import annotations

import json

import numpy as np

from .. import paper
from ..cache import cached, source_fingerprint
from ..paper_audit import judge_claims, legacy_verdicts
from .booktables import bearing_claims, load_factor_claims
from .study_sweeps import (RESONANCE_LOADS, SMALL, STATED, STUDIES, STUDY1_LOADS, STUDY2_LOADS, audit_sweeps,
                           round_orbit_runs)


def _audit_bearing_sweeps(sweeps, clearance, name):
    # {H: Bifurcation} of one bearing study; the clearance study sweeps the clearance itself (one sweep).
    source = sweeps["study3"] if clearance == SMALL or name == "clearance" else sweeps["study3_stated"]
    return {H: source[name, H] for H in STUDIES[name]["loads"]}


def _audit_sweep_of(sweeps, clearance):
    def sweep_of(c):
        if c.source in ("Fig. 7", "Fig. 8", "Conclusions"):
            return sweeps["study1"][clearance, c.H]
        if c.source == "Table 4":
            return sweeps["study2"][clearance, c.H]
        return _audit_bearing_sweeps(sweeps, clearance, c.parameter)[c.H]
    return sweep_of


def _audit_trend_sweeps_of(sweeps, clearance):
    s1, s2 = sweeps["study1"], sweeps["study2"]

    def trend_sweeps_of(c):
        if c.key == "F8-stable-high":
            return {H: s1[clearance, H] for H in STUDY1_LOADS}
        if c.key == "F9-resonance":
            return {**{H: s1[clearance, H] for H in STUDY1_LOADS},
                    **{H: sweeps["resonance"][clearance, H] for H in RESONANCE_LOADS}}
        if c.key == "F10-half":
            return {0.0: s2[clearance, 0.0]}
        if c.key == "F19-round":
            runs = round_orbit_runs(clearance)
            return {k: (r.displacement("disc1", "x"), r.displacement("disc1", "y")) for k, r in runs.items()}
        if c.parameter == "speed":
            return {H: s2[clearance, H] for H in STUDY2_LOADS}
        return _audit_bearing_sweeps(sweeps, clearance, c.parameter)
    return trend_sweeps_of


def audit_verdicts(sweeps: dict, clearance: float, *, legacy: bool = False):
    """Every claim of :data:`rotorlab.paper_claims.CLAIMS` judged at one clearance on the book's sweeps
    (:func:`~rotorlab.figures.study_sweeps.audit_sweeps`): ``{key: Verdict}`` from :func:`rotorlab.paper_audit.judge_claims`.

    A claim of Figs. 7-8 and the conclusions is judged on Study 1's sweep at its ``H``, a row of
    Table 4 on Study 2's, a claim of Figs. 11-19 and Tables 5-7 on its bearing study's (at 50 µm the
    stiffness and ball studies of :data:`~rotorlab.figures.study_sweeps.STATED_STUDIES`; the clearance study is one sweep for both);
    the trend claims that :func:`rotorlab.paper_trends.check_trend` does not decide take the verdicts of
    :func:`~rotorlab.figures.booktables.load_factor_claims` and :func:`~rotorlab.figures.booktables.bearing_claims`. With ``legacy=True`` it returns
    ``(verdicts, old)``, ``old`` the verdict strings under the first rule
    (:func:`rotorlab.paper_audit.legacy_verdicts`).
    """
    sweep_of = _audit_sweep_of(sweeps, clearance)
    chapter = list(load_factor_claims({H: sweeps["study2"][clearance, H] for H in STUDY2_LOADS}))
    for name in STUDIES:
        chapter += [(key, found, v) for key, _, found, v in
                    bearing_claims(name, _audit_bearing_sweeps(sweeps, clearance, name)) if key]
    judged = judge_claims(sweep_of, _audit_trend_sweeps_of(sweeps, clearance), chapter)
    return (judged, legacy_verdicts(judged, sweep_of)) if legacy else judged


#: The modules whose code turns finished sweeps into the audit's verdicts. The cache's code
#: fingerprint (:func:`rotorlab.cache.code_fingerprint`) covers the sweeps but leaves these out, so
#: :func:`audit_judgement` puts their source into the key of its entry.
JUDGING_MODULES = ("paper_claims.py", "paper_rule.py", "paper_trends.py", "paper_audit.py", "figures/booktables.py",
                   "figures/audit_tables.py")


def _plain(x):
    # found values as JSON keeps them (tuples become lists), so that a hit and a miss return the same
    return json.loads(json.dumps(x))


def audit_judgement(*, cache: bool = True) -> dict:
    """The audit's verdicts of every claim at both clearances, computed once and cached.

    ``{SMALL: {key: Verdict}, STATED: {key: Verdict}, "old": {key: verdict}}``: :func:`audit_verdicts`
    on :func:`~rotorlab.figures.study_sweeps.audit_sweeps` at 5 µm (with the first rule's verdicts, ``"old"``) and at 50 µm. Loading
    every sweep and judging 500 claims takes seconds; the verdicts are stored in the cache
    (namespace ``"audit"``) under a key that covers the sweeps' code (the cache's fingerprint), the
    judging code (:data:`JUDGING_MODULES`) and the claims, so that a change to any of them judges again.
    """
    def compute():
        sweeps = audit_sweeps()
        small, old = audit_verdicts(sweeps, SMALL, legacy=True)
        stated = audit_verdicts(sweeps, STATED)
        meta = {tag: {k: [v.verdict, v.reason, v.found] for k, v in judged.items()}
                for tag, judged in (("small", small), ("stated", stated))}
        meta["old"] = old
        return {"n_claims": np.array(len(paper.CLAIMS))}, _plain(meta)

    inputs = {"f": audit_judgement, "judging_code": source_fingerprint(JUDGING_MODULES),
              "claims": [c.key for c in paper.CLAIMS],
              "clearances": [SMALL, STATED]}
    _, meta = cached("audit", inputs, compute, expect={"n_claims": ()}, meta=True, enabled=cache)
    out = {c: {k: paper.Verdict(paper.claim(k), verdict, reason, found) for k, (verdict, reason, found) in
               meta[tag].items()} for c, tag in ((SMALL, "small"), (STATED, "stated"))}
    out["old"] = dict(meta["old"])
    return out
