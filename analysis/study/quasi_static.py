"""Is the reference quasi-static? Crack statistics at the slowest drying against the damping.

The knob studies measure every numerical setting against the slowest drying of se_tau, which runs
at the default damping (zeta = 0.5); choosing zeta against that reference would be circular. A
study that repeats the slowest drying at several dampings breaks the circle: if its crack
statistics agree across zeta within a tolerance, the reference is quasi-static (no memory of the
dynamics); if not, the results depend on the dynamics, and :func:`damping_dependence` says by
how much.
"""
from __future__ import annotations

import numpy as np
import xarray as xr
from scipy import stats

from dlsm.analysis.study.aggregate import study_param_dim
from dlsm.analysis.study.statistics import mean_confidence_interval


def damping_dependence(ds: xr.Dataset, metrics, tolerance: float) -> dict:
    """Spread of crack statistics across the damping values of a study at the slowest drying.

    Parameters
    ----------
    ds : xarray.Dataset
        Study dataset swept in the damping ratio (dims (damping_ratio, seed)); the same seeds at
        every zeta, so the runs are paired by seed.
    metrics : sequence of str
        Crack statistics to compare (dataset variables).
    tolerance : float
        Largest allowed relative deviation of a zeta's mean from the mean over all zeta.

    Returns
    -------
    dict
        ``zeta`` (values), ``n_seeds``, ``within`` (every metric within tolerance; None when a
        metric is missing), and per metric under ``metrics``: ``mean``, ``ci_low``, ``ci_high``
        (per zeta, over seeds), ``max_deviation`` (largest |mean_zeta / mean over zeta - 1|),
        ``friedman_p`` (Friedman test, seeds as blocks; H0: zeta has no effect; NaN when
        undefined), ``within``.
    """
    dim = study_param_dim(ds)
    zeta = np.asarray(ds[dim].values, dtype=np.float64)
    out = {"zeta": zeta, "n_seeds": int(ds.sizes["seed"]), "metrics": {}, "within": True}
    for m in metrics:
        if m not in ds:
            out["within"] = None
            continue
        grid = np.asarray(ds[m].transpose(dim, "seed").values, dtype=np.float64)  # (zeta, seed)
        st = mean_confidence_interval(grid, axis=1)
        overall = float(np.nanmean(st["mean"])) if np.isfinite(st["mean"]).any() else np.nan
        with np.errstate(invalid="ignore", divide="ignore"):
            dev = float(np.nanmax(np.abs(st["mean"] / overall - 1.0))) if overall else np.nan
        blocks = grid[:, np.isfinite(grid).all(axis=0)]
        p = np.nan
        if zeta.size >= 3 and blocks.shape[1] >= 2 and (np.ptp(blocks, axis=0) > 0).any():  # some seed varies
            p = float(stats.friedmanchisquare(*blocks).pvalue)
        within = bool(np.isfinite(dev) and dev <= tolerance)
        out["metrics"][m] = {"mean": st["mean"], "ci_low": st["ci_low"], "ci_high": st["ci_high"],
                             "n": st["n"], "max_deviation": dev, "friedman_p": p, "within": within}
        if out["within"] is not None:
            out["within"] = out["within"] and within
    return out


def damping_dependence_text(result: dict, tolerance: float, setting: str) -> str:
    """One paragraph of the report on :func:`damping_dependence` (``setting`` describes the drying)."""
    z = result["zeta"]
    parts = []
    for m, r in result["metrics"].items():
        means = " / ".join(f"{v:.3g}" for v in r["mean"])
        p = f", Friedman p = {r['friedman_p']:.2g}" if np.isfinite(r["friedman_p"]) else ""
        parts.append(f"{m} {means} (largest deviation from the mean over zeta {100 * r['max_deviation']:.1f} %{p})")
    head = (f"At {setting}, the crack statistics by damping zeta = {' / '.join(f'{v:g}' for v in z)} "
            f"(means over {result['n_seeds']} seeds, paired by seed): " + "; ".join(parts) + ". ")
    if result["within"] is None:
        return head + "A metric is missing, so the check is undecided."
    if result["within"]:
        return head + (f"All agree within {100 * tolerance:g} %: the reference does not depend on the damping, "
                       "so measuring zeta against it is not circular.")
    worst = max(r["max_deviation"] for r in result["metrics"].values())
    return head + (f"They do not agree within {100 * tolerance:g} %: even at the slowest drying the crack "
                   f"statistics depend on the dynamics, by up to {100 * worst:.0f} % across zeta, and every "
                   "crack result of this workflow carries that dependence.")
