"""Pixel adjacency graph of a one-pixel-thin skeleton.

Skeleton pixels are joined to their 4-neighbours, and to a diagonal neighbour
only when neither pixel of the corner between them is set. Dropping those
corner-cutting diagonals turns every staircase step of an 8-connected line into
a plain path, so that on this graph a line pixel has degree 2, a line end
degree 1 and a junction degree >= 3, and edge weights (1 or sqrt 2 pixels) add
up to the path length.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_SQRT2 = float(np.sqrt(2.0))


@dataclass(frozen=True)
class SkeletonGraph:
    """Skeleton pixels and their adjacency.

    Attributes
    ----------
    rows, cols : ndarray, shape (P,), int64
        Pixel coordinates of the P skeleton pixels.
    u, v : ndarray, shape (E,), int64
        Edge end points, indices into ``rows``/``cols``.
    weight : ndarray, shape (E,), float64
        Edge length in pixels (1 or sqrt 2).
    degree : ndarray, shape (P,), int64
        Number of edges at each pixel.
    """

    rows: np.ndarray
    cols: np.ndarray
    u: np.ndarray
    v: np.ndarray
    weight: np.ndarray
    degree: np.ndarray


# Neighbour offsets (d_row, d_col) in cyclic order: orthogonal at even positions.
_RING = ((-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1))


def neighbour_table(skel: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The 8 neighbours of every skeleton pixel.

    Parameters
    ----------
    skel : ndarray, shape (ny, nx), bool

    Returns
    -------
    rows, cols : ndarray, shape (P,), int64
        Skeleton pixels.
    neighbours : ndarray, shape (P, 8), int64
        Index of each neighbour in ``rows``/``cols`` (order of ``_RING``:
        orthogonal ones in even columns), P where there is none, so that a
        per-pixel mask extended with one False entry can be indexed directly.
    """
    ny, nx = skel.shape
    rows, cols = np.nonzero(skel)
    ids = np.full((ny + 2, nx + 2), rows.size, dtype=np.int64)
    ids[rows + 1, cols + 1] = np.arange(rows.size)
    nbr = np.stack([ids[rows + 1 + dr, cols + 1 + dc] for dr, dc in _RING], axis=1)
    return rows.astype(np.int64), cols.astype(np.int64), nbr


def corner_free_degree(alive: np.ndarray, neighbours: np.ndarray) -> np.ndarray:
    """Degree of each pixel on the corner-free graph of the ``alive`` pixels.

    Parameters
    ----------
    alive : ndarray, shape (P,), bool
        Pixels still present.
    neighbours : ndarray, shape (P, 8), int64
        From :func:`neighbour_table`.

    Returns
    -------
    ndarray, shape (P,), int64 (0 for pixels not alive)
    """
    on = np.append(alive, False)[neighbours]
    orth = on[:, 0::2]
    diag = on[:, 1::2] & ~orth & ~np.roll(orth, -1, axis=1)
    return np.where(alive, orth.sum(axis=1) + diag.sum(axis=1), 0)


def skeleton_graph(skel: np.ndarray) -> SkeletonGraph:
    """Build the corner-free adjacency graph of a boolean skeleton image.

    Parameters
    ----------
    skel : ndarray, shape (ny, nx), bool
        One-pixel-thin skeleton.

    Returns
    -------
    SkeletonGraph
    """
    rows, cols, nbr = neighbour_table(np.asarray(skel, dtype=bool))
    n = rows.size
    on = nbr < n
    us, vs, ws = [], [], []
    # Each edge once: from a pixel to its E, SE, S and SW neighbours (ring
    # positions 2..5); a diagonal only when both flanking orthogonals are empty.
    for k in (2, 3, 4, 5):
        keep = on[:, k]
        if k % 2:
            keep = keep & ~on[:, k - 1] & ~on[:, (k + 1) % 8]
        src = np.flatnonzero(keep)
        us.append(src)
        vs.append(nbr[src, k])
        ws.append(np.full(src.size, _SQRT2 if k % 2 else 1.0))
    u = np.concatenate(us).astype(np.int64)
    v = np.concatenate(vs).astype(np.int64)
    weight = np.concatenate(ws)
    degree = np.bincount(u, minlength=n) + np.bincount(v, minlength=n)
    return SkeletonGraph(rows, cols, u, v, weight, degree.astype(np.int64))
