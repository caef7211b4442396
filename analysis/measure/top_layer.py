"""Reduce a 3D run to the 2D crack map of its top (drying) surface."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from dlsm.analysis.measure._validation import as_bond_flags, as_bonds, as_positions, positive


class TopLayer(NamedTuple):
    """The 2D sub-problem formed by the top layer of a 3D packing.

    Attributes
    ----------
    positions : ndarray, shape (n, 2)
        In-plane (x, y) initial positions of the top-layer particles, m.
    bonds : ndarray, shape (m, 2), int64
        Bonds with both ends in the top layer, re-indexed into ``positions``.
    broken : ndarray, shape (m,), bool
        Broken flags of those bonds.
    particle_index : ndarray, shape (n,), int64
        Index in the 3D particle arrays of each top-layer particle.
    bond_index : ndarray, shape (m,), int64
        Index in the 3D bond arrays of each top-layer bond (use it to pick
        failure steps or widths of the same bonds).
    """

    positions: np.ndarray
    bonds: np.ndarray
    broken: np.ndarray
    particle_index: np.ndarray
    bond_index: np.ndarray


def top_layer(x0, bonds, broken, d) -> TopLayer:
    """Extract the top layer of a 3D run as a 2D problem.

    The top layer is the set of particles with ``z >= max(z) - 0.5 d``: half a
    spacing selects one lattice layer even with jittered positions (< 0.3 d).
    Bonds are kept when both their particles are in the layer, so in-plane
    bonds remain and vertical or inclined ones are dropped.

    Parameters
    ----------
    x0 : array_like, shape (N, 3)
        Initial positions, m. An (N, 2) input is returned unchanged.
    bonds : array_like, shape (M, 2), int
        Particle index pairs.
    broken : array_like, shape (M,), bool
        True where the spring is broken.
    d : float
        Particle spacing, m (> 0).

    Returns
    -------
    TopLayer
    """
    x = as_positions(x0)
    b = as_bonds(bonds, x.shape[0])
    br = as_bond_flags(broken, b.shape[0])
    d = positive(d, "d")
    if x.shape[1] == 2:
        return TopLayer(x, b, br, np.arange(x.shape[0]), np.arange(b.shape[0]))
    z = x[:, 2]
    in_top = z >= z.max() - 0.5 * d
    particle_index = np.flatnonzero(in_top)
    new_index = np.full(x.shape[0], -1, dtype=np.int64)
    new_index[particle_index] = np.arange(particle_index.size)
    bond_index = np.flatnonzero(in_top[b[:, 0]] & in_top[b[:, 1]])
    return TopLayer(
        positions=x[particle_index, :2].copy(),
        bonds=new_index[b[bond_index]],
        broken=br[bond_index],
        particle_index=particle_index,
        bond_index=bond_index,
    )
