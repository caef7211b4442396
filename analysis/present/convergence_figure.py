"""Figure convergence: crack statistics against the particle spacing d, the fracture-energy law
beside paper mode (dlsm.analysis.study.convergence), one row per scene, one column per metric."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from dlsm.analysis.present.figure_io import save_figure
from dlsm.analysis.study.convergence import MODE_LABELS, MODE_SHORT, no_crack

MM = 1e3
STYLE = {mode: (fmt, color, MODE_LABELS[mode] + detail) for mode, fmt, color, detail in
         (("law", "o-", "C0", " (softening, random field)"), ("paper", "s--", "C3", " (brittle, white noise)"),
          ("no_air_entry", "^:", "C2", " (only springs fail)"),
          ("process", "D-.", "C1", " (moisture field, van Genuchten air entry)"))}


def convergence_figure(result: dict, out_stem, tolerance: float) -> list[Path]:
    """Write the figure of :func:`draw_convergence_figure` as ``out_stem.pdf`` and ``.png``."""
    return save_figure(draw_convergence_figure(result, tolerance), out_stem)


def draw_convergence_figure(result: dict, tolerance: float) -> Figure:
    """Mean and 95 % CI over seeds against d (log axis) for each law; the title of each panel
    gives each law's change between the two finest spacings (C8 allows ``tolerance``)."""
    scenes = list(result)
    metrics = list(next(iter(next(iter(result.values())).values()))) if scenes else []
    fig = Figure(figsize=(3.3 * max(len(metrics), 1), 2.9 * max(len(scenes), 1) + 0.6), layout="constrained")
    axes = np.atleast_2d(fig.subplots(max(len(scenes), 1), max(len(metrics), 1), squeeze=False))
    for i, scene in enumerate(scenes):
        for j, metric in enumerate(metrics):
            ax = axes[i, j]
            changes = []
            for law, (fmt, color, label) in STYLE.items():
                r = result[scene].get(law, {}).get(metric)
                if r is None:
                    continue
                err = np.nan_to_num(np.vstack([r["mean"] - r["ci_low"], r["ci_high"] - r["mean"]]))
                drawn = ax.errorbar(r["spacing"] * MM, r["mean"], yerr=err, fmt=fmt, color=color, capsize=3,
                                    mfc="none" if law == "paper" else color, label=label)
                drawn.lines[0].set_gid(f"{law}:{scene}:{metric}")
                order = r.get("order", np.nan)
                name = MODE_SHORT[law]
                if no_crack({metric: r}) and no_crack(result[scene][law]):
                    changes.append(f"{name}: no crack")
                    continue
                changes.append((f"{name} {100 * r['change_finest']:.0f} %" if np.isfinite(r["change_finest"])
                                else f"{name} n/a") + (f" (order {order:.2g})" if np.isfinite(order) else ""))
            ax.set_xscale("log")
            ticks = sorted({float(v) for law in result[scene].values() for v in law[metric]["spacing"] * MM})
            ax.set_xticks(ticks, [f"{v:g}" for v in ticks])
            ax.minorticks_off()
            ax.set_xlabel("particle spacing d (mm)")
            ax.set_ylabel(metric, fontsize=8)
            # one line per law: side by side they run into the next panel's title
            ax.set_title(f"{scene}: {metric}\nchange at the finest d:\n" + "\n".join(changes), fontsize=8)
    if scenes and metrics:
        handles = {}  # every mode once, whichever scene has it (the controls run on one scene)
        for ax in axes.flat:
            for h, label in zip(*ax.get_legend_handles_labels()):
                handles.setdefault(label, h)
        fig.legend(handles=list(handles.values()), loc="outside lower center", ncols=2, fontsize=8)
    fig.suptitle(f"Convergence with the particle spacing (C8: the 95 % interval of the law's change between the two "
                 f"finest d within +-{100 * tolerance:g} %); mean and 95 % CI over seeds", fontsize=10)
    return fig
