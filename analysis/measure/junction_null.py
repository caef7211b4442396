"""The T rule of a degree-3 junction, and the T share that branches in random directions give
(the null of the T-junction claims).

A degree-3 junction is a T when one pair of its branches is near straight: one of its three
angles (the gaps between neighbouring branch directions) lies between t_angle_deg and
360 - t_angle_deg. The largest angle alone does not say so: above 360 - t_angle_deg all three
branches lie within a narrow fan and no pair is near straight.

If a junction's three branches pointed in independent, uniformly random directions (each branch
of the network rotated at random), its three angles would be the gaps between three uniform
points on a circle. The largest of them stays below a fraction x of the circle with probability

    P(max < x) = sum_k (-1)^k C(3, k) (1 - k x)_+^2   (k = 0 .. 3),

and for x <= 1/2 at most one gap exceeds 1 - x, so a gap lies in [x, 1 - x] with probability
P(max < 1 - x) - P(max < x): 5/12 = 0.4167 at 150 degrees. A pattern of 120-degree (Y)
junctions lies below this share, one of 90-degree joints (a straight pair and a stem) above it.
"""
from __future__ import annotations

from math import comb

import numpy as np


def straight_pair_gap(gaps, t_angle_deg: float) -> int:
    """Index of the angle of a degree-3 junction that makes it a T (the one in
    [t_angle_deg, 360 - t_angle_deg] closest to 180 degrees), or -1 for a Y. ``gaps``: its three
    angles [deg] in the order of the branches around the node (gap k between branches k, k + 1)."""
    g = np.asarray(gaps, np.float64)
    straight = (g >= t_angle_deg) & (g <= 360.0 - t_angle_deg)
    if not straight.any():
        return -1
    return int(np.argmin(np.where(straight, np.abs(g - 180.0), np.inf)))


def is_t_junction(gaps, t_angle_deg: float) -> np.ndarray:
    """Whether each junction is a T (:func:`straight_pair_gap`), for angles of shape (..., 3)."""
    g = np.asarray(gaps, np.float64)
    return ((g >= t_angle_deg) & (g <= 360.0 - t_angle_deg)).any(axis=-1)


def _p_max_below(x: float) -> float:
    return sum((-1) ** k * comb(3, k) * max(1.0 - k * x, 0.0) ** 2 for k in range(4))


def random_branch_t_share(t_angle_deg: float) -> float:
    """Share of T junctions (:func:`is_t_junction`) among junctions of three uniformly random
    branch directions."""
    x = float(t_angle_deg) / 360.0
    return max(_p_max_below(1.0 - x) - _p_max_below(x), 0.0) if x <= 0.5 else 0.0
