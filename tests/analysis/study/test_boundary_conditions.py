"""The boundary-condition section's statistics on datasets whose answer is known."""
import numpy as np
import xarray as xr

from dlsm.analysis.study.boundary_conditions import boundary_lines, boundary_study


def study(values, levels=(0.0, 100.0, 300.0, 1000.0), name="restraint.base.friction.strength"):
    v = np.asarray(values, float)
    return xr.Dataset({"graph_n_cracks": (("strength", "seed"), v)},
                      coords={"strength": list(levels), "seed": np.arange(1, v.shape[1] + 1)},
                      attrs={"swept": name})


def test_a_moving_metric_is_named_and_a_flat_one_is_not_called_absent():
    rising = study([[10 + 5 * k + s for s in range(5)] for k in range(4)])
    flat = study(np.random.default_rng(3).normal(20, 1, (4, 5)))
    res = boundary_study({"a": rising, "b": flat}, [{"study": "a", "metrics": ["graph_n_cracks"]},
                                                    {"study": "b", "metrics": ["graph_n_cracks"]}])
    text = "\n".join(boundary_lines(res))
    assert "- a: graph_n_cracks depend on restraint.base.friction.strength" in text
    assert "- b: no trend with restraint.base.friction.strength is detected" in text


def test_one_seed_is_not_testable():
    res = boundary_study({"a": study([[1.0], [2.0], [3.0], [4.0]])}, [{"study": "a", "metrics": ["graph_n_cracks"]}])
    assert "- a: not testable here" in "\n".join(boundary_lines(res))
