"""A study dataset in numbers (`dlsm summary STUDY.nc`): per swept value, each metric's mean over
seeds, its 95 % percentile bootstrap interval and n, with the metric's units."""
from __future__ import annotations

import numpy as np
import xarray as xr

from dlsm.analysis.study.aggregate import study_param_dim
from dlsm.analysis.study.statistics import bootstrap_mean_interval

#: The metrics summarised by default: the crack network's count, cells, density and CIF, the
#: broken springs (damage) and the first crack's water content.
DEFAULT_METRICS = ("net_n_segments", "net_n_cells", "net_density_per_m", "net_cif", "graph_n_broken_bonds",
                   "first_crack_w")


def study_summary(ds: xr.Dataset, metrics=DEFAULT_METRICS) -> list[dict]:
    """Rows (point, metric, units, mean, ci_low, ci_high, n) of a study dataset; the interval is
    NaN with fewer than 3 seeds."""
    dim = study_param_dim(ds)
    rows = []
    for metric in metrics:
        if metric not in ds:
            raise KeyError(f"{metric}: not a variable of this study dataset (it has: {', '.join(ds.data_vars)})")
        values = ds[metric].transpose(dim, "seed").values.astype(float)
        for point, row in zip(ds[dim].values, values):
            mean, lo, hi = bootstrap_mean_interval(row)
            rows.append({dim: point.item() if hasattr(point, "item") else point, "metric": metric,
                         "units": ds[metric].attrs.get("units", ""), "mean": mean, "ci_low": lo, "ci_high": hi,
                         "n": int(np.isfinite(row).sum())})
    return rows
