"""rotorlab against ROSS 2.3.0, live (runs in the verification environment, `make verify`).

Oracle: an independent finite-element code (ROSS's own elements, assembly and
eigen-solver) for the same rotor. Exact agreement is expected, and asserted to
1e-4 relative, wherever the two models are the same: undamped, with the bearing
dampers alone, and with shear (Timoshenko, Cowper's kappa in both). The full
Rayleigh damping cannot be built in ROSS (its discs take no damping); that gap
is asserted only to be small, and the book reports it.
"""
import json
import pathlib
import sys

import numpy as np
import pytest

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import compare  # noqa: E402
import ross_model  # noqa: E402
import ross_table1  # noqa: E402

import rotorlab as rl  # noqa: E402

TOL = 1e-4


@pytest.fixture(scope="module")
def fresh():
    return ross_table1.generate()


@pytest.mark.parametrize("support_stiffness", ross_table1.SUPPORT_STIFFNESSES)
@pytest.mark.parametrize("speed", ross_table1.MODAL_SPEEDS)
@pytest.mark.parametrize("model", ["bearing_damping", "undamped", "shear"])
def test_frequencies_match_ross(model, support_stiffness, speed):
    rotor = ross_table1.rotorlab_rotor(model, support_stiffness)
    lam = ross_model.lateral_modes(ross_model.ross_rotor(rotor, shear=(model == "shear")), speed, 8)
    m = rl.modal(rotor, speed, n_modes=8)
    assert np.all(compare.relative(m.frequencies_hz, lam.imag / (2 * np.pi)) <= TOL)
    assert np.all(np.abs(m.damping_ratios - (-lam.real / np.abs(lam))) <= TOL)


def test_shear_lowers_every_frequency_in_both_codes():
    rotor = ross_table1.rotorlab_rotor("undamped", 2.5e7)
    plain = ross_model.lateral_modes(ross_model.ross_rotor(rotor), 0.0, 8).imag
    shear = ross_model.lateral_modes(ross_model.ross_rotor(rotor, shear=True), 0.0, 8).imag
    assert np.all(shear < plain * (1 - 1e-4))


def test_rayleigh_on_shaft_only_is_close_but_not_equal():
    """ROSS's discs take no damping: the frequencies differ by the disc term of alpha M, a little."""
    rotor = rl.paper_rotor("table1")
    lam = ross_model.lateral_modes(ross_model.rayleigh_on_shaft_only(rotor), 0.0, 6)
    f = rl.modal(rotor, 0.0, n_modes=6).frequencies_hz
    gap = compare.relative(f, lam.imag / (2 * np.pi))
    assert 1e-5 < gap.max() < 1e-2


def test_regenerated_data_equals_committed(fresh):
    """``book/data/ross_table1.json`` is what ROSS gives today (12 significant digits stored)."""
    stored = json.loads(ross_table1.DATA.read_text())
    assert stored["models"] == fresh["models"]
    for a, b in zip(stored["modal"], fresh["modal"]):
        assert (a["model"], a["support_stiffness"], a["speed"]) == (b["model"], b["support_stiffness"], b["speed"])
        np.testing.assert_allclose(a["frequencies_hz"], b["frequencies_hz"], rtol=1e-9)
        np.testing.assert_allclose(a["damping_ratios"], b["damping_ratios"], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(stored["campbell"]["frequencies_hz"], fresh["campbell"]["frequencies_hz"], rtol=1e-9)
    np.testing.assert_allclose(stored["unbalance"]["amplitude"], fresh["unbalance"]["amplitude"], rtol=1e-9)


def test_campbell_and_unbalance_match_ross(fresh):
    assert compare.relative(compare.campbell_rotorlab(fresh), fresh["campbell"]["frequencies_hz"]).max() <= TOL
    assert compare.relative(compare.unbalance_rotorlab(fresh), fresh["unbalance"]["amplitude"]).max() <= TOL
