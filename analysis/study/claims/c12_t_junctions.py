"""C12: the cracks of a first drying meet at about right angles, in T junctions (Goehring et al. 2010)."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import (ci_text, flat, g, null_text, packing_groups, ran, t_share_null,
                                             share_test, t_shares, undecided_prefix)
from dlsm.analysis.study.statistics import deciding_p, directional_verdict, mean_confidence_interval

from dlsm.analysis.measure.crack_network import DEFAULTS as NETWORK_DEFAULTS
from dlsm.analysis.measure.junction_null import random_branch_t_share

#: The T share of random branch directions with exact angles under the network's T rule (5/12 at
#: 150 degrees): the null where the pipeline's own cannot be measured (no run files).
RANDOM_T_SHARE = random_branch_t_share(NETWORK_DEFAULTS["t_angle_deg"])
#: Drawings of random-direction stars for the pipeline's null (dlsm.analysis.study.pipeline_null; C5, C12).
T_NULL_PATTERNS = Setting(40, 0, 100000, integer=True)
SETTINGS = {"c12_t_share": Setting(RANDOM_T_SHARE, 0.0, 1.0),  # the exact-angle null, without run files
            "t_null_patterns": T_NULL_PATTERNS}


def statement(s: dict) -> str:
    return ("The cracks of a first drying meet at about right angles, in T junctions (Goehring "
            "et al. 2010: dominated by 90-degree joints). Rule: over the runs of the stages study, the mean "
            "per-run share of T junctions among the degree-3 junctions exceeds the share p0 the crack-network "
            "pipeline itself reports for junctions of three uniformly random branch directions, drawn on the "
            "study's own lattice with branches as long as its mean crack segment, opened by its mean crack "
            f"width and measured with the same settings ({s['t_null_patterns']:g} drawings of one star per "
            "grid point; dlsm.analysis.study.pipeline_null; the exact-angle share "
            f"{s['c12_t_share']:.4g} only for data without run files; not measurable: undecided): it holds when a "
            "one-sided t test over runs, its error combining the runs' spread and the null's sampling error "
            f"(s^2 / n + p0 (1 - p0) / N, N the null's degree-3 nodes), finds the mean above p0 (p < "
            f"{s['alpha']:g}), does not hold when the test the other way finds it below, and is undecided "
            "otherwise; the regular and irregular packings of the junction control study are set beside (the "
            "triangular lattice's own angles are 60 and 120 degrees).")


def decide(rows, inp) -> dict:
    """The mean per-run T share of the stages study above the pipeline's random-branch null."""
    s, stages, control = rows.s, inp.stages, inp.stages_control
    if stages is None:
        return rows.no_data("C12", "no stages study")
    null = t_share_null((inp.t_nulls or {}).get("stages"), s["c12_t_share"])
    test = share_test(t_shares(stages), null)
    if test["n"] == 0:
        return rows.no_data("C12", "no degree-3 junctions")
    t, y = (int(np.nansum(flat(stages, f"net_n_{k}")[ran(stages)])) for k in ("T", "Y"))
    text = (f"T share of degree-3 junctions per run {ci_text(test)} (T {t}, Y {y} over the runs); one-sided t "
            f"tests against the null {null_text(null)}, with its sampling error: p = {g(test['p'], 2)} above, "
            f"{g(test['p_less'], 2)} below")
    if control is not None:
        parts = [f"{kind} packing {ci_text(mean_confidence_interval(t_shares(control, m)))}"
                 for kind, m in packing_groups(control).items()]
        text += "; junction control (per-run T share): " + ", ".join(parts)
    holds = directional_verdict(test["p"], test["p_less"], s["alpha"])
    text = undecided_prefix(holds, test, null["share"]) + text
    row = rows.row("C12", holds, text, test["n"], test="one-sided one-sample t tests over runs, both ways",
                   null=f"mean per-run T share <= the null {null_text(null)} (holds when rejected), or >= it "
                        "(does not hold when rejected)",
                   effect="mean per-run T share",
                   estimate=test["mean"], ci=(test["ci_low"], test["ci_high"]),
                   p=deciding_p(holds, test["p"], test["p_less"]), t_null=null["share"],
                   t_null_low=null["ci_low"], t_null_high=null["ci_high"])
    row["undecided"] = holds is None
    return row


CLAIM = Claim("C12", "experiments", "claim", SETTINGS, statement, decide, registered="2026-12-25", rule_sha="9d64625f6dba")
