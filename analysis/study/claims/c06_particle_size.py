"""C6 (not testable here): smaller particles crack more."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import flat, g, param_flat, per_param_text, ran
from dlsm.analysis.study.statistics import trend_test

SETTINGS = {"c6_density": Setting("net_density_per_m", metric=True),  # crack length per unit area
            "c6_count": Setting("net_n_segments", metric=True)}
WHY = ("with the paper's brittle rule a spring breaks at a fixed strain and dissipates an energy that scales "
       "with d, so the spacing is the lattice resolution and a trend with d measures mesh dependence, not "
       "the physics of pore size (docs/claims.md); the report's section 'Particle size: resolution or "
       "physics?' runs Fig 11 again in the fracture-energy law with the heterogeneity length swept instead")


def statement(s: dict) -> str:
    return (f"Smaller particles crack more. Rule (reported, not decided: {WHY}): Spearman "
            f"rho({s['c6_density']}, spacing) < 0 with p < {s['alpha']:g} over independent runs.")


def decide(rows, inp) -> dict:
    """The trend of crack density with particle spacing, reported."""
    sizes = inp.sizes
    if sizes is None:
        return rows.no_data("C6", "no particle-size dataset")
    s = rows.s
    density, count = s["c6_density"], s["c6_count"]
    d, ok = param_flat(sizes), ran(sizes)
    dens = trend_test(d[ok], flat(sizes, density)[ok])
    cracks = trend_test(d[ok], flat(sizes, count)[ok])
    if not np.isfinite(dens["spearman_rho"]):
        return rows.row("C6", None, f"no data: trend undefined (n = {dens['n']} runs, or a constant {density})",
                        dens["n"])
    trend = bool(dens["spearman_rho"] < 0 and dens["spearman_p"] < s["alpha"])
    text = (f"not testable here ({WHY}); the trend is {'present' if trend else 'absent'}: {density} vs "
            f"spacing: Spearman rho = {g(dens['spearman_rho'])} (p = {g(dens['spearman_p'], 2)}); {count} vs "
            f"spacing: rho = {g(cracks['spearman_rho'])} (p = {g(cracks['spearman_p'], 2)}); n = {dens['n']} runs; "
            f"mean {density} (1/m, 95 % CI) by d: {per_param_text(sizes, density, 1e3, 'mm')}; mean {count} by d: "
            f"{per_param_text(sizes, count, 1e3, 'mm')}")
    return rows.row("C6", None, text, dens["n"], test="Spearman rank correlation over independent runs",
                    null="no monotonic relation of crack density with spacing",
                    effect=f"Spearman rho of {density} with spacing", estimate=dens["spearman_rho"],
                    p=dens["spearman_p"], trend_present=int(trend), rho_density=dens["spearman_rho"],
                    p_density=dens["spearman_p"], rho_cracks=cracks["spearman_rho"], p_cracks=cracks["spearman_p"])


CLAIM = Claim("C6", "fig11", "not testable here", SETTINGS, statement, decide, registered="2026-12-17", rule_sha="a3640b42e7e8")
