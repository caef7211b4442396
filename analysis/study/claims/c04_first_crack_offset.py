"""C4: the first crack of the bar is not at its middle."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import g, grid, param_values
from dlsm.analysis.study.statistics import one_sample_greater

SETTINGS = {"c4_min_offset": Setting(0.1, 0.0, 1.0)}  # first-crack offset from the middle (0 middle, 1 end) to exceed


def statement(s: dict) -> str:
    return ("The first crack of the bar is not at its middle. Rule: the first crack's offset from the "
            "middle (0 = middle, 1 = an end), averaged per seed over r > 0, has a mean above "
            f"{s['c4_min_offset']:g} (one-sided t test, p < {s['alpha']:g}).")


def decide(rows, inp) -> dict:
    """Offset of the bar's first crack from its middle, one mean per seed over r > 0."""
    bar = inp.bar
    if bar is None:
        return rows.no_data("C4", "no bar dataset")
    off = grid(bar, "first_crack_offset_from_middle")[param_values(bar) > 0]  # (r > 0, seed)
    n_runs = int(np.isfinite(off).sum())
    with np.errstate(invalid="ignore"):
        per_seed = np.array([np.nanmean(c) if np.isfinite(c).any() else np.nan for c in off.T])
    limit = rows.s["c4_min_offset"]
    st = one_sample_greater(per_seed, limit)
    if st["n"] < 2:
        return rows.row("C4", None, f"no data: {st['n']} seeds with a crack (need 2)", n_runs)
    p = st["p"]
    text = (f"first_crack_offset_from_middle per seed (mean over r > 0): mean {g(st['mean'])} (95 % CI "
            f"{g(st['ci_low'])} to {g(st['ci_high'])}, n = {st['n']} seeds, {n_runs} runs), one-sided t test "
            f"against {limit:g}: p = {g(p, 2)}; runs range {g(np.nanmin(off))} to {g(np.nanmax(off))}")
    return rows.row("C4", None if not np.isfinite(p) else bool(p < rows.s["alpha"]), text, n_runs,
                    test=f"one-sided one-sample t test of the per-seed mean offset against {limit:g}",
                    null=f"mean offset <= {limit:g} (the first crack at or near the middle)", n=st["n"],
                    effect="mean first-crack offset from the middle", estimate=st["mean"],
                    ci=(st["ci_low"], st["ci_high"]), p=p, offset_mean=st["mean"], offset_ci_low=st["ci_low"],
                    offset_ci_high=st["ci_high"])


CLAIM = Claim("C4", "fig09", "claim", SETTINGS, statement, decide)
