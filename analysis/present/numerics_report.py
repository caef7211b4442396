"""Report sections on the numerics: defaults chosen from the speed-against-error front, the
quasi-static question, the cost exponent, and the simplifications (issue 4).

The numbers (the table's rows, the front's choice, the cost exponent) come from the study layer
(dlsm.analysis.study.speed_error, .cost_scaling); this module only words and tabulates them.
"""
from __future__ import annotations

import csv
import io
import math
from pathlib import Path

from dlsm.analysis.present.report import markdown_table
from dlsm.analysis.study.cost_scaling import cost_exponent
from dlsm.analysis.study.speed_error import (
    ABSOLUTE,
    METRICS,
    PROBES,
    PURPOSES,
    TOLERANCE,
    choose_settings,
    meets,
    read_table,
    row_at,
    setting_work,
)


def _fmt(x, pct=False) -> str:
    if x is None or not math.isfinite(x):
        return "n/a"
    return f"{100 * x:.1f} %" if pct else f"{x:.3g}"


def defaults_section(table_path, defaults: dict, tolerance: dict | None = None, note: str = "",
                     knobs=None) -> list[str]:
    """Per knob (all in the table, or `knobs`): the config default, the front's choice (cheapest
    setting within `tolerance`), the default's errors and cost, and whether the two agree."""
    rows = read_table(table_path)
    if knobs is not None:
        rows = [r for r in rows if r["knob"] in knobs]
    defaults = {k: None if v is None else float(v) for k, v in defaults.items()}
    tolerance = TOLERANCE if tolerance is None else tolerance
    choice = choose_settings(rows, tolerance)
    tol = ", ".join(f"{PROBES.get(k, METRICS.get(k, k))} <= {v:g}" for k, v in tolerance.items())
    out = [f"{note}Tolerances (relative for the damage fragment count and density (graph_n_cracks, "
           "graph_crack_density_per_m: broken-bond clusters, the statistics the defaults were chosen on) and "
           f"strain; absolute for the first-crack w and position, a fraction of the half-length): {tol}; a "
           "statistic counts as met when its error is within 2 seed standard errors of the reference. "
           "The front's choice is the setting with the least work (particle-steps) that meets them.", ""]
    body = []
    for knob in sorted({r["knob"] for r in rows}):
        d = defaults.get(knob)
        c = choice.get(knob, {})
        errs = []
        if d is not None:
            for m in ("net_n_segments", "net_density_per_m", "graph_n_cracks", "graph_crack_density_per_m",
                      "first_crack_w",
                      "first_crack_offset_from_middle", "free_shrinkage_error", "wave_speed_error"):
                r = row_at(rows, knob, float(d), m)
                if r is not None:
                    errs.append(f"{PROBES.get(m, METRICS.get(m, m))} {_fmt(r['error'], pct=m not in ABSOLUTE)}")
        at_d = row_at(rows, knob, float(d)) if d is not None else None
        wall_d = at_d["wall_time_s"] if at_d else math.nan
        agree = c.get("value") is not None and d is not None and math.isclose(float(d), c["value"], rel_tol=1e-9)
        body.append([knob, "n/a" if d is None else f"{float(d):g}",
                     "none" if c.get("value") is None else f"{c['value']:g}",
                     _fmt(wall_d), "; ".join(errs) or "not measured at the default",
                     "yes" if agree else ("n/a" if not errs else _why_not(knob, defaults, choice, rows, tolerance))])
    out += markdown_table(["knob", "config default", "front's choice", "default: s per run", "default: errors",
                   "default = choice"], body)
    return out


def _why_not(knob, defaults, choice, rows, tolerance) -> str:
    hold = defaults.get("solver.hold_periods") or 0.0
    h = choice.get("solver.hold_periods", {}).get("value")
    if knob == "solver.tau_periods" and hold > 0 and h is not None and math.isclose(hold, h, rel_tol=1e-9):
        return "no: a short drying with the hold stands in for slow drying (next section)"
    d = float(defaults[knob])
    mine = [r for r in rows if r["knob"] == knob and r["metric"] in tolerance
            and math.isclose(r["value"], d, rel_tol=1e-9)]
    if mine and all(meets(r, tolerance) for r in mine):
        return "within tolerance; the choice needs less work"
    return "no: outside tolerance"


def quasi_static_section(table_path, tau_knob="solver.tau_periods", hold_knob="solver.hold_periods") -> list[str]:
    """How long tau must be, and whether the drying hold gets there faster (numbers from the table)."""
    rows = read_table(table_path)
    stats = ("graph_crack_density_per_m", "graph_n_cracks")

    def series(knob, values, stats=stats):
        parts = []
        for v in values:
            rs = [row_at(rows, knob, v, m) for m in stats]
            if any(rs):
                wall = next(r for r in rs if r)["wall_time_s"]
                parts.append(f"{v:g}: {' / '.join(_fmt(r['error'], True) if r else 'n/a' for r in rs)} ({wall:.1f} s)")
        return ", ".join(parts)

    lines = []
    tau = sorted({r["value"] for r in rows if r["knob"] == tau_knob})
    if tau:
        ref = [row_at(rows, tau_knob, tau[-1], m) for m in stats]
        lines.append("Damage density / damage fragment count (graph_crack_density_per_m / graph_n_cracks, "
                     "on which the tolerances are stated) against the slowest drying (tau = " + f"{tau[-1]:g} T1), "
                     "by tau in T1: " + series(tau_knob, tau) +
                     (f"; the reference's seed standard errors are "
                      f"{' / '.join(_fmt(r['reference_sem'], True) if r else 'n/a' for r in ref)}."
                      if any(ref) else "."))
        net = ("net_density_per_m", "net_n_segments")
        if any(row_at(rows, tau_knob, tau[-1], m) for m in net):
            lines[-1] += (" The crack network's density / crack segments (net_density_per_m / net_n_segments, "
                          "reported beside them, not decided on): " + series(tau_knob, tau, net) + ".")
    hold = sorted({r["value"] for r in rows if r["knob"] == hold_knob})
    if hold:
        lines.append("Holding the drying after each spring failure (hold in T1, same reference): " +
                     series(hold_knob, hold) + ".")
    # Crack statistics: does the hold reach them with less work than slow drying?
    c2 = choose_settings(rows, PURPOSES["crack"])
    t2, h2 = c2.get(tau_knob, {}), c2.get(hold_knob, {})
    if t2.get("value") is not None:
        lines.append(f"For the crack statistics, plain drying meets the tolerances from tau = {t2['value']:g} T1 "
                     f"({_work(rows, tau_knob, t2['value'])}).")
    if t2.get("value") is not None and h2.get("value") is not None:
        wt, wh = setting_work(rows, tau_knob, t2["value"]), setting_work(rows, hold_knob, h2["value"])
        wins = wh < wt and h2["value"] > 0
        lines.append(f"The short drying with a hold of {h2['value']:g} T1 meets them with "
                     f"{_work(rows, hold_knob, h2['value'])}: "
                     + (f"{wt / wh:.1f} x less work, so the hold wins and the crack studies use it."
                        if wins else "no less work, so the crack studies dry plainly."))
    elif hold:
        lines.append("No hold setting meets the crack-statistics tolerances: the crack studies dry plainly.")
    # The drying curve (no cracks: the hold never acts) needs the drying itself to be slow.
    c3 = choose_settings(rows, PURPOSES["drying curve"])
    t3 = c3.get(tau_knob, {})
    if t3.get("value") is not None:
        fs = row_at(rows, tau_knob, t3["value"], "free_shrinkage_error")
        lines.append(f"The drying curve (free shrinkage lagging eps_s(t) by at most "
                     f"{_fmt(PURPOSES['drying curve'].get('free_shrinkage_error'), True)}) needs tau = {t3['value']:g} T1"
                     + (f" (lag {_fmt(fs['error'], True)})" if fs else "") + "; a hold cannot shorten it, as "
                     "a drying without cracks never holds.")
    return [" ".join(lines)] if lines else []


def _work(rows, knob, value) -> str:
    r = row_at(rows, knob, value)
    if r is None:
        return "n/a"
    ps = r.get("particle_steps", math.nan)
    return (f"{ps:.3g} particle-steps, " if math.isfinite(ps) else "") + f"{r['wall_time_s']:.1f} s per run"


def cost_section(datasets: dict) -> list[str]:
    rows = []
    for name, ds in datasets.items():
        if "n_particles" not in ds or "wall_time_s" not in ds:
            continue
        e = cost_exponent(ds)
        if math.isfinite(e["per_run"]) and e["n_max"] > 1.5 * e["n_min"]:
            rows.append([name, f"{e['n_min']:.0f} - {e['n_max']:.0f}", _fmt(e["per_step"]), _fmt(e["per_run"])])
    if not rows:
        return []
    return (["Least-squares slopes of log(wall time) against log(N) over all runs of each study in which N "
             "varies: per step (the engine's own scaling) and per run (with tau fixed in T1 the step count also "
             "grows, as dt ~ d)."] + [""]
            + markdown_table(["study", "N (particles)", "exponent per step", "exponent per run"], rows))


def simplifications_section(table_path) -> list[str]:
    rows = list(csv.DictReader(io.StringIO(Path(table_path).read_text())))
    if not rows:
        return []
    head = [k for k in rows[0] if k]
    return markdown_table(head, [[(_fmt(float(r[k])) if _is_number(r[k]) else r[k]) for k in head] for r in rows])


def _is_number(s) -> bool:
    try:
        float(s)
        return True
    except (TypeError, ValueError):
        return False


def speed_error_caption(table_path, defaults: dict) -> str:
    """What the figure shows and, per knob, the default's cost and errors."""
    rows = list(csv.DictReader(io.StringIO(Path(table_path).read_text())))
    parts = []
    for knob in sorted({r["knob"] for r in rows}):
        default = defaults.get(knob)
        default = None if default is None else float(default)
        at = [r for r in rows if r["knob"] == knob and default is not None
              and math.isclose(float(r["value"]), float(default))]
        if not at:
            continue
        ref = at[0]["reference"]
        errs = ", ".join(f"{r['metric']} {float(r['error']):.3g}" for r in at)
        parts.append(f"{knob} = {float(default):g} ({float(at[0]['wall_time_s']):.1f} s per run; "
                     f"against {ref}): {errs}")
    return ("Wall time against error, one point per setting: crack statistics against each knob's reference "
            "(relative; first-crack w and position absolute), accuracy probes against analytic values. "
            + "; ".join(parts) + ".")
