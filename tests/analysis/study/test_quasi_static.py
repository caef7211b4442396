"""The damping check at the slowest drying: agreement across zeta within a tolerance, on crafted
studies whose spread is known."""
from __future__ import annotations

import numpy as np
import pytest

from dlsm.analysis.study.quasi_static import damping_dependence, damping_dependence_text

from ..runs import crafted

ZETA = [0.25, 0.5, 1.0, 2.0]


def test_statistics_that_do_not_depend_on_damping_pass():
    seeds = np.array([20.0, 22.0, 24.0])
    flat = crafted("damping_ratio", ZETA, 3, net_n_segments=np.tile(seeds, (4, 1)))
    res = damping_dependence(flat, ["net_n_segments"], 0.05)
    assert res["within"] is True and res["metrics"]["net_n_segments"]["max_deviation"] == pytest.approx(0.0)
    text = damping_dependence_text(res, 0.05, "the slowest drying")
    assert "lies within 5 %" in text and "not circular" in text


def test_a_damping_trend_is_measured_and_reported_by_its_size():
    """Means 20, 22, 24, 26 by zeta: their mean is 23, the largest deviation 3/23 = 13 %."""
    grid = np.array([[20.0, 19, 21], [22, 21, 23], [24, 23, 25], [26, 25, 27]])
    rising = crafted("damping_ratio", ZETA, 3, net_n_segments=grid)
    res = damping_dependence(rising, ["net_n_segments"], 0.05)
    r = res["metrics"]["net_n_segments"]
    assert res["within"] is False and r["max_deviation"] == pytest.approx(3 / 23)
    assert r["friedman_p"] < 0.05  # the same order in every seed
    np.testing.assert_allclose(r["mean"], [20, 22, 24, 26])
    # Paired by seed the deviations are exact (every seed moves alike): -13 % and +13 % at the ends.
    np.testing.assert_allclose(r["deviation"], np.array([-3, -1, 1, 3]) / 23)
    np.testing.assert_allclose(r["deviation_ci_low"], r["deviation"], atol=1e-12)
    text = damping_dependence_text(res, 0.05, "the slowest drying")
    assert "depend on the dynamics, by up to 13 %" in text and "-13.0 [-13.0, -13.0]" in text
    assert damping_dependence(rising, ["net_n_segments"], 0.2)["within"] is True  # a looser tolerance
    assert damping_dependence(rising, ["net_n_segments", "absent"], 0.2)["within"] is None


def test_seed_scatter_wider_than_the_tolerance_leaves_the_check_undecided():
    """No damping effect, but seeds that disagree about it: the intervals straddle 5 %."""
    grid = np.array([[20.0, 26, 21], [22, 20, 25], [21, 24, 20], [24, 21, 22]])
    noisy = crafted("damping_ratio", ZETA, 3, net_n_segments=grid)
    res = damping_dependence(noisy, ["net_n_segments"], 0.05)
    assert res["within"] is None
    assert "Undecided at a tolerance of 5 %" in damping_dependence_text(res, 0.05, "the slowest drying")


def test_one_level_outside_the_usable_range_does_not_drag_the_reference():
    """Flat for zeta <= 1 (20, 22, 24 per seed at every level), 30 % lower at zeta = 2: over all
    levels the check fails and zeta = 0.5 sits 8 % above the mean; over the usable levels every
    deviation is 0 and the default's is 0."""
    from dlsm.analysis.study.quasi_static import usable_range, usable_range_text

    seeds = np.array([20.0, 22.0, 24.0])
    grid = np.vstack([seeds, seeds, seeds, 0.7 * seeds])
    ds = crafted("damping_ratio", ZETA, 3, net_n_segments=grid)
    full = damping_dependence(ds, ["net_n_segments"], 0.05)
    assert full["within"] is False
    assert full["metrics"]["net_n_segments"]["deviation"][1] == pytest.approx(1 / 0.925 - 1)
    usable = damping_dependence(usable_range(ds, 1.0), ["net_n_segments"], 0.05)
    assert list(usable["zeta"]) == [0.25, 0.5, 1.0] and usable["within"] is True
    text = usable_range_text(usable, 0.05, 1.0, 0.5)
    assert "zeta <= 1" in text and "within 5 % at every level" in text
    assert "The default zeta = 0.5 deviates from that mean by net_n_segments +0.0 %" in text
    assert "is not among the levels run" in usable_range_text(usable, 0.05, 1.0, 0.3)


def test_one_usable_level_has_nothing_to_compare():
    """The reduced workflow runs zeta = 0.25 and 2 only: one level within zeta <= 1, no verdict."""
    from dlsm.analysis.study.quasi_static import usable_range, usable_range_text

    ds = crafted("damping_ratio", [0.25, 2.0], 2, net_n_segments=np.array([[20.0, 22.0], [14.0, 15.0]]))
    usable = damping_dependence(usable_range(ds, 1.0), ["net_n_segments"], 0.05)
    text = usable_range_text(usable, 0.05, 1.0, 0.5)
    assert "one level (zeta = 0.25): nothing to compare there" in text and "within 5 %" not in text
