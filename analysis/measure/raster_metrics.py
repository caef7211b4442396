"""Image-analysis crack metrics (as CIAS computes them on photographs) of a crack map.

Definitions follow Tang et al. (2008) and Liu et al. (2013, CIAS):
crack intensity factor CIF = crack area / surface area; clods = non-crack
regions (4-connected, so an 8-connected crack line separates them); nodes =
junctions + free ends (ends at the sample border included); segments =
skeleton branches between nodes; crack width = crack area / skeleton length,
with the length measured along the pixel path (every facet zigzag) so that it
returns the drawn width.
"""

from __future__ import annotations

import numpy as np

from dlsm.analysis.measure._validation import positive
from dlsm.analysis.measure.crack_map import CrackMap
from dlsm.analysis.measure.junction_angles import junction_angle_summary


def raster_metrics(cmap: CrackMap, min_clod_area: float) -> dict:
    """Scalar metrics of a rasterised crack map.

    Parameters
    ----------
    cmap : CrackMap
        Output of :func:`crack_map`.
    min_clod_area : float
        Clods smaller than this are counted in ``raster_n_small_clods`` and left
        out of the area statistics, m^2.

    Returns
    -------
    dict
        ``raster_cif`` (-), ``raster_crack_area_m2``, ``raster_crack_length_m``
        (skeleton length), ``raster_crack_density_per_m`` (length / area, 1/m),
        ``raster_crack_width_mean_m``, ``raster_n_clods``,
        ``raster_n_small_clods``, ``raster_clod_area_mean_m2``,
        ``raster_clod_area_median_m2``, ``raster_clod_area_max_m2``,
        ``raster_n_nodes``, ``raster_n_ends``, ``raster_n_junctions``,
        ``raster_n_junctions_3``, ``raster_n_junctions_4plus``,
        ``raster_n_nodes_per_m2``, ``raster_n_segments``,
        ``raster_n_segments_per_m2``, ``raster_segment_length_mean_m``,
        ``raster_junction_min_angle_mean_deg``,
        ``raster_junction_max_angle_mean_deg``,
        ``raster_frac_right_angle_junctions``, ``raster_frac_t_junctions``.
        Means over an empty set are NaN.
    """
    min_clod_area = positive(min_clod_area, "min_clod_area")
    px2 = cmap.raster.pixel_size**2
    area = cmap.raster.area_m2
    crack_area = float(np.count_nonzero(cmap.image)) * px2
    clod_area = np.bincount(cmap.clod_labels.ravel())[1:] * px2
    kept = clod_area[clod_area >= min_clod_area]
    net = cmap.network
    length = net.total_length_m
    n_nodes = net.n_ends + net.n_junctions
    seg = net.segment_length_m
    out = {
        "raster_cif": crack_area / area,
        "raster_crack_area_m2": crack_area,
        "raster_crack_length_m": length,
        "raster_crack_density_per_m": length / area,
        "raster_crack_width_mean_m": crack_area / net.path_length_m if net.path_length_m > 0 else np.nan,
        "raster_n_clods": int(kept.size),
        "raster_n_small_clods": int(clod_area.size - kept.size),
        "raster_clod_area_mean_m2": float(kept.mean()) if kept.size else np.nan,
        "raster_clod_area_median_m2": float(np.median(kept)) if kept.size else np.nan,
        "raster_clod_area_max_m2": float(kept.max()) if kept.size else np.nan,
        "raster_n_nodes": int(n_nodes),
        "raster_n_ends": net.n_ends,
        "raster_n_junctions": net.n_junctions,
        "raster_n_nodes_per_m2": n_nodes / area,
        "raster_n_segments": net.n_segments,
        "raster_n_segments_per_m2": net.n_segments / area,
        "raster_segment_length_mean_m": float(seg.mean()) if seg.size else np.nan,
    }
    summary = junction_angle_summary(cmap.angles)
    for key in (
        "n_junctions_3",
        "n_junctions_4plus",
        "junction_min_angle_mean_deg",
        "junction_max_angle_mean_deg",
        "frac_right_angle_junctions",
        "frac_t_junctions",
    ):
        out["raster_" + key] = summary[key]
    return out
