"""The thickness series (C9) from a study swept in geometry.thickness, and further r = 0 controls
(scene_controls) joining C2."""
import numpy as np
import pytest

from dlsm.analysis.study.claims import evaluate_claims
from dlsm.analysis.study.thickness import series_points, thickness_series_points

from ..runs import crafted

H = [0.004, 0.008, 0.012, 0.016]
SCENE = {"geometry": {"model": "3d", "thickness": 0.004, "spacing": 0.002}}


def _series(b=4.0 / 3.0, n_seeds=3):
    rng = np.random.default_rng(0)
    area = np.array([[1e-3 * (h / 0.004) ** b * (1 + 0.02 * rng.standard_normal()) for _ in range(n_seeds)] for h in H])
    return crafted("thickness", H, n_seeds, net_mean_cell_area_m2=area)


def test_a_swept_study_gives_one_point_per_thickness():
    pts = series_points(_series(), SCENE)
    assert [h for h, _ in pts] == H
    assert all(ds.sizes["thickness"] == 1 and ds.sizes["seed"] == 3 for _, ds in pts)
    # a study of one thickness is one point at the scene's thickness
    assert series_points(None, SCENE) == [(0.004, None)]


def test_c9_recovers_the_exponent_of_a_swept_series():
    ds = _series(b=4.0 / 3.0)
    control = crafted("thickness", H, 1, graph_n_broken_bonds=np.zeros((4, 1)), n_broken_final=np.zeros((4, 1)))
    points = thickness_series_points([{"study": "t", "control": "t0"}], {"t": ds, "t0": control},
                                     {"t": SCENE, "t0": SCENE})
    assert [p[0] for p in points] == H and all(p[3] is not None for p in points)
    c9 = {r["claim"]: r for r in evaluate_claims(None, None, None, None, thickness_series=points)}["C9"]
    assert c9["estimate"] == pytest.approx(4.0 / 3.0, abs=0.05)
    assert c9["holds"] is True and c9["n"] == 3 and c9["n_runs"] == 12
    assert "differ in particle spacing" not in c9["measured"]  # one spacing: no confound
    c2 = {r["claim"]: r for r in evaluate_claims(None, None, None, None, thickness_series=points)}["C2"]
    assert c2["n"] == 4 and "h = 16 mm, d = 2 mm" in c2["measured"] and c2["holds"] is True


def test_scene_controls_join_c2():
    study = crafted("case", [0], 2, net_n_segments=[[5.0, 6.0]])
    cracked = crafted("case", [0], 2, graph_n_broken_bonds=[[0.0, 12.0]], n_broken_final=[[0.0, 12.0]])
    c2 = {r["claim"]: r for r in evaluate_claims(None, None, None, None,
                                                 scene_controls=[("3D plate h = 12 mm, d = 3 mm", study, cracked)])}["C2"]
    assert c2["holds"] is False and "3D plate h = 12 mm, d = 3 mm: r = 0 runs with a broken spring 1 of 2" in c2["measured"]
