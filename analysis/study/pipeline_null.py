"""The T share the crack-network pipeline reports for junctions of random branch directions.

The random-branch null of dlsm.analysis.measure.junction_null (5/12 at the T rule's 150 degrees)
counts every junction of three random directions with its exact angles: 0.4167 T, 0.0625 Y and
0.52 narrow fans (no pair near straight, one angle above 210 degrees). The pipeline does not see
the fans so: two branches a few tens of degrees apart merge within the closing length of the
node, and the junction is lost or found further out, where the merged band forks, as a T. So the
share of T among the degree-3 junctions the pipeline reports is higher for random directions
than 5/12 (0.56-0.66 on the 2D plate at d = 3 mm for branches of 36-9 mm opened 1.4 mm, 40
drawings, measured 2026-12-25 on M1; docs/claims.md under C12).

This module measures that null the way the claims' data are measured: junctions of three
uniformly random directions ("stars", their branches as long as the study's mean crack segment)
drawn on the study's own plan lattice (its first run's particles and bonds; a 3D run's top
layer), the bonds crossing a branch broken, the material beside each branch moved apart by the
study's mean crack width (so the drawn band is as wide as the data's, which the closing, the
spur pruning and the merging of nodes read), the drawing measured by
dlsm.analysis.measure.crack_network with the workflow's settings, and T and Y counted among the
degree-3 nodes it finds. The stars are independent by construction, so their T share has an
exact binomial interval. The claims on T shares (C5, C12) test against this null
(claims.data.t_share_test). The null depends on the branch length (above), which is set to the
study's mean crack segment and not varied.
"""
from __future__ import annotations

import numpy as np

from dlsm.analysis.measure.crack_network import DEFAULTS as NETWORK_DEFAULTS
from dlsm.analysis.measure.crack_network import bond_openings, crack_network, facet_geometry
from dlsm.analysis.study.statistics import binomial_test

#: Opening of a drawn crack [m] where no width is given: five times the network's smallest
#: opening, so every cut bond is in a crack.
OPENING_M = 5.0 * NETWORK_DEFAULTS["opening_min_m"]


def _crosses(p, q, a, b) -> np.ndarray:
    """Which segments p[k]-q[k] (arrays (M, 2)) cross the segment a-b (proper crossings)."""
    def side(u, v, w):
        return np.sign((v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1])
                       - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0]))
    a, b = np.asarray(a, float)[None], np.asarray(b, float)[None]
    return (side(p, q, a) != side(p, q, b)) & (side(a, b, p) != side(a, b, q))


def draw_star(x0, bonds, centre, directions_deg, branch_m) -> np.ndarray:
    """The bonds cut by a star: branches of length ``branch_m`` from ``centre`` in the given
    directions (degrees from the x axis); (M,) bool."""
    p, q = x0[bonds[:, 0]], x0[bonds[:, 1]]
    cut = np.zeros(len(bonds), bool)
    for a in np.radians(np.asarray(directions_deg, float)):
        cut |= _crosses(p, q, centre, np.asarray(centre, float) + branch_m * np.array([np.cos(a), np.sin(a)]))
    return cut


def star_displacement(x0, centre, directions_deg, branch_m, width_m, spacing: float) -> np.ndarray:
    """A displacement that opens each branch of a star by ``width_m``: the particles within three
    spacings of a branch (along its length) move half the width away from it on either side;
    (N, 2). Where branches meet, their moves add."""
    u = np.zeros_like(x0)
    rel = x0 - np.asarray(centre, float)
    for a in np.radians(np.asarray(directions_deg, float)):
        t, n = np.array([np.cos(a), np.sin(a)]), np.array([-np.sin(a), np.cos(a)])
        along, across = rel @ t, rel @ n
        near = (along >= 0.0) & (along <= branch_m) & (np.abs(across) < 3.0 * spacing)
        u[near] += 0.5 * width_m * np.sign(across[near])[:, None] * n
    return u


def star_centres(domain, spacing: float, branch_m: float, bridge_m: float) -> np.ndarray:
    """Star centres on a square grid whose pitch keeps the stars apart (two branches, the
    network's bridging reach and four spacings) and every branch inside the plan; (S, 2)."""
    pitch = 2.0 * branch_m + bridge_m + 4.0 * spacing
    xs = np.arange(0.5 * pitch, float(domain[0]) - 0.5 * pitch + 1e-12, pitch)
    ys = np.arange(0.5 * pitch, float(domain[1]) - 0.5 * pitch + 1e-12, pitch)
    return np.array([(x, y) for x in xs for y in ys], float).reshape(-1, 2)


def pipeline_t_share(x0, bonds, domain, spacing: float, branch_m: float, patterns: int = 20, seed: int = 1,
                     settings: dict | None = None, width_m: float | None = None) -> dict:
    """The T share the pipeline reports for stars of three uniformly random directions.

    Parameters
    ----------
    x0, bonds : the plan lattice (N, 2) and its bonds (M, 2); domain : (lx, ly) [m]; spacing : d [m].
    branch_m : length of each branch [m]; patterns : drawings, each with one star per grid point
    (star_centres); seed : of the directions and of the centres' offsets (up to d/4).
    settings : crack_network settings (the workflow config's ``crack_network``).
    width_m : the drawn cracks' opening [m] (star_displacement); None: no displacement, each cut
    bond open by OPENING_M and drawn on the reference body.

    Returns
    -------
    dict
        ``stars``, ``T``, ``Y`` (degree-3 nodes found, T by the network's rule), ``share`` = T / (T + Y)
        with its exact binomial 95 % interval ``ci_low``, ``ci_high`` (NaN without a degree-3 node),
        ``branch_m`` and ``patterns``.
    """
    x0 = np.asarray(x0, float)[:, :2]
    bonds = np.asarray(bonds, np.int64).reshape(-1, 2)
    s = {**NETWORK_DEFAULTS, **(settings or {})}
    centres = star_centres(domain, spacing, branch_m, s["bridge_m"])
    rng = np.random.default_rng(seed)
    facets = facet_geometry(x0, bonds)
    t = y = 0
    for _ in range(int(patterns) if len(centres) else 0):
        cut, u = np.zeros(len(bonds), bool), np.zeros_like(x0)
        for c in centres:
            centre, directions = c + rng.uniform(-0.25, 0.25, 2) * spacing, rng.random(3) * 360.0
            cut |= draw_star(x0, bonds, centre, directions, branch_m)
            if width_m is not None:
                u += star_displacement(x0, centre, directions, branch_m, width_m, spacing)
        if width_m is None:
            net = crack_network(x0, bonds, cut, np.where(cut, OPENING_M, 0.0), domain, facets=facets,
                                **(settings or {}))
        else:
            net = crack_network(x0, bonds, cut, bond_openings(x0, u, bonds), domain, displacement=u, facets=facets,
                                **(settings or {}))
        t, y = t + int(net.n_T), y + int(net.n_Y)
    out = {"stars": int(patterns) * len(centres), "T": t, "Y": y, "share": np.nan, "ci_low": np.nan,
           "ci_high": np.nan, "branch_m": float(branch_m), "width_m": width_m, "patterns": int(patterns),
           "seed": int(seed), "why": "" if t + y else ("no room for a star on the plan" if not len(centres) else
                                                       "no degree-3 node found")}
    if t + y:
        b = binomial_test(t, t + y, 0.5)
        out.update(share=b["share"], ci_low=b["ci_low"], ci_high=b["ci_high"])
    return out


def study_t_null(ds, patterns: int, settings: dict | None = None, seed: int = 1) -> dict:
    """:func:`pipeline_t_share` on a study's own plan lattice (its first run file: a 2D run's
    particles, a 3D run's top layer) with branches as long as its mean crack segment
    (net_total_length_m / net_n_segments over its runs with segments) and open by its mean crack
    width (net_mean_width_m); where it cannot be measured, a share of NaN with the reason
    (``why``), so that the claims say so rather than fall back to another null."""
    from pathlib import Path

    from dlsm.analysis.measure.run_metrics import run_domain, run_plan
    from dlsm.analysis.study.claims.data import flat, flat_paths
    from dlsm.dataset import load_run

    path = next((p for p in flat_paths(ds) if p and Path(p).is_file()), None)
    length, segments, width = (flat(ds, v) for v in ("net_total_length_m", "net_n_segments", "net_mean_width_m"))
    ok = np.isfinite(length) & np.isfinite(segments) & (segments > 0) & np.isfinite(width)
    if path is None or not ok.any():
        return {"share": np.nan, "ci_low": np.nan, "ci_high": np.nan, "stars": 0, "T": 0, "Y": 0,
                "why": "no run file on disk" if path is None else "no crack segment in the study"}
    run = load_run(path)
    plan = run_plan(run)
    branch = float(np.mean(length[ok] / segments[ok]))
    return pipeline_t_share(plan["x0"], plan["bonds"], run_domain(run), float(run.attrs["spacing"]), branch,
                            patterns=patterns, seed=seed, settings=settings, width_m=float(np.mean(width[ok])))
