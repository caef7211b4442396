"""Claims C1-C9: each decided by its stated rule, on small real runs and crafted datasets."""
from __future__ import annotations

import csv

from pathlib import Path

import numpy as np
import xarray as xr
import pytest

from scipy import stats

from dlsm.analysis.study.claims import (CLAIMS, CSV_COLUMNS, DEFAULTS, KINDS, check_claim_settings, corner_area_share,
                                        evaluate_claims, write_claims_csv)
from dlsm.dataset import load_run
from dlsm.errors import SceneError

from ..runs import SEEDS, crafted, metrics_of

#: The claims the registry defines (a new claim module adds itself here, no list to edit).
CLAIM_IDS = [c.id for c in CLAIMS]
CLAIM_KEYS = {"claim", "kind", "statement", "figure", "holds", "test", "null", "n", "effect", "estimate", "ci_low",
              "ci_high", "p_value", "measured", "n_runs"}


def test_claim_rows_have_all_claims_and_keys(claims):
    assert [c["claim"] for c in claims] == CLAIM_IDS
    for c in claims:
        assert CLAIM_KEYS <= set(c)
        assert c["holds"] in (True, False, None)
        assert c["kind"] in KINDS
        assert c["measured"] and c["statement"]
        assert "Rule" in c["statement"] or "Not testable here" in c["statement"]
        assert c["figure"] in ("", "fig03", "fig09", "fig10", "fig11", "convergence", "experiments")
    kinds = {c["claim"]: c["kind"] for c in claims}
    assert kinds["C1"] == kinds["C7"] == "consistency check" and kinds["C6"] == "not testable here"


def test_claims_without_data_are_undecided():
    rows = evaluate_claims(None, None, None, None)
    assert [r["holds"] for r in rows] == [None] * len(CLAIMS)
    assert [r["claim"] for r in rows] == CLAIM_IDS
    assert all(r["measured"].startswith("no data") for r in rows if r["kind"] != "not testable here")


def test_every_rule_is_pre_registered_and_cannot_change_quietly():
    """Each claim's rule matches the fingerprint registered with its date, and CHANGELOG.md has a
    line naming the claim and that date; a changed rule (here: another threshold) changes the
    fingerprint, so this test fails until the rule is registered anew."""
    import dataclasses
    import re as _re

    from dlsm.analysis.study.claims import CLAIMS
    from dlsm.analysis.study.claims.claim import rule_hash

    changelog = (Path(__file__).resolve().parents[3] / "CHANGELOG.md").read_text()
    for c in CLAIMS:
        assert _re.fullmatch(r"\d{4}-\d{2}-\d{2}", c.registered), c.id
        assert rule_hash(c) == c.rule_sha, (f"the rule of {c.id} changed: give it a new `registered` date and "
                                            f"rule_sha = {rule_hash(c)!r}, and a CHANGELOG line naming it")
        assert any(_re.search(rf"\b{c.id}\b", line) and c.registered in line for line in changelog.splitlines()), c.id
    c4 = next(c for c in CLAIMS if c.id == "C4")
    moved = dataclasses.replace(c4, settings={"c4_margin": dataclasses.replace(c4.settings["c4_margin"], default=0.1)})
    assert rule_hash(moved) != c4.rule_sha
    rows = evaluate_claims(None, None, None, None)
    assert [r["registered"] for r in rows] == [c.registered for c in CLAIMS]


def test_the_registry_holds_one_object_per_claim_with_its_settings():
    """Every claim module gives one Claim; the settings of claims: are the union of what the
    rules read, each with a default that passes its own range check."""
    from dlsm.analysis.study.claims import CLAIMS, SETTINGS

    assert len({c.id for c in CLAIMS}) == len(CLAIMS)
    assert CLAIM_IDS == [f"C{k}" for k in range(1, len(CLAIMS) + 1)]  # numbered in order, none missing
    assert set(SETTINGS) == {"alpha"} | {k for c in CLAIMS for k in c.settings}
    assert check_claim_settings({}) == DEFAULTS
    for c in CLAIMS:
        assert c.kind in KINDS
        assert "Rule" in c.statement(DEFAULTS) or c.kind == "not testable here"


def test_c1_free_runs_hold_restrained_runs_do_not(data, claims):
    assert claims[0]["holds"] is True and claims[0]["n_runs"] == len(SEEDS)
    cracked = [p for p in data.bar.values() if load_run(p).bond_broken.values.any()]
    assert cracked, "the demo bar is expected to crack"
    row = evaluate_claims(None, None, None, None, free_runs=cracked[:1])[0]
    assert row["holds"] is False and row["n_broken_total"] > 0


def test_c2_follows_rule():
    intact = crafted("random_ratio", [0.0, 0.1], 3, graph_n_broken_bonds=[[0, 0, 0], [5, 6, 7]], n_broken_final=[[0, 0, 0], [5, 6, 7]])
    broken = crafted("random_ratio", [0.0, 0.1], 3, graph_n_broken_bonds=[[0, 4, 0], [5, 6, 7]], n_broken_final=[[0, 4, 0], [5, 6, 7]])
    assert evaluate_claims(None, intact, None, None)[1]["holds"] is True
    row = evaluate_claims(None, broken, None, None)[1]
    # one of the bar's three r = 0 runs cracks: the scene (the unit of the estimate) cracks
    assert row["holds"] is False and row["n_control_runs_cracked"] == 1 and row["estimate"] == 1.0
    no_zero = crafted("random_ratio", [0.1, 0.3], 3, graph_n_broken_bonds=np.zeros(6), n_broken_final=np.zeros(6))
    assert evaluate_claims(None, no_zero, None, None)[1]["holds"] is None


def test_c2_counts_springs_broken_below_a_3d_plates_top_layer():
    """The bond graph of a 3D run is its top layer; a control that cracks only below it still
    cracks (n_broken_final counts every spring of the body)."""
    bar = crafted("random_ratio", [0.0, 0.1], 3, graph_n_broken_bonds=[[0, 0, 0], [5, 6, 7]], n_broken_final=[[0, 0, 0], [5, 6, 7]])
    plate = crafted("case", [0], 2, net_n_segments=[[30, 40]])
    below = crafted("case", [0], 2, graph_n_broken_bonds=[[0, 0]], n_broken_final=[[0, 5]], net_n_segments=[[0, 0]])
    row = evaluate_claims(None, bar, plate, None, controls={"fig10": below})[1]
    assert row["holds"] is False and row["n_control_runs_cracked"] == 1


def test_c2_is_decided_per_scene_with_the_plate_controls():
    """An intact bar does not save C2 when a plate's r = 0 control cracks; each scene is named."""
    bar = crafted("random_ratio", [0.0, 0.1], 3, graph_n_broken_bonds=[[0, 0, 0], [5, 6, 7]], n_broken_final=[[0, 0, 0], [5, 6, 7]])
    plate = crafted("case", [0], 2, net_n_segments=[[30, 40]])
    plate_r0 = crafted("case", [0], 2, graph_n_broken_bonds=[[0, 0]], n_broken_final=[[0, 0]], net_n_segments=[[0, 0]])
    sizes = crafted("spacing", [0.002, 0.001], 2, net_n_segments=[[10, 12], [20, 22]])
    sizes_r0 = crafted("spacing", [0.002, 0.001], 2, graph_n_broken_bonds=[[0, 0], [0, 3]], n_broken_final=[[0, 0], [0, 3]],
                       net_n_segments=[[0, 0], [0, 1]])
    ok = evaluate_claims(None, bar, plate, sizes, controls={"fig10": plate_r0})[1]
    assert ok["holds"] is True and ok["n_scenes"] == 2 and ok["n"] == 2 and ok["n_runs"] == 5
    assert "3D plate" in ok["measured"] and "against 35 at r = 10 %" in ok["measured"]
    row = evaluate_claims(None, bar, plate, sizes, controls={"fig10": plate_r0, "fig11": sizes_r0})[1]
    assert row["holds"] is False and row["n_scenes"] == 4 and row["n"] == 4 and row["n_runs"] == 9
    assert "2D plate d = 1 mm: r = 0 runs with a broken spring 1 of 2" in row["measured"]


def test_c3_metrics_are_the_crack_networks_and_named_in_the_rule():
    assert (DEFAULTS["c3_count"], DEFAULTS["c3_length"]) == ("net_n_segments", "net_total_length_m")
    statement = evaluate_claims(None, None, None, None)[2]["statement"]
    assert "net_n_segments" in statement and "net_total_length_m / net_n_segments" in statement
    assert "graph_" not in statement and "paired" in statement


def test_c3_rising_counts_hold_falling_do_not():
    r = [0.0, 0.05, 0.1, 0.3, 0.5]
    rise = np.array([[0, 0, 0], [1, 2, 1], [2, 3, 3], [5, 6, 5], [8, 9, 10]])
    total = 0.1 * np.ones_like(rise, dtype=float)  # the same total length in more segments: smaller cracks
    up = crafted("random_ratio", r, 3, net_n_segments=rise, net_total_length_m=total)
    down = crafted("random_ratio", r, 3, net_n_segments=rise[::-1], net_total_length_m=total)
    row_up, row_down = evaluate_claims(None, up, None, None)[2], evaluate_claims(None, down, None, None)[2]
    assert row_up["holds"] is True and row_up["rho_cracks"] > 0 and row_up["p_cracks"] < 0.05
    assert row_up["rho_crack_length"] < 0 and row_up["n_runs"] == 12  # r = 0 excluded
    assert row_up["n"] == 3  # seeds, the independent units (the same seeds at every r)
    assert "net_n_segments vs r: Page L" in row_up["measured"] and "mean crack-segment length" in row_up["measured"]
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
    assert row["holds"] is None and row["undecided"]  # a constant crack count: no trend to test
    assert row["measured"].startswith("undecided") and "a constant count" in row["measured"]
    old = crafted("random_ratio", r, 3, graph_n_cracks=rise, crack_length_mean_m=1.0 / rise)
    assert evaluate_claims(None, old, None, None)[2]["holds"] is None  # no crack network: undecided


def test_c4_follows_rule():
    """Against uniform initiation (mean offset 0.5) less the margin (0.35): first cracks off towards
    the ends hold; first cracks at the middle do not; an interval across the bound is undecided."""
    off_end = crafted("random_ratio", [0.1, 0.3], 3, first_crack_offset_from_middle=[[0.6, 0.7, np.nan], [0.5, 0.8, 0.65]])
    middle = crafted("random_ratio", [0.1, 0.3], 3, first_crack_offset_from_middle=[[0.01, 0.05, 0.0], [0.02, 0.3, 0.1]])
    row = evaluate_claims(None, off_end, None, None)[3]
    assert row["holds"] is True and row["n_runs"] == 5 and row["n"] == 3  # one mean per seed
    assert row["offset_mean"] == pytest.approx(np.mean([0.55, 0.75, 0.65])) and row["p_value"] < 0.05
    assert "against 0.35" in row["test"]
    assert evaluate_claims(None, middle, None, None)[3]["holds"] is False
    spread = crafted("random_ratio", [0.1, 0.3], 3, first_crack_offset_from_middle=[[0.1, 0.6, 0.3], [0.2, 0.7, 0.5]])
    row = evaluate_claims(None, spread, None, None)[3]
    assert row["holds"] is None and row["undecided"] and row["measured"].startswith("undecided")


def _plates(t, y, near=(0.05, 0.1, 0.2, 0.6)):
    return crafted("case", [0], 4, first_crack_corner_distance=[list(near)], net_n_T=[t], net_n_Y=[y],
                   net_n_X=[[0, 1, 0, 0]])


def test_c5_follows_rule():
    """Three of four first cracks near a corner (p0 = pi/32) and, per plate, more T junctions than
    random branch directions give (5/12): holds; a T share of 0.3 is below that null: does not hold;
    first cracks where random initiation puts them are undecided (with four plates no count of
    corner starts can show a share below p0 = 0.098: 0 of 4 has p = 0.66)."""
    right = _plates([98, 99, 97, 100], [2, 1, 2, 1])
    row = evaluate_claims(None, None, right, None)[4]
    assert row["holds"] is True and row["corner_area_share"] == pytest.approx(np.pi / 32)
    assert row["p_corner"] == pytest.approx(stats.binomtest(3, 4, np.pi / 32, alternative="greater").pvalue)
    assert row["t_share"] == pytest.approx(np.mean([98 / 100, 99 / 100, 97 / 99, 100 / 101]))
    assert "detected with 80 % power" in row["measured"]
    assert evaluate_claims(None, None, _plates([3, 4, 2, 3], [7, 6, 8, 7]), None)[4]["holds"] is False
    far = _plates([98, 99, 97, 100], [2, 1, 2, 1], near=(0.05, 0.5, 0.6, 0.7))
    row = evaluate_claims(None, None, far, None)[4]
    assert row["holds"] is None and row["undecided"] and row["effect"] == "share of first cracks near a corner"


def test_corner_area_share_is_the_uniform_chance_of_starting_near_a_corner():
    """Against counting grid points of the plan within the radius of a corner (independent of the
    quarter-disc formula), on a square and an oblong plan."""
    for lx, ly, c in ((0.3, 0.3, 0.25), (0.4, 0.25, 0.2)):
        x, y = np.meshgrid((np.arange(2000) + 0.5) * lx / 2000, (np.arange(2000) + 0.5) * ly / 2000)
        dist = np.min([np.hypot(x - cx, y - cy) for cx in (0, lx) for cy in (0, ly)], axis=0)
        counted = np.mean(dist < c * 0.5 * np.hypot(lx, ly))
        assert corner_area_share(c, (lx, ly)) == pytest.approx(counted, rel=2e-3)
    with pytest.raises(ValueError, match="overlap"):
        corner_area_share(0.7, (0.4, 0.1))


def test_a_threshold_in_the_config_changes_the_verdict():
    """The claims: settings of the workflow config decide: the same data, a stricter threshold, the
    other verdict."""
    near = crafted("random_ratio", [0.1, 0.3], 3, first_crack_offset_from_middle=[[0.3, 0.35, 0.3], [0.3, 0.35, 0.3]])
    assert evaluate_claims(None, near, None, None)[3]["holds"] is None  # mean 0.32, straddling 0.35
    loose = evaluate_claims(None, near, None, None, settings={"c4_margin": 0.3})[3]
    assert loose["holds"] is True and "against 0.2" in loose["test"]
    strict = evaluate_claims(None, near, None, None, settings={"c4_margin": 0.05})[3]
    assert strict["holds"] is False  # well below 0.45: the first crack prefers the middle
    right = _plates([98, 99, 97, 100], [2, 1, 2, 1])
    assert evaluate_claims(None, None, right, None)[4]["holds"] is True
    assert evaluate_claims(None, None, right, None, settings={"c5_t_share": 0.995})[4]["holds"] is False


def test_claim_settings_are_checked():
    with pytest.raises(SceneError, match="did you mean 'c4_margin'"):
        check_claim_settings({"c4_margn": 0.2})
    with pytest.raises(SceneError, match="alpha = 1.5 is out of range: allowed 0 < alpha < 1"):
        check_claim_settings({"alpha": 1.5})
    with pytest.raises(SceneError, match="c3_count = 3 is invalid"):
        check_claim_settings({"c3_count": 3})
    assert check_claim_settings({"alpha": 0.01})["alpha"] == 0.01
    with pytest.raises(SceneError, match="t_null_patterns = 0.5 is invalid: allowed a whole number"):
        check_claim_settings({"t_null_patterns": 0.5})


def test_c5_corner_distance_from_run_files(data, claims):
    ds = data.datasets["plate"]
    expected = []
    for p, x, y in zip(ds.run_path.values.ravel(), ds.first_crack_x_m.values.ravel(), ds.first_crack_y_m.values.ravel()):
        lx, ly = (float(load_run(p).attrs[k]) for k in ("domain_length", "domain_width"))
        dist = min(np.hypot(x - cx, y - cy) for cx in (0, lx) for cy in (0, ly)) / (0.5 * np.hypot(lx, ly))
        if np.isfinite(dist):  # runs with a crack
            expected.append(dist < 0.25)
    assert claims[4]["corner_share"] == pytest.approx(np.mean(expected))


def test_c6_is_reported_as_not_testable_with_its_trend():
    assert (DEFAULTS["c6_density"], DEFAULTS["c6_count"]) == ("net_density_per_m", "net_n_segments")
    d = [0.006, 0.003, 0.002, 0.001]
    dens = np.array([[1, 2, 1], [3, 4, 3], [6, 5, 6], [9, 10, 9]], dtype=float)
    finer = crafted("spacing", d, 3, net_density_per_m=dens, net_n_segments=dens)
    coarser = crafted("spacing", d, 3, net_density_per_m=dens[::-1], net_n_segments=dens[::-1])
    row = evaluate_claims(None, None, None, finer)[5]
    assert row["holds"] is None and row["kind"] == "not testable here"
    assert row["trend_present"] == 1 and row["rho_density"] < 0 and row["p_density"] < 0.05
    assert "net_density_per_m" in row["statement"] and "net_density_per_m falling with spacing" in row["measured"]
    assert row["measured"].startswith("not testable here (") and "the trend is present" in row["measured"]
    assert evaluate_claims(None, None, None, coarser)[5]["trend_present"] == 0
    # Damage that grows as d shrinks (graph_*) with a crack density that does not: no trend.
    damage = crafted("spacing", d, 3, graph_crack_density_per_m=dens, graph_n_cracks=dens,
                     net_density_per_m=dens[::-1], net_n_segments=dens[::-1])
    assert evaluate_claims(None, None, None, damage)[5]["trend_present"] == 0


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
    # Out of scope (air entry drawn from a retention curve, or off): counted in the text, not decided.
    drawn = bad.assign(paper_air_entry=(bad.graph_n_broken_bonds.dims, [[0.0]]))
    row = evaluate_claims(None, None, None, None, all_datasets=[good, drawn])[6]
    assert row["holds"] is True and row["n_runs_outside_scope"] == 1 and row["n_runs_violating_outside_scope"] == 1
    assert "1 with a spring broken while its water bond was intact" in row["measured"]
    assert evaluate_claims(None, None, None, None, all_datasets=[drawn])[6]["holds"] is None


def test_paper_air_entry_is_c7_scope():
    from dlsm.analysis.measure.run_metrics import paper_air_entry

    paper = {"scene.heterogeneity.air_entry": "two_valued", "scene.material.air_entry_stress": 5.07e3,
             "scene.material.E": 9.55e4}
    assert paper_air_entry(paper) == 1.0
    assert paper_air_entry({**paper, "scene.heterogeneity.air_entry": "van_genuchten"}) == 0.0
    assert paper_air_entry({**paper, "scene.material.air_entry_stress": 1e12}) == 0.0  # air entry off
    assert np.isnan(paper_air_entry({}))


def test_write_claims_csv(claims, tmp_path):
    path = write_claims_csv(claims, tmp_path / "sub" / "claims.csv")
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["claim"] for r in rows] == [c["claim"] for c in claims]
    assert tuple(rows[0]) == CSV_COLUMNS
    assert {r["holds"] for r in rows} <= {"holds", "does not hold", "undecided", "no data", "not testable here"}
    assert rows[5]["holds"] == "not testable here" and rows[0]["kind"] == "consistency check"
    assert [r["measured"] for r in rows] == [c["measured"] for c in claims]


def test_the_docs_list_every_claim_setting_with_its_default():
    from pathlib import Path

    text = (Path(__file__).resolve().parents[3] / "docs" / "claims.md").read_text()
    for key, value in DEFAULTS.items():
        shown = f"`{value}`" if isinstance(value, str) else f"{value:.2f}" if key == "c2_control_ratio" else f"{value:g}"
        assert f"| `{key}` | {shown} |" in text, key


def _series(exponent, spread, seeds=6, thicknesses=(0.004, 0.012), seed=3):
    """Plates whose mean cell area per run is 1e-3 (h / 4 mm)^exponent times a log-normal scatter,
    with their spacings (four layers each)."""
    rng = np.random.default_rng(seed)
    out = []
    for h in thicknesses:
        areas = 1e-3 * (h / 0.004) ** exponent * np.exp(spread * rng.standard_normal(seeds))
        out.append((h, crafted("case", [0], seeds, net_mean_cell_area_m2=[areas]), h / 4, None))
    return out


def test_area_exponent_takes_seeds_as_the_unit():
    """The mean over seeds of each seed's least-squares slope of ln(area) on ln(h), with the t
    interval over seeds (not over runs: a seed repeats at every thickness)."""
    from dlsm.analysis.study.thickness import area_exponent

    rng = np.random.default_rng(1)
    hs, seeds = np.array([0.004, 0.008, 0.012]), 5
    a = 2e-3 * hs[:, None] ** 1.5 * np.exp(0.1 * rng.standard_normal((hs.size, seeds)))  # (thickness, seed)
    a[2, 4] = np.nan  # seed 5 has no cell at 12 mm: its slope uses the two others
    fit = area_exponent({h: a[i] for i, h in enumerate(hs)})
    slopes = [stats.linregress(np.log(hs[np.isfinite(a[:, k])]), np.log(a[np.isfinite(a[:, k]), k])).slope
              for k in range(seeds)]
    assert fit["slopes"] == pytest.approx(slopes) and fit["exponent"] == pytest.approx(np.mean(slopes))
    half = stats.t.ppf(0.975, seeds - 1) * np.std(slopes, ddof=1) / np.sqrt(seeds)
    assert (fit["ci_low"], fit["ci_high"]) == pytest.approx((np.mean(slopes) - half, np.mean(slopes) + half))
    assert fit["n"] == seeds and fit["n_runs"] == 14 and fit["ci_low"] < 1.5 < fit["ci_high"]
    assert np.isnan(area_exponent({0.004: a[0]})["exponent"])  # one thickness: no slope
    with pytest.raises(ValueError, match="aligned by seed"):
        area_exponent({0.004: a[0], 0.008: a[1, :3]})


def test_c9_is_undecided_where_the_plate_caps_the_exponent(tmp_path):
    """A plate only a few cells across cannot show a steep exponent: an interval that excludes 4/3
    but reaches the plate's largest exponent is undecided, and the row says so."""
    from dlsm.analysis.study.thickness import plate_bound_exponent

    fit = {"by_thickness": {0.004: (4, 1.71e-3), 0.016: (4, 3e-3)}}
    assert plate_bound_exponent(fit, 0.01) == pytest.approx(np.log(0.01 / 1.71e-3) / np.log(4.0))
    assert np.isnan(plate_bound_exponent({"by_thickness": {0.004: (4, 1e-3)}}, 0.01))

    def with_plan(series, side):
        run = tmp_path / f"run_{side}.nc"
        xr.Dataset(attrs={"domain_length": side, "domain_width": side}).to_netcdf(run)
        for _, ds, _, _ in series:
            ds["run_path"] = (("case", "seed"), np.full(ds["graph_n_broken_bonds"].shape, str(run)))
        return series

    # b = 0.9 +- 0.05 from cells of 1e-3 m^2 at 4 mm: a 40 x 40 mm plate (1.6e-3 m^2) caps the
    # exponent at about 0.43, which the interval reaches; a 1 m plate does not cap it.
    capped = c9(with_plan(_series(0.9, 0.05), 0.04))
    assert capped["holds"] is None and "largest exponent the plate can show" in capped["measured"]
    assert c9(with_plan(_series(0.9, 0.05), 1.0))["holds"] is False

def c9(series, **settings):
    return evaluate_claims(None, None, None, None, thickness_series=series, settings=settings)[8]


def test_c9_holds_for_the_published_exponent_and_not_for_area_proportional_to_h_squared():
    row = c9(_series(4 / 3, 0.05))
    assert row["claim"] == "C9" and row["holds"] is True and row["n"] == 6 and row["n_runs"] == 12
    assert row["ci_low"] < 4 / 3 < row["ci_high"]
    assert "differ in particle spacing" in row["measured"]
    assert c9(_series(2.0, 0.05))["holds"] is False
    assert c9(_series(1.0, 0.05))["holds"] is False  # area proportional to h is told apart too


def test_c9_is_undecided_when_the_interval_cannot_tell_the_exponents_apart():
    """An interval holding 4/3 and 1 (or 2) is undecided and says how many runs would separate them;
    the reference exponent in config decides which value the rule asks for."""
    row = c9(_series(4 / 3, 0.8, seeds=3))
    assert row["holds"] is None and row["undecided"] and row["measured"].startswith("undecided")
    assert "cannot tell apart (a centred interval would need about" in row["measured"]
    assert c9(_series(2.0, 0.05), c9_exponent=2.0)["holds"] is None  # 2 is an alternative of itself


def test_the_thickness_series_control_joins_c2():
    series = _series(4 / 3, 0.05)
    control = crafted("case", [0], 2, graph_n_broken_bonds=[[0, 2]], n_broken_final=[[0, 2]], net_n_segments=[[0, 1]])
    series[1] = series[1][:3] + (control,)
    row = evaluate_claims(None, None, None, None, thickness_series=series)[1]
    assert row["holds"] is False and "3D plate h = 12 mm, d = 3 mm: r = 0 runs with a broken spring 1 of 2" in row["measured"]


def test_c9_reference_exponent_is_the_one_on_record_in_config_experiments():
    """The default reference of C9 is the quoted exponent of config/experiments (a consistency
    check between the code's default and the documented source)."""
    import csv
    from pathlib import Path

    from dlsm.analysis.study.claims import DEFAULTS

    path = Path(__file__).parents[3] / "config" / "experiments" / "published_trends.csv"
    with path.open() as fh:
        rows = {r["id"]: r for r in csv.DictReader(fh)}
    assert float(rows["ma2019_cell_area"]["exponent"]) == pytest.approx(DEFAULTS["c9_exponent"], abs=1e-4)
    assert "claim C9" in rows["ma2019_cell_area"]["used_by"]


def test_replication_text_says_what_each_seed_set_decided():
    from dlsm.analysis.study.claims.table import replication_text

    row = {"holds": True, "kind": "claim", "measured": "x"}
    assert replication_text(row, {"holds": True, "estimate": 0.8, "n": 6}).startswith("replicates: holds")
    assert replication_text(row, {"holds": False, "n": 6}).startswith("does not replicate: does not hold")
    undecided = {"holds": None, "undecided": True, "kind": "claim", "measured": "undecided: ..."}
    assert replication_text(undecided, {"holds": None, "undecided": True, "n": 6}).startswith("undecided on both")
    assert replication_text(undecided, {"holds": True, "n": 6}).startswith("first undecided: holds")
    assert replication_text({"holds": None, "kind": "not testable here", "measured": "x"}, {"holds": None}) == ""
    assert replication_text({"holds": None, "kind": "claim", "measured": "no data: x"}, {"holds": True}) == ""


def test_a_row_that_does_not_hold_shows_the_p_of_the_test_that_failed_it():
    """C4's first cracks at the middle: the test the other way rejects, and its p is the row's."""
    near = crafted("random_ratio", [0.1, 0.3], 4, first_crack_offset_from_middle=[[0.05, 0.1, 0.08, 0.12]] * 2)
    row = evaluate_claims(None, near, None, None)[3]
    assert row["holds"] is False and row["p_value"] < 0.05
