"""The shares the crack-network pipeline reports for junctions of random branch directions and
ages: the nulls of the claims on T junctions (C5, C12) and on sequential division (C14).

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
degree-3 nodes it finds. The stars are independent by construction, so their shares have exact
binomial intervals. The claims on T shares (C5, C12) test against this null
(claims.data.share_test). The null depends on the branch length (above), which is set to the
study's mean crack segment and not varied.

C14's two bounds without an order of formation are measured the same way, each spring of a
branch failing at that branch's age and the ages read back by
dlsm.analysis.measure.sequential_division: "random" stars with three ages in random order
(exchangeable ages; 1/3 of the T stems youngest with exact branches) and "straight_pair" stars, a
straight crack through the centre whose two halves have one age and a stem in a uniformly random
direction with another (1/2 with exact branches). The ages come from a generator of their own, so
the stars' directions and positions, and with them the T null, are those of the unaged drawing.
"""
from __future__ import annotations

import numpy as np

from dlsm.analysis.measure.crack_network import DEFAULTS as NETWORK_DEFAULTS
from dlsm.analysis.measure.crack_network import bond_openings, crack_network, facet_geometry
from dlsm.analysis.measure.sequential_division import sequential_division
from dlsm.analysis.study.statistics import binomial_test

#: Opening of a drawn crack [m] where no width is given: five times the network's smallest
#: opening, so every cut bond is in a crack.
OPENING_M = 5.0 * NETWORK_DEFAULTS["opening_min_m"]
#: The kinds of star drawn (module docstring).
STAR_KINDS = ("random", "straight_pair")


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


def star_directions(rng, kind: str) -> np.ndarray:
    """A star's three branch directions [deg]: uniformly random ("random"), or a straight pair in a
    random direction and a stem in a uniformly random one ("straight_pair")."""
    if kind == "random":
        return rng.random(3) * 360.0
    a = rng.random() * 360.0
    return np.array([a, a + 180.0, rng.random() * 360.0]) % 360.0


def star_ages(rng, kind: str) -> np.ndarray:
    """Failure steps of a star's branches, in the order of :func:`star_directions`: three distinct
    ages in random order ("random"), or one age for the straight pair and another for the stem
    ("straight_pair"; which is older at random)."""
    if kind == "random":
        return (rng.permutation(3) + 1) * 1000.0
    a = (rng.permutation(2) + 1) * 1000.0
    return np.array([a[0], a[0], a[1]])


def _share(k: int, n: int) -> dict:
    if not n:
        return {"share": np.nan, "ci_low": np.nan, "ci_high": np.nan}
    b = binomial_test(k, n, 0.5)
    return {"share": b["share"], "ci_low": b["ci_low"], "ci_high": b["ci_high"]}


def pipeline_t_share(x0, bonds, domain, spacing: float, branch_m: float, patterns: int = 20, seed: int = 1,
                     settings: dict | None = None, width_m: float | None = None, kind: str = "random") -> dict:
    """The T share, and the share of T stems that are the youngest branch, the pipeline reports
    for stars of ``kind`` (STAR_KINDS).

    Parameters
    ----------
    x0, bonds : the plan lattice (N, 2) and its bonds (M, 2); domain : (lx, ly) [m]; spacing : d [m].
    branch_m : length of each branch [m]; patterns : drawings, each with one star per grid point
    (star_centres); seed : of the directions and of the centres' offsets (up to d/4), and (a
    generator of its own) of the branches' ages.
    settings : crack_network settings (the workflow config's ``crack_network``).
    width_m : the drawn cracks' opening [m] (star_displacement); None: no displacement, each cut
    bond open by OPENING_M and drawn on the reference body.

    Returns
    -------
    dict
        ``stars``, ``T``, ``Y`` (degree-3 nodes found, T by the network's rule), ``share`` = T / (T + Y)
        with its exact binomial 95 % interval ``ci_low``, ``ci_high`` (NaN without a degree-3 node);
        ``stem_T`` (T nodes whose three branches got an age), ``stem_youngest`` (of them, those whose
        stem is the youngest) and ``stem_share`` with ``stem_ci_low``, ``stem_ci_high``; ``kind``,
        ``branch_m``, ``patterns``, ``seed``.
    """
    if kind not in STAR_KINDS:
        raise ValueError(f"star kind = {kind!r} is invalid: allowed {', '.join(STAR_KINDS)}")
    x0 = np.asarray(x0, float)[:, :2]
    bonds = np.asarray(bonds, np.int64).reshape(-1, 2)
    s = {**NETWORK_DEFAULTS, **(settings or {})}
    centres = star_centres(domain, spacing, branch_m, s["bridge_m"])
    rng, age_rng = np.random.default_rng(seed), np.random.default_rng([seed, 1])
    facets = facet_geometry(x0, bonds)
    t = y = stem_t = stem_young = 0
    for _ in range(int(patterns) if len(centres) else 0):
        fail_step, u = np.full(len(bonds), np.inf), np.zeros_like(x0)
        for c in centres:
            centre, directions = c + rng.uniform(-0.25, 0.25, 2) * spacing, star_directions(rng, kind)
            for direction, age in zip(directions, star_ages(age_rng, kind)):
                cut = draw_star(x0, bonds, centre, (direction,), branch_m)
                fail_step[cut] = np.minimum(fail_step[cut], age)  # a spring crossed twice fails first
            if width_m is not None:
                u += star_displacement(x0, centre, directions, branch_m, width_m, spacing)
        cut = np.isfinite(fail_step)
        if width_m is None:
            net = crack_network(x0, bonds, cut, np.where(cut, OPENING_M, 0.0), domain, facets=facets,
                                **(settings or {}))
        else:
            net = crack_network(x0, bonds, cut, bond_openings(x0, u, bonds), domain, displacement=u, facets=facets,
                                **(settings or {}))
        aged = sequential_division(net, x0, bonds, np.where(cut, fail_step, -1.0))
        t, y, stem_t = t + int(net.n_T), y + int(net.n_Y), stem_t + aged["seq_n_T"]
        if aged["seq_n_T"]:
            stem_young += int(round(aged["seq_stem_youngest_share"] * aged["seq_n_T"]))
    stem = _share(stem_young, stem_t)
    return {"stars": int(patterns) * len(centres), "T": t, "Y": y, **_share(t, t + y), "stem_T": stem_t,
            "stem_youngest": stem_young, "stem_share": stem["share"], "stem_ci_low": stem["ci_low"],
            "stem_ci_high": stem["ci_high"], "kind": kind, "branch_m": float(branch_m), "width_m": width_m,
            "patterns": int(patterns), "seed": int(seed),
            "why": "" if t + y else ("no room for a star on the plan" if not len(centres) else "no degree-3 node found")}


def study_t_null(ds, patterns: int, settings: dict | None = None, seed: int = 1, kind: str = "random") -> dict:
    """:func:`pipeline_t_share` (stars of ``kind``) on a study's own plan lattice (its first run file: a 2D run's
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
                "stem_share": np.nan, "stem_ci_low": np.nan, "stem_ci_high": np.nan, "stem_T": 0, "stem_youngest": 0,
                "kind": kind, "why": "no run file on disk" if path is None else "no crack segment in the study"}
    run = load_run(path)
    plan = run_plan(run)
    branch = float(np.mean(length[ok] / segments[ok]))
    return pipeline_t_share(plan["x0"], plan["bonds"], run_domain(run), float(run.attrs["spacing"]), branch,
                            patterns=patterns, seed=seed, settings=settings, width_m=float(np.mean(width[ok])), kind=kind)
