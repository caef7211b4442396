"""The T-share null measured through the crack-network pipeline (C5, C12), against stars whose
angles are known, and the claims decided against it."""
import numpy as np
import pytest

from dlsm import _core
from dlsm.analysis.measure.crack_network import crack_network
from dlsm.analysis.study.pipeline_null import (OPENING_M, draw_star, pipeline_t_share, star_ages, star_centres,
                                             star_directions, star_displacement, study_t_null)

D = 0.003


@pytest.fixture(scope="module")
def plate():
    lat = _core.hexagonal_lattice(0.12, 0.12, D, 0.004)
    _core.jitter(lat, 0.05, 1)
    return np.asarray(lat.x0)[:, :2].copy(), np.asarray(lat.bonds).astype(np.int64), tuple(np.asarray(lat.extent)[:2])


@pytest.mark.parametrize("directions, kind", [((0.0, 90.0, 180.0), "T"), ((10.0, 100.0, 190.0), "T"),
                                              ((90.0, 210.0, 330.0), "Y"), ((30.0, 150.0, 270.0), "Y")])
def test_a_star_of_known_angles_is_measured_as_its_kind(plate, directions, kind):
    """A T (a straight pair and a stem at 90 degrees) and a Y (120 degrees each) drawn on the
    jittered hexagonal lattice, in and off its directions: one degree-3 node of that kind, near
    the centre, with three ends."""
    x0, bonds, dom = plate
    centre = np.array([0.06, 0.06])
    cut = draw_star(x0, bonds, centre, directions, 0.03)
    net = crack_network(x0, bonds, cut, np.where(cut, OPENING_M, 0.0), dom)
    assert (net.n_T, net.n_Y) == ((1, 0) if kind == "T" else (0, 1))
    assert net.n_ends == 3 and np.linalg.norm(net.junction_positions_m[0] - centre) < 2 * D


def test_the_stars_keep_apart_and_inside_the_plan():
    c = star_centres((0.3, 0.2), D, 0.02, 0.008)
    pitch = 2 * 0.02 + 0.008 + 4 * D
    assert len(c) == 5 * 3 and np.all(c - 0.02 > 0) and np.all(c[:, 0] + 0.02 < 0.3) and np.all(c[:, 1] + 0.02 < 0.2)
    assert np.allclose(np.diff(np.unique(c[:, 0])), pitch)
    assert len(star_centres((0.04, 0.04), D, 0.02, 0.008)) == 0  # no room for a star


def test_the_measured_null_is_a_binomial_share_of_the_stars(plate):
    x0, bonds, dom = plate
    a = pipeline_t_share(x0, bonds, dom, D, 0.02, patterns=3, seed=5)
    assert a == pipeline_t_share(x0, bonds, dom, D, 0.02, patterns=3, seed=5)  # seeded
    assert a["stars"] == 3 * len(star_centres(dom, D, 0.02, 0.008)) > 0
    assert 0 < a["T"] + a["Y"] <= a["stars"] + 2
    assert a["ci_low"] <= a["share"] == a["T"] / (a["T"] + a["Y"]) <= a["ci_high"]
    assert np.isnan(pipeline_t_share(x0, bonds, (0.04, 0.04), D, 0.02, patterns=3)["share"])


def test_the_nulls_construction_is_pinned_with_the_rules_registration(plate):
    """A consistency check, not a truth: C5's and C12's thresholds come from this construction
    (pitch, offsets, seed, opening), which their registered statements do not spell out, so a
    change to it changes these counts and must come with the claims registered anew (their
    `registered` date and `rule_sha`, docs/claims.md): C5, C12 and, for the aged stars, C14."""
    x0, bonds, dom = plate
    for width in (None, 0.0014):
        a = pipeline_t_share(x0, bonds, dom, D, 0.02, patterns=6, seed=5, width_m=width)
        assert (a["stars"], a["T"], a["Y"]) == (12, 7, 2)
    # C14's bounds (registered with it): aged T nodes and their stems found youngest, both kinds
    for kind, counts in (("random", (7, 3)), ("straight_pair", (11, 6))):
        a = pipeline_t_share(x0, bonds, dom, D, 0.02, patterns=6, seed=5, width_m=0.0014, kind=kind)
        assert (a["stem_T"], a["stem_youngest"]) == counts, kind


def test_a_star_opened_by_a_width_is_drawn_that_wide(plate):
    """star_displacement moves the material on either side of each branch apart by the width: a
    cut bond across a branch, away from the node and the tip, opens by it."""
    x0, bonds, _ = plate
    centre, directions = np.array([0.06, 0.06]), (0.0, 120.0, 240.0)
    u = star_displacement(x0, centre, directions, 0.03, 0.0014, D)
    cut = draw_star(x0, bonds, centre, directions, 0.03)
    jump = np.linalg.norm(u[bonds[:, 1]] - u[bonds[:, 0]], axis=1)
    mid = 0.5 * (x0[bonds[:, 0]] + x0[bonds[:, 1]]) - centre
    far = np.linalg.norm(mid, axis=1) > 0.01  # away from the node, where the branches' moves add
    along = cut & far & (np.linalg.norm(mid, axis=1) < 0.025)
    assert along.sum() > 20 and np.allclose(jump[along], 0.0014)


def test_the_null_of_a_study_is_measured_on_its_own_runs(data):
    """On the fixtures' plate study (real runs): branches as long as its mean crack segment, the
    lattice of its first run file."""
    ds = data.datasets["plate"]
    out = study_t_null(ds, patterns=1)
    length, segments = ds["net_total_length_m"].values.ravel(), ds["net_n_segments"].values.ravel()
    ok = segments > 0
    assert out["branch_m"] == pytest.approx(np.mean(length[ok] / segments[ok]))
    assert out["patterns"] == 1 and out["stars"] >= 0


def test_aged_stars_carry_their_bounds_construction(plate):
    """C14's bounds: a straight-pair star's pair has one age and its stem another, a random star
    three distinct ages; every star's directions, positions and so the T null are those of the
    unaged drawing (the ages have a generator of their own); straight-pair stars are measured as
    T far more often than random ones, and the aged stems counted are T nodes."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        a = star_ages(rng, "straight_pair")
        assert a[0] == a[1] != a[2]
        assert len(set(star_ages(rng, "random"))) == 3
        d = star_directions(rng, "straight_pair")
        assert abs((d[1] - d[0]) % 360.0 - 180.0) < 1e-9
    x0, bonds, dom = plate
    straight = pipeline_t_share(x0, bonds, dom, D, 0.02, patterns=6, seed=5, width_m=0.0014, kind="straight_pair")
    random = pipeline_t_share(x0, bonds, dom, D, 0.02, patterns=6, seed=5, width_m=0.0014)
    assert straight["share"] > 0.8 > random["share"]
    for out in (straight, random):
        assert 0 <= out["stem_youngest"] <= out["stem_T"] <= out["T"]
    with pytest.raises(ValueError, match="star kind = 'fan' is invalid"):
        pipeline_t_share(x0, bonds, dom, D, 0.02, patterns=1, kind="fan")


def test_a_drawn_t_reads_its_stems_age(plate):
    """One T drawn by hand (straight pair along x of one age, stem up the y axis of another): the
    stem is measured youngest when its springs fail last, and not when they fail first."""
    from dlsm.analysis.measure.sequential_division import sequential_division

    x0, bonds, dom = plate
    centre = np.array([0.06, 0.06])
    pair = draw_star(x0, bonds, centre, (0.0, 180.0), 0.03)
    stem = draw_star(x0, bonds, centre, (90.0,), 0.03) & ~pair
    net = crack_network(x0, bonds, pair | stem, np.where(pair | stem, OPENING_M, 0.0), dom)
    for stem_step, youngest in ((2000.0, 1.0), (500.0, 0.0)):
        steps = np.where(pair, 1000.0, np.where(stem, stem_step, -1.0))
        out = sequential_division(net, x0, bonds, steps)
        assert out["seq_n_T"] == 1 and out["seq_stem_youngest_share"] == youngest
