"""Build an engine model from a validated scene and run it, sampling diagnostics as it goes."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from . import _core
from .errors import SceneError
from .packing import irregular_lattice
from .spring_calibration import SAMPLE_SIZE_D as PATCH_SIZE_D, calibrated_springs
from .scene import load_scene
from .air_entry import air_entry_strains
from .drying_field import set_field
from .suction_curve import retention_curve
from .weak_bonds import choose_weak_bonds

FORMULATION = {
    "3d": _core.Formulation.three_d,
    "plane_stress": _core.Formulation.plane_stress,
    "plane_strain": _core.Formulation.plane_strain,
}


def drying_exponent(scene: dict) -> float:
    """Exponent a of eq 5: 'exact' = -ln(1 - eps_v^f/3) (eq 14), 'paper' = eps_v^f/3 (the 0.0483
    the paper prints), or a number."""
    dry = scene["drying"]
    if dry["a"] == "exact":
        return _core.exponent_from_volumetric_strain(dry["eps_v_final"])
    if dry["a"] == "paper":
        return dry["eps_v_final"] / 3.0
    return float(dry["a"])


def packing_seed(scene: dict) -> int:
    """Seed of the jitter or the irregular packing: packing.seed, else the scene's, doubled."""
    return 2 * int(scene["packing"].get("seed", scene["seed"]))


def build_lattice(scene: dict) -> _core.Lattice:
    g, packing = scene["geometry"], scene["packing"]
    seed = packing_seed(scene)
    if packing["kind"] == "irregular":
        return irregular_lattice(g["length"], g["width"], g["spacing"], g["thickness"], seed)
    if g["model"] == "2d":
        lat = _core.hexagonal_lattice(g["length"], g["width"], g["spacing"], g["thickness"])
    else:
        lat = _core.cubic_lattice(g["length"], g["width"], g["thickness"], g["spacing"])
    _core.jitter(lat, packing["jitter"], seed)
    return lat


def spring_constants(scene: dict, lat: _core.Lattice) -> tuple[float, float]:
    """(k_n, k_s): eqs 1-2 with the lattice's alpha (eq 3), exact for the regular lattices; for
    an irregular packing, calibrated by the relaxed patch test on a sample of the same packing
    (dlsm.spring_calibration), since eqs 1-2 over-estimate its E by about 10 %."""
    mat = scene["material"]
    if scene["packing"]["kind"] == "irregular":
        g = scene["geometry"]
        side = PATCH_SIZE_D * g["spacing"]
        sample = irregular_lattice(side, side, g["spacing"], g["thickness"], packing_seed(scene))
        try:
            k_n, k_s, _ = calibrated_springs(sample, mat["E"], mat["nu"], mat["formulation"])
        except ValueError as err:
            raise SceneError(str(err)) from None
        return k_n, k_s
    k = _core.calibrate(mat["E"], mat["nu"], lat.alpha(), FORMULATION[mat["formulation"]])
    return k.k_n, k.k_s


def restrained_particles(scene: dict, lat: _core.Lattice) -> _core.Restraints:
    """Restraint springs of the base and the mould walls (DESIGN 3.3), per particle."""
    arrays = restraint_arrays(scene, lat)
    return _core.Restraints(*arrays) if arrays is not None else _core.Restraints()


def restraint_arrays(scene: dict, lat: _core.Lattice):
    """(particle, stiffness [N/m], capacity [N], component mask) of the restraint springs, or
    None when the scene has none."""
    x0 = lat.x0
    d, dim = lat.spacing, lat.dim
    ext = lat.extent
    cell = lat.volume / lat.n_particles
    h = lat.thickness if dim == 2 else d
    area = cell / h  # plan area per particle [m^2]
    parts, stiff, cap, mask = [], [], [], []
    walls = scene["restraint"].get("walls")
    on_wall = np.zeros(len(x0), bool)
    if walls:  # mould walls take the particles along the four sides (they win over the base)
        xy = x0[:, :2]
        sides = [(xy[:, 0] < d, ext[1]), (xy[:, 0] > ext[0] - d, ext[1]),
                 (xy[:, 1] < d, ext[0]), (xy[:, 1] > ext[1] - d, ext[0])]  # (particles, wall length)
        depth = lat.thickness if dim == 2 else ext[2]
        # Each wall's contact area (length x depth) shared among the particles on it: d h each
        # along the hexagonal rows, but sqrt(3) / 2 d h across them (one particle per row);
        # a corner particle takes the mean of its two walls' shares.
        share_sum, walls_of = np.zeros(len(x0)), np.zeros(len(x0))
        for on, length in sides:
            if on.any():
                share_sum[on] += length * depth / on.sum()
                walls_of[on] += 1
        on_wall = walls_of > 0
        idx = np.flatnonzero(on_wall)
        face_area = share_sum[idx] / walls_of[idx]  # wall contact area of each particle
        parts.append(idx)
        stiff.append(walls["stiffness"] * face_area)
        cap.append(walls["strength"] * face_area)
        mask.append(np.full(len(idx), 0b011 if dim == 2 else 0b111, np.uint8))
    base = scene["restraint"].get("base")
    if base and base["region"] != "none":
        x = x0[:, 0]
        if base["region"] == "all":
            sel = np.ones(len(x), bool)
        elif base["region"] == "ends":
            sel = (x < d) | (x > ext[0] - d)
        else:  # notches: bands of width notch_width every notch_spacing, one at each end
            sp, wd = base["notch_spacing"], base["notch_width"]
            centres = np.arange(0.0, ext[0] + 0.5 * sp, sp)
            centres[-1] = min(centres[-1], ext[0])
            sel = np.min(np.abs(x[:, None] - centres[None, :]), axis=1) <= 0.5 * wd
        bottom = x0[:, 2] < d if dim == 3 else np.ones(len(x), bool)  # 3D: the bottom layer only
        idx = np.flatnonzero(sel & bottom & ~on_wall)
        parts.append(idx)
        stiff.append(np.full(len(idx), base["stiffness"] * area))
        cap.append(np.full(len(idx), base["strength"] * area))
        mask.append(np.full(len(idx), 0b001 if base.get("components", "xy") == "x" else 0b011, np.uint8))
        friction = base.get("friction")
        if friction and base["region"] == "notches":  # the floor between the notches, in plane
            idx = np.flatnonzero(~sel & bottom & ~on_wall)
            parts.append(idx)
            stiff.append(np.full(len(idx), friction["stiffness"] * area))
            cap.append(np.full(len(idx), friction["strength"] * area))
            mask.append(np.full(len(idx), 0b011, np.uint8))
    if not parts:
        return None
    return (np.concatenate(parts).astype(np.int32), np.concatenate(stiff), np.concatenate(cap),
            np.concatenate(mask))


def softening_strain(scene: dict, lat: _core.Lattice, k_n: float) -> float:
    """eps_f = u_f / l0 of the softening law from material.fracture_energy (docs/model.md,
    "Fracture energy (softening law)"); refuses a spacing whose softening would snap back
    (u_f <= u*), naming the largest spacing allowed."""
    mat, d = scene["material"], lat.spacing
    eps_t = mat["tensile_strength"] / mat["E"]
    eps_f = _core.fracture_softening_strain(lat.dim, d, lat.thickness, k_n, eps_t, mat["fracture_energy"])
    if not eps_f > eps_t:
        # u_f of an axial bond, eps_f d, does not depend on d (k_n is independent of d in 2D,
        # proportional to it in 3D), so the limit u_f > u* = eps_t d is d < eps_f d / eps_t.
        d_max = eps_f * d / eps_t
        raise SceneError(
            f"geometry.spacing = {d:g} m is too large for material.fracture_energy = "
            f"{mat['fracture_energy']:g} J/m^2: the softening would snap back (u_f = {eps_f * d:.4g} m "
            f"<= u* = {eps_t * d:.4g} m); the largest spacing allowed is d < {d_max:.4g} m "
            f"(or raise the fracture energy above {mat['fracture_energy'] * d / d_max:.4g} J/m^2)")
    return eps_f


@dataclass
class _Derived:
    """What the engine's parameters are computed from: the scene and what its lattice gives."""

    scene: dict
    lattice: _core.Lattice
    k_n: float
    k_s: float
    period: float   # T1 = 2 L / c of the longest side [s]: the unit of tau_periods, hold_periods
    omega_1: float  # pi c / L [1/s]

    @property
    def mat(self) -> dict:
        return self.scene["material"]

    @property
    def sol(self) -> dict:
        return self.scene["solver"]

    @property
    def drying(self) -> bool:
        return self.scene.get("drying") is not None

    @property
    def failure(self) -> bool:
        return self.mat.get("tensile_strength") is not None

    @property
    def in_periods(self) -> bool:  # durations in seconds, else in steps (pseudo-time)
        return self.drying and self.sol["tau_periods"] is not None


def _schedule(c: _Derived) -> _core.DryingSchedule:
    """The drying law (eqs 5-6, 14) of the scene's drying section."""
    dry = c.scene["drying"]
    sched = _core.DryingSchedule()
    sched.law = _core.DryingLaw.exponential if dry["law"] == "exponential" else _core.DryingLaw.linear
    sched.a = drying_exponent(c.scene) if dry["law"] == "exponential" else 0.0
    sched.eps_v_final = dry["eps_v_final"]
    sched.w0, sched.w_final = dry["w0"], dry["w_final"]
    return sched


def _failure_law(c: _Derived):
    return _core.FailureLaw.softening if c.mat["failure_law"] == "softening" else _core.FailureLaw.brittle


#: Every engine parameter (a ModelParameters field), the scene keys it comes from, and its value
#: from the scene (None: left unset, as the engine expects of a law the scene does not run). The
#: one table that drives build() and names the scene key in the engine's errors (scene_error).
ENGINE_FIELDS = (
    ("k_n", "material.E, material.nu", lambda c: c.k_n),
    ("k_s", "material.nu", lambda c: c.k_s),
    ("density", "material.density", lambda c: c.mat["density"]),
    ("dt_safety", "solver.dt_safety", lambda c: c.sol["dt_safety"]),
    ("dt", "solver.dt", lambda c: c.sol["dt"] or 0.0),  # 0: dt_safety x the stability limit
    # mass-proportional damping c = 2 zeta omega_1: a physical coefficient [1/s], not per step
    ("damping", "solver.damping_ratio", lambda c: 2.0 * c.sol["damping_ratio"] * c.omega_1),
    ("drying_duration", "solver.tau_periods", lambda c: c.sol["tau_periods"] * c.period if c.in_periods else None),
    ("drying_steps", "solver.steps", lambda c: None if c.in_periods else c.sol["steps"]),
    ("relax_duration", "solver.relax_periods",
     lambda c: None if c.sol["relax_periods"] is None else c.sol["relax_periods"] * c.period),
    ("relax_steps", "solver.relax_steps", lambda c: c.sol["relax_steps"] if c.sol["relax_periods"] is None else None),
    ("hold_duration", "solver.hold_periods", lambda c: c.sol["hold_periods"] * c.period if c.sol["hold_periods"] else 0.0),
    ("water_bonds", "drying", lambda c: c.drying),
    ("air_entry_strain", "material.air_entry_stress",  # eq 12
     lambda c: c.mat["air_entry_stress"] / c.mat["E"] if c.drying else None),
    ("weak_factor", "heterogeneity.kappa", lambda c: c.scene["heterogeneity"]["kappa"] if c.drying else None),
    ("drying", "drying", lambda c: _schedule(c) if c.drying else None),
    ("spring_failure", "material.tensile_strength", lambda c: c.failure),
    ("failure_strain", "material.tensile_strength",  # eq 13
     lambda c: c.mat["tensile_strength"] / c.mat["E"] if c.failure else None),
    ("failure_law", "material.failure_law", lambda c: _failure_law(c) if c.failure else None),
    ("softening_strain", "material.fracture_energy, geometry.spacing",
     lambda c: softening_strain(c.scene, c.lattice, c.k_n)
     if c.failure and c.mat["failure_law"] == "softening" else None),
)
#: The drying law's fields, as the engine's errors name them.
SCHEDULE_KEYS = {"eps_v_final": "drying.eps_v_final", "w_final": "drying.w_final", "w0": "drying.w0",
                 "a": "drying.a"}
# Engine parameter names (as its error messages give them) -> the scene keys they come from.
SCENE_KEYS = {**{f"ModelParameters.{f}": keys for f, keys, _ in ENGINE_FIELDS},
              **{f"DryingSchedule.{f}": keys for f, keys in SCHEDULE_KEYS.items()}}


def scene_error(err: ValueError) -> ValueError:
    """The engine's error with the scene key of the parameter it names put in front."""
    msg = str(err)
    for name, key in sorted(SCENE_KEYS.items(), key=lambda kv: -len(kv[0])):  # dt_safety before dt
        if msg.startswith(name):
            return SceneError(f"{key}: {msg}")
    return err


@dataclass
class Simulation:
    """A scene built into an engine model, with its derived constants."""

    scene: dict
    lattice: _core.Lattice
    model: _core.Model
    alpha: float
    period: float  # T1 = 2 L / c of the longest side [s]
    k_n: float
    k_s: float
    weak_bonds: np.ndarray

    # The durations as the engine converted them (ModelParameters -> step counts at its dt).
    @property
    def period_s(self) -> float:
        return self.period

    @property
    def dt(self) -> float:
        return self.model.dt

    @property
    def drying_steps(self) -> int:
        """Steps of the drying phase (tau), on the drying clock."""
        return self.model.drying_steps

    @property
    def relax_steps(self) -> int:
        """Steps after tau with the drying held at its end."""
        return self.model.relax_steps

    @property
    def hold_steps(self) -> int:
        """Steps the drying clock stops after each spring failure."""
        return self.model.hold_steps

    @property
    def displacement(self) -> np.ndarray:
        """(N, dim) displacement from the reference positions [m] (a copy)."""
        m = self.model
        return np.stack([m.position(c) - m.reference_position(c) for c in range(m.dim)], axis=1)

    def shrinkage_strains(self) -> np.ndarray:
        """Least-squares homogeneous strain of the whole body: (length, width, height) shrinkage,
        positive when the body shortens (NaN for the height of a 2D plan view)."""
        m = self.model
        x0 = np.stack([m.reference_position(c) for c in range(m.dim)], axis=1)
        u = self.displacement
        A = np.hstack([x0 - x0.mean(0), np.ones((len(x0), 1))])
        G = np.linalg.lstsq(A, u, rcond=None)[0][: m.dim].T
        s = -np.diag(G)
        return np.concatenate([s, [np.nan] * (3 - m.dim)])


def build(scene_source, threads: int | None = None) -> Simulation:
    """Build a scene's lattice, springs, water bonds and restraints (a path or dict is validated
    first; a Scene is taken as it is). Every engine parameter is set here from the scene (the
    engine has no defaults)."""
    scene = load_scene(scene_source)
    lat = build_lattice(scene)
    mat, sol = scene["material"], scene["solver"]
    alpha = lat.alpha()
    k_n, k_s = spring_constants(scene, lat)
    # omega_1 = pi c / L of the longest side, c = sqrt(E / rho): the fundamental mode of the body
    omega_1 = math.pi * math.sqrt(mat["E"] / mat["density"]) / max(lat.extent[: lat.dim])
    period = 2.0 * math.pi / omega_1  # T1 = 2 L / c
    derived = _Derived(scene, lat, k_n, k_s, period, omega_1)
    p = _core.ModelParameters()
    for field, _, value in ENGINE_FIELDS:
        v = value(derived)
        if v is not None:
            setattr(p, field, v)
    weak = np.zeros(0, np.int32)
    if derived.drying:
        het = scene["heterogeneity"]
        seed = het.get("seed", scene["seed"])
        weak = choose_weak_bonds(lat, het["random_ratio"], het["correlation_length"], 2 * int(seed) + 1)
    restraints = restrained_particles(scene, lat)
    try:
        model = _core.Model(lat, p, restraints, weak)
    except ValueError as err:
        raise scene_error(err) from err
    if derived.drying:  # drying as a process (docs/model.md): the paper's scenes set neither
        if scene["heterogeneity"]["air_entry"] == "van_genuchten":
            model.set_air_entry(air_entry_strains(scene, lat, 2 * int(seed) + 1))
        if scene["drying"].get("field") is not None:
            set_field(scene, lat, model)
        if scene["heterogeneity"]["suction"] == "retention_curve":
            model.set_suction_curve(retention_curve(scene))
    if threads or sol.get("threads"):
        model.set_threads(int(threads or sol["threads"]))
    return Simulation(scene, lat, model, alpha, period, p.k_n, p.k_s, weak)


def sample_schedule(total_steps: int, samples: int) -> np.ndarray:
    """Step numbers at which diagnostics are sampled: 0, ..., total_steps, about `samples` of them."""
    return np.unique(np.linspace(0, total_steps, samples + 1).round().astype(np.int64))


def run(sim: Simulation, progress: bool = False) -> dict:
    """Run the drying (sim.drying_steps) and the relaxation (sim.relax_steps); return the raw
    results."""
    from tqdm.auto import tqdm

    scene, m = sim.scene, sim.model
    # Samples and frames are placed on the drying clock (steps less those held after failures),
    # so a run with drying holds samples the same stages of drying as one without.
    drying_steps = sim.drying_steps
    total = drying_steps + sim.relax_steps
    at = sample_schedule(total, scene["output"]["samples"])
    nf = scene["output"]["frames"]
    frame_at = set(np.linspace(0, total, nf).round().astype(np.int64).tolist()) if nf > 1 else {total}
    sched = m.parameters.drying if m.parameters.water_bonds else None
    rows, frames, frame_steps = [], [], []
    t0 = time.perf_counter()
    bar = tqdm(total=total, disable=not progress, unit="step", desc=scene.get("name", "run"))
    end_of_drying = None  # engine step at which the drying clock reached tau
    sample_at = set(at.tolist())
    # Stop at every sample and every frame (the two schedules differ: 30 samples and 30 frames
    # share only their ends).
    for target in sorted(sample_at | frame_at):
        while m.step - m.held_steps < min(target, drying_steps):
            m.advance(int(min(target, drying_steps) - (m.step - m.held_steps)))
        if target >= drying_steps and end_of_drying is None:
            end_of_drying = m.step
        if target > drying_steps:  # relaxation: plain steps after the drying has ended
            m.advance(int(end_of_drying + target - drying_steps - m.step))
        bar.update(int(target) - bar.n)
        if int(target) in sample_at:
            t = m.time
            td = m.drying_time
            strains = sim.shrinkage_strains()
            # With a moisture field: the body's mean water content and shrinkage strain (the
            # particles have equal volumes); without, the drying clock's (the same thing).
            if m.has_moisture:
                w_now, eps_now = float(np.mean(m.water_content())), float(np.mean(m.particle_shrinkage()))
            else:
                w_now = sched.water_content(td) if sched else np.nan
                eps_now = sched.shrinkage_strain(td) if sched else 0.0
            rows.append(
                (m.step, t, w_now, eps_now, *strains,
                 m.kinetic_energy(), m.elastic_energy(), m.count_broken_springs(),
                 m.count_failed_water_bonds(), m.dissipated_energy())
            )
        if int(target) in frame_at:
            frames.append(sim.displacement.astype(scene["output"]["frame_dtype"]))
            frame_steps.append(m.step)
    bar.close()
    wall = time.perf_counter() - t0
    return {"series": rows, "frames": frames, "frame_steps": frame_steps, "wall_time": wall,
            "threads": m.threads, "total_steps": m.step,
            # steps the drying clock stood still before tau (holds in the relaxation are plain steps)
            "held_steps": (end_of_drying - drying_steps) if end_of_drying is not None else m.held_steps}
