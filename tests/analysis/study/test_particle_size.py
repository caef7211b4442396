"""Fig 11 twice: the trend statistics on datasets whose answer is known."""
import numpy as np
import xarray as xr

from dlsm.analysis.study.particle_size import particle_size_lines, particle_size_study


def study(dim, levels, values):
    """Dataset with one swept dim x seed and metric net_density_per_m (values: levels x seeds)."""
    v = np.asarray(values, float)
    return xr.Dataset({"net_density_per_m": ((dim, "seed"), v)},
                      coords={dim: levels, "seed": np.arange(1, v.shape[1] + 1)}, attrs={"swept": dim})


def test_trend_with_d_and_none_with_the_heterogeneity_length():
    rng = np.random.default_rng(1)
    # density ~ 1/d with 3 % noise in paper mode; flat in the law.
    d = [0.006, 0.003, 0.002, 0.001]  # deliberately unsorted levels: sorted inside
    paper = study("spacing", d, [[0.2 / x * (1 + 0.03 * rng.normal()) for _ in range(5)] for x in d])
    law = study("correlation_length", [0.004, 0.008, 0.016, 0.032], 50 + rng.normal(0, 2, (4, 5)))
    res = particle_size_study(paper, law, ["net_density_per_m"])
    tp, tl = res["paper"]["net_density_per_m"], res["law"]["net_density_per_m"]
    assert list(tp["levels"]) == sorted(d)
    assert tp["p"] < 1e-3 and tp["rho"] == -1.0 and tp["change"] < -0.8  # 1 mm -> 6 mm: 1/6
    assert tl["p"] > 0.05
    text = "\n".join(particle_size_lines(res))
    assert "In paper mode net_density_per_m change with d" in text
    assert "no trend with the heterogeneity length is detected" in text


def test_a_physical_trend_is_named_as_physics():
    law = study("correlation_length", [0.004, 0.008, 0.016, 0.032],
                [[80 - 10 * k + s for s in range(4)] for k in range(4)])
    paper = study("spacing", [0.001, 0.002], [[1.0, 2.0, 1.5], [1.2, 1.9, 1.4]])
    res = particle_size_study(paper, law, ["net_density_per_m"])
    assert res["law"]["net_density_per_m"]["p"] < 0.01
    text = "\n".join(particle_size_lines(res))
    assert "this part of Fig 11's effect is physics" in text
    # two spacings: Page's test needs three levels, so paper mode is not testable, not "no trend"
    assert "Paper mode: not testable here" in text and "not testable (3 seeds, 2 levels" in text


def test_holm_adjusts_a_family_and_keeps_nan():
    from dlsm.analysis.study.sweep_trend import holm

    adjusted = holm([0.01, 0.04, float("nan"), 0.03])
    np.testing.assert_allclose(adjusted[[0, 1, 3]], [0.03, 0.06, 0.06])
    assert np.isnan(adjusted[2])
