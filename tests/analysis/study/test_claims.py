"""Claims C1-C7: each decided by its stated rule, on small real runs and crafted datasets."""
from __future__ import annotations

import csv

import numpy as np
import pytest

from dlsm.analysis.study.claims import C3_METRICS, C6_METRICS, evaluate_claims, write_claims_csv
from dlsm.dataset import load_run

from ..runs import SEEDS, crafted, metrics_of

CLAIM_KEYS = {"claim", "statement", "figure", "holds", "measured", "n_runs"}


def test_claim_rows_have_all_claims_and_keys(claims):
    assert [c["claim"] for c in claims] == [f"C{k}" for k in range(1, 8)]
    for c in claims:
        assert CLAIM_KEYS <= set(c)
        assert c["holds"] in (True, False, None)
        assert c["measured"] and c["statement"] and "Rule:" in c["statement"]
        assert c["figure"] in ("", "fig03", "fig09", "fig10", "fig11")


def test_claims_without_data_are_undecided():
    rows = evaluate_claims(None, None, None, None)
    assert [r["holds"] for r in rows] == [None] * 7
    assert all(r["measured"].startswith("no data") for r in rows)


def test_c1_free_runs_hold_restrained_runs_do_not(data, claims):
    assert claims[0]["holds"] is True and claims[0]["n_runs"] == len(SEEDS)
    cracked = [p for p in data.bar.values() if load_run(p).bond_broken.values.any()]
    assert cracked, "the demo bar is expected to crack"
    row = evaluate_claims(None, None, None, None, free_runs=cracked[:1])[0]
    assert row["holds"] is False and row["n_broken_total"] > 0


def test_c2_follows_rule():
    intact = crafted("random_ratio", [0.0, 0.1], 3, graph_n_broken_bonds=[[0, 0, 0], [5, 6, 7]])
    broken = crafted("random_ratio", [0.0, 0.1], 3, graph_n_broken_bonds=[[0, 4, 0], [5, 6, 7]])
    assert evaluate_claims(None, intact, None, None)[1]["holds"] is True
    assert evaluate_claims(None, broken, None, None)[1]["holds"] is False
    no_zero = crafted("random_ratio", [0.1, 0.3], 3, graph_n_broken_bonds=np.zeros(6))
    assert evaluate_claims(None, no_zero, None, None)[1]["holds"] is None


def test_c3_metrics_are_the_crack_networks_and_named_in_the_rule():
    assert C3_METRICS == {"count": "net_n_segments", "length": "net_total_length_m"}
    statement = evaluate_claims(None, None, None, None)[2]["statement"]
    assert "net_n_segments" in statement and "net_total_length_m / net_n_segments" in statement
    assert "graph_" not in statement


def test_c3_rising_counts_hold_falling_do_not():
    r = [0.0, 0.05, 0.1, 0.3, 0.5]
    rise = np.array([[0, 0, 0], [1, 2, 1], [2, 3, 3], [5, 6, 5], [8, 9, 10]])
    total = 0.1 * np.ones_like(rise, dtype=float)  # the same total length in more segments: smaller cracks
    up = crafted("random_ratio", r, 3, net_n_segments=rise, net_total_length_m=total)
    down = crafted("random_ratio", r, 3, net_n_segments=rise[::-1], net_total_length_m=total)
    row_up, row_down = evaluate_claims(None, up, None, None)[2], evaluate_claims(None, down, None, None)[2]
    assert row_up["holds"] is True and row_up["rho_cracks"] > 0 and row_up["p_cracks"] < 0.05
    assert row_up["rho_crack_length"] < 0 and row_up["n_runs"] == 12  # r = 0 excluded
    assert "net_n_segments vs r" in row_up["measured"] and "mean crack-segment length" in row_up["measured"]
    assert row_down["holds"] is False
    # More segments, each longer (total length grows faster than the count): not smaller cracks.
    bigger = crafted("random_ratio", r, 3, net_n_segments=rise, net_total_length_m=0.01 * rise * (1.0 + rise))
    assert evaluate_claims(None, bigger, None, None)[2]["holds"] is False


def test_c3_ignores_the_damage_fragments():
    """Rising damage fragments (graph_n_cracks) with a constant crack count do not make C3 hold."""
    r = [0.05, 0.1, 0.3, 0.5]
    rise = np.array([[1, 2, 1], [2, 3, 3], [5, 6, 5], [8, 9, 10]])
    flat = crafted("random_ratio", r, 3, graph_n_cracks=rise, crack_length_mean_m=1.0 / rise,
                   net_n_segments=np.full(rise.shape, 4.0), net_total_length_m=np.full(rise.shape, 0.1))
    row = evaluate_claims(None, flat, None, None)[2]
    assert row["holds"] is None and row["measured"].startswith("no data")  # a constant crack count
    old = crafted("random_ratio", r, 3, graph_n_cracks=rise, crack_length_mean_m=1.0 / rise)
    assert evaluate_claims(None, old, None, None)[2]["holds"] is None  # no crack network: undecided


def test_c4_follows_rule():
    off_end = crafted("random_ratio", [0.1, 0.3], 3, first_crack_offset_from_middle=[[0.6, 0.7, np.nan], [0.5, 0.8, 0.65]])
    middle = crafted("random_ratio", [0.1, 0.3], 3, first_crack_offset_from_middle=[[0.01, 0.05, 0.0], [0.02, 0.3, 0.1]])
    row = evaluate_claims(None, off_end, None, None)[3]
    assert row["holds"] is True and row["n_runs"] == 5 and row["offset_ci_low"] > 0.1
    assert evaluate_claims(None, middle, None, None)[3]["holds"] is False


def test_c5_follows_rule(data):
    near = [[0.05, 0.1, 0.2, 0.6]]
    right = crafted("case", [0], 4, first_crack_corner_distance=near, raster_junction_min_angle_mean_deg=[[88, 92, 85, 95]],
                     raster_frac_right_angle_junctions=[[0.8, 0.9, 0.7, 1.0]])
    y_shaped = right.copy(data={**{k: v.values for k, v in right.data_vars.items()},
                                "raster_junction_min_angle_mean_deg": np.full((1, 4), 118.0)})
    assert evaluate_claims(None, None, right, None)[4]["holds"] is True
    assert evaluate_claims(None, None, y_shaped, None)[4]["holds"] is False
    far = right.copy(data={**{k: v.values for k, v in right.data_vars.items()},
                           "first_crack_corner_distance": np.array([[0.05, 0.5, 0.6, 0.7]])})
    assert evaluate_claims(None, None, far, None)[4]["holds"] is False


def test_c5_corner_distance_from_run_files(data, claims):
    ds = data.datasets["plate"]
    expected = []
    for p, x, y in zip(ds.run_path.values.ravel(), ds.first_crack_x_m.values.ravel(), ds.first_crack_y_m.values.ravel()):
        lx, ly = (float(load_run(p).attrs[k]) for k in ("domain_length", "domain_width"))
        dist = min(np.hypot(x - cx, y - cy) for cx in (0, lx) for cy in (0, ly)) / (0.5 * np.hypot(lx, ly))
        expected.append(np.isfinite(dist) and dist < 0.25)
    assert claims[4]["corner_share"] == pytest.approx(np.mean(expected))


def test_c6_follows_rule():
    assert C6_METRICS == {"density": "net_density_per_m", "count": "net_n_segments"}
    d = [0.006, 0.003, 0.002, 0.001]
    dens = np.array([[1, 2, 1], [3, 4, 3], [6, 5, 6], [9, 10, 9]], dtype=float)
    finer = crafted("spacing", d, 3, net_density_per_m=dens, net_n_segments=dens)
    coarser = crafted("spacing", d, 3, net_density_per_m=dens[::-1], net_n_segments=dens[::-1])
    row = evaluate_claims(None, None, None, finer)[5]
    assert row["holds"] is True and row["rho_density"] < 0 and row["p_density"] < 0.05
    assert "net_density_per_m" in row["statement"] and "net_density_per_m vs spacing" in row["measured"]
    assert evaluate_claims(None, None, None, coarser)[5]["holds"] is False
    # Damage that grows as d shrinks (graph_crack_density_per_m ~ 1/d) with a crack density that does
    # not: C6 does not hold.
    damage = crafted("spacing", d, 3, graph_crack_density_per_m=dens, graph_n_cracks=dens,
                     net_density_per_m=dens[::-1], net_n_segments=dens[::-1])
    assert evaluate_claims(None, None, None, damage)[5]["holds"] is False


def test_c7_spring_failure_before_air_entry_does_not_hold(data):
    path = next(p for p in data.bar.values() if load_run(p).bond_broken.values.any())
    ds = load_run(path)
    spring = ds.spring_fail_step.values
    ordered = np.where(spring >= 0, spring, ds.water_fail_step.values)  # every air entry at or before its spring
    early = ordered.copy()
    early[np.flatnonzero(spring >= 0)[0]] = spring[spring >= 0][0] + 1  # one spring breaks before air entry
    good = crafted("case", [0], 1, **{k: [[v]] for k, v in metrics_of(path, ordered).items()})
    bad = crafted("case", [0], 1, **{k: [[v]] for k, v in metrics_of(path, early).items()})
    assert evaluate_claims(None, None, None, None, all_datasets=[good])[6]["holds"] is True
    row = evaluate_claims(None, None, None, None, all_datasets=[good, bad])[6]
    assert row["holds"] is False and row["n_runs_violating"] == 1
    assert evaluate_claims(None, None, bad, None)[6]["holds"] is False


def test_write_claims_csv(claims, tmp_path):
    path = write_claims_csv(claims, tmp_path / "sub" / "claims.csv")
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["claim"] for r in rows] == [c["claim"] for c in claims]
    assert list(rows[0]) == ["claim", "holds", "figure", "measured"]
    assert {r["holds"] for r in rows} <= {"holds", "does not hold", "no data"}
    assert [r["measured"] for r in rows] == [c["measured"] for c in claims]
