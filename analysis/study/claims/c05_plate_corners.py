"""C5: plate cracks start near a corner and meet at about right angles."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting, deciding_part
from dlsm.analysis.study.claims.data import (ci_text, flat, flat_paths, g, null_text, ran, t_share_null,
                                             share_test, t_shares)
from dlsm.analysis.study.statistics import (binomial_detectable_share, binomial_test, combined_verdict, deciding_p,
                                            directional_verdict, mean_confidence_interval)
from dlsm.dataset import load_run

from dlsm.analysis.study.claims.c12_t_junctions import RANDOM_T_SHARE, T_NULL_PATTERNS

SETTINGS = {"c5_corner_distance": Setting(0.25, 0.0, 1.0 / math.sqrt(2.0)),  # "near": / half the diagonal
            "c5_t_share": Setting(RANDOM_T_SHARE, 0.0, 1.0),  # the exact-angle null, without run files
            "t_null_patterns": T_NULL_PATTERNS}


def statement(s: dict) -> str:
    return ("Plate cracks start near a corner and meet at about right angles. Rule: the first crack "
            f"lies within {s['c5_corner_distance']:g} half diagonals of a corner more often than random "
            "initiation over the plate gives (exact binomial test against the corner area share), and the "
            "mean per-plate share of T junctions among the degree-3 junctions exceeds the share the "
            "crack-network pipeline reports for junctions of three uniformly random branch directions drawn on "
            "the plate's own top layer (branches as long as its mean crack segment, opened by its mean crack "
            f"width, {s['t_null_patterns']:g} drawings; the exact-angle share {s['c5_t_share']:.4g} only for data "
            "without run files; not measurable: undecided; plates are the unit: one-sided t test over plates, its "
            "error combining the plates' spread and the null's sampling error), each with "
            f"p < {s['alpha']:g}. It does not hold when either test the other way finds the share below its null, "
            "and is undecided otherwise.")


def plate_plan(plate) -> tuple[float, float] | None:
    """Plan size (length, width) of the plate runs from the first run file, None without one."""
    for p in flat_paths(plate):
        if p and Path(p).is_file():
            attrs = load_run(p).attrs
            return float(attrs["domain_length"]), float(attrs["domain_width"])
    return None


def _corner_distance(plate, plan) -> np.ndarray | None:
    """First crack to the nearest plan corner / half the diagonal, per run (NaN: no crack)."""
    if "first_crack_corner_distance" in plate:
        return flat(plate, "first_crack_corner_distance")
    if plan is None:
        return None
    lx, ly = plan
    x, y = flat(plate, "first_crack_x_m"), flat(plate, "first_crack_y_m")
    dist = np.min([np.hypot(x - cx, y - cy) for cx in (0, lx) for cy in (0, ly)], axis=0)
    return dist / (0.5 * np.hypot(lx, ly))


def corner_area_share(corner_distance: float, plan=None) -> float:
    """Share of the plan within ``corner_distance`` half diagonals of a corner: four quarter discs
    of radius R = corner_distance * half diagonal over Lx Ly (a square when ``plan`` is None); the
    chance that a first crack uniformly placed over the plate starts near a corner."""
    lx, ly = plan if plan is not None else (1.0, 1.0)
    radius = corner_distance * 0.5 * math.hypot(lx, ly)
    if radius > 0.5 * min(lx, ly):
        raise ValueError(f"corner_distance = {corner_distance}: the corner discs overlap on a {lx} x {ly} plan")
    return math.pi * radius**2 / (lx * ly)


def _plate_numbers(ds, s: dict, plan) -> dict | None:
    ok = ran(ds)
    dist = _corner_distance(ds, plan)
    if dist is None or not ok.any():
        return None
    started = ok & np.isfinite(dist)
    near = int((dist[started] < s["c5_corner_distance"]).sum())
    t, y, x = (float(np.nansum(flat(ds, f"net_n_{k}")[ok])) for k in ("T", "Y", "X"))
    return {"runs": int(ok.sum()), "started": int(started.sum()), "near": near, "T": t, "Y": y, "X": x,
            "dist": dist[started]}


def decide(rows, inp) -> dict:
    """The first crack near a corner more often than random initiation gives, and most degree-3
    junctions T-shaped (the crack network's junction types); the r = 0 control beside."""
    plate, control = inp.plate, (inp.controls or {}).get("fig10")
    if plate is None:
        return rows.no_data("C5", "no plate dataset")
    s = rows.s
    plan = plate_plan(plate)
    nums = _plate_numbers(plate, s, plan)
    if nums is None:
        return rows.no_data("C5", "first-crack positions or plate size missing")
    p0 = corner_area_share(s["c5_corner_distance"], plan)
    corner = binomial_test(nums["near"], nums["started"], p0)
    t, y = int(nums["T"]), int(nums["Y"])
    null = t_share_null((inp.t_nulls or {}).get("plate"), s["c5_t_share"])
    tee = share_test(t_shares(plate), null)
    power = detectable_difference(t_shares(plate), s["alpha"])
    shape = "plan from the run files" if plan is not None else "a square plan assumed"
    seen = binomial_detectable_share(nums["started"], p0, s["alpha"])
    reach = (f"with {nums['started']} runs the test needs {int(seen['k_needed'])} near a corner, and detects a true "
             f"share of {g(seen['share'])} with 80 % power" if np.isfinite(seen["k_needed"])
             else f"with {nums['started']} runs no count can reach p < {s['alpha']:g}")
    text = (f"first crack within {s['c5_corner_distance']:g} half diagonals of a corner in {nums['near']} of "
            f"{nums['started']} runs (corner area share {g(p0)}, {shape}; binomial p = {g(corner['p'], 2)}; "
            f"{reach}); "
            f"corner distance / half diagonal {ci_text(mean_confidence_interval(nums['dist']))}; crack-network "
            f"junctions over the runs: T {t}, Y {y}, X {int(nums['X'])}; T share of degree-3 junctions per plate "
            f"{ci_text(tee)}, one-sided t tests against the null {null_text(null)}, with its sampling error: p = "
            f"{g(tee['p'], 2)} above, {g(tee['p_less'], 2)} below; with {tee['n']} plates a difference of "
            f"{g(power)} in the mean share is detected with 80 % power")
    if control is not None:
        c = _plate_numbers(control, s, plan)
        if c is not None:
            ct = c["T"] / (c["T"] + c["Y"]) if c["T"] + c["Y"] > 0 else np.nan
            text += (f"; r = 0 control: first crack near a corner in {c['near']} of {c['started']} runs, T {int(c['T'])}, "
                     f"Y {int(c['Y'])}, X {int(c['X'])} (T share {g(ct)})")
    a = s["alpha"]
    v_corner = directional_verdict(corner["p"], corner["p_less"], a)
    v_tee = directional_verdict(tee["p"], tee["p_less"], a)  # None without degree-3 junctions
    holds = combined_verdict([v_corner, v_tee])
    part = deciding_part([
        {"verdict": v_corner, "effect": "share of first cracks near a corner", "estimate": corner["share"],
         "ci": (corner["ci_low"], corner["ci_high"]), "p": deciding_p(v_corner, corner["p"], corner["p_less"]),
         "n": nums["started"]},
        {"verdict": v_tee, "effect": "mean per-plate T share", "estimate": tee["mean"],
         "ci": (tee["ci_low"], tee["ci_high"]), "p": deciding_p(v_tee, tee["p"], tee["p_less"]), "n": tee["n"]}])
    if holds is None:
        if t + y == 0:
            why = "no degree-3 junctions to type"
        elif not np.isfinite(null["share"]):
            why = f"the T share's null could not be measured ({null.get('why', '')})"
        elif not np.isfinite(tee["p"]):
            why = f"the T-share test is undefined ({tee['n']} plates with junctions, or no spread)"
        else:
            why = "neither test the other way rejects"
        text = f"undecided: {why}; " + text
    row = rows.row("C5", holds, text, nums["runs"], test="exact binomial test (one-sided, both ways) of first "
                   "cracks near a corner against the corner area share; one-sided t tests over plates (both ways) "
                   "of the T share against the pipeline's random-branch null; the effect and p shown are those of "
                   "the test that decides",
                   null=f"initiation uniform over the plate (p0 = {g(p0)}); mean per-plate T share <= "
                        f"the null {null_text(null)}",
                   n=part["n"], effect=part["effect"], estimate=part["estimate"], ci=part["ci"], p=part["p"],
                   corner_share=corner["share"], p_corner=corner["p"], t_share=tee["mean"], p_t_share=tee["p"],
                   corner_area_share=p0, t_null=null["share"], t_null_low=null["ci_low"],
                   t_null_high=null["ci_high"])
    row["undecided"] = holds is None
    return row


def detectable_difference(values, alpha: float, power: float = 0.8) -> float:
    """The difference in the mean a one-sided one-sample t test over these runs detects with the
    given power: (t_{1-alpha} + t_{power}) s / sqrt(n), n - 1 degrees of freedom (NaN for n < 2)."""
    from scipy import stats

    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if v.size < 2:
        return float("nan")
    df = v.size - 1
    return float((stats.t.ppf(1 - alpha, df) + stats.t.ppf(power, df)) * v.std(ddof=1) / np.sqrt(v.size))


CLAIM = Claim("C5", "fig10", "claim", SETTINGS, statement, decide, registered="2026-12-25", rule_sha="0449547ae1eb")
