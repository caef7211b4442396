"""Raster crack map, skeleton network and junction angles on known crack patterns."""

import numpy as np
import pytest

from dlsm.analysis import crack_map, junction_angle_summary, raster_metrics, rasterize_cracks
from .lattices import broken_by_lines, hex_lattice

D = 1e-3


def _analyse(n_cols, n_rows, lines_fn, jitter=0.0, **options):
    x, b, dom = hex_lattice(n_cols, n_rows, D, jitter=jitter, seed=7)
    broken = broken_by_lines(x, b, lines_fn(*dom))
    cmap = crack_map(x, b, broken, D, dom, **options)
    return cmap, raster_metrics(cmap, min_clod_area=D * D), dom


def _ray(c, angle_deg, length=1.0):
    a = np.radians(angle_deg)
    return (c, (c[0] + length * np.cos(a), c[1] + length * np.sin(a)))


def test_no_crack_gives_an_empty_map():
    cmap, m, (lx, ly) = _analyse(30, 20, lambda lx, ly: [])
    assert not cmap.image.any()
    assert cmap.image.shape == (int(np.ceil(ly / (D / 4) - 1e-9)), 120)
    assert m["raster_cif"] == 0
    assert m["raster_n_clods"] == 1
    assert m["raster_clod_area_mean_m2"] == pytest.approx(cmap.raster.area_m2)
    assert m["raster_n_junctions"] == 0 and m["raster_n_ends"] == 0 and m["raster_n_segments"] == 0
    assert np.isnan(m["raster_segment_length_mean_m"])
    assert np.isnan(m["raster_junction_min_angle_mean_deg"])


@pytest.mark.parametrize("jitter", [0.0, 0.3])
def test_straight_crack_across_a_strip(jitter):
    def lines(lx, ly):
        return [((0.4 * lx + 0.1 * D, -1.0), (0.4 * lx + 0.1 * D, 1.0))]

    cmap, m, (lx, ly) = _analyse(40, 30, lines, jitter)
    assert m["raster_n_clods"] == 2
    assert m["raster_n_ends"] == 2
    assert m["raster_n_junctions"] == 0
    assert m["raster_n_segments"] == 1
    # Skeleton ends stop a pixel or two short of the border.
    assert m["raster_crack_length_m"] == pytest.approx(ly, rel=0.06)
    assert m["raster_segment_length_mean_m"] == pytest.approx(m["raster_crack_length_m"])
    # Drawn width is 2 pixels = d / 2; area / pixel-path length gives it back.
    assert m["raster_crack_width_mean_m"] == pytest.approx(D / 2, rel=0.15)
    # CIF is a pixel fraction: crack area over the imaged surface (~ Lx Ly).
    assert m["raster_cif"] == pytest.approx(m["raster_crack_area_m2"] / cmap.raster.area_m2)
    assert cmap.raster.area_m2 == pytest.approx(lx * ly, rel=0.01)
    assert 0.3 * D * ly / (lx * ly) < m["raster_cif"] < 1.0 * D * ly / (lx * ly)
    # Clods lose half the crack band each; areas still within a spacing of the split.
    areas = np.sort(np.bincount(cmap.clod_labels.ravel())[1:]) * cmap.raster.pixel_size**2
    assert areas == pytest.approx(np.array([0.4, 0.6]) * lx * ly, abs=D * ly)
    # The crack lies along x = 0.4 Lx (facet zigzag is +- d / 2).
    _, cols = np.nonzero(cmap.image)
    xs = (cols + 0.5) * cmap.raster.pixel_size
    assert np.all(np.abs(xs - 0.4 * lx) < 1.0 * D)


def test_wider_cracks_raise_cif():
    def lines(lx, ly):
        return [((0.5 * lx + 0.1 * D, -1.0), (0.5 * lx + 0.1 * D, 1.0))]

    _, thin, _ = _analyse(30, 20, lines, crack_width=0.5 * D)
    _, wide, _ = _analyse(30, 20, lines, crack_width=1.0 * D)
    # Less than double: the wide bands of the zigzagging facets overlap at corners.
    assert 1.3 * thin["raster_cif"] < wide["raster_cif"] < 2.0 * thin["raster_cif"]
    assert wide["raster_crack_width_mean_m"] > 1.3 * thin["raster_crack_width_mean_m"]
    assert thin["raster_n_clods"] == wide["raster_n_clods"] == 2
    assert thin["raster_n_ends"] == wide["raster_n_ends"] == 2


def test_t_junctions_of_a_crack_grid():
    def lines(lx, ly):
        return [((-1.0, ly / 2), (1.0, ly / 2)), ((lx / 3, ly / 2), (lx / 3, 1.0)), ((2 * lx / 3, ly / 2), (2 * lx / 3, 1.0))]

    cmap, m, (lx, ly) = _analyse(60, 46, lines)
    assert m["raster_n_clods"] == 4
    assert m["raster_n_junctions"] == 2
    assert m["raster_n_junctions_3"] == 2
    assert m["raster_n_ends"] == 4  # two on the side walls, two on the top edge
    assert m["raster_n_nodes"] == 6
    assert m["raster_n_segments"] == 5  # long crack cut in three, plus two branches
    assert m["raster_n_segments_per_m2"] == pytest.approx(5 / (lx * ly), rel=0.02)
    assert m["raster_frac_t_junctions"] == 1.0
    assert m["raster_frac_right_angle_junctions"] == 1.0
    angles = cmap.angles.angles_deg
    assert angles.shape == (2, 3)
    assert angles == pytest.approx(np.tile([90.0, 90.0, 180.0], (2, 1)), abs=5.0)
    centres = np.sort(cmap.angles.centres[:, 0])
    assert centres == pytest.approx([lx / 3, 2 * lx / 3], abs=D)
    assert cmap.angles.centres[:, 1] == pytest.approx([ly / 2, ly / 2], abs=D)
    assert m["raster_crack_length_m"] == pytest.approx(lx + ly, rel=0.06)
    assert m["raster_segment_length_mean_m"] == pytest.approx(m["raster_crack_length_m"] / 5)


def test_full_cross_is_one_x_junction():
    def lines(lx, ly):
        return [((-1.0, ly / 2), (1.0, ly / 2)), ((lx / 2, -1.0), (lx / 2, 1.0))]

    for jitter, tol in ((0.0, 3.0), (0.3, 10.0)):
        cmap, m, _ = _analyse(40, 46, lines, jitter)
        assert m["raster_n_clods"] == 4
        assert m["raster_n_junctions"] == 1
        assert m["raster_n_junctions_4plus"] == 1
        assert m["raster_n_ends"] == 4
        assert m["raster_n_segments"] == 4
        assert cmap.angles.degree.tolist() == [4]
        assert cmap.angles.angles_deg[0] == pytest.approx([90.0] * 4, abs=tol)
        assert np.isnan(m["raster_frac_t_junctions"])  # no three-branch junction


def test_y_junction_angles():
    def lines(lx, ly):
        return [_ray((lx / 2, ly / 2), a) for a in (90, 210, 330)]

    cmap, m, _ = _analyse(50, 58, lines)
    assert m["raster_n_junctions"] == 1 and m["raster_n_ends"] == 3 and m["raster_n_segments"] == 3
    assert m["raster_n_clods"] == 3
    assert cmap.angles.angles_deg[0] == pytest.approx([120.0] * 3, abs=10.0)
    assert m["raster_frac_t_junctions"] == 0.0
    assert m["raster_frac_right_angle_junctions"] == 0.0
    flat = cmap.angles.flat()
    assert flat.shape == (3,) and flat.sum() == pytest.approx(360.0)
    table = cmap.angles.table()
    assert set(table) == {"x_m", "y_m", "degree", "angle_1_deg", "angle_2_deg", "angle_3_deg"}


def test_dead_end_crack_inside_a_plate():
    # A crack from the left wall that stops in the middle: one clod, two ends.
    def lines(lx, ly):
        return [((-1.0, ly / 2), (lx / 2, ly / 2))]

    cmap, m, (lx, ly) = _analyse(40, 46, lines)
    assert m["raster_n_clods"] == 1
    assert m["raster_n_ends"] == 2
    assert m["raster_n_junctions"] == 0
    assert m["raster_crack_length_m"] == pytest.approx(lx / 2, rel=0.08)
    tip = cmap.network.end_points[np.argmax(cmap.network.end_points[:, 0])]
    assert tip == pytest.approx([lx / 2, ly / 2], abs=1.0 * D)


def test_raster_follows_pixel_size():
    x, b, dom = hex_lattice(20, 20, D)
    broken = broken_by_lines(x, b, [((0.5 * dom[0] + 0.1 * D, -1.0), (0.5 * dom[0] + 0.1 * D, 1.0))])
    r = rasterize_cracks(x, b, broken, D, dom, pixel_size=D / 8)
    assert r.pixel_size == D / 8
    assert r.image.shape[1] == 160
    assert r.extent[1] == pytest.approx(dom[0])
    assert r.pixel_centres([0], [0]) == pytest.approx(np.array([[D / 16, D / 16]]))


def test_junction_summary_of_known_angles():
    from dlsm.analysis import JunctionAngles

    ja = JunctionAngles(
        centres=np.zeros((2, 2)),
        degree=np.array([3, 3]),
        angles_deg=np.array([[90.0, 90.0, 180.0], [120.0, 120.0, 120.0]]),
    )
    s = junction_angle_summary(ja)
    assert s["junction_min_angle_mean_deg"] == pytest.approx(105.0)
    assert s["junction_max_angle_mean_deg"] == pytest.approx(150.0)
    assert s["frac_right_angle_junctions"] == 0.5
    assert s["frac_t_junctions"] == 0.5
