"""The crack network at every saved frame of a run: how the cracks grow over the drying.

A run stores its displacement at ``output.frames`` steps of the drying clock
(``frame_displacement``, ``frame_step``) and the step at which each spring broke
(``spring_fail_step``). At a frame the broken springs are those broken before its step, and the
crack network (dlsm.analysis.measure.crack_network) is measured on them with the frame's
openings, exactly as the final state is (a 3D run on its top layer). The water content of a frame
is that of the sample at the same engine step (the sample and frame schedules coincide when
``output.frames = output.samples + 1``), else interpolated between samples: the body's mean water
content (with a moisture field, not the drying clock's w).
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from dlsm.analysis.measure.crack_network import bond_openings, crack_network, facet_geometry
from dlsm.analysis.measure.top_layer import top_layer

#: The crack-network metrics followed over the frames (crack_network.NETWORK_METRIC_UNITS).
HISTORY_METRICS = ("cif", "n_junctions", "total_length_m", "n_segments", "density_per_m")


def frame_targets(ds: xr.Dataset) -> np.ndarray:
    """Step of the drying clock of each frame (dlsm.simulation.run: frames evenly spaced over the
    drying and the relaxation)."""
    total = int(ds.attrs["drying_steps"]) + int(ds.attrs["relax_steps"])
    return np.linspace(0, total, ds.sizes["frame"]).round().astype(np.int64)


def crack_history(ds: xr.Dataset, settings: dict | None = None) -> dict:
    """The crack network of every frame of a run.

    Parameters
    ----------
    ds : xarray.Dataset
        A run (dlsm.dataset) with at least two frames.
    settings : dict, optional
        crack_network settings (the workflow config's ``crack_network``).

    Returns
    -------
    dict
        ``step`` (engine step), ``w`` (water content), ``in_drying`` (the drying clock has not
        passed tau: frames of the relaxation are False), ``n_broken`` and one array per
        :data:`HISTORY_METRICS`, all of length F; ``w_first_crack``: the water content at the
        first spring failure (NaN without one).
    """
    if "frame_displacement" not in ds or ds.sizes["frame"] < 2:
        raise ValueError("crack_history: the run has fewer than two frames; set output.frames >= 2")
    steps = ds.frame_step.values.astype(np.int64)
    w = np.interp(steps, ds["step"].values, ds["w"].values)
    in_drying = frame_targets(ds) <= int(ds.attrs["drying_steps"])
    x0 = ds.x0.values
    bonds = np.stack([ds.bond_i.values, ds.bond_j.values], axis=1).astype(np.int64)
    fail = ds.spring_fail_step.values
    domain = (float(ds.attrs["domain_length"]), float(ds.attrs["domain_width"]))
    top = top_layer(x0, bonds, ds.bond_broken.values.astype(bool), float(ds.attrs["spacing"])) \
        if x0.shape[1] == 3 else None
    out = {k: np.zeros(len(steps)) for k in HISTORY_METRICS}
    out["n_broken"] = np.zeros(len(steps), np.int64)
    xs, bs = (top.positions, top.bonds) if top is not None else (x0, bonds)
    facets = None  # the reference body's facets: the same at every frame, computed once
    for f, step in enumerate(steps):
        # A failure event of step k is applied within step k, so a frame taken at step s (after
        # s steps) holds the failures of steps < s.
        broken = (fail >= 0) & (fail < step)
        out["n_broken"][f] = int(broken.sum())
        if not broken.any():
            continue  # no crack yet: every metric is 0
        u = ds.frame_displacement.values[f].astype(float)
        br = broken
        if top is not None:  # the top layer's bonds and their state at this frame
            br = broken[top.bond_index]
            u = u[top.particle_index, :2]
        if facets is None:
            facets = facet_geometry(xs, bs)
        net = crack_network(xs, bs, br, bond_openings(xs, u, bs), domain, displacement=u, facets=facets,
                            **(settings or {}))
        d = net.as_dict()
        for k in HISTORY_METRICS:
            out[k][f] = float(d[k])
    # The first spring failure's water content on the frames' scale, the body's mean water
    # content. Under uniform drying that is the drying clock's w, which the event holds exactly
    # (event_w); with a moisture field the clock's w is not the body's, so it is read from the
    # run's w series (the body's mean) at the event's step.
    spring = ds.event_kind.values == 2
    w_first = float("nan")
    if spring.any():
        w_first = float(np.interp(ds.event_step.values[spring][0], ds["step"].values, ds["w"].values)) \
            if "water_content" in ds else float(ds.event_w.values[spring][0])
    return {"step": steps, "w": w, "in_drying": in_drying, **out, "w_first_crack": w_first}


#: Columns of the drying-stages table (paper/drying_stages.csv): one row per run and frame.
TABLE_COLUMNS = ("seed", "frame", "step", "clock_step", "w", "in_drying", "n_broken", "cif", "n_junctions",
                 "total_length_m", "n_segments", "density_per_m", "w_first_crack")


def history_rows(seed: int, history: dict, clock_steps) -> list[dict]:
    """The table rows (:data:`TABLE_COLUMNS`) of one run's crack history."""
    per_frame = [k for k in TABLE_COLUMNS if k not in ("seed", "frame", "clock_step", "w_first_crack")]
    return [{"seed": int(seed), "frame": f, "clock_step": int(clock_steps[f]),
             "w_first_crack": history["w_first_crack"], **{k: history[k][f].item() for k in per_frame}}
            for f in range(len(history["step"]))]
