"""First crack and the water-bond / spring failure order from a hand-written event log."""

import numpy as np
import pytest

from dlsm.analysis import failure_steps_from_events, first_crack, spring_after_water
from dlsm.analysis.measure.events import SPRING_FAILURE as SPRING
from dlsm.analysis.measure.events import WATER_BOND_FAILURE as WATER

# Five particles on a line along a bar of length 4 mm; bonds 0..3 join neighbours.
X0 = np.array([[0.0, 0.5], [1.0, 0.5], [2.0, 0.5], [3.0, 0.5], [4.0, 0.5]]) * 1e-3
BONDS = np.array([[0, 1], [1, 2], [2, 3], [3, 4]])
DOMAIN = (4e-3, 1e-3)
# Air entry at bond 0 (step 1) and bond 1 (step 2); springs fail at bond 1
# (step 2, same step as its air entry), bond 2 (step 3, water bond intact) and
# bond 0 (step 5).
EVENTS = {
    "step": np.array([1, 2, 2, 3, 5]),
    "w": np.array([0.30, 0.29, 0.29, 0.28, 0.25]),
    "bond": np.array([0, 1, 1, 2, 0]),
    "kind": np.array([WATER, WATER, SPRING, SPRING, SPRING]),
}


def test_first_spring_failure_time_and_place():
    r = first_crack(EVENTS, X0, BONDS, DOMAIN)
    assert r["first_crack_step"] == 2
    assert r["first_crack_w"] == pytest.approx(0.29)
    assert r["first_crack_bond"] == 1
    assert r["first_crack_x_m"] == pytest.approx(1.5e-3)
    assert r["first_crack_y_m"] == pytest.approx(0.5e-3)
    assert r["first_crack_offset_from_middle"] == pytest.approx(abs(1.5 - 2.0) / 2.0)
    assert r["first_air_entry_step"] == 1
    assert r["first_air_entry_w"] == pytest.approx(0.30)


def test_ties_go_to_the_earlier_log_entry():
    ev = {"step": [4, 4], "w": [0.2, 0.2], "bond": [3, 0], "kind": [SPRING, SPRING]}
    assert first_crack(ev, X0, BONDS, DOMAIN)["first_crack_bond"] == 3


def test_no_spring_failure():
    ev = {"step": [7], "w": [0.27], "bond": [2], "kind": [WATER]}
    r = first_crack(ev, X0, BONDS, DOMAIN)
    assert r["first_crack_step"] == -1 and r["first_crack_bond"] == -1
    assert np.isnan(r["first_crack_w"]) and np.isnan(r["first_crack_offset_from_middle"])
    assert r["first_air_entry_step"] == 7


def test_failure_steps_and_c7_fraction():
    spring, water = failure_steps_from_events(EVENTS, len(BONDS))
    assert spring.tolist() == [5, 2, 3, -1]
    assert water.tolist() == [1, 2, -1, -1]
    c7 = spring_after_water(spring, water)
    assert c7["n_spring_failures"] == 3
    assert c7["n_spring_failures_after_water"] == 2  # bonds 0 and 1 (same step counts)
    assert c7["n_spring_failures_intact_water"] == 1  # bond 2
    assert c7["frac_spring_after_water"] == pytest.approx(2 / 3)


def test_c7_holds_when_air_entry_always_comes_first():
    c7 = spring_after_water(np.array([3, -1, 8]), np.array([3, 2, 1]))
    assert c7["frac_spring_after_water"] == 1.0
    assert c7["n_spring_failures_intact_water"] == 0
    none = spring_after_water(np.array([-1, -1]), np.array([1, -1]))
    assert none["n_spring_failures"] == 0 and np.isnan(none["frac_spring_after_water"])


def test_water_bond_failing_after_the_spring_does_not_count():
    c7 = spring_after_water(np.array([4]), np.array([5]))
    assert c7["n_spring_failures_after_water"] == 0
    assert c7["frac_spring_after_water"] == 0.0
