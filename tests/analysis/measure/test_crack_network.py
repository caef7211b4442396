"""Ground truth for the crack-network metrics (dlsm.analysis.crack_network): patterns with known
answers drawn on the project's hexagonal lattice (crack_patterns.py), one, two and four bonds wide
(four: with loose debris inside the band), with partial damage around the band, with packing
jitter, and at spacing d and d/2; and the same patterns measured by skan on an exact drawing.

Tolerances (the issue's): cells exact (+-1 for Voronoi four bonds wide), junctions within 10 %,
total length within 5 %, junction angles within 5 degrees on average, CIF within 10 % of the
drawn crack area."""
import numpy as np
import pytest

from dlsm.analysis.measure.crack_network import DEFAULTS, bond_openings, crack_network
from dlsm.analysis.measure.junction_null import is_t_junction

from . import crack_patterns as cp

D = 0.002
PATTERNS = {
    "parallel_along_rows": lambda **kw: cp.parallel(angle_deg=0.0, **kw),
    "parallel_across_rows": lambda **kw: cp.parallel(angle_deg=90.0, **kw),
    "parallel_oblique": lambda **kw: cp.parallel(angle_deg=17.0, **kw),
    "grid": cp.grid,
    "brick": cp.brick,
    "voronoi": cp.voronoi,
}
VARIANTS = {
    "1 bond": {},
    "2 bonds": {"band_bonds": 2},
    "4 bonds, debris": {"band_bonds": 4, "detach": True},
    "2 bonds, damage, jitter": {"band_bonds": 2, "damage": 0.3, "jitter": 0.1},
    "d/2": {"d": D / 2},
}


def measure(pat):
    return crack_network(pat.x0, pat.bonds, pat.broken, bond_openings(pat.x0, pat.u, pat.bonds),
                         pat.domain, displacement=pat.u)


def angle_error(pat, net):
    """Median over junctions of the mean |error| of the sorted angles of each true degree-3
    junction against the nearest measured degree-3 junction within 5 mm (NaN when none is
    matched; the median, so one mismatched pair does not stand for the whole pattern)."""
    errs = []
    for pos, truth in zip(pat.junctions, pat.junction_angles):
        if len(truth) != 3:
            continue
        sel = np.flatnonzero(net.junction_degrees == 3)
        if sel.size == 0:
            continue
        dist = np.linalg.norm(net.junction_positions_m[sel] - pos, axis=1)
        k = int(np.argmin(dist))
        if dist[k] < 5e-3:
            errs.append(np.mean(np.abs(net.junction_angle_sets_deg[sel[k]] - np.asarray(truth))))
    return float(np.median(errs)) if errs else float("nan")


CASES = [(p, v) for p in PATTERNS for v in VARIANTS]

# Known misses at the tolerances (strict: each must still fail, so this list stays true;
# empty now that every pattern meets them).
KNOWN_MISSES = {"junctions": set(), "length": set(), "cif": set(), "angles": set()}


def cases(metric, pairs=None):
    out = []
    for p, v in pairs or CASES:
        marks = ([pytest.mark.xfail(strict=True, reason="known miss, see KNOWN_MISSES")]
                 if (p, v) in KNOWN_MISSES[metric] else [])
        out.append(pytest.param(p, v, marks=marks, id=f"{p}-{v}"))
    return out


@pytest.fixture(scope="module")
def measured():
    out = {}
    for p, v in CASES:
        pat = PATTERNS[p](**VARIANTS[v])
        out[p, v] = (pat, measure(pat))
    return out


@pytest.mark.parametrize("pattern,variant", CASES)
def test_cells_are_counted_exactly(measured, pattern, variant):
    pat, net = measured[pattern, variant]
    slack = 1 if (pattern == "voronoi" and "4 bonds" in variant) else 0
    assert abs(net.n_cells - pat.n_cells) <= slack, (net.n_cells, pat.n_cells)


@pytest.mark.parametrize("pattern,variant", cases("junctions"))
def test_junctions_within_10_percent(measured, pattern, variant):
    pat, net = measured[pattern, variant]
    assert abs(net.n_junctions - pat.n_junctions) <= 0.1 * pat.n_junctions, (net.n_junctions, pat.n_junctions)


@pytest.mark.parametrize("pattern,variant", cases("length"))
def test_total_length_within_5_percent(measured, pattern, variant):
    pat, net = measured[pattern, variant]
    assert net.total_length_m == pytest.approx(pat.total_length, rel=0.05)


@pytest.mark.parametrize("pattern,variant", cases("cif"))
def test_cif_within_10_percent_of_the_drawn_crack_area(measured, pattern, variant):
    pat, net = measured[pattern, variant]
    area = pat.domain[0] * pat.domain[1]
    assert net.cif == pytest.approx(pat.crack_area / area, rel=0.10)


@pytest.mark.parametrize("pattern,variant", cases("angles", [(p, v) for p in ("brick", "voronoi") for v in VARIANTS]))
def test_junction_angles_within_5_degrees(measured, pattern, variant):
    pat, net = measured[pattern, variant]
    assert angle_error(pat, net) <= 5.0


def test_junction_types():
    """Grid: X only; brick: T only (each has one pair near 180 degrees); Voronoi: T and Y as the
    pattern's own angles classify them."""
    grid = measure(cp.grid())
    assert grid.n_X == 9 and grid.n_T == grid.n_Y == 0
    brick = measure(cp.brick())
    assert brick.n_T == 15 and brick.n_Y == 0
    vor_pat = cp.voronoi()
    vor = measure(vor_pat)
    true_t = sum(1 for a in vor_pat.junction_angles if len(a) == 3 and is_t_junction(a, DEFAULTS["t_angle_deg"]))
    true_y = sum(1 for a in vor_pat.junction_angles if len(a) == 3) - true_t
    assert vor.n_Y == pytest.approx(true_y, abs=max(2, 0.2 * true_y))


def test_unchanged_across_band_width_and_spacing(measured):
    """The same pattern reads the same whatever the band width and d (within the tolerances)."""
    for p in PATTERNS:
        base = measured[p, "1 bond"][1]
        for v in VARIANTS:
            net = measured[p, v][1]
            assert net.total_length_m == pytest.approx(base.total_length_m, rel=0.10), (p, v)
            assert abs(net.n_cells - base.n_cells) <= 1, (p, v)


def test_diffuse_damage_without_opening_is_damage_not_crack():
    pat = cp.grid()
    rng = np.random.default_rng(0)
    broken = rng.random(len(pat.bonds)) < 0.05
    u = np.zeros_like(pat.x0)  # nothing has opened
    net = crack_network(pat.x0, pat.bonds, broken, bond_openings(pat.x0, u, pat.bonds), pat.domain,
                        displacement=u)
    assert net.n_crack_bonds == 0 and net.total_length_m == 0.0 and net.cif == 0.0
    assert net.broken_fraction == pytest.approx(broken.mean())
    assert net.damage_off_network_fraction == 1.0


def _exact_drawing(pat, pixel):
    """The true crack lines of a pattern drawn straight into pixels (no lattice), for skan."""
    from skimage.draw import line

    nx_, ny_ = int(np.ceil(pat.domain[0] / pixel)), int(np.ceil(pat.domain[1] / pixel))
    img = np.zeros((ny_, nx_), bool)
    for (x0, y0), (x1, y1) in pat.segments:
        rr, cc = line(int(y0 / pixel), int(x0 / pixel), int(y1 / pixel), int(x1 / pixel))
        keep = (rr >= 0) & (rr < ny_) & (cc >= 0) & (cc < nx_)
        img[rr[keep], cc[keep]] = True
    return img


@pytest.mark.parametrize("pattern", ["grid", "brick", "voronoi"])
def test_skan_on_the_exact_drawing_agrees(pattern):
    """An independent reference: skan's branch table of the exact drawing (the lattice-free
    boundary of the pattern's regions at 0.25 mm) gives the same network length as the truth and
    as our measurement of the lattice run."""
    from skan import Skeleton, summarize
    from skimage.morphology import skeletonize

    pat = PATTERNS[pattern]()
    pixel = DEFAULTS["pixel_m"]
    skel = skeletonize(_exact_drawing(pat, pixel))
    table = summarize(Skeleton(skel, spacing=pixel), separator="-")
    ref_length = float(table["branch-distance"].sum())
    net = measure(pat)
    # skan's pixel paths of an exact drawing overstate a straight line by at most the
    # 8-neighbour staircase (a few per cent for oblique lines).
    assert ref_length == pytest.approx(pat.total_length, rel=0.08)
    assert net.total_length_m == pytest.approx(ref_length, rel=0.08)



def test_a_straight_crack_through_the_3d_top_layer_opens_by_its_gap():
    """The top layer of the 3D lattice is a square lattice with both diagonals, only one of which
    per square has a Voronoi facet. A straight crack across it, one side moved rigidly by a gap
    g: crack area g x its length, so CIF = g / L and the mean width g (within 5 %), as on the 2D
    lattice; a facetless diagonal counted with a facet would add about 60 %."""
    from .lattices import broken_by_lines, cubic_lattice

    d, n, gap = 0.002, 30, 3e-4
    x, bonds, _ = cubic_lattice(n, n, 1, d)
    x = x[:, :2] + np.random.default_rng(3).uniform(-0.05 * d, 0.05 * d, (len(x), 2))
    lx = ly = n * d
    broken = broken_by_lines(x, bonds, [((lx / 2, -d), (lx / 2, ly + d))])
    u = np.zeros_like(x)
    u[x[:, 0] > lx / 2, 0] = gap
    net = crack_network(x, bonds, broken, bond_openings(x, u, bonds), (lx, ly), displacement=u)
    assert net.n_segments == 1 and net.total_length_m == pytest.approx(ly, rel=0.1)
    assert net.cif == pytest.approx(gap * ly / (lx * ly), rel=0.05)
    assert net.mean_width_m * net.total_length_m == pytest.approx(gap * ly, rel=0.05)
