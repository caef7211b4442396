"""Crack directions against the packing: do cracks follow the lattice's bond directions?

Per group of runs (a sweep point of a study: the packing study's regular and irregular packing,
each spacing of a regular 2D study, the 3D plates), the lattice harmonic of the crack chords'
directions (dlsm.analysis.measure.crack_orientation): 6-fold for the 2D plans (the hexagonal
lattice's bonds every 60 degrees; the irregular packing is measured the same way, as its
control), 4-fold for the 3D plates' top face (cubic lattice). Reported per group: the mean
amplitude with its t interval over seeds, how many runs exceed their own null's 95th percentile
(binomial test against the 5 % such a test gives when there is no preferred direction), and the
seed-mean histogram. The packing study's two packings are compared by a one-sided Mann-Whitney
test (H1: the regular packing's amplitude is larger).
"""
from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import xarray as xr

from .aggregate import study_param_dim
from .statistics import binomial_test, mann_whitney, mean_confidence_interval

HIST_PREFIX = "orient_hist_"


@dataclass
class OrientationGroup:
    study: str
    label: str          # e.g. "kind=irregular", "spacing=0.002", "" (a study with one point)
    packing: str        # hexagonal, irregular, cubic
    harmonic: int
    amplitudes: np.ndarray  # per run
    null95: np.ndarray      # per run
    hist: np.ndarray        # (runs, bins)
    summary: dict = field(default_factory=dict)

    @property
    def n(self) -> int:
        return int(np.isfinite(self.amplitudes).sum())


def _hist_keys(ds: xr.Dataset) -> list[str]:
    return sorted(k for k in ds.data_vars if k.startswith(HIST_PREFIX))


def _groups(study: str, ds: xr.Dataset, scene: dict) -> list[OrientationGroup]:
    dim = study_param_dim(ds)
    model = scene["geometry"]["model"]
    out = []
    for i in range(ds.sizes[dim]):
        point = ds.isel({dim: i})
        kind = str(point["kind"].values) if "kind" in point.coords else scene.get("packing", {}).get("kind", "regular")
        packing = "cubic" if model == "3d" else ("irregular" if kind == "irregular" else "hexagonal")
        k = 4 if model == "3d" else 6
        labels = [f"{c}={point[c].values.item():g}" if np.issubdtype(point[c].dtype, np.number)
                  else f"{c}={point[c].values.item()}"
                  for c in point.coords if c not in ("seed", "case") and point[c].ndim == 0]
        amp = point[f"orient_anisotropy_{k}"].values.astype(float)
        null = point[f"orient_anisotropy_{k}_null95"].values.astype(float)
        hist = np.stack([point[h].values.astype(float) for h in _hist_keys(ds)], axis=1)
        out.append(OrientationGroup(study, ", ".join(labels), packing, k, amp, null, hist))
    return out


def orientation_study(datasets: dict, scenes: dict, studies: list[str], packing_study: str | None) -> dict:
    """{groups: [OrientationGroup], comparison: dict | None} for the named studies (those with
    orient_* metrics); comparison: the packing study's regular against irregular."""
    groups = []
    for study in studies:
        ds = datasets[study]
        if "orient_anisotropy_6" not in ds:
            raise ValueError(f"study {study!r} has no crack-orientation metrics (orient_*): analyse it again")
        groups.extend(_groups(study, ds, scenes[study]))
    for g in groups:
        ci = mean_confidence_interval(g.amplitudes)
        finite = np.isfinite(g.amplitudes) & np.isfinite(g.null95)
        sig = int(np.sum(g.amplitudes[finite] > g.null95[finite]))
        g.summary = {"mean": float(ci["mean"]), "ci_low": float(ci["ci_low"]), "ci_high": float(ci["ci_high"]),
                     "n": int(ci["n"]), "n_significant": sig,
                     "binomial": binomial_test(sig, int(finite.sum()), 0.05),
                     "null95_mean": float(np.nanmean(g.null95)) if finite.any() else float("nan")}
    comparison = None
    if packing_study:
        reg = [g for g in groups if g.study == packing_study and g.packing == "hexagonal"]
        irr = [g for g in groups if g.study == packing_study and g.packing == "irregular"]
        if reg and irr:
            comparison = {"regular": reg[0], "irregular": irr[0],
                          "test": mann_whitney(reg[0].amplitudes, irr[0].amplitudes, "greater")}
    return {"groups": groups, "comparison": comparison}


def write_orientation_table(result: dict, path) -> None:
    """paper/orientation.csv: one row per group of runs."""
    from dlsm.atomic import write_text_atomic
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["study", "point", "packing", "harmonic", "n_runs", "amplitude_mean", "ci_low", "ci_high",
                "null95_mean", "runs_above_null95", "binomial_p_vs_5pct"])
    for g in result["groups"]:
        s = g.summary
        w.writerow([g.study, g.label, g.packing, g.harmonic, s["n"], f"{s['mean']:.4g}", f"{s['ci_low']:.4g}",
                    f"{s['ci_high']:.4g}", f"{s['null95_mean']:.4g}", s["n_significant"],
                    f"{s['binomial']['p']:.3g}"])
    write_text_atomic(Path(path), buf.getvalue())


def orientation_lines(result: dict) -> list[str]:
    """The report's paragraph on crack directions against the packing."""
    lines = ["Crack directions: the length-weighted directions of 10 mm chords along every crack "
             "branch; the lattice harmonic |<exp(i k theta)>| (k = 6 for the 2D plans, whose hexagonal "
             "lattice has bonds every 60 degrees; k = 4 for the 3D plates' cubic top face) is 0 for "
             "cracks with no preferred direction. A run is 'above null' when its amplitude exceeds the "
             "95th percentile of the same network with each branch turned by a random angle "
             "(figure orientation, paper/orientation.csv).", ""]
    lines += ["| study | point | packing | k | n | amplitude, mean [95 % CI] | null 95 % | runs above null | "
              "binomial p (H0: 5 %) |", "|---|---|---|---|---|---|---|---|---|"]
    for g in result["groups"]:
        s = g.summary
        lines.append(f"| {g.study} | {g.label or '-'} | {g.packing} | {g.harmonic} | {s['n']} | "
                     f"{s['mean']:.3f} [{s['ci_low']:.3f}, {s['ci_high']:.3f}] | {s['null95_mean']:.3f} | "
                     f"{s['n_significant']} of {s['n']} | {s['binomial']['p']:.2g} |")
    c = result["comparison"]
    if c:
        r, i, t = c["regular"].summary, c["irregular"].summary, c["test"]
        verdict_reg = ("prefer the lattice's directions" if r["binomial"]["p"] < 0.05
                       else "show no preference the test detects")
        verdict_irr = ("still prefer some directions" if i["binomial"]["p"] < 0.05
                       else "show no preferred direction (within the seed scatter)")
        lines += ["", f"On the same plate and seeds, cracks on the regular packing {verdict_reg} "
                      f"({r['n_significant']} of {r['n']} runs above null, 6-fold amplitude {r['mean']:.3f}); "
                      f"on the irregular packing they {verdict_irr} ({i['n_significant']} of {i['n']}, "
                      f"{i['mean']:.3f}). Regular above irregular: Mann-Whitney p = {t['p']:.2g} "
                      f"(n = {t['n_a']} + {t['n_b']})."]
    return lines
