"""C4: the first crack of the bar is not at its middle.

The null is uniform initiation along the bar: with notches every 50 mm the middle is not special,
and an offset from the middle (0 = middle, 1 = an end) uniform over the bar has mean 0.5. Kodikara
& Choi (2006) expect the first crack at the middle (offset 0). The rule asks whether the first
crack comes closer to the middle than uniform initiation does, by more than ``c4_margin``.
"""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import g, grid, param_values, undecided_prefix
from dlsm.analysis.study.statistics import deciding_p, directional_verdict, one_sample_greater

UNIFORM_MEAN_OFFSET = 0.5  # mean of |x - L/2| / (L/2) for x uniform over the bar
SETTINGS = {"c4_margin": Setting(0.15, 0.0, 0.5)}  # how much nearer the middle than uniform is still "not at it"


def statement(s: dict) -> str:
    bound = UNIFORM_MEAN_OFFSET - s["c4_margin"]
    return ("The first crack of the bar is not at its middle. Rule: the first crack's offset from the middle "
            "(0 = middle, 1 = an end), averaged per seed over r > 0, against uniform initiation along the bar "
            f"(mean offset {UNIFORM_MEAN_OFFSET:g}): holds when a one-sided t test over seeds finds the mean above "
            f"{UNIFORM_MEAN_OFFSET:g} - {s['c4_margin']:g} = {bound:g} (p < {s['alpha']:g}), does not hold when the "
            "same test the other way finds it below (the first crack prefers the middle), undecided otherwise.")


def decide(rows, inp) -> dict:
    """Offset of the bar's first crack from its middle, one mean per seed over r > 0, against the
    bound below uniform initiation."""
    bar = inp.bar
    if bar is None:
        return rows.no_data("C4", "no bar dataset")
    off = grid(bar, "first_crack_offset_from_middle")[param_values(bar) > 0]  # (r > 0, seed)
    n_runs = int(np.isfinite(off).sum())
    with np.errstate(invalid="ignore"):
        per_seed = np.array([np.nanmean(c) if np.isfinite(c).any() else np.nan for c in off.T])
    bound = UNIFORM_MEAN_OFFSET - rows.s["c4_margin"]
    st = one_sample_greater(per_seed, bound)
    if st["n"] < 2:
        return rows.row("C4", None, f"no data: {st['n']} seeds with a crack (need 2)", n_runs)
    p = st["p"]
    holds = directional_verdict(p, st["p_less"], rows.s["alpha"])
    text = undecided_prefix(holds, st, bound) + (f"first_crack_offset_from_middle per seed (mean over r > 0): mean {g(st['mean'])} (95 % CI "
            f"{g(st['ci_low'])} to {g(st['ci_high'])}, n = {st['n']} seeds, {n_runs} runs) against uniform "
            f"initiation ({UNIFORM_MEAN_OFFSET:g}) less the margin: {g(bound)}; one-sided t tests: above p = {g(p, 2)}, "
            f"below p = {g(st['p_less'], 2)}; runs range {g(np.nanmin(off))} to {g(np.nanmax(off))}")
    row = rows.row("C4", holds, text, n_runs,
                   test=f"one-sided one-sample t tests (both ways) of the per-seed mean offset against {g(bound)}",
                   null=f"mean offset <= {g(bound)} (nearer the middle than uniform initiation by more than "
                        f"{rows.s['c4_margin']:g})", n=st["n"],
                   effect="mean first-crack offset from the middle", estimate=st["mean"],
                   ci=(st["ci_low"], st["ci_high"]), p=deciding_p(holds, p, st["p_less"]), offset_mean=st["mean"], offset_ci_low=st["ci_low"],
                   offset_ci_high=st["ci_high"])
    row["undecided"] = holds is None
    return row


CLAIM = Claim("C4", "fig09", "claim", SETTINGS, statement, decide, registered="2026-12-24", rule_sha="0ffd035a26d6")
