"""C7 (a consistency check): no spring breaks before air entry at that bond."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim
from dlsm.analysis.study.claims.data import flat, g, ran

SETTINGS: dict = {}
WHY = ("with the paper's air entry, a weak bond's air-entry stress kappa sigma_s* equals the tensile strength by "
       "the calibration, so its water bond fails before its spring by construction; the kappa study moves kappa "
       "off that tie and is checked too")
#: Where the check applies: runs with the paper's air entry (run metric paper_air_entry = 1). Runs
#: whose air entry is drawn from a retention curve (no tie to the tensile strength) or switched off
#: (a control) are counted apart, never hidden.
SCOPE = "the paper's two-valued air entry, switched on"


def statement(s: dict) -> str:
    return ("No spring breaks before air entry at that bond. Rule: frac_spring_after_water == 1 and "
            "n_spring_failures_intact_water == 0 in every run (with spring failures) of every dataset "
            f"whose runs use {SCOPE} (paper_air_entry == 1); runs outside that scope are reported, "
            "not decided.")


def _runs(datasets, in_scope: bool):
    """(frac_spring_after_water, n_spring_failures_intact_water) of the runs with spring failures,
    the number of runs, of spring failures, and of runs with spring failures but no order measured
    (a dataset without the variables), in or out of C7's scope."""
    frac, intact, n_fail, n_runs, n_untested = [], [], 0, 0, 0
    for ds in datasets:
        scope = flat(ds, "paper_air_entry")
        ok = ran(ds) & ((scope != 0) if in_scope else (scope == 0))  # NaN (no scene attrs): in scope
        n_runs += int(ok.sum())
        f, i = flat(ds, "frac_spring_after_water")[ok], flat(ds, "n_spring_failures_intact_water")[ok]
        tested = np.isfinite(f)
        frac.append(f[tested])
        intact.append(i[tested])
        sp = flat(ds, "n_spring_failures")[ok]
        n_fail += int(sp[np.isfinite(sp) & (sp > 0)].sum())
        n_untested += int((np.isfinite(sp) & (sp > 0) & ~tested).sum())
    cat = (lambda xs: np.concatenate(xs) if xs else np.zeros(0))
    return cat(frac), cat(intact), n_runs, n_fail, n_untested


def decide(rows, inp) -> dict:
    """Over every run in scope of every dataset: no spring failure with its water bond still intact."""
    named = [inp.free, inp.bar, inp.plate, inp.sizes, *(inp.controls or {}).values(), *inp.all_datasets]
    datasets = list({id(ds): ds for ds in named if ds is not None}.values())
    frac, intact, n_runs, n_fail, untested = _runs(datasets, True)
    o_frac, o_intact, o_runs, _, _ = _runs(datasets, False)
    if untested:
        outside = f"; {untested} runs in scope broke springs but carry no frac_spring_after_water (not tested)"
    else:
        outside = ""
    o_bad = (o_frac < 1) | (o_intact > 0)
    outside += (f"; outside the scope ({o_runs} runs with air entry drawn or off): {o_frac.size} with spring "
               f"failures, {int(o_bad.sum())} with a spring broken while its water bond was intact "
               f"({int(o_intact[o_intact > 0].sum())} springs)") if o_runs else ""
    if frac.size == 0:
        why = (f"no run with the order measured among the {n_runs} runs in scope" if untested
               else f"no spring failed in the {n_runs} runs in scope given")
        return rows.row("C7", None, f"no data: {why}" + outside, n_runs)
    bad = (frac < 1) | (intact > 0)
    text = (f"consistency check ({WHY}); in scope ({SCOPE}): {frac.size} of {n_runs} runs have spring "
            f"failures ({n_fail} in total); runs with a spring broken while its water bond was intact: "
            f"{int(bad.sum())}; smallest frac_spring_after_water {g(frac.min())}; springs broken with intact "
            f"water bond: {int(intact[intact > 0].sum())}" + outside)
    return rows.row("C7", bool(not bad.any()), text, n_runs, test="every run in scope with spring failures: "
                    "each spring after its water bond", null="none (a rule on every run)", n=frac.size,
                    effect="runs violating the order", estimate=int(bad.sum()), frac_min=float(frac.min()),
                    n_runs_violating=int(bad.sum()), n_runs_outside_scope=o_runs,
                    n_runs_violating_outside_scope=int(o_bad.sum()))


CLAIM = Claim("C7", "", "consistency check", SETTINGS, statement, decide, registered="2026-12-24", rule_sha="1d97d046b43e")
