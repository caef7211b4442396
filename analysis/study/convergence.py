"""Convergence with the particle spacing d (mesh objectivity, claim C8).

A result is a property of the soil only if it stops changing as the lattice is refined. Each scene
of the convergence study runs at several spacings in the fracture-energy law (softening springs, a
random field of weak bonds with a length in metres) and in paper mode (brittle springs, bond-scale
white noise), with the same seeds; a scene may add controls beside the law (``CONTROLS``: air entry
switched off, or the drying-process model), reported with the law and not decided on.
:func:`convergence` gives, per scene, law and metric, the mean
and 95 % CI at each d, the relative change between the two finest spacings, and the coarsest d
whose mean is within the tolerance of the finest (the cheapest spacing that statistic allows).

Besides the dataset variables, the metric ``dissipated_per_crack_area_J_m2`` is the energy the
softening springs dissipated (the run's final ``dissipated_energy``) over the crack area (network
length x thickness): G_f when every crack of the network has fully opened (0 in paper mode, whose
brittle springs release their energy into the dynamics instead).
"""
from __future__ import annotations

import json

from pathlib import Path

import numpy as np
import xarray as xr

from dlsm.analysis.study.aggregate import study_param_dim
from dlsm.analysis.study.statistics import (equivalence_verdict, mean_confidence_interval,
                                            paired_relative_change_interval, pairs_to_decide)
from dlsm.dataset import load_run

DISSIPATED = "dissipated_per_crack_area_J_m2"
DECIDED = "law"  # the mode C8 decides on; "paper" is reported beside it
CONTROLS = ("no_air_entry", "process")  # the law with air entry off; the law in the drying-process model
MODES = (DECIDED, "paper", *CONTROLS)
MODE_LABELS = {"law": "fracture-energy law", "paper": "paper mode", "no_air_entry": "the law with air entry off",
               "process": "the law in the drying-process model"}
MODE_SHORT = {"law": "law", "paper": "paper", "no_air_entry": "air entry off", "process": "drying process"}


def no_crack(per_metric: dict) -> bool:
    """Whether a mode's results ({metric: metric_convergence}) hold no crack at any spacing: every
    mean zero, or undefined (a mean width or an energy per crack area without cracks)."""
    return bool(per_metric) and all(np.all(np.nan_to_num(np.asarray(r["mean"], dtype=float)) == 0)
                                    for r in per_metric.values())


def _dissipated_per_crack_area(ds: xr.Dataset) -> np.ndarray:
    """(spacing, seed) grid of the final dissipated energy over the crack area, from the run files."""
    dim = study_param_dim(ds)
    paths = np.asarray(ds.run_path.transpose(dim, "seed").values).astype(str)
    length = np.asarray(ds["net_total_length_m"].transpose(dim, "seed").values, dtype=np.float64)
    out = np.full(paths.shape, np.nan)
    for idx, p in np.ndenumerate(paths):
        if not p or not Path(p).is_file() or not length[idx] > 0:
            continue
        run = load_run(p)
        energy = float(run.dissipated_energy.values[-1]) if "dissipated_energy" in run else np.nan
        out[idx] = energy / (length[idx] * float(run.attrs["domain_thickness"]))
    return out


def metric_grid(ds: xr.Dataset, metric: str) -> np.ndarray:
    """A metric of a study dataset as a (spacing, seed) array (NaN where absent)."""
    if metric == DISSIPATED:
        return _dissipated_per_crack_area(ds)
    dim = study_param_dim(ds)
    if metric not in ds:
        return np.full((ds.sizes[dim], ds.sizes["seed"]), np.nan)
    return np.asarray(ds[metric].transpose(dim, "seed").values, dtype=np.float64)


def observed_order(spacing, mean) -> tuple[float, float]:
    """(order p, Richardson limit) from the three finest spacings h1 < h2 < h3 at a constant ratio
    r (within 2 %): p = ln((m3 - m2) / (m2 - m1)) / ln r and m1 + (m1 - m2) / (r^p - 1); NaN when the
    spacings are not geometric or the differences do not shrink monotonically (no asymptotic range)."""
    d, m = np.asarray(spacing, float), np.asarray(mean, float)
    if d.size < 3 or not np.all(np.isfinite(m[:3])):
        return np.nan, np.nan
    r = d[1] / d[0]
    if abs(d[2] / d[1] / r - 1.0) > 0.02 or r <= 1.0:
        return np.nan, np.nan
    e21, e32 = m[1] - m[0], m[2] - m[1]
    if e21 == 0 or e32 / e21 <= 1.0:  # same sign and shrinking towards the finest spacing
        return np.nan, np.nan
    p = float(np.log(e32 / e21) / np.log(r))
    return p, float(m[0] - e21 / (r**p - 1.0))


def metric_convergence(spacing, grid: np.ndarray, tolerance: float, family: int = 1) -> dict:
    """Means over seeds by spacing and how they converge.

    Returns
    -------
    dict
        ``spacing`` (ascending), ``mean``, ``ci_low``, ``ci_high``, ``n`` (per spacing),
        ``change_finest`` (|mean at the second finest / mean at the finest - 1|; NaN when the
        finest mean is 0 or missing), ``coarsest_within`` (the largest spacing whose mean, and
        every finer one's, is within ``tolerance`` of the finest; NaN when none),
        ``change_signed`` (mean at the second finest / mean at the finest - 1), ``change_ci_low`` /
        ``change_ci_high`` (95 % t interval of the signed change of the second finest from the
        finest, paired by seed: each seed's random field is the same at every d), ``within`` (True:
        that interval lies within +-tolerance; False: the Bonferroni interval at 1 - 0.05 /
        ``family`` lies wholly outside it, so that one of ``family`` intervals cannot refute by
        chance; None: undecided), ``seeds_to_decide`` (the pairs either interval would need to
        decide if the observed change and the paired differences' spread held:
        statistics.pairs_to_decide), ``order`` and
        ``richardson_limit`` (:func:`observed_order` of the three finest spacings' means).
    """
    d = np.asarray(spacing, dtype=np.float64)
    order = np.argsort(d)
    d, grid = d[order], np.asarray(grid, dtype=np.float64)[order]
    st = mean_confidence_interval(grid, axis=1)
    finest = st["mean"][0]
    with np.errstate(invalid="ignore", divide="ignore"):
        rel = np.abs(st["mean"] / finest - 1.0) if np.isfinite(finest) and finest != 0 else np.full(d.size, np.nan)
    change = float(rel[1]) if d.size > 1 else np.nan
    # The change's interval, paired by seed, and the verdict: within the tolerance (95 %), outside
    # it (the family-wise Bonferroni interval wholly outside), or undecided (too few seeds).
    none = {"change": np.nan, "ci_low": np.nan, "ci_high": np.nan, "sd": np.nan}
    interval = paired_relative_change_interval(grid[0], grid[1]) if d.size > 1 else none
    wide = (paired_relative_change_interval(grid[0], grid[1], 1 - 0.05 / max(family, 1)) if d.size > 1 else none)
    verdict = equivalence_verdict(interval["ci_low"], interval["ci_high"], tolerance)
    if verdict is False:
        verdict = False if equivalence_verdict(wide["ci_low"], wide["ci_high"], tolerance) is False else None
    coarsest = np.nan
    for k in range(d.size):
        if np.all(rel[: k + 1] <= tolerance):
            coarsest = float(d[k])
        else:
            break
    return {"spacing": d, "mean": st["mean"], "ci_low": st["ci_low"], "ci_high": st["ci_high"], "n": st["n"],
            "change_finest": change, "change_signed": interval["change"], "change_ci_low": interval["ci_low"],
            "change_ci_high": interval["ci_high"], "change_sd": interval["sd"], "within": verdict,
            "coarsest_within": coarsest,
            "seeds_to_decide": pairs_to_decide(interval["change"], interval["sd"], tolerance, family),
            **dict(zip(("order", "richardson_limit"), observed_order(d, st["mean"])))}


def convergence(datasets: dict, scenes: dict, metrics, tolerance: float) -> dict:
    """Convergence of every metric of every scene, in the law and in paper mode.

    Parameters
    ----------
    datasets : dict of str -> xarray.Dataset
        Study datasets by study name (dims (spacing, seed)).
    scenes : dict
        Scene name -> {"law": study, "paper": study} and optionally the controls of ``CONTROLS``
        (the workflow config's ``convergence.scenes``).
    metrics : sequence of str
        Dataset variables (or ``dissipated_per_crack_area_J_m2``).
    tolerance : float
        Relative change allowed between the two finest spacings (C8).

    Returns
    -------
    dict
        scene -> mode (``MODES``: "law", "paper", a control) -> metric -> :func:`metric_convergence`;
        missing studies are left out. Every mode's verdicts use the family of the law's intervals
        (scenes x metrics), the ones C8 decides on together.
    """
    out = {}
    family = len(scenes) * len(metrics)
    for scene, pair in scenes.items():
        for law in MODES:
            ds = datasets.get(pair.get(law))
            if ds is None:
                continue
            d = np.asarray(ds[study_param_dim(ds)].values, dtype=np.float64)
            out.setdefault(scene, {})[law] = {m: metric_convergence(d, metric_grid(ds, m), tolerance, family)
                                              for m in metrics}
    return out


def write_convergence_json(results: dict, path) -> Path:
    """``results`` (``{"main": convergence(...), "fresh": the same on the fresh twins, or None}``)
    as JSON (arrays as lists, NaN kept), written atomically: the one computation of the study,
    which the figure, the table and the claims all read (rule convergence)."""
    from dlsm.atomic import write_text_atomic

    def plain(v):
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        return v.tolist() if isinstance(v, (np.ndarray, np.generic)) else v

    return write_text_atomic(path, json.dumps(plain(results)))


def read_convergence_json(path) -> dict:
    """:func:`write_convergence_json`'s results, lists back as float arrays."""
    def arrays(v):
        if isinstance(v, dict):
            return {k: arrays(x) for k, x in v.items()}
        return np.asarray(v, dtype=np.float64) if isinstance(v, list) else v

    return arrays(json.loads(Path(path).read_text()))


def write_convergence_table(result: dict, path) -> Path:
    """The convergence numbers as CSV (scene, law, metric, spacing_m, mean, ci_low, ci_high, n,
    change, change_ci_low, change_ci_high, within_tolerance, coarsest_within_m; change: the paired
    relative change from the finest to the second finest spacing, signed, as its interval), written
    atomically."""
    from dlsm.atomic import write_csv_atomic

    rows = []
    for scene, laws in result.items():
        for law, per in laws.items():
            for m, r in per.items():
                for k, d in enumerate(r["spacing"]):
                    rows.append([scene, law, m, f"{d:g}", f"{r['mean'][k]:.6g}", f"{r['ci_low'][k]:.6g}",
                                 f"{r['ci_high'][k]:.6g}", int(r["n"][k]), f"{r['change_signed']:.4g}",
                                 f"{r['change_ci_low']:.4g}", f"{r['change_ci_high']:.4g}",
                                 "undecided" if r["within"] is None else r["within"],
                                 f"{r['coarsest_within']:g}"])
    return write_csv_atomic(path, ["scene", "law", "metric", "spacing_m", "mean", "ci_low", "ci_high", "n",
                                   "change", "change_ci_low", "change_ci_high", "within_tolerance",
                                   "coarsest_within_m"], rows)
