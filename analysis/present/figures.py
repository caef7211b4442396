"""The paper's Figures 3 and 8-11, one function per figure, from run files and study datasets.

Every function takes run files (NetCDF, one per simulation) and/or an aggregated study dataset
(dims (<param>, seed), one variable per crack metric), writes ``out_stem.pdf`` and
``out_stem.png`` and returns both paths; ``draw_figNN`` builds the same figure without saving it
(what the tests inspect). Plan views show the particles at their final (deformed)
positions, the top layer of 3D runs, with the broken springs drawn as red segments between their
deformed end particles, so open cracks appear as gaps crossed by red lines; over them, the crack
network of the run (dlsm.analysis.crack_network, as the per-run ``net_*`` metrics measure it) in
blue, with its junctions marked by type (T, Y, X). Crack counts, densities, cells, junction types
and angles are the crack network's (``net_*``); the broken springs (graph_*) are damage.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr
from matplotlib.collections import LineCollection
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure

from dlsm.analysis.measure.crack_network import CrackNetwork
from dlsm.analysis.measure.first_crack import first_crack
from dlsm.analysis.measure.junction_null import is_t_junction
from dlsm.analysis.measure.run_metrics import run_bonds, run_domain, run_events, run_network
from dlsm.analysis.measure.top_layer import top_layer
from dlsm.analysis.present.figure_io import save_figure
from dlsm.analysis.study.aggregate import listed_runs, study_param_dim
from dlsm.analysis.study.statistics import mean_confidence_interval
from dlsm.analysis.study.sweep_trend import trend as seed_trend
from dlsm.dataset import load_run
from dlsm.soil_calibration import GS

MM = 1e3  # m -> mm
PERCENT = 100.0
STRAIN_COLORS = {"length": "C0", "width": "C1", "height": "C2", "volume": "C3"}
#: Junction types of the crack network: marker and colour on the maps, colour of the bars.
JUNCTION_STYLE = {"T": ("s", "k"), "Y": ("^", "C2"), "X": ("D", "m")}
CRACK_COLOR = "C0"


def junction_types(net: CrackNetwork) -> np.ndarray:
    """Type of each junction of a crack network ('T', 'Y', 'X'; '' for a degree-3 node whose
    three directions could not be fitted, which crack_network leaves uncounted), by its rule:
    degree >= 4 is X, degree 3 is T when a pair of its branches is near straight
    (junction_null.is_t_junction), else Y."""
    out = np.full(net.junction_degrees.shape, "", dtype="<U1")
    sets = np.asarray(net.junction_angle_sets_deg, dtype=np.float64).reshape(-1, 3)
    fitted = np.isfinite(sets).all(axis=1)
    out[net.junction_degrees >= 4] = "X"
    three = (net.junction_degrees == 3) & fitted
    t = three & is_t_junction(np.nan_to_num(sets), net.settings["t_angle_deg"])
    out[t] = "T"
    out[three & ~t] = "Y"
    return out


def network_title(net: CrackNetwork, sep: str = " ") -> str:
    """The crack-network numbers of a map's title: segments, cells, T/Y/X junctions, density
    (``sep`` between the counts and the junctions, e.g. a line break in narrow panels)."""
    return (f"{counted(net.n_segments, 'crack segment')}, {counted(net.n_cells, 'cell')},{sep}"
            f"T/Y/X {net.n_T}/{net.n_Y}/{net.n_X}, {net.density_per_m:.0f} 1/m")


def counted(n: int, noun: str) -> str:
    """'1 cell', '3 cells'."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


def draw_network(ax, net: CrackNetwork, legend: bool = True) -> None:
    """The crack network on a plan view (mm): the crack drawing (images["crack"], the opened
    cracks at the analysis pixel size, in the deformed configuration) and the junctions by type."""
    mask = net.images["crack"]
    ny, nx = mask.shape
    px = net.settings["pixel_m"] * MM
    ax.imshow(np.ma.masked_where(~mask, mask.astype(float)), origin="lower", extent=(0, nx * px, 0, ny * px),
              cmap=ListedColormap([CRACK_COLOR]), vmin=0, vmax=1, alpha=0.55, interpolation="nearest",
              rasterized=True, gid="crack_network", zorder=1.5)
    types = junction_types(net)
    for kind, (marker, color) in JUNCTION_STYLE.items():
        xy = net.junction_positions_m[types == kind] * MM
        ax.plot(xy[:, 0], xy[:, 1], marker, ls="None", ms=7, mfc="none", mec=color, mew=1.6, zorder=3,
                gid=f"junctions:{kind}", label=f"{kind} junctions" if legend else None)


def draw_plan(ax, ds: xr.Dataset, mark_first_crack: bool = False, network: CrackNetwork | None = None) -> int:
    """Plan view of a run's final state: deformed particles and broken springs, and the crack network.

    Parameters
    ----------
    ax : matplotlib Axes
    ds : xarray.Dataset
        A run; 3D runs are shown by their top layer.
    mark_first_crack : bool
        Mark the midpoint of the first broken spring with a star.
    network : CrackNetwork, optional
        The run's crack network (:func:`run_network`), drawn over the view (:func:`draw_network`).

    Returns
    -------
    int
        Broken springs drawn.
    """
    x0, u, bonds = ds.x0.values, ds.displacement.values, run_bonds(ds)
    broken = ds.bond_broken.values.astype(bool)
    d, (lx, ly) = float(ds.attrs["spacing"]), run_domain(ds)
    layer = top_layer(x0, bonds, broken, d)
    xy = (x0 + u)[layer.particle_index, :2] * MM
    ax.scatter(xy[:, 0], xy[:, 1], s=1.0, c="0.75", lw=0, rasterized=True, gid=f"particles:{d * MM!r}")
    seg = xy[layer.bonds[layer.broken]]
    ax.add_collection(LineCollection(seg, colors="red", linewidths=0.5, alpha=0.8, rasterized=True,
                                     label="broken springs (damage)"))
    if network is not None:
        draw_network(ax, network)
    ax.plot(np.array([0, lx, lx, 0, 0]) * MM, np.array([0, 0, ly, ly, 0]) * MM, ":", color="0.3",
            lw=0.6, label="initial outline")
    if mark_first_crack:
        fc = first_crack(run_events(ds), x0, bonds, (lx, ly))
        if fc["first_crack_bond"] >= 0:
            mid = (x0 + u)[bonds[fc["first_crack_bond"]], :2].mean(axis=0) * MM
            ax.plot(mid[0], mid[1], "*", ms=12, mfc="gold", mec="k", label="first crack")
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    return int(layer.broken.sum())


def draw_seed_trend(ax, ds: xr.Dataset, metric: str, scale: float, xlabel: str, ylabel: str,
                    where=None) -> dict:
    """A metric against the swept parameter: each seed as a dot, mean with its 95 % CI as bars.

    Parameters
    ----------
    ax : matplotlib Axes
    ds : xarray.Dataset
        Study dataset with dims (<param>, seed).
    metric : str
        Variable to plot.
    scale : float
        Factor from the parameter's unit to the plotted one (e.g. 100 for %).
    xlabel, ylabel : str
        Axis labels (with units).
    where : callable, optional
        ``where(param_values) -> bool mask`` of the parameter values used in the trend test.

    Returns
    -------
    dict
        :func:`dlsm.analysis.study.sweep_trend.trend` of the metric along the parameter (over the
        selected values): Page's test with seeds as blocks, as the sweep reuses its seeds.
    """
    dim = study_param_dim(ds)
    da = ds[metric].transpose(dim, "seed")
    x, y = da[dim].values.astype(np.float64), da.values.astype(np.float64)
    st = mean_confidence_interval(y, axis=1)
    for j in range(y.shape[1]):
        ax.plot(x * scale, y[:, j], "o", ms=3, color="0.6", alpha=0.7, label="single seeds" if j == 0 else None)
    err = np.vstack([st["mean"] - st["ci_low"], st["ci_high"] - st["mean"]])
    ax.errorbar(x * scale, st["mean"], yerr=err, fmt="s-", color="C0", capsize=3,
                label=f"mean, 95 % CI ({int(st['n'].max(initial=0))} seeds)")
    keep = np.ones(x.size, bool) if where is None else np.asarray(where(x), bool)
    trend = seed_trend(ds.isel({dim: np.flatnonzero(keep)}), metric)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7, title=f"Page's trend test, seeds as blocks: p = {trend['p']:.2g}\n"
              f"per-seed Spearman rho {trend['rho']:.2f} (n = {trend['n_seeds']} seeds)", title_fontsize=7)
    return trend


def draw_control_trend(ax, control: xr.Dataset, metric: str, scale: float) -> dict:
    """The r = 0 control study of a sweep beside its trend (:func:`draw_seed_trend`): mean and
    95 % CI per swept value as open markers. Returns :func:`mean_confidence_interval`."""
    dim = study_param_dim(control)
    da = control[metric].transpose(dim, "seed")
    x, y = da[dim].values.astype(np.float64), da.values.astype(np.float64)
    st = mean_confidence_interval(y, axis=1)
    err = np.vstack([st["mean"] - st["ci_low"], st["ci_high"] - st["mean"]])
    ax.errorbar(x * scale, st["mean"], yerr=np.nan_to_num(err), fmt="o--", mfc="none", color="C3", capsize=3,
                gid=f"control:{metric}", label=f"r = 0 control, mean ({int(st['n'].max(initial=0))} seeds)")
    ax.legend(fontsize=7, title=ax.get_legend().get_title().get_text() if ax.get_legend() else None,
              title_fontsize=7)
    return st


def _strains(ds: xr.Dataset) -> dict[str, np.ndarray]:
    """Shrinkage strains of a run (positive = shortening); height and volume in 3D only."""
    out = {"length": ds.strain_length.values, "width": ds.strain_width.values}
    h = ds.strain_height.values
    if int(ds.attrs["dim"]) == 3 and np.isfinite(h).any():
        out["height"] = h
        out["volume"] = 1 - (1 - out["length"]) * (1 - out["width"]) * (1 - h)
    return out


def fig03(run_paths, out_stem) -> list[Path]:
    """Paper Fig 3: shrinkage strains against water content in free drying.

    Length, width, height and volumetric strain (eps_v = 1 - (1-eL)(1-eW)(1-eH); 2D runs have
    length and width only) of each run as thin lines, against w in %, the w axis inverted so
    drying runs left to right; with the saturation line eps_v = 1 - (1 + Gs w)/(1 + Gs w0),
    Gs = 27.1 / 9.81 (Table 1), and the calibration point (eps_v^f at w_f; w0, w_f and eps_v^f
    from the run's scene).

    Parameters
    ----------
    run_paths : sequence of path or xarray.Dataset
        Free-drying runs (e.g. seeds).
    out_stem : Path
        Output path without suffix.

    Returns
    -------
    list of Path
        [pdf, png].
    """
    return save_figure(draw_fig03(run_paths), out_stem)


def draw_fig03(run_paths) -> Figure:
    """The figure of :func:`fig03`, not saved."""
    runs = [load_run(p) for p in run_paths]
    if not runs:
        raise ValueError("run_paths: expected at least one run")
    fig = Figure(figsize=(6.4, 4.8), layout="constrained")
    ax = fig.add_subplot()
    for k, ds in enumerate(runs):
        for name, eps in _strains(ds).items():
            ax.plot(ds.w.values * PERCENT, eps * PERCENT, lw=0.8, alpha=0.8, color=STRAIN_COLORS[name],
                    label=f"{name} strain" if k == 0 else None)
    attrs = runs[0].attrs
    w0 = float(attrs["scene.drying.w0"])
    wf, evf = float(attrs["scene.drying.w_final"]), float(attrs["scene.drying.eps_v_final"])
    w_min = min(float(np.nanmin(ds.w.values)) for ds in runs)
    w = np.linspace(min(w_min, wf), w0, 200)
    ax.plot(w * PERCENT, (1 - (1 + GS * w) / (1 + GS * w0)) * PERCENT, "k--", lw=1,
            label=f"saturation line (Gs = {GS:.2f}, w0 = {w0 * PERCENT:.1f} %)")
    ax.plot(wf * PERCENT, evf * PERCENT, "k*", ms=11, label=f"calibration: eps_v = {evf:g} at w = {wf * PERCENT:g} %")
    ax.invert_xaxis()
    ax.set_xlabel("water content w (%)  [axis inverted: drying runs left to right]")
    ax.set_ylabel("shrinkage strain (%)  [positive = shortening]")
    ax.set_title(f"Paper Fig. 3: free drying strains against water content ({len(runs)} runs)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def fig08(run_path, out_stem, exaggeration: float = 5.0) -> list[Path]:
    """Paper Fig 8: the free bar at its first and last saved frame.

    Particles at x0 + exaggeration * displacement, coloured by the true displacement magnitude;
    plan view (x-y) and, for 3D runs, side view (x-z).

    Parameters
    ----------
    run_path : path or xarray.Dataset
        A free-drying run with at least two frames.
    out_stem : Path
        Output path without suffix.
    exaggeration : float
        Displacement magnification of the drawing (stated in the title).

    Returns
    -------
    list of Path
        [pdf, png].
    """
    return save_figure(draw_fig08(run_path, exaggeration), out_stem)


def draw_fig08(run_path, exaggeration: float = 5.0) -> Figure:
    """The figure of :func:`fig08`, not saved."""
    ds = load_run(run_path)
    x0 = ds.x0.values
    frames = ds.frame_displacement.values.astype(np.float64)
    steps, last = ds.frame_step.values, frames.shape[0] - 1
    lo, hi = x0.min(axis=0) * MM, x0.max(axis=0) * MM
    pad = 2 * float(ds.attrs["spacing"]) * MM
    views = [(1, "y (mm)")] + ([(2, "z (mm)")] if x0.shape[1] == 3 else [])
    ratios = [max((hi[j] - lo[j] + 2 * pad) / (hi[0] - lo[0] + 2 * pad), 0.06) for j, _ in views] * 2
    fig = Figure(figsize=(8.0, 0.9 + 6.0 * sum(ratios) + 0.5 * len(ratios)), layout="constrained")
    axes = fig.subplots(len(ratios), 1, gridspec_kw={"height_ratios": ratios}, sharex=True)
    umax = float(np.linalg.norm(frames, axis=-1).max()) * MM or 1.0  # the scale of the norm it colours
    for row, (k, letter) in enumerate(((0, "a"), (last, "b"))):
        x = (x0 + exaggeration * frames[k]) * MM
        mag = np.linalg.norm(frames[k], axis=1) * MM
        for v, (j, ylabel) in enumerate(views):
            ax = axes[row * len(views) + v]
            sc = ax.scatter(x[:, 0], x[:, j], s=1.0, c=mag, vmin=0, vmax=umax, cmap="viridis", lw=0,
                            rasterized=True, gid=f"particles:{float(ds.attrs['spacing']) * MM!r}")
            ax.set_xlim(lo[0] - pad, hi[0] + pad)
            ax.set_ylim(lo[j] - pad, hi[j] + pad)
            ax.set_aspect("equal")
            ax.set_ylabel(ylabel)
            view = "plan" if j == 1 else "side"
            ax.set_title(f"({letter}) {view} view, frame {k + 1} of {last + 1} (step {int(steps[k])})", fontsize=9)
    axes[-1].set_xlabel("x (mm)")
    fig.colorbar(sc, ax=axes, label="|displacement| (mm), true scale", shrink=0.8)
    fig.suptitle(f"Paper Fig. 8: free shrinking bar, first and last frame\n(positions x0 + {exaggeration:g} x "
                 f"displacement; {int(ds.bond_broken.values.sum())} broken springs)", fontsize=10)
    return fig


def _map_panels(fig: Figure, runs: dict, titles: dict, specs: list, networks: dict, mark_first_crack: bool = False,
                sep: str = "\n", head_sep: str = " ") -> None:
    """Plan views of several runs with their crack networks, one per subplot spec (in order);
    each title gives the network's numbers (:func:`network_title`) and the broken springs."""
    for k, ((key, ds), spec) in enumerate(zip(runs.items(), specs)):
        ax = fig.add_subplot(spec)
        n = draw_plan(ax, ds, mark_first_crack, network=networks[key])
        ax.set_title(f"{titles[key]}:{head_sep}{network_title(networks[key], head_sep)};{sep}{n} broken springs "
                     "(damage)", fontsize=8)
        if k == 0:
            fig.legend(handles=ax.get_legend_handles_labels()[0], fontsize=7, loc="outside lower center",
                       ncols=6)


def _letter(k: int) -> str:
    return "abcdefghijklmnopqrstuvwxyz"[k]


def fig09(run_paths_by_ratio: dict, dataset_path, out_stem, network_settings: dict | None = None) -> list[Path]:
    """Paper Fig 9: crack maps of the constrained bar by random ratio, and crack count against r.

    Maps (with the crack network) are ordered by increasing r > 0, then r = 0 last (the paper's
    panels a-e); the last panel shows the crack count net_n_segments (crack segments between
    nodes, CIAS) over seeds (dots), mean and 95 % CI, and Page's trend test over r > 0 (seeds as
    blocks).

    Parameters
    ----------
    run_paths_by_ratio : dict of float -> path or Dataset
        One run per random ratio (fraction) to map.
    dataset_path : path or xarray.Dataset
        The study dataset (dims (random_ratio, seed)).
    out_stem : Path
        Output path without suffix.
    network_settings : dict, optional
        Settings of crack_network (the workflow config's ``crack_network:``; default its DEFAULTS).

    Returns
    -------
    list of Path
        [pdf, png].
    """
    return save_figure(draw_fig09(run_paths_by_ratio, dataset_path, network_settings), out_stem)


def draw_fig09(run_paths_by_ratio: dict, dataset_path, network_settings: dict | None = None) -> Figure:
    """The figure of :func:`fig09`, not saved."""
    keys = sorted(r for r in run_paths_by_ratio if r > 0) + [r for r in run_paths_by_ratio if r == 0]
    runs = {r: load_run(run_paths_by_ratio[r]) for r in keys}
    titles = {r: f"({_letter(k)}) r = {r * PERCENT:g} %" for k, r in enumerate(keys)}
    n = len(keys)
    fig = Figure(figsize=(8.0, 1.7 * n + 3.2), layout="constrained")
    grid = fig.add_gridspec(n + 2, 1)
    _map_panels(fig, runs, titles, [grid[k, 0] for k in range(n)], {r: run_network(ds, network_settings) for r, ds in runs.items()},
                sep=" ")
    ax = fig.add_subplot(grid[n:, 0])
    draw_seed_trend(ax, load_run(dataset_path), "net_n_segments", PERCENT, "random ratio r (%)",
                    "crack segments (net_n_segments)", where=lambda x: x > 0)
    ax.set_title(f"({_letter(n)}) cracks against random ratio (trend test over r > 0)", fontsize=9)
    fig.suptitle("Paper Fig. 9: constrained bar, crack maps by random ratio", fontsize=11)
    return fig


def _pooled_angles(networks) -> tuple[np.ndarray, np.ndarray]:
    """All junction angles (three per degree-3 node) and the smallest angle of each degree-3
    node, pooled over crack networks, degrees."""
    every = [np.zeros(0)] + [net.junction_angles_deg for net in networks]
    smallest = [np.zeros(0)] + [net.junction_angle_sets_deg[np.isfinite(net.junction_angle_sets_deg[:, 0]), 0]
                                for net in networks]
    return np.concatenate(every), np.concatenate(smallest)


def _dataset_runs(ds: xr.Dataset) -> list[str]:
    """Existing run files listed in a study dataset's run_path."""
    return [p for p in listed_runs(ds) if Path(p).is_file()]


def fig10(run_paths, dataset_path, out_stem, network_settings: dict | None = None, control=None) -> list[Path]:
    """Paper Fig 10: four plate crack maps with the first crack marked, junction angles and types.

    Each map shows the run's crack network (junctions by type) and its numbers in the title:
    crack segments, cells, T/Y/X junctions and crack density. The histogram pools the junction
    angles of the crack networks of every run of the dataset (its ``run_path``; the mapped runs
    when those files are missing), all angles filled and the smallest angle of each degree-3
    junction as an outline, with 90, 120 and 180 degree reference lines. The last panel: T, Y and
    X junctions per run (net_n_T, net_n_Y, net_n_X of the dataset; bars the mean, dots the runs),
    with the mean cells (net_n_cells) and crack density (net_density_per_m) in its title.

    Parameters
    ----------
    run_paths : sequence of path or Dataset
        Plate runs to map (the first four are drawn).
    dataset_path : path or xarray.Dataset
        The plate study dataset.
    out_stem : Path
        Output path without suffix.
    network_settings : dict, optional
        Settings of crack_network (the workflow config's ``crack_network:``; default its DEFAULTS).
    control : path or xarray.Dataset, optional
        The r = 0 control study of the plate (config ``controls: fig10``): its junctions per run
        drawn beside (open bars) and its cells and density in the title.

    Returns
    -------
    list of Path
        [pdf, png].
    """
    return save_figure(draw_fig10(run_paths, dataset_path, network_settings, control), out_stem)


def draw_fig10(run_paths, dataset_path, network_settings: dict | None = None, control=None) -> Figure:
    """The figure of :func:`fig10`, not saved."""
    sources = list(run_paths)[:4]
    runs = {k: load_run(p) for k, p in enumerate(sources)}
    networks = {k: run_network(ds, network_settings) for k, ds in runs.items()}
    titles = {k: f"({_letter(k)}) run {k + 1}" for k in runs}
    fig = Figure(figsize=(12.0, 7.2), layout="constrained")
    grid = fig.add_gridspec(2, 3)
    _map_panels(fig, runs, titles, [grid[0, 0], grid[0, 1], grid[1, 0], grid[1, 1]], networks, True)
    ds = load_run(dataset_path)
    mapped = {str(p): networks[k] for k, p in enumerate(sources) if not isinstance(p, xr.Dataset)}
    listed = _dataset_runs(ds)
    pooled = [mapped[p] if p in mapped else run_network(load_run(p), network_settings) for p in listed] or list(networks.values())
    every, smallest = _pooled_angles(pooled)
    ax = fig.add_subplot(grid[0, 2])
    bins = np.arange(0, 361, 10)
    ax.hist(every, bins=bins, color="0.7", label=f"all junction angles ({every.size})")
    ax.hist(smallest, bins=bins, histtype="step", color="C0", lw=1.5,
            label=f"smallest angle per junction ({smallest.size})")
    for ref, style in ((90, "--"), (120, ":"), (180, "-.")):
        ax.axvline(ref, color="k", ls=style, lw=1, label=f"{ref} degrees")
    ax.set_xlim(0, 270)
    ax.set_xlabel("angle between crack branches (degrees)")
    ax.set_ylabel("count")
    ax.set_title(f"({_letter(len(runs))}) junction angles of the crack networks, {len(pooled)} runs", fontsize=9)
    ax.legend(fontsize=7)
    ax = fig.add_subplot(grid[1, 2])
    draw_junction_types(ax, ds)
    title = (f"({_letter(len(runs) + 1)}) junctions per run; means: {_mean(ds, 'net_n_cells'):.3g} cells, "
             f"{_mean(ds, 'net_density_per_m'):.3g} 1/m")
    if control is not None:
        ctrl = load_run(control)
        draw_junction_types(ax, ctrl, control=True)
        title += (f"\nr = 0 control (open): {_mean(ctrl, 'net_n_cells'):.3g} cells, "
                  f"{_mean(ctrl, 'net_density_per_m'):.3g} 1/m")
    ax.set_title(title, fontsize=9)
    fig.suptitle("Paper Fig. 10: plate crack patterns (top surface), crack network and first crack marked",
                 fontsize=11)
    return fig


def _mean(ds: xr.Dataset, var: str) -> float:
    """Mean of a dataset variable over its runs (NaN cells left out)."""
    v = np.asarray(ds[var].values, dtype=np.float64)
    return float(np.nanmean(v)) if np.isfinite(v).any() else float("nan")


def draw_junction_types(ax, ds: xr.Dataset, control: bool = False) -> dict:
    """Bars: mean T, Y and X junctions per run of a study dataset (net_n_T, net_n_Y, net_n_X);
    dots: each run. A control study (``control``) is drawn as open bars to the right of each.
    Returns {type: mean}."""
    means = {}
    shift, width = (0.2, 0.4) if control else (0.0, 0.8)
    for k, kind in enumerate(JUNCTION_STYLE):
        v = np.asarray(ds[f"net_n_{kind}"].values, dtype=np.float64).ravel()
        v = v[np.isfinite(v)]
        means[kind] = float(v.mean()) if v.size else float("nan")
        if control:
            ax.bar(k + shift, means[kind], width, fill=False, edgecolor=JUNCTION_STYLE[kind][1], hatch="//",
                   gid=f"control_junctions:{kind}", label="r = 0 control" if k == 0 else None)
        else:
            ax.bar(k, means[kind], width, color=JUNCTION_STYLE[kind][1], alpha=0.6, gid=f"junctions:{kind}")
        ax.plot(np.full(v.size, k + shift), v, "o", ms=3, color="0.3",
                label="single runs" if k == 0 and not control else None)
    ax.set_xticks(range(len(JUNCTION_STYLE)), [f"{kind} (net_n_{kind})" for kind in JUNCTION_STYLE])
    ax.set_ylabel("junctions per run")
    ax.legend(fontsize=7)
    return means


def fig11(run_paths_by_spacing: dict, dataset_path, out_stem, network_settings: dict | None = None,
          control=None) -> list[Path]:
    """Paper Fig 11: plate crack maps by particle size; crack count, density, cells and junction
    types against d.

    Each map shows the run's crack network and its numbers in the title. The trend panels show,
    against d, the crack network's segments (net_n_segments, the CIAS crack count), crack density
    (net_density_per_m) and cells (net_n_cells), each seed as a dot with the mean and 95 % CI, and
    the mean T, Y and X junctions per run (net_n_T, net_n_Y, net_n_X). The r = 0 control study
    (``control``), when given, is drawn in each trend panel as open markers.

    Parameters
    ----------
    run_paths_by_spacing : dict of float -> path or Dataset
        One run per particle spacing d (m) to map; drawn from the largest d down.
    dataset_path : path or xarray.Dataset
        The particle-size study dataset (dims (spacing, seed), spacing in m).
    out_stem : Path
        Output path without suffix.
    network_settings : dict, optional
        Settings of crack_network (the workflow config's ``crack_network:``; default its DEFAULTS).
    control : path or xarray.Dataset, optional
        The r = 0 control study of the sweep (config ``controls: fig11``, dims (spacing, seed)).

    Returns
    -------
    list of Path
        [pdf, png].
    """
    return save_figure(draw_fig11(run_paths_by_spacing, dataset_path, network_settings, control), out_stem)


#: The trend panels of Fig 11: (dataset variable, axis label).
FIG11_TRENDS = (("net_n_segments", "crack segments (net_n_segments)"),
                ("net_density_per_m", "crack density (net_density_per_m, 1/m)"),
                ("net_n_cells", "cells (net_n_cells)"))


def draw_fig11(run_paths_by_spacing: dict, dataset_path, network_settings: dict | None = None,
               control=None) -> Figure:
    """The figure of :func:`fig11`, not saved."""
    keys = sorted(run_paths_by_spacing, reverse=True)
    runs = {d: load_run(run_paths_by_spacing[d]) for d in keys}
    titles = {d: f"({_letter(k)}) d = {d * MM:g} mm" for k, d in enumerate(keys)}
    panels = len(FIG11_TRENDS) + 1
    cols = int(np.lcm(max(len(keys), 1), panels))
    fig = Figure(figsize=(max(3.2 * len(keys), 3.2 * panels), 7.0), layout="constrained")
    grid = fig.add_gridspec(2, cols)
    w = cols // max(len(keys), 1)
    _map_panels(fig, runs, titles, [grid[0, k * w:(k + 1) * w] for k in range(len(keys))],
                {d: run_network(ds, network_settings) for d, ds in runs.items()}, head_sep="\n")
    ds = load_run(dataset_path)
    ctrl = load_run(control) if control is not None else None
    w = cols // panels
    for k, (metric, label) in enumerate(FIG11_TRENDS):
        ax = fig.add_subplot(grid[1, k * w:(k + 1) * w])
        draw_seed_trend(ax, ds, metric, MM, "particle spacing d (mm)", label)
        if ctrl is not None:
            draw_control_trend(ax, ctrl, metric, MM)
        ax.set_title(f"({_letter(len(keys) + k)}) {label.split(' (')[0]} against particle size", fontsize=9)
    ax = fig.add_subplot(grid[1, (panels - 1) * w:])
    dim = study_param_dim(ds)
    for kind, (marker, color) in JUNCTION_STYLE.items():
        mean = ds[f"net_n_{kind}"].transpose(dim, "seed").mean("seed").values
        ax.plot(ds[dim].values * MM, mean, marker + "-", color=color, label=f"{kind} (net_n_{kind})")
    ax.set_xlabel("particle spacing d (mm)")
    ax.set_ylabel("junctions per run (mean over seeds)")
    ax.legend(fontsize=7)
    ax.set_title(f"({_letter(len(keys) + panels - 1)}) junction types against particle size", fontsize=9)
    fig.suptitle("Paper Fig. 11: plate cracks for different particle sizes (crack network)", fontsize=11)
    return fig
