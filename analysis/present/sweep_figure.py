"""Trend figure of any one-parameter study: crack statistics against the swept value (mean, 95 % CI)."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import xarray as xr  # noqa: E402

from .statistics import mean_confidence_interval, trend_test  # noqa: E402

PANELS = [("graph_n_cracks", "cracks"), ("graph_n_broken_bonds", "broken springs"),
          ("graph_clod_area_mean_m2", "mean clod area [m$^2$]"), ("first_crack_w", "w at first crack")]


def sweep_figure(dataset_path, out_stem) -> list[Path]:
    with xr.open_dataset(dataset_path) as ds:
        ds = ds.load()
    dim = [d for d in ds.dims if d != "seed"][0]
    x = ds[dim].values
    fig, axes = plt.subplots(1, len(PANELS), figsize=(4 * len(PANELS), 3.4))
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
    out = [Path(f"{out_stem}.pdf"), Path(f"{out_stem}.png")]
    out[0].parent.mkdir(parents=True, exist_ok=True)
    for p in out:
        fig.savefig(p, dpi=150)
    plt.close(fig)
    return out
