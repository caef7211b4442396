"""The air-entry margin of a crack scene (claim C2): how close a homogeneous soil comes to air
entry when nothing can fail.

A water bond fails at air entry, when its effective elongation u_n + eps_s l0 reaches
u_w* = (sigma_s* / E) l0 (eqs 10-12, `core/src/bond_law.hpp`). With no weak bonds (r = 0), no
spring failure and no water-bond failure, the scene is dried and relaxed as usual, and the largest
effective strain u_n / l0 + eps_s over the bonds, checked at evenly spaced steps, is divided by the
air-entry strain. Below 1, a homogeneous soil never reaches air entry in that scene and cannot
crack by the paper's mechanism; above 1, it can, and the share of bonds past air entry says where.
"""
from __future__ import annotations

import copy

import numpy as np

from ..simulation import build

#: An air-entry stress no bond reaches [Pa]: water bonds keep their suction but never fail.
_NEVER = 1.0e30


def air_entry_margin(scene: dict, checks: int = 60) -> dict:
    """Peak effective strain over the air-entry strain of ``scene`` at r = 0 with failure off.

    Parameters
    ----------
    scene : dict
        A crack scene (with drying and material.air_entry_stress).
    checks : int
        Evenly spaced steps of the drying and the relaxation at which the bonds are read (the peak
        between two checks is missed; quasi-static drying changes slowly).

    Returns
    -------
    dict
        margin (peak over air entry), share_above (of the bonds past air entry at the peak check),
        peak_step, peak_w (water content then), air_entry_strain, n_bonds, checks.
    """
    s = copy.deepcopy(scene)
    s.setdefault("heterogeneity", {})["random_ratio"] = 0.0
    mat = s["material"]
    eps_air = float(mat["air_entry_stress"]) / float(mat["E"])  # eq 12, as the engine sets it
    mat.pop("tensile_strength", None)  # springs never fail
    mat.pop("failure_law", None)
    mat.pop("fracture_energy", None)
    mat["air_entry_stress"] = _NEVER
    sim = build(s)
    m = sim.model
    i, j = np.asarray(m.bond_i), np.asarray(m.bond_j)
    l0 = np.asarray(m.bond_l0)
    sched = m.parameters.drying
    total = sim.drying_steps + sim.relax_steps
    best = dict(margin=-np.inf, share_above=0.0, peak_step=0, peak_w=np.nan)
    for target in np.unique(np.linspace(0, total, checks + 1).round().astype(np.int64)):
        m.advance(int(target - m.step))
        x = np.stack([np.asarray(m.position(c)) for c in range(m.dim)], axis=1)
        un = np.linalg.norm(x[j] - x[i], axis=1) - l0
        td = m.drying_time
        effective = un / l0 + sched.shrinkage_strain(td)
        peak = float(effective.max()) / eps_air
        if peak > best["margin"]:
            best = dict(margin=peak, share_above=float(np.mean(effective >= eps_air)), peak_step=int(m.step),
                        peak_w=float(sched.water_content(td)))
    return {**best, "air_entry_strain": eps_air, "n_bonds": int(len(l0)), "checks": int(checks)}
