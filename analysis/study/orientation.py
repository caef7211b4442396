"""Crack directions against the packing: do cracks follow the lattice's bond directions?

Per group of runs (a sweep point of a study: the packing study's regular and irregular packing,
each spacing of a regular 2D study, the 3D plates), the lattice harmonics of the crack chords'
directions (dlsm.analysis.measure.crack_orientation): k = 6 and 12 for the 2D plans (the
hexagonal lattice's bonds and facets; the irregular packing is measured the same way, as its
control), k = 4 and 8 for the 3D plates' top face (cubic lattice). A run is "above null" when
either harmonic exceeds its own null's 97.5th percentile (a 5 % test on two harmonics,
Bonferroni); its score is the larger of amplitude / null97.5 over the two. Reported per group:
the mean amplitudes with t intervals over seeds, how many runs are above null (binomial test
against the 5 % expected with no preferred direction) and the seed-mean histogram. The packing
study's two packings are compared on the score by a one-sided Mann-Whitney test (H1: the
regular packing's is larger).

The mould's walls run along x and y, which are lattice directions too (the hexagonal lattice's
bonds along x; the cubic lattice's axes), so a preference in a regular-lattice study alone may be
the mould's; the irregular packing in the same mould separates the two in 2D. The 3D plates have
no such control.
"""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import xarray as xr

from dlsm.analysis.measure.crack_orientation import LATTICE_HARMONICS

from dlsm.analysis.study.aggregate import study_param_dim
from dlsm.analysis.study.statistics import (binomial_test, bootstrap_mean_interval, mann_whitney,
                                            mean_confidence_interval)

HIST_PREFIX = "orient_hist_"


@dataclass
class OrientationGroup:
    study: str
    label: str          # e.g. "kind=irregular, jitter=0", "spacing=0.002", "" (one point)
    packing: str        # hexagonal, irregular, cubic
    amplitudes: dict    # harmonic k -> per-run amplitude
    null975: dict       # harmonic k -> per-run 97.5th percentile of the null
    hist: np.ndarray    # (runs, bins)
    summary: dict = field(default_factory=dict)

    @property
    def harmonics(self) -> tuple:
        return LATTICE_HARMONICS[self.packing]

    @property
    def score(self) -> np.ndarray:
        """Per run: max over the lattice's harmonics of amplitude / null97.5 (> 1: above null)."""
        return np.nanmax(np.stack([self.amplitudes[k] / self.null975[k] for k in self.harmonics]), axis=0)

    @property
    def n(self) -> int:
        return int(np.isfinite(self.score).sum())



def _amplitude_interval(values) -> dict:
    """Mean and 95 % percentile-bootstrap interval of harmonic amplitudes over runs: an amplitude
    lies in [0, 1], and the bootstrap's interval stays within the values' range (a t interval
    of small amplitudes reaches below zero)."""
    v = np.asarray(values, dtype=float)
    mean, low, high = bootstrap_mean_interval(v, min_n=2)
    return {"mean": mean, "ci_low": low, "ci_high": high, "n": int(np.isfinite(v).sum())}

def _label(point) -> str:
    parts = []
    for c in point.coords:
        if c in ("seed", "case") or point[c].ndim != 0:
            continue
        v = point[c].values.item()
        parts.append(f"{c}={v:g}" if isinstance(v, (int, float)) else f"{c}={v}")
    return ", ".join(parts)


def _groups(study: str, ds: xr.Dataset, scene: dict) -> list[OrientationGroup]:
    dim = study_param_dim(ds)
    model = scene["geometry"]["model"]
    hist_keys = sorted(k for k in ds.data_vars if k.startswith(HIST_PREFIX))
    out = []
    for i in range(ds.sizes[dim]):
        point = ds.isel({dim: i})
        kind = str(point["kind"].values) if "kind" in point.coords else scene.get("packing", {}).get("kind", "regular")
        packing = "cubic" if model == "3d" else ("irregular" if kind == "irregular" else "hexagonal")
        ks = LATTICE_HARMONICS[packing]
        amp = {k: point[f"orient_anisotropy_{k}"].values.astype(float) for k in ks}
        null = {k: point[f"orient_anisotropy_{k}_null975"].values.astype(float) for k in ks}
        hist = np.stack([point[h].values.astype(float) for h in hist_keys], axis=1)
        out.append(OrientationGroup(study, _label(point), packing, amp, null, hist))
    return out


def orientation_study(datasets: dict, scenes: dict, studies: list[str], packing_study: str | None) -> dict:
    """{groups: [OrientationGroup], comparison: dict | None} for the named studies (those with
    orient_* metrics); comparison: the packing study's regular against irregular."""
    groups = []
    for study in studies:
        ds = datasets[study]
        if "orient_anisotropy_12_null975" not in ds:
            raise ValueError(f"study {study!r} has no crack-orientation metrics (orient_*): analyse it again")
        groups.extend(_groups(study, ds, scenes[study]))
    for g in groups:
        score = g.score
        finite = np.isfinite(score)
        above = int(np.sum(score[finite] > 1.0))
        g.summary = {"n": int(finite.sum()), "n_above": above,
                     "binomial": binomial_test(above, int(finite.sum()), 0.05),
                     "amplitude": {k: _amplitude_interval(g.amplitudes[k]) for k in g.harmonics},
                     "null975": {k: float(np.nanmean(g.null975[k])) for k in g.harmonics}}
    comparison = None
    if packing_study:
        reg = [g for g in groups if g.study == packing_study and g.packing == "hexagonal"]
        irr = [g for g in groups if g.study == packing_study and g.packing == "irregular"]
        if not (reg and irr):
            raise ValueError(f"orientation.packing_study {packing_study!r} must have a regular and an "
                             "irregular packing (packing.kind) among its points")
        comparison = {"regular": reg[0], "irregular": irr[0],
                      "test": mann_whitney(reg[0].score, irr[0].score, "greater"),
                      "metrics": _packing_effects(datasets[packing_study])}
    return {"groups": groups, "comparison": comparison}


# The crack statistics compared between the two packings (does the packing change the answer?).
EFFECT_METRICS = ("net_n_cells", "net_density_per_m", "net_cif", "net_n_junctions")


def _packing_effects(ds: xr.Dataset) -> dict:
    """Per metric: the two packings' means with t intervals and a two-sided Mann-Whitney p."""
    dim = study_param_dim(ds)
    kinds = [str(v) for v in ds["kind"].values]
    out = {}
    for metric in EFFECT_METRICS:
        if metric not in ds:
            continue
        a = ds[metric].isel({dim: kinds.index("regular")}).values.astype(float)
        b = ds[metric].isel({dim: kinds.index("irregular")}).values.astype(float)
        out[metric] = {"regular": mean_confidence_interval(a), "irregular": mean_confidence_interval(b),
                       "test": mann_whitney(a, b, "two-sided")}
    return out


def _amplitude_text(g: OrientationGroup) -> str:
    out = []
    for k in g.harmonics:
        a = g.summary["amplitude"][k]
        out.append(f"k = {k}: {float(a['mean']):.3f} [{float(a['ci_low']):.3f}, {float(a['ci_high']):.3f}] "
                   f"(null {g.summary['null975'][k]:.3f})")
    return "; ".join(out)


def write_orientation_table(result: dict, path) -> None:
    """paper/orientation.csv: one row per group of runs and lattice harmonic."""
    from dlsm.atomic import write_text_atomic

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["study", "point", "packing", "harmonic", "n_runs", "amplitude_mean", "ci_low", "ci_high",
                "null975_mean", "runs_above_null", "binomial_p_vs_5pct"])
    for g in result["groups"]:
        s = g.summary
        for k in g.harmonics:
            a = s["amplitude"][k]
            w.writerow([g.study, g.label, g.packing, k, s["n"], f"{float(a['mean']):.4g}",
                        f"{float(a['ci_low']):.4g}", f"{float(a['ci_high']):.4g}", f"{s['null975'][k]:.4g}",
                        s["n_above"], f"{s['binomial']['p']:.3g}"])
    write_text_atomic(Path(path), buf.getvalue())


def orientation_lines(result: dict) -> list[str]:
    """The report's paragraph on crack directions against the packing."""
    lines = ["Crack directions: the length-weighted directions of 10 mm chords along every crack branch; "
             "the lattice harmonics |<exp(i k theta)>| (k = 6 and 12 for the 2D plans: the hexagonal "
             "lattice's bonds and facets; k = 4 and 8 for the 3D plates' cubic top face) are 0 for cracks "
             "with no preferred direction. A run is above null when either harmonic exceeds the 97.5th "
             "percentile of the same network with each branch turned by a random angle (5 % over the two). "
             "The mould's walls run along x and y, lattice directions too: only the irregular packing in "
             "the same mould separates the lattice from the mould, in 2D (figure orientation, "
             "paper/orientation.csv).", "",
             "| study | point | packing | n | amplitude, mean [95 % CI] (null 97.5 %) | runs above null | "
             "binomial p (H0: 5 %) |", "|---|---|---|---|---|---|---|"]
    for g in result["groups"]:
        s = g.summary
        lines.append(f"| {g.study} | {g.label or '-'} | {g.packing} | {s['n']} | {_amplitude_text(g)} | "
                     f"{s['n_above']} of {s['n']} | {s['binomial']['p']:.2g} |")
    c = result["comparison"]
    if c:
        r, i, t = c["regular"].summary, c["irregular"].summary, c["test"]

        def words(s, yes, no):
            if s["n"] < 2:
                return "cannot be judged (fewer than 2 runs)"
            return yes if s["binomial"]["p"] < 0.05 else no

        lines += ["", f"On the same plate and seeds, cracks on the regular packing "
                      f"{words(r, 'prefer the lattice directions', 'show no preference that the test detects')} "
                      f"({r['n_above']} of {r['n']} runs above null); on the irregular packing they "
                      f"{words(i, 'still prefer some directions (the mould or the packing)', 'show no preferred direction that the test detects')} "
                      f"({i['n_above']} of {i['n']}). Regular above irregular on the score (amplitude over "
                      f"null): Mann-Whitney p = {t['p']:.2g} (n = {t['n_a']} + {t['n_b']})."]
    if c and c.get("metrics"):
        lines += ["", "Does the packing change the crack statistics? Same plate, seeds and elastic constants "
                      "(the irregular packing's springs from the patch test); means [95 % CI], two-sided "
                      "Mann-Whitney p:", ""]
        for metric, e in c["metrics"].items():
            r, i = e["regular"], e["irregular"]
            lines.append(f"- {metric}: regular {float(r['mean']):.3g} [{float(r['ci_low']):.3g}, {float(r['ci_high']):.3g}], "
                         f"irregular {float(i['mean']):.3g} [{float(i['ci_low']):.3g}, {float(i['ci_high']):.3g}]; "
                         f"p = {e['test']['p']:.2g} (n = {e['test']['n_a']} + {e['test']['n_b']})")
    if any(g.packing == "cubic" for g in result["groups"]):
        lines += ["", "The 3D plates have no irregular control: their square mould's walls lie along the cubic "
                      "lattice's axes, so a preference there is the lattice's or the mould's."]
    return lines
