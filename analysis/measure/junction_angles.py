"""Angles between the crack branches that meet at a junction.

Each branch leaving a junction is given the direction from the junction centre
to the branch pixel lying ``probe_distance`` along the skeleton from the centre
(or the branch's far end if it is shorter). Probing a few particle spacings
away (default 3 d) measures the course of the cracks rather than the 120-degree
kinks of the lattice facets right at the junction. The angles of a junction
are the gaps between consecutive branch directions; they sum to 360 degrees.
A T junction gives about (90, 90, 180), a Y junction (120, 120, 120), a cross
(90, 90, 90, 90).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dlsm.analysis.measure._validation import positive
from dlsm.analysis.measure.skeleton_network import SkeletonNetwork


@dataclass(frozen=True)
class JunctionAngles:
    """Branch angles of every junction.

    Attributes
    ----------
    centres : ndarray, shape (J, 2)
        Junction centres (x, y), m.
    degree : ndarray, shape (J,), int64
        Number of branches.
    angles_deg : ndarray, shape (J, K)
        Angles between consecutive branches, sorted ascending per junction,
        degrees; K is the largest degree and rows are NaN-padded.
    """

    centres: np.ndarray
    degree: np.ndarray
    angles_deg: np.ndarray

    def flat(self) -> np.ndarray:
        """All angles of all junctions, shape (sum(degree),), degrees."""
        a = self.angles_deg
        return a[np.isfinite(a)]

    def table(self) -> dict:
        """Per-junction table: columns ``x_m``, ``y_m``, ``degree``,
        ``angle_1_deg`` ... ``angle_K_deg`` (ascending, NaN-padded)."""
        out = {"x_m": self.centres[:, 0], "y_m": self.centres[:, 1], "degree": self.degree}
        for k in range(self.angles_deg.shape[1]):
            out[f"angle_{k + 1}_deg"] = self.angles_deg[:, k]
        return out


def junction_angles(network: SkeletonNetwork, probe_distance: float) -> JunctionAngles:
    """Measure the branch angles at each junction of a skeleton network.

    Parameters
    ----------
    network : SkeletonNetwork
        Output of :func:`skeleton_network`.
    probe_distance : float
        Distance from the junction centre at which branch directions are taken, m.

    Returns
    -------
    JunctionAngles
    """
    probe = positive(probe_distance, "probe_distance")
    n_junctions = network.n_junctions
    n_att = network.attach_junction.size
    if n_junctions == 0 or n_att == 0:
        return JunctionAngles(network.junction_centres, network.junction_degree, np.zeros((n_junctions, 0)))

    centre = network.junction_centres[network.attach_junction]
    target = np.maximum(probe - np.linalg.norm(network.attach_xy - centre, axis=1), 0.0)

    # Pixels of each attachment's branch, gathered without a Python loop.
    order = np.argsort(network.branch_segment, kind="stable")
    n_branches = network.branch_length.size
    size = np.bincount(network.branch_segment, minlength=n_branches)
    first = np.r_[0, np.cumsum(size)[:-1]]
    count = size[network.attach_branch]
    att_rep = np.repeat(np.arange(n_att), count)
    offset = np.arange(att_rep.size) - np.repeat(np.cumsum(count) - count, count)
    pix = order[np.repeat(first[network.attach_branch], count) + offset]

    arc = network.branch_arclength[pix]
    along = np.where(
        network.attach_at_start[att_rep], arc, network.branch_length[network.attach_branch[att_rep]] - arc
    )
    cost = np.abs(along - target[att_rep])
    best = np.lexsort((cost, att_rep))
    is_first = np.r_[True, att_rep[best][1:] != att_rep[best][:-1]]
    probe_xy = network.branch_xy[pix[best[is_first]]]

    direction = probe_xy - centre
    azimuth = np.arctan2(direction[:, 1], direction[:, 0])
    j = network.attach_junction
    o = np.lexsort((azimuth, j))
    j, azimuth = j[o], azimuth[o]
    gap = np.empty_like(azimuth)
    same = j[1:] == j[:-1]
    gap[1:] = np.where(same, azimuth[1:] - azimuth[:-1], np.nan)
    # The first gap of each junction wraps round from its last branch.
    starts = np.flatnonzero(np.r_[True, ~same])
    ends = np.r_[starts[1:] - 1, j.size - 1]
    gap[starts] = azimuth[starts] + 2 * np.pi - azimuth[ends]
    gap = np.degrees(gap)

    degree = np.bincount(j, minlength=n_junctions)
    k_max = int(degree.max())
    o2 = np.lexsort((gap, j))
    j2, gap2 = j[o2], gap[o2]
    rank = np.arange(j2.size) - np.repeat(np.r_[0, np.cumsum(degree)[:-1]], degree)
    angles = np.full((n_junctions, k_max), np.nan)
    angles[j2, rank] = gap2
    return JunctionAngles(network.junction_centres, network.junction_degree, angles)


def junction_angle_summary(angles: JunctionAngles, right_angle_below: float = 105.0, t_above: float = 150.0) -> dict:
    """Scalar summaries of junction angles.

    The mean of all angles of a junction is 360 / degree whatever its shape,
    so the summaries use the smallest and largest angle instead.

    Parameters
    ----------
    angles : JunctionAngles
    right_angle_below : float
        A junction is "right-angled" when its smallest angle is below this, deg
        (T and X junctions: ~90; Y: ~120).
    t_above : float
        A three-branch junction is T-like when its largest angle exceeds this,
        deg (T: ~180; Y: ~120).

    Returns
    -------
    dict
        ``n_junctions``, ``n_junctions_3``, ``n_junctions_4plus``,
        ``junction_min_angle_mean_deg``, ``junction_max_angle_mean_deg``,
        ``frac_right_angle_junctions``, ``frac_t_junctions`` (of 3-branch
        junctions); NaN where there is no junction.
    """
    a = angles.angles_deg
    n = a.shape[0]
    deg = angles.degree
    out = {
        "n_junctions": int(n),
        "n_junctions_3": int(np.count_nonzero(deg == 3)),
        "n_junctions_4plus": int(np.count_nonzero(deg >= 4)),
        "junction_min_angle_mean_deg": np.nan,
        "junction_max_angle_mean_deg": np.nan,
        "frac_right_angle_junctions": np.nan,
        "frac_t_junctions": np.nan,
    }
    if n == 0 or a.shape[1] == 0:
        return out
    lo = a[:, 0]
    hi = a[np.arange(n), np.maximum(deg - 1, 0)]
    out["junction_min_angle_mean_deg"] = float(lo.mean())
    out["junction_max_angle_mean_deg"] = float(hi.mean())
    out["frac_right_angle_junctions"] = float(np.mean(lo < right_angle_below))
    three = deg == 3
    if three.any():
        out["frac_t_junctions"] = float(np.mean(hi[three] > t_above))
    return out
