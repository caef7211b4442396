"""Crack orientation against drawn ground truth: networks whose directions are known."""
import numpy as np
import pytest

from dlsm.analysis.measure.crack_orientation import branch_chords, harmonic_amplitude, orientation


def line(angle_deg, length=0.05, start=(0.0, 0.0), n=200):
    t = np.linspace(0.0, length, n)
    a = np.radians(angle_deg)
    return np.column_stack([start[0] + t * np.cos(a), start[1] + t * np.sin(a)])


def test_chords_cover_the_branch_and_keep_its_direction():
    theta, w, owner = branch_chords([line(30.0, 0.025)], 0.01)
    assert w.sum() == pytest.approx(0.025)
    assert len(theta) in (2, 3) and np.allclose(theta, 30.0)
    # A branch shorter than a chord is one chord; directions are axes (200 deg = 20 deg).
    theta, w, _ = branch_chords([line(200.0, 0.004)], 0.01)
    assert len(theta) == 1 and theta[0] == pytest.approx(20.0)


def test_hexagonal_directions_are_six_fold_and_significant():
    rng = np.random.default_rng(0)
    paths = [line(a + rng.normal(0, 2.0), start=rng.uniform(0, 0.3, 2)) for a in (0, 60, 120) * 10]
    o = orientation(paths)
    assert o["anisotropy_6"] > 0.9
    assert o["anisotropy_6"] > o["anisotropy_6_null95"]
    hist = o["hist"]
    assert hist.sum() == pytest.approx(1.0)
    assert hist[0] + hist[6] + hist[12] + hist[17] + hist[5] + hist[11] > 0.9  # bins at 0, 60, 120


def test_square_directions_are_four_fold():
    paths = [line(a, start=(0.01 * k, 0.0)) for k, a in enumerate((45, 135) * 12)]
    o = orientation(paths)
    assert o["anisotropy_4"] == pytest.approx(1.0, abs=1e-9)
    assert o["anisotropy_4"] > o["anisotropy_4_null95"]


def test_random_directions_are_not_significant():
    """No preferred direction: the amplitude stays below the null's 95th percentile in most
    drawings (about 95 % by construction); the wiggly branches make the chords correlated."""
    hits = 0
    for seed in range(20):
        rng = np.random.default_rng(seed)
        paths = []
        for _ in range(40):
            steps = rng.normal(0, 0.3, 50).cumsum() + rng.uniform(0, np.pi)
            xy = np.cumsum(np.column_stack([np.cos(steps), np.sin(steps)]) * 1e-3, axis=0)
            paths.append(xy)
        o = orientation(paths, null_draws=200, seed=seed)
        hits += o["anisotropy_6"] > o["anisotropy_6_null95"]
    assert hits <= 4


def test_harmonic_amplitude_and_settings():
    assert harmonic_amplitude(np.array([0.0, 90.0]), np.ones(2), 2) == pytest.approx(0.0, abs=1e-12)
    assert harmonic_amplitude(np.array([10.0, 70.0, 130.0]), np.ones(3), 6) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="unknown settings"):
        orientation([], chord=1.0)
    empty = orientation([])
    assert empty["n_chords"] == 0 and np.isnan(empty["anisotropy_6"])


def test_a_lattice_locked_to_both_of_its_direction_sets_shows_in_the_higher_harmonic():
    """The cubic top face has bonds along the axes and the diagonals (every 45 degrees): their
    4-fold phases cancel, the 8-fold one is 1. Hexagonal bonds (0, 60, 120) with facets (30,
    90, 150): the 6-fold phases cancel, the 12-fold one is 1."""
    cubic = orientation([line(a, start=(0.01 * k, 0.0)) for k, a in enumerate((0, 45, 90, 135) * 6)])
    assert cubic["anisotropy_4"] == pytest.approx(0.0, abs=1e-9)
    assert cubic["anisotropy_8"] == pytest.approx(1.0, abs=1e-9) and cubic["anisotropy_8"] > cubic["anisotropy_8_null975"]
    hexagonal = orientation([line(a, start=(0.01 * k, 0.0)) for k, a in enumerate((0, 30, 60, 90, 120, 150) * 4)])
    assert hexagonal["anisotropy_6"] == pytest.approx(0.0, abs=1e-9)
    assert hexagonal["anisotropy_12"] == pytest.approx(1.0, abs=1e-9)
    # The null against theory: for n independent uniformly turned branches of equal weight the
    # amplitude R of any harmonic has n R^2 ~ Exp(1) for large n (Rayleigh), so its upper
    # q-quantile is sqrt(ln(1 / (1 - q)) / n); 24 branches here, 400 draws (a few % of Monte
    # Carlo error on each quantile).
    for k in (6, 12):
        assert hexagonal[f"anisotropy_{k}_null95"] == pytest.approx(np.sqrt(np.log(20) / 24), rel=0.15)
        assert hexagonal[f"anisotropy_{k}_null975"] == pytest.approx(np.sqrt(np.log(40) / 24), rel=0.15)
