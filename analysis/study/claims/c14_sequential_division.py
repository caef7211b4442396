"""C14: later cracks end on earlier ones (sequential division; Bohn, Pauchard and Couder 2005)."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.measure.sequential_division import NULL_SHARE
from dlsm.analysis.study.claims.claim import Claim
from dlsm.analysis.study.claims.data import ci_text, flat, g, ran, undecided_prefix
from dlsm.analysis.study.statistics import deciding_p, directional_verdict, one_sample_greater


def statement(s: dict) -> str:
    return ("A drying layer divides sequentially: a later crack ends on an earlier one (Bohn, Pauchard and "
            "Couder 2005). Rule: at the T junctions of each run of the stages study, the stem (the branch off the "
            "near-straight pair) is the youngest of the three branches (median failure step of the springs along "
            f"it) more often than the {NULL_SHARE:.3g} of three branches in random order: the mean per-run share "
            f"exceeds {NULL_SHARE:.3g} (one-sided t test over runs, p < {s['alpha']:g}); it does not hold when the "
            "same test the other way finds the share below, and is undecided otherwise; the T shares of early and "
            "late junctions are set beside.")


def decide(rows, inp) -> dict:
    stages = inp.stages
    if stages is None:
        return rows.no_data("C14", "no stages study")
    ok = ran(stages)
    shares = flat(stages, "seq_stem_youngest_share")[ok]
    test = one_sample_greater(shares, NULL_SHARE)
    if test["n"] == 0:
        return rows.no_data("C14", "no aged T junctions")
    n_t = int(np.nansum(flat(stages, "seq_n_T")[ok]))
    early, late = (np.nanmean(flat(stages, f"seq_T_share_{k}")[ok]) for k in ("early", "late"))
    text = (f"stem youngest at T junctions, per run {ci_text(test)} ({n_t} aged T junctions over the runs); "
            f"one-sided t test against {NULL_SHARE:.3g}: p = {g(test['p'], 2)}; T share of early junctions "
            f"{g(early)}, of late {g(late)}")
    holds = directional_verdict(test["p"], test["p_less"], rows.s["alpha"])
    text = undecided_prefix(holds, test, NULL_SHARE) + text + f"; the other way: p = {g(test['p_less'], 2)}"
    row = rows.row("C14", holds, text, test["n"], test="one-sided one-sample t tests over runs, both ways",
                   null=f"mean per-run share of T junctions whose stem is youngest <= {NULL_SHARE:.3g} (holds "
                        f"when rejected); >= {NULL_SHARE:.3g} (does not hold when rejected)",
                   effect="mean per-run share of stems that are the youngest branch",
                   estimate=test["mean"], ci=(test["ci_low"], test["ci_high"]),
                   p=deciding_p(holds, test["p"], test["p_less"]))
    row["undecided"] = holds is None
    return row


CLAIM = Claim("C14", "experiments", "claim", {}, statement, decide, registered="2026-12-24", rule_sha="1be582ada100")
