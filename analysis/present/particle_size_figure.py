"""Figure particle_size: Fig 11 twice (dlsm.analysis.study.particle_size). One panel per crack
metric: against the spacing d in paper mode, and against the heterogeneity's correlation length
l in the fracture-energy law at fixed d; seed means with 95 % CIs, log length axis."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dlsm.analysis.present.figure_io import save_figure

MM = 1e3
STYLE = {"paper": ("s--", "C3", "paper mode: spacing d"),
         "law": ("o-", "C0", "fracture-energy law: correlation length l (one d)")}


def particle_size_figure(result: dict, out_stem):
    return save_figure(draw_particle_size_figure(result), out_stem)


def draw_particle_size_figure(result: dict) -> Figure:
    metrics = list(result["paper"])
    fig = Figure(figsize=(3.4 * len(metrics), 3.3), layout="constrained")
    axes = np.atleast_1d(fig.subplots(1, len(metrics)))
    for ax, metric in zip(axes, metrics):
        for mode, (fmt, color, label) in STYLE.items():
            t = result[mode][metric]
            err = np.nan_to_num(np.vstack([t["mean"] - t["ci_low"], t["ci_high"] - t["mean"]]))
            ax.errorbar(t["levels"] * MM, t["mean"], yerr=err, fmt=fmt, color=color, capsize=3,
                        mfc="none" if mode == "paper" else color, label=f"{label} (p = {t['p']:.2g}, unadjusted)")
        ax.set_xscale("log")
        ax.set(xlabel="length (mm)", title=metric)
        ax.legend(fontsize=7)
    return fig
