"""`dlsm bench`: throughput of the engine on a 3D lattice and a 2D plate (bond updates per second, bytes per bond)."""
from __future__ import annotations

import resource
import statistics
import time

import numpy as np

from ..simulation import build


def bench_scene(n_side: int, water: bool) -> dict:
    """A cube of n_side^3 particles. water=False: the central-force step (nu = 1/4 gives k_s = 0,
    no water bonds, no failure); water=True: the full drying step (shear, water, failure checks)."""
    d = 1e-3
    scene = {
        "name": "bench-" + ("dlsm" if water else "central"),
        "geometry": {"model": "3d", "length": n_side * d, "width": n_side * d,
                     "thickness": n_side * d, "spacing": d},
        "packing": {"jitter": 0.1},
        "material": {"E": 1e6, "nu": 0.2 if water else 0.25, "density": 2000.0},
        "solver": {"steps": 10**6, "damping_ratio": 0.5},
    }
    if water:
        scene["material"].update(air_entry_stress=1e4, tensile_strength=5e3)
        scene["drying"] = {"law": "exponential", "eps_v_final": 0.145, "w0": 0.319, "w_final": 0.22}
        scene["heterogeneity"] = {"random_ratio": 0.1, "kappa": 0.5}
    return scene


def bench_scene_2d(n_side: int) -> dict:
    """The full drying step in 2D, the paper's DLSM scenes (plane stress, nu = 0.3: shear springs,
    water bonds, failure checks): a square hexagonal plate of about n_side^3 particles."""
    d = 1e-3
    side = round((n_side**3 * 3**0.5 / 2) ** 0.5) * d  # rows are d sqrt(3) / 2 apart
    scene = bench_scene(n_side, water=True)
    scene["name"] = "bench-dlsm-2d"
    scene["geometry"] = {"model": "2d", "length": side, "width": side, "thickness": 4 * d, "spacing": d}
    scene["material"].update(nu=0.3, formulation="plane_stress")
    return scene


def bench_scene_2d_process(n_side: int, field: bool, suction: bool = False) -> dict:
    """The 2D plate of bench_scene_2d with the drying-process ingredients: the air entry drawn
    from the retention curve (the scatter sweep instead of the gather sweep), and with ``field``
    the moisture field too, dried through the top with a solve every 32 steps as in the
    workflow's 2D process plates (6,434 drying steps, 200 solves); no spring fails here, so no
    crack face is exposed and refactorised. With ``suction`` (and the field) the air-entry test
    reads the retention curve's suction, each particle's from its own water content."""
    scene = bench_scene_2d(n_side)
    scene["name"] = "bench-dlsm-2d-" + ("suction" if suction else "field" if field else "draw")
    scene["heterogeneity"] = {"air_entry": "van_genuchten", "correlation_length": 0.0,
                              "suction": "retention_curve" if suction else "shrinkage", "residual_water": 0.1}
    if field:
        scene["solver"]["steps"] = 3200
        scene["drying"]["field"] = {"diffusivity": 9.0e-8, "evaporation_rate": 2.3e-8, "duration": 126000.0,
                                    "exposed": "top", "updates": 100}
    return scene


def measure(scene: dict, steps: int, repeats: int, threads: int | None, keep: dict | None = None) -> dict:
    """Median throughput of `repeats` x `steps` steps of a scene; `keep` receives its lattice's
    positions, bonds and spacing."""
    sim = build(scene, threads=threads)
    if keep is not None:  # the bond graph only: the simulation itself is freed after the timing
        lat = sim.lattice
        keep.update(x0=np.array(lat.x0), bonds=np.array(lat.bonds), spacing=lat.spacing)
    m = sim.model
    rng = np.random.default_rng(0)
    for c in range(m.dim):  # a small random strain field, so the springs carry force
        m.position(c)[:] += 1e-6 * rng.standard_normal(m.n_particles)
    m.advance(5)  # warm caches
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        m.advance(steps)
        times.append(time.perf_counter() - t0)
    med = statistics.median(times)
    return {"n_particles": m.n_particles, "n_bonds": m.n_bonds, "threads": m.threads,
            "laws": m.laws, "seconds_per_step": med / steps,
            "bond_updates_per_s": m.n_bonds * steps / med, "bytes_per_bond": m.bytes() / m.n_bonds,
            "repeat_times_s": times}


def run_bench(n_side: int = 50, steps: int = 100, repeats: int = 5, threads: int | None = None,
              lammps: bool = False) -> dict:
    """The bench figures (docs/performance.md); with ``lammps``, LAMMPS harmonic bonds on the central
    model's bond graph timed in the same run, and the engine's ratios to it."""
    kept: dict | None = {} if lammps else None  # the central lattice, for LAMMPS only
    scenes = {"central": bench_scene(n_side, water=False), "dlsm": bench_scene(n_side, water=True),
              "dlsm_2d": bench_scene_2d(n_side), "dlsm_2d_draw": bench_scene_2d_process(n_side, field=False),
              "dlsm_2d_field": bench_scene_2d_process(n_side, field=True),
              "dlsm_2d_suction": bench_scene_2d_process(n_side, field=True, suction=True)}
    figs = {name: measure(sc, steps, repeats, threads, kept if name == "central" else None)
            for name, sc in scenes.items()}
    central, full, flat = figs["central"], figs["dlsm"], figs["dlsm_2d"]
    extra = {}
    if lammps:
        from .lammps_bench import measure_lammps

        extra = measure_lammps(kept["x0"], kept["bonds"], kept["spacing"], steps, repeats, central["threads"])
        del extra["lammps_repeat_times_s"]
        extra["central_over_lammps"] = central["bond_updates_per_s"] / extra["lammps_bond_updates_per_s"]
        extra["dlsm_over_lammps"] = full["bond_updates_per_s"] / extra["lammps_bond_updates_per_s"]
    return {
        "n_particles": central["n_particles"],
        "n_bonds": central["n_bonds"],
        "threads": central["threads"],
        "steps": steps,
        "repeats": repeats,
        "bond_updates_per_s_central": central["bond_updates_per_s"],
        "bond_updates_per_s_dlsm": full["bond_updates_per_s"],
        "bond_updates_per_s_dlsm_2d": flat["bond_updates_per_s"],
        "bond_updates_per_s_dlsm_2d_draw": figs["dlsm_2d_draw"]["bond_updates_per_s"],
        "bond_updates_per_s_dlsm_2d_field": figs["dlsm_2d_field"]["bond_updates_per_s"],
        # the field's cost per step over the mechanics' on the same (scatter) sweep
        "field_over_mechanics": figs["dlsm_2d_field"]["seconds_per_step"] / figs["dlsm_2d_draw"]["seconds_per_step"] - 1,
        # the retention curve's suction on top of the field, per step
        "bond_updates_per_s_dlsm_2d_suction": figs["dlsm_2d_suction"]["bond_updates_per_s"],
        "suction_over_field": figs["dlsm_2d_suction"]["seconds_per_step"] / figs["dlsm_2d_field"]["seconds_per_step"] - 1,
        "n_particles_2d": flat["n_particles"],
        "n_bonds_2d": flat["n_bonds"],
        "bytes_per_bond": full["bytes_per_bond"],
        "bytes_per_bond_central": central["bytes_per_bond"],
        "laws_central": central["laws"],
        "laws_dlsm": full["laws"],
        "laws_dlsm_2d": flat["laws"],
        "laws_dlsm_2d_field": figs["dlsm_2d_field"]["laws"],
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        **extra,
    }
