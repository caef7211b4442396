"""How the cost of a run grows with the number of particles: power-law fits to the datasets."""
from __future__ import annotations

import numpy as np
import xarray as xr


def cost_exponent(ds: xr.Dataset) -> dict:
    """Least-squares slopes of log(wall time per step) and log(wall time per run) against
    log(n_particles) over all runs of a study, with the range of N they cover.

    Per step, an explicit lattice code should be O(N) (slope 1). Per run the step count also
    grows when tau is fixed in physical time, since dt ~ d (slope 1.5 in 2D, 4/3 in 3D)."""
    n = np.asarray(ds["n_particles"].values, float).ravel()
    wall = np.asarray(ds["wall_time_s"].values, float).ravel()
    steps = np.asarray(ds["total_steps"].values, float).ravel() if "total_steps" in ds else np.full_like(n, np.nan)
    ok = np.isfinite(n) & np.isfinite(wall) & (wall > 0) & (n > 0)
    if len(np.unique(n[ok])) < 2:
        return {"per_step": float("nan"), "per_run": float("nan"), "n_min": float("nan"), "n_max": float("nan")}
    per_run = float(np.polyfit(np.log(n[ok]), np.log(wall[ok]), 1)[0])
    ok_s = ok & np.isfinite(steps) & (steps > 0)
    per_step = (float(np.polyfit(np.log(n[ok_s]), np.log(wall[ok_s] / steps[ok_s]), 1)[0])
                if len(np.unique(n[ok_s])) >= 2 else float("nan"))
    return {"per_step": per_step, "per_run": per_run, "n_min": float(n[ok].min()), "n_max": float(n[ok].max())}
