"""Nodes and segments of a crack network traced on its skeleton.

Definitions (pixel graph of :mod:`.skeleton_graph`)
--------------------------------------------------
Junction
    A cluster of skeleton pixels of degree >= 3. Clusters closer than
    ``junction_merge_distance`` along the skeleton are one junction (a lattice
    X crossing is drawn as two nearby Y's; a thick crossing skeletonises into
    several branch points). Its centre is the mean of its degree >= 3 pixels.
    A cluster with only two branches is not a junction (its two branches form
    one segment); with one branch it is an end.
End
    A free end of the skeleton (degree 1), including ends at the image border.
Segment
    A skeleton branch between two nodes (junction or end), or a closed loop.
    Its length is that of the polyline through points sampled every
    ``length_step`` along the branch, with the junction centres as end points:
    sampling at about two particle spacings follows the crack's course but not
    the zigzag of lattice facets, which would add 15-33 %.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components, dijkstra
from skimage.morphology import skeletonize

from dlsm.analysis.measure._validation import positive
from dlsm.analysis.measure.skeleton_graph import skeleton_graph
from dlsm.analysis.measure.skeleton_pruning import prune_spurs, remove_specks


@dataclass(frozen=True)
class SkeletonNetwork:
    """Topology and geometry of a crack skeleton (positions in m).

    Attributes
    ----------
    skeleton : ndarray, shape (ny, nx), bool
        Pruned skeleton.
    junction_centres : ndarray, shape (J, 2)
        (x, y) of junctions (>= 3 branches), m.
    junction_degree : ndarray, shape (J,), int64
        Number of branches at each junction.
    end_points : ndarray, shape (E, 2)
        (x, y) of free ends, m.
    segment_length_m : ndarray, shape (S,)
        Length of each segment, m.
    total_length_m : float
        Skeleton length (sum of segment lengths), m.
    path_length_m : float
        Pixel-path length of the skeleton (follows every facet zigzag), m;
        crack area / path length gives back the drawn crack width.
    branch_xy : ndarray, shape (P, 2)
        Centres of branch pixels (skeleton pixels outside junction clusters), m.
    branch_segment : ndarray, shape (P,), int64
        Branch (before joining across two-branch clusters) of each branch pixel.
    branch_arclength : ndarray, shape (P,)
        Distance along its branch from the branch's first end, m.
    branch_length : ndarray, shape (B,)
        Path length of each branch, m.
    attach_junction : ndarray, shape (A,), int64
        For each branch end attached to a junction: junction index in [0, J).
    attach_branch : ndarray, shape (A,), int64
        Branch index of that attachment.
    attach_at_start : ndarray, shape (A,), bool
        True when the attachment is at arclength 0 of the branch.
    attach_xy : ndarray, shape (A, 2)
        Centre of the attaching branch pixel, m.
    """

    skeleton: np.ndarray
    junction_centres: np.ndarray
    junction_degree: np.ndarray
    end_points: np.ndarray
    segment_length_m: np.ndarray
    total_length_m: float
    path_length_m: float
    branch_xy: np.ndarray
    branch_segment: np.ndarray
    branch_arclength: np.ndarray
    branch_length: np.ndarray
    attach_junction: np.ndarray
    attach_branch: np.ndarray
    attach_at_start: np.ndarray
    attach_xy: np.ndarray

    @property
    def n_junctions(self) -> int:
        return int(self.junction_centres.shape[0])

    @property
    def n_ends(self) -> int:
        return int(self.end_points.shape[0])

    @property
    def n_segments(self) -> int:
        return int(self.segment_length_m.size)


def _components(n: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    g = coo_matrix((np.ones(u.size, dtype=np.int8), (u, v)), shape=(n, n)).tocsr()
    return connected_components(g, directed=False)[1].astype(np.int64)


def _dense(labels: np.ndarray) -> tuple[np.ndarray, int]:
    """Relabel to 0..K-1 in order of first appearance of the sorted labels."""
    uniq, inv = np.unique(labels, return_inverse=True)
    return inv.astype(np.int64), int(uniq.size)


def _empty_network(skel: np.ndarray) -> SkeletonNetwork:
    z2 = np.zeros((0, 2))
    zi = np.zeros(0, dtype=np.int64)
    zf = np.zeros(0)
    return SkeletonNetwork(skel, z2, zi, z2, zf, 0.0, 0.0, z2, zi, zf, zf, zi, zi, np.zeros(0, bool), z2)


def skeleton_network(
    image: np.ndarray,
    pixel_size: float,
    origin=(0.0, 0.0),
    *,
    junction_merge_distance: float,
    prune_length: float,
    length_step: float,
    min_length: float,
) -> SkeletonNetwork:
    """Skeletonise a crack image and trace its nodes and segments.

    Parameters
    ----------
    image : ndarray, shape (ny, nx), bool
        Crack pixels (row along y, column along x).
    pixel_size : float
        Pixel size, m.
    origin : (float, float)
        (x, y) of the image corner at row 0, column 0, m.
    junction_merge_distance : float
        Branch points closer than this along the skeleton are one junction, m.
    prune_length : float
        Side branches shorter than this are removed before tracing, m.
    length_step : float
        Sampling interval of the polyline that measures segment lengths, m.
    min_length : float
        Isolated skeleton pieces shorter than this (in pixels x pixel size)
        are dropped, m.

    Returns
    -------
    SkeletonNetwork
    """
    px = positive(pixel_size, "pixel_size")
    for value, name in (
        (junction_merge_distance, "junction_merge_distance"),
        (prune_length, "prune_length"),
        (length_step, "length_step"),
        (min_length, "min_length"),
    ):
        positive(value, name)
    image = np.asarray(image)
    if image.ndim != 2:
        raise ValueError(f"image: expected a 2D boolean array (ny, nx), got shape {image.shape}")
    skel = skeletonize(image.astype(bool))
    skel = prune_spurs(skel, int(round(prune_length / px)))
    skel = remove_specks(skel, int(np.ceil(min_length / px)))
    g = skeleton_graph(skel)
    n = g.rows.size
    if n == 0:
        return _empty_network(skel)
    xy = np.column_stack([origin[0] + (g.cols + 0.5) * px, origin[1] + (g.rows + 0.5) * px])
    graph = coo_matrix((g.weight, (g.u, g.v)), shape=(n, n)).tocsr()

    # Junction clusters: skeleton within half the merge distance of a branch point.
    branch_point = np.flatnonzero(g.degree >= 3)
    node = np.zeros(n, dtype=bool)
    if branch_point.size:
        reach = dijkstra(
            graph, directed=False, indices=branch_point, min_only=True, limit=0.5 * junction_merge_distance / px
        )
        node = np.isfinite(reach)
    in_node_edge = node[g.u] & node[g.v]
    cluster_all = _components(n, g.u[in_node_edge], g.v[in_node_edge])
    cluster = np.full(n, -1, dtype=np.int64)
    cluster[node], n_clusters = _dense(cluster_all[node])
    if n_clusters:
        bp_cluster = cluster[branch_point]
        count = np.bincount(bp_cluster, minlength=n_clusters)
        centre = np.column_stack(
            [np.bincount(bp_cluster, xy[branch_point, k], minlength=n_clusters) / count for k in (0, 1)]
        )
    else:
        centre = np.zeros((0, 2))

    # Branches: connected skeleton pieces outside the junction clusters.
    branch = ~node
    in_branch_edge = branch[g.u] & branch[g.v]
    bu, bv, bw = g.u[in_branch_edge], g.v[in_branch_edge], g.weight[in_branch_edge]
    seg_all = _components(n, bu, bv)
    seg = np.full(n, -1, dtype=np.int64)
    seg[branch], n_branches = _dense(seg_all[branch])
    bdeg = np.bincount(bu, minlength=n) + np.bincount(bv, minlength=n)
    endpoint = branch & (bdeg <= 1)

    # Attachments: a branch end next to a junction cluster.
    cross = node[g.u] ^ node[g.v]
    cu, cv = g.u[cross], g.v[cross]
    bpix = np.where(branch[cu], cu, cv)
    npix = np.where(branch[cu], cv, cu)
    at_end = endpoint[bpix]
    pairs = np.unique(np.column_stack([bpix[at_end], cluster[npix[at_end]]]), axis=0).reshape(-1, 2)
    att_pix, att_cluster = pairs[:, 0], pairs[:, 1]
    cluster_degree = np.bincount(att_cluster, minlength=n_clusters)

    # Arclength along each branch from its first end (any pixel for a closed loop).
    branch_idx = np.flatnonzero(branch)
    ep_idx = np.flatnonzero(endpoint)
    _, first_ep = np.unique(seg[ep_idx], return_index=True)
    start = np.full(n_branches, -1, dtype=np.int64)
    start[seg[ep_idx[first_ep]]] = ep_idx[first_ep]
    is_loop = start < 0
    _, first_px = np.unique(seg[branch_idx], return_index=True)
    start[is_loop] = branch_idx[first_px][is_loop]
    bgraph = coo_matrix((bw, (bu, bv)), shape=(n, n)).tocsr()
    if n_branches:
        arc = dijkstra(bgraph, directed=False, indices=start, min_only=True)
    else:  # the whole skeleton lies inside junction clusters
        arc = np.zeros(n)
    arc_b = arc[branch_idx]
    seg_b = seg[branch_idx]
    path_len = np.zeros(n_branches)
    np.maximum.at(path_len, seg_b, arc_b)
    # A loop's arclength from one pixel only reaches half way round; sum edges instead.
    loop_len = np.bincount(seg[bu], bw, minlength=n_branches)
    path_len[is_loop] = loop_len[is_loop]

    # Which attachment sits at the branch start; a one-pixel branch between two
    # junctions has both on its start pixel, so the second is taken as its far end.
    att_seg = seg[att_pix]
    att_start = att_pix == start[att_seg]
    order = np.lexsort((~att_start, att_seg))
    first_of_seg = np.zeros(att_seg.size, dtype=bool)
    if att_seg.size:
        first_of_seg[order] = np.r_[True, att_seg[order][1:] != att_seg[order][:-1]]
    att_start &= first_of_seg

    seg_len = _polyline_lengths(
        xy[branch_idx], seg_b, arc_b * px, n_branches, length_step,
        centre[att_cluster], att_seg, att_start,
    )
    seg_len[is_loop] = path_len[is_loop] * px

    # Ends: free branch ends (a lone pixel has two) and one-branch clusters.
    free = np.maximum(2 - bdeg[ep_idx] - np.bincount(att_pix, minlength=n)[ep_idx], 0)
    end_points = np.concatenate([np.repeat(xy[ep_idx], free, axis=0), centre[cluster_degree == 1]])

    # Segments: branches joined across two-branch clusters.
    two = np.flatnonzero(cluster_degree == 2)
    if two.size:
        sel = np.isin(att_cluster, two)
        o = np.argsort(att_cluster[sel], kind="stable")
        s2 = att_seg[sel][o].reshape(-1, 2)
        merged = _components(n_branches, s2[:, 0], s2[:, 1])
    else:
        merged = np.arange(n_branches)
    merged, n_seg = _dense(merged)
    segment_length = np.bincount(merged, seg_len, minlength=n_seg)

    att_hop = np.linalg.norm(xy[att_pix] - centre[att_cluster], axis=1)
    junction = cluster_degree >= 3
    junction_id = np.cumsum(junction) - 1
    keep_att = junction[att_cluster]
    return SkeletonNetwork(
        skeleton=skel,
        junction_centres=centre[junction],
        junction_degree=cluster_degree[junction].astype(np.int64),
        end_points=end_points.reshape(-1, 2),
        segment_length_m=segment_length,
        total_length_m=float(segment_length.sum()),
        path_length_m=float(path_len.sum() * px + att_hop.sum()),
        branch_xy=xy[branch_idx],
        branch_segment=seg_b,
        branch_arclength=arc_b * px,
        branch_length=path_len * px,
        attach_junction=junction_id[att_cluster[keep_att]],
        attach_branch=att_seg[keep_att],
        attach_at_start=att_start[keep_att],
        attach_xy=xy[att_pix[keep_att]],
    )


def _polyline_lengths(pix_xy, pix_seg, pix_arc, n_seg, step, att_xy, att_seg, att_start):
    """Length of each branch's polyline sampled every ``step`` m along it.

    Parameters
    ----------
    pix_xy : ndarray, shape (P, 2)
        Branch pixel centres, m.
    pix_seg : ndarray, shape (P,)
        Branch of each pixel.
    pix_arc : ndarray, shape (P,)
        Arclength of each pixel from its branch start, m.
    n_seg : int
        Number of branches.
    step : float
        Sampling interval, m.
    att_xy, att_seg, att_start : ndarray, shape (A, 2), (A,), (A,)
        Junction centre, branch and side (start or far end) of each attachment.

    Returns
    -------
    ndarray, shape (n_seg,)
        Polyline length, m.
    """
    if pix_seg.size == 0:
        return np.zeros(n_seg)
    order = np.lexsort((pix_arc, pix_seg))
    s, a, p = pix_seg[order], pix_arc[order], pix_xy[order]
    bin_ = np.floor(a / step).astype(np.int64)
    new_seg = np.r_[True, s[1:] != s[:-1]]
    last = np.r_[s[1:] != s[:-1], True]
    keep = new_seg | last | np.r_[True, bin_[1:] != bin_[:-1]]
    key = np.concatenate([a[keep], np.where(att_start, -1.0, np.inf)])
    seg = np.concatenate([s[keep], att_seg])
    pts = np.concatenate([p[keep], att_xy])
    o = np.lexsort((key, seg))
    seg, pts = seg[o], pts[o]
    same = seg[1:] == seg[:-1]
    hop = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    return np.bincount(seg[1:][same], hop[same], minlength=n_seg)
