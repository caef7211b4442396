"""Synthetic lattices with known cracks for the crack-analysis tests (no tests here)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def hex_lattice(n_cols: int, n_rows: int, d: float, jitter: float = 0.0, seed: int = 0):
    """2D hexagonal lattice of spacing d whose cells tile [0, Lx] x [0, Ly].

    Rows run along x, ``h = d sqrt(3) / 2`` apart, odd rows shifted by d / 2;
    particle centres sit a quarter / half cell inside the domain edges.

    Parameters
    ----------
    n_cols, n_rows : int
        Particles per row, number of rows.
    d : float
        Spacing, m.
    jitter : float
        Random displacement of each coordinate, uniform in [-jitter, jitter] d;
        bonds are those of the perfect lattice.
    seed : int

    Returns
    -------
    x : ndarray, shape (N, 2)
    bonds : ndarray, shape (M, 2), int64, i < j
    domain : (float, float)
        (Lx, Ly) = (n_cols d, n_rows h), m.
    """
    h = d * np.sqrt(3.0) / 2
    row, col = np.divmod(np.arange(n_cols * n_rows), n_cols)
    x = np.column_stack([(col + 0.25 + 0.5 * (row % 2)) * d, (row + 0.5) * h])
    bonds = cKDTree(x).query_pairs(1.01 * d, output_type="ndarray").astype(np.int64)
    bonds.sort(axis=1)
    bonds = bonds[np.lexsort((bonds[:, 1], bonds[:, 0]))]
    if jitter:
        x = x + np.random.default_rng(seed).uniform(-jitter * d, jitter * d, x.shape)
    return x, bonds, (n_cols * d, n_rows * h)


def cubic_lattice(nx: int, ny: int, nz: int, d: float):
    """3D simple cubic lattice with nearest and face-diagonal bonds.

    Returns
    -------
    x : ndarray, shape (N, 3)
        Centres at ((i + 1/2) d, (j + 1/2) d, (k + 1/2) d).
    bonds : ndarray, shape (M, 2), int64
    domain : (float, float, float)
    """
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    x = (np.column_stack([i.ravel(), j.ravel(), k.ravel()]) + 0.5) * d
    bonds = cKDTree(x).query_pairs(1.01 * np.sqrt(2) * d, output_type="ndarray").astype(np.int64)
    bonds.sort(axis=1)
    return x, bonds, (nx * d, ny * d, nz * d)


def _cross(o, a, b):
    return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])


def broken_by_lines(x, bonds, lines):
    """Mark bonds whose segment crosses any of the given line segments.

    Parameters
    ----------
    x : ndarray, shape (N, 2) or (N, 3)
        Positions (only x, y are used).
    bonds : ndarray, shape (M, 2)
    lines : sequence of ((x1, y1), (x2, y2))
        Crack traces, m.

    Returns
    -------
    ndarray, shape (M,), bool
    """
    p, q = x[bonds[:, 0], :2], x[bonds[:, 1], :2]
    broken = np.zeros(bonds.shape[0], dtype=bool)
    for a, b in lines:
        a = np.broadcast_to(np.asarray(a, float), p.shape)
        b = np.broadcast_to(np.asarray(b, float), p.shape)
        d1, d2 = _cross(a, b, p), _cross(a, b, q)
        d3, d4 = _cross(p, q, a), _cross(p, q, b)
        # A particle exactly on the line counts as lying on its left side, so
        # the crack stays continuous there.
        broken |= ((d1 < 0) != (d2 < 0)) & (d3 * d4 <= 0)
    return broken
