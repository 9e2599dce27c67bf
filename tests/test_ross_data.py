"""rotorlab against the committed ROSS numbers (book/data/ross_table1.json).

ROSS itself lives in the verification environment (`make verify`, which also
asserts that it regenerates this file). Here, without ROSS, the test asserts that
rotorlab's current numbers still agree with what ROSS computed for the same rotor.
"""
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "verify"))
import compare  # noqa: E402

TOL = 1e-4


@pytest.fixture(scope="module")
def data():
    return compare.load()


def test_stored_cases_cover_the_brief(data):
    cases = {(c["model"], c["support_stiffness"], round(c["speed"], 6)) for c in data["modal"]}
    for model in ("bearing_damping", "undamped", "shear"):
        for kb in (2.5e6, 2.5e7):
            for w in (0.0, round(2000 * np.pi / 30, 6), 2000.0):
                assert (model, kb, w) in cases
    assert data["campbell"]["speeds"][0] == 0.0 and data["campbell"]["speeds"][-1] == 3000.0


def test_modal_agrees_with_ross(data):
    for row in compare.modal_rows(data):
        if row["model"] == "rayleigh_shaft_only":
            continue
        assert compare.relative(row["rotorlab_hz"], row["ross_hz"]).max() <= TOL, row
        assert np.abs(row["rotorlab_zeta"] - row["ross_zeta"]).max() <= TOL, row


def test_campbell_agrees_with_ross(data):
    assert compare.relative(compare.campbell_rotorlab(data), data["campbell"]["frequencies_hz"]).max() <= TOL


def test_unbalance_response_agrees_with_ross(data):
    assert compare.relative(compare.unbalance_rotorlab(data), data["unbalance"]["amplitude"]).max() <= TOL
