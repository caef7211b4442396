"""Crack orientation: the directions in which a crack network's branches run, and how far they
prefer the directions of a lattice.

Each branch of the network (crack_network's pruned, merged skeleton) is cut into chords of
``chord_m`` along its path (a branch shorter than that is one chord, end to end); a chord's
direction is an axis, in [0, 180) degrees, weighted by its length. A lattice's preferred
directions show as harmonics of the histogram, |<exp(i k theta)>| (0 for a direction-free
pattern, 1 when every chord runs along one set of directions k-fold apart):

- 2D hexagonal lattice: bonds every 60 degrees (k = 6); a crack can also run along the facets,
  30 degrees off the bonds, whose 6-fold harmonic has the opposite phase, so the two together
  cancel in k = 6 and show in k = 12 (every 30 degrees);
- 3D cubic lattice, top face: bonds along the axes and the diagonals (every 45 degrees: k = 8);
  axes alone or diagonals alone show in k = 4 as well.

So a lattice is tested on two harmonics (LATTICE_HARMONICS). Chords of one branch are not
independent, so the null of "no preferred direction" is drawn by rotating every branch as a
whole by an independent uniform angle (``null_draws`` times, seeded); ``anisotropy_k_null95``
and ``_null975`` are the 95th and 97.5th percentiles of the amplitude under it (the latter for a
test on two harmonics at 5 %, Bonferroni).
"""
from __future__ import annotations

import numpy as np

DEFAULTS = {
    "chord_m": 1.0e-2,   # chords of 10 mm: 5 spacings at d = 2 mm, so the zigzag of a crack
                         # along lattice facets is averaged out (1.7 spacings at d = 6 mm,
                         # where it is not); fixed before the packing study's data
    "bins": 18,          # 10-degree bins of the histogram
    "null_draws": 400,   # branch rotations of the null
    "seed": 12345,       # of the null's rotations
}
HARMONICS = (4, 6, 8, 12)
LATTICE_HARMONICS = {"hexagonal": (6, 12), "irregular": (6, 12), "cubic": (4, 8)}


def branch_chords(paths, chord_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(angle_deg in [0, 180), length_m, branch index) of every chord of every branch path."""
    angles, lengths, owner = [], [], []
    for b, xy in enumerate(paths):
        xy = np.asarray(xy, float)
        if len(xy) < 2:
            continue
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
        total = arc[-1]
        if total <= 0:
            continue
        n = max(1, int(round(total / chord_m)))
        s = np.linspace(0.0, total, n + 1)
        pts = np.column_stack([np.interp(s, arc, xy[:, 0]), np.interp(s, arc, xy[:, 1])])
        v = np.diff(pts, axis=0)
        angles.append(np.degrees(np.arctan2(v[:, 1], v[:, 0])) % 180.0)
        lengths.append(np.linalg.norm(v, axis=1))
        owner.append(np.full(n, b))
    if not angles:
        return np.zeros(0), np.zeros(0), np.zeros(0, int)
    return np.concatenate(angles), np.concatenate(lengths), np.concatenate(owner)


def harmonic_amplitude(angle_deg: np.ndarray, weight: np.ndarray, k: int) -> float:
    """|sum w exp(i k theta)| / sum w of axial directions theta (k-fold symmetry)."""
    if weight.sum() <= 0:
        return float("nan")
    z = np.sum(weight * np.exp(1j * k * np.radians(angle_deg))) / weight.sum()
    return float(abs(z))


def orientation(paths, **settings) -> dict:
    """Histogram and lattice harmonics of the chord directions of branch ``paths`` (see the
    module's docstring). Keys: hist (length-weighted fraction per bin, from 0 degrees),
    anisotropy_k for k in HARMONICS with their null95 and null975, n_chords, n_branches."""
    unknown = set(settings) - set(DEFAULTS)
    if unknown:
        raise ValueError(f"crack_orientation: unknown settings {sorted(unknown)}; known: {sorted(DEFAULTS)}")
    s = {**DEFAULTS, **settings}
    if not s["chord_m"] > 0:
        raise ValueError(f"crack_orientation: chord_m = {s['chord_m']!r} is invalid: allowed > 0")
    theta, w, owner = branch_chords(paths, s["chord_m"])
    bins = int(s["bins"])
    out = {"n_chords": int(len(theta)), "n_branches": int(len(set(owner.tolist())))}
    if len(theta):
        hist = np.histogram(theta, bins=bins, range=(0.0, 180.0), weights=w)[0] / w.sum()
    else:
        hist = np.full(bins, np.nan)
    out["hist"] = hist
    rng = np.random.default_rng(int(s["seed"]))
    n_branch = int(owner.max()) + 1 if len(owner) else 0
    turns = [rng.uniform(0, 180, n_branch)[owner] for _ in range(int(s["null_draws"]))] if len(theta) else []
    for k in HARMONICS:
        out[f"anisotropy_{k}"] = harmonic_amplitude(theta, w, k)
        null = [harmonic_amplitude(theta + t, w, k) for t in turns]
        out[f"anisotropy_{k}_null95"] = float(np.quantile(null, 0.95)) if null else float("nan")
        out[f"anisotropy_{k}_null975"] = float(np.quantile(null, 0.975)) if null else float("nan")
    return out
