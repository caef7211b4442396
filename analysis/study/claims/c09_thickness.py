"""C9: the cells of a drying layer grow with its thickness as in drying experiments."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.c05_plate_corners import plate_plan
from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import flat, g, ran
from dlsm.analysis.study.thickness import REFERENCE_EXPONENTS, area_exponent, plate_bound_exponent

SETTINGS = {"c9_area": Setting("net_mean_cell_area_m2", metric=True),  # cell size of the thickness series
            "c9_exponent": Setting(4.0 / 3.0, 0.0, 10.0)}  # published exponent of cell area on h (Ma et al. 2019)

#: The exponents the rule must tell apart from the published one: cell area proportional to h, and
#: a spacing proportional to h (area ~ h^2, Groisman and Kaplan 1994).
ALTERNATIVES = (1.0, 2.0)


def statement(s: dict) -> str:
    a = s["alpha"]
    alts = " and ".join(f"{b:g}" for b in ALTERNATIVES)
    return ("The cells of a drying layer grow with its thickness as measured in drying experiments: "
            f"mean cell area ~ h^b with b = {s['c9_exponent']:.3g} (Ma, Lowensohn & Burton 2019; a spacing "
            "proportional to the thickness would give b = 2, an area proportional to it b = 1). Rule: over the "
            f"plates of the thickness series, per seed the least-squares slope of ln({s['c9_area']}) on ln(h), and "
            f"the {1 - a:.0%} t interval of its mean over seeds (the seeds repeat at every thickness, so a seed is "
            f"the unit); the claim holds when the interval contains {s['c9_exponent']:.3g} and excludes {alts}, "
            f"does not hold when it excludes {s['c9_exponent']:.3g} and lies below the largest exponent the plate "
            "can show (the thinnest plate's cell area grown to the whole plate at the thickest; where the plate's "
            "size is known from its run files), and is undecided "
            "otherwise (the exponents cannot be told apart at this n, and the row gives the seeds an interval "
            "narrow enough would need; or the plate's size may cap the exponent).")


def runs_to_separate(fit: dict, ref: float) -> float:
    """Seeds a centred interval would need to exclude the nearest alternative to ``ref``: the
    half-width scales as 1 / sqrt(n)."""
    half = 0.5 * (fit["ci_high"] - fit["ci_low"])
    target = min(abs(ref - b) for b in ALTERNATIVES)
    return float(np.ceil(fit["n"] * (half / target) ** 2)) if target > 0 else float("nan")


def decide(rows, inp) -> dict:
    """dlsm.analysis.study.thickness.area_exponent over the thickness series (the same plate at
    several thicknesses): which of the published exponent and its alternatives its interval holds."""
    s = rows.s
    series = [(h, ds, d) for h, ds, d, _ in inp.thickness_series if ds is not None]
    if len(series) < 2:
        return rows.no_data("C9", "fewer than two plate thicknesses")
    fit = area_exponent({h: np.where(ran(ds), flat(ds, s["c9_area"]), np.nan) for h, ds, _ in series}, s["alpha"])
    b, lo, hi, ref = fit["exponent"], fit["ci_low"], fit["ci_high"], s["c9_exponent"]
    if not np.isfinite(b):
        return rows.no_data("C9", "no seed with a cell at two thicknesses")
    plan = plate_plan(series[0][1])
    bound = plate_bound_exponent(fit, plan[0] * plan[1]) if plan is not None else np.nan
    inside = [v for v in ALTERNATIVES if lo <= v <= hi]
    capped = bool(np.isfinite(bound) and np.isfinite(hi) and hi >= bound)
    if not np.isfinite(hi):
        holds = None  # one seed: no interval
    elif not lo <= ref <= hi:
        holds = None if capped else False
    elif inside:
        holds = None
    else:
        holds = True
    per = "; ".join(f"h = {h * 1e3:g} mm (d = {d * 1e3:g} mm, {int(round(h / d))} layers): n = {fit['by_thickness'][h][0]} "
                    f"runs, mean cell area {g(fit['by_thickness'][h][1] * 1e6)} mm^2"
                    for h, _, d in sorted(series, key=lambda t: t[0]))
    others = "; ".join(f"{name}: b = {v:.3g} {'inside' if lo <= v <= hi else 'outside'} the interval"
                       for name, v in REFERENCE_EXPONENTS.items())
    spacings = {d for _, _, d in series}
    confound = (" The plates differ in particle spacing too, and with the brittle rule the crack density "
                "depends on d (C6), so the exponent carries that dependence." if len(spacings) > 1 else "")
    size = (f"; the {plan[0] * 1e3:g} x {plan[1] * 1e3:g} mm plate can show at most b = {bound:.3g}"
            if np.isfinite(bound) else "")
    text = (f"b = {b:.3g} ({1 - s['alpha']:.0%} CI {lo:.3g} to {hi:.3g}, n = {fit['n']} seeds, {fit['n_runs']} runs "
            f"over {fit['n_thicknesses']} thicknesses; per-seed slopes {', '.join(f'{v:.3g}' for v in fit['slopes'])})"
            f"{size}; {per}; {others}.{confound}")
    if holds is None and inside and lo <= ref <= hi:
        text = (f"undecided: the interval holds {ref:.3g} and {', '.join(f'{v:g}' for v in inside)}, which this n "
                f"cannot tell apart (a centred interval would need about {runs_to_separate(fit, ref):.0f} seeds); "
                + text)
    elif holds is None and capped:
        text = f"undecided: the interval reaches the largest exponent the plate can show ({bound:.3g}); " + text
    elif holds is None:
        text = "undecided: one seed, no interval; " + text
    row = rows.row("C9", holds, text, fit["n_runs"], test="per-seed least-squares slope of ln(cell area) on "
                   "ln(thickness), t interval over seeds, against the published exponent, its alternatives 1 and 2, "
                   "and the plate's largest exponent",
                   null=f"b = {ref:.3g} is outside the interval (refutes), or 1 or 2 inside it (undecided)",
                   n=fit["n"], effect="exponent b of cell area ~ h^b (n: seeds)", estimate=b, ci=(lo, hi),
                   exponent=b, plate_bound_exponent=bound)
    row["undecided"] = holds is None
    return row


CLAIM = Claim("C9", "experiments", "claim", SETTINGS, statement, decide, registered="2026-12-24", rule_sha="2813a0953e56")
