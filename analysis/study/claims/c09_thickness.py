"""C9: the cells of a drying layer grow with its thickness as in drying experiments."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import flat, g, ran
from dlsm.analysis.study.statistics import equivalence_verdict
from dlsm.analysis.study.thickness import REFERENCE_EXPONENTS, area_exponent

SETTINGS = {"c9_area": Setting("net_mean_cell_area_m2", metric=True),  # cell size of the thickness series
            "c9_exponent": Setting(4.0 / 3.0, 0.0, 10.0),  # published exponent of cell area on h (Ma et al. 2019)
            "c9_margin": Setting(0.5, 0.0, 10.0)}  # the exponent's interval must lie within +-margin of it


def statement(s: dict) -> str:
    a = s["alpha"]
    return ("The cells of a drying layer grow with its thickness as measured in drying experiments: "
            f"mean cell area ~ h^b with b = {s['c9_exponent']:.3g} (Ma, Lowensohn & Burton 2019; a spacing "
            "proportional to the thickness would give b = 2). Rule: over the plates of the thickness series, "
            f"the least-squares slope of ln({s['c9_area']}) on ln(h) over the runs has a {1 - a:.0%} "
            f"interval within +-{s['c9_margin']:g} of {s['c9_exponent']:.3g} (holds), wholly outside that band "
            "(does not hold), or neither (undecided). With two thicknesses the slope is the log-ratio of the "
            "geometric mean areas over the log-ratio of the thicknesses.")


def decide(rows, inp) -> dict:
    """dlsm.analysis.study.thickness.area_exponent over the thickness series (the same plate at
    several thicknesses): an equivalence test of the exponent against the published one."""
    s = rows.s
    series = [(h, ds, d) for h, ds, d, _ in inp.thickness_series if ds is not None]
    if len(series) < 2:
        return rows.no_data("C9", "fewer than two plate thicknesses")
    fit = area_exponent({h: flat(ds, s["c9_area"])[ran(ds)] for h, ds, _ in series}, s["alpha"])
    b, lo, hi, ref, margin = fit["exponent"], fit["ci_low"], fit["ci_high"], s["c9_exponent"], s["c9_margin"]
    if not np.isfinite(b):
        return rows.no_data("C9", "too few runs with a cell")
    holds = equivalence_verdict(lo - ref, hi - ref, margin)
    per = "; ".join(f"h = {h * 1e3:g} mm (d = {d * 1e3:g} mm, {int(round(h / d))} layers): n = {fit['by_thickness'][h][0]} "
                    f"runs, mean cell area {g(fit['by_thickness'][h][1] * 1e6)} mm^2"
                    for h, _, d in sorted(series, key=lambda t: t[0]))
    others = "; ".join(f"{name}: b = {v:.3g} {'inside' if lo <= v <= hi else 'outside'} the interval"
                       for name, v in REFERENCE_EXPONENTS.items())
    spacings = {d for _, _, d in series}
    confound = (" The plates differ in particle spacing too, and with the brittle rule the crack density "
                "depends on d (C6), so the exponent carries that dependence." if len(spacings) > 1 else "")
    text = (f"b = {b:.3g} ({1 - s['alpha']:.0%} CI {lo:.3g} to {hi:.3g}, n = {fit['n']} runs over {fit['n_thicknesses']} "
            f"thicknesses); {per}; {others}.{confound}")
    if holds is None:
        text = "undecided: the interval reaches both inside and outside +-margin of the published exponent; " + text
    row = rows.row("C9", holds, text, fit["n"], test="least-squares slope of ln(cell area) on ln(thickness) over "
                   "runs, t interval, against the published exponent +-margin",
                   null=f"b differs from {ref:.3g} by more than {margin:g}", effect="exponent b of cell area ~ h^b",
                   estimate=b, ci=(lo, hi), exponent=b)
    row["undecided"] = holds is None
    return row


CLAIM = Claim("C9", "experiments", "claim", SETTINGS, statement, decide, registered="2026-12-17", rule_sha="6664a276097e")
