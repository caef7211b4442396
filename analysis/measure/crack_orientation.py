"""Crack orientation: the directions in which a crack network's branches run, and how far they
prefer the directions of a lattice.

Each branch of the network (crack_network's pruned, merged skeleton) is cut into chords of
``chord_m`` along its path (a branch shorter than that is one chord, end to end); a chord's
direction is an axis, in [0, 180) degrees, weighted by its length. A lattice's preferred
directions show as a harmonic of the histogram: the 2D hexagonal lattice has bonds every 60
degrees (6-fold: |<exp(6 i theta)>| = 1 if every chord ran along them), the 3D cubic lattice's
top face has bonds along x, y and the face diagonals (4-fold, and 8-fold for all four).
``anisotropy_k`` is that amplitude, 0 for a direction-free pattern.

Chords of one branch are not independent, so the null of "no preferred direction" is drawn by
rotating every branch as a whole by an independent uniform angle (``null_draws`` times, seeded);
``anisotropy_k_null95`` is the 95th percentile of the amplitude under it. A pattern whose
amplitude exceeds it prefers the lattice's directions at the 5 % level.
"""
from __future__ import annotations

import numpy as np

DEFAULTS = {
    "chord_m": 1.0e-2,   # chords of 10 mm: several spacings, so the zigzag of a crack along
                         # lattice facets (always along the lattice) is averaged out; fixed
                         # before the packing study's data
    "bins": 18,          # 10-degree bins of the histogram
    "null_draws": 400,   # branch rotations of the null
    "seed": 12345,       # of the null's rotations
}
HARMONICS = (4, 6)  # 4: the cubic lattice's square top face; 6: the hexagonal lattice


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
    anisotropy_4, anisotropy_6, their null95, n_chords, n_branches."""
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
    for k in HARMONICS:
        out[f"anisotropy_{k}"] = harmonic_amplitude(theta, w, k)
        if len(theta):
            null = [harmonic_amplitude(theta + rng.uniform(0, 180, n_branch)[owner], w, k)
                    for _ in range(int(s["null_draws"]))]
            out[f"anisotropy_{k}_null95"] = float(np.quantile(null, 0.95))
        else:
            out[f"anisotropy_{k}_null95"] = float("nan")
    return out
