"""Statistics across seeds and trend tests."""

import numpy as np
import pytest
from scipy import stats

from dlsm.analysis import (
    mann_whitney,
    mean_confidence_interval,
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


def test_page_trend_both_ways_and_its_bounded_rho_interval():
    """Rising within every seed: Page's test rejects "no trend" for a rise and not for a fall; the
    per-seed rho's bootstrap interval stays within [-1, 1] (a t interval of rhos near 1 would not)."""
    from dlsm.analysis.study.statistics import paired_trend_test

    rng = np.random.default_rng(2)
    blocks = np.arange(5.0)[None, :] + 0.3 * rng.standard_normal((6, 5))  # (seeds, levels)
    up = paired_trend_test(blocks, increasing=True)
    assert up["p"] < 1e-3 and up["p_opposite"] > 0.99
    down = paired_trend_test(blocks, increasing=False)
    assert down["p"] == pytest.approx(up["p_opposite"]) and down["p_opposite"] == pytest.approx(up["p"])
    assert -1.0 <= up["rho_ci_low"] <= up["rho_mean"] <= up["rho_ci_high"] <= 1.0


def test_directional_verdict_needs_a_rejection_either_way():
    from dlsm.analysis.study.statistics import directional_verdict, one_sample_greater

    assert directional_verdict(0.01, 0.99, 0.05) is True
    assert directional_verdict(0.99, 0.01, 0.05) is False
    assert directional_verdict(0.3, 0.7, 0.05) is None  # failing to reject is not evidence against
    assert directional_verdict(np.nan, np.nan, 0.05) is None
    values = np.array([0.30, 0.35, 0.32, 0.31])
    t = one_sample_greater(values, 1 / 3)
    # By hand: t = (mean - 1/3) / (s / sqrt(n)) with n - 1 = 3 degrees of freedom.
    from scipy.stats import t as student
    n, mean, s = 4, values.mean(), values.std(ddof=1)
    t_stat = (mean - 1 / 3) / (s / np.sqrt(n))
    assert t["p"] == pytest.approx(student.sf(t_stat, n - 1), rel=1e-12)
    assert t["p_less"] == pytest.approx(student.cdf(t_stat, n - 1), rel=1e-12)
    half = student.ppf(0.975, n - 1) * s / np.sqrt(n)
    assert (t["ci_low"], t["ci_high"]) == pytest.approx((mean - half, mean + half), rel=1e-12)


def test_one_sided_mann_whitney():
    small = [1.0, 2.0, 3.0, 4.0, 5.0]
    big = [6.0, 7.0, 8.0, 9.0, 10.0, np.nan]
    r = mann_whitney(big, small, alternative="greater")
    assert r["n_a"] == 5 and r["n_b"] == 5
    assert r["u"] == 25.0
    assert r["p"] < 0.01
    assert mann_whitney(small, big, alternative="greater")["p"] > 0.99
    assert np.isnan(mann_whitney([], small)["p"])


def test_pairs_to_decide_decides_with_the_power_it_states():
    """Monte Carlo of the rule itself: with the returned n pairs drawn at the stated change and
    spread, the 95 % t interval lies inside +-tol in about 80 % of samples (|c| < tol), and the
    Bonferroni interval wholly outside in about 80 % (|c| > tol); one pair fewer than the power-0.5
    count leaves about half; |c| = tol can never be decided."""
    from scipy import stats as st

    from dlsm.analysis.study.statistics import pairs_needed, pairs_to_decide

    rng = np.random.default_rng(7)

    def decided(c, n, conf, inside):
        x = rng.normal(c, 0.2, size=(4000, n))
        m, h = x.mean(1), st.t.ppf(0.5 * (1 + conf), n - 1) * x.std(1, ddof=1) / np.sqrt(n)
        return np.mean((m + h < 0.1) & (m - h > -0.1)) if inside else np.mean(m - h > 0.1)

    n_in = int(pairs_to_decide(0.04, 0.2, 0.1))
    assert abs(decided(0.04, n_in, 0.95, True) - 0.8) < 0.04
    n_out = int(pairs_to_decide(-0.25, 0.2, 0.1, family=10))
    assert abs(decided(0.25, n_out, 1 - 0.005, False) - 0.8) < 0.04
    n_half = int(pairs_needed(0.2, 0.06))  # power 0.5: a half-width of 0.06
    assert abs(decided(0.04, n_half, 0.95, True) - 0.5) < 0.06
    assert pairs_to_decide(0.1, 0.2, 0.1) == float("inf") and np.isnan(pairs_to_decide(np.nan, 0.2, 0.1))
    assert pairs_to_decide(0.0999999, 0.2, 0.1) == float("inf")  # beyond 100,000 pairs


def test_binomial_detectable_share_against_the_binomial_distribution():
    """4 plates against a corner share of 0.098: 2 of 4 give p = 0.0504 (not below 0.05), 3 of 4
    p = 0.0035, so 3 are needed; at the returned share the chance of 3 or more is 0.8."""
    from scipy import stats as st

    from dlsm.analysis.study.statistics import binomial_detectable_share

    r = binomial_detectable_share(4, 0.098, 0.05)
    assert r["k_needed"] == 3 and st.binom.sf(1, 4, 0.098) >= 0.05 > st.binom.sf(2, 4, 0.098)
    assert abs(st.binom.sf(2, 4, r["share"]) - 0.8) < 1e-9
    assert np.isnan(binomial_detectable_share(1, 0.5, 0.05)["k_needed"])  # 1 of 1 gives p = 0.5
