"""rotorlab.modal_checks: the linear model's frequencies at rest, meshes, shear and Campbell pairs."""
import numpy as np
import pytest

import rotorlab as rl
from rotorlab import modal_checks as mc


def test_undamped_frequencies_are_those_of_the_state_space_modal_analysis():
    rotor = rl.paper_rotor("table1", damping_ratios=(0.0, 0.0), support_damping=0.0)
    m = rl.modal(rotor, 0.0, n_modes=6)
    assert np.allclose(mc.undamped_frequencies_hz(rotor, n_modes=3), np.unique(np.round(m.frequencies_hz, 6))[:3],
                       rtol=1e-6)


def test_a_mesh_split_once_is_the_preset_and_a_finer_mesh_keeps_the_parts_in_place():
    one, coarse = mc.refined_paper_rotor("table1", 1), rl.paper_rotor("table1")
    assert np.array_equal(one.K, coarse.K) and np.array_equal(one.M, coarse.M)
    fine = mc.refined_paper_rotor("table1", 3, support_stiffness=2.5e7)
    assert len(fine.elements) == 3 * len(coarse.elements) and fine.linear_bearings[0].stiffness == 2.5e7
    z_coarse, z_fine = coarse.node_positions, fine.node_positions
    for a, b in zip(coarse.discs, fine.discs):
        assert np.isclose(z_coarse[a.node - 1], z_fine[b.node - 1])
    assert np.isclose(sum(e.mass for e in fine.elements), sum(e.mass for e in coarse.elements))
    f = [mc.undamped_frequencies_hz(mc.refined_paper_rotor("table1", s), n_modes=3) for s in (1, 2, 4)]
    assert np.max(np.abs(f[2] - f[1])) < np.max(np.abs(f[1] - f[0]))          # converging


def test_shear_only_softens():
    rotor = rl.paper_rotor("table1", support_stiffness=2.5e7)
    timoshenko = mc.with_shear(rotor)
    assert all(e.shear and e.shear_parameter > 0 for e in timoshenko.elements)
    assert np.all(mc.undamped_frequencies_hz(timoshenko, n_modes=4) < mc.undamped_frequencies_hz(rotor, n_modes=4))


def test_paired_frequencies_keep_each_pair_and_put_its_lower_member_first():
    c = rl.campbell(rl.paper_rotor("table1"), np.array([0.0, 1000.0, 2000.0]), n_modes=6)
    f, whirl = mc.paired_frequencies(c, 1990.0)                   # the nearest speed: 2000 rad/s
    assert np.array_equal(np.sort(f), np.sort(c.frequencies_hz[2]))
    assert np.all(f[::2] <= f[1::2])
    for k in range(0, 6, 2):
        assert set(f[k:k + 2]) == set(c.frequencies_hz[2, k:k + 2])
    assert list(whirl[:2]) == ["BW", "FW"]                      # spin softens the backward member


def test_pair_splits():
    assert np.allclose(mc.pair_splits([95.0, 105.0, 180.0, 180.0]), [0.1, 0.0])


def test_zero_eigenvalues_count_the_rigid_motions_of_the_free_shaft():
    assert mc.n_zero_eigenvalues(rl.paper_rotor("table3").K) == 4        # x, y, and a tilt in each plane
    assert mc.n_zero_eigenvalues(rl.paper_rotor("table1").K) == 0


def test_the_shaft_and_the_supports_share_the_strain_energy():
    rotor = rl.paper_rotor("table1")
    rng = np.random.default_rng(1)
    for _ in range(5):
        phi = rng.normal(size=rotor.n_dof)
        supports = (phi @ rotor.support_stiffness_matrix() @ phi) / (phi @ rotor.K @ phi)
        assert np.isclose(mc.strain_energy_share(rotor, phi) + supports, 1.0, rtol=1e-12)


@pytest.mark.parametrize("call, name", [
    (lambda: mc.undamped_frequencies_hz("table1"), "rotor"),
    (lambda: mc.undamped_frequencies_hz(rl.paper_rotor("table1"), n_modes=0), "n_modes"),
    (lambda: mc.refined_paper_rotor("table1", 0), "split"),
    (lambda: mc.refined_paper_rotor("table1", 2, disc_nodes=(2, 5)), "overrides"),
    (lambda: mc.with_shear(None), "rotor"),
    (lambda: mc.paired_frequencies([1.0, 2.0], 0.0), "campbell"),
    (lambda: mc.pair_splits([1.0, 2.0, 3.0]), "frequencies"),
    (lambda: mc.n_zero_eigenvalues(np.array([[1.0, 2.0], [0.0, 1.0]])), "stiffness"),
    (lambda: mc.strain_energy_share(rl.paper_rotor("table1"), np.ones(3)), "shape"),
])
def test_hostile_inputs_are_refused_by_name(call, name):
    with pytest.raises(ValueError, match=name):
        call()
