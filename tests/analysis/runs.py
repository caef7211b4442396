"""Shared by the study and present tests (no tests here): small real runs and study datasets like
the workflow's (the session fixtures are in conftest.py), and crafted study datasets."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

import dlsm
from dlsm.analysis import crack_metrics
from dlsm.analysis.measure.run_metrics import network_metrics, run_arrays
from dlsm.dataset import load_run

DEMO = Path(__file__).resolve().parents[2] / "config" / "scenes" / "demo.yaml"
SHORT = {"solver.steps": 1500}
THREE_D = {"geometry.model": "3d", "geometry.thickness": 0.004, "material.formulation": "3d", "material.nu": 0.25}
MOULD = {"restraint.base.region": "all", "restraint.base.stiffness": 2.0e6, "restraint.base.strength": 500.0,
         "restraint.walls.stiffness": 1.0e9, "restraint.walls.strength": 1.0e6}
RATIOS = (0.0, 0.05, 0.1, 0.3, 0.5)
SPACINGS = (0.006, 0.004, 0.003)
SEEDS = (1, 2)


def run(path: Path, **overrides) -> Path:
    """A short demo run with the given scene overrides, written to `path`."""
    dlsm.run_scene(DEMO, overrides={**SHORT, **overrides}, threads=1, output=path)
    return path


def metrics_of(path, water_fail_step=None) -> dict:
    """crack_metrics and the crack network (net_*) of a run file, as the workflow's per-run analysis
    (optionally with altered water-bond failure steps), and its wall time."""
    ds = load_run(path)
    a = run_arrays(ds)
    m = crack_metrics(a["x0"], a["bonds"], a["broken"], a["d"], a["domain"], events=a["events"],
                      spring_fail_step=a["spring_fail_step"],
                      water_fail_step=a["water_fail_step"] if water_fail_step is None else water_fail_step)
    m.update(network_metrics(ds))
    m["wall_time_s"] = float(ds.attrs["wall_time_s"])
    return m


def aggregate(study: str, swept: str, dim: str, runs: dict) -> xr.Dataset:
    """Study dataset like the workflow's: dims (dim, seed), one float64 variable per metric, run_path."""
    params, seeds = sorted({p for p, _ in runs}), sorted({s for _, s in runs})
    metrics = {key: metrics_of(path) for key, path in runs.items()}
    names = sorted(next(iter(metrics.values())))
    data = {k: np.full((len(params), len(seeds)), np.nan) for k in names}
    paths = np.full((len(params), len(seeds)), "", dtype=object)
    for (p, s), m in metrics.items():
        i, j = params.index(p), seeds.index(s)
        for k in names:
            data[k][i, j] = m[k]
        paths[i, j] = str(runs[p, s])
    ds = xr.Dataset({k: ((dim, "seed"), v) for k, v in data.items()}, coords={dim: params, "seed": seeds},
                    attrs={"study": study, "swept": swept})
    ds["run_path"] = ((dim, "seed"), paths.astype(str))
    return ds


def crafted(dim: str, values, n_seeds: int, **metrics) -> xr.Dataset:
    """A study dataset with given metric arrays of shape (len(values), n_seeds)."""
    shape = (len(values), n_seeds)
    data = {"graph_n_broken_bonds": np.full(shape, 10.0)}
    data.update({k: np.asarray(v, dtype=np.float64).reshape(shape) for k, v in metrics.items()})
    return xr.Dataset({k: ((dim, "seed"), v) for k, v in data.items()},
                      coords={dim: list(values), "seed": list(range(1, n_seeds + 1))},
                      attrs={"study": "crafted", "swept": dim})


def knob_dataset(dim="steps", values=(2500, 5000, 10000), cracks=None, swept="solver.steps"):
    """A knob study: crack count, first-crack w and wall time against the knob, two seeds."""
    seeds = [1, 2]
    cracks = np.array([[20.0, 22.0], [28.0, 30.0], [40.0, 40.0]]) if cracks is None else cracks
    w = np.array([[0.25, 0.25], [0.245, 0.245], [0.24, 0.24]])
    return xr.Dataset({"graph_n_cracks": ((dim, "seed"), cracks),
                       "first_crack_w": ((dim, "seed"), w),
                       "wall_time_s": ((dim, "seed"), np.array([[1.0, 1.0], [2.0, 2.0], [4.0, 4.0]]))},
                      coords={dim: list(values), "seed": seeds}, attrs={"swept": swept})
