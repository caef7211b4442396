"""Clean-up of crack skeletons: spur pruning and removal of specks."""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from dlsm.analysis.measure.skeleton_graph import corner_free_degree, neighbour_table

_EIGHT = np.ones((3, 3), dtype=bool)


def prune_spurs(skel: np.ndarray, length_px: int) -> np.ndarray:
    """Remove side branches shorter than ``length_px`` pixels.

    Classic morphological pruning: peel end pixels ``length_px`` times (spurs
    vanish, true line ends get shorter), then regrow the surviving ends along
    the original skeleton by the same amount. Skeletonisation of a band with a
    bumpy outline leaves such spurs; they would count as false ends and
    junctions. Lines that would vanish entirely (short isolated cracks) are
    kept whole. Works on the list of skeleton pixels, not the whole image.

    Parameters
    ----------
    skel : ndarray, shape (ny, nx), bool
        One-pixel-thin skeleton.
    length_px : int
        Spur length removed, pixels (0 leaves the skeleton unchanged).

    Returns
    -------
    ndarray, shape (ny, nx), bool
    """
    skel = skel.astype(bool)
    if length_px <= 0 or not skel.any():
        return skel.copy()
    rows, cols, nbr = neighbour_table(skel)
    n = rows.size
    alive = np.ones(n, dtype=bool)
    for _ in range(length_px):
        alive &= corner_free_degree(alive, nbr) > 1
    grown = alive & (corner_free_degree(alive, nbr) <= 1)
    for _ in range(length_px):
        grown |= np.append(grown, False)[nbr].any(axis=1)
    # Whole pieces that peeling removed are short isolated cracks: keep them.
    has = nbr < n
    src = np.repeat(np.arange(n), 8)[has.ravel()]
    graph = coo_matrix((np.ones(src.size, dtype=np.int8), (src, nbr[has])), shape=(n, n))
    _, piece = connected_components(graph, directed=False)
    survived = np.zeros(piece.max() + 1, dtype=bool)
    survived[piece[alive]] = True
    keep = alive | grown | ~survived[piece]
    out = np.zeros_like(skel)
    out[rows[keep], cols[keep]] = True
    return out


def remove_specks(skel: np.ndarray, min_pixels: int) -> np.ndarray:
    """Drop 8-connected skeleton pieces of fewer than ``min_pixels`` pixels.

    Parameters
    ----------
    skel : ndarray, shape (ny, nx), bool
    min_pixels : int

    Returns
    -------
    ndarray, shape (ny, nx), bool
    """
    skel = skel.astype(bool)
    if min_pixels <= 1 or not skel.any():
        return skel.copy()
    labels, _ = ndimage.label(skel, structure=_EIGHT)
    size = np.bincount(labels.ravel())
    keep = size >= min_pixels
    keep[0] = False
    return keep[labels]
