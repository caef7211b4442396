"""How the crack pattern scales with the layer thickness (claim C9): the power-law exponent b of
the mean cell area against the thickness h, A ~ h^b, over the plates of a thickness series.

Drying experiments give b = 4/3 for polygonal cracks in films of micron-sized particles (Ma,
Lowensohn & Burton 2019, arXiv:1807.06126: A_p = alpha h^(4/3)); a crack spacing proportional to
the thickness (Groisman & Kaplan 1994) gives b = 2; b = 1, an area proportional to the thickness,
is the alternative C9 must also tell apart."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.statistics import mean_confidence_interval

#: Reference exponents of the cell area against the thickness: the published ones and b = 1.
REFERENCE_EXPONENTS = {
    "area proportional to thickness (area ~ h)": 1.0,
    "Ma, Lowensohn & Burton 2019 (cell area ~ h^(4/3))": 4.0 / 3.0,
    "spacing proportional to thickness, Groisman & Kaplan 1994 (area ~ h^2)": 2.0,
}


def area_exponent(areas_by_thickness: dict, alpha: float = 0.05) -> dict:
    """The exponent b of A ~ h^b with seeds as the unit: per seed, the least-squares slope of
    ln(area) on ln(h) over the thicknesses it has a cell at; b is the mean over seeds, with its
    (1 - alpha) t interval over seeds. A thickness series reuses its seeds at every thickness, so
    the runs are not independent: a slope over all runs would count each seed once per thickness.

    Parameters
    ----------
    areas_by_thickness : dict
        Thickness [m] -> per-seed mean cell areas [m^2], aligned by seed (position k is the same
        seed at every thickness); NaN and non-positive values are runs without a cell.
    alpha : float
        1 - confidence of the interval.

    Returns
    -------
    dict
        exponent, ci_low, ci_high, n (seeds with a slope), n_runs, n_thicknesses, slopes (per
        seed), and per thickness its runs and mean area ('by_thickness': {h: (n, mean area)});
        NaN where no seed has a cell at two thicknesses (the interval also with one seed).
    """
    items = sorted((float(h), np.asarray(a, float).ravel()) for h, a in areas_by_thickness.items())
    if len({a.size for _, a in items}) > 1:
        raise ValueError("area_exponent: the per-thickness areas must be aligned by seed (the same length), got "
                         + ", ".join(f"h = {h:g}: {a.size}" for h, a in items))
    by, slopes = {}, []
    for h, a in items:
        v = a[np.isfinite(a) & (a > 0)]
        by[h] = (int(v.size), float(np.mean(v)) if v.size else np.nan)
    if items:
        h = np.log([t for t, _ in items])
        grid = np.array([a for _, a in items])  # (thickness, seed)
        for col in grid.T:
            ok = np.isfinite(col) & (col > 0)
            if ok.sum() >= 2 and np.ptp(h[ok]) > 0:
                slopes.append(float(np.polyfit(h[ok], np.log(col[ok]), 1)[0]))
    out = dict(exponent=np.nan, ci_low=np.nan, ci_high=np.nan, n=len(slopes), n_runs=sum(n for n, _ in by.values()),
               n_thicknesses=sum(1 for n, _ in by.values() if n), slopes=slopes, by_thickness=by)
    if slopes:
        ci = mean_confidence_interval(np.asarray(slopes), confidence=1 - alpha)
        out.update(exponent=float(ci["mean"]), ci_low=float(ci["ci_low"]), ci_high=float(ci["ci_high"]))
    return out


def plate_bound_exponent(fit: dict, plate_area: float) -> float:
    """The largest exponent a plate of ``plate_area`` [m^2] can show over the series of ``fit``
    (area_exponent): the thinnest plate's mean cell area grown to the whole plate at the thickest,
    ln(plate_area / A(h_min)) / ln(h_max / h_min); NaN without two thicknesses with a cell."""
    levels = sorted((h, a) for h, (n, a) in fit["by_thickness"].items() if n and np.isfinite(a) and a > 0)
    if len(levels) < 2 or not plate_area > 0:
        return float("nan")
    (h0, a0), (h1, _) = levels[0], levels[-1]
    return float(np.log(plate_area / a0) / np.log(h1 / h0))


def series_points(ds, scene: dict) -> list:
    """The (thickness [m], dataset) points of one thickness-series study: one per value where the
    study is swept in geometry.thickness (its dataset's ``thickness`` dimension, or a coordinate
    along ``case`` for a table of thickness rows), else the study's own thickness. ``ds`` None gives the scene's thickness with None."""
    own = float(scene["geometry"]["thickness"])
    if ds is None or "thickness" not in ds.coords:
        return [(own, ds)]
    if "thickness" in ds.dims:
        return [(float(h), ds.sel(thickness=[h])) for h in ds["thickness"].values]
    # a table study: thickness is a coordinate along `case` (with the values swept beside it)
    case = ds["thickness"].dims[0]
    return [(float(h), ds.isel({case: [i]})) for i, h in enumerate(ds["thickness"].values)]


def thickness_series_points(entries, datasets: dict, scenes: dict) -> list:
    """(thickness, study dataset, spacing, control dataset or None) of every point of the workflow
    config's ``thickness_series``; a swept control is matched to its study by thickness."""
    out = []
    for e in entries or []:
        scene = scenes[e["study"]]
        spacing = float(scene["geometry"]["spacing"])
        controls = {}
        if e.get("control"):
            controls = dict(series_points(datasets.get(e["control"]), scenes[e["control"]]))
        for h, ds in series_points(datasets.get(e["study"]), scene):
            out.append((h, ds, spacing, controls.get(h)))
    return out
