"""Small scenes for the tests (SI units). Each builder returns a fresh dict."""
from __future__ import annotations

import copy

import numpy as np

SOIL = {"E": 1.0e5, "density": 1936.0}
DRYING = {"law": "exponential", "eps_v_final": 0.145, "a": "exact", "w0": 0.319, "w_final": 0.22}


def elastic_3d(n=6, d=1e-3, nu=0.2, jitter=0.0, **solver):
    return {
        "name": "elastic-3d",
        "geometry": {"model": "3d", "length": n * d, "width": n * d, "thickness": n * d, "spacing": d},
        "packing": {"jitter": jitter},
        "material": {**SOIL, "nu": nu},
        "solver": {"steps": 1000, **solver},
    }


def elastic_2d(nx=12, ny=12, d=1e-3, nu=0.2, formulation="plane_stress", jitter=0.0, **solver):
    return {
        "name": "elastic-2d",
        "geometry": {"model": "2d", "length": nx * d, "width": ny * d * 0.8660254037844386,
                     "thickness": 0.01, "spacing": d},
        "packing": {"jitter": jitter},
        "material": {**SOIL, "nu": nu, "formulation": formulation},
        "solver": {"steps": 1000, **solver},
    }


def irregular_2d(n=12, d=1e-3, nu=0.2, seed=1, **solver):
    """A square plan view of the irregular packing (Poisson-disk particles, Delaunay bonds)."""
    s = elastic_2d(d=d, nu=nu, **solver)
    s["geometry"].update(length=n * d, width=n * d)
    s["packing"] = {"kind": "irregular", "jitter": 0.0}
    s["seed"] = seed
    return s


def drying(scene, random_ratio=0.0, kappa=0.8, air_entry_stress=4.65e3, tensile_strength=1.5e3,
           steps=4000, relax_steps=0, seed=1):
    s = copy.deepcopy(scene)
    s["seed"] = seed
    s["material"].update(air_entry_stress=air_entry_stress)
    if tensile_strength is not None:
        s["material"]["tensile_strength"] = tensile_strength
    s["drying"] = dict(DRYING)
    s["heterogeneity"] = {"random_ratio": random_ratio, "kappa": kappa}
    s["solver"].update(steps=steps, relax_steps=relax_steps)
    return s


def energy_at_integer_step(model, steps):
    """Advance ``steps`` and return (kinetic, total) energy at the last integer step: the
    leapfrog's v_n = (v_{n-1/2} + v_{n+1/2}) / 2 paired with x_n (pairing x_n with v_{n-1/2}
    alone adds an error of order omega dt to the kinetic energy)."""
    model.advance(steps - 1)
    v_before = np.stack([np.array(model.velocity(c)) for c in range(model.dim)])
    pe = model.elastic_energy()
    model.advance(1)
    v_after = np.stack([np.array(model.velocity(c)) for c in range(model.dim)])
    ke = 0.5 * model.particle_mass * (0.25 * (v_before + v_after) ** 2).sum()
    return ke, ke + pe
