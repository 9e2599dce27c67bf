"""Continued fractions of a frequency ratio (rotorlab.rational) against independent oracles."""
from fractions import Fraction
import math
import random

import pytest

from rotorlab.rational import continued_fraction, convergents, phase_miss, semiconvergents

CASES = [Fraction(1809, 640), Fraction(3015, 800), Fraction(415, 93), Fraction(7), Fraction(1, 3),
         Fraction(355, 113)] + [Fraction(random.Random(s).randint(1, 10**6), random.Random(s + 99).randint(1, 10**4))
                                for s in range(20)]


def _value(terms):
    # evaluate [a0; a1, ..., an] from the tail, independently of the convergent recurrence
    x = Fraction(terms[-1])
    for a in reversed(terms[:-1]):
        x = a + 1 / x
    return x


@pytest.mark.parametrize("q", CASES)
def test_terms_rebuild_the_value_and_convergents_interlace(q):
    terms = continued_fraction(q)
    assert _value(terms) == q
    assert all(a >= 1 for a in terms[1:]) and (len(terms) == 1 or terms[-1] > 1)
    conv = convergents(terms)
    assert conv[-1] == q and [_value(terms[:n + 1]) for n in range(len(terms))] == conv
    for n in range(1, len(conv)):             # h_n k_(n-1) - h_(n-1) k_n = (-1)^(n+1)
        a, b = conv[n], conv[n - 1]
        assert a.numerator * b.denominator - b.numerator * a.denominator == (-1) ** (n + 1)


@pytest.mark.parametrize("q", CASES[:6])
def test_record_small_misses_come_at_convergent_denominators(q):
    # best approximation of the second kind: p gives a record-small |p q - round(p q)| only at a k_n
    dens = {c.denominator for c in convergents(continued_fraction(q))}
    records, best = [], math.inf
    for p in range(1, q.denominator + 1):
        m = phase_miss(q, p)
        if m < best:
            records.append(p)
            best = m
    assert set(records) <= dens and q.denominator in records


def test_semiconvergents_lie_between_convergents():
    q = Fraction(1809, 640)
    terms = continued_fraction(q)
    conv, semi = convergents(terms), semiconvergents(terms)
    assert len(semi) == sum(a - 1 for a in terms[1:]) and not set(semi) & set(conv)
    assert {Fraction(48, 17), Fraction(82, 29)} <= set(semi)
    # every semiconvergent between h_(n-2)/k_(n-2) and h_n/k_n, by brute force over the n
    for s in semi:
        assert any(min(conv[n - 2], conv[n]) < s < max(conv[n - 2], conv[n]) for n in range(2, len(conv)))


def test_phase_miss_closed_values():
    assert phase_miss(Fraction(15, 4), 4) == 0.0 and phase_miss(Fraction(15, 4), 2) == 0.5
    assert phase_miss(2.8265625, 23) == pytest.approx(abs(23 * 2.8265625 - 65), abs=1e-12)


@pytest.mark.parametrize("call, word", [
    (lambda: continued_fraction(2.5), "value"), (lambda: continued_fraction(Fraction(-1, 2)), "value"),
    (lambda: continued_fraction(True), "value"), (lambda: convergents([]), "terms"),
    (lambda: convergents([1, 0]), "terms[1]"), (lambda: semiconvergents([1.5]), "terms[0]"),
    (lambda: phase_miss(float("nan"), 3), "ratio"), (lambda: phase_miss(2.0, 0), "revolutions"),
    (lambda: phase_miss(Fraction(-1), 2), "ratio"),
])
def test_bad_input_names_the_parameter(call, word):
    with pytest.raises(ValueError, match=word.replace("[", r"\[").replace("]", r"\]")):
        call()
