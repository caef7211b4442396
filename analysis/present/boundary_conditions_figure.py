"""Figure boundary_conditions: crack statistics against a restraint parameter the paper does not
give (dlsm.analysis.study.boundary_conditions); one row per study, one panel per metric, seed
means with 95 % CIs (log axis where the levels span more than a factor of 10)."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dlsm.analysis.present.figure_io import save_figure


def boundary_conditions_figure(result: list[dict], out_stem):
    return save_figure(draw_boundary_conditions_figure(result), out_stem)


def draw_boundary_conditions_figure(result: list[dict]) -> Figure:
    cols = max(len(r["trends"]) for r in result)
    fig = Figure(figsize=(3.2 * cols, 2.9 * len(result)), layout="constrained")
    axes = np.atleast_2d(fig.subplots(len(result), cols, squeeze=False))
    for i, r in enumerate(result):
        for j in range(cols):
            ax = axes[i, j]
            if j >= len(r["trends"]):
                ax.set_visible(False)
                continue
            metric, t = list(r["trends"].items())[j]
            x = t["levels"]
            err = np.nan_to_num(np.vstack([t["mean"] - t["ci_low"], t["ci_high"] - t["mean"]]))
            ax.errorbar(x, t["mean"], yerr=err, fmt="o-", capsize=3)
            positive = x[x > 0]
            if len(positive) > 1 and positive.max() / positive.min() > 10:
                ax.set_xscale("symlog", linthresh=positive.min())
            name = ".".join(r["parameter"].split(".")[-2:])
            unit = " (Pa)" if r["parameter"].endswith("strength") else ""
            ax.set(xlabel=name + unit, title=f"{r['study']}: {metric}\np = {t['p']:.2g} (unadjusted)")
            ax.title.set_fontsize(8)
    return fig
