"""Rasterise the broken bonds of a 2D lattice into a boolean crack image.

A broken bond (p, q) opens the facet between its two particles: the part of
the perpendicular bisector of p-q that is closer to p and q than to any other
particle (their Voronoi edge). A pixel is marked as crack when its nearest
particle p and one of its next two nearest q are separated, and the pixel
centre lies within ``width / 2`` of the bisector of p and q. Separated means
that (p, q) is a broken bond, or that p and q lie in different clods: in a
jittered packing the Voronoi neighbours of a quadrilateral can be the pair
that is not bonded, and the clod rule still closes the crack there. This
traces the facets exactly whatever the packing (hexagonal, jittered, top layer
of a cubic lattice), joins the facets of one crack without gaps at their
corners, and lets a crack that reaches the edge of the sample run out to the
image border.

Image convention: ``image[row, col]`` covers
``x in [col * px, (col + 1) * px)`` and ``y in [row * px, (row + 1) * px)``;
plot with ``imshow(image, origin="lower", extent=raster.extent)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from dlsm.analysis.measure._validation import as_bond_flags, as_bonds, as_domain, as_positions, positive
from dlsm.analysis.measure.bond_graph import find_clods
from dlsm.analysis.measure.bond_lookup import BondLookup

# Broken bonds processed per batch when collecting candidate pixels (bounds memory).
_BATCH = 65536


@dataclass(frozen=True)
class CrackRaster:
    """A crack map on a regular pixel grid.

    Attributes
    ----------
    image : ndarray, shape (ny, nx), bool
        True on crack pixels; row index along y, column index along x.
    pixel_size : float
        Pixel edge length, m.
    extent : tuple of float
        (xmin, xmax, ymin, ymax) of the image, m.
    """

    image: np.ndarray
    pixel_size: float
    extent: tuple

    @property
    def area_m2(self) -> float:
        """Area covered by the image, m^2."""
        return float(self.image.size * self.pixel_size**2)

    def pixel_centres(self, rows, cols) -> np.ndarray:
        """(x, y) of pixel centres, shape (K, 2), m."""
        rows = np.asarray(rows, dtype=np.float64)
        cols = np.asarray(cols, dtype=np.float64)
        return np.column_stack(
            [self.extent[0] + (cols + 0.5) * self.pixel_size, self.extent[2] + (rows + 0.5) * self.pixel_size]
        )


def rasterize_cracks(x0, bonds, broken, d, domain, pixel_size=None, width=None) -> CrackRaster:
    """Draw the facets of the broken bonds on a pixel grid.

    Parameters
    ----------
    x0 : array_like, shape (N, 2)
        Initial positions, m, covering [0, Lx] x [0, Ly].
    bonds : array_like, shape (M, 2), int
        Particle index pairs.
    broken : array_like, shape (M,), bool
        True where the spring is broken.
    d : float
        Particle spacing, m.
    domain : (float, float)
        (Lx, Ly), m; the image covers [0, Lx] x [0, Ly].
    pixel_size : float, optional
        Pixel size, m; default d / 4.
    width : float or array_like of shape (M,), optional
        Drawn crack width, m (per bond if an array, e.g. a measured opening);
        default ``max(d / 2, 2 pixels)``: independent of the pixel size, and
        never thinner than 2 pixels, the thinnest band that stays 4-connected
        and so always separates the clods on either side.

    Returns
    -------
    CrackRaster
    """
    x = as_positions(x0, dims=(2,))
    b = as_bonds(bonds, x.shape[0])
    br = as_bond_flags(broken, b.shape[0])
    d = positive(d, "d")
    lx, ly = as_domain(domain)
    px = d / 4 if pixel_size is None else positive(pixel_size, "pixel_size")
    nx, ny = int(np.ceil(lx / px - 1e-9)), int(np.ceil(ly / px - 1e-9))
    if nx * ny > 4e8:
        raise ValueError(
            f"pixel_size: {px} m gives a {ny} x {nx} image (> 4e8 pixels); "
            f"use a pixel_size >= {np.sqrt(lx * ly / 4e8):.3g} m"
        )
    if width is None:
        w_bond = np.full(b.shape[0], max(0.5 * d, 2.0 * px))
    else:
        w_bond = np.asarray(width, dtype=np.float64)
        if w_bond.ndim == 0:
            w_bond = np.full(b.shape[0], float(w_bond))
        if w_bond.shape != (b.shape[0],):
            raise ValueError(f"width: expected a scalar or shape ({b.shape[0]},), got {w_bond.shape}")
        wb = w_bond[br]
        if wb.size and not (np.all(np.isfinite(wb)) and np.all(wb > 0)):
            raise ValueError(f"width: must be in (0, inf) m for broken bonds, got min {wb.min()}")
    raster = CrackRaster(np.zeros((ny, nx), dtype=bool), px, (0.0, nx * px, 0.0, ny * px))
    broken_idx = np.flatnonzero(br)
    if broken_idx.size == 0 or x.shape[0] < 2:
        return raster

    ends = b[broken_idx]
    lengths = np.linalg.norm(x[ends[:, 1]] - x[ends[:, 0]], axis=1)
    # A facet point is at most about one bond length from the bond midpoint
    # (half a facet inside the sample, plus the run-out to the image border).
    reach = lengths.max() + 0.5 * w_bond[broken_idx].max()
    r_pix = int(np.ceil(reach / px))
    dr, dc = np.mgrid[-r_pix : r_pix + 1, -r_pix : r_pix + 1]
    inside = dr**2 + dc**2 <= (r_pix + 0.5) ** 2
    dr, dc = dr[inside], dc[inside]

    candidate = np.zeros((ny, nx), dtype=bool)
    mid = 0.5 * (x[ends[:, 0]] + x[ends[:, 1]])
    for start in range(0, mid.shape[0], _BATCH):
        m = mid[start : start + _BATCH]
        r0 = np.floor(m[:, 1] / px).astype(np.int64)
        c0 = np.floor(m[:, 0] / px).astype(np.int64)
        rr = (r0[:, None] + dr[None, :]).ravel()
        cc = (c0[:, None] + dc[None, :]).ravel()
        ok = (rr >= 0) & (rr < ny) & (cc >= 0) & (cc < nx)
        candidate[rr[ok], cc[ok]] = True

    rows, cols = np.nonzero(candidate)
    pts = raster.pixel_centres(rows, cols)
    k = min(3, x.shape[0])
    dist, near = cKDTree(x).query(pts, k=k, workers=-1)
    lookup = BondLookup(b, x.shape[0])
    clod = find_clods(x.shape[0], b, br, 1.0, 0).labels
    default_width = np.median(w_bond[broken_idx])
    mark = np.zeros(rows.size, dtype=bool)
    p = near[:, 0]
    for j in range(1, k):
        q = near[:, j]
        bond = lookup.find(p, q)
        is_bond = bond >= 0
        broken_bond = np.zeros(rows.size, dtype=bool)
        broken_bond[is_bond] = br[bond[is_bond]]
        ok = broken_bond | (clod[p] != clod[q])
        half = 0.5 * np.where(broken_bond, w_bond[np.maximum(bond, 0)], default_width)[ok]
        sep = np.linalg.norm(x[q[ok]] - x[p[ok]], axis=1)
        # Distance from the pixel centre to the bisector of p and q.
        off = (dist[ok, j] ** 2 - dist[ok, 0] ** 2) / (2.0 * sep)
        hit = np.zeros(rows.size, dtype=bool)
        hit[ok] = off <= half
        mark |= hit
    raster.image[rows[mark], cols[mark]] = True
    return raster
