"""Speed against error: each numerical knob's runs against a converged reference.

Two kinds of error per setting:
- crack statistics (count, density, first-crack w and position, pieces) against a reference run
  set: the finest setting of the same study, or a point of another study (the time knobs are all
  measured against the slowest, quasi-static drying of the tau study);
- accuracy probes (dlsm.studies.accuracy: modulus, wave speed, free shrinkage) against analytic truths.

The seed-to-seed standard error of the reference mean is stored with every statistic, so an
error below it is read as "not resolved by this many seeds", not as zero.
"""
from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

#: Crack statistics (dataset variables) and their labels.
METRICS = {
    "graph_n_cracks": "crack count",
    "graph_crack_density_per_m": "crack density",
    "first_crack_w": "first-crack w",
    "first_crack_offset_from_middle": "first-crack position",
    "graph_n_pieces": "pieces (cells)",
}
#: Statistics whose error is absolute (already dimensionless fractions), the rest relative.
ABSOLUTE = ("first_crack_w", "first_crack_offset_from_middle")
#: Accuracy probes (per setting, against analytic truth).
PROBES = {
    "free_shrinkage_error": "free-shrinkage strain",
    "modulus_error": "Young's modulus",
    "wave_speed_error": "wave speed",
}
#: What a default must meet to be chosen from the front (see choose_settings): every crack
#: statistic the figures report (count and density relative, first-crack w and position
#: absolute) and the drying curve's strain lag. The number of pieces is left out: a restrained
#: bar splits into 1 or 2, a count with no 5 % resolution.
TOLERANCE = {"graph_n_cracks": 0.05, "graph_crack_density_per_m": 0.05, "first_crack_w": 0.002,
             "first_crack_offset_from_middle": 0.05, "free_shrinkage_error": 0.02}


def _dim(ds: xr.Dataset) -> str:
    return [d for d in ds.dims if d != "seed"][0]


def _reference(ds: xr.Dataset, spec, datasets: dict) -> tuple[xr.Dataset, float, str]:
    """(dataset holding the reference runs, reference value, label) for a study's spec:
    'min' / 'max' (an end of its own sweep) or {'study': other, 'end': 'min' | 'max'}."""
    if isinstance(spec, dict):
        ref_ds = datasets[spec["study"]]
        end = spec["end"]
        label = f"{spec['study']} "
    else:
        ref_ds, end, label = ds, spec, ""
    values = ref_ds[_dim(ref_ds)].values
    ref = float(values.min() if end == "min" else values.max())
    return ref_ds, ref, f"{label}{ref_ds.attrs.get('swept', _dim(ref_ds))}={ref:g}"


def knob_rows(ds: xr.Dataset, spec, datasets: dict | None = None, probes: dict | None = None) -> list[dict]:
    """Rows (knob, value, wall_time_s, metric, reference, reference_value, mean, error,
    reference_sem, is_reference) of one knob study.

    error = |mean over seeds - reference mean| (relative to the reference mean unless ABSOLUTE);
    reference_sem = the reference's standard error over seeds, on the same scale.
    probes: {swept value: probe dict} of this study (error = the probe's value itself).
    """
    datasets = datasets or {}
    dim = _dim(ds)
    knob = ds.attrs.get("swept", dim)
    ref_ds, ref, ref_label = _reference(ds, spec, datasets)
    rdim = _dim(ref_ds)
    own = not isinstance(spec, dict)
    rows = []
    for v in ds[dim].values:
        wall = float(ds["wall_time_s"].sel({dim: v}).mean("seed"))
        work = (float((ds["total_steps"] * ds["n_particles"]).sel({dim: v}).mean("seed"))
                if "total_steps" in ds and "n_particles" in ds else math.nan)
        for metric in METRICS:
            if metric not in ds or metric not in ref_ds:
                continue
            runs = ref_ds[metric].sel({rdim: ref}).values
            runs = runs[np.isfinite(runs)]
            ref_mean = float(runs.mean()) if len(runs) else math.nan
            sem = float(runs.std(ddof=1) / math.sqrt(len(runs))) if len(runs) > 1 else math.nan
            m = float(ds[metric].sel({dim: v}).mean("seed", skipna=True))
            err = abs(m - ref_mean)
            if metric not in ABSOLUTE:
                scale = abs(ref_mean) if ref_mean else math.nan
                err, sem = err / scale, sem / scale
            rows.append({"knob": knob, "value": float(v), "wall_time_s": wall, "particle_steps": work,
                         "metric": metric, "reference": ref_label, "reference_value": ref_mean, "mean": m,
                         "error": float(err), "reference_sem": float(sem),
                         "is_reference": bool(own and float(v) == ref)})
        for metric in PROBES:
            p = (probes or {}).get(float(v), {})
            if metric in p and p[metric] is not None and np.isfinite(p[metric]):
                rows.append({"knob": knob, "value": float(v), "wall_time_s": wall, "particle_steps": work,
                             "metric": metric, "reference": "analytic", "reference_value": 0.0, "mean": p[metric],
                             "error": float(p[metric]), "reference_sem": 0.0, "is_reference": False})
    return rows


def meets(row: dict, tolerance: dict) -> bool:
    """Is a row's error within its tolerance, or within 2 seed standard errors of the reference?"""
    sem = row["reference_sem"] if np.isfinite(row["reference_sem"]) else 0.0
    return row["error"] <= max(tolerance[row["metric"]], 2 * sem)


def choose_settings(rows: list[dict], tolerance: dict = TOLERANCE) -> dict:
    """Per knob, the cheapest setting that meets every tolerance it is measured in (an error
    counts as met when below max(tolerance, 2 x the reference's seed standard error)). Cheapest
    by particle-steps (N x steps, deterministic) where known, else by wall time (noisy on a
    shared machine).
    Returns {knob: {"value", "wall_time_s", "reason"}}; value None when no setting meets them."""
    out = {}
    for knob in sorted({r["knob"] for r in rows}):
        mine = [r for r in rows if r["knob"] == knob and r["metric"] in tolerance]
        by_value: dict[float, list[dict]] = {}
        for r in mine:
            by_value.setdefault(r["value"], []).append(r)
        ok = []
        for v, rs in by_value.items():
            if all(meets(r, tolerance) for r in rs):
                cost = rs[0].get("particle_steps", math.nan)
                ok.append((cost if np.isfinite(cost) else rs[0]["wall_time_s"], v, rs[0]["wall_time_s"]))
        if ok:
            _, v, wall = min(ok)
            out[knob] = {"value": v, "wall_time_s": wall,
                         "reason": "cheapest setting within " + ", ".join(
                             f"{PROBES.get(k, METRICS.get(k, k))} {t:g}" for k, t in tolerance.items()
                             if any(r["metric"] == k for r in mine))}
        else:
            out[knob] = {"value": None, "wall_time_s": math.nan, "reason": "no setting within tolerance"}
    return out


def write_table(rows: list[dict], path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    with tmp.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    tmp.replace(path)
    return path


def plot(rows: list[dict], out_stem) -> list[Path]:
    """Wall time against error, one point per setting, one panel per metric, one colour per knob;
    the grey band is 2 x the seed standard error of the reference (errors inside it are noise)."""
    panels = {**METRICS, **PROBES}
    panels = {k: v for k, v in panels.items() if any(r["metric"] == k for r in rows)}
    ncol = 4
    nrow = math.ceil(len(panels) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.0 * ncol, 3.3 * nrow), squeeze=False)
    knobs = sorted({r["knob"] for r in rows})
    for ax, (metric, label) in zip(axes.ravel(), panels.items()):
        for k, knob in enumerate(knobs):
            pts = [r for r in rows if r["knob"] == knob and r["metric"] == metric and not r["is_reference"]]
            if not pts:
                continue
            pts.sort(key=lambda p: p["wall_time_s"])
            ax.plot([p["wall_time_s"] for p in pts], [max(p["error"], 1e-4) for p in pts], "o-",
                    color=f"C{k}", label=knob, ms=4)
            for p in pts:
                ax.annotate(f"{p['value']:g}", (p["wall_time_s"], max(p["error"], 1e-4)), fontsize=6)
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
    out = [Path(f"{out_stem}.pdf"), Path(f"{out_stem}.png")]
    out[0].parent.mkdir(parents=True, exist_ok=True)
    for p in out:
        tmp = p.with_name(f".{p.stem}.tmp{p.suffix}")
        fig.savefig(tmp, dpi=150)
        tmp.replace(p)
    plt.close(fig)
    return out


def load_probes(paths) -> dict:
    """{study: {swept value: probe dict}} from the probe JSON files of the workflow."""
    out: dict = {}
    for p in paths:
        rec = json.loads(Path(p).read_text())
        out.setdefault(rec["study"], {})[float(rec["value"])] = rec["probe"]
    return out


def speed_error(dataset_paths: dict, references: dict, table_path, out_stem, probe_paths=()) -> list[dict]:
    datasets = {}
    for study, path in dataset_paths.items():
        with xr.open_dataset(path) as ds:
            datasets[study] = ds.load()
    probes = load_probes(probe_paths)
    rows = []
    for study, spec in references.items():
        rows += knob_rows(datasets[study], spec, datasets, probes.get(study))
    write_table(rows, table_path)
    plot(rows, out_stem)
    return rows
