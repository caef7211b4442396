"""C14: later cracks end on earlier ones (sequential division; Bohn, Pauchard and Couder 2005)."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.measure.sequential_division import NULL_SHARE
from dlsm.analysis.study.claims.claim import Claim
from dlsm.analysis.study.claims.data import ci_text, flat, g, ran, undecided_prefix
from dlsm.analysis.study.statistics import deciding_p, directional_verdict, one_sample_greater

#: Without any order of formation, a T's stem is the youngest of its three branches 1/3 of the time
#: if the three ages are exchangeable (NULL_SHARE), and 1/2 of the time if the near-straight pair is
#: one crack whose two halves have one age (the stem is then younger or older than both). A share
#: above the larger bound is evidence of sequential division; one below the smaller is evidence
#: against it; between them the rule cannot tell.
NO_ORDER = (NULL_SHARE, 0.5)


def statement(s: dict) -> str:
    lo, hi = NO_ORDER
    return ("A drying layer divides sequentially: a later crack ends on an earlier one (Bohn, Pauchard and "
            "Couder 2005). Rule: at the T junctions of each run of the stages study, the stem (the branch off the "
            "near-straight pair) is the youngest of the three branches (median failure step of the springs along "
            "it) more often than without any order of formation, which gives between "
            f"{lo:.3g} (three branches of exchangeable ages) and {hi:.3g} (the near-straight pair one crack of one "
            f"age): it holds when the mean per-run share exceeds {hi:.3g} (one-sided t test over runs, p < "
            f"{s['alpha']:g}), does not hold when the test the other way finds it below {lo:.3g}, and is undecided "
            "otherwise; the T shares of early and late junctions are set beside.")


def decide(rows, inp) -> dict:
    stages = inp.stages
    if stages is None:
        return rows.no_data("C14", "no stages study")
    ok = ran(stages)
    shares = flat(stages, "seq_stem_youngest_share")[ok]
    lo, hi = NO_ORDER
    test = {**one_sample_greater(shares, hi), "p_less": one_sample_greater(shares, lo)["p_less"]}
    if test["n"] == 0:
        return rows.no_data("C14", "no aged T junctions")
    n_t = int(np.nansum(flat(stages, "seq_n_T")[ok]))
    early, late = (np.nanmean(flat(stages, f"seq_T_share_{k}")[ok]) for k in ("early", "late"))
    text = (f"stem youngest at T junctions, per run {ci_text(test)} ({n_t} aged T junctions over the runs); "
            f"one-sided t tests: above {hi:.3g} p = {g(test['p'], 2)}, below {lo:.3g} p = {g(test['p_less'], 2)}; "
            f"T share of early junctions {g(early)}, of late {g(late)}")
    holds = directional_verdict(test["p"], test["p_less"], rows.s["alpha"])
    text = undecided_prefix(holds, test, f"{hi:.3g} (above) or {lo:.3g} (below)") + text
    row = rows.row("C14", holds, text, test["n"], test="one-sided one-sample t tests over runs, both ways",
                   null=f"mean per-run share of T junctions whose stem is youngest <= {hi:.3g} (holds when rejected); "
                        f">= {lo:.3g} (does not hold when rejected)",
                   effect="mean per-run share of stems that are the youngest branch",
                   estimate=test["mean"], ci=(test["ci_low"], test["ci_high"]),
                   p=deciding_p(holds, test["p"], test["p_less"]))
    row["undecided"] = holds is None
    return row


CLAIM = Claim("C14", "experiments", "claim", {}, statement, decide, registered="2026-12-25", rule_sha="17f026e519c8")
