"""Trend figure of any one-parameter study: crack statistics against the swept value.

Per swept value, each seed's run (grey dots) and the mean over seeds with its 95 % percentile
bootstrap interval (seeded; none with fewer than MIN_SEEDS_FOR_INTERVAL seeds), which stays within
the range of the runs, so a count's interval never goes below zero. The trend (Page's test with
seeds as blocks, as the sweep reuses its seeds at every value, and the per-seed Spearman rho) is
printed only with at least MIN_LEVELS swept values and MIN_RUNS runs; otherwise the panel says
"too few runs". The crack count and density are the crack network's (net_n_segments,
net_density_per_m: dlsm.analysis.crack_network); broken springs (graph_n_broken_bonds) are damage.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from dlsm import scene_schema
from dlsm.analysis.present.figure_io import save_figure
from dlsm.analysis.study.aggregate import study_param_dim
from dlsm.analysis.study.statistics import bootstrap_mean_interval
from dlsm.analysis.study.sweep_trend import trend as seed_trend
from dlsm.dataset import load_run

PANELS = [("net_n_segments", "crack segments [1] (net_n_segments)"),
          ("net_density_per_m", "crack density [1/m] (net_density_per_m)"),
          ("graph_n_broken_bonds", "broken springs [1] (damage)"), ("first_crack_w", "w at first crack [1]")]
MIN_SEEDS_FOR_INTERVAL = 3
MIN_LEVELS, MIN_RUNS = 3, 6
CAPTION = ("Crack statistics against the swept value: each seed's run (grey), the mean over seeds with its 95 % "
           f"percentile bootstrap interval (none with fewer than {MIN_SEEDS_FOR_INTERVAL} seeds), and the trend "
           f"where there are at least {MIN_LEVELS} swept values and {MIN_RUNS} runs: Page's test with seeds as blocks "
           "(two-sided p; the sweep reuses its seeds at every value) and the mean per-seed Spearman rho. With few "
           "seeds the percentile interval is close to the range of the runs, and Page's test has little power.")


def sweep_figure(dataset_path, out_stem) -> list[Path]:
    """One panel per statistic of PANELS (module docstring); written as ``out_stem.pdf`` and
    ``out_stem.png``. Returns [pdf, png]."""
    return save_figure(draw_sweep_figure(dataset_path), out_stem)


def axis_label(key: str, dim: str) -> str:
    """The swept key with its unit from the scene schema, e.g. 'material.tensile_strength [Pa]',
    and [1] for a dimensionless one (the schema's '-'); a key the schema does not know, none."""
    entry = scene_schema.lookup(key) if key else None
    unit = getattr(entry, "unit", None)
    return f"{key or dim}" + (f" [{'1' if unit == '-' else unit}]" if unit else "")


def draw_sweep_figure(dataset_path) -> Figure:
    """The figure of :func:`sweep_figure`, not saved."""
    ds = load_run(dataset_path)
    dim = study_param_dim(ds)
    x = np.asarray(ds[dim].values, dtype=float)
    swept = ds.attrs.get("swept", "")
    fig = Figure(figsize=(4 * len(PANELS), 3.6))
    axes = fig.subplots(1, len(PANELS))
    for ax, (var, label) in zip(axes, PANELS):
        vals = np.asarray(ds[var].transpose(dim, "seed").values, dtype=float)
        ax.plot(x.repeat(vals.shape[1]), vals.ravel(), ".", color="0.6", label="seeds")
        m, lo, hi = np.array([bootstrap_mean_interval(row, MIN_SEEDS_FOR_INTERVAL) for row in vals]).T
        has = np.isfinite(lo)
        ax.plot(x, m, "o-", label="mean")
        if has.any():
            ax.errorbar(x[has], m[has], yerr=[m[has] - lo[has], hi[has] - m[has]], fmt="none", capsize=3,
                        color="C0", label="95 % bootstrap interval")
        runs = np.isfinite(vals)
        n_runs, n_levels = int(runs.sum()), int(runs.any(axis=1).sum())
        if n_levels >= MIN_LEVELS and n_runs >= MIN_RUNS:
            t = seed_trend(ds, var)  # seeds as blocks: the sweep reuses its seeds at every value
            trend = f"Page p = {t['p']:.2g}, per-seed rho {t['rho']:.2f} (n = {t['n_seeds']} seeds)"
        else:
            trend = f"trend: too few runs ({n_runs} runs, {n_levels} values)"
        ax.set_title(f"{label}\n{trend}", fontsize=9)
        ax.set_xlabel(axis_label(swept if "," not in swept else "", dim))
    axes[0].legend(fontsize=7)
    fig.suptitle(f"Sweep '{ds.attrs.get('study', '')}': {swept or dim}")
    fig.tight_layout()
    return fig
