"""C8 (the model's own): the crack statistics converge as the lattice is refined."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim
from dlsm.analysis.study.claims.data import g
from dlsm.analysis.study.statistics import combined_verdict

SETTINGS: dict = {}  # its tolerance is the workflow config's convergence.tolerance


def statement_with(tolerance) -> str:
    """C8's statement with its tolerance (the workflow config's ``convergence.tolerance``)."""
    tol = "the configured tolerance" if tolerance is None else f"{100 * tolerance:g} %"
    return ("The crack statistics converge as the lattice is refined (mesh objectivity: a property this model's "
            "fracture-energy law must have, not a claim of the paper). Rule: in every scene of the convergence "
            "study, the 95 % interval of the relative change of every metric in the fracture-energy law between "
            f"the two finest spacings, paired by seed (the ratio of the means, its delta-method t interval), lies "
            f"within +-{tol}; it does not hold when one metric's "
            "Bonferroni interval (1 - 0.05 / the number of intervals) lies wholly outside; undecided otherwise, "
            "with the seeds with which it would decide with 80 % power if the observed change and spread held. "
            "Paper mode is reported beside.")


def statement(s: dict) -> str:
    return statement_with(None)


def decide(rows, inp) -> dict:
    """From dlsm.analysis.study.convergence.convergence: in the fracture-energy law, the change of
    every metric between the two finest spacings, with its 95 % interval, within the tolerance (an
    equivalence test: holds when every interval lies within +-tolerance, does not hold when one
    lies wholly outside, undecided otherwise: more seeds needed)."""
    convergence, tolerance = inp.convergence, inp.convergence_tolerance
    said = statement_with(tolerance)
    if not convergence or tolerance is None:
        return rows.no_data("C8", "no convergence study", statement=said)
    parts, changes, verdicts, seeds, runs = [], [], [], [], 0
    for scene, laws in convergence.items():
        law, paper = laws.get("law", {}), laws.get("paper", {})
        items = []
        for m, r in law.items():
            c, lo, hi = r["change_signed"], r["change_ci_low"], r["change_ci_high"]
            p = paper.get(m, {}).get("change_finest", np.nan)
            d = r["spacing"]
            fine = f"{g(r['mean'][0])} [{g(r['ci_low'][0])}, {g(r['ci_high'][0])}]"
            verdict = {True: "within", False: "outside", None: "undecided"}[r["within"]]
            need = r.get("seeds_to_decide", np.nan)
            items.append(f"{m} {100 * c:+.3g} % (95 % CI {g(100 * lo)} to {g(100 * hi)} %: {verdict}"
                         + ((f", about {need:.0f} seeds to decide at this change (80 % power)" if np.isfinite(need)
                             else ", more than 100,000 seeds to decide at this change") if verdict == "undecided"
                            and not np.isnan(need) else "")
                         + f"; paper mode {g(100 * p)} %; at d = {d[0] * 1e3:g} mm {fine}"
                         + (f"; observed order {g(r['order'])}, Richardson limit {g(r['richardson_limit'])}"
                            if np.isfinite(r.get("order", np.nan)) else "; no asymptotic range for an order") + ")")
            changes.append(c)
            verdicts.append(r["within"])
        n_seeds = int(min((int(r["n"].min()) for r in law.values()), default=0))
        seeds.append(n_seeds)
        runs += int(max((int(np.sum(r["n"])) for r in law.values()), default=0))
        parts.append(f"{scene} (n = {n_seeds} seeds per spacing): change between the two finest spacings: "
                     + "; ".join(items))
    finite = [abs(c) for c in changes if np.isfinite(c)]
    worst = max(finite) if finite else np.nan
    holds = combined_verdict(verdicts)
    text = "; ".join(parts)
    if holds is None and verdicts:
        text = "undecided: some intervals are wider than the tolerance (more seeds needed); " + text
    row = rows.row("C8", holds, text, runs, statement=said,
                   test="equivalence: the 95 % t interval of each metric's relative change between the two "
                   "finest spacings, paired by seed, against +-tolerance (refuted by Bonferroni intervals)",
                   null="the change exceeds the tolerance",
                   n=min(seeds, default=0), effect="largest relative change (n: seeds per spacing, the pairs of "
                   "each interval)", estimate=worst, change_max=worst, n_intervals=len(verdicts),
                   n_outside=int(sum(v is False for v in verdicts)),
                   n_undecided=int(sum(v is None for v in verdicts)))
    row["undecided"] = holds is None and bool(verdicts)
    return row


CLAIM = Claim("C8", "convergence", "claim", SETTINGS, statement, decide, registered="2026-12-24", rule_sha="87833e3d6add")
