"""C3: more heterogeneity gives more, smaller cracks (the bar swept in random ratio)."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import g, grid, param_values, per_param_text
from dlsm.analysis.study.statistics import paired_trend_test

SETTINGS = {"c3_count": Setting("net_n_segments", metric=True),       # crack count: segments between nodes (CIAS)
            "c3_length": Setting("net_total_length_m", metric=True)}  # its ratio to the count: mean segment length


def statement(s: dict) -> str:
    return ("More heterogeneity gives more, smaller cracks. Rule: over the bar runs with r > 0, paired "
            f"by seed, Page's trend test finds {s['c3_count']} rising with r and the mean crack-segment length "
            f"({s['c3_length']} / {s['c3_count']}) falling with r, each with p < {s['alpha']:g}.")


def decide(rows, inp) -> dict:
    """Page's trend tests, seeds as blocks (the sweep reuses the seeds at every r), of crack count
    (up) and mean crack-segment length (down) over the random ratios r > 0."""
    bar = inp.bar
    if bar is None:
        return rows.no_data("C3", "no bar dataset")
    s = rows.s
    count_var, length_var = s["c3_count"], s["c3_length"]
    if count_var not in bar:
        return rows.no_data("C3", f"the bar dataset has no {count_var}")
    levels = np.flatnonzero(param_values(bar) > 0)
    count = grid(bar, count_var)[levels].T  # (seed, r > 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        size = np.where(count > 0, grid(bar, length_var)[levels].T / np.where(count > 0, count, 1.0), np.nan)
    more = paired_trend_test(count, increasing=True)
    smaller = paired_trend_test(size, increasing=False)
    n_runs = int(np.isfinite(count).sum())
    if not np.isfinite(more["p"]):
        return rows.row("C3", None, f"no data: trend undefined ({more['n_blocks']} complete seeds over "
                        f"{more['n_levels']} levels r > 0, or a constant {count_var})", n_runs)
    a = s["alpha"]
    if more["p"] >= a:
        holds = False
    else:  # undecided when the size trend is undefined (no seed with a segment at every level)
        holds = bool(smaller["p"] < a) if np.isfinite(smaller["p"]) else None
    text = (f"{count_var} vs r: Page L = {g(more['page_l'])}, p = {g(more['p'], 2)} (n = {more['n_blocks']} seeds "
            f"x {more['n_levels']} levels), per-seed Spearman rho mean {g(more['rho_mean'])} (95 % CI "
            f"{g(more['rho_ci_low'])} to {g(more['rho_ci_high'])}); mean crack-segment length ({length_var} / "
            f"{count_var}) vs r: p(falling) = {g(smaller['p'], 2)} (n = {smaller['n_blocks']} seeds), rho mean "
            f"{g(smaller['rho_mean'])} (95 % CI {g(smaller['rho_ci_low'])} to {g(smaller['rho_ci_high'])}); "
            f"mean {count_var} per run (95 % CI) by r: {per_param_text(bar, count_var, 100, '%')}")
    row = rows.row("C3", holds, text, n_runs, test="Page's L trend test, seeds as blocks, levels r > 0 "
                   "(count rising; mean segment length falling)", null="no trend with r within seeds",
                   n=more["n_blocks"], effect=f"per-seed Spearman rho of {count_var} with r",
                   estimate=more["rho_mean"], ci=(more["rho_ci_low"], more["rho_ci_high"]),
                   p=max(more["p"], smaller["p"]) if np.isfinite(smaller["p"]) else more["p"],
                   p_cracks=more["p"], p_crack_length=smaller["p"], rho_cracks=more["rho_mean"],
                   rho_crack_length=smaller["rho_mean"])
    row["undecided"] = holds is None
    return row


CLAIM = Claim("C3", "fig09", "claim", SETTINGS, statement, decide, registered="2026-12-17", rule_sha="f372eb5c639f")
