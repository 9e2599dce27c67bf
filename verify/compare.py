"""rotorlab's side of the ROSS comparison: the same cases as ``book/data/ross_table1.json``.

ROSS-free (it reads the stored numbers), so the main test suite and the book can
use it as well as the verification environment.
"""
from __future__ import annotations

import json
import pathlib
from dataclasses import replace

import numpy as np

import rotorlab as rl

DATA = pathlib.Path(__file__).resolve().parents[1] / "book" / "data" / "ross_table1.json"


def load(path=DATA) -> dict:
    """The stored ROSS numbers."""
    return json.loads(pathlib.Path(path).read_text())


def rotorlab_rotor(data: dict, model: str, support_stiffness: float):
    """The rotorlab rotor of a stored case (``shear`` switches the Timoshenko element on)."""
    kw = {k: tuple(v) if isinstance(v, list) else v for k, v in data["models"][model].items()}
    rotor = rl.paper_rotor("table1", support_stiffness=support_stiffness, **kw)
    if model == "shear":
        rotor = rotor.with_changes(elements=tuple(replace(e, shear=True) for e in rotor.elements))
    return rotor


def relative(a, b):
    """``|a - b| / |b|`` entry by entry."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return np.abs(a - b) / np.abs(b)


def modal_rows(data: dict):
    """One row per stored modal case, with rotorlab's numbers beside ROSS's.

    Keys: ``model, support_stiffness, speed, ross_hz, rotorlab_hz, ross_zeta,
    rotorlab_zeta``; frequencies in Hz, lowest lateral modes first.
    """
    rows = []
    for case in data["modal"]:
        rotor = rotorlab_rotor(data, case["model"], case["support_stiffness"])
        n = len(case["frequencies_hz"])
        m = rl.modal(rotor, case["speed"], n_modes=n)
        rows.append(dict(model=case["model"], support_stiffness=case["support_stiffness"], speed=case["speed"],
                         ross_hz=np.array(case["frequencies_hz"]), rotorlab_hz=m.frequencies_hz,
                         ross_zeta=np.array(case["damping_ratios"]), rotorlab_zeta=m.damping_ratios))
    return rows


def campbell_rotorlab(data: dict) -> np.ndarray:
    """rotorlab's lowest damped frequencies (Hz), sorted, at the stored Campbell speeds."""
    c = data["campbell"]
    rotor = rotorlab_rotor(data, c["model"], c["support_stiffness"])
    n = len(c["frequencies_hz"][0])
    return np.array([rl.modal(rotor, w, n_modes=n).frequencies_hz for w in c["speeds"]])


def unbalance_rotorlab(data: dict) -> np.ndarray:
    """rotorlab's unbalance response amplitude (m) at the stored part and speeds."""
    u = data["unbalance"]
    rotor = rotorlab_rotor(data, u["model"], u["support_stiffness"])
    r = rl.unbalance_response(rotor, np.array(u["speeds"]), eccentricity=u["eccentricity"])
    return r.amplitude(u["part"], u["direction"])


def worst_differences(data: dict) -> dict:
    """Worst relative rotorlab-ROSS difference per quantity (the Rayleigh-on-shaft-only model apart).

    Damping ratios are compared in absolute terms (some are zero).
    """
    rows = modal_rows(data)
    exact = [r for r in rows if r["model"] != "rayleigh_shaft_only"]
    out = {
        "damped_frequency": max(relative(r["rotorlab_hz"], r["ross_hz"]).max()
                                for r in exact if r["model"] == "bearing_damping"),
        "undamped_frequency": max(relative(r["rotorlab_hz"], r["ross_hz"]).max()
                                  for r in exact if r["model"] == "undamped"),
        "shear_frequency": max(relative(r["rotorlab_hz"], r["ross_hz"]).max()
                               for r in exact if r["model"] == "shear"),
        "damping_ratio_abs": max(np.abs(r["rotorlab_zeta"] - r["ross_zeta"]).max() for r in exact),
        "campbell": float(relative(campbell_rotorlab(data), data["campbell"]["frequencies_hz"]).max()),
        "unbalance": float(relative(unbalance_rotorlab(data), data["unbalance"]["amplitude"]).max()),
        "rayleigh_shaft_only_frequency": max(relative(r["rotorlab_hz"], r["ross_hz"]).max()
                                             for r in rows if r["model"] == "rayleigh_shaft_only"),
    }
    return {k: float(v) for k, v in out.items()}
