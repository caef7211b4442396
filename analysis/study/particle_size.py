"""Fig 11 twice: is the particle-size effect resolution or physics?

In paper mode (brittle springs, bond-scale white noise) the paper's "particle size" is the
lattice spacing d, so its effect on the crack pattern is that of the mesh. In the fracture-energy
law the heterogeneity has its own length, the correlation length of the weak bonds' random field,
and d is resolution only. The two studies are swept in these two lengths; each metric's trend is
tested by Page's L test over seeds (the levels of one seed share its random draws), both ways,
with the per-seed Spearman rho as the effect size and the relative change between the extreme
levels.
"""
from __future__ import annotations

import xarray as xr

from .sweep_trend import trend

MM = 1e3


def particle_size_study(paper: xr.Dataset, law: xr.Dataset, metrics: list[str]) -> dict:
    """{"paper": {metric: trend}, "law": {metric: trend}}."""
    return {"paper": {m: trend(paper, m) for m in metrics}, "law": {m: trend(law, m) for m in metrics}}


def particle_size_lines(result: dict, alpha: float = 0.05) -> list[str]:
    """The report's section: one table row per mode and metric, then the verdict in words."""
    lines = ["Fig 11 run twice. Paper mode (study sizes): brittle springs and bond-scale white noise, the "
             "spacing d swept, so the 'particle size' is the mesh. Fracture-energy law (study sizes_law): "
             "softening springs at fixed d, the correlation length l of the weak bonds' random field swept "
             "in its place, a physical length of the soil's heterogeneity. Each trend: Page's L test over "
             "seeds (two-sided), Spearman rho per seed (mean and 95 % CI), and the change from the "
             "shortest length to the longest (figure particle_size).", "",
             "| mode | length swept (mm) | metric | n seeds | change, shortest -> longest | rho [95 % CI] | p |",
             "|---|---|---|---|---|---|---|"]
    for mode, label in (("paper", "d"), ("law", "l")):
        for metric, t in result[mode].items():
            lv = ", ".join(f"{v * MM:g}" for v in t["levels"])
            lines.append(f"| {mode} | {label} = {lv} | {metric} | {t['n_seeds']} | {100 * t['change']:+.0f} % | "
                         f"{t['rho']:+.2f} [{t['rho_low']:+.2f}, {t['rho_high']:+.2f}] | {t['p']:.2g} |")
    sig = {mode: [m for m, t in result[mode].items() if t["p"] < alpha] for mode in result}
    lines += ["", ("In paper mode the crack statistics change with d (" + ", ".join(sig["paper"]) + f" at p < {alpha}): "
                   "an effect of the mesh, since d is the lattice's resolution there.")
              if sig["paper"] else f"In paper mode no statistic trends with d at p < {alpha}.",
              ("In the fracture-energy law, at fixed d, the heterogeneity length changes "
               + ", ".join(sig["law"]) + f" (p < {alpha}): this is the part of Fig 11's effect that is physics, "
               "a length of the soil rather than of the lattice.")
              if sig["law"] else
              (f"In the fracture-energy law no statistic trends with the heterogeneity length at p < {alpha}: "
               "over this range the heterogeneity's size does not set the crack pattern, and the particle-size "
               "effect of paper mode is not reproduced by a physical length."),
              "d itself still matters in the law (report section on convergence, claim C8): its statistics "
              "are not mesh-objective within 10 %, so the law's trends are measured at one d (2 mm)."]
    return lines
