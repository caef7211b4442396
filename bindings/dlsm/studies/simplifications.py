"""Model only what a scene needs: the cost saved and the error paid by each simplification the
workflow uses (issue 4).

- skipped laws: a law the scene does not use is not compiled into its step. Measured by running
  the same scene with the law switched on but inert (zero-stiffness restraint springs on every
  particle; a tensile strength no bond reaches), which must give the same bits, and timing both.
- sparse output: 100 samples and 2 float32 frames instead of dense sampling and float64 frames.
  Sampling reads the state without changing it, so the run is bit for bit the same; what is paid
  is the time resolution of the series and float32 rounding of the frames.
- 2D plan view instead of 3D for the thin plate: from the workflow's own datasets (the 3D plate
  study and the 2D size study at the same spacing).
"""
from __future__ import annotations

import copy
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from .. import _core
from ..dataset import to_dataset, write_atomic
from ..scene import load_scene
from ..simulation import build, restraint_arrays, run


def _timed_run(scene: dict, repeats: int, mutate=None):
    """Median wall time of `repeats` runs, and the last run's (simulation, result)."""
    times, out = [], None
    for _ in range(repeats):
        sim = build(copy.deepcopy(scene))
        if mutate is not None:
            sim = mutate(sim)
        t0 = time.perf_counter()
        res = run(sim)
        times.append(time.perf_counter() - t0)
        out = (sim, res)
    return statistics.median(times), out


def _inert_restraint_everywhere(sim):
    """Rebuild the model with the scene's restraints plus zero-stiffness springs on every other
    particle: the restraint loop then visits all particles but adds nothing."""
    n = sim.model.n_particles
    arrays = restraint_arrays(sim.scene, sim.lattice)
    parts, stiff, cap, mask = arrays if arrays is not None else (
        np.zeros(0, np.int32), np.zeros(0), np.zeros(0), np.zeros(0, np.uint8))
    extra = np.setdiff1d(np.arange(n, dtype=np.int32), parts)
    restraints = _core.Restraints(
        np.concatenate([parts, extra]).astype(np.int32), np.concatenate([stiff, np.zeros(len(extra))]),
        np.concatenate([cap, np.full(len(extra), 1e30)]),
        np.concatenate([mask, np.full(len(extra), 0b011, np.uint8)]))
    model = _core.Model(sim.lattice, sim.model.parameters, restraints, sim.weak_bonds)
    model.set_threads(sim.model.threads)
    sim.model = model
    return sim


def _compare(name: str, variant: str, fast: dict, full: dict, repeats: int,
             fast_mutate=None, full_mutate=None) -> list[dict]:
    """Rows for a law skipped (`fast`) against the same scene with the law on but inert (`full`):
    wall times and the largest difference of the final displacements (0 when no bit changes)."""
    t_skip, (sim_a, _) = _timed_run(fast, repeats, fast_mutate)
    t_full, (sim_b, _) = _timed_run(full, repeats, full_mutate)
    diff = float(np.abs(sim_a.displacement - sim_b.displacement).max())
    return [{"simplification": name, "variant": "skipped", "wall_time_s": t_skip, "max_abs_difference": 0.0},
            {"simplification": name, "variant": variant, "wall_time_s": t_full, "max_abs_difference": diff}]


def skipped_laws(scene, repeats: int = 3, elastic_steps: int = 3000) -> list[dict]:
    """Rows (simplification, variant, wall_time_s, max_abs_difference) for the restraint loop
    and the failure checks of a scene (one thread: a shared machine's second core would only add
    noise to a ratio)."""
    base = copy.deepcopy(load_scene(scene))  # a mutable copy
    base["solver"]["threads"] = 1
    # Restraint loop: only restrained particles are visited.
    rows = _compare("restraint loop over restrained particles only", "inert law on every particle",
                    base, base, repeats, full_mutate=_inert_restraint_everywhere)
    # Failure checks: an elastic scene (no water bonds, no tensile strength) compiles none.
    free = copy.deepcopy(base)
    free["material"].pop("tensile_strength", None)
    free["restraint"] = {}
    free.pop("drying", None)
    free["solver"].update(steps=elastic_steps, relax_steps=0, tau_periods=None, relax_periods=None)

    def kick(sim):  # a small random displacement, so the springs carry force
        rng = np.random.default_rng(0)
        for c in range(sim.model.dim):
            sim.model.position(c)[:] += 1e-6 * rng.standard_normal(sim.model.n_particles)
        return sim

    inert = copy.deepcopy(free)
    inert["material"]["tensile_strength"] = 1e30  # the check runs every step and never fires
    return rows + _compare("no failure checks in an elastic scene", "inert check every step",
                           free, inert, repeats, kick, kick)


def sparse_output(scene, dense_samples: int = 2000, dense_frames: int = 100) -> list[dict]:
    """Rows (simplification, variant, wall_time_s, file_mb, max_abs_difference) for the output
    sampling; the difference is of the final displacement (m) and, for float32 frames, the
    largest rounding of a frame relative to the largest displacement."""
    base = copy.deepcopy(load_scene(scene))  # a mutable copy
    base["solver"]["threads"] = 1
    dense = copy.deepcopy(base)
    dense["output"].update(samples=dense_samples, frames=dense_frames, frame_dtype="float64")
    rows = []
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, sc in (("sparse", base), ("dense", dense)):
            sim = build(copy.deepcopy(sc))
            t0 = time.perf_counter()
            res = run(sim)
            wall = time.perf_counter() - t0
            path = Path(tmp) / f"{name}.nc"
            write_atomic(to_dataset(sim, res), path)
            results[name] = (sim.displacement, res, wall, path.stat().st_size / 1e6)
    (u_s, res_s, wall_s, mb_s), (u_d, res_d, wall_d, mb_d) = results["sparse"], results["dense"]
    f64 = res_d["frames"][-1]
    f32_err = float(np.abs(f64.astype(np.float32).astype(np.float64) - f64).max() / np.abs(f64).max())
    rows.append({"simplification": "sparse output", "variant": f"{base['output']['samples']} samples, "
                 f"{base['output']['frames']} {base['output']['frame_dtype']} frames",
                 "wall_time_s": wall_s, "file_mb": mb_s,
                 "max_abs_difference": float(np.abs(u_s - u_d).max())})
    rows.append({"simplification": "sparse output", "variant": f"{dense_samples} samples, "
                 f"{dense_frames} float64 frames", "wall_time_s": wall_d, "file_mb": mb_d,
                 "max_abs_difference": 0.0})
    rows.append({"simplification": "float32 frames", "variant": "relative rounding of a frame",
                 "wall_time_s": float("nan"), "file_mb": float("nan"), "max_abs_difference": f32_err})
    return rows


PLAN_VIEW_METRICS = (
    "net_density_per_m", "net_n_segments", "net_n_cells",   # the crack network (crack_network)
    "graph_crack_density_per_m", "graph_n_cracks",          # damage fragments
    "first_crack_w", "wall_time_s", "n_particles",
)


def plan_view_vs_3d(ds3d, ds2d, spacing: float, metrics=PLAN_VIEW_METRICS) -> list[dict]:
    """Rows (metric, mean_3d, mean_2d, relative_difference, n_3d, n_2d) comparing the 3D plate
    study with the 2D plan-view study at the same particle spacing: the crack network first, the
    damage fragments beside it."""
    sub2 = ds2d.sel(spacing=spacing, method="nearest") if "spacing" in ds2d.dims else ds2d
    rows = []
    for m in metrics:
        if m not in ds3d or m not in sub2:
            continue
        a = np.asarray(ds3d[m].values, float).ravel()
        b = np.asarray(sub2[m].values, float).ravel()
        a, b = a[np.isfinite(a)], b[np.isfinite(b)]
        ma, mb = float(a.mean()), float(b.mean())
        rows.append({"metric": m, "mean_3d": ma, "mean_2d": mb,
                     "relative_difference": (mb - ma) / ma if ma else float("nan"),
                     "n_3d": len(a), "n_2d": len(b)})
    return rows


def simplification_table(bar_scene: dict, ds3d=None, ds2d=None, spacing: float | None = None,
                         repeats: int = 3) -> list[dict]:
    """All simplifications in long form: rows (simplification, variant, quantity, value)."""
    out = []
    for r in skipped_laws(bar_scene, repeats=repeats) + sparse_output(bar_scene):
        for q in ("wall_time_s", "file_mb", "max_abs_difference"):
            if q in r and np.isfinite(r[q]):
                out.append({"simplification": r["simplification"], "variant": r["variant"],
                            "quantity": q, "value": float(r[q])})
    if ds3d is not None and ds2d is not None:
        for r in plan_view_vs_3d(ds3d, ds2d, spacing):
            for variant, key in (("3D plate", "mean_3d"), ("2D plan view", "mean_2d"),
                                 ("2D / 3D - 1", "relative_difference")):
                out.append({"simplification": f"2D plan view instead of 3D (d = {spacing:g} m; "
                            f"{r['n_3d']} 3D and {r['n_2d']} 2D runs)", "variant": variant,
                            "quantity": r["metric"], "value": float(r[key])})
    return out
