"""One run at a glance (`dlsm plot RUN.nc`): its crack map with the crack network, beside its
drying series (shrinkage strains and broken springs against water content), drawn with the
figures' own code."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from dlsm.analysis.measure.run_metrics import run_network
from dlsm.analysis.present.figure_io import save_figure
from dlsm.analysis.present.figures import draw_plan, network_title
from dlsm.dataset import load_run


def run_figure(run_path, out_stem) -> list[Path]:
    """The crack map and the drying series of one run, as ``out_stem.pdf`` and ``out_stem.png``."""
    return save_figure(draw_run_figure(run_path), out_stem)


def draw_run_figure(run_path) -> Figure:
    """The figure of :func:`run_figure`, not saved."""
    ds = load_run(run_path)
    fig = Figure(figsize=(11, 4.2))
    plan, series = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.6, 1]})
    broken = int(ds.bond_broken.values.sum())
    net = run_network(ds) if broken else None
    draw_plan(plan, ds, mark_first_crack=True, network=net)
    handles, labels = plan.get_legend_handles_labels()
    if handles:  # what the marks mean: broken springs, the first crack, junctions by kind
        fig.legend(handles, labels, fontsize=7, loc="lower left", bbox_to_anchor=(0.02, 0.0),
                   ncol=min(len(handles), 5), frameon=False)  # below the map's axis label
    plan.set_xlabel("x [mm]")
    plan.set_ylabel("y [mm]")
    plan.set_title(f"{ds.attrs.get('scene.name', Path(run_path).stem)}: {broken} broken springs"
                   + (f"\n{network_title(net)}" if net is not None else ""), fontsize=9)
    w = ds.w.values
    for key in ("length", "width", "height"):
        v = ds[f"strain_{key}"].values
        if np.isfinite(v).any():
            series.plot(w, v, label=f"strain_{key}")
    series.plot(w, ds.eps_s.values, "k--", lw=0.8, label="eps_s (drying law)")
    series.set_xlabel("water content w [1]")
    series.set_ylabel("shrinkage strain [1]")
    series.invert_xaxis()  # drying runs from right to left
    if "n_broken" in ds:
        twin = series.twinx()
        twin.plot(w, ds.n_broken.values, color="C3", lw=0.8)
        twin.set_ylabel("broken springs", color="C3")
    series.legend(fontsize=7)
    series.set_title("drying series", fontsize=9)
    fig.tight_layout(rect=(0, 0.1 if handles else 0, 1, 1))
    return fig

