"""Statistics across seeds and trend tests."""

import numpy as np
import pytest
import xarray as xr
from scipy import stats

from dlsm.analysis import (
    mann_whitney,
    mean_confidence_interval,
    summarize_by_parameter,
    summarize_over_seeds,
    trend_test,
)

SAMPLE = np.array([2.0, 4.0, 4.0, 5.0, 7.0, 9.0])


def test_confidence_interval_matches_student_t_formula():
    r = mean_confidence_interval(SAMPLE, confidence=0.95)
    n = SAMPLE.size
    half = stats.t.ppf(0.975, n - 1) * SAMPLE.std(ddof=1) / np.sqrt(n)
    assert r["n"] == n
    assert r["mean"] == pytest.approx(SAMPLE.mean())
    assert r["std"] == pytest.approx(SAMPLE.std(ddof=1))
    assert r["ci_low"] == pytest.approx(SAMPLE.mean() - half)
    assert r["ci_high"] == pytest.approx(SAMPLE.mean() + half)
    lo, hi = stats.t.interval(0.95, n - 1, loc=SAMPLE.mean(), scale=stats.sem(SAMPLE))
    assert (r["ci_low"], r["ci_high"]) == pytest.approx((lo, hi))


def test_nan_are_ignored_and_single_samples_give_nan_intervals():
    v = np.array([[1.0, np.nan, 3.0], [5.0, np.nan, np.nan], [np.nan, np.nan, np.nan]])
    r = mean_confidence_interval(v, axis=1)
    assert r["n"].tolist() == [2, 1, 0]
    assert r["mean"][:2] == pytest.approx([2.0, 5.0])
    assert np.isnan(r["mean"][2])
    assert np.isfinite(r["ci_low"][0])
    assert np.isnan(r["std"][1]) and np.isnan(r["ci_low"][1]) and np.isnan(r["ci_high"][1])


def test_dataset_summary_over_seeds():
    rng = np.random.default_rng(0)
    ratio = [0.05, 0.1, 0.3]
    data = rng.normal(size=(3, 8)) + np.array(ratio)[:, None] * 10
    data[2, 3] = np.nan
    ds = xr.Dataset(
        {"n_cracks": (("random_ratio", "seed"), data, {"units": "1"}), "label": ("random_ratio", [1, 2, 3])},
        coords={"random_ratio": ratio, "seed": np.arange(8)},
    )
    out = summarize_over_seeds(ds)
    assert set(out.data_vars) == {"label", *(f"n_cracks_{k}" for k in ("mean", "std", "ci_low", "ci_high", "n"))}
    assert out["n_cracks_mean"].dims == ("random_ratio",)
    assert out["n_cracks_n"].values.tolist() == [8, 8, 7]
    assert out["n_cracks_mean"].values == pytest.approx(np.nanmean(data, axis=1))
    ref = mean_confidence_interval(data[1])
    assert float(out["n_cracks_ci_high"].sel(random_ratio=0.1)) == pytest.approx(ref["ci_high"])
    assert out["n_cracks_mean"].attrs["units"] == "1"
    assert out.attrs["confidence_level"] == 0.95


def test_summary_by_parameter_for_flat_tables():
    p = np.array([1, 2, 1, 2, 3])
    v = np.array([1.0, 10.0, 3.0, 14.0, 7.0])
    r = summarize_by_parameter(p, v)
    assert r["parameter"].tolist() == [1, 2, 3]
    assert r["mean"] == pytest.approx([2.0, 12.0, 7.0])
    assert r["n"].tolist() == [2, 2, 1]
    assert np.isnan(r["ci_low"][2])


def test_spearman_of_a_monotone_sequence_is_one():
    x = np.arange(10.0)
    up = trend_test(x, np.exp(x))
    assert up["spearman_rho"] == pytest.approx(1.0)
    assert up["kendall_tau"] == pytest.approx(1.0)
    assert up["sign"] == 1
    assert up["spearman_p"] < 1e-6
    down = trend_test(x, -(x**3))
    assert down["spearman_rho"] == pytest.approx(-1.0) and down["sign"] == -1


def test_trend_test_on_a_dataarray_broadcasts_the_parameter():
    da = xr.DataArray(
        [[1.0, 2.0, np.nan], [3.0, 4.0, 5.0], [6.0, 7.0, 8.0]],
        dims=("random_ratio", "seed"),
        coords={"random_ratio": [0.05, 0.1, 0.3]},
    )
    r = trend_test("random_ratio", da)
    assert r["n"] == 8
    assert r["sign"] == 1 and r["spearman_rho"] > 0.9


def test_trend_test_without_variation_is_nan():
    r = trend_test([1, 2, 3, 4], [5, 5, 5, 5])
    assert np.isnan(r["spearman_rho"]) and r["sign"] == 0
    assert np.isnan(trend_test([1, 2], [1, 2])["spearman_p"])


def test_one_sided_mann_whitney():
    small = [1.0, 2.0, 3.0, 4.0, 5.0]
    big = [6.0, 7.0, 8.0, 9.0, 10.0, np.nan]
    r = mann_whitney(big, small, alternative="greater")
    assert r["n_a"] == 5 and r["n_b"] == 5
    assert r["u"] == 25.0
    assert r["p"] < 0.01
    assert mann_whitney(small, big, alternative="greater")["p"] > 0.99
    assert np.isnan(mann_whitney([], small)["p"])
