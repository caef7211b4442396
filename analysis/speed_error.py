"""Speed against error: each numerical knob's runs against its converged reference (the finest
setting), for the crack statistics that the figures rest on."""
from __future__ import annotations

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

METRICS = {
    "graph_n_cracks": "crack count",
    "graph_crack_density_per_m": "crack density",
    "first_crack_w": "first-crack w",
    "first_crack_offset_from_middle": "first-crack position",
}


def knob_rows(ds: xr.Dataset, reference: str) -> list[dict]:
    """Rows (knob, value, wall_time_s, metric, reference_value, mean, error) of one knob study.

    reference: 'min' or 'max', which end of the swept values is the finest (converged) setting.
    error = |mean over seeds - reference mean| / |reference mean| (absolute for w and position).
    """
    dim = [d for d in ds.dims if d != "seed"][0]
    values = ds[dim].values
    ref = values.min() if reference == "min" else values.max()
    rows = []
    for metric in METRICS:
        if metric not in ds:
            continue
        mean = ds[metric].mean("seed", skipna=True)
        ref_mean = float(mean.sel({dim: ref}))
        for v in values:
            m = float(mean.sel({dim: v}))
            absolute = metric in ("first_crack_w", "first_crack_offset_from_middle")
            err = abs(m - ref_mean) if absolute else abs(m - ref_mean) / abs(ref_mean) if ref_mean else np.nan
            rows.append({"knob": ds.attrs.get("swept", dim), "value": float(v),
                         "wall_time_s": float(ds["wall_time_s"].sel({dim: v}).mean("seed")),
                         "metric": metric, "reference_value": float(ref), "mean": m, "error": float(err),
                         "is_reference": bool(v == ref)})
    return rows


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
    """Wall time against error, one point per setting, one panel per metric, one colour per knob."""
    fig, axes = plt.subplots(1, len(METRICS), figsize=(4.2 * len(METRICS), 3.6))
    knobs = sorted({r["knob"] for r in rows})
    for ax, (metric, label) in zip(axes, METRICS.items()):
        for k, knob in enumerate(knobs):
            pts = [r for r in rows if r["knob"] == knob and r["metric"] == metric and not r["is_reference"]]
            if not pts:
                continue
            ax.plot([p["wall_time_s"] for p in pts], [max(p["error"], 1e-4) for p in pts], "o-",
                    color=f"C{k}", label=knob)
            for p in pts:
                ax.annotate(f"{p['value']:g}", (p["wall_time_s"], max(p["error"], 1e-4)), fontsize=7)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time per run (s)")
        ax.set_ylabel(f"error of {label}")
        ax.set_title(label, fontsize=9)
    axes[0].legend(fontsize=7)
    fig.suptitle("Speed against error: each knob against its finest setting (errors below 1e-4 drawn at 1e-4)")
    fig.tight_layout()
    out = [Path(f"{out_stem}.pdf"), Path(f"{out_stem}.png")]
    out[0].parent.mkdir(parents=True, exist_ok=True)
    for p in out:
        tmp = p.with_name(f".{p.stem}.tmp{p.suffix}")
        fig.savefig(tmp, dpi=150)
        tmp.replace(p)
    plt.close(fig)
    return out


def speed_error(dataset_paths: dict, references: dict, table_path, out_stem) -> list[dict]:
    rows = []
    for study, path in dataset_paths.items():
        with xr.open_dataset(path) as ds:
            rows += knob_rows(ds.load(), references[study])
    write_table(rows, table_path)
    plot(rows, out_stem)
    return rows
