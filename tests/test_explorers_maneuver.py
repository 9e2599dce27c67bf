import pytest

import rotorlab as rl
from rotorlab.figures.explorers_maneuver import GeneralManeuverExplorer


def test_explorer_matches_static_equilibrium_and_checks_its_range():
    ex = GeneralManeuverExplorer()
    ex.update(kind="level_turn", H=2.0, rate=0.05, speed=1000.0)
    rotor = rl.paper_rotor("table3")
    eq = rl.static_equilibrium(rotor, H=2.0, speed=1000.0)
    for name, force in eq.contact_forces.items():
        assert ex.equilibrium.contact_forces[name] == pytest.approx(force, rel=1e-10)
    assert ex.png()[:4] == b"\x89PNG"
    ex.update(kind="roll", rate=1.0)
    # a roll about the shaft axis carries no load: only the weight is left on the bearings
    level = rl.static_equilibrium(rotor, speed=1000.0)
    for name, (fx, fy) in level.contact_forces.items():
        assert ex.equilibrium.contact_forces[name][1] == pytest.approx(fy, rel=1e-3)
    with pytest.raises(ValueError, match="H"):
        ex.update(H=10.0)
