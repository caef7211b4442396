"""Bond-graph crack metrics on synthetic lattices with known answers."""

import numpy as np
import pytest

from dlsm.analysis import bond_graph_metrics, find_clods, find_cracks, top_layer
from .lattices import broken_by_lines, cubic_lattice, hex_lattice

D = 1e-3


def test_intact_lattice_is_one_clod_without_cracks():
    x, b, dom = hex_lattice(30, 20, D)
    m = bond_graph_metrics(x, b, np.zeros(len(b), bool), D, dom)
    assert m["graph_n_clods"] == 1
    assert m["graph_n_small_clods"] == 0
    assert m["graph_clod_area_mean_m2"] == pytest.approx(dom[0] * dom[1])
    assert m["graph_n_cracks"] == 0
    assert m["graph_crack_length_m"] == 0
    assert m["graph_n_through_cracks"] == 0
    assert m["graph_n_pieces"] == 1


@pytest.mark.parametrize("jitter", [0.0, 0.3])
def test_straight_crack_across_a_strip(jitter):
    x, b, (lx, ly) = hex_lattice(40, 30, D, jitter=jitter, seed=3)
    xc = 0.4 * lx + 0.1 * D
    broken = broken_by_lines(x, b, [((xc, -1.0), (xc, 1.0))])
    m = bond_graph_metrics(x, b, broken, D, (lx, ly))
    assert m["graph_n_cracks"] == 1
    assert m["graph_n_through_cracks"] == 1
    assert m["graph_n_pieces"] == 2
    assert m["graph_n_clods"] == 2
    clods = find_clods(len(x), b, broken, lx * ly / len(x))
    areas = np.sort(clods.area_m2)
    # Each side's area is its share of the strip, within one lattice spacing of width.
    assert areas == pytest.approx(np.array([0.4, 0.6]) * lx * ly, abs=D * ly)
    # Crofton estimate: exact on average, -9 %/+5 % along/across lattice rows.
    assert m["graph_crack_length_m"] == pytest.approx(ly, rel=0.1)
    assert m["graph_crack_density_per_m"] == pytest.approx(m["graph_crack_length_m"] / (lx * ly))


def test_crack_along_the_bar_is_not_a_through_crack():
    x, b, (lx, ly) = hex_lattice(60, 20, D)
    broken = broken_by_lines(x, b, [((-1.0, 0.52 * ly), (1.0, 0.52 * ly))])
    m = bond_graph_metrics(x, b, broken, D, (lx, ly))
    assert m["graph_n_cracks"] == 1
    assert m["graph_n_through_cracks"] == 0
    assert m["graph_n_clods"] == 2
    assert m["graph_n_pieces"] == 0  # neither half spans the bar width
    assert m["graph_crack_length_m"] == pytest.approx(lx, rel=0.1)
    # Measured across y instead, the same crack does span the (short) bar.
    m_y = bond_graph_metrics(x, b, broken, D, (lx, ly), bar_axis="y")
    assert m_y["graph_n_through_cracks"] == 1
    assert m_y["graph_n_pieces"] == 2


def test_parallel_cracks_one_particle_apart_stay_separate():
    x, b, (lx, ly) = hex_lattice(40, 30, D)
    lines = [((0.4 * lx + 0.1 * D, -1.0), (0.4 * lx + 0.1 * D, 1.0)), ((0.4 * lx + 1.6 * D, -1.0), (0.4 * lx + 1.6 * D, 1.0))]
    broken = broken_by_lines(x, b, lines)
    cracks = find_cracks(x, b, broken, (lx, ly))
    assert cracks.kept.sum() == 2
    assert np.all(cracks.labels[~broken] == -1)
    # The looser rule merges them through the particles both cracks touch.
    loose = find_cracks(x, b, broken, (lx, ly), connectivity="shared_particle")
    assert loose.kept.sum() == 1
    m = bond_graph_metrics(x, b, broken, D, (lx, ly))
    assert m["graph_n_clods"] == 3
    assert m["graph_n_through_cracks"] == 2
    assert m["graph_n_pieces"] == 3


def test_t_grid_clods_and_single_connected_crack():
    x, b, (lx, ly) = hex_lattice(60, 46, D)
    lines = [((-1.0, ly / 2), (1.0, ly / 2)), ((lx / 3, ly / 2), (lx / 3, 1.0)), ((2 * lx / 3, ly / 2), (2 * lx / 3, 1.0))]
    broken = broken_by_lines(x, b, lines)
    m = bond_graph_metrics(x, b, broken, D, (lx, ly))
    assert m["graph_n_clods"] == 4
    assert m["graph_n_cracks"] == 1
    assert m["graph_crack_length_m"] == pytest.approx(lx + ly, rel=0.1)


def test_loose_particles_are_ignored_for_area_statistics():
    x, b, (lx, ly) = hex_lattice(20, 20, D)
    broken = np.zeros(len(b), bool)
    loose = [0, 210]  # a corner particle and an interior one
    broken[np.isin(b, loose).any(axis=1)] = True
    m = bond_graph_metrics(x, b, broken, D, (lx, ly))
    assert m["graph_n_clods"] == 1
    assert m["graph_n_small_clods"] == 2
    assert m["graph_clod_area_mean_m2"] == pytest.approx((len(x) - 2) * lx * ly / len(x))
    # The ring of six broken bonds round the interior particle is one crack;
    # the corner particle's two (or three) broken bonds also form one.
    assert m["graph_n_cracks"] == 2
    m3 = bond_graph_metrics(x, b, broken, D, (lx, ly), min_particles=1)
    assert m3["graph_n_clods"] == 3


def test_top_layer_of_a_cubic_lattice_with_face_diagonals():
    x, b, dom = cubic_lattice(30, 12, 3, D)
    lx, ly, _ = dom
    broken = broken_by_lines(x, b, [((0.5 * lx + 0.2 * D, -1.0), (0.5 * lx + 0.2 * D, 1.0))])
    layer = top_layer(x, b, broken, D)
    assert layer.positions.shape == (30 * 12, 2)
    assert np.all(x[layer.particle_index, 2] == x[:, 2].max())
    # Top-layer bonds: nearest (d) and in-plane face diagonals (d sqrt 2).
    lengths = np.linalg.norm(layer.positions[layer.bonds[:, 1]] - layer.positions[layer.bonds[:, 0]], axis=1)
    assert set(np.round(lengths / D, 3)) == {1.0, 1.414}
    assert np.array_equal(layer.broken, broken[layer.bond_index])
    m = bond_graph_metrics(layer.positions, layer.bonds, layer.broken, D, (lx, ly))
    assert m["graph_n_cracks"] == 1  # sides and crossing diagonals join through triangles
    assert m["graph_n_clods"] == 2
    assert m["graph_n_through_cracks"] == 1
    assert m["graph_crack_length_m"] == pytest.approx(ly, rel=0.15)


def test_top_layer_of_2d_input_is_unchanged():
    x, b, _ = hex_lattice(5, 4, D)
    br = np.zeros(len(b), bool)
    layer = top_layer(x, b, br, D)
    assert layer.positions is not None and np.array_equal(layer.positions, x)
    assert np.array_equal(layer.bonds, b)
