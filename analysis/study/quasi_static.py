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
from dlsm.analysis.study.statistics import combined_verdict, equivalence_verdict, mean_confidence_interval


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
        ``zeta`` (values), ``n_seeds``, ``within`` (True: every metric's every zeta within the
        tolerance; False: one wholly outside; None: undecided or a metric missing), and per metric
        under ``metrics``: ``mean``, ``ci_low``, ``ci_high`` (per zeta, over seeds),
        ``deviation`` with ``deviation_ci_low`` / ``deviation_ci_high`` (each zeta's relative
        deviation from the mean over zeta, paired by seed, with its 95 % t interval),
        ``max_deviation`` (the largest |deviation|), ``within`` (the equivalence verdict: every
        interval within +-tolerance, one wholly outside, or undecided), ``friedman_p`` (Friedman
        test, seeds as blocks; H0: zeta has no effect; reported, NaN when undefined).
    """
    dim = study_param_dim(ds)
    zeta = np.asarray(ds[dim].values, dtype=np.float64)
    out = {"zeta": zeta, "n_seeds": int(ds.sizes["seed"]), "metrics": {}, "within": True}
    verdicts = []
    for m in metrics:
        if m not in ds:
            verdicts.append(None)
            continue
        grid = np.asarray(ds[m].transpose(dim, "seed").values, dtype=np.float64)  # (zeta, seed)
        st = mean_confidence_interval(grid, axis=1)
        blocks = grid[:, np.isfinite(grid).all(axis=0)]  # seeds with a run at every zeta
        overall = float(blocks.mean()) if blocks.size else np.nan
        # Paired by seed: each seed's value at a zeta less that seed's mean over zeta, over the
        # overall mean; its mean over seeds is the zeta's relative deviation, with a t interval.
        with np.errstate(invalid="ignore", divide="ignore"):
            rel = (blocks - blocks.mean(axis=0)) / overall if overall else np.full(blocks.shape, np.nan)
        dev = mean_confidence_interval(rel, axis=1)
        per_zeta = [equivalence_verdict(lo, hi, tolerance) for lo, hi in zip(dev["ci_low"], dev["ci_high"])]
        within = combined_verdict(per_zeta)
        p = np.nan
        if zeta.size >= 3 and blocks.shape[1] >= 2 and (np.ptp(blocks, axis=0) > 0).any():  # some seed varies
            p = float(stats.friedmanchisquare(*blocks).pvalue)
        finite = np.abs(dev["mean"][np.isfinite(dev["mean"])])
        out["metrics"][m] = {"mean": st["mean"], "ci_low": st["ci_low"], "ci_high": st["ci_high"], "n": st["n"],
                             "deviation": dev["mean"], "deviation_ci_low": dev["ci_low"],
                             "deviation_ci_high": dev["ci_high"],
                             "max_deviation": float(finite.max()) if finite.size else np.nan,
                             "friedman_p": p, "within": within}
        verdicts.append(within)
    out["within"] = combined_verdict(verdicts)
    return out


def damping_dependence_text(result: dict, tolerance: float, setting: str) -> str:
    """One paragraph of the report on :func:`damping_dependence` (``setting`` describes the drying)."""
    z = result["zeta"]
    parts = []
    for m, r in result["metrics"].items():
        means = " / ".join(f"{v:.3g}" for v in r["mean"])
        p = f", Friedman p = {r['friedman_p']:.2g}" if np.isfinite(r["friedman_p"]) else ""
        devs = " / ".join(f"{100 * v:+.1f} " + (f"[{100 * lo:+.1f}, {100 * hi:+.1f}]" if np.isfinite(lo) else "[n/a]")
                          for v, lo, hi in zip(r["deviation"], r["deviation_ci_low"], r["deviation_ci_high"]))
        parts.append(f"{m} {means}, deviation from the mean over zeta (%, paired by seed, 95 % CI) {devs}{p}")
    head = (f"At {setting}, the crack statistics by damping zeta = {' / '.join(f'{v:g}' for v in z)} "
            f"(means over {result['n_seeds']} seeds, paired by seed): " + "; ".join(parts) + ". ")
    if result["within"] is None:
        return head + (f"Undecided at a tolerance of {100 * tolerance:g} %: some 95 % intervals of the deviations "
                       "straddle it (more seeds needed), or a metric is missing.")
    if result["within"]:
        return head + (f"Every deviation's 95 % interval lies within {100 * tolerance:g} %: the reference does not "
                       "depend on the damping, so measuring zeta against it is not circular.")
    worst = max(r["max_deviation"] for r in result["metrics"].values())
    return head + (f"A deviation's 95 % interval lies wholly outside {100 * tolerance:g} %: even at the slowest "
                   f"drying the crack statistics depend on the dynamics, by up to {100 * worst:.0f} % across zeta, "
                   "and every crack result of this workflow carries that dependence.")


def usable_range(ds: xr.Dataset, usable_max: float) -> xr.Dataset:
    """The study's dampings the crack studies can use: zeta <= usable_max."""
    dim = study_param_dim(ds)
    return ds.sel({dim: ds[dim].values <= usable_max})


def usable_range_text(result: dict, tolerance: float, usable_max: float, default: float) -> str:
    """One paragraph on :func:`damping_dependence` over the usable dampings (``result``, computed
    on :func:`usable_range`): each metric's spread there and the default zeta's deviation from the
    mean over those levels, so that no level outside the range drags the reference."""
    z = list(result["zeta"])
    if len(z) < 2:
        return (f"Over the dampings the crack studies can use (zeta <= {usable_max:g}) the study ran "
                f"{'one level' if z else 'no level'}{f' (zeta = {z[0]:g})' if z else ''}: nothing to compare there.")
    parts, at_default = [], []
    for m, r in result["metrics"].items():
        parts.append(f"{m} up to {100 * r['max_deviation']:.1f} %")
        if default in z:
            k = z.index(default)
            lo, hi = r["deviation_ci_low"][k], r["deviation_ci_high"][k]
            ci = f" [{100 * lo:+.1f}, {100 * hi:+.1f}]" if np.isfinite(lo) else ""
            at_default.append(f"{m} {100 * r['deviation'][k]:+.1f} %{ci}")
    verdict = {True: f"within {100 * tolerance:g} % at every level", False: f"outside {100 * tolerance:g} % at "
               "some level", None: f"undecided at {100 * tolerance:g} % (intervals straddle it)"}[result["within"]]
    text = (f"Over the dampings the crack studies can use (zeta <= {usable_max:g}: the fundamental mode is not "
            f"overdamped; the levels {' / '.join(f'{v:g}' for v in z)}), each level's deviation from the mean over "
            f"those levels (paired by seed) reaches {', '.join(parts)}: {verdict}.")
    if at_default:
        text += f" The default zeta = {default:g} deviates from that mean by " + "; ".join(at_default) + "."
    else:
        text += f" The default zeta = {default:g} is not among the levels run."
    return text
