"""C11: the crack intersections become stable before the crack length does (Tang et al. 2011)."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import ci_text, sign_text, stage_results
from dlsm.analysis.study.drying_stages import min_sign_runs
from dlsm.analysis.study.statistics import mean_confidence_interval

SETTINGS = {"c11_level": Setting(0.9, 0.0, 1.0)}  # "stable": the junction count or length at 90 % of its final value
WHY = ("the drying clock stands still while a cascade of failures runs (the drying hold), and in paper mode "
       "most of the cracking is one cascade (the row gives the share of the spring failures the largest cascade "
       "of each run holds), so the junction count and the network length are set within one cascade and the "
       "order the rule reads comes from the frames of that cascade and the widening after it, not from the "
       "order in which cracks form; the rule below is computed and reported (rule_holds), but it does not decide")


def statement(s: dict) -> str:
    return ("The crack intersections become stable before the crack length does (Tang et al. "
            f"2011). Not testable here: {WHY}. Rule: per run, the junction count reaches {s['c11_level']:g} of "
            "its final value at an earlier step of the drying clock than the network length; over the runs with "
            f"a difference, more than half do (exact sign test, one-sided, p < {s['alpha']:g}).")


def decide(rows, inp) -> dict:
    """From drying_stages.stage_tests: junctions stable before length."""
    s = rows.s
    found = stage_results(s, inp.stages_table)
    if found is None:
        return rows.no_data("C11", "no drying-stages table")
    runs, tests = found
    order = tests["order"]
    if tests["n_pairs"] == 0:
        return rows.no_data("C11", "no run of the stages study has junctions")
    both = [r for r in runs if np.isfinite(r["junctions"]) and np.isfinite(r["length"])]
    j, ln = np.array([r["junctions"] for r in both]), np.array([r["length"] for r in both])
    text = (f"drying-clock step at which {s['c11_level']:g} of the final value is reached: junctions "
            f"{ci_text(mean_confidence_interval(j))}, network length {ci_text(mean_confidence_interval(ln))}; "
            + (sign_text("junctions first", order) if order["n"] else "every run tied")
            + f"; ties (both reached between the same two frames) {tests['n_ties']} of {tests['n_pairs']}")
    stages = inp.stages
    if stages is not None and "avalanche_share" in stages:
        share = np.asarray(stages["avalanche_share"].values, float).ravel()
        share = share[np.isfinite(share)]
        if share.size:
            text = f"largest cascade's share of a run's spring failures {ci_text(mean_confidence_interval(share))}; " + text
    if tests["holds_order"] is None and order["n"] < min_sign_runs(s["alpha"]):
        text = (f"undecided: {order['n']} runs with an order, fewer than the {min_sign_runs(s['alpha'])} a sign "
                f"test needs to reach p < {s['alpha']:g}; " + text)
    row = rows.row("C11", None, f"not testable here ({WHY}); " + text, tests["n_pairs"],
                   test="exact sign test (one-sided) over runs, ties left out",
                   null="the junctions become stable no earlier than the length (share of runs <= 0.5)",
                   n=order["n"], effect="share of runs whose junctions stabilise first", estimate=order["share"],
                   ci=(order["ci_low"], order["ci_high"]), p=order["p"], n_ties=tests["n_ties"])
    rule = tests["holds_order"]
    row["rule_holds"] = None if rule is None else bool(rule)  # what the rule gives (None: undecided)
    return row


CLAIM = Claim("C11", "experiments", "not testable here", SETTINGS, statement, decide, registered="2026-12-24",
              rule_sha="b4a007fc3ea5")
