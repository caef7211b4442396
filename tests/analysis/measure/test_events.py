"""The event kinds have one definition, the engine's when it exports one, and a run's log uses it."""
import numpy as np

from dlsm import _core
from dlsm.analysis.measure.events import SPRING_FAILURE, WATER_BOND_FAILURE
from dlsm.dataset import load_run


def test_kinds_are_distinct_and_the_engines_when_exported():
    assert WATER_BOND_FAILURE != SPRING_FAILURE
    kinds = getattr(_core, "EventKind", None)
    if kinds is not None:
        assert (WATER_BOND_FAILURE, SPRING_FAILURE) == (int(kinds.water_bond_failure), int(kinds.spring_failure))


def test_a_runs_event_log_uses_the_named_kinds(data):
    ds = load_run(next(p for p in data.bar.values() if load_run(p).bond_broken.values.any()))
    kind, bond = ds.event_kind.values, ds.event_bond.values
    assert set(np.unique(kind)) == {WATER_BOND_FAILURE, SPRING_FAILURE}
    # Every bond with a spring failure event is a broken spring with a failure step, and likewise
    # every water-bond failure event has its bond's water failure step.
    assert ds.bond_broken.values[bond[kind == SPRING_FAILURE]].all()
    assert (ds.spring_fail_step.values[bond[kind == SPRING_FAILURE]] >= 0).all()
    assert (ds.water_fail_step.values[bond[kind == WATER_BOND_FAILURE]] >= 0).all()
