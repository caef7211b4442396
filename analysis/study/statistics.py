"""Statistics across seeds: confidence intervals and trend tests for the claims.

All functions ignore NaN entries (a run that produced no value for a metric),
and never warn on empty or constant samples: they return NaN instead.
"""

from __future__ import annotations

import numpy as np
from scipy import stats


def _confidence(confidence) -> float:
    c = float(confidence)
    if not 0 < c < 1:
        raise ValueError(f"confidence: must be in (0, 1), got {confidence!r}")
    return c


def mean_confidence_interval(values, axis: int = -1, confidence: float = 0.95) -> dict:
    """Mean, standard deviation, count and Student-t confidence interval.

    Parameters
    ----------
    values : array_like
        Samples (e.g. one metric over seeds) along ``axis``; NaN are ignored.
    axis : int
        Axis holding the samples.
    confidence : float
        Two-sided confidence level in (0, 1).

    Returns
    -------
    dict of ndarray (shape of ``values`` without ``axis``)
        ``mean``, ``std`` (sample, ddof = 1), ``n`` (finite samples, int),
        ``ci_low``, ``ci_high`` = mean -/+ t_{(1+c)/2, n-1} std / sqrt(n).
        ``std`` and the interval are NaN for n < 2, everything but n for n = 0.
    """
    c = _confidence(confidence)
    v = np.moveaxis(np.asarray(values, dtype=np.float64), axis, -1)
    finite = np.isfinite(v)
    n = finite.sum(axis=-1)
    vz = np.where(finite, v, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(n > 0, vz.sum(axis=-1) / n, np.nan)
        dev = np.where(finite, v - mean[..., None], 0.0)
        var = np.where(n > 1, (dev**2).sum(axis=-1) / (n - 1), np.nan)
    std = np.sqrt(var)
    df = np.where(n > 1, n - 1, 1)
    t = np.where(n > 1, stats.t.ppf(0.5 * (1 + c), df), np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        half = t * std / np.sqrt(np.maximum(n, 1))
    return {"mean": mean, "std": std, "n": n.astype(np.int64), "ci_low": mean - half, "ci_high": mean + half}


def mann_whitney(a, b, alternative: str = "greater") -> dict:
    """One-sided Mann-Whitney U test that group ``a`` tends to exceed ``b``.

    Parameters
    ----------
    a, b : array_like
        The two samples (NaN dropped).
    alternative : {"greater", "less", "two-sided"}
        "greater": H1 is that values of ``a`` are stochastically larger.

    Returns
    -------
    dict
        ``u`` (U statistic of ``a``), ``p``, ``n_a``, ``n_b``,
        ``alternative``; u and p are NaN if a group is empty.
    """
    if alternative not in ("greater", "less", "two-sided"):
        raise ValueError(f"alternative: expected 'greater', 'less' or 'two-sided', got {alternative!r}")
    a = np.asarray(a, dtype=np.float64).ravel()
    b = np.asarray(b, dtype=np.float64).ravel()
    a, b = a[np.isfinite(a)], b[np.isfinite(b)]
    out = {"u": np.nan, "p": np.nan, "n_a": int(a.size), "n_b": int(b.size), "alternative": alternative}
    if a.size == 0 or b.size == 0:
        return out
    res = stats.mannwhitneyu(a, b, alternative=alternative)
    out.update(u=float(res.statistic), p=float(res.pvalue))
    return out


def paired_trend_test(blocks, increasing: bool = True) -> dict:
    """Page's L test for an ordered trend across treatments measured on the same blocks.

    For sweeps that reuse the seeds at every level (the same packing and the same random
    draws at each level), runs are paired by seed and a test over all runs as if independent
    overstates n. Page's test ranks each block (seed) across the levels and asks whether the
    ranks rise with the level (scipy.stats.page_trend_test).

    Parameters
    ----------
    blocks : array_like, shape (n_blocks, n_levels)
        One row per seed, levels in the order of the hypothesised trend; rows with a NaN
        are dropped.
    increasing : bool
        False tests for a falling trend (the columns are reversed).

    Returns
    -------
    dict
        ``n_blocks`` (complete rows used), ``n_levels``, ``page_l``, ``p`` (one-sided, H0: no
        trend), ``rho_mean``, ``rho_ci_low``, ``rho_ci_high`` (per-block Spearman rho of the
        metric against the level, its mean and 95 % interval: the effect size; constant
        rows give no rho). NaN where fewer than 2 complete rows or 3 levels.
        ``p_opposite`` is Page's test the other way (the trend opposite to ``increasing``).
        The rho interval is a percentile bootstrap over seeds (within [-1, 1]); a single value
        when every seed has the same rho.
    """
    b = np.asarray(blocks, dtype=np.float64)
    if b.ndim != 2:
        raise ValueError(f"blocks: expected a 2-D array (blocks, levels), got shape {b.shape}")
    b = b[np.isfinite(b).all(axis=1)]
    out = {"n_blocks": int(b.shape[0]), "n_levels": int(b.shape[1]), "page_l": np.nan, "p": np.nan,
           "p_opposite": np.nan, "rho_mean": np.nan, "rho_ci_low": np.nan, "rho_ci_high": np.nan}
    if b.shape[0] < 2 or b.shape[1] < 3:
        return out
    levels = np.arange(b.shape[1], dtype=np.float64)
    rhos = [stats.spearmanr(levels, row)[0] for row in b if np.ptp(row) > 0]
    # A bootstrap interval of the mean stays within [-1, 1] (a t interval of a bounded, discrete
    # statistic does not).
    mean, lo, hi = bootstrap_mean_interval(rhos, min_n=2)
    if len(rhos) >= 2 and np.ptp(rhos) == 0:
        lo = hi = mean
    out.update(rho_mean=mean, rho_ci_low=lo, rho_ci_high=hi)
    if not np.ptp(b):  # every value equal: no ranks to test
        return out
    # The exact null distribution assumes no ties within a block; counts tie, so then the normal
    # approximation (which takes average ranks).
    ties = any(len(np.unique(row)) < row.size for row in b)
    method = "asymptotic" if ties else "auto"
    res = stats.page_trend_test(b if increasing else b[:, ::-1], method=method)
    other = stats.page_trend_test(b[:, ::-1] if increasing else b, method=method)
    out.update(page_l=float(res.statistic), p=float(res.pvalue), p_opposite=float(other.pvalue))
    return out


def binomial_detectable_share(trials: int, p0: float, alpha: float = 0.05, power: float = 0.8) -> dict:
    """What a one-sided exact binomial test of ``trials`` against ``p0`` can see: ``k_needed``, the
    fewest successes whose p-value falls below ``alpha`` (NaN when even n of n does not), and
    ``share``, the true success probability at which the test rejects with probability ``power``
    (NaN likewise)."""
    from scipy import optimize

    n = int(trials)
    out = {"k_needed": float("nan"), "share": float("nan")}
    ks = [k for k in range(n + 1) if stats.binom.sf(k - 1, n, p0) < alpha]
    if n == 0 or not ks:
        return out
    k = ks[0]
    out["k_needed"] = float(k)
    out["share"] = float(optimize.brentq(lambda q: stats.binom.sf(k - 1, n, q) - power, p0, 1.0 - 1e-12))
    return out


def binomial_test(successes: int, trials: int, p0: float, confidence: float = 0.95) -> dict:
    """One-sided exact binomial test that the success probability exceeds ``p0``.

    Returns
    -------
    dict
        ``k``, ``n``, ``share`` (k / n), ``p`` (one-sided; H0: probability <= p0), ``p_less`` (the
        test the other way; H0: probability >= p0), ``ci_low``, ``ci_high`` (two-sided
        Clopper-Pearson interval of the share); NaN for n = 0.
    """
    k, n = int(successes), int(trials)
    if not 0 < p0 < 1:
        raise ValueError(f"p0: must be in (0, 1), got {p0!r}")
    out = {"k": k, "n": n, "share": np.nan, "p": np.nan, "p_less": np.nan, "ci_low": np.nan, "ci_high": np.nan}
    if n == 0:
        return out
    res = stats.binomtest(k, n, p0, alternative="greater")
    # The interval of a one-sided test is one-sided ((low, 1]); the two-sided Clopper-Pearson
    # interval comes from the two-sided test.
    ci = stats.binomtest(k, n, p0).proportion_ci(confidence_level=_confidence(confidence), method="exact")
    out.update(share=k / n, p=float(res.pvalue), p_less=float(stats.binomtest(k, n, p0, alternative="less").pvalue),
               ci_low=float(ci.low), ci_high=float(ci.high))
    return out


def one_sample_greater(values, threshold: float) -> dict:
    """One-sided one-sample t test that the mean of ``values`` (NaN dropped) exceeds ``threshold``.

    Returns
    -------
    dict
        ``n``, ``mean``, ``ci_low``, ``ci_high`` (two-sided 95 % t interval), ``p`` (H0: mean <=
        threshold) and ``p_less`` (the test the other way, H0: mean >= threshold); both NaN for
        n < 2 or no spread.
    """
    v = np.asarray(values, dtype=np.float64).ravel()
    v = v[np.isfinite(v)]
    ci = mean_confidence_interval(v)
    out = {"n": int(v.size), "mean": float(ci["mean"]), "ci_low": float(ci["ci_low"]),
           "ci_high": float(ci["ci_high"]), "p": np.nan, "p_less": np.nan}
    if v.size >= 2 and np.ptp(v) > 0:
        out["p"] = float(stats.ttest_1samp(v, threshold, alternative="greater").pvalue)
        out["p_less"] = float(stats.ttest_1samp(v, threshold, alternative="less").pvalue)
    return out


def deciding_p(holds, p_greater: float, p_less: float) -> float:
    """The p-value behind a directional verdict: the test the other way where it made the claim
    fail, else the test in the claim's direction."""
    return p_less if holds is False else p_greater


def directional_verdict(p_greater: float, p_less: float, alpha: float):
    """The verdict of a claim that a quantity exceeds its null, from the one-sided tests both ways
    at the same level: True when the test for "above" rejects, False when the test for "below"
    rejects (the data place it on the null's side), None (undecided: failing to reject is not
    evidence against the claim) otherwise or when a test could not be made."""
    if not (np.isfinite(p_greater) and np.isfinite(p_less)):
        return None
    if p_greater < alpha:
        return True
    return False if p_less < alpha else None


def paired_relative_change_interval(finest, other, confidence: float = 0.95) -> dict:
    """The relative change of ``other`` from ``finest`` paired by position (the same seed at two
    spacings: the same random field), pairs with a NaN dropped: change = mean(other) / mean(finest)
    - 1 over the pairs, with the delta-method t interval of the ratio: the spread of the residuals
    other - R finest (R = mean(other) / mean(finest)) over the finest mean, so that the
    denominator's own scatter counts (the spread of other - finest alone understates it when
    R differs from 1).

    Returns
    -------
    dict
        ``change``, ``ci_low``, ``ci_high``, ``n`` (pairs), ``sd`` (of the residuals, relative to
        the finest mean); the interval is NaN with fewer than 2 pairs or a zero mean.
    """
    a = np.asarray(finest, dtype=np.float64).ravel()
    b = np.asarray(other, dtype=np.float64).ravel()
    ok = np.isfinite(a) & np.isfinite(b)
    a, b = a[ok], b[ok]
    out = {"change": np.nan, "ci_low": np.nan, "ci_high": np.nan, "n": int(a.size), "sd": np.nan}
    if a.size == 0 or a.mean() == 0:
        return out
    ma = a.mean()
    out["change"] = float(b.mean() / ma - 1.0)
    if a.size < 2:
        return out
    sd = float((b - (b.mean() / ma) * a).std(ddof=1) / abs(ma))
    half = stats.t.ppf(0.5 * (1 + _confidence(confidence)), a.size - 1) * sd / np.sqrt(a.size)
    out.update(ci_low=out["change"] - half, ci_high=out["change"] + half, sd=sd)
    return out


def pairs_needed(sd: float, margin: float, confidence: float = 0.95, power: float = 0.5,
                 max_n: int = 100_000) -> float:
    """Pairs whose t interval clears a distance ``margin`` from the true mean with probability
    ``power`` when the paired differences have standard deviation ``sd`` (both relative): the
    smallest n with (t_{(1+c)/2, n-1} + z_power) sd / sqrt(n) <= margin (power 0.5: a half-width
    of at most ``margin``); NaN when sd is not finite, inf above ``max_n``."""
    if not (np.isfinite(sd) and margin > 0):
        return float("nan")
    q = 0.5 * (1 + _confidence(confidence))
    z = stats.norm.ppf(_confidence(power))
    # the normal approximation is a lower bound (t > z): start there and walk up
    start = max(2, int(((stats.norm.ppf(q) + z) * sd / margin) ** 2))
    for n in range(start, max_n + 1):
        if (stats.t.ppf(q, n - 1) + z) * sd / np.sqrt(n) <= margin:
            return float(n)
    return float("inf")


def pairs_to_decide(change: float, sd: float, tolerance: float, family: int = 1, power: float = 0.8) -> float:
    """Pairs with which the equivalence rule of :func:`equivalence_verdict` decides with
    probability ``power`` if the true relative change is ``change`` and the paired differences
    keep their spread ``sd``: the 95 % interval inside +-tolerance (|change| < tolerance: it must
    clear tolerance - |change|), or the Bonferroni interval (1 - 0.05 / family) wholly outside it
    (|change| > tolerance: it must clear |change| - tolerance); inf when |change| equals the
    tolerance or more than 100,000 pairs are needed, NaN when either is not finite."""
    c = abs(change)
    if not (np.isfinite(c) and np.isfinite(sd)):
        return float("nan")
    if c < tolerance:
        return pairs_needed(sd, tolerance - c, power=power)
    if c > tolerance:
        return pairs_needed(sd, c - tolerance, 1 - 0.05 / max(family, 1), power=power)
    return float("inf")


def equivalence_verdict(ci_low: float, ci_high: float, tolerance: float):
    """True when the interval lies within [-tolerance, tolerance], False when it lies wholly
    outside it, None (undecided: more samples needed) otherwise or when it is NaN."""
    if not (np.isfinite(ci_low) and np.isfinite(ci_high)):
        return None
    if -tolerance <= ci_low and ci_high <= tolerance:
        return True
    if ci_low > tolerance or ci_high < -tolerance:
        return False
    return None


def combined_verdict(verdicts):
    """Verdicts (equivalence_verdict, directional_verdict) taken together, as a rule of several
    tests reads them: False when any is False, True when all are True (and there is one), None
    otherwise."""
    verdicts = list(verdicts)
    if False in verdicts:
        return False
    return True if verdicts and all(v is True for v in verdicts) else None


def bootstrap_mean_interval(values, min_n: int = 3, confidence: float = 0.95, seed: int = 0) -> tuple:
    """(mean, low, high) of the finite ``values``: the percentile bootstrap interval of the mean
    (seeded), which stays within the range of the values, so a count's interval never goes below
    zero; NaN bounds with fewer than ``min_n`` values or no spread."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return np.nan, np.nan, np.nan
    if v.size < min_n or np.ptp(v) == 0:
        return float(v.mean()), np.nan, np.nan
    ci = stats.bootstrap((v,), np.mean, confidence_level=confidence, method="percentile", n_resamples=2000,
                         random_state=np.random.default_rng(seed)).confidence_interval
    return float(v.mean()), float(ci.low), float(ci.high)
