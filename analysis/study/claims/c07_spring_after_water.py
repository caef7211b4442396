"""C7 (a consistency check): no spring breaks before air entry at that bond."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim
from dlsm.analysis.study.claims.data import flat, g, ran

SETTINGS: dict = {}
WHY = ("a weak bond's air-entry stress kappa sigma_s* equals the tensile strength by the calibration, so its "
       "water bond fails before its spring by construction")


def statement(s: dict) -> str:
    return ("No spring breaks before air entry at that bond. Rule: frac_spring_after_water == 1 and "
            "n_spring_failures_intact_water == 0 in every run (with spring failures) of every dataset.")


def decide(rows, inp) -> dict:
    """Over every run of every dataset: no spring failure with its water bond still intact."""
    named = [inp.free, inp.bar, inp.plate, inp.sizes, *(inp.controls or {}).values(), *inp.all_datasets]
    datasets = list({id(ds): ds for ds in named if ds is not None}.values())
    frac, intact, n_fail, n_runs = [], [], 0, 0
    for ds in datasets:
        ok = ran(ds)
        n_runs += int(ok.sum())
        f, i = flat(ds, "frac_spring_after_water")[ok], flat(ds, "n_spring_failures_intact_water")[ok]
        tested = np.isfinite(f)
        frac.append(f[tested])
        intact.append(i[tested])
        sp = flat(ds, "n_spring_failures")[ok]
        n_fail += int(sp[np.isfinite(sp) & (sp > 0)].sum())
    frac = np.concatenate(frac) if frac else np.zeros(0)
    intact = np.concatenate(intact) if intact else np.zeros(0)
    if frac.size == 0:
        return rows.row("C7", None, f"no data: no spring failed in the {n_runs} runs given", n_runs)
    bad = (frac < 1) | (intact > 0)
    text = (f"consistency check ({WHY}); {frac.size} of {n_runs} runs have spring failures ({n_fail} in "
            f"total); runs with a spring broken while its water bond was intact: {int(bad.sum())}; smallest "
            f"frac_spring_after_water {g(frac.min())}; springs broken with intact water bond: "
            f"{int(intact[intact > 0].sum())}")
    return rows.row("C7", bool(not bad.any()), text, n_runs, test="every run with spring failures: "
                    "each spring after its water bond", null="none (a rule on every run)", n=frac.size,
                    effect="runs violating the order", estimate=int(bad.sum()), frac_min=float(frac.min()),
                    n_runs_violating=int(bad.sum()))


CLAIM = Claim("C7", "", "consistency check", SETTINGS, statement, decide, registered="2026-12-17", rule_sha="6cb22e97f316")
