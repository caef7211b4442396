"""Crack analysis of DLSM desiccation runs (DESIGN.md sections 5 and 7).

The crack network (cracks where the material has opened, skeletonised and measured as
image-analysis tools such as CIAS report photographs: CIF, cells, nodes, segments, widths,
junction angles), damage measures on the bond graph (clods, broken-bond clusters), the first
crack and the water-bond/spring failure order (claims C4, C7), and statistics over seeds.

Three layers, each importing only those below it:

- ``measure/``: the cracks of one run (crack network, bond graph, first crack);
- ``study/``: numbers over the runs of a study (datasets, statistics, claims C1-C9, speed
  against error, cost scaling);
- ``present/``: figures and the report, made from those numbers (numbers never import pictures).

The names below are re-exported here so that ``from dlsm.analysis import crack_metrics`` works.
"""

from dlsm.analysis.measure.bond_graph import Clods, Cracks, bond_graph_metrics, find_clods, find_cracks
from dlsm.analysis.measure.bond_lookup import BondLookup
from dlsm.analysis.measure.crack_network import CrackNetwork, bond_openings, crack_network
from dlsm.analysis.measure.events import SPRING_FAILURE, WATER_BOND_FAILURE
from dlsm.analysis.measure.first_crack import failure_steps_from_events, first_crack, spring_after_water
from dlsm.analysis.measure.metrics import METRIC_UNITS, crack_metrics
from dlsm.analysis.measure.top_layer import TopLayer, top_layer

#: Statistics over runs, re-exported on first use (PEP 562) so that measuring a run does not load
#: the study layer's statistics (what a measuring job depends on: dlsm.workflow.code_version).
_STATISTICS = ("mann_whitney", "mean_confidence_interval", "paired_trend_test")


def __getattr__(name):
    if name in _STATISTICS:
        from dlsm.analysis.study import statistics

        return getattr(statistics, name)
    raise AttributeError(f"module 'dlsm.analysis' has no attribute {name!r}")


__all__ = [
    "CrackNetwork", "bond_openings", "crack_network",
    "METRIC_UNITS",
    "SPRING_FAILURE",
    "WATER_BOND_FAILURE",
    "BondLookup",
    "Clods",
    "Cracks",
    "TopLayer",
    "bond_graph_metrics",
    "crack_metrics",
    "failure_steps_from_events",
    "find_clods",
    "find_cracks",
    "first_crack",
    "mann_whitney",
    "mean_confidence_interval",
    "spring_after_water",
    "top_layer",
    "paired_trend_test",
]
