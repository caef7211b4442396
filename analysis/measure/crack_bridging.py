"""Bridging the gaps of a dashed crack: a crack tip that points at another crack close ahead of it
is joined to it, as a person reading a crack map joins them.

A coarse lattice draws a crack as a chain of broken-bond facets with intact bridging bonds
between them (at d = 6 mm a bridge is one facet long, 3.5 mm, longer than the isotropic closing
bridges without merging nearby cracks). A tip is the free end of a crack branch away from the
edge of the body; from it, rays within `cone_deg` of the branch's own direction (fitted over
its last part) go out through solid material, and the nearest crack pixel a ray meets within
`bridge_m` is joined to the tip by a straight link. A hit on the tip's own branch (a crack that
hooks back) is no bridge."""
from __future__ import annotations

import math

import numpy as np
from scipy import ndimage
from skimage.draw import line


def bridge_tips(mask, tips, pixel, bridge_m, cone_deg, target=None, n_rays=7):
    """Join crack tips to the crack they point at.

    mask: (rows, cols) bool crack drawing; a point (x, y) [m] lies in pixel (round(y / pixel),
    round(x / pixel)), as skan's path coordinates times the pixel size do. tips: list of
    (tip_xy, outward unit direction, own branch path (K, 2)) in metres. target: the pixels a ray
    may join (default the whole drawing; the caller passes the parts of the drawing that hold a
    crack of the network, so that a speck of damage is no target). bridge_m below one pixel: no
    bridging. Returns (new mask, number of links drawn)."""
    if not tips or bridge_m < pixel:
        return mask, 0
    target = mask if target is None else target
    links = np.zeros_like(mask)
    shape = np.array(mask.shape)
    steps = np.arange(1, int(math.ceil(bridge_m / pixel)) + 1) * pixel
    offsets = np.radians(np.linspace(-cone_deg, cone_deg, n_rays))
    n_links = 0
    for tip, direction, path in tips:
        base = math.atan2(direction[1], direction[0])
        best = None
        for off in offsets:
            a = base + off
            pts = np.asarray(tip)[None, :] + steps[:, None] * np.array([math.cos(a), math.sin(a)])[None, :]
            rc = np.rint(pts[:, ::-1] / pixel).astype(int)
            inside = np.all((rc >= 0) & (rc < shape), axis=1)
            if not inside[0]:
                continue
            stop = np.argmin(inside) if not inside.all() else len(inside)
            drawn = mask[rc[:stop, 0], rc[:stop, 1]]
            # Leave the tip's own drawing first, then the first target pixel met is the hit.
            out = np.flatnonzero(~drawn)
            if out.size == 0:
                continue
            again = np.flatnonzero(target[rc[out[0]:stop, 0], rc[out[0]:stop, 1]])
            if again.size == 0:
                continue
            k = out[0] + again[0]
            s = steps[k]
            # A hit next to the tip's own branch is that branch bending back: no bridge.
            if np.min(np.linalg.norm(np.asarray(path) - pts[k], axis=1)) < 0.5 * s:
                continue
            if best is None or s < best[0]:
                best = (s, rc[k])
        if best is None:
            continue
        r0, c0 = np.rint(np.asarray(tip)[::-1] / pixel).astype(int)
        r0, c0 = np.clip(r0, 0, shape[0] - 1), np.clip(c0, 0, shape[1] - 1)
        rr, cc = line(r0, c0, int(best[1][0]), int(best[1][1]))
        links[rr, cc] = True
        n_links += 1
    # Two pixels wide: a one-pixel diagonal line already splits the (4-connected) solid, but a
    # two-pixel link stays whole where skeletonising meets it with the crack.
    links = ndimage.binary_dilation(links, structure=np.ones((2, 2), bool))
    return mask | links, n_links
