"""C10: cracking proceeds in three stages over a drying, as in thin clay layers (Tang et al. 2011)."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.measure.crack_history import HISTORY_METRICS
from dlsm.analysis.study.claims.claim import Claim, Setting, deciding_part
from dlsm.analysis.study.claims.data import ci_text, g, sign_text, stage_results
from dlsm.analysis.study.drying_stages import min_sign_runs
from dlsm.analysis.study.statistics import deciding_p, mean_confidence_interval

SETTINGS = {"c10_metric": Setting("cif", metric=True, choices=tuple(HISTORY_METRICS)),  # the history C10 reads
            "c10_fraction": Setting(0.1, 0.0, 0.5)}  # stage bounds: the metric at 10 % and 90 % of its final value


def statement(s: dict) -> str:
    return ("Cracking proceeds in three stages over a drying, as in thin clay layers (Tang et al. "
            "2011): a slow initiation, a fast main stage and a steady end. Rule: per run of the stages study, "
            f"the main stage of {s['c10_metric']} (from {s['c10_fraction']:g} to {1 - s['c10_fraction']:g} of "
            "its final value) is faster in water content than its initial stage (from the first spring "
            "failure) and than its final stage (to the end of the drying); a run that reaches "
            f"{1 - s['c10_fraction']:g} only after the drying ended has no final stage. Over the runs, more "
            f"than half show each (exact sign tests, one-sided, each p < {s['alpha']:g}); it does not hold when "
            "either sign test the other way finds fewer than half, and is undecided otherwise.")


def decide(rows, inp) -> dict:
    """From drying_stages.stage_tests: both ends slower than the main stage."""
    s = rows.s
    found = stage_results(s, inp.stages_table)
    if found is None:
        return rows.no_data("C10", "no drying-stages table")
    runs, tests = found
    if tests["n_cracked"] == 0:
        return rows.no_data("C10", "no run of the stages study cracked")
    few = (f"undecided: {tests['n_cracked']} cracked runs, fewer than the {min_sign_runs(s['alpha'])} a sign test "
           f"needs to reach p < {s['alpha']:g}; " if tests["n_cracked"] < min_sign_runs(s["alpha"]) else "")
    ini, fin = tests["initial"], tests["final"]
    w = {k: np.array([r[k] for r in runs if np.isfinite(r["w_lo"])]) for k in ("w_first", "w_lo", "w_hi", "w_end")}
    text = (few + f"{s['c10_metric']} stages over {tests['n_cracked']} cracked runs: first spring failure at w "
            f"{ci_text(mean_confidence_interval(w['w_first']))}; {s['c10_fraction']:g} of the final value at w "
            f"{ci_text(mean_confidence_interval(w['w_lo']))}; {1 - s['c10_fraction']:g} at w "
            f"{ci_text(mean_confidence_interval(w['w_hi']))}; end of drying at w = {g(np.mean(w['w_end']))}; "
            + sign_text("main stage faster than the initial one", ini) + "; "
            + sign_text("main stage faster than the final one", fin)
            + f"; log10 ratio main/initial {ci_text(tests['initial_log10_ratio'])}, main/final "
            f"{ci_text(tests['final_log10_ratio'])}; runs reaching {1 - s['c10_fraction']:g} only after the drying "
            f"ended (no final stage): {tests['n_after_drying']} of {tests['n_cracked']}")
    part = deciding_part([{"verdict": tests[f"holds_{k}"], "t": t, "p": deciding_p(tests[f"holds_{k}"], t["p"], t["p_less"]),
                           "effect": f"share of runs whose main stage is faster than their {k} stage"}
                          for k, t in (("initial", ini), ("final", fin))])
    row = rows.row("C10", tests["holds_stages"], text, tests["n_cracked"],
                   test="exact sign tests (one-sided, both ways) over runs: main-stage rate above the initial and "
                        "the final stage's (both needed; the effect and p shown are those of the test that decides)",
                   null="the main stage is no faster than the initial or the final stage (share of runs <= 0.5)",
                   effect=part["effect"], estimate=part["t"]["share"],
                   ci=(part["t"]["ci_low"], part["t"]["ci_high"]), p=part["p"], share_initial=ini["share"],
                   p_initial=ini["p"], p_final=fin["p"], n_after_drying=tests["n_after_drying"])
    row["undecided"] = tests["holds_stages"] is None
    return row


CLAIM = Claim("C10", "experiments", "claim", SETTINGS, statement, decide, registered="2026-12-24", rule_sha="ca99a1d6b534")
