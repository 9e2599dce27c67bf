"""The answer checker of the problem sets: its three verdicts, their edges, and that it never tells the value."""
import pytest

from rotorlab.exercises import VERDICTS, check_answer


@pytest.mark.parametrize("answer, verdict", [(100.0, "right"), (101.99, "right"), (98.01, "right"),
                                             (102.5, "close"), (90.5, "close"), (111.0, "wrong"),
                                             (-100.0, "wrong")])
def test_verdict_bands(answer, verdict):
    assert check_answer(answer, 100.0).verdict == verdict


def test_message_hides_value_and_gives_direction():
    for answer in (93.0, 107.0, 10.0, 1000.0):
        r = check_answer(answer, 123.456, name="speed", unit="rad/s")
        assert "123" not in r.message and r.verdict in VERDICTS
        assert ("too high" in r.message) == (answer > 123.456)
        assert "[rad/s]" in r.message
    assert bool(check_answer(123.4, 123.456)) and not bool(check_answer(1.0, 123.456))


def test_negative_expected_and_absolute_tolerance():
    assert check_answer(-0.0101, -0.01).verdict == "right"
    assert check_answer(1e-12, 0.0, atol=1e-9).verdict == "right"
    assert check_answer(1e-3, 0.0, atol=1e-9).verdict == "wrong"


@pytest.mark.parametrize("kwargs, word", [({"answer": float("nan")}, "answer"), ({"answer": "twelve"}, "answer"),
                                          ({"expected": float("inf")}, "expected"), ({"rtol": 0.0}, "rtol"),
                                          ({"rtol": 0.2, "close_rtol": 0.1}, "close_rtol"),
                                          ({"atol": -1.0}, "atol"), ({"expected": 0.0}, "atol")])
def test_bad_input_names_the_parameter(kwargs, word):
    args = {"answer": 1.0, "expected": 1.0, **kwargs}
    with pytest.raises(ValueError, match=word):
        check_answer(args.pop("answer"), args.pop("expected"), **args)
