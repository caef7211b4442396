"""The T rule and its random-branch null, against a Monte Carlo of three random directions."""
import numpy as np
import pytest

from dlsm.analysis.measure.junction_null import is_t_junction, random_branch_t_share, straight_pair_gap


@pytest.mark.parametrize("t_angle", [100.0, 130.0, 150.0, 170.0])
def test_formula_matches_random_directions(t_angle):
    az = np.sort(np.random.default_rng(1).random((400_000, 3)) * 360.0, axis=1)
    gaps = np.diff(np.concatenate([az, az[:, :1] + 360.0], axis=1), axis=1)
    assert random_branch_t_share(t_angle) == pytest.approx(is_t_junction(gaps, t_angle).mean(), abs=0.003)


def test_known_values():
    assert random_branch_t_share(150.0) == pytest.approx(5.0 / 12.0)
    assert random_branch_t_share(120.0) == pytest.approx(2.0 / 3.0)  # 1 - P(max > 240) = 1 - 3 (1/3)^2
    assert random_branch_t_share(180.0) == pytest.approx(0.0)
    assert random_branch_t_share(200.0) == 0.0


def test_fans_and_ys_are_not_t():
    """A T has a near-straight pair; three branches within a 90-degree fan (largest angle 270)
    or at 120 degrees each do not."""
    assert straight_pair_gap([90.0, 180.0, 90.0], 150.0) == 1
    assert straight_pair_gap([120.0, 120.0, 120.0], 150.0) == -1
    assert straight_pair_gap([45.0, 45.0, 270.0], 150.0) == -1
    assert straight_pair_gap([155.0, 175.0, 30.0], 150.0) == 1  # the straighter of two
    assert list(is_t_junction([[90, 180, 90], [45, 45, 270], [120, 120, 120]], 150.0)) == [True, False, False]
