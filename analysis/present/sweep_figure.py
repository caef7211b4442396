"""Trend figure of any one-parameter study: crack statistics against the swept value (mean, 95 % CI).

The crack count and density are the crack network's (net_n_segments, net_density_per_m:
dlsm.analysis.crack_network); broken springs (graph_n_broken_bonds) are damage."""
from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure

from dlsm.analysis.present.figure_io import save_figure
from dlsm.analysis.study.aggregate import study_param_dim
from dlsm.analysis.study.statistics import mean_confidence_interval, trend_test
from dlsm.dataset import load_run

PANELS = [("net_n_segments", "crack segments (net_n_segments)"),
          ("net_density_per_m", "crack density [1/m] (net_density_per_m)"),
          ("graph_n_broken_bonds", "broken springs (damage)"), ("first_crack_w", "w at first crack")]


def sweep_figure(dataset_path, out_stem) -> list[Path]:
    """One panel per statistic of PANELS: every seed as a dot, mean with its 95 % CI, and the
    Spearman trend in the title; written as ``out_stem.pdf`` and ``out_stem.png``. Returns [pdf, png]."""
    return save_figure(draw_sweep_figure(dataset_path), out_stem)


def draw_sweep_figure(dataset_path) -> Figure:
    """The figure of :func:`sweep_figure`, not saved."""
    ds = load_run(dataset_path)
    dim = study_param_dim(ds)
    x = ds[dim].values
    fig = Figure(figsize=(4 * len(PANELS), 3.4))
    axes = fig.subplots(1, len(PANELS))
    for ax, (var, label) in zip(axes, PANELS):
        vals = ds[var].values
        stats = mean_confidence_interval(vals, axis=1)
        ax.plot(x.repeat(vals.shape[1]), vals.ravel(), ".", color="0.6", label="seeds")
        ax.errorbar(x, stats["mean"], yerr=[stats["mean"] - stats["ci_low"], stats["ci_high"] - stats["mean"]],
                    fmt="o-", capsize=3, label="mean, 95 % CI")
        t = trend_test(x.repeat(vals.shape[1]), vals.ravel())
        ax.set_title(f"{label}\nSpearman rho = {t['spearman_rho']:.2f}, p = {t['spearman_p']:.2g}", fontsize=9)
        ax.set_xlabel(dim)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"Sweep '{ds.attrs.get('study', '')}': {ds.attrs.get('swept', dim)}")
    fig.tight_layout()
    return fig
