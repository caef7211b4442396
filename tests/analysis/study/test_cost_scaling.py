"""The cost exponent: least-squares power laws of wall time against the number of particles."""
import numpy as np
import pytest
import xarray as xr

from dlsm.analysis.study.cost_scaling import cost_exponent


def test_cost_exponent_recovers_a_known_power_law():
    n = np.array([[1e3, 1e3], [4e3, 4e3], [1.6e4, 1.6e4]])
    steps = np.sqrt(n / 1e3) * 1000  # dt ~ d ~ N^-1/2 in 2D at fixed physical tau
    wall = 2e-8 * n * steps * np.array([[1.0, 1.02], [0.99, 1.0], [1.01, 1.0]])
    ds = xr.Dataset({"n_particles": (("spacing", "seed"), n), "total_steps": (("spacing", "seed"), steps),
                     "wall_time_s": (("spacing", "seed"), wall)})
    e = cost_exponent(ds)
    assert e["per_step"] == pytest.approx(1.0, abs=0.02)
    assert e["per_run"] == pytest.approx(1.5, abs=0.02)
    assert (e["n_min"], e["n_max"]) == (1e3, 1.6e4)
