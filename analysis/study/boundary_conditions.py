"""Boundary conditions the paper does not give: how the crack statistics move when one of them
(the bar's floor friction between the notches, the plate's wall adhesion) is varied.

Each study sweeps one restraint parameter; each metric's trend along it is tested by Page's L
test over seeds (dlsm.analysis.study.sweep_trend). A metric that trends is one whose value, and
any claim decided on it, depends on a parameter the paper leaves open.
"""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.sweep_trend import holm, trend, trend_words


def boundary_study(datasets: dict, entries: list[dict]) -> list[dict]:
    """[{study, parameter, trends: {metric: trend}}] for the config's boundary_conditions entries."""
    out = []
    for entry in entries:
        ds = datasets[entry["study"]]
        trends = {m: trend(ds, m) for m in entry["metrics"]}
        out.append({"study": entry["study"], "parameter": ds.attrs.get("swept", ""), "trends": trends})
    return out


def boundary_lines(result: list[dict], alpha: float = 0.05) -> list[str]:
    """The report's section: a table row per study and metric (Holm-adjusted p over the section's
    tests), then per study the metrics that move."""
    keys = [(i, m) for i, r in enumerate(result) for m in r["trends"]]
    adjusted = dict(zip(keys, holm([result[i]["trends"][m]["p"] for i, m in keys])))
    lines = ["Each study varies one restraint parameter that the paper does not give (config/config.yaml "
             "says why each range); per metric: the seed mean at each level, Page's L trend test over seeds "
             "(two-sided; p Holm-adjusted over the table) and the per-seed Spearman rho (figure "
             "boundary_conditions).", "",
             "| study | parameter | metric | n seeds | means at the levels | rho [95 % CI] | p (Holm) | verdict |",
             "|---|---|---|---|---|---|---|---|"]
    for i, r in enumerate(result):
        for metric, t in r["trends"].items():
            levels = ", ".join(f"{v:g}" for v in t["levels"])
            means = ", ".join(f"{m:.3g}" for m in t["mean"])
            p = adjusted[(i, metric)]
            lines.append(f"| {r['study']} | {r['parameter']} = {levels} | {metric} | {t['n_seeds']} | {means} | "
                         f"{t['rho']:+.2f} [{t['rho_low']:+.2f}, {t['rho_high']:+.2f}] | {p:.2g} | "
                         f"{trend_words(t, p, alpha)} |")
    lines.append("")
    for i, r in enumerate(result):
        ps = {m: adjusted[(i, m)] for m in r["trends"]}
        moved = [m for m, p in ps.items() if p < alpha]
        if not any(np.isfinite(p) for p in ps.values()):
            lines.append(f"- {r['study']}: not testable here (too few seeds or levels).")
        elif moved:
            lines.append(f"- {r['study']}: {', '.join(moved)} depend on {r['parameter']} (Holm p < {alpha}); "
                         "what is decided on them depends on a parameter the paper leaves open.")
        else:
            lines.append(f"- {r['study']}: no trend with {r['parameter']} is detected (Holm p < {alpha}) over "
                         "this range and these seeds.")
    return lines
