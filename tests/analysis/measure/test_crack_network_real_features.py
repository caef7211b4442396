"""Features of real crack maps that the basic patterns lack, with known answers: side notches of
a crack band (damaged particles that do not make a branch), dashed cracks (bridges of intact
bonds, as a coarse lattice leaves them) and crack tips that stop short of another crack.

Each rule is tested both ways: what it must remove or join, and what it must keep."""
import numpy as np
import pytest

from dlsm.analysis.measure.crack_network import DEFAULTS, bond_openings, crack_network

from . import crack_patterns as cp

D = 0.002


def measure(pat, **settings):
    return crack_network(pat.x0, pat.bonds, pat.broken, bond_openings(pat.x0, pat.u, pat.bonds),
                         pat.domain, displacement=pat.u, **settings)


BANDS = {"2 bonds": {"band_bonds": 2}, "4 bonds, debris": {"band_bonds": 4, "detach": True}}


def _notched(band, protrusion_widths):
    """One straight band across the plate with three notches protruding the given number of band
    widths beyond its edge (a band of b bonds is about b d wide)."""
    kw = BANDS[band]
    pat = cp.parallel(n=1, angle_deg=0.0, **kw)
    width = kw["band_bonds"] * D
    y = pat.segments[0][0][1]
    starts = [(x, y) for x in (0.02, 0.05, 0.08)]
    return cp.with_notches(pat, starts, (0.0, 1.0), 0.5 * width + protrusion_widths * width, 1.2 * D)


@pytest.mark.parametrize("band", BANDS)
def test_notches_one_band_width_deep_are_not_branches(band):
    net = measure(_notched(band, 1.0))
    assert (net.n_junctions, net.n_ends, net.n_cells) == (0, 2, 2)


@pytest.mark.parametrize("band", BANDS)
def test_branches_five_band_widths_long_are_kept(band):
    net = measure(_notched(band, 5.0))
    assert (net.n_junctions, net.n_ends) == (3, 5)
    assert net.n_T == 3


DASHED = {
    "parallel_along_rows": lambda **kw: cp.parallel(angle_deg=0.0, **kw),
    "parallel_across_rows": lambda **kw: cp.parallel(angle_deg=90.0, **kw),
    "parallel_oblique": lambda **kw: cp.parallel(angle_deg=17.0, **kw),
    "grid": cp.grid,
}
# Bridges 5 mm long every 25 mm: longer than the isotropic closing (close_m) bridges, shorter
# than bridge_m; on the grid they fall midway between junctions.
GAP, PERIOD = 5e-3, 0.025


@pytest.mark.parametrize("pattern", DASHED)
def test_dashed_cracks_are_bridged(pattern):
    assert DEFAULTS["close_m"] < GAP < DEFAULTS["bridge_m"]
    pat = DASHED[pattern]()
    dashed = cp.dashed(pat, GAP, PERIOD)
    assert (pat.broken & ~dashed.broken).sum() > 0
    net = measure(dashed)
    assert net.n_cells == pat.n_cells
    assert net.n_junctions == pat.n_junctions
    assert net.n_ends == pat.n_ends
    assert abs(net.total_length_m - pat.total_length) < 0.05 * pat.total_length


@pytest.mark.parametrize("pattern", ["parallel_along_rows", "grid"])
def test_without_bridging_the_dashes_do_not_close(pattern):
    """Control: with bridging off (bridge_m below the pixel) the same drawings do not close into
    cells, so the test above measures the bridging."""
    pat = DASHED[pattern]()
    net = measure(cp.dashed(pat, GAP, PERIOD), bridge_m=1e-4)
    assert net.n_cells < pat.n_cells


def _tip_short_of_a_crack(shortfall):
    """Two cracks across the plate and a branch (a strip of loose particles) rising from the
    lower one towards the upper one, stopping `shortfall` short of it."""
    pat = cp.parallel(n=2, angle_deg=0.0, band_bonds=2)
    y_low, y_high = pat.segments[0][0][1], pat.segments[1][0][1]
    return cp.with_notches(pat, [(0.05, y_low)], (0.0, 1.0), y_high - y_low - shortfall, 1.2 * D)


def test_a_tip_close_to_a_crack_is_joined_to_it():
    net = measure(_tip_short_of_a_crack(5e-3))
    assert (net.n_junctions, net.n_ends, net.n_cells) == (2, 4, 4)


def test_a_tip_far_from_any_crack_stays_a_tip():
    net = measure(_tip_short_of_a_crack(14e-3))
    assert (net.n_junctions, net.n_ends, net.n_cells) == (1, 5, 3)


def test_a_tip_pointing_at_a_speck_of_damage_stays_a_tip():
    """A speck (loose particles shorter than min_crack_m) 4 mm ahead of a tip is damage, not a
    crack to join: the network is the same as without the speck (joined, the speck would add its
    length and the link's, about 7 mm)."""
    pat = cp.parallel(n=1, angle_deg=0.0, band_bonds=2)
    y = pat.segments[0][0][1]
    branch = cp.with_notches(pat, [(0.05, y)], (0.0, 1.0), 0.025, 1.2 * D)
    speck = cp.with_notches(branch, [(0.05, y + 0.029)], (0.0, 1.0), 0.003, 1.2 * D)
    assert speck.broken.sum() > branch.broken.sum()
    alone, beside = measure(branch), measure(speck)
    assert (beside.n_junctions, beside.n_ends, beside.n_cells) == (1, 3, 2)
    assert abs(beside.total_length_m - alone.total_length_m) < 1e-3


def _arm_beside_a_crack():
    """A stem rising 6 mm from a crack, then an arm running 30 mm parallel to the crack and
    stopping: its tip points along the crack, 6 mm beside it."""
    pat = cp.parallel(n=1, angle_deg=0.0, band_bonds=2)
    y = pat.segments[0][0][1]
    stem = cp.with_notches(pat, [(0.03, y)], (0.0, 1.0), 0.006, 1.2 * D)
    return cp.with_notches(stem, [(0.03, y + 0.006)], (1.0, 0.0), 0.03, 1.2 * D)


def test_a_tip_beside_a_parallel_crack_stays_a_tip():
    """The crack beside the arm lies outside the bridging cone within bridge_m (reaching 6 mm
    sideways at 30 degrees takes 10.4 mm): the arm keeps its free end. Control: with a cone of
    80 degrees and 20 mm the same tip is joined to the crack beside it."""
    net = measure(_arm_beside_a_crack())
    assert (net.n_junctions, net.n_ends) == (1, 3)  # the crack's two ends and the arm's tip
    wide = measure(_arm_beside_a_crack(), bridge_cone_deg=80.0, bridge_m=0.02)
    assert (wide.n_junctions, wide.n_ends) == (2, 2)
