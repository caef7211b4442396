"""The crack network of a run, measured as a soil scientist measures a photograph of a drying
layer (CIAS, Liu et al. 2013; fracture-network topology, Sanderson & Nixon 2015).

The numbers are properties of the crack pattern, not of the lattice: every length in the
analysis is physical (metres), never a multiple of the particle spacing d.

1. Cracks from openings. A broken bond is part of a crack only where the material has opened:
   its opening (the bond's stretch, current length less rest length) is at least
   `opening_min_m`. Broken bonds that have not opened are damage, reported apart.
2. A raster at a physical pixel size, drawn in the deformed configuration: each opened bond
   draws the gap between its Voronoi facet moved with one particle and the same facet moved with
   the other (so a crack that opens and slides is drawn where it is, with its real opening, and
   at least one pixel wide); particles with no bond left (debris in a wide band) draw their moved
   Voronoi cell, so a band of several broken bonds is one crack, not a chain of loops. Gaps
   narrower than `close_m` (a bridging bond or two) and holes smaller than `hole_max_m2` are
   closed before skeletonising. Isolated pieces shorter than `min_crack_m` are damage. A crack
   tip that points at another crack within `bridge_m` (within `bridge_cone_deg` of its own
   direction) is joined to it (crack_bridging.py: a dashed crack, or a tip stopped by a bridging
   bond), and the network is measured again on the bridged drawing.
3. Skeleton graph and branch lengths from skan (scikit-image skeletonize, skan.Skeleton,
   skan.summarize); spurs (junction-to-end branches) shorter than `spur_widths` crack widths
   (their own, or the band's where they leave it if that is wider: a notch in a band's edge is
   not a branch) are pruned, junctions closer than `merge_widths` local widths are merged into
   one node (networkx). Junction angles come from each branch's direction fitted (principal axis) over its
   first `angle_fit_m` from the node, not from one pixel.
4. Junction types. Degree 4 or more: X. Degree 3: T when one of its angles lies between
   `t_angle_deg` and 360 - `t_angle_deg` (one pair of branches near straight; junction_null), else Y. Ends: degree 1.
   A crack segment is a branch between two nodes (the CIAS crack count); an isolated loop is one
   segment. Connections per branch (Sanderson & Nixon 2015): with N_I ends, N_Y degree-3 and
   N_X degree-4 nodes, N_B = (N_I + 3 N_Y + 4 N_X) / 2 and C_B = (3 N_Y + 4 N_X) / N_B.
5. Widths and the crack intensity factor come from openings: the crack area is the sum over
   opened bonds of opening x facet length (the Voronoi facet the bond crosses), CIF = crack
   area / domain area, mean width = crack area / network length.
"""
from __future__ import annotations

import dataclasses
import math
from collections import Counter
from dataclasses import dataclass, field

import networkx as nx
import numpy as np
from scipy import ndimage
from scipy.spatial import Voronoi
from skimage import morphology

from dlsm.analysis.measure.crack_bridging import bridge_tips
from dlsm.analysis.measure.junction_null import straight_pair_gap

#: Defaults of the crack-network analysis (the workflow config's `crack_network:` overrides any
#: of them). Lengths in metres.
DEFAULTS = {
    # 0.1 mm: the finest crack width image-based measurements of drying soil resolve (CIAS at
    # 0.1 mm per pixel); far above the elastic stretch of a bond at failure (sigma_t/E d, 0.08 mm
    # at d = 2 mm for the calibrated soil).
    "opening_min_m": 1.0e-4,
    "pixel_m": 2.5e-4,         # raster pixel: 0.25 mm
    "close_m": 3.0e-3,         # gaps along a crack narrower than 3 mm are bridged (a bridging bond or two)
    "hole_max_m2": 2.5e-5,     # holes in the crack drawing below 25 mm^2 (detached particles) are filled
    "min_cell_m2": 2.5e-5,     # a cell (clod) is at least 25 mm^2; smaller pieces are chips
    "spur_widths": 3.0,        # spurs shorter than 3 crack widths (theirs or their band's) are pruned
    "merge_widths": 1.0,       # junctions closer than 1 local crack width are one node,
    "merge_min_m": 4.0e-3,     # ... and junctions closer than 4 mm in any case
    "angle_fit_m": 1.2e-2,     # branch direction fitted over its first 12 mm (at most half of it),
    "angle_skip_m": 1.5e-3,    # ... leaving out the first 1.5 mm, where the skeleton bends into the node
    "smooth_m": 5.0e-3,        # branch lengths measured along the path smoothed over 5 mm
    "t_angle_deg": 150.0,      # degree-3 node is a T when an angle is within 150-210 deg
    "min_crack_m": 5.0e-3,     # an isolated crack (end to end) shorter than 5 mm is damage
    "bridge_m": 8.0e-3,        # a crack tip pointing at a crack within 8 mm is joined to it,
    "bridge_cone_deg": 30.0,   # ... looking within 30 degrees of the tip's own direction
}


#: Units and meaning of the scalar metrics (CrackNetwork.as_dict; per-run files prefix them net_).
NETWORK_METRIC_UNITS = {
    "n_cells": ("1", "cells (clods): pieces of material bounded by cracks, at least min_cell_m2"),
    "n_junctions": ("1", "crack nodes of degree >= 3"),
    "n_T": ("1", "degree-3 nodes with an angle in [t_angle_deg, 360 - t_angle_deg] (a near-straight pair)"),
    "n_Y": ("1", "other degree-3 nodes"),
    "n_X": ("1", "nodes of degree >= 4"),
    "n_ends": ("1", "crack ends (degree 1), at the edge of the body included"),
    "n_segments": ("1", "crack segments between nodes (the CIAS crack count)"),
    "total_length_m": ("m", "length of the crack network"),
    "density_per_m": ("1/m", "crack length per unit area"),
    "mean_width_m": ("m", "crack area (from openings) over network length"),
    "cif": ("1", "crack intensity factor: crack area (from openings) over the area"),
    "connections_per_branch": ("1", "Sanderson-Nixon C_B"),
    "n_broken_bonds": ("1", "broken bonds (damage and cracks)"),
    "n_crack_bonds": ("1", "broken bonds that opened at least opening_min_m"),
    "broken_fraction": ("1", "broken bonds over all bonds"),
    "damage_off_network_fraction": ("1", "broken bonds that are not part of the crack network"),
    "mean_junction_angle_deg": ("deg", "mean angle at degree-3 nodes (120 by construction)"),
    "mean_cell_area_m2": ("m^2", "mean cell area"),
}


@dataclass
class CrackNetwork:
    """Metrics of one crack pattern (SI units). See the module docstring for the rules."""

    n_cells: int
    cell_areas_m2: np.ndarray
    n_junctions: int
    n_T: int
    n_Y: int
    n_X: int
    n_ends: int
    n_segments: int
    total_length_m: float
    density_per_m: float
    mean_width_m: float
    cif: float
    junction_angles_deg: np.ndarray
    connections_per_branch: float
    junction_positions_m: np.ndarray   # (J, 2) nodes of degree >= 3
    junction_degrees: np.ndarray       # (J,)
    junction_angle_sets_deg: np.ndarray  # (J, 3) sorted angles of degree-3 nodes (NaN otherwise)
    n_broken_bonds: int
    n_crack_bonds: int
    broken_fraction: float
    damage_off_network_fraction: float
    # (J, 3, 2) unit directions of a degree-3 node's branches, fitted as for its angles (NaN otherwise)
    junction_branch_dirs: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 2)))
    settings: dict = field(default_factory=dict)
    images: dict = field(default_factory=dict, repr=False)
    branch_paths_m: list = field(default_factory=list, repr=False)  # (k, 2) polyline of each branch

    def as_dict(self) -> dict:
        """Scalars only (per-run metrics files); arrays summarised by their size."""
        out = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.name in ("settings", "images", "branch_paths_m"):
                continue
            if isinstance(v, np.ndarray):
                continue
            out[f.name] = v
        angles = self.junction_angles_deg
        out["mean_junction_angle_deg"] = float(np.mean(angles)) if angles.size else math.nan
        out["mean_cell_area_m2"] = float(np.mean(self.cell_areas_m2)) if self.cell_areas_m2.size else math.nan
        return out


def bond_openings(x0, displacement, bonds) -> np.ndarray:
    """Opening of every bond: current length less rest length [m] (positive = opened)."""
    x0 = np.asarray(x0, float)
    u = np.asarray(displacement, float)
    i, j = np.asarray(bonds, np.int64).T
    rest = np.linalg.norm(x0[j] - x0[i], axis=1)
    now = np.linalg.norm(x0[j] + u[j] - x0[i] - u[i], axis=1)
    return now - rest


def facet_geometry(x0, bonds):
    """The Voronoi facet between the two particles of every bond (2D): its two end points
    (M, 2, 2) [m] and its length (M,) [m]. Where the facet is unbounded (at the edge of the body)
    or absent, the bond's perpendicular bisector, as long as the median facet; an absent facet
    has length 0 (its surface belongs to the bond that crosses it)."""
    x0 = np.asarray(x0, float)[:, :2]
    vor = Voronoi(x0)
    n = len(x0)
    rp = np.sort(vor.ridge_points, axis=1).astype(np.int64)
    verts = np.asarray(vor.ridge_vertices, np.int64).reshape(-1, 2)  # 2D: two vertices a ridge
    bounded = (verts >= 0).all(axis=1)
    ends = np.full((len(rp), 2, 2), np.nan)
    ends[bounded] = vor.vertices[verts[bounded]]
    keys = rp[:, 0] * n + rp[:, 1]
    order = np.argsort(keys)
    b = np.sort(np.asarray(bonds, np.int64), axis=1)
    bk = b[:, 0] * n + b[:, 1]
    pos = np.clip(np.searchsorted(keys[order], bk), 0, max(len(keys) - 1, 0))
    hit = keys[order][pos] == bk
    out = np.full((len(b), 2, 2), np.nan)
    out[hit] = ends[order][pos[hit]]
    length = np.linalg.norm(out[:, 0] - out[:, 1], axis=1)
    # Facets far longer than the bond are edge artefacts of the tessellation.
    rest = np.linalg.norm(x0[b[:, 1]] - x0[b[:, 0]], axis=1)
    bad = ~np.isfinite(length) | (length > 2.0 * rest)
    med = np.nanmedian(length[~bad]) if (~bad).any() else float(np.median(rest)) / math.sqrt(3.0)
    # At the edge of the body: the perpendicular bisector of the bond, median facet long.
    mid = 0.5 * (x0[b[bad, 0]] + x0[b[bad, 1]])
    e = x0[b[bad, 1]] - x0[b[bad, 0]]
    perp = np.column_stack([-e[:, 1], e[:, 0]]) / np.maximum(rest[bad], 1e-300)[:, None]
    # Drawn three times as long, so a crack that reaches the edge is drawn to the edge (the
    # overshoot inside is shorter than a spur); its length for areas stays the median.
    out[bad, 0] = mid - 1.5 * med * perp
    out[bad, 1] = mid + 1.5 * med * perp
    length[bad] = med
    # A bond with no facet at all (its particles are not Voronoi neighbours: the diagonal of a
    # square of the 3D top layer that crosses the other diagonal's facet) is drawn, but adds no
    # crack area: the surface it crosses is the other diagonal's facet. (None in the 2D lattices.)
    length[~hit] = 0.0
    return out, length


def _cell_polygons(x0, which):
    """Voronoi cells of the particles ``which`` as vertex arrays (None where unbounded)."""
    vor = Voronoi(np.asarray(x0, float)[:, :2])
    cells = {}
    for k in which:
        reg = vor.regions[vor.point_region[k]]
        cells[k] = None if (not reg or -1 in reg) else vor.vertices[reg]
    return cells


def _crack_raster(x0, u, bonds, crack, facets, domain, pixel, debris):
    """Crack pixels of the deformed body (module docstring, step 2). Each opened bond draws the
    gap between its facet moved with one particle and the same facet moved with the other (a
    quadrilateral, so a crack that opens and slides is drawn where it is), plus the facet's
    centre line so that a gap thinner than a pixel stays connected; each debris particle draws
    its moved Voronoi cell."""
    from skimage.draw import line, polygon

    lx, ly = domain
    nx_, ny_ = max(1, int(math.ceil(lx / pixel))), max(1, int(math.ceil(ly / pixel)))
    mask = np.zeros((ny_, nx_), bool)

    def fill(poly):
        rr, cc = polygon(poly[:, 1] / pixel - 0.5, poly[:, 0] / pixel - 0.5, shape=mask.shape)
        mask[rr, cc] = True

    def stroke(a, b):
        r0, c0 = np.clip(np.round(np.array([a[1], a[0]]) / pixel - 0.5).astype(int), 0, [ny_ - 1, nx_ - 1])
        r1, c1 = np.clip(np.round(np.array([b[1], b[0]]) / pixel - 0.5).astype(int), 0, [ny_ - 1, nx_ - 1])
        rr, cc = line(r0, c0, r1, c1)
        mask[rr, cc] = True

    for k in np.flatnonzero(crack):
        p, q = bonds[k]
        ends = facets[k]
        if not np.isfinite(ends).all():
            continue
        fill(np.array([ends[0] + u[p], ends[1] + u[p], ends[1] + u[q], ends[0] + u[q]]))
        mean_u = 0.5 * (u[p] + u[q])
        stroke(ends[0] + mean_u, ends[1] + mean_u)
    if debris.any():
        from skimage.draw import disk

        loose = np.flatnonzero(debris)
        cells = _cell_polygons(x0, loose)
        spacing = np.median(np.linalg.norm(x0[bonds[:, 1]] - x0[bonds[:, 0]], axis=1))
        for p in loose:
            if cells[p] is not None:
                fill(cells[p] + u[p])
            else:  # a cell on the hull of the body is unbounded: a disk of the same size
                y = x0[p] + u[p]
                rr, cc = disk((y[1] / pixel - 0.5, y[0] / pixel - 0.5), 0.55 * spacing / pixel, shape=mask.shape)
                mask[rr, cc] = True
    return mask


def _closing(mask, radius):
    """Binary closing with a disk; the image is extended by its edge values first, so cracks that
    reach the edge of the body keep reaching it."""
    padded = np.pad(mask, radius + 1, mode="edge")
    closed = ndimage.binary_closing(padded, structure=morphology.disk(radius))
    return closed[radius + 1:-radius - 1, radius + 1:-radius - 1]


def _large_holes(mask, max_pixels):
    """Holes of the crack drawing (solid regions enclosed by cracks) larger than max_pixels: the
    ones to keep open (cells); smaller ones are filled."""
    lab, n = ndimage.label(~mask)
    if n == 0:
        return np.zeros_like(mask)
    sizes = np.bincount(lab.ravel())
    keep = sizes > max_pixels
    keep[0] = False
    return keep[lab]


def _smoothed_length(xy, window, pixel):
    """Length of a skeleton path after a moving average over `window` of arc length (ends
    kept): the pixel and lattice zigzag of a crack do not add to its length."""
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    if len(xy) < 3 or seg.sum() == 0:
        return float(seg.sum())
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    t = np.linspace(0.0, arc[-1], max(3, int(math.ceil(arc[-1] / pixel)) + 1))
    path = np.column_stack([np.interp(t, arc, xy[:, 0]), np.interp(t, arc, xy[:, 1])])
    size = max(1, int(round(window / (t[1] - t[0]))))
    smooth = ndimage.uniform_filter1d(path, size=size, axis=0, mode="nearest")
    smooth[0], smooth[-1] = path[0], path[-1]
    return float(np.linalg.norm(np.diff(smooth, axis=0), axis=1).sum())


def _node_positions(skel, summary):
    pos = {}
    for _, row in summary.iterrows():
        for end in ("src", "dst"):
            node = int(row[f"node-id-{end}"])
            pos[node] = np.array([row[f"coord-{end}-1"], row[f"coord-{end}-0"]])  # (x, y)
    return pos


def _material_strain(bonds, broken, opening, l0, n) -> np.ndarray:
    """Per bond, the mean axial strain (opening / l0) of the intact bonds of its two particles;
    where a particle has none (debris), the median strain of every intact bond."""
    intact = ~broken
    strain = opening / l0
    total = np.bincount(bonds[intact].ravel(), weights=np.repeat(strain[intact], 2), minlength=n)
    count = np.bincount(bonds[intact].ravel(), minlength=n)
    fallback = float(np.median(strain[intact])) if intact.any() else 0.0
    per_particle = np.where(count > 0, total / np.maximum(count, 1), fallback)
    return 0.5 * (per_particle[bonds[:, 0]] + per_particle[bonds[:, 1]])


def _width_at(width_map, xy, pixel) -> float:
    """Drawn band width [m] at a point (x, y) [m] of the raster (2 x the distance to the solid)."""
    col, row = np.clip((np.asarray(xy) / pixel).astype(int), 0, np.array(width_map.shape[::-1]) - 1)
    return float(width_map[row, col])


def _branch_direction(coords_xy, node_xy, fit_len, skip_len):
    """Unit direction of a branch leaving node_xy: principal axis of its points between arc
    length skip_len and fit_len from the node (both at most half the branch), after a moving
    average over skip_len that takes out the lattice's zigzag."""
    c = coords_xy
    if np.linalg.norm(c[0] - node_xy) > np.linalg.norm(c[-1] - node_xy):
        c = c[::-1]
    seg = np.linalg.norm(np.diff(c, axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    if arc[-1] <= 0:
        return np.array([1.0, 0.0])
    step = max(arc[-1] / 400.0, 1e-6)
    t = np.arange(0.0, arc[-1] + 0.5 * step, step)
    path = np.column_stack([np.interp(t, arc, c[:, 0]), np.interp(t, arc, c[:, 1])])
    size = max(1, int(round(skip_len / step)))
    path = ndimage.uniform_filter1d(path, size=size, axis=0, mode="nearest")
    hi = min(fit_len, 0.5 * arc[-1])
    lo = min(skip_len, 0.5 * hi)
    pts = path[(t >= lo) & (t <= hi)]
    if len(pts) < 2:
        pts = path[: max(2, len(path) // 2)]
    rel = pts - node_xy
    _, _, vt = np.linalg.svd(rel - rel.mean(0), full_matrices=False)
    d = vt[0]
    if np.dot(d, rel.mean(0)) < 0:
        d = -d
    return d / np.linalg.norm(d)


def crack_network(x0, bonds, broken, opening, domain, displacement=None, facets=None, **settings) -> CrackNetwork:
    """Measure the crack network of a 2D crack pattern.

    x0: (N, 2) reference positions [m] (a 3D run: its top layer, dlsm.analysis.top_layer).
    bonds: (M, 2) particle pairs; broken: (M,) bool; opening: (M,) opening of each bond [m]
    (bond_openings); domain: (lx, ly) [m], the body spans [0, lx] x [0, ly].
    displacement: (N, 2) [m] to draw the deformed body (default: none, the reference one).
    facets: facet_geometry(x0, bonds), which depends on the reference body only (a caller that
    measures many frames of one run computes it once; default: computed here).
    settings: any key of DEFAULTS.
    """
    unknown = set(settings) - set(DEFAULTS)
    if unknown:
        raise ValueError(f"crack_network: unknown settings {sorted(unknown)}; known: {sorted(DEFAULTS)}")
    s = {**DEFAULTS, **settings}
    for k, v in s.items():
        if not (isinstance(v, (int, float)) and v > 0):
            raise ValueError(f"crack_network: {k} = {v!r} is invalid: allowed a positive number")
    x0 = np.asarray(x0, float)[:, :2]
    bonds = np.asarray(bonds, np.int64).reshape(-1, 2)
    broken = np.asarray(broken, bool)
    opening = np.asarray(opening, float)
    if not (len(bonds) == len(broken) == len(opening)):
        raise ValueError("crack_network: bonds, broken and opening must have one entry per bond")
    u = np.zeros_like(x0) if displacement is None else np.asarray(displacement, float)[:, :2]
    lx, ly = float(domain[0]), float(domain[1])
    pixel = s["pixel_m"]

    # A broken bond is in a crack when its ends have separated (opening > 0) by a displacement
    # jump of at least opening_min_m (the jump, not the stretch alone: a facet oblique to the
    # crack opens by less than the crack does).
    if displacement is not None:
        i, j = bonds.T
        jump = np.linalg.norm(u[j] - u[i], axis=1)
    else:
        jump = opening
    crack = broken & (opening > 0) & (jump >= s["opening_min_m"])
    # Debris: particles with no intact bond left are loose material inside a crack band (its
    # opening is shared among several facets, each of which may open less than opening_min_m).
    n = len(x0)
    intact_deg = np.bincount(bonds[~broken].ravel(), minlength=n)
    debris = (intact_deg == 0) & (np.bincount(bonds.ravel(), minlength=n) > 0)
    if facets is None:
        facets = facet_geometry(x0, bonds) if broken.any() else (np.full((len(bonds), 2, 2), np.nan), np.zeros(len(bonds)))
    facets, fl = facets  # the facets' end points and lengths
    # Debris's broken bonds are drawn too: the band's opening is shared among them.
    drawn = crack | (broken & (debris[bonds[:, 0]] | debris[bonds[:, 1]]))
    raw = _crack_raster(x0, u, bonds, drawn, facets, (lx, ly), pixel, debris)
    # Close gaps narrower than close_m along a crack, and fill holes (detached particles) below
    # hole_max_m2, at physical sizes.
    radius = max(1, int(round(0.5 * s["close_m"] / pixel)))
    mask = _closing(raw, radius) if raw.any() else raw
    holes = ndimage.binary_fill_holes(mask) & ~mask
    mask = mask | (holes & ~_large_holes(mask, s["hole_max_m2"] / pixel**2))

    res, width_map, skeleton = _skeleton_network(mask, pixel, s)
    # Dashed cracks: tips that point at a crack of the network within bridge_m are joined to it,
    # and the network is measured again on the bridged drawing. Targets: the connected parts of
    # the drawing that hold a branch of the network (not the specks it leaves out as damage).
    drawing = mask
    parts, _ = ndimage.label(mask, structure=np.ones((3, 3), bool))
    held = np.unique(parts[res["network_pixels"][:, 0], res["network_pixels"][:, 1]])
    target = np.isin(parts, held[held > 0])
    bridged, n_links = bridge_tips(mask, res["tips"], pixel, s["bridge_m"], s["bridge_cone_deg"], target)
    if n_links:
        holes = ndimage.binary_fill_holes(bridged) & ~bridged
        mask = bridged | (holes & ~_large_holes(bridged, s["hole_max_m2"] / pixel**2))
        res, width_map, skeleton = _skeleton_network(mask, pixel, s)

    # Cells: connected pieces of solid material (4-connected), chips below min_cell_m2 dropped.
    solid_lab, n_lab = ndimage.label(~mask)
    areas = np.bincount(solid_lab.ravel())[1:] * pixel**2 if n_lab else np.zeros(0)
    cell_areas = areas[areas >= s["min_cell_m2"]]

    # Widths and CIF from openings.
    # The network's bonds: every broken bond whose facet centre lies on the crack drawing (after
    # closing): a band's opening is shared among its rows of facets, each of which may open by
    # less than opening_min_m, and only all of them together add up to the gap (the jumps of
    # loose particles inside a band cancel in the sum, as their cells are closed).
    centre = 0.5 * (x0[bonds[:, 0]] + u[bonds[:, 0]] + x0[bonds[:, 1]] + u[bonds[:, 1]])
    col = np.clip((centre[:, 0] / pixel).astype(int), 0, mask.shape[1] - 1)
    row = np.clip((centre[:, 1] / pixel).astype(int), 0, mask.shape[0] - 1)
    on_network = drawn | (broken & drawing[row, col])  # the drawing before bridging: links carry no bond
    # The crack area of a facet is the displacement jump across it along its normal (the bond's
    # reference direction) times its length: summed over the facets of a crack, the zigzag's
    # normals add up to the crack's, so the sum is the gap's area (the change of a bond's length
    # would add the jump's tangential part to second order, |J_t|^2 / 2 l0).
    # The gap is also measured against the material beside it: particle centres sit half a bond
    # from the crack faces, and the material between centre and face strains with its
    # surroundings (a drying soil shrinks by eps_s, 0.1 mm over a 2 mm bond at 5 %), so each
    # facet's jump less that strain over its bond (the mean axial strain of the intact bonds of
    # its two particles; the median of all intact bonds for debris) is the gap at the faces.
    normal_jump = opening
    if displacement is not None:
        ref = x0[bonds[:, 1]] - x0[bonds[:, 0]]
        l0 = np.linalg.norm(ref, axis=1)
        normal_jump = np.einsum("ij,ij->i", u[bonds[:, 1]] - u[bonds[:, 0]], ref) / l0
        normal_jump = normal_jump - _material_strain(bonds, broken, opening, l0, n) * l0
    crack_area = float(np.sum(np.maximum(normal_jump[on_network], 0.0) * fl[on_network]))

    n_broken = int(broken.sum())
    n_crack = int(crack.sum())
    length = res["total_length_m"]
    n_i, n_y, n_x = res["n_ends"], res["n_T"] + res["n_Y"], res["n_X"]
    n_b = 0.5 * (n_i + 3 * n_y + 4 * n_x)
    return CrackNetwork(
        n_cells=int(len(cell_areas)), cell_areas_m2=np.sort(cell_areas)[::-1],
        n_junctions=res["n_junctions"], n_T=res["n_T"], n_Y=res["n_Y"], n_X=res["n_X"],
        n_ends=res["n_ends"], n_segments=res["n_segments"], total_length_m=length,
        density_per_m=length / (lx * ly), mean_width_m=crack_area / length if length > 0 else 0.0,
        cif=crack_area / (lx * ly), junction_angles_deg=res["junction_angles"],
        connections_per_branch=(3 * n_y + 4 * n_x) / n_b if n_b > 0 else 0.0,
        junction_positions_m=res["junction_positions"], junction_degrees=res["junction_degrees"],
        junction_angle_sets_deg=res["junction_angle_sets"], junction_branch_dirs=res["junction_branch_dirs"],
        n_broken_bonds=n_broken, n_crack_bonds=n_crack,
        broken_fraction=n_broken / len(bonds) if len(bonds) else 0.0,
        damage_off_network_fraction=float((broken & ~on_network).sum()) / n_broken if n_broken else 0.0,
        settings=s, images={"raw": raw, "crack": mask, "skeleton": skeleton}, branch_paths_m=res["paths"])


def _skeleton_network(mask, pixel, s):
    """Skeleton of the drawing and its network (_network); (result, width map, skeleton)."""
    width_map = 2.0 * ndimage.distance_transform_edt(mask) * pixel
    res = dict(n_junctions=0, n_T=0, n_Y=0, n_X=0, n_ends=0, n_segments=0, total_length_m=0.0,
               junction_angles=np.zeros(0), junction_positions=np.zeros((0, 2)),
               junction_degrees=np.zeros(0, int), junction_angle_sets=np.zeros((0, 3)),
               junction_branch_dirs=np.zeros((0, 3, 2)), tips=[], paths=[],
               network_pixels=np.zeros((0, 2), int))
    skeleton = morphology.skeletonize(mask) if mask.any() else np.zeros_like(mask)
    if skeleton.sum() >= 2:
        res = _network(skeleton, width_map, pixel, s)
    return res, width_map, skeleton


def _branches(summ):
    """(branch index, type, source node, destination node, length [m]) of each row of skan's
    branch summary, read as column arrays."""
    return zip(summ.index.tolist(), summ["branch-type"].astype(int).tolist(),
               summ["node-id-src"].astype(int).tolist(), summ["node-id-dst"].astype(int).tolist(),
               summ["branch-distance"].astype(float).tolist())


def _network(skeleton, width_map, pixel, s) -> dict:
    """Prune spurs, merge junctions, classify nodes, measure angles (skan + networkx)."""
    import pandas as pd
    from skan import Skeleton, summarize

    skel = Skeleton(skeleton, spacing=pixel)
    shape = np.array(skeleton.shape)
    for _ in range(50):  # prune spurs until none is left (pruning can expose new ones)
        summ = summarize(skel, separator="-")
        spurs = {}  # junction node -> (length, branch): its shortest spur
        ends_at = Counter(pd.concat([summ["node-id-src"], summ["node-id-dst"]]).astype(int).tolist())
        # the summary's columns as arrays (iterrows builds a Series per row: most of the time here)
        for k, kind, src_node, dst_node, length in _branches(summ):
            if kind != 1:
                continue
            coords = skel.path_coordinates(k).astype(int)
            local_w = float(np.median(width_map[coords[:, 0], coords[:, 1]]))
            # A branch that ends at the edge of the body is a crack reaching it; where a crack
            # meets the edge its band may fork, and the shorter arm of such a fork (below the
            # merge length) is a spur. Only one spur per junction goes per pass, so a crack
            # keeps reaching the edge.
            ends = coords[[0, -1]]
            at_edge = np.min(np.minimum(ends, shape - 1 - ends)) * pixel <= max(local_w, 2 * pixel)
            node = src_node if ends_at[src_node] > 1 else dst_node  # the junction end
            # A spur is measured against the band it leaves as well as its own (tapering)
            # width: a notch in a band's edge (damaged particles beside a real crack) is not a
            # branch, and a spur within the band's own footprint (a wide band's skeleton forks
            # into its corners) is an artifact.
            j_end = coords[0] if src_node == node else coords[-1]
            w_junction = float(width_map[j_end[0], j_end[1]])
            limit = (max(1.5 * local_w, s["merge_min_m"], w_junction) if at_edge
                     else max(s["spur_widths"] * max(local_w, w_junction), 2 * pixel))
            if length < limit:
                if node not in spurs or length < spurs[node][0]:
                    spurs[node] = (length, k)
        spurs = [k for _, k in spurs.values()]
        if not spurs or len(spurs) == len(summ):
            break
        skel = skel.prune_paths(spurs)
    summ = summarize(skel, separator="-")

    pos = _node_positions(skel, summ)
    edges = []
    for k, kind, src_node, dst_node, _ in _branches(summ):
        coords = skel.path_coordinates(k) * pixel  # (row, col) pixel indices -> metres
        xy = np.column_stack([coords[:, 1], coords[:, 0]])
        edges.append((src_node, dst_node, _smoothed_length(xy, s["smooth_m"], pixel), xy, kind))
    end_count: dict = {}
    for a, b, _, _, _ in edges:
        end_count[a] = end_count.get(a, 0) + 1
        end_count[b] = end_count.get(b, 0) + 1
    # Merge junction clusters: junction-junction branches shorter than merge_widths local widths
    # are dropped and their two nodes become one (union-find), at the cluster's mean position.
    root = {v: v for v in end_count}

    def find(v):
        while root[v] != v:
            root[v] = root[root[v]]
            v = root[v]
        return v

    kept = []
    for a, b, length, xy, kind in edges:
        # skan's junction-to-junction branches (type 2), including the pixel-long links inside
        # a cluster of junction pixels
        if a != b and kind == 2:
            local_w = _width_at(width_map, 0.5 * (pos[a] + pos[b]), pixel)
            if length < max(s["merge_widths"] * local_w, s["merge_min_m"]):
                root[find(a)] = find(b)
                continue
        kept.append((a, b, length, xy))
    members: dict = {}
    for v in end_count:
        members.setdefault(find(v), []).append(pos[v])
    node_pos = {r: np.mean(m, axis=0) for r, m in members.items()}
    g = nx.MultiGraph()
    for a, b, length, xy in kept:
        if end_count[a] == 1 and end_count[b] == 1 and length < s["min_crack_m"]:
            continue  # an isolated short piece: damage, not a crack
        g.add_edge(find(a), find(b), length=length, path=xy)
    total_length = float(sum(d["length"] for _, _, d in g.edges(data=True)))
    deg = dict(g.degree())
    n_ends = sum(1 for v in deg.values() if v == 1)
    n_x = sum(1 for v in deg.values() if v >= 4)
    n_t = n_y = 0
    angles = []
    j_pos, j_deg, j_sets, j_dirs = [], [], [], []
    for node, dgr in deg.items():
        if dgr < 3:
            continue
        j_pos.append(node_pos[node])
        j_deg.append(dgr)
        j_sets.append([math.nan] * 3)
        j_dirs.append(np.full((3, 2), math.nan))
        if dgr != 3:
            continue
        # Where the band is wide the skeleton bends into the node over about one band width, so
        # the part left out and the fitted part scale with the width at the node.
        w_node = _width_at(width_map, node_pos[node], pixel)
        fit, skip = max(s["angle_fit_m"], 3.0 * w_node), max(s["angle_skip_m"], w_node)
        dirs = [_branch_direction(data["path"], node_pos[node], fit, skip)
                for _, _, data in g.edges(node, data=True) if len(data["path"]) >= 2]
        if len(dirs) != 3:
            continue
        az = np.sort(np.degrees(np.arctan2([d[1] for d in dirs], [d[0] for d in dirs])) % 360.0)
        gaps = np.diff(np.concatenate([az, [az[0] + 360.0]]))
        angles.extend(gaps.tolist())
        j_sets[-1] = sorted(gaps.tolist())
        j_dirs[-1] = np.asarray(dirs, np.float64)
        if straight_pair_gap(gaps, s["t_angle_deg"]) >= 0:
            n_t += 1
        else:
            n_y += 1
    # Crack tips away from the edge of the body, with the direction they point in (bridging).
    ends = [(node_pos[v], next(iter(g.edges(v, data=True)))[2]["path"]) for v, dg in deg.items() if dg == 1]
    tips = []
    for xy, path in ends:
        w = _width_at(width_map, xy, pixel)
        to_edge = np.min(np.minimum(xy, shape[::-1] * pixel - xy))
        if to_edge <= max(w, 2 * pixel) or len(path) < 2:
            continue
        fit = max(s["angle_fit_m"], 3.0 * w)
        tips.append((xy, -_branch_direction(path, xy, fit, max(s["angle_skip_m"], w)), path))
    paths = [data["path"] for _, _, data in g.edges(data=True)]
    network_pixels = (np.clip(np.rint(np.vstack(paths)[:, ::-1] / pixel).astype(int), 0, shape - 1)
                      if paths else np.zeros((0, 2), int))
    return dict(n_junctions=n_t + n_y + n_x, n_T=n_t, n_Y=n_y, n_X=n_x, n_ends=n_ends, tips=tips,
                network_pixels=network_pixels, paths=paths,
                n_segments=g.number_of_edges(), total_length_m=total_length,
                junction_angles=np.asarray(angles), junction_positions=np.asarray(j_pos).reshape(-1, 2),
                junction_degrees=np.asarray(j_deg, int), junction_angle_sets=np.asarray(j_sets).reshape(-1, 3),
                junction_branch_dirs=np.asarray(j_dirs).reshape(-1, 3, 2))
