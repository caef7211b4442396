"""The raster crack map of a run: image, clods, skeleton network, junction angles."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from skimage.measure import label

from dlsm.analysis.measure._validation import as_positions, positive
from dlsm.analysis.measure.crack_raster import CrackRaster, rasterize_cracks
from dlsm.analysis.measure.junction_angles import JunctionAngles, junction_angles
from dlsm.analysis.measure.skeleton_network import SkeletonNetwork, skeleton_network
from dlsm.analysis.measure.top_layer import top_layer


@dataclass(frozen=True)
class CrackMap:
    """Everything measured on the rasterised crack map (ready to plot).

    Attributes
    ----------
    raster : CrackRaster
        Crack image, pixel size and extent.
    clod_labels : ndarray, shape (ny, nx), int
        Label of the clod (4-connected non-crack region) of each pixel,
        1..n; 0 on crack pixels.
    network : SkeletonNetwork
        Skeleton, junctions, ends and segments.
    angles : JunctionAngles
        Branch angles at the junctions.
    """

    raster: CrackRaster
    clod_labels: np.ndarray
    network: SkeletonNetwork
    angles: JunctionAngles

    @property
    def image(self) -> np.ndarray:
        """Crack pixels, shape (ny, nx), bool (``imshow(origin="lower")``)."""
        return self.raster.image

    @property
    def skeleton(self) -> np.ndarray:
        """Skeleton pixels, shape (ny, nx), bool."""
        return self.network.skeleton

    @property
    def extent(self) -> tuple:
        """(xmin, xmax, ymin, ymax), m, for ``imshow(extent=...)``."""
        return self.raster.extent


def crack_map(
    x0,
    bonds,
    broken,
    d,
    domain,
    *,
    pixel_size=None,
    crack_width=None,
    junction_merge_distance=None,
    prune_length=None,
    length_step=None,
    probe_distance=None,
) -> CrackMap:
    """Rasterise the cracks of a run and analyse the image.

    Parameters
    ----------
    x0 : array_like, shape (N, 2) or (N, 3)
        Initial positions, m; for 3D runs the top layer is used.
    bonds : array_like, shape (M, 2), int
        Particle index pairs.
    broken : array_like, shape (M,), bool
        True where the spring is broken.
    d : float
        Particle spacing, m.
    domain : (Lx, Ly) or (Lx, Ly, Lz)
        Sample size, m.
    pixel_size : float, optional
        Pixel size, m (default d / 4).
    crack_width : float or array_like of shape (M,), optional
        Drawn crack width, m, scalar or per bond (default max(d / 2, 2 pixels)).
    junction_merge_distance : float, optional
        Branch points closer than this are one junction, m (default 1.5 d).
    prune_length : float, optional
        Skeleton spurs shorter than this are removed, m (default d).
    length_step : float, optional
        Sampling step of segment polylines, m (default 2 d).
    probe_distance : float, optional
        Where junction branch directions are taken, m (default 3 d).

    Returns
    -------
    CrackMap
    """
    x = as_positions(x0)
    d = positive(d, "d")
    if x.shape[1] == 3:
        layer = top_layer(x, bonds, broken, d)
        if crack_width is not None and np.ndim(crack_width) == 1:
            crack_width = np.asarray(crack_width, dtype=np.float64)[layer.bond_index]
        x, bonds, broken = layer.positions, layer.bonds, layer.broken
    raster = rasterize_cracks(x, bonds, broken, d, domain, pixel_size, crack_width)
    px = raster.pixel_size

    def option(value, default, name):
        return default if value is None else positive(value, name)

    network = skeleton_network(
        raster.image,
        px,
        (raster.extent[0], raster.extent[2]),
        junction_merge_distance=option(junction_merge_distance, 1.5 * d, "junction_merge_distance"),
        prune_length=option(prune_length, d, "prune_length"),
        length_step=option(length_step, 2.0 * d, "length_step"),
        min_length=d,
    )
    angles = junction_angles(network, option(probe_distance, 3.0 * d, "probe_distance"))
    clods = label(~raster.image, connectivity=1, background=0)
    return CrackMap(raster, clods, network, angles)
