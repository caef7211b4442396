"""Vectorised lookup of a bond index from its two particle indices."""

from __future__ import annotations

import numpy as np


class BondLookup:
    """Find the index of the bond joining particles (i, j), in either order.

    Bonds are keyed by ``min(i, j) * N + max(i, j)`` and kept sorted, so a batch
    of K queries costs one ``np.searchsorted`` (O(K log M)) and no Python loop.

    Parameters
    ----------
    bonds : ndarray, shape (M, 2), int64
        Particle index pairs (already validated).
    n_particles : int
        Number of particles N (keys need N**2 < 2**63, i.e. N < 3e9).
    """

    def __init__(self, bonds: np.ndarray, n_particles: int):
        self._n = np.int64(n_particles)
        keys = self._keys(bonds[:, 0], bonds[:, 1])
        self._order = np.argsort(keys, kind="stable")
        self._sorted = keys[self._order]

    def _keys(self, i, j) -> np.ndarray:
        i = np.asarray(i, dtype=np.int64)
        j = np.asarray(j, dtype=np.int64)
        return np.minimum(i, j) * self._n + np.maximum(i, j)

    def find(self, i, j) -> np.ndarray:
        """Bond index for each pair, -1 where no such bond exists.

        Parameters
        ----------
        i, j : array_like, shape (K,), int
            Particle indices of the queried pairs.

        Returns
        -------
        ndarray, shape (K,), int64
        """
        keys = self._keys(i, j)
        if self._sorted.size == 0:
            return np.full(keys.shape, -1, dtype=np.int64)
        pos = np.searchsorted(self._sorted, keys)
        pos_c = np.minimum(pos, self._sorted.size - 1)
        hit = self._sorted[pos_c] == keys
        return np.where(hit, self._order[pos_c], -1).astype(np.int64)
