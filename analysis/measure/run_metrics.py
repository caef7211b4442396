"""Crack metrics of one run file (the per-run analysis of the workflow)."""
from __future__ import annotations

import json

import numpy as np
import xarray as xr

from dlsm.analysis.measure.avalanche import avalanche_shares
from dlsm.analysis.measure.crack_network import NETWORK_METRIC_UNITS, bond_openings, crack_network
from dlsm.analysis.measure.crack_orientation import orientation
from dlsm.analysis.measure.metrics import METRIC_UNITS, crack_metrics
from dlsm.analysis.measure.sequential_division import sequential_division
from dlsm.analysis.measure.top_layer import top_layer
from dlsm.atomic import write_text_atomic
from dlsm.dataset import load_run


#: Units and meaning of the run-level keys analyze_run adds to crack_metrics' and the network's.
RUN_METRIC_UNITS: dict[str, tuple[str, str]] = {
    "crack_length_mean_m": ("m", "damage length per damage fragment (graph_crack_length_m / graph_n_cracks)"),
    "shrinkage_error_max": ("1", "max |strain_length - eps_s| over the time series (claim C1)"),
    "n_broken_final": ("1", "broken springs at the end of the run"),
    "wall_time_s": ("s", "wall time of the simulation"),
    "n_particles": ("1", "particles"),
    "total_steps": ("1", "explicit steps of the run"),
    "held_steps": ("1", "steps in which the drying clock stood still (drying hold)"),
    "paper_air_entry": ("1", "1: the paper's two-valued air entry, switched on (the scope of C7); 0: drawn or off"),
    "first_crack_corner_distance": ("1", "first crack to the nearest plan corner / half the diagonal (claim C5)"),
    "run_path": ("", "the run's NetCDF file ('' where no run)"),
    "avalanche_share": ("1", "largest share of the spring failures at one value of the drying clock (one cascade)"),
    "avalanche_share_window": ("1", "largest share of the spring failures within 1 % of the drying (w0 - w_final)"),
    "n_spring_failures": ("1", "spring failure events of the run"),
    "seq_n_T": ("1", "T junctions whose three branches have an age (sequential division)"),
    "seq_stem_youngest_share": ("1", "share of those T junctions whose stem is the youngest branch (C14: nulls "
                                "measured through the pipeline, docs/claims.md)"),
    "seq_T_share_early": ("1", "T share of the degree-3 junctions older than the run's median junction"),
    "seq_T_share_late": ("1", "T share of the degree-3 junctions younger than the run's median junction"),
}


def metric_attrs(name: str) -> dict:
    """CF attributes (units, long_name) of a per-run metric or study-dataset variable, from the
    one table of each source: crack_metrics (METRIC_UNITS), the crack network (net_*), the crack
    orientation (orient_*) and analyze_run (RUN_METRIC_UNITS). The crack count is net_n_segments;
    graph_* counts are damage measures (their long names say so)."""
    if name in METRIC_UNITS:
        units, text = METRIC_UNITS[name]
    elif name in RUN_METRIC_UNITS:
        units, text = RUN_METRIC_UNITS[name]
    elif name.startswith("net_") and name[4:] in NETWORK_METRIC_UNITS:
        units, text = NETWORK_METRIC_UNITS[name[4:]]
        if name == "net_n_segments":
            text = "the crack count: " + text
    elif name.startswith("orient_hist_"):
        units, text = "1", f"length-weighted share of crack chords in the direction bin from {int(name[12:])} degrees"
    elif name.startswith("orient_anisotropy_"):
        k, _, null = name[18:].partition("_")
        units = "1"
        text = (f"amplitude of the {k}-fold harmonic of crack directions"
                + (f", {null[4:]}th percentile of its branch-rotation null" if null else ""))
    elif name in ("orient_n_chords", "orient_n_branches"):
        units, text = "1", f"crack {name[9:]} the orientation was measured on"
    else:
        raise KeyError(f"{name}: no units on record (add it to the table of its source)")
    return {"units": units, "long_name": text}


def run_bonds(ds: xr.Dataset) -> np.ndarray:
    """Bonds of a run as (M, 2) int64 particle index pairs."""
    return np.stack([ds.bond_i.values, ds.bond_j.values], axis=1).astype(np.int64)


def run_events(ds: xr.Dataset) -> dict:
    """A run's event log as the mapping first_crack and crack_metrics take (step, w, bond, kind)."""
    return {"step": ds.event_step.values, "w": ds.event_w.values, "bond": ds.event_bond.values,
            "kind": ds.event_kind.values}


def run_domain(ds: xr.Dataset) -> tuple[float, float]:
    """Plan size (length, width) of a run, m."""
    return float(ds.attrs["domain_length"]), float(ds.attrs["domain_width"])


def run_arrays(ds: xr.Dataset) -> dict:
    """The arrays crack_metrics needs, from a run dataset."""
    return {
        "x0": ds.x0.values,
        "bonds": run_bonds(ds),
        "broken": ds.bond_broken.values.astype(bool),
        "d": float(ds.attrs["spacing"]),
        "domain": run_domain(ds),
        "events": run_events(ds),
        "spring_fail_step": ds.spring_fail_step.values,
        "water_fail_step": ds.water_fail_step.values,
    }


def run_plan(ds: xr.Dataset) -> dict:
    """What the crack network of a run is measured on, in plan: a 2D run's particles and bonds, a
    3D run's top (drying) surface (top_layer). Keys x0, bonds, broken, u (final displacement),
    spring_fail_step (of those bonds)."""
    a = run_arrays(ds)
    x0, bonds, broken, fail = a["x0"], a["bonds"], a["broken"], a["spring_fail_step"]
    u = ds.displacement.values
    if x0.shape[1] == 3:
        top = top_layer(x0, bonds, broken, a["d"])
        x0, bonds, broken = top.positions, top.bonds, top.broken
        u, fail = u[top.particle_index, :2], fail[top.bond_index]
    return {"x0": x0, "bonds": bonds, "broken": broken, "u": u, "spring_fail_step": fail}


def run_network(ds: xr.Dataset, settings: dict | None = None):
    """The crack network (crack_network) of a run's final state: a 3D run on its top (drying)
    surface, in plan, in the deformed configuration. Figures draw it; network_metrics reports it."""
    return _plan_network(run_plan(ds), run_domain(ds), settings)


def _plan_network(p: dict, domain, settings):
    return crack_network(p["x0"], p["bonds"], p["broken"], bond_openings(p["x0"], p["u"], p["bonds"]),
                         domain, displacement=p["u"], **(settings or {}))


def network_metrics(ds: xr.Dataset, settings: dict | None = None) -> dict:
    """The crack network of a run as ``net_*`` metrics (units in
    crack_network.NETWORK_METRIC_UNITS); the branches' ages (sequential division) from the springs
    of the same plan as the network (a 3D run's top layer)."""
    p = run_plan(ds)
    net = _plan_network(p, run_domain(ds), settings)
    out = {f"net_{k}": v for k, v in net.as_dict().items()}
    out.update(orientation_metrics(net.branch_paths_m))
    out.update(sequential_division(net, p["x0"], p["bonds"], p["spring_fail_step"]))
    return out


def run_summary(ds: xr.Dataset) -> str:
    """One line on a run: broken springs, the crack network's segments (the crack count), cells and
    CIF, and the wall time."""
    broken = int(ds.bond_broken.values.sum())
    parts = [f"{broken:,} broken springs"]
    if broken:
        net = network_metrics(ds)
        n_seg, n_cells = int(net["net_n_segments"]), int(net["net_n_cells"])
        parts += [f"{n_seg} crack segment{'' if n_seg == 1 else 's'}", f"{n_cells} cell{'' if n_cells == 1 else 's'}",
                  f"CIF {net['net_cif']:.3g}"]
    parts.append(f"{float(ds.attrs['wall_time_s']):.1f} s for {int(ds.attrs['total_steps']):,} steps "
                 f"on {int(ds.attrs['threads'])} thread{'s' if int(ds.attrs['threads']) != 1 else ''}")
    return ", ".join(parts)


def orientation_metrics(paths) -> dict:
    """The crack orientation (crack_orientation) of a network's branches as ``orient_*``
    metrics: lattice harmonics, their null95, and the histogram, one key per bin start
    (orient_hist_000 ... orient_hist_170, length-weighted fractions)."""
    o = orientation(paths)
    out = {f"orient_{k}": v for k, v in o.items() if k != "hist"}
    width = 180 // len(o["hist"])
    out.update({f"orient_hist_{width * b:03d}": float(v) for b, v in enumerate(o["hist"])})
    return out


def paper_air_entry(attrs) -> float:
    """1 when the run uses the paper's air entry, the scope of C7: two values (the weak fraction at
    kappa sigma_s*, the rest at sigma_s*) with air entry on (sigma_s* below E: a stress a drying soil
    can reach); 0 for air entry drawn from a retention curve or switched off; NaN without the
    scene's attributes."""
    if "scene.heterogeneity.air_entry" not in attrs:
        return float("nan")
    two_valued = attrs["scene.heterogeneity.air_entry"] == "two_valued"
    on = float(attrs["scene.material.air_entry_stress"]) < float(attrs["scene.material.E"])
    return float(two_valued and on)


def analyze_run(path, crack_network_settings: dict | None = None) -> dict:
    """All crack metrics of a run plus its drying-curve error and cost.

    Extra keys: the crack network (``net_*``, network_metrics), ``crack_length_mean_m`` (graph crack length per crack, C3), ``shrinkage_error_max``
    (max |strain_length - eps_s| over the time series, C1), ``n_broken_final``, ``wall_time_s``,
    ``n_particles``, ``total_steps``, ``held_steps`` (steps the drying clock stood still),
    ``paper_air_entry`` (:func:`paper_air_entry`),
    ``first_crack_corner_distance`` (distance of the first crack to the nearest corner of the plan,
    over half the diagonal; C5).
    """
    ds = load_run(path)
    a = run_arrays(ds)
    m = crack_metrics(a["x0"], a["bonds"], a["broken"], a["d"], a["domain"], events=a["events"],
                      spring_fail_step=a["spring_fail_step"], water_fail_step=a["water_fail_step"])
    m.update(network_metrics(ds, crack_network_settings))
    m["shrinkage_error_max"] = float(np.nanmax(np.abs(ds.strain_length.values - ds.eps_s.values)))
    m["n_broken_final"] = int(ds.bond_broken.values.sum())
    n_cracks = m.get("graph_n_cracks", 0)
    m["crack_length_mean_m"] = m["graph_crack_length_m"] / n_cracks if n_cracks else float("nan")
    m["wall_time_s"] = float(ds.attrs["wall_time_s"])
    m["n_particles"] = int(ds.attrs["n_particles"])
    m["total_steps"] = int(ds.attrs["total_steps"])
    m["held_steps"] = int(ds.attrs.get("held_steps", 0))
    m["paper_air_entry"] = paper_air_entry(ds.attrs)
    lx, ly = a["domain"]
    fx, fy = m.get("first_crack_x_m", np.nan), m.get("first_crack_y_m", np.nan)
    corners = np.array([[0, 0], [lx, 0], [0, ly], [lx, ly]])
    dist = np.min(np.hypot(corners[:, 0] - fx, corners[:, 1] - fy))
    m["first_crack_corner_distance"] = float(dist / (0.5 * np.hypot(lx, ly)))
    if "scene.drying.w0" in ds.attrs:
        m.update(avalanche_shares(ds.event_w.values, ds.event_kind.values, float(ds.attrs["scene.drying.w0"]),
                                  float(ds.attrs["scene.drying.w_final"])))
    return {k: (float(v) if isinstance(v, (int, float, np.integer, np.floating)) else v)
            for k, v in m.items()}


def write_metrics(path, metrics: dict, params: dict) -> None:
    """JSON file of one run's metrics, written atomically."""
    write_text_atomic(path, json.dumps({"params": params, "metrics": metrics}, indent=1, sort_keys=True,
                                       default=float))
