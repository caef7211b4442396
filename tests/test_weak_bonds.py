"""Weak water bonds from a spatial random field (heterogeneity.correlation_length): the exact
fraction r, the field's covariance, the same weak regions at every spacing, and the paper's white
noise kept for a zero correlation length."""
from __future__ import annotations

import numpy as np
import pytest

from dlsm import _core
from dlsm.errors import SceneError
from dlsm.scene import load_scene, read_scene_file, set_path
from dlsm.simulation import build_lattice
from dlsm.weak_bonds import choose_weak_bonds, gaussian_field

PLATE = "config/scenes/plate_2d.yaml"
ELL = 0.01  # 10 mm


def lattice(d: float, side: float = 0.1, scene: str = PLATE, **more):
    raw = read_scene_file(scene)
    for k, v in {"geometry.spacing": d, "geometry.length": side, "geometry.width": side, **more}.items():
        set_path(raw, k, v)
    return build_lattice(load_scene(raw))


def box_fractions(lat, weak, box: float, side: float) -> np.ndarray:
    """Weak fraction of the bonds whose midpoint lies in each box of a square grid over the plan."""
    bonds = np.asarray(lat.bonds).reshape(-1, 2)
    x0 = np.asarray(lat.x0)
    mid = 0.5 * (x0[bonds[:, 0], :2] + x0[bonds[:, 1], :2])
    n = int(round(side / box))
    cell = np.clip((mid // box).astype(int), 0, n - 1)
    flat = cell[:, 0] * n + cell[:, 1]
    is_weak = np.zeros(len(bonds), bool)
    is_weak[weak] = True
    return np.bincount(flat, weights=is_weak, minlength=n * n) / np.bincount(flat, minlength=n * n)


def test_zero_correlation_length_is_the_papers_white_noise():
    lat = lattice(0.002)
    np.testing.assert_array_equal(choose_weak_bonds(lat, 0.1, 0.0, 11),
                                  np.asarray(_core.choose_weak_bonds(lat.n_bonds, 0.1, 11)))


@pytest.mark.parametrize("ratio", [0.0, 0.05, 0.1, 0.5, 1.0])
def test_the_weak_fraction_is_exactly_r(ratio):
    lat = lattice(0.002)
    weak = choose_weak_bonds(lat, ratio, ELL, 3)
    assert len(weak) == len(_core.choose_weak_bonds(lat.n_bonds, ratio, 3))  # round(r x bonds), as the paper's
    assert len(np.unique(weak)) == len(weak) and (weak >= 0).all() and (weak < lat.n_bonds).all()


def test_the_field_is_seeded():
    lat = lattice(0.002)
    a, b = choose_weak_bonds(lat, 0.1, ELL, 5), choose_weak_bonds(lat, 0.1, ELL, 5)
    np.testing.assert_array_equal(a, b)
    other = choose_weak_bonds(lat, 0.1, ELL, 6)
    assert len(np.intersect1d(a, other)) < 0.5 * len(a)


def test_the_field_has_the_stated_covariance():
    """Correlation at distance s is exp(-s^2 / ell^2): 0.78 at ell / 2, 0.37 at ell, 0.02 at 2 ell
    (pairs of random points in a 1 m square, pooled over four seeds)."""
    rng = np.random.default_rng(0)
    ell = 0.02
    for s, expected in ((0.5 * ell, np.exp(-0.25)), (ell, np.exp(-1.0)), (2 * ell, np.exp(-4.0))):
        corr = []
        for seed in range(4):
            p = rng.uniform(0.05, 0.95, size=(20000, 2))
            angle = rng.uniform(0, 2 * np.pi, 20000)
            q = p + s * np.stack([np.cos(angle), np.sin(angle)], axis=1)
            f = gaussian_field(np.vstack([p, q]), (1.0, 1.0), ell, seed)
            corr.append(np.corrcoef(f[:20000], f[20000:])[0, 1])
        assert np.mean(corr) == pytest.approx(expected, abs=0.05), s


def test_the_weak_regions_do_not_move_when_the_lattice_is_refined():
    """Weak fraction per 10 mm box at d = 2 mm against d = 1 mm (same seed): the same map for the
    random field; unrelated maps for the paper's white noise (the control)."""
    side, box = 0.1, ELL
    coarse, fine = lattice(0.002), lattice(0.001)
    field = [box_fractions(lat, choose_weak_bonds(lat, 0.1, ELL, 9), box, side) for lat in (coarse, fine)]
    white = [box_fractions(lat, choose_weak_bonds(lat, 0.1, 0.0, 9), box, side) for lat in (coarse, fine)]
    assert np.corrcoef(*field)[0, 1] > 0.9
    assert abs(np.corrcoef(*white)[0, 1]) < 0.3
    # The spatial spread of the weak fraction is a property of the field, not of d.
    assert np.std(field[0]) == pytest.approx(np.std(field[1]), rel=0.15)
    assert np.std(field[0]) > 3 * np.std(white[1])


def test_a_field_grid_too_fine_is_refused_with_the_smallest_length():
    with pytest.raises(SceneError, match=r"correlation_length = 1e-05 m needs a random-field grid .* use at least"):
        choose_weak_bonds(lattice(0.002), 0.1, 1e-5, 1)


def test_a_run_uses_the_field_and_records_it(tmp_path):
    """A demo run with a correlation length marks exactly the field's weak bonds (bond_weak) and
    stores the length with the scene; the 3D lattice gets the exact fraction too."""
    import dlsm
    from dlsm.dataset import load_run

    demo = "config/scenes/demo.yaml"
    out = dlsm.run_scene(demo, overrides={"solver.steps": 200, "solver.relax_steps": 0, "seed": 4,
                                          "heterogeneity.random_ratio": 0.2,
                                          "heterogeneity.correlation_length": 0.005},
                         threads=1, output=tmp_path / "field.nc")
    ds = load_run(out)
    raw = read_scene_file(demo)
    for k, v in {"seed": 4, "heterogeneity.random_ratio": 0.2}.items():
        set_path(raw, k, v)
    lat = build_lattice(load_scene(raw))
    np.testing.assert_array_equal(np.flatnonzero(ds.bond_weak.values), choose_weak_bonds(lat, 0.2, 0.005, 2 * 4 + 1))
    assert float(ds.attrs["scene.heterogeneity.correlation_length"]) == 0.005
    lat3 = lattice(0.002, side=0.03, scene="config/scenes/plate_3d.yaml")
    assert len(choose_weak_bonds(lat3, 0.1, ELL, 1)) == len(_core.choose_weak_bonds(lat3.n_bonds, 0.1, 1))
