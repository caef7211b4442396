"""C6 (not testable here): smaller particles crack more."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import g, grid, param_values, per_param_text
from dlsm.analysis.study.statistics import paired_trend_test

SETTINGS = {"c6_density": Setting("net_density_per_m", metric=True),  # crack length per unit area
            "c6_count": Setting("net_n_segments", metric=True)}
WHY = ("with the paper's brittle rule a spring breaks at a fixed strain and dissipates an energy that scales "
       "with d, so the spacing is the lattice resolution and a trend with d measures mesh dependence, not "
       "the physics of pore size (docs/claims.md); the report's section 'Particle size: resolution or "
       "physics?' runs Fig 11 again in the fracture-energy law with the heterogeneity length swept instead")


def statement(s: dict) -> str:
    return (f"Smaller particles crack more. Rule (reported, not decided: {WHY}): Page's trend test, seeds as "
            f"blocks (the study reuses its seeds at every spacing), finds {s['c6_density']} falling with the "
            f"spacing, p < {s['alpha']:g}.")


def decide(rows, inp) -> dict:
    """The trend of crack density with particle spacing, reported."""
    sizes = inp.sizes
    if sizes is None:
        return rows.no_data("C6", "no particle-size dataset")
    s = rows.s
    density, count = s["c6_density"], s["c6_count"]
    order = np.argsort(param_values(sizes))  # spacings ascending: "falling" is smaller d, more cracks
    dens = paired_trend_test(grid(sizes, density)[order].T, increasing=False)
    cracks = paired_trend_test(grid(sizes, count)[order].T, increasing=False)
    n_runs = int(np.isfinite(grid(sizes, density)).sum())
    if not np.isfinite(dens["p"]):
        return rows.row("C6", None, f"no data: trend undefined ({dens['n_blocks']} complete seeds over "
                        f"{dens['n_levels']} spacings, or a constant {density})", n_runs)
    trend = bool(dens["p"] < s["alpha"])
    text = (f"not testable here ({WHY}); the trend is {'present' if trend else 'absent'}: {density} falling with "
            f"spacing: Page L = {g(dens['page_l'])}, p = {g(dens['p'], 2)} (n = {dens['n_blocks']} seeds x "
            f"{dens['n_levels']} spacings), per-seed Spearman rho with spacing {g(dens['rho_mean'])}; {count}: "
            f"p = {g(cracks['p'], 2)}; {n_runs} runs; mean {density} (1/m, 95 % CI) by d: "
            f"{per_param_text(sizes, density, 1e3, 'mm')}; mean {count} by d: {per_param_text(sizes, count, 1e3, 'mm')}")
    return rows.row("C6", None, text, n_runs, test="Page's L trend test, seeds as blocks, spacings in order",
                    null="no trend of crack density with spacing within seeds", n=dens["n_blocks"],
                    effect=f"per-seed Spearman rho of {density} with spacing", estimate=dens["rho_mean"],
                    ci=(dens["rho_ci_low"], dens["rho_ci_high"]), p=dens["p"], trend_present=int(trend),
                    rho_density=dens["rho_mean"], p_density=dens["p"], rho_cracks=cracks["rho_mean"],
                    p_cracks=cracks["p"])


CLAIM = Claim("C6", "fig11", "not testable here", SETTINGS, statement, decide, registered="2026-12-24", rule_sha="dd1b1dfa2cc5")
