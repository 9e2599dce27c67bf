"""Presets, assembly and the DOF map against the paper's stated layout."""
import numpy as np
import pytest

import rotorlab as rl


def test_table3_layout_matches_the_paper_gravity_vector():
    rotor = rl.paper_rotor("table3")
    assert rotor.n_dof == 28
    g = rotor.gravity_vector()
    # paper: -m1 g at DOF 6, -m2 g at DOF 18, -m_b1 g at 26, -m_b2 g at 28 (1-based)
    expected = np.zeros(28)
    expected[[5, 17, 25, 27]] = -9.8 * np.array([15.0, 20.0, 2.0, 2.0])
    np.testing.assert_allclose(g, expected)
    np.testing.assert_allclose(rotor.node_positions, [0, 0.1, 0.3, 0.45, 0.5, 0.6])


def test_total_mass_and_symmetry_of_assembled_matrices():
    rotor = rl.paper_rotor("table3")
    ux = np.zeros(rotor.n_dof)
    ux[[rotor.dofs.index(f"node{i}", "x") for i in range(1, 7)]] = 1.0
    ux[[rotor.dofs.index(r, "x") for r in ("ring1", "ring2")]] = 1.0
    shaft_mass = 7850 * np.pi * 0.02**2 * 0.6
    assert np.isclose(ux @ rotor.M @ ux, shaft_mass + 15 + 20 + 2 + 2, rtol=1e-12)
    for mat in (rotor.M, rotor.K, rotor.C):
        np.testing.assert_allclose(mat, mat.T, atol=1e-9 * np.abs(mat).max())
    np.testing.assert_allclose(rotor.G, -rotor.G.T, atol=0)
    # a rigid translation stretches only the ring supports
    assert np.isclose(ux @ rotor.K @ ux, 2 * 2.5e7, rtol=1e-9)


def test_shaft_weight_option_adds_the_shaft_mass():
    off = rl.paper_rotor("table3").gravity_vector().sum()
    on = rl.paper_rotor("table3", shaft_weight=True).gravity_vector().sum()
    assert np.isclose(on - off, -9.8 * 7850 * np.pi * 0.02**2 * 0.6, rtol=1e-12)


def test_overrides_reach_the_parts():
    rotor = rl.paper_rotor("table3", support_stiffness=1e7, support_damping=500.0, ring_mass=3.0,
                           contact_stiffness=2e9, clearance=1e-5, n_balls=12, inner_race_radius=0.02,
                           outer_race_radius=0.04, eccentricity=1e-5, damping_ratios=(0.01, 0.03))
    r = rotor.rings[0]
    b = rotor.ball_bearings[1]
    assert (r.support_stiffness, r.support_damping, r.mass) == (1e7, 500.0, 3.0)
    assert (b.contact_stiffness, b.clearance, b.n_balls) == (2e9, 1e-5, 12)
    assert (b.inner_race_radius, b.outer_race_radius) == (0.02, 0.04)
    assert all(d.eccentricity == 1e-5 for d in rotor.discs)
    assert rotor.damping_ratios == (0.01, 0.03)
    t1 = rl.paper_rotor("table1", support_stiffness=2.5e7)
    assert all(lb.stiffness == 2.5e7 for lb in t1.linear_bearings)


def test_dof_map_names():
    d = rl.paper_rotor("table3").dofs
    assert d.index("disc1", "x") == d.index("node2", "x") == 4
    assert d.index("bearing2", "y") == d.index("node6", "y") == 21
    assert d.index("ring1", "x") == 24
    assert d.label(27) == "ring2.y"
    with pytest.raises(ValueError, match="part"):
        d.index("disc3", "x")
    with pytest.raises(ValueError, match="direction"):
        d.index("ring1", "theta_x")


@pytest.mark.parametrize("override,match", [
    (dict(frobnicate=1), "unknown override"),
    (dict(damping_ratios=(0.02, 1.0)), "damping_ratios"),
    (dict(damping_ratios=(-0.1, 0.04)), "damping_ratios"),
    (dict(clearance=-1e-6), "clearance"),
    (dict(n_balls=0), "n_balls"),
    (dict(n_balls=2.5), "n_balls"),
    (dict(contact_stiffness=0.0), "contact_stiffness"),
    (dict(inner_race_radius=0.05), "inner_race_radius"),
    (dict(support_stiffness=float("nan")), "support_stiffness"),
    (dict(ring_mass=float("inf")), "mass"),
    (dict(eccentricity=-1e-5), "eccentricity"),
    (dict(shaft_radius=0.0), "shaft_radius"),
    (dict(element_lengths=(0.1, -0.2)), "length"),
    (dict(gravity=float("nan")), "gravity"),
])
def test_bad_overrides_raise_value_errors(override, match):
    with pytest.raises(ValueError, match=match):
        rl.paper_rotor("table3", **override)


def test_unknown_preset():
    with pytest.raises(ValueError, match="name"):
        rl.paper_rotor("table9")


@pytest.mark.parametrize("name, value", [("contact_stiffness", 2.5e9), ("clearance", 1.25e-5), ("n_balls", 12),
                                         ("inner_race_radius", 0.03), ("outer_race_radius", 0.05)])
def test_a_ball_bearing_parameter_copies_the_matrices_a_fresh_assembly_would_build(name, value):
    """with_parameter takes the matrices from the rotor it copies for a contact-law parameter: they must be
    bitwise those of a rotor assembled from the same parts, in arrays of its own, with an empty cache."""
    import dataclasses

    base = rl.paper_rotor("table3")
    base._cache["marker"] = "filled"                         # the original's per-rotor cache is not shared
    fast = base.with_parameter(name, value)
    fresh = dataclasses.replace(base, ball_bearings=fast.ball_bearings)
    assert [getattr(b, name) for b in fast.ball_bearings] == [value] * len(base.ball_bearings)
    for field_name in rl.Rotor._ASSEMBLED:
        a, b = getattr(fast, field_name), getattr(fresh, field_name)
        if isinstance(a, np.ndarray):
            assert np.array_equal(a, b) and a is not getattr(base, field_name)
        else:
            assert a == b
    assert fast._cache == {}
    eq_fast, eq_fresh = rl.equations_of_motion(fast, 1000.0), rl.equations_of_motion(fresh, 1000.0)
    assert np.array_equal(eq_fast.K, eq_fresh.K) and np.array_equal(eq_fast.C, eq_fresh.C)
    assert eq_fast.contacts == eq_fresh.contacts
    with pytest.raises(ValueError, match="clearance"):
        base.with_parameter("clearance", -1e-6)
