"""Sequential division: do later cracks end on earlier ones (Bohn, Pauchard and Couder 2005)?

In a layer that divides crack by crack, a new crack runs until it meets an older one and stops
there, at about 90 degrees: the T junction's stem (the branch off the near-straight pair) is
younger than the crack it ends on. Each degree-3 junction of the crack network gets an age per
branch: the median failure step of the broken springs whose midpoints lie along the branch, in
a sector of +-SECTOR_DEG about its fitted direction between angle_skip_m and angle_fit_m from the
node (the stretch its direction is fitted on; crack_network.DEFAULTS). With the three branches'
ages in random order, the stem is the youngest in 1/3 of the T junctions: that is the null.

A junction's age is the median of its branches'; the junctions older than the run's median are
"early", the others "late", and the T share of each shows whether the angles change as the
pattern fills in.
"""
from __future__ import annotations

import math

import numpy as np

from dlsm.analysis.measure.junction_null import straight_pair_gap

#: Half-width of the sector along a branch in which its broken springs are looked for [deg].
SECTOR_DEG = 30.0
#: The stem is the youngest of three branches with probability 1/3 when their order is random.
NULL_SHARE = 1.0 / 3.0


def branch_ages(node_xy, dirs, mid_xy, fail_step, r_in: float, r_out: float) -> np.ndarray:
    """Median failure step of the failed springs along each of a node's three branches (NaN
    where a sector holds none). mid_xy, fail_step: the failed springs' midpoints and steps."""
    rel = mid_xy - node_xy
    r = np.hypot(rel[:, 0], rel[:, 1])
    ring = (r >= r_in) & (r <= r_out)
    cos_max = math.cos(math.radians(SECTOR_DEG))
    ages = np.full(3, np.nan)
    for k, d in enumerate(dirs):
        along = ring & (rel @ d >= cos_max * r)
        if along.any():
            ages[k] = float(np.median(fail_step[along]))
    return ages


def sequential_division(net, x0, bonds, spring_fail_step) -> dict:
    """Per-run metrics of the crack network ``net`` (crack_network.CrackNetwork): ``seq_n_T``
    (T junctions with three aged branches), ``seq_stem_youngest_share`` (share of them whose stem
    is the youngest branch; 1/3 for exchangeable ages), ``seq_T_share_early`` and
    ``seq_T_share_late`` (T share of the aged degree-3 junctions older and younger than the run's
    median junction age)."""
    s = net.settings
    failed = spring_fail_step >= 0
    xy = np.asarray(x0, np.float64)[:, :2]
    mid = 0.5 * (xy[bonds[failed, 0]] + xy[bonds[failed, 1]])
    steps = np.asarray(spring_fail_step, np.float64)[failed]
    stems, ages, is_t = [], [], []
    for node, dirs, deg in zip(net.junction_positions_m, net.junction_branch_dirs, net.junction_degrees):
        if deg != 3 or not np.all(np.isfinite(dirs)):
            continue
        a = branch_ages(np.asarray(node), dirs, mid, steps, s["angle_skip_m"], s["angle_fit_m"])
        if not np.all(np.isfinite(a)):
            continue
        az = np.degrees(np.arctan2(dirs[:, 1], dirs[:, 0])) % 360.0
        order = np.argsort(az)
        gaps = np.diff(np.concatenate([az[order], [az[order][0] + 360.0]]))
        straight = straight_pair_gap(gaps, s["t_angle_deg"])  # between order[straight], order[straight + 1]
        t = straight >= 0
        is_t.append(t)
        ages.append(float(np.median(a)))
        if t:
            stem = order[(straight + 2) % 3]  # the branch not bounding the straight pair's angle
            stems.append(bool(a[stem] > max(a[k] for k in range(3) if k != stem)))
    out = {"seq_n_T": len(stems),
           "seq_stem_youngest_share": float(np.mean(stems)) if stems else math.nan}
    if len(ages) >= 2:
        ages_a, t_a = np.asarray(ages), np.asarray(is_t)
        early = ages_a <= np.median(ages_a)
        out["seq_T_share_early"] = float(t_a[early].mean())
        out["seq_T_share_late"] = float(t_a[~early].mean()) if (~early).any() else math.nan
    else:
        out["seq_T_share_early"] = out["seq_T_share_late"] = math.nan
    return out
