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

import numpy as np
import xarray as xr

from dlsm.analysis.study.sweep_trend import holm, trend, trend_words

MM = 1e3


def particle_size_study(paper: xr.Dataset, law: xr.Dataset, metrics: list[str]) -> dict:
    """{"paper": {metric: trend}, "law": {metric: trend}}."""
    return {"paper": {m: trend(paper, m) for m in metrics}, "law": {m: trend(law, m) for m in metrics}}


def particle_size_lines(result: dict, alpha: float = 0.05) -> list[str]:
    """The report's section: one table row per mode and metric (Holm-adjusted p over the
    section's tests), then the verdict in words."""
    keys = [(mode, m) for mode in ("paper", "law") for m in result[mode]]
    adjusted = dict(zip(keys, holm([result[mode][m]["p"] for mode, m in keys])))
    lines = ["Fig 11 run twice. Paper mode (study sizes): brittle springs and bond-scale white noise, the "
             "spacing d swept, so the 'particle size' is the mesh. Fracture-energy law (study sizes_law): "
             "softening springs at one d, the correlation length l of the weak bonds' random field swept "
             "in its place, a physical length of the soil's heterogeneity. Each trend: Page's L test over "
             "seeds (two-sided; p Holm-adjusted over the table), Spearman rho per seed (mean and 95 % CI), "
             "and the change from the shortest length to the longest (figure particle_size).", "",
             "| mode | length swept (mm) | metric | n seeds | change, shortest -> longest | rho [95 % CI] | "
             "p (Holm) | verdict |", "|---|---|---|---|---|---|---|---|"]
    for mode, label in (("paper", "d"), ("law", "l")):
        for metric, t in result[mode].items():
            lv = ", ".join(f"{v * MM:g}" for v in t["levels"])
            lines.append(f"| {mode} | {label} = {lv} | {metric} | {t['n_seeds']} | {100 * t['change']:+.0f} % | "
                         f"{t['rho']:+.2f} [{t['rho_low']:+.2f}, {t['rho_high']:+.2f}] | "
                         f"{adjusted[(mode, metric)]:.2g} | {trend_words(t, adjusted[(mode, metric)], alpha)} |")
    moved = {mode: [m for m in result[mode] if adjusted[(mode, m)] < alpha] for mode in result}
    testable = {mode: any(np.isfinite(adjusted[(mode, m)]) for m in result[mode]) for mode in result}
    lines.append("")
    if not testable["paper"]:
        lines.append("Paper mode: not testable here (too few seeds or spacings).")
    elif moved["paper"]:
        lines.append(f"In paper mode {', '.join(moved['paper'])} change with d (Holm p < {alpha}): an effect of "
                     "the mesh, since d is the lattice's resolution there.")
    else:
        lines.append(f"In paper mode no trend with d is detected (Holm p < {alpha}).")
    if not testable["law"]:
        lines.append("Fracture-energy law: not testable here (too few seeds or lengths).")
    elif moved["law"]:
        lines.append(f"In the fracture-energy law, at one d, the heterogeneity length changes "
                     f"{', '.join(moved['law'])} (Holm p < {alpha}): this part of Fig 11's effect is physics, a "
                     "length of the soil rather than of the lattice.")
    else:
        lines.append(f"In the fracture-energy law no trend with the heterogeneity length is detected (Holm p < "
                     f"{alpha}) over this range and these seeds; a smaller effect is not excluded.")
    lines.append("d itself still matters in the law: its statistics are not mesh-objective (report section on "
                 "convergence, claim C8), so the law's trends are measured at one d.")
    return lines
