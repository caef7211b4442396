"""A study dataset describes itself: every variable and coordinate carries CF units and a long name
from the one table of its source, and the crack count is named as such."""
import json

import pytest

from dlsm.analysis.measure.run_metrics import metric_attrs
from dlsm.analysis.study.aggregate import aggregate_study


def _metric_files(tmp_path, metrics, swept, values, seeds=(1, 2)):
    files = []
    for v in values:
        for s in seeds:
            f = tmp_path / f"{v}_{s}.json"
            f.write_text(json.dumps({"params": {swept: v, "seed": s}, "metrics": metrics}))
            files.append(f)
    return files


def test_every_variable_of_a_study_dataset_has_units_and_a_long_name(tmp_path):
    metrics = {"net_n_segments": 4, "graph_n_cracks": 9, "net_density_per_m": 12.5, "orient_hist_010": 0.1,
               "orient_anisotropy_6_null95": 0.2, "wall_time_s": 3.0, "first_crack_w": 0.25}
    files = _metric_files(tmp_path, metrics, "heterogeneity.random_ratio", [0.0, 0.1])
    ds = aggregate_study("bar", files, [str(f) for f in files], ["heterogeneity.random_ratio"])
    for name in ds.variables:
        assert "units" in ds[name].attrs and ds[name].attrs["long_name"], name
    assert ds.net_density_per_m.attrs["units"] == "1/m" and ds.wall_time_s.attrs["units"] == "s"
    assert ds.net_n_segments.attrs["long_name"].startswith("the crack count")
    assert "not cracks" in ds.graph_n_cracks.attrs["long_name"]  # a damage measure, said so
    assert ds.random_ratio.attrs["long_name"].startswith("heterogeneity.random_ratio:")


def test_a_metric_without_units_on_record_is_refused():
    with pytest.raises(KeyError, match="no units on record"):
        metric_attrs("net_something_new")
