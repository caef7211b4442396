"""`dlsm bench --analysis`: how long the crack-network analysis of one large run takes.

The run is synthetic but shaped like a drying plate: a hexagonal lattice of about n_particles,
cut into random Voronoi cells (seeds at least 20 mm apart) whose bonds across cells are broken,
each cell shrunk towards its seed by 1.2 % so that every crack opens. One core, the analysis
only (the pattern is built before the clock starts); the first call, which compiles skan's
numba kernels, is timed apart.
"""
from __future__ import annotations

import statistics
import time

import numpy as np
from scipy.spatial import cKDTree

from dlsm import _core
from dlsm.analysis.measure.crack_network import bond_openings, crack_network


def synthetic_cracked_plate(n_particles: int = 100_000, d: float = 2e-3, seed: int = 1):
    """(x0, bonds, broken, displacement, domain) of a square plate cut into Voronoi cells."""
    side = (n_particles * d * d * 3**0.5 / 2) ** 0.5
    lat = _core.hexagonal_lattice(side, side, d, 0.004)
    x0 = np.asarray(lat.x0)[:, :2].copy()
    bonds = np.asarray(lat.bonds).astype(np.int64)
    dom = tuple(np.asarray(lat.extent)[:2])
    rng = np.random.default_rng(seed)
    seeds = []
    for _ in range(200_000):
        p = rng.uniform(0, 1, 2) * np.array(dom)
        if all(np.hypot(*(p - q)) >= 0.02 for q in seeds):
            seeds.append(p)
        if len(seeds) >= int(dom[0] * dom[1] / 0.02**2 / 1.6):
            break
    seeds = np.array(seeds)
    _, region = cKDTree(seeds).query(x0)
    broken = region[bonds[:, 0]] != region[bonds[:, 1]]
    u = -0.012 * (x0 - seeds[region])
    return x0, bonds, broken, u, dom


def run_analysis_bench(n_particles: int = 100_000, repeats: int = 3) -> dict:
    x0, bonds, broken, u, dom = synthetic_cracked_plate(n_particles)
    opening = bond_openings(x0, u, bonds)
    times = []
    for _ in range(repeats + 1):
        t0 = time.perf_counter()
        net = crack_network(x0, bonds, broken, opening, dom, displacement=u)
        times.append(time.perf_counter() - t0)
    return {"analysis_n_particles": len(x0), "analysis_n_bonds": len(bonds),
            "analysis_first_call_s": times[0], "analysis_s": statistics.median(times[1:]),
            "analysis_repeat_times_s": times[1:], "analysis_n_cells": net.n_cells,
            "analysis_n_junctions": net.n_junctions}
