"""The report's section on drying as a process: for each ingredient (paper mode, the moisture
field alone, the air-entry distribution alone, both, both with the softening law, the retention
curve's suction with the distribution, and the full model) the avalanche
share and the crack counts, mean with bootstrap interval and n, against the goal the config fixes."""
from __future__ import annotations

import math

import numpy as np

from dlsm.analysis.present.numerics_report import markdown_table
from dlsm.analysis.study.statistics import bootstrap_mean_interval

#: What each variant of the block's `variants:` runs, in words.
VARIANT_TEXT = {
    "paper": "paper mode (uniform drying, two-valued air entry)",
    "paper_r0": "paper mode at r = 0 (the control: one air-entry value)",
    "field": "moisture field alone (two-valued air entry)",
    "distribution": "air-entry distribution alone (uniform drying; correlated over 10 mm)",
    "distribution_white": "air-entry distribution alone, white noise at the bond scale (the control of its correlation)",
    "both": "field and distribution",
    "both_softening": "field, distribution and the softening law",
    "suction": "retention curve: suction and air entry from one curve (uniform drying)",
    "full": "full model: field, retention curve (suction and distribution) and the softening law",
}


def _interval(values) -> str:
    mean, lo, hi = bootstrap_mean_interval(values)
    if not math.isfinite(mean):
        return "n/a"
    return f"{mean:.3g}" + (f" [{lo:.3g}, {hi:.3g}]" if math.isfinite(lo) else "")


#: A series whose mean cell area exceeds this share of its plate holds too few cells for an
#: exponent of the cell area (fixed with the section, 2026-12-24: a quarter, four cells or fewer).
CELLS_TOO_FEW = 0.25


def _goal_text(values, goal: float) -> str:
    """'meets the goal: ...' or 'misses the goal: ...' for the runs' avalanche shares, with the
    mean's interval and whether that interval holds the goal (the goal is on the mean, as fixed in
    the config; the interval says how firmly)."""
    mean, lo, hi = bootstrap_mean_interval(values)
    text = f"{'meets' if mean < goal else 'misses'} the goal: mean avalanche share {_interval(values)} against {goal:g}"
    if mean >= goal:
        text += f", short of it by {mean - goal:.3g}"
    if math.isfinite(lo) and lo < goal < hi:
        text += " (its 95 % interval holds the goal: these runs cannot tell the two apart)"
    return text


def _distance_to_nearest(lo: float, hi: float, references) -> str:
    """How far an interval [lo, hi] that holds none of ``references`` ends from the nearest one."""
    gap, ref = min((r - hi if r > hi else lo - r, r) for r in references)
    return f"ends {gap:.3g} {'below' if ref > hi else 'above'} the nearest published exponent ({ref:.3g})"


def _field_of(scene: dict) -> dict | None:
    """The scene's drying.field section, or None (uniform drying)."""
    return ((scene or {}).get("drying") or {}).get("field") or None


def fourier_range(ds, scene: dict) -> str:
    """Fo = D T / h^2 (dlsm.drying_field.fourier_number) over a study's points: a table study's
    thickness and duration are coordinates of its dataset; '-' without a field."""
    fld = _field_of(scene)
    if not fld or not fld.get("diffusivity"):
        return "-"
    h = np.atleast_1d(ds["thickness"].values if ds is not None and "thickness" in ds.coords
                      else scene["geometry"]["thickness"]).astype(float)
    t = np.atleast_1d(ds["duration"].values if ds is not None and "duration" in ds.coords
                      else fld["duration"]).astype(float)
    fo = float(fld["diffusivity"]) * t / h**2
    return f"{fo.min():.3g}" if np.ptp(fo) == 0 else f"{fo.min():.3g}-{fo.max():.3g}"


def thickness_lines(variants: dict, datasets: dict, scenes: dict, settings: dict | None = None) -> list[str]:
    """The thickness exponent b of the mean cell area (A ~ h^b) per ingredient's thickness series
    and C9's verdict on it (the registered rule, as the claims decide the paper-mode series),
    against the published exponents, with the series' avalanche share and Fourier numbers, and
    how its base transfers shear. ``settings``: the workflow config's claims settings."""
    from dlsm.analysis.study.claims import CLAIMS, ClaimInputs, evaluate, verdict_text
    from dlsm.analysis.study.thickness import REFERENCE_EXPONENTS, series_points

    c9 = next(c for c in CLAIMS if c.id == "C9")
    rows, bases, few, short, flat = [], set(), [], [], []
    for label, study in variants.items():
        if datasets.get(study) is None or study not in scenes:
            continue
        spacing = float(scenes[study]["geometry"]["spacing"])
        points = tuple((h, ds, spacing, None) for h, ds in series_points(datasets[study], scenes[study]))
        row = evaluate(ClaimInputs(thickness_series=points), settings, claims=[c9])[0]
        b, lo, hi = (float(row.get(k, np.nan)) for k in ("estimate", "ci_low", "ci_high"))
        inside = [name.split(" (")[0] for name, v in REFERENCE_EXPONENTS.items()
                  if np.isfinite(lo) and lo <= v <= hi]
        share = (np.asarray(datasets[study]["avalanche_share"].values, float).ravel()
                 if "avalanche_share" in datasets[study] else [])
        if np.isfinite(lo) and not inside:
            short.append(f"{VARIANT_TEXT.get(label, label)} ({study}): b's interval [{lo:.3g}, {hi:.3g}] "
                         + _distance_to_nearest(lo, hi, REFERENCE_EXPONENTS.values()))
        if inside and lo <= 0.0 <= hi:  # the goal met by an interval too wide to tell h^b from no trend
            flat.append(f"{VARIANT_TEXT.get(label, label)} ({study}): b = {b:.3g} [{lo:.3g}, {hi:.3g}]")
        rows.append([VARIANT_TEXT.get(label, label), study, str(row.get("n", "")),
                     "n/a" if not np.isfinite(b) else f"{b:.3g} [{lo:.3g}, {hi:.3g}]",
                     ", ".join(inside) or "none", verdict_text(row), _interval(share),
                     fourier_range(datasets[study], scenes[study])])
        g = scenes[study].get("geometry") or {}
        if g.get("length") and g.get("width") and "net_mean_cell_area_m2" in datasets[study]:
            cell = float(np.nanmax(np.asarray(datasets[study]["net_mean_cell_area_m2"].values, float)))
            if cell > CELLS_TOO_FEW * float(g["length"]) * float(g["width"]):
                few.append(f"{study} (mean cell area up to {cell / (float(g['length']) * float(g['width'])):.0%} "
                           f"of the {float(g['length']) * 1e3:g} x {float(g['width']) * 1e3:g} mm plate)")
        base = ((scenes[study].get("restraint") or {}).get("base") or {})
        if base.get("stiffness") is not None:
            bases.add((float(base["stiffness"]), float(base.get("strength", np.nan))))
    if not rows:
        return []
    lines = (["", "Thickness series (3D plates, the mean cell area against the thickness h, A ~ h^b fitted and "
              "decided as claim C9 is: a slope per seed, 95 % t interval over seeds, its registered rule with the "
              "plate's largest exponent; published: b = 4/3, Ma, Lowensohn and Burton 2019, "
              "and b = 2 for a spacing proportional to h, Groisman and Kaplan 1994; b = 1 for an area "
              "proportional to h), with each series' avalanche share over all its runs (mean [95 % bootstrap "
              "interval]) and its Fourier numbers Fo = D T / h^2 (Fo >> 1: the water content is nearly uniform "
              "through the depth by the end of the drying):", ""]
             + markdown_table(["ingredients", "study", "n seeds", "b [95 % CI]",
                               "reference exponents inside the interval", "C9", "avalanche share", "Fo"], rows))
    if short:
        lines += ["", "The second goal, a thickness exponent whose 95 % interval holds a published one (1, 4/3 or 2), "
                  "is missed by:"]
        lines += [f"- {text}." for text in short]
    if flat:
        lines += ["", "Holding a published exponent, but with an interval that holds b = 0 too (no dependence on "
                  "the thickness), so these runs cannot tell a published exponent from none: "
                  + "; ".join(flat) + "."]
    if few:
        lines += ["", "Cells as large as the plate: " + "; ".join(few) + ". A plate that holds about one cell bounds "
                  "the cell area by its own size, so that series' exponent measures the plate, not the layer; "
                  "telling 1, 4/3 and 2 apart needs a plate several cells across at every thickness."]
    for stiffness, strength in sorted(bases):
        lines += ["", f"The base transfers shear through springs of {stiffness:.3g} Pa/m per unit plan area "
                  f"(strength {strength:.3g} Pa), the same at every thickness: not a shear-lag length that grows "
                  "with the thickness as in Groisman and Kaplan (1994)."]
    return lines


def unrun_series_lines(variants: dict, series: dict, datasets: dict) -> list[str]:
    """The ingredients whose C9 (the thickness exponent) the report cannot give because no 3D
    thickness series of them is run, with what one series of the config costs (the summed
    simulation time of a series that ran)."""
    missing = [VARIANT_TEXT.get(label, label) for label in variants if label not in series]
    if not missing:
        return []
    cost = [float(np.nansum(datasets[s]["wall_time_s"].values)) for s in series.values()
            if datasets.get(s) is not None and "wall_time_s" in datasets[s]]
    return ["", "C9 is not decided for " + "; ".join(missing) + ": no 3D thickness series of them is run"
            + (f" (one series took {max(cost):,.0f} core-seconds of simulation here)" if cost else "") + "."]


def field_lines(variants: dict, datasets: dict, scenes: dict) -> list[str]:
    """The Fourier number and the diffusion length of each 2D variant with a field, against the
    plate's size: whether the field can make gradients in plan at all."""
    rows = []
    for label, study in variants.items():
        scene = scenes.get(study) or {}
        fld = _field_of(scene)
        if not fld or not fld.get("diffusivity") or study not in datasets:
            continue
        g = scene["geometry"]
        reach = np.sqrt(float(fld["diffusivity"]) * float(fld["duration"]))
        rows.append([VARIANT_TEXT.get(label, label), study, f"{float(fld['diffusivity']):.3g}",
                     f"{float(fld['duration']):.3g}", fourier_range(datasets[study], scene),
                     f"{reach * 1e3:.3g}", f"{float(g['length']) * 1e3:g} x {float(g['width']) * 1e3:g}"])
    if not rows:
        return []
    return (["", "The moisture field of the 2D variants: diffusivity D, drying time T, Fo = D T / h^2 through "
             "the depth, and the diffusion length sqrt(D T) against the plate; a 2D plan view spreads the "
             "evaporation over its area, so it dries uniformly in plan except near open crack faces, whose "
             "water the field draws over about that length:", ""]
            + markdown_table(["ingredients", "study", "D [m^2/s]", "T [s]", "Fo", "sqrt(D T) [mm]", "plate [mm]"],
                             rows))


def claim_verdicts(datasets: dict, tables: dict, variants: dict, settings: dict | None = None,
                   c14_bounds: dict | None = None) -> list[str]:
    """C10 (stages, from each study's stages table) and C14 (sequential division) decided on each
    ingredient's study with the registered rules and the workflow config's claims ``settings``,
    one line each; C14 against ``c14_bounds`` (claims.c14_sequential_division.bounds_from_row of
    the claims table's C14: the bounds measured on the stages study's lattice; None or {}: the
    exact bounds, which each line then names)."""
    import pandas as pd

    from dlsm.analysis.study.claims import CLAIMS, ClaimInputs, evaluate, verdict_text

    by_id = {c.id: c for c in CLAIMS}
    lines = []
    for label, study in variants.items():
        if study not in datasets:
            continue
        table = pd.read_csv(tables[study]) if study in tables else None
        rows = evaluate(ClaimInputs(stages=datasets[study], stages_table=table, t_nulls=c14_bounds or {}), settings,
                        claims=[by_id["C10"], by_id["C14"]])
        for r in rows:  # the claims table's wording: "no data" where nothing was decided
            verdict, measured = verdict_text(r), r["measured"]
            said = measured if verdict == "no data" and measured.startswith(verdict) else f"{verdict}. {measured}"
            lines.append(f"- {VARIANT_TEXT.get(label, label)} ({study}), {r['claim']}: {said}")
    if not lines:
        return []
    bounds = (" C14's bounds are those the claims table measured on the stages study's lattice (its mean crack "
              "segment and width) for every ingredient." if c14_bounds else "")
    return ["", "Claims C10 (three stages of cracking) and C14 (sequential division) decided on each "
            f"ingredient's runs with their registered rules.{bounds}", ""] + lines


def drying_process_lines(block: dict, datasets: dict, scenes: dict | None = None, tables: dict | None = None,
                         claim_settings: dict | None = None, c14_bounds: dict | None = None) -> list[str]:
    """Lines of Markdown: the table of variants and the goal's verdict. ``block``: the config's
    ``drying_process:`` (variants {label: study}, metrics, goal, and optionally thickness {label:
    thickness-series study}); ``datasets``: {study: Dataset}; ``scenes``: {study: scene};
    ``claim_settings``: the workflow config's ``claims:`` (C9, C10 and C14 are decided with them);
    ``c14_bounds``: C14's measured bounds (claim_verdicts)."""
    metrics = list(block["metrics"])
    rows, shares = [], {}  # label -> the runs' avalanche shares
    for label, study in block["variants"].items():
        ds = datasets.get(study)
        if ds is None:
            continue
        values = {m: np.asarray(ds[m].values, float).ravel() for m in metrics if m in ds}
        # n: the runs with every metric of the row (a run without one is left out of its interval)
        n = int(np.all([np.isfinite(v) for v in values.values()], axis=0).sum()) if values else 0
        rows.append([VARIANT_TEXT.get(label, label), study, str(n)] + [_interval(values.get(m, [])) for m in metrics])
        if "avalanche_share" in values:
            shares[label] = values["avalanche_share"]
    if not rows:
        return ["The drying-process studies are not part of this configuration."]
    goal = float(block["goal"])
    lines = [f"Each row is one study on the same plate and seeds; values are means over seeds with a 95 % "
             f"percentile-bootstrap interval of the mean (n seeds). The avalanche share is the largest share of a "
             f"run's spring failures at one value of the drying clock (one cascade; `avalanche_share_window`: within "
             f"1 % of the drying). The goal, fixed in the config before these runs: an avalanche share below {goal:g} "
             "with the full model.", ""]
    lines += markdown_table(["ingredients", "study", "n"] + [f"`{m}`" for m in metrics], rows)
    lines += field_lines(block["variants"], datasets, scenes or {})
    lines += claim_verdicts(datasets, tables or {}, block["variants"], claim_settings, c14_bounds)
    lines += thickness_lines(block.get("thickness") or {}, datasets, scenes or {}, claim_settings)
    lines += unrun_series_lines(block["variants"], block.get("thickness") or {}, datasets)
    full = next((k for k in ("full", "both_softening", "both") if k in shares), None)
    if full is not None:
        lines += ["", f"The full model ({VARIANT_TEXT[full]}) {_goal_text(shares[full], goal)}."]
        for label in ("field", "distribution", "distribution_white", "suction", "both", "both_softening"):
            if label in shares and "paper" in shares:
                mean, paper = float(np.nanmean(shares[label])), float(np.nanmean(shares["paper"]))
                lines.append(f"- {VARIANT_TEXT[label]}: {mean:.3g} against paper mode's {paper:.3g} ({mean - paper:+.3g}).")
    for label, study in (block.get("thickness") or {}).items():
        ds = datasets.get(study)
        if label != "paper" and ds is not None and "avalanche_share" in ds:
            values = np.asarray(ds["avalanche_share"].values, float).ravel()
            lines.append(f"- In the 3D thickness series, {VARIANT_TEXT.get(label, label)} ({study}) "
                         f"{_goal_text(values, goal)}.")
    return lines
