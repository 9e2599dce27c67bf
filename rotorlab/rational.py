"""Rational approximation of a frequency ratio: continued fractions, convergents and the phase miss.

A ball bearing's varying-compliance (VC) frequency stands in a fixed ratio ``f_vc / f_r`` to the
rotation frequency. When that ratio is near a fraction ``q/p`` the VC phase almost repeats after
``p`` revolutions, and a once-per-revolution sample of the motion almost repeats too: a
quasi-periodic orbit then looks period-``p`` to a classifier that knows nothing of the bearing.
Which ``p`` come closest is a question of number theory: the record-small misses come at the
denominators of the continued fraction's convergents (Khinchin, *Continued Fractions*, ch. 1).

For a positive rational ``x = [a0; a1, a2, ...]`` (:func:`continued_fraction`) the convergents
``h_n / k_n`` (:func:`convergents`) follow ``h_n = a_n h_(n-1) + h_(n-2)`` and the same for
``k_n``, seeded with ``h_(-1) = 1, h_(-2) = 0, k_(-1) = 0, k_(-2) = 1``; the intermediate
fractions (:func:`semiconvergents`) ``(j h_(n-1) + h_(n-2)) / (j k_(n-1) + k_(n-2))``,
``0 < j < a_n``, lie between them. :func:`phase_miss` is how far, in cycles, the phase is from
repeating after a number of revolutions.

Examples
--------
>>> from fractions import Fraction
>>> ratio = Fraction(1809, 640)                  # 9 balls: 9 x 20.1 / 64, the paper's bearing
>>> continued_fraction(ratio)[:6]
[2, 1, 4, 1, 3, 3]
>>> [str(c) for c in convergents(continued_fraction(ratio))[:4]]
['2', '3', '14/5', '17/6']
>>> round(phase_miss(ratio, 6), 4)
0.0406
"""
from __future__ import annotations

from fractions import Fraction

from . import _checks

__all__ = ["continued_fraction", "convergents", "semiconvergents", "phase_miss"]


def _positive_fraction(name, value) -> Fraction:
    if isinstance(value, bool) or not isinstance(value, (int, Fraction)):
        raise ValueError(f"{name} must be a positive int or fractions.Fraction (an exact rational), got "
                         f"{value!r}; write Fraction('20.1') or Fraction(x).limit_denominator(n) for a float")
    if value <= 0:
        raise ValueError(f"{name} must be > 0, got {value}")
    return Fraction(value)


def _terms(name, terms) -> list:
    terms = list(terms)
    if not terms:
        raise ValueError(f"{name} must hold at least one term, got none")
    for i, a in enumerate(terms):
        _checks.integer(f"{name}[{i}]", a, minimum=0 if i == 0 else 1)
    return [int(a) for a in terms]


def continued_fraction(value) -> list:
    """The terms ``[a0, a1, ...]`` of the (finite) continued fraction of a positive rational.

    Parameters
    ----------
    value : scalar
        The rational, > 0: an ``int`` or a ``fractions.Fraction`` (a float is refused: its binary expansion would give a long tail of
        terms; convert with ``Fraction(x).limit_denominator(n)``).

    Returns
    -------
    list of int
        ``a0 >= 0`` and ``a1, a2, ... >= 1``; the last term is > 1 unless the list has one term.

    Examples
    --------
    >>> from fractions import Fraction
    >>> continued_fraction(Fraction(415, 93))
    [4, 2, 6, 7]
    >>> continued_fraction(Fraction(3015, 800))     # 12 balls: 12 x 20.1 / 64
    [3, 1, 3, 3, 12]
    """
    q = _positive_fraction("value", value)
    num, den, terms = q.numerator, q.denominator, []
    while den:                                     # Euclid's algorithm
        terms.append(num // den)
        num, den = den, num % den
    return terms


def convergents(terms) -> list:
    """The convergents ``h_n / k_n`` of the continued fraction ``[a0; a1, a2, ...]``.

    Parameters
    ----------
    terms : sequence of int
        ``a0 >= 0``, then ``a1, a2, ... >= 1`` (as :func:`continued_fraction` returns them).

    Returns
    -------
    list
        ``fractions.Fraction`` values, one per term; the last is the value of the whole continued fraction.

    Examples
    --------
    >>> [str(c) for c in convergents([4, 2, 6, 7])]
    ['4', '9/2', '58/13', '415/93']
    """
    terms = _terms("terms", terms)
    h, k, h_prev, k_prev = 1, 0, 0, 1              # h_(-1), k_(-1), h_(-2), k_(-2)
    out = []
    for a in terms:
        h, k, h_prev, k_prev = a * h + h_prev, a * k + k_prev, h, k
        out.append(Fraction(h, k))
    return out


def semiconvergents(terms) -> list:
    """The intermediate fractions (semiconvergents) of ``[a0; a1, a2, ...]``, in order.

    Between the convergents ``h_(n-2)/k_(n-2)`` and ``h_n/k_n`` lie
    ``(j h_(n-1) + h_(n-2)) / (j k_(n-1) + k_(n-2))`` for ``0 < j < a_n``; the convergents
    themselves are not in the list.

    Parameters
    ----------
    terms : sequence of int
        As for :func:`convergents`.

    Returns
    -------
    list
        ``fractions.Fraction`` values.

    Examples
    --------
    >>> [str(c) for c in semiconvergents([3, 1, 3, 3, 12])][:4]
    ['7/2', '11/3', '19/5', '34/9']
    """
    terms = _terms("terms", terms)
    h, k, h_prev, k_prev = 1, 0, 0, 1
    out = []
    for n, a in enumerate(terms):
        if n:                                      # none before the first convergent a0
            out += [Fraction(j * h + h_prev, j * k + k_prev) for j in range(1, a)]
        h, k, h_prev, k_prev = a * h + h_prev, a * k + k_prev, h, k
    return out


def phase_miss(ratio, revolutions: int) -> float:
    """How far, in cycles, a phase advancing by ``ratio`` per revolution is from repeating.

    ``|p r - round(p r)|`` for ``p`` revolutions: 0 when ``p r`` is a whole number of cycles, at
    most 1/2.

    Parameters
    ----------
    ratio : scalar
        Cycles per revolution (for the VC phase, ``f_vc / f_r``), finite and > 0: a float, or a
        ``fractions.Fraction`` for exact arithmetic.
    revolutions : int
        ``p`` >= 1.

    Returns
    -------
    float
        The miss, cycles, in [0, 1/2].

    Examples
    --------
    >>> from fractions import Fraction
    >>> phase_miss(Fraction(15, 4), 4), phase_miss(Fraction(15, 4), 2)
    (0.0, 0.5)
    """
    if not isinstance(ratio, Fraction):
        ratio = _checks.positive("ratio", ratio)
    elif ratio <= 0:
        raise ValueError(f"ratio must be > 0 cycles per revolution, got {ratio}")
    p = _checks.integer("revolutions", revolutions, minimum=1)
    x = p * ratio
    return float(abs(x - round(x)))
