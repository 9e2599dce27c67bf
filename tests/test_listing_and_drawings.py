"""rotorlab.figures.listing (sources the book shows), plotting.plot_rotor and plot_sparsity, and the
comparison of the paper's printed element matrices (rotorlab.beam_derivation)."""
import functools

import matplotlib
import numpy as np
import pytest
import sympy as sp

matplotlib.use("Agg")

import rotorlab as rl
from rotorlab import beam_derivation as bd
from rotorlab.figures import listing, plotting


def documented(x):
    """Twice x."""
    return 2 * x


@functools.lru_cache(maxsize=None)
def cached_square(x):
    """x squared."""
    return x * x


def test_listing_drops_docstrings_and_cache_decorators_only():
    assert listing.source_without_docstring(documented) == "def documented(x):\n    return 2 * x"
    assert listing.source_without_docstring(cached_square) == "def cached_square(x):\n    return x * x"
    block = listing.code_listing(documented, cached_square, docstrings=True)
    assert block.startswith("```python\ndef documented") and '"""Twice x."""' in block and block.endswith("```")
    assert "@functools.lru_cache" in block and "\n\n\n@functools" in block
    with pytest.raises(ValueError, match="func"):
        listing.source_without_docstring(len)
    with pytest.raises(ValueError, match="docstrings"):
        listing.code_listing(documented, docstrings="no")


def test_plot_rotor_draws_every_part_to_scale():
    import matplotlib.pyplot as plt
    rotor = rl.paper_rotor("table3")
    ax = plotting.plot_rotor(rotor)
    rects = [p for p in ax.patches if isinstance(p, matplotlib.patches.Rectangle)]
    shaft = [p for p in rects if np.isclose(p.get_height(), 2 * rotor.elements[0].outer_radius)]
    assert len(shaft) == len(rotor.elements)
    assert np.isclose(sum(p.get_width() for p in shaft), rotor.node_positions[-1] - rotor.node_positions[0])
    discs = [p for p in rects if np.isclose(p.get_width(), 0.024)]
    assert sorted(p.get_height() / 2 for p in discs) == pytest.approx(
        sorted(2 * np.sqrt(d.diametral_inertia / d.mass) for d in rotor.discs))     # J_d = m R^2 / 4
    assert sum(isinstance(p, matplotlib.patches.Circle) for p in ax.patches) == 2 * len(rotor.ball_bearings)
    plt.close(ax.figure)


def test_plot_sparsity_counts_the_non_zeros():
    import matplotlib.pyplot as plt
    rotor = rl.paper_rotor("table3")
    ax = plotting.plot_sparsity(rotor, rotor.K, title="K")
    assert ax.get_title() == f"K: {np.count_nonzero(np.abs(rotor.K) > 1e-12 * np.abs(rotor.K).max())} non-zeros"
    with pytest.raises(ValueError, match="matrix"):
        plotting.plot_sparsity(rotor, np.eye(3))
    plt.close("all")


def test_printed_matrices_are_compared_entry_by_entry():
    derived = (bd.element_matrices_symbolic()["G"] / (bd.rho * bd.I_p / (30 * bd.l))).applyfunc(sp.simplify)
    rows = [[derived[i, j] for j in range(8)] for i in range(8)]
    assert bd.compare_printed(rows, derived, list(range(8)))[1] == 0
    wrong = [r[:] for r in rows]
    wrong[2][3] = -wrong[2][3]                          # one sign flipped
    wrong[0] = wrong[0][:7]                             # one row short
    result, n_wrong = bd.compare_printed(wrong + [[1, 2]], derived, list(range(8)) + [None])
    assert n_wrong == 1 + 1 + 2 and result[-1][0] is None and result[2][1][3][2] is False
    assert bd.parse_printed_entry("-13l") == -13 * bd.l and bd.parse_printed_entry("4l^2") == 4 * bd.l**2
    with pytest.raises(ValueError, match="entry"):
        bd.parse_printed_entry("import os")
    with pytest.raises(ValueError, match="row_of"):
        bd.compare_printed(rows, derived, [0])
