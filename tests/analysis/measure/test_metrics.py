"""The combined per-run metrics dictionary."""

import numbers

import numpy as np
import pytest

from dlsm.analysis import METRIC_UNITS, crack_metrics
from dlsm.analysis.measure.events import SPRING_FAILURE, WATER_BOND_FAILURE
from .lattices import broken_by_lines, cubic_lattice, hex_lattice

D = 1e-3


def _cross_case():
    x, b, (lx, ly) = hex_lattice(40, 46, D)
    broken = broken_by_lines(x, b, [((-1.0, ly / 2), (1.0, ly / 2)), ((lx / 2, -1.0), (lx / 2, 1.0))])
    return x, b, broken, (lx, ly)


def test_keys_types_and_units_are_documented():
    x, b, broken, dom = _cross_case()
    m = crack_metrics(x, b, broken, D, dom)
    assert set(m) == set(METRIC_UNITS)
    assert all(isinstance(v, numbers.Real) and not isinstance(v, bool) for v in m.values())
    assert all(isinstance(u, str) and isinstance(text, str) and text for u, text in METRIC_UNITS.values())


def test_no_crack_run():
    x, b, dom = hex_lattice(30, 20, D)
    m = crack_metrics(x, b, np.zeros(len(b), bool), D, dom)
    assert m["graph_n_clods"] == 1 and m["graph_n_cracks"] == 0 and m["graph_n_broken_bonds"] == 0
    # No event log or failure steps: placeholders.
    assert m["first_crack_step"] == -1 and np.isnan(m["first_crack_w"])
    assert m["n_spring_failures"] == -1 and np.isnan(m["frac_spring_after_water"])


def test_a_cross_cuts_four_clods_of_a_quarter_each():
    x, b, broken, (lx, ly) = _cross_case()
    m = crack_metrics(x, b, broken, D, (lx, ly))
    assert m["graph_n_clods"] == 4
    assert m["graph_clod_area_mean_m2"] == pytest.approx(lx * ly / 4, rel=0.05)
    assert m["graph_crack_length_m"] == pytest.approx(lx + ly, rel=0.1)


def test_failure_log_fills_first_crack_and_c7():
    x, b, broken, (lx, ly) = _cross_case()
    idx = np.flatnonzero(broken)
    first = idx[0]
    # Air entry at every broken bond at step 10, springs fail from step 10 on,
    # except one spring that breaks at step 9 with its water bond intact.
    rogue = idx[-1]
    spring_steps = np.where(np.arange(idx.size) == idx.size - 1, 9, 10 + np.arange(idx.size))
    events = {
        "step": np.r_[np.full(idx.size, 10), spring_steps],
        "w": np.r_[np.full(idx.size, 0.25), np.full(idx.size, 0.24)],
        "bond": np.r_[idx, idx],
        "kind": np.r_[np.full(idx.size, WATER_BOND_FAILURE), np.full(idx.size, SPRING_FAILURE)],
    }
    order = np.argsort(events["step"], kind="stable")
    events = {k: v[order] for k, v in events.items()}
    m = crack_metrics(x, b, broken, D, (lx, ly), events=events)
    mid = 0.5 * (x[b[rogue, 0]] + x[b[rogue, 1]])
    assert m["first_crack_step"] == 9 and m["first_crack_bond"] == rogue
    assert (m["first_crack_x_m"], m["first_crack_y_m"]) == pytest.approx(tuple(mid))
    assert m["first_air_entry_step"] == 10
    assert m["n_spring_failures"] == idx.size
    assert m["n_spring_failures_intact_water"] == 1
    assert m["frac_spring_after_water"] == pytest.approx((idx.size - 1) / idx.size)
    assert first != rogue


def test_3d_run_is_analysed_on_its_top_layer():
    x, b, dom = cubic_lattice(30, 12, 3, D)
    broken = broken_by_lines(x, b, [((0.5 * dom[0] + 0.2 * D, -1.0), (0.5 * dom[0] + 0.2 * D, 1.0))])
    m = crack_metrics(x, b, broken, D, dom)
    assert m["graph_n_clods"] == 2
    assert m["graph_n_through_cracks"] == 1 and m["graph_n_pieces"] == 2
    assert m["graph_crack_length_m"] == pytest.approx(dom[1], rel=0.15)
