"""The trend of a crack metric along a study's one swept parameter, seeds as blocks: Page's L
test both ways (two-sided p: twice the smaller one-sided p), the per-seed Spearman rho with its
95 % bootstrap interval as the effect size, and the relative change between the extreme levels."""
from __future__ import annotations

import numpy as np
import xarray as xr

from dlsm.analysis.study.aggregate import study_param_dim
from dlsm.analysis.study.statistics import mean_confidence_interval, paired_trend_test


def trend(ds: xr.Dataset, metric: str) -> dict:
    """Levels, means and CIs of ``metric`` along the study's swept length, its two-sided Page
    trend p (twice the smaller one-sided p, at most 1), rho [CI] and the change first -> last."""
    dim = study_param_dim(ds)
    ds = ds.sortby(dim)
    values = ds[metric].transpose(dim, "seed").values.astype(float)
    ci = mean_confidence_interval(values, axis=1)
    up, down = paired_trend_test(values.T, increasing=True), paired_trend_test(values.T, increasing=False)
    p = min(1.0, 2.0 * min(up["p"], down["p"])) if np.isfinite(up["p"]) else float("nan")
    first, last = ci["mean"][0], ci["mean"][-1]
    return {"dim": dim, "levels": ds[dim].values.astype(float), "mean": ci["mean"], "ci_low": ci["ci_low"],
            "ci_high": ci["ci_high"], "n_seeds": int(up["n_blocks"]), "p": p, "rho": up["rho_mean"],
            "rho_low": up["rho_ci_low"], "rho_high": up["rho_ci_high"],
            "change": float(last / first - 1.0) if first else float("nan")}


def holm(pvalues) -> np.ndarray:
    """Holm's step-down adjustment of a family of p-values (NaN stay NaN, not counted): the family
    rejects where the adjusted p is below alpha, with the family-wise error at most alpha."""
    p = np.asarray(pvalues, float)
    out = np.full(p.shape, np.nan)
    ok = np.flatnonzero(np.isfinite(p))
    m = len(ok)
    order = ok[np.argsort(p[ok])]
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p[i]))
        out[i] = running
    return out


def trend_words(t: dict, p_adjusted: float, alpha: float) -> str:
    """'trends' / 'no trend detected' / 'not testable (...)' for one trend at its adjusted p."""
    if not np.isfinite(p_adjusted):
        return f"not testable ({t['n_seeds']} seeds, {len(t['levels'])} levels: Page's test needs 2 and 3)"
    return "trends" if p_adjusted < alpha else "no trend detected"
