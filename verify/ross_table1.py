"""Write ROSS's numbers for the paper's Table 1 rotor to ``book/data/ross_table1.json``.

Run by ``make verify-data`` in the verification environment (it needs ROSS); the
book's modal-verification chapter reads the file, and two tests keep it honest:
``verify/test_ross.py`` regenerates it and asserts the same numbers, and
``tests/test_ross_data.py`` (main suite, no ROSS) asserts that rotorlab still
agrees with it.

Everything ROSS computed is stored with the case that produced it, so the main
suite can rebuild each case in rotorlab:

``modal``
    damped natural frequencies (Hz) and damping ratios of the first 8 lateral
    modes at rest, 2000 r/min and 2000 rad/s, at support stiffness 2.5e6 and
    2.5e7 N/m, for three models: ``bearing_damping`` (the bearing dampers alone,
    shear off), ``undamped`` and ``shear`` (undamped, Timoshenko shaft), and
    ``rayleigh_shaft_only`` (rotorlab's ``alpha, beta`` on ROSS's shaft, none on
    its discs: the nearest ROSS model of rotorlab's full damping).
``campbell``
    the first 6 lateral modes' damped frequencies (Hz), sorted, over 0-3000 rad/s
    (``bearing_damping`` model, ``k_b = 2.5e6`` N/m).
``unbalance``
    the unbalance response amplitude of disc 1 in ``x`` (m) over speed, both discs
    at ``e = 2e-5`` m in phase (``bearing_damping`` model, ``k_b = 2.5e6`` N/m).
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import ross_model  # noqa: E402

import rotorlab as rl  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
DATA = ROOT / "book" / "data" / "ross_table1.json"

SUPPORT_STIFFNESSES = (2.5e6, 2.5e7)
MODAL_SPEEDS = (0.0, 2000 * 2 * np.pi / 60, 2000.0)   # rad/s: rest, 2000 r/min, 2000 rad/s
N_MODES = 8
CAMPBELL_SPEEDS = np.linspace(0.0, 3000.0, 31)
N_CAMPBELL = 6
UNBALANCE_SPEEDS = np.linspace(20.0, 3000.0, 150)
ECCENTRICITY = 2e-5
SIGNIFICANT = 12          # digits stored: far below the 1e-4 compared, above round-off noise

#: The rotorlab rotor of each stored model (keyword overrides of paper_rotor("table1")).
MODELS = {
    "bearing_damping": dict(damping_ratios=(0.0, 0.0)),
    "undamped": dict(damping_ratios=(0.0, 0.0), support_damping=0.0),
    "shear": dict(damping_ratios=(0.0, 0.0), support_damping=0.0),
    "rayleigh_shaft_only": dict(),
}


def rotorlab_rotor(model: str, support_stiffness: float):
    """The rotorlab rotor of stored model ``model`` (``shear`` switches the Timoshenko element on)."""
    from dataclasses import replace

    rotor = rl.paper_rotor("table1", support_stiffness=support_stiffness, **MODELS[model])
    if model == "shear":
        rotor = rotor.with_changes(elements=tuple(replace(e, shear=True) for e in rotor.elements))
    return rotor


def _round(x):
    return [float(f"{v:.{SIGNIFICANT}g}") for v in np.asarray(x, dtype=float).ravel()]


def _ross_model(model, rotor):
    if model == "rayleigh_shaft_only":
        return ross_model.rayleigh_on_shaft_only(rotor)
    return ross_model.ross_rotor(rotor, shear=(model == "shear"))


def generate() -> dict:
    """ROSS's numbers for every case (a JSON-ready dict)."""
    modal = []
    for model in MODELS:
        for kb in SUPPORT_STIFFNESSES:
            rotor = rotorlab_rotor(model, kb)
            ross = _ross_model(model, rotor)
            for speed in MODAL_SPEEDS:
                lam = ross_model.lateral_modes(ross, speed, N_MODES)
                modal.append(dict(model=model, support_stiffness=kb, speed=float(speed),
                                  frequencies_hz=_round(lam.imag / (2 * np.pi)),
                                  damping_ratios=_round(-lam.real / np.abs(lam))))
    rotor = rotorlab_rotor("bearing_damping", SUPPORT_STIFFNESSES[0])
    ross = _ross_model("bearing_damping", rotor)
    campbell = [_round(ross_model.lateral_modes(ross, w, N_CAMPBELL).imag / (2 * np.pi)) for w in CAMPBELL_SPEEDS]
    urotor = rotor.with_parameter("eccentricity", ECCENTRICITY)
    amplitude = ross_model.unbalance_amplitude(ross_model.ross_rotor(urotor), urotor, UNBALANCE_SPEEDS)
    return {
        "source": f"ROSS (ross-rotordynamics) {ross_model.ross_version()}, written by verify/ross_table1.py",
        "rotor": "rotorlab.paper_rotor('table1') rebuilt in ROSS; see verify/ross_model.py",
        "models": {k: {kk: list(v) if isinstance(v, tuple) else v for kk, v in kw.items()}
                   for k, kw in MODELS.items()},
        "modal": modal,
        "campbell": {"model": "bearing_damping", "support_stiffness": SUPPORT_STIFFNESSES[0],
                     "speeds": _round(CAMPBELL_SPEEDS), "frequencies_hz": campbell},
        "unbalance": {"model": "bearing_damping", "support_stiffness": SUPPORT_STIFFNESSES[0],
                      "eccentricity": ECCENTRICITY, "part": "disc1", "direction": "x",
                      "speeds": _round(UNBALANCE_SPEEDS), "amplitude": _round(amplitude)},
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=DATA, help="JSON file to write")
    args = parser.parse_args(argv)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(generate(), indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
