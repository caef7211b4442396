"""Claims C10-C13 (the model against drying experiments) on crafted data whose verdicts are known,
and a threshold of the claims' settings that turns a verdict."""
import numpy as np
import pandas as pd
import pytest
import xarray as xr

from dlsm.analysis.study.claims import CLAIMS, CSV_COLUMNS, ClaimInputs, evaluate, evaluate_claims
from dlsm.analysis.measure.crack_history import TABLE_COLUMNS
from dlsm.analysis.measure.junction_null import random_branch_t_share
from dlsm.errors import SceneError

W = np.linspace(0.32, 0.22, 41)


def _table(curve, n_seeds=6, relax=3):
    """A drying-stages table: per seed `curve(w, seed)` for the CIF and the length, junctions saturating
    early, over a drying (w falling) and `relax` relaxation frames at w_final."""
    rows = []
    w = np.r_[W, np.full(relax, W[-1])]
    for seed in range(1, n_seeds + 1):
        cif = curve(w, seed)
        junctions = np.minimum(1.0, 2.0 * cif / max(cif[-1], 1e-12)) * 20
        for f, wf in enumerate(w):
            rows.append({"seed": seed, "frame": f, "step": 100 * f, "clock_step": 100 * f, "w": wf,
                         "in_drying": f < W.size, "n_broken": int(1000 * cif[f]), "cif": cif[f],
                         "n_junctions": junctions[f], "total_length_m": cif[f], "n_segments": junctions[f],
                         "density_per_m": cif[f], "w_first_crack": 0.30})
    return pd.DataFrame(rows, columns=list(TABLE_COLUMNS))


def sigmoid(w, seed):
    return 0.08 / (1 + np.exp((w - 0.26 - 0.001 * seed) / 0.004))


def fast_start(w, seed):
    """Cracks open fastest at their start and slow down: no slow initiation stage."""
    return np.sqrt(np.clip((0.30 - w) / 0.08, 0, None)) * 0.08 * (1 + 0.01 * seed)


def _junctions_dataset(t, y):
    t, y = np.asarray(t, float)[None, :], np.asarray(y, float)[None, :]
    n = t.shape[1]
    return xr.Dataset({"net_n_T": (("case", "seed"), t), "net_n_Y": (("case", "seed"), y),
                       "graph_n_broken_bonds": (("case", "seed"), np.full((1, n), 100.0))},
                      coords={"case": [0], "seed": np.arange(1, n + 1)})


def experiment_claims(settings=None, **kw):
    """The rows of C10-C14 (the claims against drying experiments) from the registry."""
    return [r for r in evaluate_claims(settings=settings, **kw) if r["claim"] in ("C10", "C11", "C12", "C13", "C14")]


def _rows(settings=None, **kw):
    return {r["claim"]: r for r in experiment_claims(settings, **kw)}


def test_three_stages_hold_for_sigmoids_and_not_without_a_slow_start():
    assert _rows(stages_table=_table(sigmoid))["C10"]["holds"] is True
    fast = _rows(stages_table=_table(fast_start))["C10"]
    assert fast["holds"] is False and fast["share_initial"] == 0.0
    assert fast["n"] == 6 and np.isfinite(fast["p_value"]) and "sign test" in fast["measured"]


def test_intersections_before_length_is_not_testable_here_but_its_rule_can_go_either_way():
    """C11 is labelled not testable here (the drying clock cannot order the two in this model); its
    rule is still computed: junctions settling first gives 'holds', length first 'does not hold'."""
    r = _rows(stages_table=_table(sigmoid))["C11"]
    assert r["kind"] == "not testable here" and r["holds"] is None and "not testable here" in r["measured"]
    assert r["rule_holds"] is True and r["estimate"] == 1.0 and r["n"] == 6
    swapped = _table(sigmoid)
    swapped[["n_junctions", "total_length_m"]] = swapped[["total_length_m", "n_junctions"]].to_numpy()
    r = _rows(stages_table=swapped)["C11"]
    assert r["rule_holds"] is False and r["estimate"] == 0.0


def test_c12_t_share_and_its_threshold_turns_the_verdict():
    """Against the random-branch null (5/12): a T share of 0.26 does not hold, of 0.74 holds; a
    threshold set in the config turns the verdict, and one the interval holds leaves it undecided."""
    stages = _junctions_dataset([30, 28, 33, 31, 29, 35], [10, 12, 9, 11, 13, 8])  # T share about 0.74
    assert _rows(stages=stages)["C12"]["holds"] is True
    assert _rows(stages=stages, settings={"c12_t_share": 0.9})["C12"]["holds"] is False
    undecided = _rows(stages=stages, settings={"c12_t_share": 0.74})["C12"]
    assert undecided["holds"] is None and undecided["measured"].startswith("undecided")
    straight = _junctions_dataset([98, 97, 99, 98, 96, 99], [2, 2, 1, 2, 3, 1])
    assert _rows(stages=straight)["C12"]["holds"] is True
    y_heavy = _junctions_dataset([10, 12, 9, 11, 13, 8], [30, 28, 33, 31, 29, 35])
    assert _rows(stages=y_heavy)["C12"]["holds"] is False


def test_c12_is_decided_against_the_measured_null_with_its_sampling_error():
    """T shares of about 0.75 over 6 runs: above the exact-angle 5/12 they hold; against a measured
    null of 0.88 (1,000 nodes) they do not hold; against 0.70 they are undecided when the null
    rests on 100 nodes and hold when it rests on 10,000 (its sampling error enters the test); a
    null that could not be measured leaves the claim undecided and says why."""
    stages = _junctions_dataset([30, 28, 33, 31, 29, 35], [10, 12, 9, 11, 13, 8])

    def c12(null):
        return _rows(stages=stages, t_nulls={"stages": null} if null else {})["C12"]

    def null(share, nodes):
        t = round(share * nodes)
        return {"share": share, "ci_low": share - 0.01, "ci_high": share + 0.01, "stars": nodes, "T": t,
                "Y": nodes - t, "branch_m": 0.018, "width_m": 0.0014}

    exact = c12(None)
    assert exact["holds"] is True and exact["t_null"] == pytest.approx(random_branch_t_share(150.0))
    assert c12(null(0.88, 1000))["holds"] is False
    few = c12(null(0.70, 100))
    assert few["holds"] is None and "the pipeline's T share for 100 stars" in few["measured"]
    assert c12(null(0.70, 10000))["holds"] is True
    lost = c12({"share": float("nan"), "ci_low": float("nan"), "ci_high": float("nan"), "stars": 0, "T": 0,
                "Y": 0, "why": "no run file on disk"})
    assert lost["holds"] is None and "could not be measured" in lost["measured"] and "no run file" in lost["measured"]


def test_a_stage_fraction_sets_the_stage_bounds_of_the_logistic():
    """The logistic of `sigmoid` reaches a fraction f of its final value at
    w = w_c + 0.004 ln((1 - f) / f), with w_c = 0.26 + 0.001 seed (mean 0.2635 over seeds 1-6):
    the bounds the row reports (to 3 digits) for f = 0.1 (the default) and f = 0.3."""
    for settings, f in ((None, 0.1), ({"c10_fraction": 0.3}, 0.3)):
        measured = _rows(stages_table=_table(sigmoid), settings=settings)["C10"]["measured"]
        lo, hi = (0.2635 + 0.004 * np.log((1 - g) / g) for g in (f, 1 - f))
        assert f"{f:g} of the final value at w mean {lo:.3g} " in measured
        assert f"; {1 - f:g} at w mean {hi:.3g} " in measured


def test_c13_is_not_testable_and_every_row_has_the_csv_fields():
    rows = experiment_claims()
    assert [r["claim"] for r in rows] == ["C10", "C11", "C12", "C13", "C14"]
    assert rows[3]["kind"] == "not testable here" and "no crack counts" in rows[3]["measured"]
    assert all(r["holds"] is None for r in rows[:3])  # no data
    for r in rows:
        assert set(CSV_COLUMNS) - {"holds"} <= set(r)


def test_bad_settings_are_refused():
    with pytest.raises(SceneError, match="c10_metric = 'nope'"):
        experiment_claims({"c10_metric": "nope"})
    with pytest.raises(SceneError, match="c10_fraction"):
        experiment_claims({"c10_fraction": 0.6})


def test_c12_when_every_run_is_all_t():
    """No spread, so no t test: undecided, and the row says why (the rule asks for a test)."""
    all_t = _junctions_dataset([10, 12, 9, 11], [0, 0, 0, 0])
    r = _rows(stages=all_t)["C12"]
    assert r["holds"] is None and r["undecided"] and "no spread" in r["measured"]


def test_c10_with_few_runs_is_undecided():
    r = _rows(stages_table=_table(sigmoid, n_seeds=3))["C10"]
    assert r["holds"] is None and r["undecided"] and r["measured"].startswith("undecided: 3 cracked runs")


def _stems_dataset(shares):
    ds = _junctions_dataset([10] * len(shares), [5] * len(shares))
    n = len(shares)
    for name, v in (("seq_stem_youngest_share", shares), ("seq_n_T", [10] * n),
                    ("seq_T_share_early", [0.6] * n), ("seq_T_share_late", [0.7] * n)):
        ds[name] = (("case", "seed"), np.asarray(v, float)[None, :])
    return ds


def test_sequential_division_holds_above_a_half_and_fails_below_a_third():
    """C14 against no order of formation, runs as the unit: above 1/2 (the straight pair one crack
    of one age) it holds, below 1/3 (three exchangeable ages) it does not, between them (here 0.41,
    above a third but not a half) it is undecided."""
    assert _rows(stages=_stems_dataset([0.7, 0.8, 0.65, 0.75, 0.72]))["C14"]["holds"] is True
    between = _rows(stages=_stems_dataset([0.40, 0.42, 0.41, 0.43, 0.39]))["C14"]
    assert between["holds"] is None and "above the upper p = " in between["measured"]
    assert "upper 0.5 (exact branches), lower 0.333 (exact branches)" in between["measured"]
    near_null = _rows(stages=_stems_dataset([0.3, 0.4, 0.35, 0.28, 0.36]))["C14"]
    assert near_null["holds"] is None and near_null["n"] == 5  # its interval holds 1/3: undecided
    assert "T share of early junctions 0.6, of late 0.7" in near_null["measured"]
    below = _rows(stages=_stems_dataset([0.1, 0.2, 0.15, 0.12, 0.18]))["C14"]
    assert below["holds"] is False  # the test the other way rejects
    assert _rows()["C14"]["holds"] is None


def test_sequential_division_is_decided_against_the_bounds_the_pipeline_measures():
    """Per-run shares of about 0.41: between the exact bounds (undecided), but above a measured
    upper bound of 0.30 when it rests on 5,000 aged nodes (holds) and not when it rests on 20 (the
    bound's sampling error enters the test); below a measured lower bound of 0.55 (does not hold);
    a bound that could not be measured leaves the claim undecided and says why."""
    stages = _stems_dataset([0.40, 0.42, 0.41, 0.43, 0.39])

    def aged(share, nodes, why=""):
        k = round(share * nodes) if nodes else 0
        return {"share": 0.6, "ci_low": 0.59, "ci_high": 0.61, "T": 600, "Y": 400, "branch_m": 0.018, "width_m": 0.0014,  # C12
                "stem_share": share, "stem_ci_low": share - 0.01, "stem_ci_high": share + 0.01, "stem_T": nodes,
                "stem_youngest": k, "stars": nodes, "why": why}

    def c14(lower, upper):
        return _rows(stages=stages, t_nulls={"stages": lower, "stages_straight_pair": upper})["C14"]

    held = c14(aged(0.2, 5000), aged(0.30, 5000))
    assert held["holds"] is True and "upper 0.3 [0.29, 0.31] (5000 aged T nodes of 5000 stars)" in held["measured"]
    assert c14(aged(0.2, 20), aged(0.30, 20))["holds"] is None
    assert c14(aged(0.55, 5000), aged(0.7, 5000))["holds"] is False
    lost = c14(aged(float("nan"), 0, "no run file on disk"), aged(0.5, 5000))
    assert lost["holds"] is None and "the null could not be measured" in lost["measured"]
    assert "not measurable (no run file on disk)" in lost["measured"]


def test_c14s_measured_bounds_travel_with_its_row():
    """The drying-process section decides C14 per ingredient against the bounds of the claims
    table's row (bounds_from_row): the same bounds give the same verdict and text; a row decided
    against the exact bounds passes none on."""
    from dlsm.analysis.study.claims.c14_sequential_division import bounds_from_row

    stages = _stems_dataset([0.40, 0.42, 0.41, 0.43, 0.39])
    measured = {key: {"share": 0.6, "ci_low": 0.59, "ci_high": 0.61, "T": 600, "Y": 400, "branch_m": 0.018,
                      "width_m": 0.0014, "stem_share": share, "stem_ci_low": share - 0.01,
                      "stem_ci_high": share + 0.01, "stem_T": 5000, "stem_youngest": round(share * 5000),
                      "stars": 4000, "why": ""}
                for key, share in (("stages", 0.2), ("stages_straight_pair", 0.3))}
    first = _rows(stages=stages, t_nulls=measured)["C14"]
    c14 = [c for c in CLAIMS if c.id == "C14"]
    again = evaluate(ClaimInputs(stages=stages, t_nulls=bounds_from_row(first)), None, claims=c14)[0]
    assert first["holds"] is again["holds"] is True and first["measured"] == again["measured"]
    assert bounds_from_row(None) == {}  # no claims table (crafted data): the exact bounds
    # a claims table whose C14 was not measured: the section's C14 is undecided, not exact
    unmeasured = evaluate(ClaimInputs(stages=stages, t_nulls=bounds_from_row(_rows(stages=stages)["C14"])), None,
                          claims=c14)[0]
    assert unmeasured["holds"] is None and "no measured bounds" in unmeasured["measured"]


def test_c14_never_mixes_a_measured_bound_with_an_exact_one_nor_tests_a_reversed_band():
    """Shares of about 0.15, below the exact 1/3 (does not hold there): with only the lower bound
    measured, or with a measured upper bound below the lower one, C14 is undecided and says why."""
    stages = _stems_dataset([0.1, 0.2, 0.15, 0.12, 0.18])

    def aged(share):
        return {"share": 0.6, "ci_low": 0.59, "ci_high": 0.61, "T": 600, "Y": 400, "branch_m": 0.018,
                "width_m": 0.0014, "stem_share": share, "stem_ci_low": share - 0.01, "stem_ci_high": share + 0.01,
                "stem_T": 5000, "stem_youngest": round(share * 5000), "stars": 4000, "why": ""}

    assert _rows(stages=stages)["C14"]["holds"] is False
    one = _rows(stages=stages, t_nulls={"stages": aged(0.3)})["C14"]
    assert one["holds"] is None and "only one of the two bounds was measured" in one["measured"]
    reversed_ = _rows(stages=stages, t_nulls={"stages": aged(0.5), "stages_straight_pair": aged(0.3)})["C14"]
    assert reversed_["holds"] is None and "is not above the lower" in reversed_["measured"]
