"""Which water bonds are weak: the paper's bond-scale white noise, or a spatial random field with
a correlation length in metres.

The paper picks a fraction r of the water bonds at random, independently of one another (white
noise at the bond scale): refining the lattice then refines the heterogeneity with it, so the
weak bonds' spatial statistics change with d. With ``heterogeneity.correlation_length`` > 0 the
weak bonds are instead where a Gaussian random field is lowest (after Grassl and Bazant 2009,
who give lattice heterogeneity its own length):

1. White noise on a grid of fixed physical cell h = correlation_length / 4 from two correlation
   lengths before the body's origin, over the body and a margin of two correlation lengths; each
   cell's value depends only on the seed and the cell's index, so the field does not know the
   lattice.
2. Smoothed by a Gaussian kernel of standard deviation correlation_length / 2, so that the field's
   covariance is exp(-s^2 / correlation_length^2) at distance s.
3. Read at every bond's midpoint (linear interpolation); the k = round(r x bonds) bonds with the
   lowest values are weak (ties broken by bond index), so the weak fraction is exactly r.

For a given seed the field is the same function of position at every d: the weak regions sit in
the same places, and the weak fraction and its correlation length do not change with the spacing.
correlation_length = 0 keeps the paper's white noise (``_core.choose_weak_bonds``).
"""
from __future__ import annotations

import numpy as np

from . import _core
from .errors import SceneError

#: Grid cells per correlation length (the field is smooth on this scale).
CELLS_PER_LENGTH = 4
#: Largest field grid (cells); a finer one is refused with the smallest length allowed.
MAX_CELLS = 40_000_000


def _splitmix64(x: np.ndarray) -> np.ndarray:
    """The splitmix64 finaliser (uint64, wrapping arithmetic): a counter-based random bit mixer."""
    x = x + np.uint64(0x9E3779B97F4A7C15)
    x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


def _white_noise(shape: tuple[int, ...], seed: int) -> np.ndarray:
    """Standard normal samples, each a function of the seed and its cell's grid index alone
    (counter-based: splitmix64 of the index), so a cell at a given place gets the same value
    whatever the size of the grid, i.e. whatever the lattice; by the inverse normal CDF of
    53-bit uniforms in (0, 1)."""
    with np.errstate(over="ignore"):
        key = np.full(shape, _splitmix64(np.uint64(int(seed) & 0xFFFFFFFFFFFFFFFF)), dtype=np.uint64)
        for axis, n in enumerate(shape):  # each index mixed on its own first: no two seeds line up
            index = np.arange(n, dtype=np.uint64) + np.uint64(axis << 56)
            key = _splitmix64(key ^ _splitmix64(index).reshape([-1 if a == axis else 1 for a in range(len(shape))]))
    u = ((key >> np.uint64(11)).astype(np.float64) + 0.5) * 2.0**-53
    from scipy import special  # imported here: 1 s of scipy that most runs do not need

    return special.ndtri(u)


def gaussian_field(points: np.ndarray, extent, correlation_length: float, seed: int) -> np.ndarray:
    """Values at ``points`` (N, dim) [m] of a zero-mean Gaussian random field over the box [0,
    extent] with covariance exp(-s^2 / correlation_length^2) (up to a constant variance)."""
    from scipy import ndimage  # imported here, as special above

    ell = float(correlation_length)
    pts = np.asarray(points, np.float64)
    dim = pts.shape[1]
    h = ell / CELLS_PER_LENGTH
    margin = 2.0 * ell
    shape = tuple(int(np.ceil((float(extent[a]) + 2 * margin) / h)) + 1 for a in range(dim))
    cells = int(np.prod(shape, dtype=np.int64))
    if cells > MAX_CELLS:
        smallest = ell * (cells / MAX_CELLS) ** (1.0 / dim)
        raise SceneError(f"heterogeneity.correlation_length = {ell:g} m needs a random-field grid of {cells:,} "
                         f"cells (at most {MAX_CELLS:,}); use at least {smallest:.3g} m for this body")
    noise = _white_noise(shape, seed)
    field = ndimage.gaussian_filter(noise, sigma=0.5 * ell / h, mode="reflect", truncate=4.0)
    coords = (pts.T + margin) / h
    return ndimage.map_coordinates(field, coords, order=1, mode="nearest")


def choose_weak_bonds(lattice: _core.Lattice, ratio: float, correlation_length: float, seed: int) -> np.ndarray:
    """Indices (sorted, int32) of the weak water bonds of ``lattice``: the paper's white noise
    for correlation_length 0, else the lowest bonds of a Gaussian random field (module
    docstring). The count is round(ratio x bonds) either way (_core.weak_bond_count, which also
    refuses a ratio outside [0, 1])."""
    if not correlation_length >= 0.0:
        raise SceneError(f"heterogeneity.correlation_length = {correlation_length!r} is out of range: allowed >= 0")
    if correlation_length == 0.0:
        return np.asarray(_core.choose_weak_bonds(lattice.n_bonds, ratio, seed), np.int32)
    bonds = np.asarray(lattice.bonds, np.int64).reshape(-1, 2)
    x0 = np.asarray(lattice.x0, np.float64)
    k = _core.weak_bond_count(len(bonds), ratio)
    if k == 0:
        return np.zeros(0, np.int32)
    mid = 0.5 * (x0[bonds[:, 0]] + x0[bonds[:, 1]])
    dim = int(lattice.dim)
    values = gaussian_field(mid[:, :dim], np.asarray(lattice.extent)[:dim], correlation_length, seed)
    lowest = np.argsort(values, kind="stable")[:k]
    return np.sort(lowest).astype(np.int32)
