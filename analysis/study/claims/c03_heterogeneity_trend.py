"""C3: more heterogeneity gives more, smaller cracks (the bar swept in random ratio)."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting, deciding_part
from dlsm.analysis.study.claims.data import g, grid, param_values, per_param_text
from dlsm.analysis.study.statistics import combined_verdict, deciding_p, directional_verdict, paired_trend_test

SETTINGS = {"c3_count": Setting("net_n_segments", metric=True),       # crack count: segments between nodes (CIAS)
            "c3_length": Setting("net_total_length_m", metric=True)}  # its ratio to the count: mean segment length


def statement(s: dict) -> str:
    return ("More heterogeneity gives more, smaller cracks. Rule: over the bar runs with r > 0, paired "
            f"by seed, Page's trend test finds {s['c3_count']} rising with r and the mean crack-segment length "
            f"({s['c3_length']} / {s['c3_count']}) falling with r, each with p < {s['alpha']:g}; it does not hold "
            "when either test the other way finds the opposite trend, and is undecided otherwise.")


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
    if more["n_blocks"] < 2 or more["n_levels"] < 3:
        return rows.row("C3", None, f"no data: {more['n_blocks']} complete seeds over {more['n_levels']} levels "
                        "r > 0 (need 2 and 3)", n_runs)
    a = s["alpha"]
    # The size trend is undefined (None) where no seed has a segment at every level.
    verdicts = [directional_verdict(t["p"], t["p_opposite"], a) for t in (more, smaller)]
    holds = combined_verdict(verdicts)
    part = deciding_part([{"verdict": v, "t": t, "p": deciding_p(v, t["p"], t["p_opposite"]), "effect": effect}
                          for v, t, effect in zip(verdicts, (more, smaller), (
                              f"per-seed Spearman rho of {count_var} with r",
                              f"per-seed Spearman rho of the mean crack-segment length with r"))])
    text = ("" if holds is not None else "undecided: neither trend test the other way rejects, or a trend is "
            "undefined (a constant count, or no seed with a segment at every level); ")
    text += (f"{count_var} vs r: Page L = {g(more['page_l'])}, p = {g(more['p'], 2)} (n = {more['n_blocks']} seeds "
             f"x {more['n_levels']} levels; falling: p = {g(more['p_opposite'], 2)}), per-seed Spearman rho mean "
             f"{g(more['rho_mean'])} (95 % bootstrap CI {g(more['rho_ci_low'])} to {g(more['rho_ci_high'])}); mean "
             f"crack-segment length ({length_var} / {count_var}) vs r: p(falling) = {g(smaller['p'], 2)}, p(rising) "
             f"= {g(smaller['p_opposite'], 2)} (n = {smaller['n_blocks']} seeds), rho mean {g(smaller['rho_mean'])} "
             f"(95 % bootstrap CI {g(smaller['rho_ci_low'])} to {g(smaller['rho_ci_high'])}); "
             f"mean {count_var} per run (95 % CI) by r: {per_param_text(bar, count_var, 100, '%')}")
    row = rows.row("C3", holds, text, n_runs, test="Page's L trend test, seeds as blocks, levels r > 0 "
                   "(count rising; mean segment length falling)", null="no trend with r within seeds",
                   n=part["t"]["n_blocks"], effect=part["effect"], estimate=part["t"]["rho_mean"],
                   ci=(part["t"]["rho_ci_low"], part["t"]["rho_ci_high"]), p=part["p"],
                   p_cracks=more["p"], p_crack_length=smaller["p"], rho_cracks=more["rho_mean"],
                   rho_crack_length=smaller["rho_mean"])
    row["undecided"] = holds is None
    return row


CLAIM = Claim("C3", "fig09", "claim", SETTINGS, statement, decide, registered="2026-12-24", rule_sha="339480268cda")
