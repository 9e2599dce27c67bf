"""Checking a student's answer in the live notebook, without giving it away.

A problem set asks for a number (a critical speed, a threshold, a correction mass). The student
computes it with rotorlab, types it in, and :func:`check_answer` compares it with the value the
notebook computed, in a hidden cell, from the same model. The message says *right* (within
``rtol``), *close* (within ``close_rtol``: a rounding or a unit slip, look again) or *wrong*, and
the direction of a miss, never the value itself.

The expected value is computed, never typed in: when the model changes, the check follows it.

Examples
--------
>>> from rotorlab.exercises import check_answer
>>> check_answer(101.0, 100.0, name="first critical speed", unit="rad/s").verdict
'right'
>>> r = check_answer(92.0, 100.0, name="first critical speed", unit="rad/s")
>>> r.verdict, "100" in r.message
('close', False)
>>> check_answer(50.0, 100.0).verdict
'wrong'
"""
from __future__ import annotations

from dataclasses import dataclass

from . import _checks

#: The three verdicts, from best to worst.
VERDICTS = ("right", "close", "wrong")


@dataclass(frozen=True)
class AnswerCheck:
    """The outcome of :func:`check_answer`: ``verdict`` (one of :data:`VERDICTS`) and a ``message``."""

    name: str
    verdict: str
    message: str

    def __bool__(self):
        return self.verdict == "right"

    def __repr__(self):
        return self.message

    def _repr_html_(self):
        colour = {"right": "#1b7837", "close": "#8c510a", "wrong": "#b2182b"}[self.verdict]
        return f'<p style="color:{colour}"><b>{self.verdict.capitalize()}.</b> {self.message}</p>'


def check_answer(answer, expected, *, name: str = "answer", unit: str = "", rtol: float = 0.02,
                 close_rtol: float = 0.10, atol: float = 0.0) -> AnswerCheck:
    """Compare a student's ``answer`` with the computed ``expected`` value.

    Parameters
    ----------
    answer : float
        The student's number, in the unit the question asks for.
    expected : float
        The value the notebook computed (finite).
    name : str
        What the number is, for the message ("first critical speed").
    unit : str
        Its unit, for the message ("rad/s").
    rtol : float
        Relative tolerance of a right answer, in (0, 1); default 2 %.
    close_rtol : float
        Relative tolerance of a close answer, at least ``rtol`` and below 10; default 10 %.
    atol : float
        Absolute tolerance added to both (for an expected value of zero), non-negative.

    Returns
    -------
    AnswerCheck
        ``verdict`` is ``'right'``, ``'close'`` or ``'wrong'``; ``message`` says which, and whether a
        miss is high or low, but not the expected value.

    Examples
    --------
    >>> check_answer(0.0, 0.0, name="residual", atol=1e-9).verdict
    'right'
    >>> check_answer(130.0, 100.0, name="speed").message
    'speed: wrong (too high). Check the formula and the units.'
    """
    answer = _checks.finite("answer", answer)
    expected = _checks.finite("expected", expected)
    rtol = _checks.in_range("rtol", rtol, 0.0, 1.0, low_open=True, high_open=True)
    close_rtol = _checks.in_range("close_rtol", close_rtol, rtol, 10.0, high_open=True)
    atol = _checks.non_negative("atol", atol)
    if expected == 0.0 and atol == 0.0:
        raise ValueError("atol must be positive when the expected value is 0 (a relative tolerance of 0 is empty)")
    miss = abs(answer - expected)
    scale = abs(expected)
    side = "too high" if answer > expected else "too low"
    label = f"{name}" + (f" [{unit}]" if unit else "")
    if miss <= rtol * scale + atol:
        verdict, text = "right", f"{label}: right."
    elif miss <= close_rtol * scale + atol:
        verdict, text = "close", f"{label}: close ({side}), but not within {100 * rtol:g} %. Check your rounding and inputs."
    else:
        verdict, text = "wrong", f"{label}: wrong ({side}). Check the formula and the units."
    return AnswerCheck(name=name, verdict=verdict, message=text)
