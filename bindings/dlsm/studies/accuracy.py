"""Accuracy probes of a scene's numerical settings, each against an analytic truth.

They answer "how wrong is this lattice / time step / drying rate" for the speed-against-error
study (issue 4) without the scatter of crack statistics:

- modulus_error: the Young's modulus the lattice realises in its interior (virial stress under a
  homogeneous strain, paper eqs 1-3 / DESIGN 3.2 with the scene's global alpha) against E.
- wave_speed_error: the fundamental longitudinal period of the free body against 2 L / sqrt(E/rho)
  (a bar-like body only: length >= 4 x width).
- free_shrinkage_error: the scene dried with no restraint: the largest gap between the body's
  least-squares strain and the prescribed eps_s(t) of eq 5 / 6, over the drying, relative to the
  final eps_s (lag of the dynamics behind the drying; 0 when the drying is quasi-static).
"""
from __future__ import annotations

import copy
import time

import numpy as np

from ..scene import load_scene
from ..simulation import build

def _elastic(scene: dict, damping_ratio: float | None = None) -> dict:
    """Only the elastic parts of a scene: no drying, no failure, no restraint."""
    s = copy.deepcopy(load_scene(scene))
    s.pop("drying", None)
    s["material"].pop("tensile_strength", None)
    s["restraint"] = {}
    s["heterogeneity"] = {"random_ratio": 0.0, "kappa": 1.0}
    s["solver"]["hold_periods"] = 0.0
    if damping_ratio is not None:
        s["solver"]["damping_ratio"] = damping_ratio
    return s


def _moduli(C11: float, C12: float, formulation: str) -> float:
    """E from the uniaxial-strain stiffness C11 and the lateral C12 (isotropic elasticity)."""
    if formulation == "plane_stress":
        nu = C12 / C11
        return C11 * (1 - nu**2)
    nu = C12 / (C11 + C12)  # 3D and plane strain
    return C11 * (1 + nu) * (1 - 2 * nu) / (1 - nu)


def modulus_error(scene, particles: int = 30, h: float = 1e-6) -> float:
    """Median relative error of E over `particles` interior particles (central difference in
    the strain h removes the geometric nonlinearity)."""
    s = _elastic(scene)
    sim = build(s)
    m = sim.model
    x0 = np.stack([np.asarray(m.reference_position(c)) for c in range(m.dim)], axis=1)
    lo, hi = x0.min(0), x0.max(0)
    margin = 2.5 * s["geometry"]["spacing"]
    inner = np.flatnonzero(np.all((x0 > lo + margin) & (x0 < hi - margin), axis=1))
    if m.dim == 3 and len(inner) == 0:  # thin 3D layers: interior in plan only
        inner = np.flatnonzero(np.all((x0[:, :2] > lo[:2] + margin) & (x0[:, :2] < hi[:2] - margin), axis=1))
    if len(inner) == 0:
        return float("nan")
    rng = np.random.default_rng(0)
    chosen = rng.choice(inner, size=min(particles, len(inner)), replace=False)

    def stresses(e):
        for c in range(m.dim):
            m.position(c)[:] = x0[:, c] + e * x0[:, 0] * (c == 0)
        return np.array([m.particle_stress(int(p)) for p in chosen])

    ds = (stresses(h) - stresses(-h)) / (2 * h)  # d sigma / d eps_xx, (n, 3, 3)
    E = np.array([_moduli(d[0, 0], d[1, 1], s["material"]["formulation"]) for d in ds])
    return float(np.median(np.abs(E / s["material"]["E"] - 1)))


def wave_speed_error(scene, amplitude: float = 1e-7) -> float:
    """|c_measured / c_bar - 1| from the first free-free longitudinal mode u = A cos(pi x / L)
    (zero crossings of the mean end displacement over 1.6 periods); NaN if not bar-like."""
    s = _elastic(scene, damping_ratio=0.0)
    g = s["geometry"]
    if g["length"] < 4 * g["width"]:
        return float("nan")
    sim = build(s)
    m = sim.model
    x = np.asarray(m.reference_position(0))
    L = x.max() - x.min()
    m.position(0)[:] = x + amplitude * np.cos(np.pi * (x - x.min()) / L)
    c_bar = np.sqrt(s["material"]["E"] / s["material"]["density"])
    T_exact = 2 * L / c_bar
    end = np.flatnonzero(x > x.max() - 0.5 * g["spacing"])
    every = max(1, int(T_exact / m.dt / 400))
    u, t = [], []
    for _ in range(int(1.6 * T_exact / m.dt / every)):
        m.advance(every)
        u.append(np.mean(m.position(0)[end] - x[end]))
        t.append(m.time)
    u, t = np.array(u), np.array(t)
    z = np.flatnonzero(np.sign(u[:-1]) != np.sign(u[1:]))
    if len(z) < 2:
        return float("nan")
    tz = t[z] - u[z] * (t[z + 1] - t[z]) / (u[z + 1] - u[z])
    T = 2 * np.mean(np.diff(tz))
    return float(abs(T_exact / T - 1))


def free_shrinkage_error(scene) -> float:
    """max_t |strain_x(t) - eps_s(t)| / eps_s(tau) of the unrestrained scene, no weak bonds."""
    s = copy.deepcopy(load_scene(scene))
    if s.get("drying") is None:
        return float("nan")
    s["restraint"] = {}
    s["heterogeneity"]["random_ratio"] = 0.0
    sim = build(s)
    m = sim.model
    sched = m.parameters.drying
    n = sim.drying_steps
    gap = 0.0
    for target in np.linspace(0, n, 41).round().astype(int)[1:]:
        m.advance(int(target - m.step))
        gap = max(gap, abs(sim.shrinkage_strains()[0] - sched.shrinkage_strain(m.drying_time)))
    return float(gap / sched.shrinkage_strain(sched.tau))


def probe(scene) -> dict:
    """All probes of a scene, with the wall time of each [s]."""
    out = {}
    for name, fn in (("modulus_error", modulus_error), ("wave_speed_error", wave_speed_error),
                     ("free_shrinkage_error", free_shrinkage_error)):
        t0 = time.perf_counter()
        out[name] = fn(scene)
        out[name + "_wall_s"] = time.perf_counter() - t0
    return out
