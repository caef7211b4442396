"""Convergence with the spacing (claim C8) on crafted studies whose limits are known: a law whose
statistics settle as d shrinks, and paper mode whose crack density grows as 1/d."""
from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from dlsm.analysis.present.convergence_figure import draw_convergence_figure
from dlsm.analysis.study.claims import evaluate_claims, verdict_text
from dlsm.analysis.study.convergence import convergence, metric_convergence

from ..runs import crafted

D = [0.004, 0.002, 0.001]


def _studies():
    seeds = np.array([0.98, 1.0, 1.02])
    settles = np.outer([1.3, 1.05, 1.0], seeds) * 40.0     # 40 / m at the finest, 5 % above it at 2 mm
    grows = np.outer([0.25, 0.5, 1.0], seeds) * 160.0      # ~ 1 / d
    law = crafted("spacing", D, 3, net_density_per_m=settles)
    paper = crafted("spacing", D, 3, net_density_per_m=grows)
    return {"bar_law": law, "bar_paper": paper}, {"bar": {"law": "bar_law", "paper": "bar_paper"}}


def test_metric_convergence_measures_the_change_at_the_finest_spacing():
    r = metric_convergence(D, np.outer([1.3, 1.05, 1.0], [1.0, 1.0]), 0.10)
    np.testing.assert_allclose(r["spacing"], sorted(D))
    assert r["change_finest"] == pytest.approx(0.05)
    assert r["coarsest_within"] == 0.002  # 4 mm is 30 % off
    assert metric_convergence(D, np.outer([1.3, 1.05, 1.0], [1.0]), 0.5)["coarsest_within"] == 0.004
    assert np.isnan(metric_convergence(D, np.zeros((3, 2)), 0.1)["change_finest"])  # nothing at the finest d


def test_c8_holds_for_a_settling_law_and_reports_paper_mode_beside():
    datasets, scenes = _studies()
    res = convergence(datasets, scenes, ["net_density_per_m"], 0.10)
    assert res["bar"]["law"]["net_density_per_m"]["change_finest"] == pytest.approx(0.05)
    assert res["bar"]["paper"]["net_density_per_m"]["change_finest"] == pytest.approx(0.5)
    row = evaluate_claims(None, None, None, None, convergence=res, convergence_tolerance=0.10)[7]
    assert row["claim"] == "C8" and row["holds"] is True and row["estimate"] == pytest.approx(0.05)
    assert "net_density_per_m +5 % (95 % CI 5 to 5 %: within; paper mode 50 %" in row["measured"]
    assert "10 %" in row["statement"]
    # Paired by seed, each seed's factor (the same at every d) cancels in the ratio: the
    # delta-method interval of the change is 5 % exactly, where unpaired (Welch) it would be 0.4 %
    # to 9.7 %, and the paired differences alone (which keep the factor) 4.75 % to 5.25 %: within
    # 10 %, wholly above 2 % (does not hold).
    r = res["bar"]["law"]["net_density_per_m"]
    assert (r["change_ci_low"], r["change_ci_high"]) == pytest.approx((0.05, 0.05), abs=1e-12)
    strict = convergence(datasets, scenes, ["net_density_per_m"], 0.02)
    row = evaluate_claims(None, None, None, None, convergence=strict, convergence_tolerance=0.02)[7]
    assert row["holds"] is False and row["n_outside"] == 1


def test_c8_is_undecided_with_independent_noise_and_says_the_seeds_it_needs():
    """Seeds whose values at the two finest spacings do not correlate, with a mean change of +2 %:
    the paired interval straddles the tolerance (undecided), and the row names the seeds with which
    the rule would decide at that change with 80 % power (statistics.pairs_to_decide: the interval
    must clear 5 % - 2 %), more than an interval of half-width 5 % needs."""
    from dlsm.analysis.study.statistics import pairs_needed

    noise = np.array([[1.1, 0.9, 1.05, 0.95], [0.94, 1.1, 0.99, 1.05], [1.0, 1.0, 1.0, 1.0]])
    law = crafted("spacing", D, 4, net_density_per_m=np.outer([1.3, 1.0, 1.0], np.ones(4)) * noise * 40.0)
    res = convergence({"law": law}, {"bar": {"law": "law", "paper": "law"}}, ["net_density_per_m"], 0.05)
    r = res["bar"]["law"]["net_density_per_m"]
    assert r["within"] is None and abs(r["change_signed"] - 0.02) < 1e-12
    n = r["seeds_to_decide"]
    assert n == pairs_needed(r["change_sd"], 0.03, power=0.8) > pairs_needed(r["change_sd"], 0.05) > 4
    half = (stats.t.ppf(0.975, n - 1) + stats.norm.ppf(0.8)) * r["change_sd"] / np.sqrt(n)
    assert half <= 0.03 < (stats.t.ppf(0.975, n - 2) + stats.norm.ppf(0.8)) * r["change_sd"] / np.sqrt(n - 1)
    row = evaluate_claims(None, None, None, None, convergence=res, convergence_tolerance=0.05)[7]
    assert row["holds"] is None and verdict_text(row) == "undecided"
    assert f"about {n:.0f} seeds to decide at this change (80 % power)" in row["measured"]


def test_the_convergence_result_survives_its_json_and_the_claims_read_it(tmp_path):
    """rule convergence writes the result once (convergence.json); C8 decided from the file read
    back equals C8 decided from the result itself, and no fresh twins (null) give no data."""
    from dlsm.analysis.study.convergence import read_convergence_json, write_convergence_json

    law = crafted("spacing", D, 4, net_density_per_m=np.outer([1.3, 1.0, 1.0], np.ones(4))
                  * np.array([[1.1, 0.9, 1.05, 0.95], [0.94, 1.1, 0.99, 1.05], [1.0, 1.0, 1.0, 1.0]]) * 40.0)
    res = convergence({"law": law}, {"bar": {"law": "law", "paper": "law"}}, ["net_density_per_m"], 0.05)
    write_convergence_json({"main": res, "fresh": None}, tmp_path / "convergence.json")
    back = read_convergence_json(tmp_path / "convergence.json")
    direct = evaluate_claims(None, None, None, None, convergence=res, convergence_tolerance=0.05)[7]
    read = evaluate_claims(None, None, None, None, convergence=back["main"], convergence_tolerance=0.05)[7]
    assert read["measured"] == direct["measured"] and read["holds"] is direct["holds"]
    none = evaluate_claims(None, None, None, None, convergence=back["fresh"], convergence_tolerance=0.05)[7]
    assert none["holds"] is None and none["measured"].startswith("no data")


def test_one_interval_of_many_refutes_only_at_the_bonferroni_level():
    """A change whose 95 % interval just misses the tolerance but whose interval at 1 - 0.05 / 10
    reaches inside it is undecided among ten intervals, and refutes alone."""
    settle = np.outer([1.3, 1.13, 1.0], np.ones(5))
    settle[1] *= [1.0, 1.02, 0.99, 1.01, 0.995]  # paired differences with some spread
    one = metric_convergence(D, settle * 40.0, 0.10, family=1)
    ten = metric_convergence(D, settle * 40.0, 0.10, family=10)
    assert one["change_ci_low"] > 0.10 and one["within"] is False
    assert ten["within"] is None


def test_c8_does_not_hold_when_the_law_grows_like_paper_mode():
    datasets, scenes = _studies()
    swapped = {"bar": {"law": "bar_paper", "paper": "bar_law"}}
    res = convergence(datasets, swapped, ["net_density_per_m"], 0.10)
    assert evaluate_claims(None, None, None, None, convergence=res, convergence_tolerance=0.10)[7]["holds"] is False
    assert evaluate_claims(None, None, None, None)[7]["holds"] is None  # no study: no data


def test_the_convergence_figure_draws_both_laws():
    datasets, scenes = _studies()
    res = convergence(datasets, scenes, ["net_density_per_m"], 0.10)
    fig = draw_convergence_figure(res, 0.10)
    ax = fig.axes[0]
    lines = {ln.get_gid(): ln for ln in ax.get_lines() if ln.get_gid()}
    np.testing.assert_allclose(lines["law:bar:net_density_per_m"].get_ydata(), res["bar"]["law"]["net_density_per_m"]["mean"])
    np.testing.assert_allclose(lines["paper:bar:net_density_per_m"].get_xdata(), np.array(sorted(D)) * 1e3)
    assert "law 5 %" in ax.get_title() and "paper 50 %" in ax.get_title()


def test_the_report_names_the_coarsest_spacing_each_statistic_allows():
    from dlsm.analysis.present.sections import convergence_lines as coarsest_spacing_lines

    datasets, scenes = _studies()
    lines = coarsest_spacing_lines(convergence(datasets, scenes, ["net_density_per_m"], 0.10), 0.10)
    # The law settles within 10 % from 2 mm down (4 mm is 30 % off); paper mode's 2 mm is 50 % off.
    assert "- bar, fracture-energy law: net_density_per_m: 2 mm" in lines
    assert "- bar, paper mode: net_density_per_m: none" in lines


def test_observed_order_and_richardson_limit_of_a_second_order_sequence():
    """m(h) = 10 + 3 h^2 at h = 1, sqrt 2, 2 (mm): order 2 and the limit 10, exactly; a sequence
    whose differences grow towards the finest spacing has no asymptotic range (NaN)."""
    from dlsm.analysis.study.convergence import observed_order

    h = np.array([1.0, np.sqrt(2.0), 2.0])
    p, limit = observed_order(h, 10 + 3 * h**2)
    assert p == pytest.approx(2.0) and limit == pytest.approx(10.0)
    assert np.isnan(observed_order(h, [10.0, 11.0, 11.5])[0])
    assert np.isnan(observed_order([1.0, 2.0, 3.0], [1.0, 2.0, 4.0])[0])  # not a constant ratio


def test_controls_are_reported_beside_the_law_and_do_not_decide_c8():
    """A control (air entry off, the drying-process model) that grows like paper mode is reported
    with its own change, drawn and listed, while C8 reads the law alone; the law's family of
    intervals stays scenes x metrics."""
    datasets, scenes = _studies()
    scenes["bar"] = {**scenes["bar"], "no_air_entry": "bar_paper", "process": "bar_law"}
    res = convergence(datasets, scenes, ["net_density_per_m"], 0.10)
    assert set(res["bar"]) == {"law", "paper", "no_air_entry", "process"}
    assert res["bar"]["no_air_entry"]["net_density_per_m"]["change_finest"] == pytest.approx(0.5)
    alone = convergence(datasets, {"bar": {"law": "bar_law", "paper": "bar_paper"}}, ["net_density_per_m"], 0.10)
    assert evaluate_claims(None, None, None, None, convergence=res, convergence_tolerance=0.10)[7] == \
        evaluate_claims(None, None, None, None, convergence=alone, convergence_tolerance=0.10)[7]
    title = draw_convergence_figure(res, 0.10).axes[0].get_title()
    assert "air entry off 50 %" in title and "drying process 5 %" in title
    from dlsm.analysis.present.sections import convergence_lines
    lines = convergence_lines(res, 0.10)
    assert "- bar, the law with air entry off: net_density_per_m: none" in lines
    assert "- bar, the law in the drying-process model: net_density_per_m: 2 mm" in lines


def test_a_control_without_any_crack_says_so_instead_of_n_a():
    """Air entry off in this model: no spring fails at any spacing (measured, docs/claims.md); the
    section says 'no crack at any spacing' with the runs behind it, not a row of n/a."""
    from dlsm.analysis.present.sections import convergence_lines

    datasets, scenes = _studies()
    # no crack: zero counts, and a mean width that has no value without cracks (NaN)
    datasets["none"] = crafted("spacing", D, 2, net_density_per_m=np.zeros((3, 2)),
                               net_mean_width_m=np.full((3, 2), np.nan))
    scenes["bar"] = {**scenes["bar"], "no_air_entry": "none"}
    res = convergence(datasets, scenes, ["net_density_per_m", "net_mean_width_m"], 0.10)
    lines = convergence_lines(res, 0.10)
    assert "- bar, the law with air entry off: no crack at any spacing (6 runs)" in lines
    assert "air entry off: no crack" in draw_convergence_figure(res, 0.10).axes[0].get_title()


def test_the_ratio_interval_covers_the_true_change_at_its_level():
    """The delta-method interval of mean(other) / mean(finest) - 1 over 8 seeds covers the true
    change in about 95 % of 4,000 draws (the finest values scatter by 30 %, the other is 1.2 times
    them with its own 10 % scatter)."""
    from dlsm.analysis.study.statistics import paired_relative_change_interval

    rng = np.random.default_rng(7)
    hits = 0
    for _ in range(4000):
        a = 40.0 * (1 + 0.3 * rng.standard_normal(8))
        b = 1.2 * a * (1 + 0.1 * rng.standard_normal(8))
        r = paired_relative_change_interval(a, b)
        hits += r["ci_low"] <= 0.2 <= r["ci_high"]
    assert 0.93 <= hits / 4000 <= 0.97


def test_the_table_gives_the_signed_change_inside_its_interval(tmp_path):
    """A statistic that falls from the finest to the second finest spacing: the CSV's change is
    negative, as its paired interval, and lies inside it."""
    import csv

    from dlsm.analysis.study.convergence import write_convergence_table

    falls = crafted("spacing", D, 3, net_density_per_m=np.outer([0.7, 0.9, 1.0], [0.98, 1.0, 1.03]) * 40.0)
    result = convergence({"law": falls, "paper": falls}, {"bar": {"law": "law", "paper": "paper"}},
                         ["net_density_per_m"], 0.1)
    rows = list(csv.DictReader(write_convergence_table(result, tmp_path / "c.csv").read_text().splitlines()))
    change, lo, hi = (float(rows[0][k]) for k in ("change", "change_ci_low", "change_ci_high"))
    assert change == pytest.approx(-0.1, abs=0.01) and lo <= change <= hi < 0
