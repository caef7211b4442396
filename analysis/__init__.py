"""Crack analysis of DLSM desiccation runs (DESIGN.md sections 5 and 7).

Metrics on the bond graph (clods, cracks, through-cracks), on a rasterised
crack map (CIF, nodes, segments, widths, junction angles, as image-analysis
tools such as CIAS report them for photographs), the first crack and the
water-bond/spring failure order (claims C4, C7), and statistics over seeds.
"""

from .bond_graph import Clods, Cracks, bond_graph_metrics, find_clods, find_cracks
from .bond_lookup import BondLookup
from .crack_map import CrackMap, crack_map
from .crack_raster import CrackRaster, rasterize_cracks
from .first_crack import failure_steps_from_events, first_crack, spring_after_water
from .junction_angles import JunctionAngles, junction_angle_summary, junction_angles
from .metrics import METRIC_UNITS, crack_metrics
from .raster_metrics import raster_metrics
from .skeleton_network import SkeletonNetwork, skeleton_network
from .statistics import (
    mann_whitney,
    mean_confidence_interval,
    summarize_by_parameter,
    summarize_over_seeds,
    trend_test,
)
from .top_layer import TopLayer, top_layer

__all__ = [
    "METRIC_UNITS",
    "BondLookup",
    "Clods",
    "CrackMap",
    "CrackRaster",
    "Cracks",
    "JunctionAngles",
    "SkeletonNetwork",
    "TopLayer",
    "bond_graph_metrics",
    "crack_map",
    "crack_metrics",
    "failure_steps_from_events",
    "find_clods",
    "find_cracks",
    "first_crack",
    "junction_angle_summary",
    "junction_angles",
    "mann_whitney",
    "mean_confidence_interval",
    "raster_metrics",
    "rasterize_cracks",
    "skeleton_network",
    "spring_after_water",
    "summarize_by_parameter",
    "summarize_over_seeds",
    "top_layer",
    "trend_test",
]
