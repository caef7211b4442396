"""Speed against error as a figure: the rows of dlsm.analysis.study.speed_error, drawn."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from dlsm.analysis.present.figure_io import save_figure
from dlsm.analysis.study.speed_error import METRICS, PROBES

#: Errors below this are drawn at it (log axis; the title says 1e-4).
ERROR_FLOOR = 1e-4


def plot(rows: list[dict], out_stem) -> list[Path]:
    """Wall time against error, one point per setting, one panel per metric, one colour per knob;
    the dotted line is 2 x the seed standard error of the reference (errors below it are noise).

    Written as ``out_stem.pdf`` and ``out_stem.png``; returns [pdf, png]."""
    return save_figure(draw_speed_error(rows), out_stem)


def draw_speed_error(rows: list[dict]) -> Figure:
    """The figure of :func:`plot`, not saved."""
    panels = {**METRICS, **PROBES}
    panels = {k: v for k, v in panels.items() if any(r["metric"] == k for r in rows)}
    ncol = 4
    nrow = math.ceil(len(panels) / ncol)
    fig = Figure(figsize=(4.0 * ncol, 3.3 * nrow))
    axes = fig.subplots(nrow, ncol, squeeze=False)
    knobs = sorted({r["knob"] for r in rows})
    for ax, (metric, label) in zip(axes.ravel(), panels.items()):
        for k, knob in enumerate(knobs):
            pts = [r for r in rows if r["knob"] == knob and r["metric"] == metric and not r["is_reference"]]
            if not pts:
                continue
            pts.sort(key=lambda p: p["wall_time_s"])
            ax.plot([p["wall_time_s"] for p in pts], [max(p["error"], ERROR_FLOOR) for p in pts], "o-",
                    color=f"C{k}", label=knob, ms=4)
            for p in pts:
                ax.annotate(f"{p['value']:g}", (p["wall_time_s"], max(p["error"], ERROR_FLOOR)), fontsize=6)
            sems = [2 * p["reference_sem"] for p in pts if np.isfinite(p["reference_sem"]) and p["reference_sem"] > 0]
            if sems:
                ax.axhline(max(sems), color=f"C{k}", lw=0.6, ls=":")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time per run (s)")
        ax.set_ylabel("error")
        ax.set_title(label, fontsize=9)
    for ax in axes.ravel()[len(panels):]:
        ax.axis("off")
    axes[0, 0].legend(fontsize=6)
    fig.suptitle("Speed against error, one point per setting (dotted: 2 x seed standard error of the "
                 "reference; errors below 1e-4 drawn at 1e-4)", fontsize=9)
    fig.tight_layout()
    return fig
