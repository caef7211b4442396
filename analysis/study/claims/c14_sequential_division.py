"""C14: later cracks end on earlier ones (sequential division; Bohn, Pauchard and Couder 2005)."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.measure.sequential_division import NULL_SHARE
from dlsm.analysis.study.claims.c12_t_junctions import T_NULL_PATTERNS
from dlsm.analysis.study.claims.claim import Claim
from dlsm.analysis.study.claims.data import ci_text, flat, g, ran, share_test, stem_null, undecided_prefix
from dlsm.analysis.study.statistics import deciding_p, directional_verdict

#: Without any order of formation, a T's stem is the youngest of its three branches 1/3 of the time
#: if the three ages are exchangeable (NULL_SHARE), and 1/2 of the time if the near-straight pair is
#: one crack whose two halves have one age (the stem is then younger or older than both), with
#: exact branches. A share above the larger bound is evidence of sequential division; one below the
#: smaller is evidence against it; between them the rule cannot tell. The bounds the rule uses are
#: these two cases measured through the pipeline (dlsm.analysis.study.pipeline_null: "random" and
#: "straight_pair" stars); the exact values only for data without run files.
NO_ORDER = (NULL_SHARE, 0.5)


def statement(s: dict) -> str:
    lo, hi = NO_ORDER
    return ("A drying layer divides sequentially: a later crack ends on an earlier one (Bohn, Pauchard and "
            "Couder 2005). Rule: at the T junctions of each run of the stages study, the stem (the branch off the "
            "near-straight pair) is the youngest of the three branches (median failure step of the springs along "
            "it) more often than without any order of formation. Its two bounds are the shares the crack-network "
            "pipeline reports for aged stars drawn on the study's own lattice (branches as long as its mean crack "
            "segment, opened by its mean crack width, measured with the same settings, "
            f"{s['t_null_patterns']:g} drawings; dlsm.analysis.study.pipeline_null): three random directions "
            f"with three exchangeable ages (the lower bound; {lo:.3g} with exact branches) and a straight crack of "
            f"one age with a stem of another in a random direction (the upper bound; {hi:.3g} with exact branches; "
            "both exact values only for data without run files; a bound not measurable: undecided). It holds "
            "when the mean per-run share exceeds the upper bound, does not hold when it lies below the lower "
            "bound (one-sided t tests over runs, their error combining the runs' spread and the bound's sampling "
            f"error s^2 / n + p0 (1 - p0) / N, N the bound's aged T nodes, p < {s['alpha']:g}), and is undecided "
            "otherwise; the T shares of early and late junctions are set beside.")


def _bound_text(null: dict) -> str:
    if not null["measured"]:
        return f"{g(null['share'])} (exact branches)"
    if not np.isfinite(null["share"]):
        return f"not measurable ({null['why']})"
    return (f"{g(null['share'])} [{g(null['ci_low'])}, {g(null['ci_high'])}] ({null['nodes']} aged T nodes of "
            f"{null['stars']} stars)")


def _unmeasurable(bound: dict, why: str) -> dict:
    return {**bound, "share": np.nan, "ci_low": np.nan, "ci_high": np.nan, "nodes": 0, "measured": True,
            "why": why}


def _usable(lo: dict, hi: dict) -> tuple[dict, dict]:
    """The two bounds as the rule may use them: both exact (data without run files) or both
    measured; one measured beside an exact one, or an upper bound not above the lower, leaves
    both unmeasurable (the claim undecided) rather than mixing kinds or testing a reversed band."""
    if lo["measured"] != hi["measured"]:
        why = "only one of the two bounds was measured"
        return _unmeasurable(lo, why), _unmeasurable(hi, why)
    if np.isfinite(lo["share"]) and np.isfinite(hi["share"]) and hi["share"] <= lo["share"]:
        why = f"the measured upper bound {g(hi['share'])} is not above the lower {g(lo['share'])}"
        return _unmeasurable(lo, why), _unmeasurable(hi, why)
    return lo, hi


def decide(rows, inp) -> dict:
    stages = inp.stages
    if stages is None:
        return rows.no_data("C14", "no stages study")
    ok = ran(stages)
    shares = flat(stages, "seq_stem_youngest_share")[ok]
    nulls = inp.t_nulls or {}
    lo, hi = _usable(stem_null(nulls.get("stages"), NO_ORDER[0]),
                     stem_null(nulls.get("stages_straight_pair"), NO_ORDER[1]))
    above, below = share_test(shares, hi), share_test(shares, lo)
    test = {**above, "p_less": below["p_less"]}
    if test["n"] == 0:
        return rows.no_data("C14", "no aged T junctions")
    n_t = int(np.nansum(flat(stages, "seq_n_T")[ok]))
    early, late = (np.nanmean(flat(stages, f"seq_T_share_{k}")[ok]) for k in ("early", "late"))
    text = (f"stem youngest at T junctions, per run {ci_text(test)} ({n_t} aged T junctions over the runs); "
            f"bounds without an order of formation, through the pipeline: upper {_bound_text(hi)}, lower "
            f"{_bound_text(lo)}; one-sided t tests with the bounds' sampling error: above the upper p = "
            f"{g(test['p'], 2)}, below the lower p = {g(test['p_less'], 2)}; T share of early junctions {g(early)}, "
            f"of late {g(late)}")
    holds = directional_verdict(test["p"], test["p_less"], rows.s["alpha"])
    measurable = np.isfinite(lo["share"]) and np.isfinite(hi["share"])
    text = undecided_prefix(holds, test, f"{g(hi['share'])} (above) or {g(lo['share'])} (below)" if measurable
                            else np.nan) + text
    row = rows.row("C14", holds, text, test["n"], test="one-sided one-sample t tests over runs, both ways",
                   null=f"mean per-run share of T junctions whose stem is youngest <= the upper bound "
                        f"{_bound_text(hi)} (holds when rejected); >= the lower bound {_bound_text(lo)} (does not "
                        "hold when rejected)",
                   effect="mean per-run share of stems that are the youngest branch",
                   estimate=test["mean"], ci=(test["ci_low"], test["ci_high"]),
                   p=deciding_p(holds, test["p"], test["p_less"]),
                   **{f"stem_{side}{k}": b[key] for side, b in (("low", lo), ("high", hi))
                      for k, key in (("", "share"), ("_ci_low", "ci_low"), ("_ci_high", "ci_high"), ("_nodes", "nodes"),
                                                        ("_stars", "stars"))})
    row["stem_bounds_measured"] = bool(lo["measured"] and hi["measured"])
    row["undecided"] = holds is None
    return row


def bounds_from_row(row: dict | None) -> dict:
    """The bounds a C14 row was decided against, as ClaimInputs.t_nulls entries, so that another
    table (the drying-process section's per-ingredient C14) decides against the same measured
    bounds; {} (the exact bounds) without a row (no claims table: crafted data), and bounds that
    cannot be measured (the claim undecided) for a row without measured ones."""
    if not row:
        return {}
    if not row.get("stem_bounds_measured"):
        lost = {"stem_share": np.nan, "stem_ci_low": np.nan, "stem_ci_high": np.nan, "stem_T": 0, "stars": 0,
                "why": "the claims table's C14 has no measured bounds"}
        return {"stages": dict(lost), "stages_straight_pair": dict(lost)}
    return {key: {"stem_share": row[f"stem_{side}"], "stem_ci_low": row[f"stem_{side}_ci_low"],
                  "stem_ci_high": row[f"stem_{side}_ci_high"], "stem_T": int(row[f"stem_{side}_nodes"]),
                  "stars": int(row[f"stem_{side}_stars"]), "why": ""}
            for key, side in (("stages", "low"), ("stages_straight_pair", "high"))}


CLAIM = Claim("C14", "experiments", "claim", {"t_null_patterns": T_NULL_PATTERNS}, statement, decide,
              registered="2026-12-25", rule_sha="8f58c5f39392")
