"""Boundary conditions the paper does not give: how the crack statistics move when one of them
(the bar's floor friction between the notches, the plate's wall adhesion) is varied.

Each study sweeps one restraint parameter; each metric's trend along it is tested by Page's L
test over seeds (dlsm.analysis.study.sweep_trend). A metric that trends is one whose value, and
any claim decided on it, depends on a parameter the paper leaves open.
"""
from __future__ import annotations

from .sweep_trend import trend


def boundary_study(datasets: dict, entries: list[dict]) -> list[dict]:
    """[{study, parameter, trends: {metric: trend}}] for the config's boundary_conditions entries."""
    out = []
    for entry in entries:
        ds = datasets[entry["study"]]
        trends = {m: trend(ds, m) for m in entry["metrics"]}
        out.append({"study": entry["study"], "parameter": ds.attrs.get("swept", ""), "trends": trends})
    return out


def boundary_lines(result: list[dict], alpha: float = 0.05) -> list[str]:
    lines = ["Each study varies one restraint parameter that the paper does not give (config/config.yaml "
             "says why each range); per metric: the seed mean at each level, Page's L trend test over seeds "
             "(two-sided) and the per-seed Spearman rho (figure boundary_conditions).", "",
             "| study | parameter | metric | n seeds | means at the levels | rho [95 % CI] | p |",
             "|---|---|---|---|---|---|---|"]
    for r in result:
        for metric, t in r["trends"].items():
            levels = ", ".join(f"{v:g}" for v in t["levels"])
            means = ", ".join(f"{m:.3g}" for m in t["mean"])
            lines.append(f"| {r['study']} | {r['parameter']} = {levels} | {metric} | {t['n_seeds']} | {means} | "
                         f"{t['rho']:+.2f} [{t['rho_low']:+.2f}, {t['rho_high']:+.2f}] | {t['p']:.2g} |")
    lines.append("")
    for r in result:
        moved = [m for m, t in r["trends"].items() if t["p"] < alpha]
        lines.append(f"- {r['study']}: " + (f"{', '.join(moved)} depend on {r['parameter']} (p < {alpha}); "
                                              "what is decided on them depends on a parameter the paper leaves open."
                                              if moved else
                                              f"no metric trends with {r['parameter']} at p < {alpha} over this range."))
    return lines
