"""The one idiom of every figure in analysis: a `matplotlib.figure.Figure` (no pyplot, no global
state, no backend to choose), saved by `save_figure` as ``out_stem.pdf`` and ``out_stem.png``,
each through the package's one atomic write (dlsm.atomic)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from dlsm.atomic import atomic_write

DPI = 150
FORMATS = ("pdf", "png")


def _fit_particle_markers(fig: Figure, fraction: float = 0.7) -> None:
    """Size the particle markers of every plan view to ``fraction`` of the spacing on the page.

    Particle scatters carry the gid ``particles:<d in data units>``; the final layout is computed
    first so the axis scale is the one printed; other collections are left as they are.
    """
    fig.draw_without_rendering()
    for ax in fig.axes:
        scale = ax.get_window_extent().width / fig.dpi * 72.0 / abs(np.diff(ax.get_xlim())[0])  # pt / unit
        for coll in ax.collections:
            gid = coll.get_gid() or ""
            if gid.startswith("particles:"):
                coll.set_sizes([max(fraction * float(gid.split(":")[1]) * scale, 0.3) ** 2])


def save_figure(fig: Figure, out_stem) -> list[Path]:
    """Write ``out_stem.pdf`` and ``out_stem.png``, each atomically.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    out_stem : str or Path
        Output path without suffix; its folder is created.

    Returns
    -------
    list of Path
        [pdf, png].
    """
    stem = Path(out_stem)
    _fit_particle_markers(fig)
    return [atomic_write(stem.with_name(f"{stem.name}.{fmt}"),
                         lambda tmp, fmt=fmt: fig.savefig(tmp, format=fmt, dpi=DPI), suffix=f".{fmt}")
            for fmt in FORMATS]
