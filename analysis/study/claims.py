"""The paper's claims C1-C7 (DESIGN.md section 7), each decided by a stated rule on the data.

Every claim gives one row: ``claim`` (id), ``statement`` (the claim and its decision rule),
``figure`` (where it is shown), ``holds`` (True / False, None when the data to decide it are
missing), ``measured`` (the numbers over seeds as one readable line), ``n_runs`` and the numbers
the decision used. Inputs are the aggregated study datasets (dims (<param>, seed), one variable
per crack metric) and, for C1, the free-drying run files.

Crack counts, lengths and densities are the crack network's (``net_*``: dlsm.analysis.crack_network,
cracks from openings at a physical pixel size); the graph_* counts are damage (broken-bond
fragments) and decide only C1, C2 and which runs ran. The metrics of each claim are fixed below,
before the data.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import xarray as xr

from dlsm.analysis.study.aggregate import study_param_dim
from dlsm.analysis.study.statistics import mean_confidence_interval, trend_test
from dlsm.atomic import atomic_write
from dlsm.dataset import load_run

#: Thresholds of the decision rules.
C1_MAX_STRAIN_ERROR = 0.005  # max |strain_length - eps_s| over the drying, free runs
C4_MIN_OFFSET = 0.1  # lower 95 % CI bound of the first crack's offset from the middle
C5_CORNER_DISTANCE = 0.25  # first crack to nearest corner / half diagonal
C5_CORNER_SHARE = 0.75  # share of plate runs whose first crack is near a corner
C5_ANGLE_RANGE = (80.0, 100.0)  # mean smallest junction angle, degrees
ALPHA = 0.05  # significance level of the trend tests

#: Metrics of the crack claims (fixed before the data). C3: the crack count and the total length,
#: whose ratio per run is the mean crack-segment length (the size of a crack).
C3_METRICS = {"count": "net_n_segments", "length": "net_total_length_m"}
#: C5: first-crack position and the junction-angle statistic of the rule (the crack network's
#: junction types are reported beside it, not decided on).
C5_METRICS = {"corner": "first_crack_corner_distance", "min_angle": "raster_junction_min_angle_mean_deg",
              "right_angle": "raster_frac_right_angle_junctions",
              "types": ("net_n_T", "net_n_Y", "net_n_X")}
#: C6: crack density decides, the crack count is reported beside it.
C6_METRICS = {"density": "net_density_per_m", "count": "net_n_segments"}

STATEMENTS = {
    "C1": ("fig03", "Free drying follows the calibrated strain curve and never cracks. Rule: in every free run "
           f"max |strain_length - eps_s| < {C1_MAX_STRAIN_ERROR} and no spring breaks."),
    "C2": ("fig09", "A homogeneous soil (random ratio r = 0) does not crack. Rule: every seed at r = 0 has "
           "graph_n_broken_bonds == 0."),
    "C3": ("fig09", "More heterogeneity gives more, smaller cracks. Rule: over the runs with r > 0, Spearman "
           f"rho({C3_METRICS['count']}, r) > 0 with p < {ALPHA} (crack segments of the crack network, the CIAS "
           f"crack count), and rho(mean crack-segment length {C3_METRICS['length']} / {C3_METRICS['count']}, "
           "r) < 0 (a restrained bar splits into pieces rather than cells, so cell areas do not measure size)."),
    "C4": ("fig09", "The first crack of the bar is not at its middle. Rule: over runs with a crack, the lower "
           "95 % CI bound of the mean first_crack_offset_from_middle (0 = middle, 1 = an end) exceeds "
           f"{C4_MIN_OFFSET}."),
    "C5": ("fig10", "Plate cracks start near a corner and meet at about right angles. Rule: first crack to "
           f"the nearest corner / half the diagonal < {C5_CORNER_DISTANCE} in at least "
           f"{C5_CORNER_SHARE:.0%} of the plate runs, and the mean smallest junction angle "
           f"({C5_METRICS['min_angle']}) within {C5_ANGLE_RANGE[0]:g}-{C5_ANGLE_RANGE[1]:g} degrees."),
    "C6": ("fig11", f"Smaller particles crack more. Rule: Spearman rho({C6_METRICS['density']}, spacing) < 0 "
           f"with p < {ALPHA} (crack length of the crack network per unit area)."),
    "C7": ("", "No spring breaks before air entry at that bond. Rule: frac_spring_after_water == 1 and "
           "n_spring_failures_intact_water == 0 in every run (with spring failures) of every dataset."),
}


def _g(x, digits: int = 3) -> str:
    """A number for the measured text: 3 significant digits, 'n/a' for NaN."""
    x = float(x)
    return "n/a" if not np.isfinite(x) else f"{x:.{digits}g}"


def _ci_text(st: dict) -> str:
    return f"mean {_g(st['mean'])} (95 % CI {_g(st['ci_low'])} to {_g(st['ci_high'])}, n = {int(st['n'])})"


def _row(claim: str, holds, measured: str, n_runs: int, **numbers) -> dict:
    figure, statement = STATEMENTS[claim]
    clean = {k: (v if isinstance(v, (int, np.integer)) else float(v)) for k, v in numbers.items()}
    return {"claim": claim, "statement": statement, "figure": figure,
            "holds": None if holds is None else bool(holds), "measured": measured, "n_runs": int(n_runs), **clean}


def _no_data(claim: str, why: str) -> dict:
    return _row(claim, None, f"no data: {why}", 0)


def _order(ds: xr.Dataset) -> tuple[str, str]:
    return study_param_dim(ds), "seed"


def _flat(ds: xr.Dataset, var: str) -> np.ndarray:
    """A variable of every run, flattened in (<param>, seed) order (NaN where absent)."""
    if var not in ds:
        return np.full(ds.sizes[study_param_dim(ds)] * ds.sizes["seed"], np.nan)
    return np.asarray(ds[var].transpose(*_order(ds)).values, dtype=np.float64).ravel()


def _param_flat(ds: xr.Dataset) -> np.ndarray:
    """The swept parameter's value of every run, in the order of :func:`_flat`."""
    dim = study_param_dim(ds)
    grid = np.broadcast_to(np.asarray(ds[dim].values, dtype=np.float64)[:, None], (ds.sizes[dim], ds.sizes["seed"]))
    return grid.ravel()


def _flat_paths(ds: xr.Dataset) -> list[str]:
    """run_path of every run, in the order of :func:`_flat` ('' where none)."""
    if "run_path" not in ds:
        return []
    return list(np.asarray(ds.run_path.transpose(*_order(ds)).values).ravel().astype(str))


def _ran(ds: xr.Dataset) -> np.ndarray:
    """Mask of the (param, seed) cells that hold a run."""
    return np.isfinite(_flat(ds, "graph_n_broken_bonds"))


def _free_run_checks(free_runs) -> tuple[np.ndarray, np.ndarray, list]:
    """max |strain_length - eps_s| and broken springs of each free run, and final eps_v (3D)."""
    err, broken, eps_v = [], [], []
    for src in free_runs:
        ds = load_run(src)
        diff = np.abs(ds.strain_length.values - ds.eps_s.values)
        diff = diff[np.isfinite(diff)]
        err.append(diff.max() if diff.size else np.nan)
        broken.append(float(ds.bond_broken.values.sum()))
        if int(ds.attrs["dim"]) == 3:
            e = [float(ds[f"strain_{k}"].values[-1]) for k in ("length", "width", "height")]
            eps_v.append((1 - (1 - e[0]) * (1 - e[1]) * (1 - e[2]), float(ds.attrs["scene.drying.eps_v_final"])))
    return np.array(err), np.array(broken), eps_v


def claim_c1(free: xr.Dataset | None, free_runs=()) -> dict:
    """C1 from the free runs' time series (or the free dataset's ``shrinkage_error_max``)."""
    runs = list(free_runs)
    if not runs and free is not None:
        runs = [p for p in _flat_paths(free) if p and Path(p).is_file()]
    if runs:
        err, broken, eps_v = _free_run_checks(runs)
    elif free is not None and "shrinkage_error_max" in free:
        ok = _ran(free)
        err, broken, eps_v = _flat(free, "shrinkage_error_max")[ok], _flat(free, "graph_n_broken_bonds")[ok], []
    else:
        return _no_data("C1", "no free-drying runs")
    if err.size == 0 or not np.isfinite(err).all():
        return _row("C1", None, f"no data: strain time series missing in {int(np.sum(~np.isfinite(err)))} runs",
                    err.size)
    holds = bool((err < C1_MAX_STRAIN_ERROR).all() and (broken == 0).all())
    text = (f"max |strain_length - eps_s| per run: largest {_g(err.max())}, mean {_g(err.mean())}; "
            f"broken springs: {int(broken.sum())} in total, runs with any: {int((broken > 0).sum())} of {err.size}")
    if eps_v:
        ev = np.array(eps_v)
        text += f"; final eps_v {_ci_text(mean_confidence_interval(ev[:, 0]))} vs calibrated {_g(ev[0, 1])}"
    return _row("C1", holds, text, err.size, strain_error_max=float(err.max()), n_broken_total=int(broken.sum()))


def claim_c2(bar: xr.Dataset | None) -> dict:
    """C2 on the bar study at random ratio 0."""
    if bar is None:
        return _no_data("C2", "no bar dataset")
    r, nb, ok = _param_flat(bar), _flat(bar, "graph_n_broken_bonds"), _ran(bar)
    sel = ok & (r == 0)
    if not sel.any():
        return _no_data("C2", "no run at random ratio 0")
    nb0 = nb[sel]
    text = (f"r = 0: broken springs per run {_ci_text(mean_confidence_interval(nb0))}, max {_g(nb0.max())}; "
            f"runs with no broken spring: {int((nb0 == 0).sum())} of {nb0.size}")
    return _row("C2", bool((nb0 == 0).all()), text, nb0.size, n_broken_max=float(nb0.max()))


def _per_param_text(ds: xr.Dataset, var: str, scale: float, unit: str) -> str:
    dim = study_param_dim(ds)
    da = ds[var].transpose(dim, "seed")
    st = mean_confidence_interval(da.values, axis=1)
    parts = [f"{_g(p * scale)} {unit}: {_g(m)} [{_g(lo)}, {_g(hi)}]"
             for p, m, lo, hi in zip(da[dim].values, st["mean"], st["ci_low"], st["ci_high"])]
    return "; ".join(parts)


def _mean_segment_length(ds: xr.Dataset) -> np.ndarray:
    """Mean crack-segment length of every run (C3_METRICS length / count; NaN with no segment)."""
    n, length = _flat(ds, C3_METRICS["count"]), _flat(ds, C3_METRICS["length"])
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(n > 0, length / np.where(n > 0, n, 1.0), np.nan)


def claim_c3(bar: xr.Dataset | None) -> dict:
    """C3: Spearman trends of crack count (up) and mean crack-segment length (down) with r > 0."""
    if bar is None:
        return _no_data("C3", "no bar dataset")
    count = C3_METRICS["count"]
    r, ok = _param_flat(bar), _ran(bar)
    sel = ok & (r > 0)
    cracks = trend_test(r[sel], _flat(bar, count)[sel])
    size = _mean_segment_length(bar)[sel]
    keep = np.isfinite(size)
    length = trend_test(r[sel][keep], size[keep])
    if not np.isfinite(cracks["spearman_rho"]):
        return _row("C3", None, f"no data: crack-count trend undefined (n = {cracks['n']} runs with r > 0, "
                    f"or a constant {count})", cracks["n"])
    more = cracks["spearman_rho"] > 0 and cracks["spearman_p"] < ALPHA
    if not more:
        holds = False
    else:  # undecided when the size trend is undefined (e.g. constant length)
        holds = bool(length["spearman_rho"] < 0) if np.isfinite(length["spearman_rho"]) else None
    text = (f"{count} vs r: Spearman rho = {_g(cracks['spearman_rho'])} (p = {_g(cracks['spearman_p'], 2)}); "
            f"mean crack-segment length ({C3_METRICS['length']} / {count}) vs r: rho = {_g(length['spearman_rho'])} "
            f"(p = {_g(length['spearman_p'], 2)}, n = {length['n']} runs with a segment); n = {cracks['n']} runs "
            f"with r > 0; mean {count} per run (95 % CI) by r: {_per_param_text(bar, count, 100, '%')}")
    return _row("C3", holds, text, cracks["n"], rho_cracks=cracks["spearman_rho"], p_cracks=cracks["spearman_p"],
                rho_crack_length=length["spearman_rho"], p_crack_length=length["spearman_p"])


def claim_c4(bar: xr.Dataset | None) -> dict:
    """C4: offset of the bar's first crack from its middle, over runs with a crack."""
    if bar is None:
        return _no_data("C4", "no bar dataset")
    off = _flat(bar, "first_crack_offset_from_middle")
    off = off[np.isfinite(off)]
    st = mean_confidence_interval(off)
    if st["n"] < 2:
        return _row("C4", None, f"no data: {int(st['n'])} runs with a crack (need 2)", int(st["n"]))
    text = (f"first_crack_offset_from_middle {_ci_text(st)} over runs with a crack; range {_g(off.min())} "
            f"to {_g(off.max())}")
    return _row("C4", bool(st["ci_low"] > C4_MIN_OFFSET), text, off.size, offset_mean=st["mean"],
                offset_ci_low=st["ci_low"], offset_ci_high=st["ci_high"])


def _corner_distance(plate: xr.Dataset) -> np.ndarray | None:
    """First crack to the nearest plan corner / half the diagonal, per run (NaN: no crack)."""
    if C5_METRICS["corner"] in plate:
        return _flat(plate, C5_METRICS["corner"])
    paths = _flat_paths(plate)
    x, y = _flat(plate, "first_crack_x_m"), _flat(plate, "first_crack_y_m")
    out = np.full(x.size, np.nan)
    for k, p in enumerate(paths):
        if not p or not np.isfinite(x[k]):
            continue
        if not Path(p).is_file():
            return None
        attrs = load_run(p).attrs
        lx, ly = float(attrs["domain_length"]), float(attrs["domain_width"])
        dist = min(np.hypot(x[k] - cx, y[k] - cy) for cx in (0, lx) for cy in (0, ly))
        out[k] = dist / (0.5 * np.hypot(lx, ly))
    return out if len(paths) else None


def claim_c5(plate: xr.Dataset | None) -> dict:
    """C5: first crack near a corner in most plate runs, junctions at about right angles."""
    if plate is None:
        return _no_data("C5", "no plate dataset")
    ok = _ran(plate)
    dist = _corner_distance(plate)
    if dist is None or not ok.any():
        return _no_data("C5", "first-crack positions or plate size missing")
    near = np.isfinite(dist[ok]) & (dist[ok] < C5_CORNER_DISTANCE)
    share = near.mean()
    ang = mean_confidence_interval(_flat(plate, C5_METRICS["min_angle"])[ok])
    right = mean_confidence_interval(_flat(plate, C5_METRICS["right_angle"])[ok])
    text = (f"first crack near a corner in {int(near.sum())} of {int(ok.sum())} runs "
            f"(corner distance / half diagonal {_ci_text(mean_confidence_interval(dist[ok]))}); "
            f"smallest junction angle ({C5_METRICS['min_angle']}) {_ci_text(ang)} degrees; share of right-angle "
            f"junctions {_ci_text(right)}")
    types = [np.nansum(_flat(plate, k)[ok]) for k in C5_METRICS["types"]]
    if all(k in plate for k in C5_METRICS["types"]):
        t, y, x = types
        text += (f"; crack-network junctions over the runs: T {int(t)}, Y {int(y)}, X {int(x)} "
                 f"(T share of degree-3 junctions {_g(t / (t + y)) if t + y > 0 else 'n/a'})")
    if ang["n"] == 0:
        return _row("C5", None, "no data: no junctions; " + text, int(ok.sum()), corner_share=share)
    in_range = C5_ANGLE_RANGE[0] <= ang["mean"] <= C5_ANGLE_RANGE[1]
    return _row("C5", bool(share >= C5_CORNER_SHARE and in_range), text, int(ok.sum()), corner_share=share,
                min_angle_mean_deg=ang["mean"], frac_right_angle_mean=right["mean"])


def claim_c6(sizes: xr.Dataset | None) -> dict:
    """C6: crack density falls with particle spacing."""
    if sizes is None:
        return _no_data("C6", "no particle-size dataset")
    density, count = C6_METRICS["density"], C6_METRICS["count"]
    d, ok = _param_flat(sizes), _ran(sizes)
    dens = trend_test(d[ok], _flat(sizes, density)[ok])
    cracks = trend_test(d[ok], _flat(sizes, count)[ok])
    if not np.isfinite(dens["spearman_rho"]):
        return _row("C6", None, f"no data: trend undefined (n = {dens['n']} runs, or a constant {density})",
                    dens["n"])
    text = (f"{density} vs spacing: Spearman rho = {_g(dens['spearman_rho'])} "
            f"(p = {_g(dens['spearman_p'], 2)}); {count} vs spacing: rho = {_g(cracks['spearman_rho'])} "
            f"(p = {_g(cracks['spearman_p'], 2)}); n = {dens['n']} runs; mean {density} (1/m, 95 % CI) by d: "
            f"{_per_param_text(sizes, density, 1e3, 'mm')}; mean {count} by d: "
            f"{_per_param_text(sizes, count, 1e3, 'mm')}")
    holds = dens["spearman_rho"] < 0 and dens["spearman_p"] < ALPHA
    return _row("C6", holds, text, dens["n"], rho_density=dens["spearman_rho"], p_density=dens["spearman_p"],
                rho_cracks=cracks["spearman_rho"], p_cracks=cracks["spearman_p"])


def claim_c7(datasets) -> dict:
    """C7 over every run of every dataset: no spring failure with its water bond still intact."""
    frac, intact, n_fail, n_runs = [], [], 0, 0
    for ds in datasets:
        ok = _ran(ds)
        n_runs += int(ok.sum())
        f, i = _flat(ds, "frac_spring_after_water")[ok], _flat(ds, "n_spring_failures_intact_water")[ok]
        tested = np.isfinite(f)
        frac.append(f[tested])
        intact.append(i[tested])
        s = _flat(ds, "n_spring_failures")[ok]
        n_fail += int(s[np.isfinite(s) & (s > 0)].sum())
    frac = np.concatenate(frac) if frac else np.zeros(0)
    intact = np.concatenate(intact) if intact else np.zeros(0)
    if frac.size == 0:
        return _row("C7", None, f"no data: no spring failed in the {n_runs} runs given", n_runs)
    bad = (frac < 1) | (intact > 0)
    text = (f"{frac.size} of {n_runs} runs have spring failures ({n_fail} in total); runs with a spring broken "
            f"while its water bond was intact: {int(bad.sum())}; smallest frac_spring_after_water {_g(frac.min())}; "
            f"springs broken with intact water bond: {int(intact[intact > 0].sum())}")
    return _row("C7", bool(not bad.any()), text, n_runs, frac_min=float(frac.min()), n_runs_violating=int(bad.sum()))


def evaluate_claims(free: xr.Dataset | None, bar: xr.Dataset | None, plate: xr.Dataset | None,
                    sizes: xr.Dataset | None, free_runs=(), all_datasets=()) -> list[dict]:
    """Decide claims C1-C7 from the study datasets.

    Parameters
    ----------
    free, bar, plate, sizes : xarray.Dataset or None
        Study datasets of the free bar (Fig 3), the constrained bar swept in random_ratio (Fig 9),
        the plate (Fig 10) and the plate swept in spacing (Fig 11); None when missing.
    free_runs : sequence of path or Dataset
        Free-drying run files for C1 (default: the free dataset's ``run_path``).
    all_datasets : sequence of xarray.Dataset
        Further datasets checked for C7 (with the four above).

    Returns
    -------
    list of dict
        One row per claim, C1 to C7 (module docstring; rules in each ``statement``).
    """
    named = [ds for ds in (free, bar, plate, sizes) if ds is not None]
    c7_sets = list({id(ds): ds for ds in [*named, *all_datasets]}.values())
    return [claim_c1(free, free_runs), claim_c2(bar), claim_c3(bar), claim_c4(bar), claim_c5(plate),
            claim_c6(sizes), claim_c7(c7_sets)]


def holds_text(holds) -> str:
    """'holds', 'does not hold' or 'no data'."""
    return "no data" if holds is None else ("holds" if holds else "does not hold")


def write_claims_csv(rows: list[dict], path) -> Path:
    """Write the claims table (claim, holds, figure, measured) as CSV, atomically.

    Parameters
    ----------
    rows : list of dict
        From :func:`evaluate_claims`.
    path : str or Path
        Output file; its folder is created.

    Returns
    -------
    Path
    """
    def write(tmp: Path) -> None:
        with open(tmp, "w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(["claim", "holds", "figure", "measured"])
            for row in rows:
                writer.writerow([row["claim"], holds_text(row["holds"]), row["figure"], row["measured"]])

    return atomic_write(path, write)
