"""The paper's reported results as data, and one rule that compares a sweep with them.

The source paper (Mechanics of Solids 58(2), 2023; the book's ``maneuver2023``) reports its
nonlinear studies in words and in four tables: the text about its Figs. 7-19 and the rows of
its Tables 4-7. This module gathers four modules, one concept each, under one name, so that
``from rotorlab import paper; paper.compare(...)`` reads as one vocabulary:

- :mod:`rotorlab.paper_claims`: the claims as data (:data:`~rotorlab.paper_claims.CLAIMS`,
  :class:`~rotorlab.paper_claims.Claim`, :func:`~rotorlab.paper_claims.claims`,
  :func:`~rotorlab.paper_claims.claim`), and the paper's words for rotorlab's classes
  (:func:`~rotorlab.paper_claims.paper_word`, :data:`~rotorlab.paper_claims.MATCHES`);
- :mod:`rotorlab.paper_rule`: the rule that judges one claim on one sweep by the share of its
  interval's grid values that show it (:func:`~rotorlab.paper_rule.compare`,
  :class:`~rotorlab.paper_rule.Verdict`, :data:`~rotorlab.paper_rule.VERDICTS`), and the verdict
  of a figure from its claims' shares (:func:`~rotorlab.paper_rule.figure_verdict`);
- :mod:`rotorlab.paper_trends`: the checks of the trend claims across several sweeps
  (:func:`~rotorlab.paper_trends.check_trend`, :data:`~rotorlab.paper_trends.TREND_CHECKS`);
- :mod:`rotorlab.paper_audit`: the audit's bookkeeping on top of the rule (all claims of a
  figure, their verdicts at once, a figure's verdict in words, the reasons of undecided values).

Every public name of the first three is also a name of this one (``paper.compare``, ``paper.CLAIMS``).

No computation imports these modules: editing them keeps the cached sweeps
(:func:`rotorlab.cache.computing_modules`).

Examples
--------
>>> from rotorlab import paper
>>> c = paper.claim("F7-doubling")
>>> c.source, c.H, c.low, c.high, c.kinds
('Fig. 7', 0.0, 1050.0, 1150.0, ('multi-period',))
>>> len(paper.claims(source="Table 4"))
38
>>> [c.key for c in paper.CLAIMS if c.inference]
['F8-gap']
>>> paper.figure_verdict(["agrees", "partly", "disagrees"])["verdict"]
'partly'
"""
from .paper_claims import (CALIBRATED_ON, CLAIMS, ELLIPSE_POWER, FIRST_CRITICAL, HOWS, LOW_POWER, MATCHES,
                           ONE_VALUE_SOURCES, PARAMETERS, ROUND_RATIO, SCHEMATICS, TABLE_NAMES, UNITS, Claim,
                           change_class, claim, claims, paper_word)
from .paper_rule import (AGREE_SHARE, CREDIT, DISCRETE, FEWEST_INSIDE, MIXED_EACH, PARTLY_SHARE, RULES, SMALL_CORE,
                         VERDICTS, Verdict, compare, figure_verdict, line_tolerance, same_lines, share, sub_lines,
                         tally)
from .paper_trends import TREND_CHECKS, axis_ratio, check_trend, rms

