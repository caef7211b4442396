"""Crack metrics computed on the particle/bond graph of a 2D lattice.

Definitions
-----------
Clod (cell)
    A connected component of particles over *intact* bonds
    (``scipy.sparse.csgraph.connected_components``). Its area is its number of
    particles times the area per particle ``Lx * Ly / N``.
Crack
    A connected set of *broken* bonds. Two broken bonds belong to the same
    crack when they are two edges of one lattice triangle, i.e. they share a
    particle and their other two particles are bonded too (rule
    ``"triangle"``). Crack faces run along the dual facets (Voronoi edges) of
    the bonds, and two facets touch exactly when their bonds bound a common
    triangle, so a crack, straight or not, through any triangulated lattice
    (2D hexagonal; top layer of a cubic lattice with face diagonals) is one
    component, while two parallel cracks one particle row apart stay two.
    Rule ``"shared_particle"`` (any common particle) is offered for lattices
    without triangles.
Crack length
    Stereological (Cauchy-Crofton) estimate: a curve of length L crosses on
    average ``(2 / pi) L L_A`` bonds of a lattice with bond length per area
    ``L_A``, so every broken bond stands for ``pi / (2 L_A)`` of crack. For the
    hexagonal lattice this is ``pi d / (4 sqrt 3) = 0.453 d`` per bond; the
    estimate is exact on average over crack orientations and within -9 %/+5 %
    for cracks along / across the lattice rows (summing facet lengths instead
    would over-count a straight crack by 15-33 % because facets zigzag).
Through-crack
    For a bar lying along ``bar_axis``, a crack whose broken-bond midpoints
    span the bar's width: extent across the bar >= width - ``through_tolerance``
    * d. The bar is cut into ``n_pieces`` clods spanning its full width.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from dlsm.analysis.measure._validation import (
    as_bond_flags,
    as_bonds,
    as_domain,
    as_positions,
    choice,
    non_negative_int,
    positive,
)
from dlsm.analysis.measure.bond_lookup import BondLookup


@dataclass(frozen=True)
class Clods:
    """Clods of a lattice.

    Attributes
    ----------
    labels : ndarray, shape (N,), int64
        Clod index of each particle, in [0, C).
    n_particles : ndarray, shape (C,), int64
        Number of particles of each clod.
    area_m2 : ndarray, shape (C,), float64
        Area of each clod, m^2.
    kept : ndarray, shape (C,), bool
        True for clods with at least ``min_particles`` particles; the others
        (loose particles, tiny chips) are left out of the area statistics.
    """

    labels: np.ndarray
    n_particles: np.ndarray
    area_m2: np.ndarray
    kept: np.ndarray


@dataclass(frozen=True)
class Cracks:
    """Cracks (connected sets of broken bonds) of a lattice.

    Attributes
    ----------
    labels : ndarray, shape (M,), int64
        Crack index of each bond in [0, K); -1 for intact bonds.
    n_bonds : ndarray, shape (K,), int64
        Number of broken bonds of each crack.
    length_m : ndarray, shape (K,), float64
        Crofton length estimate of each crack, m.
    kept : ndarray, shape (K,), bool
        True for cracks with at least ``min_bonds`` broken bonds.
    length_per_bond_m : float
        Crack length represented by one broken bond, m.
    """

    labels: np.ndarray
    n_bonds: np.ndarray
    length_m: np.ndarray
    kept: np.ndarray
    length_per_bond_m: float


def find_clods(n_particles: int, bonds, broken, area_per_particle: float, min_particles: int = 3) -> Clods:
    """Connected components of particles over intact bonds.

    Parameters
    ----------
    n_particles : int
        Number of particles N.
    bonds : array_like, shape (M, 2), int
        Particle index pairs.
    broken : array_like, shape (M,), bool
        True where the spring is broken.
    area_per_particle : float
        Plan area of one particle, m^2 (``Lx * Ly / N``).
    min_particles : int
        Clods with fewer particles are flagged as not kept.

    Returns
    -------
    Clods
    """
    b = as_bonds(bonds, n_particles)
    br = as_bond_flags(broken, b.shape[0])
    area_per_particle = positive(area_per_particle, "area_per_particle")
    min_particles = non_negative_int(min_particles, "min_particles")
    intact = b[~br]
    graph = coo_matrix(
        (np.ones(intact.shape[0], dtype=np.int8), (intact[:, 0], intact[:, 1])),
        shape=(n_particles, n_particles),
    ).tocsr()
    _, labels = connected_components(graph, directed=False)
    labels = labels.astype(np.int64)
    counts = np.bincount(labels)
    return Clods(labels, counts, counts * area_per_particle, counts >= min_particles)


def _pairs_sharing_a_particle(ends: np.ndarray):
    """All pairs of broken bonds with a common particle.

    Parameters
    ----------
    ends : ndarray, shape (B, 2)
        Particles of the B broken bonds.

    Returns
    -------
    a, c, p : ndarray, shape (P,)
        Bond a and bond c (indices into ``ends``) share particle p.
    """
    flat = ends.ravel()
    owner = np.repeat(np.arange(ends.shape[0]), 2)
    order = np.argsort(flat, kind="stable")
    flat, owner = flat[order], owner[order]
    a_list, c_list, p_list = [], [], []
    # Entries of one particle are contiguous after sorting; comparing each entry
    # with the one k places later, k = 1, 2, ..., enumerates every pair of a run
    # (runs are at most the coordination number long, so few passes are needed).
    k = 1
    while k < flat.size:
        same = flat[k:] == flat[:-k]
        if not same.any():
            break
        a_list.append(owner[:-k][same])
        c_list.append(owner[k:][same])
        p_list.append(flat[k:][same])
        k += 1
    if not a_list:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, empty
    return np.concatenate(a_list), np.concatenate(c_list), np.concatenate(p_list)


def find_cracks(x0, bonds, broken, domain, min_bonds: int = 2, connectivity: str = "triangle") -> Cracks:
    """Connected sets of broken bonds (see module docstring for the rule).

    Parameters
    ----------
    x0 : array_like, shape (N, 2)
        Initial positions, m.
    bonds : array_like, shape (M, 2), int
        Particle index pairs.
    broken : array_like, shape (M,), bool
        True where the spring is broken.
    domain : (float, float)
        (Lx, Ly), m; sets the bond length per area of the Crofton estimate.
    min_bonds : int
        Cracks with fewer broken bonds are flagged as not kept.
    connectivity : {"triangle", "shared_particle"}
        Rule that joins two broken bonds.

    Returns
    -------
    Cracks
    """
    x = as_positions(x0, dims=(2,))
    b = as_bonds(bonds, x.shape[0])
    br = as_bond_flags(broken, b.shape[0])
    lx, ly = as_domain(domain)
    min_bonds = non_negative_int(min_bonds, "min_bonds")
    choice(connectivity, "connectivity", ("triangle", "shared_particle"))

    lengths = np.linalg.norm(x[b[:, 1]] - x[b[:, 0]], axis=1)
    total = lengths.sum()
    length_per_bond = 0.5 * np.pi * lx * ly / total if total > 0 else 0.0

    broken_idx = np.flatnonzero(br)
    n_broken = broken_idx.size
    labels = np.full(b.shape[0], -1, dtype=np.int64)
    if n_broken == 0:
        empty_i = np.zeros(0, dtype=np.int64)
        return Cracks(labels, empty_i, np.zeros(0), np.zeros(0, dtype=bool), float(length_per_bond))

    ends = b[broken_idx]
    a, c, p = _pairs_sharing_a_particle(ends)
    if connectivity == "triangle" and a.size:
        q1 = ends[a].sum(axis=1) - p  # far particle of bond a
        q2 = ends[c].sum(axis=1) - p
        closes = (BondLookup(b, x.shape[0]).find(q1, q2) >= 0) | (q1 == q2)
        a, c = a[closes], c[closes]
    graph = coo_matrix((np.ones(a.size, dtype=np.int8), (a, c)), shape=(n_broken, n_broken)).tocsr()
    _, comp = connected_components(graph, directed=False)
    labels[broken_idx] = comp
    n_bonds = np.bincount(comp).astype(np.int64)
    return Cracks(labels, n_bonds, n_bonds * length_per_bond, n_bonds >= min_bonds, float(length_per_bond))


def _extent_per_label(values: np.ndarray, labels: np.ndarray, n_labels: int) -> np.ndarray:
    """max - min of ``values`` within each label, shape (n_labels,)."""
    hi = np.full(n_labels, -np.inf)
    lo = np.full(n_labels, np.inf)
    np.maximum.at(hi, labels, values)
    np.minimum.at(lo, labels, values)
    return hi - lo


def bond_graph_metrics(
    x0,
    bonds,
    broken,
    d,
    domain,
    *,
    min_particles: int = 3,
    min_bonds: int = 2,
    bar_axis: str = "x",
    through_tolerance: float = 2.5,
    connectivity: str = "triangle",
) -> dict:
    """Clod and crack statistics of a 2D lattice from its bond graph.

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
        (Lx, Ly), m.
    min_particles : int
        Smallest clod (in particles) counted in ``n_clods`` and area statistics.
    min_bonds : int
        Smallest crack (in broken bonds) counted in ``n_cracks``.
    bar_axis : {"x", "y"}
        Long axis of the bar for through-cracks and pieces.
    through_tolerance : float
        A crack or clod spans the bar width when its extent across the bar is at
        least ``width - through_tolerance * d``.
    connectivity : {"triangle", "shared_particle"}
        Rule that joins broken bonds into cracks.

    Returns
    -------
    dict
        ``graph_n_clods``, ``graph_n_small_clods`` (ignored, < min_particles),
        ``graph_clod_area_mean_m2``, ``graph_clod_area_median_m2``,
        ``graph_clod_area_max_m2`` (m^2; NaN without kept clods),
        ``graph_n_broken_bonds``, ``graph_broken_bond_fraction``,
        ``graph_n_cracks``, ``graph_n_small_cracks`` (< min_bonds),
        ``graph_crack_length_m`` (all broken bonds, m),
        ``graph_crack_length_max_m`` (longest crack, m),
        ``graph_crack_density_per_m`` (length / Lx Ly, 1/m),
        ``graph_n_through_cracks``, ``graph_n_pieces``.
    """
    x = as_positions(x0, dims=(2,))
    b = as_bonds(bonds, x.shape[0])
    br = as_bond_flags(broken, b.shape[0])
    d = positive(d, "d")
    lx, ly = as_domain(domain)
    choice(bar_axis, "bar_axis", ("x", "y"))
    through_tolerance = float(through_tolerance)
    if not np.isfinite(through_tolerance) or through_tolerance < 0:
        raise ValueError(f"through_tolerance: must be in [0, inf) (units of d), got {through_tolerance}")
    n = x.shape[0]
    area = lx * ly

    clods = find_clods(n, b, br, area / n, min_particles)
    cracks = find_cracks(x, b, br, (lx, ly), min_bonds, connectivity)

    kept_areas = clods.area_m2[clods.kept]
    across = 1 if bar_axis == "x" else 0  # coordinate measured across the bar
    width = ly if bar_axis == "x" else lx
    need = width - through_tolerance * d

    clod_span = _extent_per_label(x[:, across], clods.labels, clods.n_particles.size)
    n_pieces = int(np.count_nonzero(clods.kept & (clod_span >= need)))

    n_through = 0
    if cracks.n_bonds.size:
        bi = np.flatnonzero(cracks.labels >= 0)
        mid = 0.5 * (x[b[bi, 0], across] + x[b[bi, 1], across])
        crack_span = _extent_per_label(mid, cracks.labels[bi], cracks.n_bonds.size)
        n_through = int(np.count_nonzero(cracks.kept & (crack_span >= need)))

    n_broken = int(br.sum())
    length = n_broken * cracks.length_per_bond_m
    return {
        "graph_n_clods": int(clods.kept.sum()),
        "graph_n_small_clods": int((~clods.kept).sum()),
        "graph_clod_area_mean_m2": float(kept_areas.mean()) if kept_areas.size else np.nan,
        "graph_clod_area_median_m2": float(np.median(kept_areas)) if kept_areas.size else np.nan,
        "graph_clod_area_max_m2": float(kept_areas.max()) if kept_areas.size else np.nan,
        "graph_n_broken_bonds": n_broken,
        "graph_broken_bond_fraction": n_broken / b.shape[0] if b.shape[0] else np.nan,
        "graph_n_cracks": int(cracks.kept.sum()),
        "graph_n_small_cracks": int((~cracks.kept).sum()),
        "graph_crack_length_m": float(length),
        "graph_crack_length_max_m": float(cracks.length_m.max()) if cracks.length_m.size else 0.0,
        "graph_crack_density_per_m": float(length / area),
        "graph_n_through_cracks": n_through,
        "graph_n_pieces": n_pieces,
    }
