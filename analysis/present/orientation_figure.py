"""Figure orientation: crack directions against the packing (dlsm.analysis.study.orientation).
Left: the packing study's direction histograms, regular against irregular (seed mean, band: one
standard deviation); right: every run's lattice score (the larger of its two lattice harmonics over
its own null's 97.5th percentile), one column per group of runs."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dlsm.analysis.present.figure_io import save_figure

COLORS = {"hexagonal": "C3", "irregular": "C0", "cubic": "C2"}


def orientation_figure(result: dict, out_stem):
    return save_figure(draw_orientation_figure(result), out_stem)


def draw_orientation_figure(result: dict) -> Figure:
    fig = Figure(figsize=(10.5, 3.8), layout="constrained")
    ax_h, ax_a = fig.subplots(1, 2, width_ratios=[1, 1.4])
    c = result["comparison"]
    shown = [c["regular"], c["irregular"]] if c else [g for g in result["groups"] if g.packing != "cubic"][:2]
    for g in shown:
        bins = g.hist.shape[1]
        centre = (np.arange(bins) + 0.5) * 180.0 / bins
        mean, sd = np.nanmean(g.hist, axis=0), np.nanstd(g.hist, axis=0)
        ax_h.plot(centre, mean, "o-", color=COLORS[g.packing], label=f"{g.packing} (n = {g.n})")
        ax_h.fill_between(centre, mean - sd, mean + sd, color=COLORS[g.packing], alpha=0.2)
        ax_h.axhline(1.0 / bins, color="0.5", lw=0.8, ls=":")
    for a in (0, 60, 120, 180):
        ax_h.axvline(a, color="C3", lw=0.5, alpha=0.4)
    ax_h.set(xlabel="crack direction (deg)", ylabel="length fraction per 10 deg bin", xlim=(0, 180),
             title="crack directions (lines: hexagonal bonds)")
    ax_h.legend(fontsize=8)
    labels = []
    for x, g in enumerate(result["groups"]):
        score = g.score
        jitter = np.linspace(-0.15, 0.15, max(len(score), 1))
        ax_a.plot(x + jitter, score, "o", color=COLORS[g.packing], mfc="none")
        labels.append(f"{g.study}: {g.packing}" if c and g.study == c["regular"].study
                      else (f"{g.study}: {g.label}" if g.label else g.study))
    ax_a.axhline(1.0, color="0.4", lw=0.8, ls="--")
    ax_a.set_xticks(range(len(labels)), labels, fontsize=7, rotation=30, ha="right")
    ax_a.set(ylabel="lattice score: amplitude / null 97.5 %",
             title="per run (above 1: prefers the lattice's directions)")
    ax_a.set_ylim(bottom=0)
    return fig
