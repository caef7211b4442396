"""Model only what a scene needs: a skipped law changes no bit, sparse output changes no bit of
the run, and the plan-view comparison reads the datasets right."""
import numpy as np
import pytest
import xarray as xr

from dlsm.studies.simplifications import plan_view_vs_3d, simplification_table, skipped_laws, sparse_output
from scenes import drying, elastic_2d


def strip():
    s = drying(elastic_2d(nx=30, ny=6, jitter=0.05), random_ratio=0.2, kappa=0.5, steps=800, relax_steps=100)
    s["restraint"] = {"base": {"region": "ends", "components": "x", "stiffness": 1e9, "strength": 1e9}}
    return s


def test_skipped_laws_change_no_bit():
    """An inert restraint on every particle and a never-reached tensile strength give the same
    bits as skipping those laws: skipping costs no accuracy."""
    rows = skipped_laws(strip(), repeats=1, elastic_steps=300)
    assert len(rows) == 4
    for r in rows:
        assert r["max_abs_difference"] == 0.0
        assert r["wall_time_s"] > 0


def test_sparse_output_changes_no_bit_of_the_run():
    rows = sparse_output(strip(), dense_samples=200, dense_frames=10)
    sparse, dense, f32 = rows
    assert sparse["max_abs_difference"] == 0.0  # sampling only reads the state
    assert sparse["file_mb"] < dense["file_mb"]
    assert 0 < f32["max_abs_difference"] < 1.2e-7  # float32 rounding, relative (2^-24 = 6e-8 per value)


def test_plan_view_comparison_and_table():
    seeds = [1, 2]
    d3 = xr.Dataset({"graph_n_cracks": (("case", "seed"), [[10.0, 12.0]]),
                     "wall_time_s": (("case", "seed"), [[60.0, 64.0]])}, coords={"case": [0], "seed": seeds})
    d2 = xr.Dataset({"graph_n_cracks": (("spacing", "seed"), [[30.0, 34.0], [15.0, 17.0]]),
                     "wall_time_s": (("spacing", "seed"), [[90.0, 90.0], [20.0, 24.0]])},
                    coords={"spacing": [0.001, 0.002], "seed": seeds})
    rows = {r["metric"]: r for r in plan_view_vs_3d(d3, d2, 0.002)}
    assert rows["graph_n_cracks"]["mean_3d"] == 11.0 and rows["graph_n_cracks"]["mean_2d"] == 16.0
    assert rows["graph_n_cracks"]["relative_difference"] == pytest.approx(5 / 11)
    assert rows["wall_time_s"]["relative_difference"] == pytest.approx(22 / 62 - 1)
    table = simplification_table(strip(), d3, d2, 0.002, repeats=1)
    assert {r["quantity"] for r in table} >= {"wall_time_s", "max_abs_difference", "file_mb", "graph_n_cracks"}
    assert all(np.isfinite(r["value"]) for r in table)
