"""Crack patterns with known answers, drawn on the project's own lattices (ground truth for the
crack-network metrics): every particle belongs to a region (a cell of the pattern); bonds between
regions are broken and open by a known displacement of the regions; bands of several bonds and
partial damage around them are added on request."""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from scipy.spatial import Voronoi

from dlsm import _core


@dataclass
class Pattern:
    x0: np.ndarray        # (N, 2) reference positions
    bonds: np.ndarray     # (M, 2)
    broken: np.ndarray    # (M,)
    u: np.ndarray         # (N, 2) displacement
    domain: tuple
    region: np.ndarray
    n_cells: int
    n_junctions: int
    n_ends: int
    total_length: float
    crack_area: float
    junctions: np.ndarray  # (J, 2) positions of the true junctions
    junction_angles: list  # per junction: its sorted angles (deg)
    cell_areas: np.ndarray
    segments: list = None  # the true crack lines as ((x0, y0), (x1, y1)) segments


def lattice(lx, ly, d, jitter=0.0, seed=1):
    lat = _core.hexagonal_lattice(lx, ly, d, 0.004)
    if jitter:
        _core.jitter(lat, jitter, seed)
    x0 = np.asarray(lat.x0)[:, :2].copy()
    b = np.asarray(lat.bonds).astype(np.int64)
    return x0, b, tuple(np.asarray(lat.extent)[:2])


def _finish(x0, bonds, region, u, domain, truth, band_bonds=1, damage=0.0, detach=False, seed=3,
            line_distance=None):
    """Break the bonds between regions; widen to a band of `band_bonds` bonds (bonds whose
    midpoint lies within (band_bonds - 1) / 2 spacings of a crack line, measured by
    line_distance); `detach`: particles inside a band stay put (openings on both sides of them);
    `damage`: this fraction of the bonds next to the band broken without opening."""
    rng = np.random.default_rng(seed)
    i, j = bonds.T
    broken = region[i] != region[j]
    d = np.median(np.linalg.norm(x0[j] - x0[i], axis=1))
    if band_bonds > 1 and line_distance is not None:
        mid = 0.5 * (x0[i] + x0[j])
        dist = line_distance(mid)
        broken |= dist < 0.5 * (band_bonds - 1) * d + 0.25 * d
        if detach:
            # Particles left with no intact bond are debris: they move with the mean of the
            # material around them (both sides of the crack), so the crack opens on both sides.
            intact = np.bincount(i[~broken], minlength=len(x0)) + np.bincount(j[~broken], minlength=len(x0))
            loose = np.flatnonzero(intact == 0)
            from scipy.spatial import cKDTree
            solid = np.flatnonzero(intact > 0)
            tree = cKDTree(x0[solid])
            u = u.copy()
            for p in loose:
                near = solid[tree.query_ball_point(x0[p], 3 * d)]
                u[p] = u[near].mean(0) if len(near) else 0.0
    if damage > 0 and line_distance is not None:
        mid = 0.5 * (x0[i] + x0[j])
        near = (~broken) & (line_distance(mid) < 0.5 * band_bonds * d + 2 * d)
        broken |= near & (rng.random(len(broken)) < damage)
    return Pattern(x0, bonds, broken, u, domain, region=region, **truth)


def parallel(d=0.002, n=3, angle_deg=0.0, opening=5e-4, L=0.1, **kw):
    """n straight cracks across a square plate at angle_deg (0: along x, i.e. lattice rows)."""
    x0, bonds, dom = lattice(L, L, d, kw.pop("jitter", 0.0))
    t = np.radians(angle_deg)
    nrm = np.array([-np.sin(t), np.cos(t)])
    c = np.array(dom) / 2
    s = (x0 - c) @ nrm
    half = 0.5 * abs(np.array(dom) @ np.abs(nrm))  # half extent along the normal
    offs = np.linspace(-half, half, n + 2)[1:-1]
    region = np.searchsorted(offs, s)
    u = (region[:, None] - n / 2) * opening * nrm[None, :]
    # Truth lengths: each line clipped to the box.
    length = 0.0
    segments = []
    tang = np.array([np.cos(t), np.sin(t)])
    for o in offs:
        p = c + o * nrm
        ts = []
        for k in range(2):
            if abs(tang[k]) > 1e-12:
                for edge in (0.0, dom[k]):
                    tt = (edge - p[k]) / tang[k]
                    q = p + tt * tang
                    if -1e-12 <= q[1 - k] <= dom[1 - k] + 1e-12:
                        ts.append(tt)
        length += max(ts) - min(ts)
        segments.append((p + min(ts) * tang, p + max(ts) * tang))

    def line_distance(pts):
        s = (pts - c) @ nrm
        return np.min(np.abs(s[:, None] - offs[None, :]), axis=1)

    truth = dict(n_cells=n + 1, n_junctions=0, n_ends=2 * n, total_length=length,
                 crack_area=length * opening, junctions=np.zeros((0, 2)), junction_angles=[],
                 cell_areas=np.array([]), segments=segments)
    return _finish(x0, bonds, region, u, dom, truth, line_distance=line_distance, **kw)


def grid(d=0.002, nx=3, ny=3, opening=5e-4, L=0.1, **kw):
    """Cracks along x = const and y = const lines: X junctions."""
    x0, bonds, dom = lattice(L, L, d, kw.pop("jitter", 0.0))
    xs = np.linspace(0, dom[0], nx + 2)[1:-1]
    ys = np.linspace(0, dom[1], ny + 2)[1:-1]
    col = np.searchsorted(xs, x0[:, 0])
    row = np.searchsorted(ys, x0[:, 1])
    region = row * (nx + 1) + col
    u = np.column_stack([(col - nx / 2) * opening, (row - ny / 2) * opening])
    length = nx * dom[1] + ny * dom[0]
    junctions = np.array([(x, y) for x in xs for y in ys])

    def line_distance(pts):
        return np.minimum(np.min(np.abs(pts[:, :1] - xs[None]), axis=1), np.min(np.abs(pts[:, 1:] - ys[None]), axis=1))

    truth = dict(n_cells=(nx + 1) * (ny + 1), n_junctions=nx * ny, n_ends=2 * (nx + ny),
                 total_length=length, crack_area=length * opening - nx * ny * opening**2,
                 junctions=junctions, junction_angles=[[90.0, 90.0, 90.0, 90.0]] * (nx * ny),
                 cell_areas=np.array([]),
                 segments=[((x, 0.0), (x, dom[1])) for x in xs] + [((0.0, y), (dom[0], y)) for y in ys])
    return _finish(x0, bonds, region, u, dom, truth, line_distance=line_distance, **kw)


def brick(d=0.002, rows=4, per_row=3, opening=5e-4, L=0.1, **kw):
    """Rows of bricks, the joints of alternate rows offset by half a brick: T junctions."""
    x0, bonds, dom = lattice(L, L, d, kw.pop("jitter", 0.0))
    ys = np.linspace(0, dom[1], rows + 1)[1:-1]
    row = np.searchsorted(ys, x0[:, 1])
    w = dom[0] / per_row
    shift = np.where(row % 2 == 1, 0.5 * w, 0.0)
    col = np.floor((x0[:, 0] + shift) / w).astype(int)
    region = row * (per_row + 2) + col
    u = np.column_stack([(col - per_row / 2) * opening, (row - rows / 2) * opening])
    joints = []  # (x, y0, y1) vertical joints
    for r in range(rows):
        y0 = 0.0 if r == 0 else ys[r - 1]
        y1 = dom[1] if r == rows - 1 else ys[r]
        off = 0.5 * w if r % 2 == 1 else 0.0
        for k in range(1, per_row + 1):
            x = k * w - off
            if 0 < x < dom[0] - 1e-9:
                joints.append((x, y0, y1))
    length = (rows - 1) * dom[0] + sum(y1 - y0 for _, y0, y1 in joints)
    junc = []
    for x, y0, y1 in joints:
        for y in (y0, y1):
            if 0 < y < dom[1]:
                junc.append((x, y))
    n_cells = len(np.unique(region))
    ends = 2 * (rows - 1) + sum((y0 == 0.0) + (y1 == dom[1]) for _, y0, y1 in joints)

    def line_distance(pts):
        dist = np.min(np.abs(pts[:, 1:] - ys[None]), axis=1)
        for x, y0, y1 in joints:
            inside = (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
            dist = np.where(inside, np.minimum(dist, np.abs(pts[:, 0] - x)), dist)
        return dist

    truth = dict(n_cells=n_cells, n_junctions=len(junc), n_ends=int(ends), total_length=length,
                 crack_area=length * opening, junctions=np.array(junc),
                 junction_angles=[[90.0, 90.0, 180.0]] * len(junc), cell_areas=np.array([]),
                 segments=[((0.0, y), (dom[0], y)) for y in ys] + [((x, y0), (x, y1)) for x, y0, y1 in joints])
    return _finish(x0, bonds, region, u, dom, truth, line_distance=line_distance, **kw)


def _bounded(seeds, dom):
    """Voronoi tessellation of the seeds bounded by the box: the seeds mirrored across its four
    sides, so the ridges between original seeds are the cracks."""
    mirrors = [seeds]
    for k in range(2):
        for edge in (0.0, dom[k]):
            m = seeds.copy()
            m[:, k] = 2 * edge - m[:, k]
            mirrors.append(m)
    return Voronoi(np.vstack(mirrors))


def voronoi(d=0.002, n_cells=30, eps=0.012, L=0.15, seed=7, merge=4e-3, min_sep=0.018, **kw):
    """A random Voronoi tessellation (Y junctions): each cell shrinks towards its seed by eps,
    so the crack between two cells opens by eps x their seed distance."""
    x0, bonds, dom = lattice(L, L, d, kw.pop("jitter", 0.0))
    rng = np.random.default_rng(seed)
    margin = 0.12 * L
    # Dart throwing: seeds at least min_sep apart, so every crack opens by eps x min_sep or more
    # and no cell is a sliver.
    seeds = []
    while len(seeds) < n_cells:
        p = rng.uniform(margin, np.array(dom) - margin)
        if all(np.hypot(*(p - q)) >= min_sep for q in seeds):
            seeds.append(p)
    seeds = np.array(seeds)
    vor = _bounded(seeds, dom)
    n = n_cells
    ridges = [(a, b, v) for (a, b), v in zip(vor.ridge_points, vor.ridge_vertices) if a < n and b < n]
    length = 0.0
    area = 0.0
    vert_count = {}
    for a, b, v in ridges:
        p, q = vor.vertices[v[0]], vor.vertices[v[1]]
        seg = float(np.hypot(*(p - q)))
        length += seg
        area += seg * eps * float(np.hypot(*(seeds[a] - seeds[b])))
        for vi in v:
            vert_count[vi] = vert_count.get(vi, 0) + 1
    on_edge = lambda p: min(p[0], p[1], dom[0] - p[0], dom[1] - p[1]) < 1e-9  # noqa: E731
    interior = [v for v, c in vert_count.items() if c >= 3 and not on_edge(vor.vertices[v])]
    ends = [v for v, c in vert_count.items() if on_edge(vor.vertices[v])]
    # Junctions closer than `merge` (the analysis' merge length) are one node: at that
    # resolution a pair of Y junctions 2 mm apart is one X, for a person as for the analysis.
    root = {v: v for v in interior}

    def find(v):
        while root[v] != v:
            v = root[v]
        return v

    for a, b, v in ridges:
        if v[0] in root and v[1] in root:
            if np.hypot(*(vor.vertices[v[0]] - vor.vertices[v[1]])) < merge:
                root[find(v[0])] = find(v[1])
    clusters = {}
    for v in interior:
        clusters.setdefault(find(v), []).append(v)
    junctions, angles, degrees = [], [], []
    for members in clusters.values():
        centre = vor.vertices[members].mean(0)
        dirs = []
        for a, b, v in ridges:
            for k in (0, 1):
                if v[k] in members and v[1 - k] not in members:
                    o = vor.vertices[v[1 - k]] - centre
                    dirs.append(np.degrees(np.arctan2(o[1], o[0])) % 360)
        az = np.sort(dirs)
        junctions.append(centre)
        degrees.append(len(dirs))
        angles.append(sorted(np.diff(np.concatenate([az, [az[0] + 360]])).tolist()))
    region = np.argmin(((x0[:, None, :] - seeds[None]) ** 2).sum(-1), axis=1)
    u = -eps * (x0 - seeds[region])
    cell_area = np.array([abs(_polygon_area(vor.vertices[vor.regions[vor.point_region[k]]])) for k in range(n)])

    def line_distance(pts):
        dd = np.sqrt(((pts[:, None, :] - seeds[None]) ** 2).sum(-1))
        two = np.sort(dd, axis=1)[:, :2]
        # distance to the bisector of the two nearest seeds, approximately (d2^2 - d1^2) / (2 s)
        k = np.argsort(dd, axis=1)[:, :2]
        sep = np.linalg.norm(seeds[k[:, 0]] - seeds[k[:, 1]], axis=1)
        return (two[:, 1] ** 2 - two[:, 0] ** 2) / (2 * sep)

    truth = dict(n_cells=n, n_junctions=len(junctions), n_ends=len(ends), total_length=length,
                 crack_area=area, junctions=np.array(junctions), junction_angles=angles,
                 segments=[(vor.vertices[v[0]], vor.vertices[v[1]]) for _, _, v in ridges],
                 cell_areas=cell_area)
    return _finish(x0, bonds, region, u, dom, truth, line_distance=line_distance, **kw)


def _polygon_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def with_notches(pat, starts, direction, length, width):
    """The pattern with notches: from each start point, every bond of the particles within a
    strip `width` wide and `length` long along `direction` broken (loose particles, drawn as
    their cells), as the damaged side notches of a real crack band. The truth is unchanged when
    the notches are shorter than a branch would be."""
    t = np.asarray(direction, float) / np.linalg.norm(direction)
    n = np.array([-t[1], t[0]])
    broken = pat.broken.copy()
    for start in starts:
        r = pat.x0 - np.asarray(start, float)
        inside = (r @ t >= 0) & (r @ t <= length) & (np.abs(r @ n) <= 0.5 * width)
        broken |= inside[pat.bonds[:, 0]] | inside[pat.bonds[:, 1]]
    return dataclasses.replace(pat, broken=broken)


def dashed(pat, gap, period, offset=0.0):
    """The pattern's cracks left intact over `gap` every `period` of arc length along each
    crack line (bridges of intact bonds, as a coarse lattice leaves them): a broken bond whose
    midpoint projects into a gap on its nearest crack segment is intact again. Needs the
    pattern's `segments`."""
    mid = 0.5 * (pat.x0[pat.bonds[:, 0]] + pat.x0[pat.bonds[:, 1]])
    best = np.full(len(mid), np.inf)
    along = np.zeros(len(mid))
    for a, b in pat.segments:
        a, b = np.asarray(a, float), np.asarray(b, float)
        t = (b - a) / np.linalg.norm(b - a)
        s = (mid - a) @ t
        dist = np.abs((mid - a) @ np.array([-t[1], t[0]]))
        closer = dist < best
        best[closer], along[closer] = dist[closer], s[closer]
    phase = np.mod(along - offset, period)
    in_gap = (phase > 0.5 * (period - gap)) & (phase < 0.5 * (period + gap))
    return dataclasses.replace(pat, broken=pat.broken & ~in_gap)
