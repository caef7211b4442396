"""C12: the cracks of a first drying meet at about right angles, in T junctions (Goehring et al. 2010)."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import ci_text, flat, g, packing_groups, ran, t_shares, undecided_prefix
from dlsm.analysis.study.statistics import deciding_p, directional_verdict, mean_confidence_interval, one_sample_greater

from dlsm.analysis.measure.crack_network import DEFAULTS as NETWORK_DEFAULTS
from dlsm.analysis.measure.junction_null import random_branch_t_share

#: The T share of random branch directions under the network's T rule (5/12 at 150 degrees).
RANDOM_T_SHARE = random_branch_t_share(NETWORK_DEFAULTS["t_angle_deg"])
SETTINGS = {"c12_t_share": Setting(RANDOM_T_SHARE, 0.0, 1.0)}  # per-run T share to exceed: the random-branch null


def statement(s: dict) -> str:
    return ("The cracks of a first drying meet at about right angles, in T junctions (Goehring "
            "et al. 2010: dominated by 90-degree joints). Rule: over the runs of the stages study, the mean "
            f"per-run share of T junctions among the degree-3 junctions exceeds {s['c12_t_share']:.4g}, the share "
            "three randomly oriented branches give under the same T rule (junction_null; runs are the unit, "
            f"one-sided t test, p < {s['alpha']:g}); it does not hold when the same test the other way finds the "
            "mean below, and is undecided otherwise; the regular and irregular packings of the junction control "
            "study are set beside (the triangular lattice's own angles are 60 and 120 degrees).")


def decide(rows, inp) -> dict:
    """The mean per-run T share of the stages study above c12_t_share."""
    s, stages, control = rows.s, inp.stages, inp.stages_control
    if stages is None:
        return rows.no_data("C12", "no stages study")
    test = one_sample_greater(t_shares(stages), s["c12_t_share"])
    if test["n"] == 0:
        return rows.no_data("C12", "no degree-3 junctions")
    t, y = (int(np.nansum(flat(stages, f"net_n_{k}")[ran(stages)])) for k in ("T", "Y"))
    text = (f"T share of degree-3 junctions per run {ci_text(test)} (T {t}, Y {y} over the runs); one-sided t "
            f"test against {s['c12_t_share']:.4g} (random branch directions): p = {g(test['p'], 2)}")
    if control is not None:
        parts = [f"{kind} packing {ci_text(mean_confidence_interval(t_shares(control, m)))}"
                 for kind, m in packing_groups(control).items()]
        text += "; junction control (per-run T share): " + ", ".join(parts)
    holds = directional_verdict(test["p"], test["p_less"], s["alpha"])
    text = undecided_prefix(holds, test, s["c12_t_share"]) + text
    row = rows.row("C12", holds, text, test["n"], test="one-sided one-sample t tests over runs, both ways",
                   null=f"mean per-run T share <= {s['c12_t_share']:.4g} (random branch directions; holds when "
                        "rejected), or >= it (does not hold when rejected)",
                   effect="mean per-run T share",
                   estimate=test["mean"], ci=(test["ci_low"], test["ci_high"]),
                   p=deciding_p(holds, test["p"], test["p_less"]))
    row["undecided"] = holds is None
    return row


CLAIM = Claim("C12", "experiments", "claim", SETTINGS, statement, decide, registered="2026-12-24", rule_sha="8d71b8a9d28f")
