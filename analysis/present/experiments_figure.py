"""Figure experiments: the model against drying experiments (claims C9-C12).

(a) CIF over the drying, each run normalised by its final value, against water content, with the
stage bounds of C10 (Tang et al. 2011: three stages). (b) Junction count and network length, each
normalised, against the drying clock (C11: intersections stable before length). (c) Mean cell
area against layer thickness, log-log, with the fitted exponent and the published ones (C9: Ma et
al. 2019, 4/3; a spacing proportional to thickness, 2). (d) Per-run T share of the degree-3
junctions (C12: Goehring et al. 2010, first drying dominated by 90-degree joints), for the stages
study and the packings of the junction control.
"""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullLocator

from dlsm.analysis.present.figure_io import save_figure
from dlsm.analysis.study.thickness import REFERENCE_EXPONENTS


def experiments_figure(data: dict, out_stem):
    return save_figure(draw_experiments_figure(data), out_stem)


def draw_experiments_figure(data: dict) -> Figure:
    """``data``: ``histories`` (seed -> (history, clock steps); drying_stages.read_histories),
    ``runs`` (drying_stages.per_run), ``fraction`` (C10's), ``thickness`` (h [m] -> per-seed mean cell
    areas [m^2]) and ``fit`` (thickness.area_exponent of it), ``t_shares`` (label -> per-run T
    shares), ``t_null`` (C12's null: ``t_null`` and, measured through the pipeline, its interval
    ``t_null_low``, ``t_null_high``). Missing parts leave their panel with a note."""
    fig = Figure(figsize=(13.5, 3.4), layout="constrained")
    ax = fig.subplots(1, 4)
    hist, runs, f = data.get("histories") or {}, data.get("runs") or [], data.get("fraction", 0.1)
    for seed, (h, _) in sorted(hist.items()):
        final = h[data.get("metric", "cif")][-1]
        if final > 0:
            ax[0].plot(100 * h["w"], h[data.get("metric", "cif")] / final, "-", lw=0.8, alpha=0.7)
    for key, style in (("w_lo", ":"), ("w_hi", "--")):
        vals = [r[key] for r in runs if np.isfinite(r.get(key, np.nan))]
        if vals:
            ax[0].axvline(100 * np.mean(vals), color="k", ls=style, lw=0.8,
                          label=f"mean w at {f:g}" if key == "w_lo" else f"mean w at {1 - f:g}")
    ax[0].invert_xaxis()
    ax[0].set(xlabel="water content w (%)", ylabel=f"{data.get('metric', 'cif')} / final",
              title="(a) stages of cracking (C10)")
    if hist:
        ax[0].legend(fontsize=7)
    for key, color, label in (("n_junctions", "C1", "junctions"), ("total_length_m", "C0", "network length")):
        for i, (seed, (h, clock)) in enumerate(sorted(hist.items())):
            if h[key][-1] > 0:
                ax[1].plot(clock / clock[-1], h[key] / h[key][-1], color=color, lw=0.8, alpha=0.6,
                           label=label if i == 0 else None)
    ax[1].set(xlabel="drying clock / end of the run", ylabel="value / final", title="(b) junctions and length (C11)")
    if hist:
        ax[1].legend(fontsize=7)
    thick, fit = data.get("thickness") or {}, data.get("fit") or {}
    for hval, areas in sorted(thick.items()):
        a = np.asarray(areas, float)
        a = a[np.isfinite(a) & (a > 0)]
        ax[2].plot(np.full(a.size, hval * 1e3), a * 1e6, "o", color="C0", mfc="none")
    b = fit.get("exponent", np.nan)
    if np.isfinite(b):
        hs = np.array(sorted(thick)) * 1e3
        means = np.array([fit["by_thickness"][h][1] for h in sorted(thick)]) * 1e6
        ok = np.isfinite(means) & (means > 0)
        h0, a0 = np.exp(np.mean(np.log(hs[ok]))), np.exp(np.mean(np.log(means[ok])))
        grid = np.linspace(hs.min(), hs.max(), 20)
        ax[2].plot(grid, a0 * (grid / h0) ** b, "k-",
                   label=f"fit b = {b:.2f} [{fit['ci_low']:.2f}, {fit['ci_high']:.2f}]")
        for (name, ref), style in zip(REFERENCE_EXPONENTS.items(), ("-.", "--", ":")):
            ax[2].plot(grid, a0 * (grid / h0) ** ref, color="C3", ls=style, label=f"b = {ref:.3g} ({name.split(' (')[0]})")
        ax[2].legend(fontsize=6)
    ax[2].set_xscale("log")
    ax[2].set_yscale("log")
    if thick:  # the thicknesses themselves as ticks, in plain numbers
        ax[2].set_xticks([h * 1e3 for h in sorted(thick)], [f"{h * 1e3:g}" for h in sorted(thick)])
        ax[2].xaxis.set_minor_locator(NullLocator())
    ax[2].set(xlabel="layer thickness h (mm)", ylabel="mean cell area (mm$^2$)", title="(c) cells against thickness (C9)")
    shares = data.get("t_shares") or {}
    for i, (label, v) in enumerate(shares.items()):
        v = np.asarray(v, float)
        v = v[np.isfinite(v)]
        ax[3].plot(np.full(v.size, i) + np.linspace(-0.1, 0.1, v.size), v, "o", mfc="none")
        if v.size:
            ax[3].plot([i - 0.25, i + 0.25], [v.mean()] * 2, "k-")
    null = data.get("t_null") or {}
    if "t_null" in null:
        ax[3].axhline(null["t_null"], color="C3", ls="--", lw=0.8, label="random branch directions (C12 null)")
        if np.isfinite(null.get("t_null_low", np.nan)) and null["t_null_low"] < null["t_null_high"]:
            ax[3].axhspan(null["t_null_low"], null["t_null_high"], color="C3", alpha=0.12, lw=0,
                          label="its 95 % interval, measured through the pipeline")
    ax[3].set_xticks(range(len(shares)), list(shares), fontsize=7)
    ax[3].set(ylim=(0, 1), ylabel="T share of degree-3 junctions", title="(d) junction types (C12)")
    if "t_null" in null:
        ax[3].legend(fontsize=7)
    for a, empty in ((ax[0], not hist), (ax[1], not hist), (ax[2], not thick), (ax[3], not shares)):
        if empty:
            a.text(0.5, 0.5, "no data", ha="center", va="center", transform=a.transAxes)
    return fig
