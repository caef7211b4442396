"""Sequential division on crafted junctions: the stem's age against the pair's, and the null."""
import numpy as np
from types import SimpleNamespace

from dlsm.analysis.measure.sequential_division import branch_ages, sequential_division

SETTINGS = {"angle_skip_m": 0.001, "angle_fit_m": 0.01, "t_angle_deg": 150.0}


def t_junction(stem_step, pair_step):
    """A T at the origin: the pair along x (springs failed at pair_step), the stem along +y."""
    pts, steps = [], []
    for r in np.linspace(0.002, 0.009, 8):
        pts += [(r, 0.0), (-r, 0.0), (0.0, r)]
        steps += [pair_step, pair_step, stem_step]
    x0 = np.vstack([np.asarray(pts) - [0, 1e-4], np.asarray(pts) + [0, 1e-4]])
    n = len(pts)
    bonds = np.stack([np.arange(n), np.arange(n) + n], axis=1)
    net = SimpleNamespace(settings=SETTINGS, junction_positions_m=np.zeros((1, 2)), junction_degrees=np.array([3]),
                          junction_branch_dirs=np.array([[[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0]]]))
    return net, x0, bonds, np.asarray(steps, float)


def test_a_younger_stem_counts_and_an_older_one_does_not():
    assert sequential_division(*t_junction(stem_step=200, pair_step=100))["seq_stem_youngest_share"] == 1.0
    assert sequential_division(*t_junction(stem_step=50, pair_step=100))["seq_stem_youngest_share"] == 0.0


def test_branch_ages_are_the_median_failure_step_in_each_sector():
    mid = np.array([[0.005, 0.0], [0.006, 0.0005], [0.0, 0.005], [-0.02, 0.0]])
    ages = branch_ages(np.zeros(2), np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]]), mid,
                       np.array([10.0, 30.0, 7.0, 99.0]), 0.001, 0.01)
    assert ages[0] == 20.0 and ages[1] == 7.0 and np.isnan(ages[2])  # the last spring is beyond 10 mm


def test_a_3d_runs_branch_ages_are_those_of_its_top_layer(tmp_path):
    """The crack network of a 3D run is its top layer's, and so are its branches' ages: failure
    steps of the springs below it change nothing (before, every spring projected on the plan
    did: the late T share of this plate changed from 0.5 to NaN)."""
    from dlsm.analysis.measure.run_metrics import network_metrics, run_bonds
    from dlsm.analysis.measure.top_layer import top_layer
    from dlsm.dataset import load_run

    from ..runs import MOULD, THREE_D, run

    ds = load_run(run(tmp_path / "plate.nc", seed=1, **THREE_D, **MOULD,
                      **{"geometry.length": 0.06, "geometry.width": 0.06}))
    top = top_layer(ds.x0.values, run_bonds(ds), ds.bond_broken.values.astype(bool), float(ds.attrs["spacing"]))
    below = np.setdiff1d(np.arange(ds.sizes["bond"]), top.bond_index)
    steps = ds.spring_fail_step.values.copy()
    assert (steps[below] >= 0).any() and (steps[top.bond_index] >= 0).any()
    steps[below] = np.where(steps[below] >= 0, 10**9, -1)
    moved = ds.assign(spring_fail_step=(("bond",), steps))
    a, b = network_metrics(ds), network_metrics(moved)
    seq = [k for k in a if k.startswith("seq_")]
    assert a["seq_n_T"] > 0
    assert all(a[k] == b[k] or (np.isnan(a[k]) and np.isnan(b[k])) for k in seq)
