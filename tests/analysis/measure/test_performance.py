"""A million-bond lattice completes the full analysis (time is printed, not asserted)."""

import time

import numpy as np

from dlsm.analysis import bond_graph_metrics, crack_metrics
from .lattices import broken_by_lines, hex_lattice

D = 1e-3


def test_million_bond_lattice_with_a_crack_grid():
    x, b, (lx, ly) = hex_lattice(700, 476, D, jitter=0.2, seed=1)
    assert 0.99e6 < len(b) < 1.01e6
    # 10 x 10 full-length cracks cut the plate into 11 x 11 clods with 100 X junctions.
    lines = [((-1.0, (k + 0.5) * ly / 10), (1.0, (k + 0.5) * ly / 10)) for k in range(10)]
    lines += [(((k + 0.5) * lx / 10, -1.0), ((k + 0.5) * lx / 10, 1.0)) for k in range(10)]
    broken = broken_by_lines(x, b, lines)

    t0 = time.perf_counter()
    g = bond_graph_metrics(x, b, broken, D, (lx, ly))
    t1 = time.perf_counter()
    m = crack_metrics(x, b, broken, D, (lx, ly))
    t2 = time.perf_counter()
    print(
        f"\n{len(b)} bonds, {int(broken.sum())} broken: bond graph {t1 - t0:.2f} s, "
        f"full crack_metrics (graph + top layer + first crack) {t2 - t1:.2f} s"
    )
    assert g["graph_n_clods"] == m["graph_n_clods"] == 121
    assert m["graph_n_cracks"] == 1  # the grid is one connected cluster of broken bonds
    # Crofton: broken bonds x 0.453 d estimate the length of the 20 lines
    assert np.isclose(m["graph_crack_length_m"], 10 * (lx + ly), rtol=0.1)
