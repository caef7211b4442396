"""The stages of cracking over the drying, against the experiments of Tang et al. (2011).

Tang, Shi, Liu, Suo & Gao (2011, Applied Clay Science 52:69-77) dried thin clay layers and
found that "crack initiation and propagation generally took place in three stages and terminated
at the shrinkage limit", and that "the crack intersections reached a stable value first and were
followed by crack length" (abstract; config/experiments/published_trends.csv). Two rules test
these on the crack network measured at every frame of a run (dlsm.analysis.measure.crack_history):

* **Three stages** (claim C10). With s = CIF / CIF_final (CIF_final: the last frame), the stage
  bounds are the water contents w_lo and w_hi at which s first reaches ``fraction`` and
  ``1 - fraction`` (linear between frames); cracking starts at w_first (the first spring
  failure) and the drying ends at w_end (its final water content). The main stage (w_lo to w_hi) is faster than the initial one when
  ``initial_ratio = (1 - 2f) (w_first - w_lo) / (f (w_lo - w_hi)) > 1``, and faster than the final
  one when ``final_ratio = (1 - 2f) (w_hi - w_end) / (f (w_lo - w_hi)) > 1``. A CIF growing evenly
  in w gives 1 for both. A run whose CIF reaches ``1 - f`` only after the drying ended has no
  final stage in water content (final_ratio 0): its cracks grow after the shrinkage stopped.
* **Intersections before length** (claim C11). The drying-clock step at which the junction count
  first reaches ``level`` of its final value, against the step at which the network length does
  (linear between frames); both reaching it between the same two frames is a tie.

Both are sign tests over runs; with fewer runs than 0.5^n < alpha allows (5 at alpha = 0.05) the
verdict is undecided, not "does not hold".
"""
from __future__ import annotations

import numpy as np

from dlsm.analysis.measure.crack_history import TABLE_COLUMNS
from dlsm.analysis.study.statistics import binomial_test, combined_verdict, directional_verdict, mean_confidence_interval


def _first_crossing(x: np.ndarray, s: np.ndarray, level: float) -> float:
    """x (linear between frames) where s first reaches ``level``; NaN if it never does."""
    hit = np.flatnonzero(s >= level)
    if hit.size == 0:
        return np.nan
    k = int(hit[0])
    if k == 0 or s[k] == s[k - 1]:
        return float(x[k])
    a = (level - s[k - 1]) / (s[k] - s[k - 1])
    return float(x[k - 1] + a * (x[k] - x[k - 1]))


def stage_bounds(history: dict, metric: str = "cif", fraction: float = 0.1) -> dict:
    """Stage bounds and rate ratios of one run (module docstring).

    Parameters
    ----------
    history : dict
        dlsm.analysis.measure.crack_history.crack_history of the run.
    metric : str
        The followed metric (a key of the history).
    fraction : float
        The stage bounds' share of the final value, 0 < fraction < 0.5.

    Returns
    -------
    dict
        w_first, w_lo, w_hi, w_end, initial_ratio, final_ratio (NaN where the run has no crack),
        after_drying (the metric reaches 1 - fraction only after the drying ended).
    """
    if not 0 < fraction < 0.5:
        raise ValueError(f"stage_bounds: fraction = {fraction!r} is out of range: allowed 0 < fraction < 0.5")
    v = np.asarray(history[metric], float)
    w = np.asarray(history["w"], float)
    dry = np.asarray(history["in_drying"], bool)
    # the drying ends at its final water content, which the relaxation frames keep
    out = dict(w_first=float(history["w_first_crack"]), w_lo=np.nan, w_hi=np.nan, w_end=float(w.min()),
               initial_ratio=np.nan, final_ratio=np.nan, after_drying=False)
    final = v[-1]
    if not np.isfinite(final) or final <= 0:
        return out
    s = v / final
    # The metric is 0 up to the first spring failure: the rise starts there, not at the frame
    # before it (else the interpolated w_lo could lie before the first crack).
    w = w.copy()
    k0 = int(np.flatnonzero(s > 0)[0])
    if k0 > 0 and s[k0 - 1] == 0 and w[k0 - 1] > out["w_first"] >= w[k0]:
        w[k0 - 1] = out["w_first"]
    # w falls over the drying and stays at w_end in the relaxation: crossings read in -w increase.
    w_lo = -_first_crossing(-w, s, fraction)
    w_hi = -_first_crossing(-w, s, 1.0 - fraction)
    hi_frame = np.flatnonzero(s >= 1.0 - fraction)[0]
    after = not dry[hi_frame]
    main = w_lo - w_hi
    f = fraction
    # No main stage in water content (it lies wholly in the relaxation, or within one frame at
    # w_end): the rates are undefined and the run counts as showing neither stage.
    initial = (1 - 2 * f) * (out["w_first"] - w_lo) / (f * main) if main > 0 else np.nan
    final_r = 0.0 if after else ((1 - 2 * f) * (w_hi - out["w_end"]) / (f * main) if main > 0 else np.nan)
    out.update(w_lo=float(w_lo), w_hi=float(w_hi), initial_ratio=float(initial), final_ratio=float(final_r),
               after_drying=bool(after))
    return out


def stabilisation_steps(history: dict, steps_clock: np.ndarray, level: float = 0.9) -> dict:
    """Drying-clock step at which the junction count and the network length first reach ``level``
    of their final values (``junctions``, ``length``; NaN for a metric that stays 0), and the
    frame at which each does (``junctions_frame``, ``length_frame``; -1 for none)."""
    out = {}
    for key, metric in (("junctions", "n_junctions"), ("length", "total_length_m")):
        v = np.asarray(history[metric], float)
        hit = np.flatnonzero(v / v[-1] >= level) if v[-1] > 0 else np.zeros(0, int)
        out[key] = _first_crossing(np.asarray(steps_clock, float), v / v[-1], level) if hit.size else np.nan
        out[f"{key}_frame"] = int(hit[0]) if hit.size else -1
    return out


def stage_tests(runs: list[dict], alpha: float = 0.05) -> dict:
    """Sign tests over runs (independent seeds) of the three stages and of the order of
    stabilisation.

    Parameters
    ----------
    runs : list of dict
        Per run: stage_bounds' keys and ``junctions`` / ``length`` from stabilisation_steps.

    Returns
    -------
    dict
        ``initial``, ``final``: binomial_test of the runs whose ratio exceeds 1 against 0.5 (H0: the
        main stage is no faster than that stage); ``order``: binomial_test of the runs whose
        junctions stabilise before their length, ties (the same step) left out; ``ratios``: the
        mean and t interval of log10 of each ratio over the runs where it is finite and positive;
        ``n_after_drying``; ``holds_stages`` and ``holds_order`` (True when the sign test rejects its
        null, False when the test the other way rejects, None (undecided) otherwise or where there
        are fewer runs than a sign test needs to reach alpha: min_sign_runs; the stages need both
        ends: False when either is False, True when both are True).
    """
    cracked = [r for r in runs if np.isfinite(r.get("w_lo", np.nan))]
    res = {}
    for key in ("initial", "final"):
        k = sum(1 for r in cracked if r[f"{key}_ratio"] > 1)  # NaN and 0 count as not faster
        res[key] = binomial_test(k, len(cracked), 0.5)
        # ... but only a measured ratio counts against the claim (a run without that stage says nothing)
        finite = [r[f"{key}_ratio"] for r in cracked if np.isfinite(r[f"{key}_ratio"])]
        if finite:
            res[key]["p_less"] = binomial_test(sum(1 for v in finite if v > 1), len(finite), 0.5)["p_less"]
        logs = np.log10([r[f"{key}_ratio"] for r in cracked if np.isfinite(r[f"{key}_ratio"]) and r[f"{key}_ratio"] > 0])
        res[f"{key}_log10_ratio"] = mean_confidence_interval(np.asarray(logs, float))
    pairs = [r for r in runs if np.isfinite(r.get("junctions", np.nan)) and np.isfinite(r.get("length", np.nan))]
    # Both reaching the level between the same two frames is a tie: the frames cannot order them.
    untied = [r for r in pairs if r["junctions_frame"] != r["length_frame"]]
    res["order"] = binomial_test(sum(1 for r in untied if r["junctions"] < r["length"]), len(untied), 0.5)
    res["n_pairs"], res["n_ties"] = len(pairs), len(pairs) - len(untied)
    res["n_runs"], res["n_cracked"] = len(runs), len(cracked)
    res["n_after_drying"] = sum(1 for r in cracked if r["after_drying"])
    res["holds_initial"], res["holds_final"] = (_sign_verdict(res[k], alpha) for k in ("initial", "final"))
    res["holds_stages"] = combined_verdict([res["holds_initial"], res["holds_final"]])
    res["holds_order"] = _sign_verdict(res["order"], alpha)
    return res


def min_sign_runs(alpha: float) -> int:
    """The fewest runs with which a one-sided sign test can reach p < alpha (0.5^n < alpha)."""
    return int(np.floor(np.log(alpha) / np.log(0.5))) + 1


def _sign_verdict(test: dict, alpha: float):
    """directional_verdict of a sign test (binomial_test against 0.5); None (undecided) where its
    n runs could not reach alpha whatever the data."""
    if test["n"] < min_sign_runs(alpha):
        return None
    return directional_verdict(test["p"], test["p_less"], alpha)


def read_histories(table) -> dict:
    """Seed -> (history dict, clock steps) from the drying-stages table (a pandas DataFrame)."""
    out = {}
    for seed, g in table.sort_values(["seed", "frame"]).groupby("seed"):
        h = {k: g[k].to_numpy() for k in TABLE_COLUMNS if k not in ("seed", "frame", "w_first_crack")}
        h["in_drying"] = h["in_drying"].astype(bool)
        h["w_first_crack"] = float(g["w_first_crack"].iloc[0])
        out[int(seed)] = (h, g["clock_step"].to_numpy())
    return out


def per_run(histories: dict, metric: str = "cif", fraction: float = 0.1, level: float = 0.9) -> list[dict]:
    """stage_bounds and stabilisation_steps of every run of read_histories, with its seed."""
    return [{"seed": seed, **stage_bounds(h, metric, fraction), **stabilisation_steps(h, clock, level)}
            for seed, (h, clock) in sorted(histories.items())]
