"""Pixel-level pieces of the skeleton analysis: adjacency, pruning, network tracing."""

import numpy as np
import pytest

from dlsm.analysis import skeleton_network
from dlsm.analysis.measure.skeleton_graph import skeleton_graph
from dlsm.analysis.measure.skeleton_pruning import prune_spurs, remove_specks


def _image(rows):
    return np.array([[c == "#" for c in r] for r in rows])


def test_staircase_is_a_simple_path():
    skel = _image(["##....", ".##...", "..##..", "...##."])
    g = skeleton_graph(skel)
    assert sorted(g.degree.tolist()) == [1, 1] + [2] * 6
    assert g.weight.sum() == pytest.approx(7.0)  # seven unit steps, no corner cut


def test_diagonal_line_length():
    g = skeleton_graph(np.eye(5, dtype=bool))
    assert g.weight.sum() == pytest.approx(4 * np.sqrt(2))
    assert (g.degree == 1).sum() == 2


def test_t_junction_pixel_has_degree_three():
    skel = _image([".......", "#######", "...#...", "...#...", "...#..."])
    g = skeleton_graph(skel)
    centre = np.flatnonzero((g.rows == 1) & (g.cols == 3))[0]
    assert g.degree[centre] == 3
    assert (g.degree >= 3).sum() == 1


def test_prune_spurs_removes_short_side_branches_only():
    skel = np.zeros((20, 40), bool)
    skel[10, 2:38] = True  # main line
    skel[11:13, 20] = True  # 2-pixel spur
    skel[0:10, 30] = True  # 10-pixel branch
    pruned = prune_spurs(skel, 4)
    assert not pruned[11:13, 20].any()
    assert pruned[10, 2:38].all() and pruned[0:10, 30].all()
    short = np.zeros((5, 10), bool)
    short[2, 3:6] = True  # isolated 3-pixel crack: kept whole
    assert np.array_equal(prune_spurs(short, 4), short)
    assert not remove_specks(short, 4).any()


def test_network_of_a_drawn_t():
    img = np.zeros((60, 80), bool)
    img[29:31, :] = True  # crack along x, 2 px wide, across the image
    img[31:, 39:41] = True  # crack down from it to the lower edge
    net = skeleton_network(img, 1.0, junction_merge_distance=4, prune_length=3, length_step=5, min_length=3)
    assert net.n_junctions == 1 and net.junction_degree.tolist() == [3]
    assert net.junction_centres[0] == pytest.approx([40.0, 30.0], abs=1.5)
    assert net.n_ends == 3
    assert net.n_segments == 3
    assert net.total_length_m == pytest.approx(80 + 30, abs=6)
    with pytest.raises(ValueError, match="junction_merge_distance"):
        skeleton_network(img, 1.0, junction_merge_distance=0, prune_length=3, length_step=5, min_length=3)
