"""The paper's claims C1-C7 (DESIGN.md section 7), the model's own C8 (mesh objectivity) and C9 (the thickness
scaling against drying experiments), each
decided by a stated rule on the data.

Every claim gives one row: ``claim`` (id), ``kind`` ("claim"; "consistency check" for a check the
model passes by construction; "not testable here" for a claim this model cannot test, with the
reason), ``statement`` (the claim and its decision rule), ``figure``, ``holds`` (True / False, None
when undecided or not testable), ``test`` and ``null`` (the test and its null hypothesis), ``n``
(the sample the test used, in its own unit: runs, seeds, junctions), ``effect`` (what the estimate
measures), ``estimate`` with ``ci_low`` / ``ci_high`` (95 %), ``p_value``, ``measured`` (the numbers
as one readable line), ``n_runs`` and the numbers the decision used.

The metrics and thresholds of the rules are :data:`DEFAULTS`, overridden by the workflow config's
``claims:`` section, fixed before the data were seen. Crack counts, lengths and densities are the
crack network's (``net_*``: dlsm.analysis.crack_network, cracks from openings at a physical pixel
size); the broken springs (``graph_n_broken_bonds``) are damage and decide only C1, C2 and which
runs ran.

Sweeps that reuse the seeds at every level (the random-ratio bar: the same packing and the same
random draws at each r) are tested per seed: Page's trend test with seeds as blocks (C3), one mean
per seed (C4), never as if every run were independent.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import xarray as xr

from dlsm.analysis.measure.crack_history import HISTORY_METRICS
from dlsm.analysis.study.aggregate import study_param_dim
from dlsm.analysis.study.thickness import REFERENCE_EXPONENTS, area_exponent
from dlsm.analysis.study.statistics import (binomial_test, combined_verdict, equivalence_verdict,
                                            mean_confidence_interval,
                                            one_sample_greater, paired_trend_test, trend_test)
from dlsm.atomic import atomic_write
from dlsm.dataset import load_run
from dlsm.errors import SceneError, suggestion

#: The decision rules' metrics and thresholds (the workflow config's ``claims:`` overrides them).
DEFAULTS = {
    "alpha": 0.05,                      # significance level of every test
    "c1_max_strain_error": 0.005,       # max |strain_length - eps_s| over the drying of a free run
    "c2_control_ratio": 0.10,           # the r > 0 level each r = 0 control is set beside
    "c3_count": "net_n_segments",       # crack count: segments between nodes (CIAS)
    "c3_length": "net_total_length_m",  # its ratio to the count is the mean crack-segment length
    "c4_min_offset": 0.1,               # first crack offset from the middle (0 middle, 1 end) to exceed
    "c5_corner_distance": 0.25,         # "near a corner": distance / half the diagonal below this
    "c5_t_share": 0.5,                  # share of degree-3 junctions that are T to exceed
    "c6_density": "net_density_per_m",  # crack length per unit area
    "c6_count": "net_n_segments",
    "c9_area": "net_mean_cell_area_m2",  # cell size of the thickness series
    "c9_exponent": 4.0 / 3.0,           # published exponent of cell area against thickness (Ma et al. 2019)
    "c9_margin": 0.5,                   # the exponent's interval must lie within +-margin of it to hold
    "c10_metric": "cif",                # the crack history metric whose stages C10 reads (Tang et al. 2011)
    "c10_fraction": 0.1,                # stage bounds: the metric at 10 % and 90 % of its final value
    "c11_level": 0.9,                   # "stable": the junction count or length at 90 % of its final value
    "c12_t_share": 0.5,                 # per-run share of degree-3 junctions that are T, to exceed (Goehring et al. 2010)
}
_METRIC_SETTINGS = ("c3_count", "c3_length", "c6_density", "c6_count", "c9_area", "c10_metric")
#: Allowed range of each numeric setting (open interval).
_RANGES = {"alpha": (0.0, 1.0), "c1_max_strain_error": (0.0, math.inf), "c2_control_ratio": (0.0, 1.0),
           "c4_min_offset": (0.0, 1.0), "c5_corner_distance": (0.0, 1.0 / math.sqrt(2.0)),
           "c5_t_share": (0.0, 1.0), "c9_exponent": (0.0, 10.0), "c9_margin": (0.0, 10.0),
           "c10_fraction": (0.0, 0.5), "c11_level": (0.0, 1.0), "c12_t_share": (0.0, 1.0)}

KINDS = ("claim", "consistency check", "not testable here")
CSV_COLUMNS = ("claim", "kind", "holds", "figure", "test", "null", "n", "effect", "estimate", "ci_low", "ci_high",
               "p_value", "measured")

#: Why C1 and C7 cannot fail, and why C6 cannot be tested with the paper's failure rule.
WHY = {
    "C1": "a free body under a uniform eigenstrain carries no stress, so it can neither misfit nor crack unless "
          "the integrator or the drying law is wrong",
    "C6": "with the paper's brittle rule a spring breaks at a fixed strain and dissipates an energy that scales "
          "with d, so the spacing is the lattice resolution and a trend with d measures mesh dependence, not "
          "the physics of pore size (docs/claims.md); the report's section 'Particle size: resolution or "
          "physics?' runs Fig 11 again in the fracture-energy law with the heterogeneity length swept instead",
    "C7": "a weak bond's air-entry stress kappa sigma_s* equals the tensile strength by the calibration, so its "
          "water bond fails before its spring by construction",
    "C13": "the paper gives no crack counts, only its figures (Figs 5, 9 and 10), and no count read off those "
           "figures or Peron et al.'s is on record here (config/experiments/README.md)",
}


#: How each claim was decided in the reproduction before the crack-network metrics and the
#: referee's statistics, so that the report can say why a verdict changed.
EARLIER_RULES = {
    "C1": "the same rule (a consistency check, not labelled so)",
    "C2": "the bar's r = 0 runs only; no plate control was run",
    "C3": "damage fragments (graph_n_cracks: every cluster of broken bonds) and their mean length, Spearman "
          "trends over all runs with r > 0 as if independent (the seeds repeat across r)",
    "C4": "the lower 95 % bound of the mean offset over all runs with a crack, the four r levels pooled as if "
          "independent",
    "C5": "at least 75 % of the plates' first cracks within 0.25 half diagonals of a corner, and the mean "
          "smallest junction angle of the old raster skeleton within 80-100 degrees (angles read one pixel "
          "3 d along a zigzag skeleton)",
    "C6": "Spearman trend of the damage-fragment density (graph_crack_density_per_m) with d, decided as a claim",
    "C7": "the same rule (a consistency check, not labelled so)",
    "C8": "not tested (no convergence study, no fracture-energy law)",
    "C9": "not tested (one plate thickness)",
    **{c: "not tested (no comparison with drying experiments)" for c in ("C10", "C11", "C12", "C13")},
}


#: The verdicts the earlier rules gave on the earlier full reproduction (its paper/claims.csv).
EARLIER_VERDICTS = {"C1": "holds", "C2": "holds", "C3": "holds", "C4": "holds", "C5": "does not hold",
                    "C6": "holds", "C7": "holds", "C8": "not tested", "C9": "not tested", "C10": "not tested",
                    "C11": "not tested", "C12": "not tested", "C13": "not tested"}


def verdict_change(row: dict) -> str:
    """Why a claim's verdict differs from :data:`EARLIER_VERDICTS` ('' when it does not), from the
    row's own numbers."""
    now = verdict_text(row)
    if now == EARLIER_VERDICTS.get(row["claim"], now):
        return ""
    reasons = {
        "C2": lambda r: (f"the plates' r = 0 controls, which the earlier rule did not run, crack: "
                         f"{r.get('n_control_runs_cracked', 0)} of {r['n']} r = 0 runs break springs"),
        "C6": lambda r: ("not decided any more: with the brittle rule the spacing is the lattice resolution, "
                         "so the trend measures the mesh (C8 tests the fracture-energy law instead)"),
        "C8": lambda r: "a new claim (the convergence study)",
        "C9": lambda r: "a new claim (the thickness series against experiments)",
        **{c: (lambda r: "a new claim (against drying experiments)") for c in ("C10", "C11", "C12", "C13")},
    }
    why = reasons.get(row["claim"], lambda r: "the rule changed (see the earlier rule)")(row)
    return f"{EARLIER_VERDICTS.get(row['claim'])} -> {now}: {why}"


def check_claim_settings(settings: dict) -> dict:
    """The claim settings with the defaults filled in; unknown keys and values out of range are
    refused (SceneError naming the key, its value and what is allowed)."""
    for key in settings:
        if key not in DEFAULTS:
            raise SceneError(f"workflow config claims: unknown key {key!r}{suggestion(key, DEFAULTS)}; "
                             f"known: {', '.join(DEFAULTS)}")
    out = {**DEFAULTS, **settings}
    for key, value in out.items():
        if key in _METRIC_SETTINGS:
            if not isinstance(value, str) or not value:
                raise SceneError(f"workflow config claims: {key} = {value!r} is invalid: allowed a metric name")
            if key == "c10_metric" and value not in HISTORY_METRICS:
                raise SceneError(f"workflow config claims: c10_metric = {value!r} is invalid: allowed one of "
                                 f"{', '.join(HISTORY_METRICS)} (the crack history's metrics)")
            continue
        lo, hi = _RANGES[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not lo < value < hi:
            raise SceneError(f"workflow config claims: {key} = {value!r} is out of range: allowed {lo:g} < {key} "
                             f"< {hi:g}")
    return out


def statements(s: dict) -> dict:
    """Claim id -> (figure, statement with its rule) for the settings ``s``."""
    a = s["alpha"]
    return {
        "C1": ("fig03", "Free drying follows the calibrated strain curve and never cracks. Rule: in every free run "
               f"max |strain_length - eps_s| < {s['c1_max_strain_error']:g} and no spring breaks."),
        "C2": ("fig09", "A homogeneous soil (random ratio r = 0) does not crack. Rule: in every crack scene (the "
               "bar, each 2D plate spacing, the 3D plate) every r = 0 run has no broken spring "
               "(graph_n_broken_bonds == 0); one cracking run refutes it."),
        "C3": ("fig09", "More heterogeneity gives more, smaller cracks. Rule: over the bar runs with r > 0, paired "
               f"by seed, Page's trend test finds {s['c3_count']} rising with r and the mean crack-segment length "
               f"({s['c3_length']} / {s['c3_count']}) falling with r, each with p < {a:g}."),
        "C4": ("fig09", "The first crack of the bar is not at its middle. Rule: the first crack's offset from the "
               "middle (0 = middle, 1 = an end), averaged per seed over r > 0, has a mean above "
               f"{s['c4_min_offset']:g} (one-sided t test, p < {a:g})."),
        "C5": ("fig10", "Plate cracks start near a corner and meet at about right angles. Rule: the first crack "
               f"lies within {s['c5_corner_distance']:g} half diagonals of a corner more often than random "
               "initiation over the plate gives (exact binomial test against the corner area share), and more "
               f"than {s['c5_t_share']:.0%} of the degree-3 junctions of the crack network are T junctions "
               f"(exact binomial test), each with p < {a:g}."),
        "C6": ("fig11", f"Smaller particles crack more. Rule (reported, not decided: {WHY['C6']}): Spearman "
               f"rho({s['c6_density']}, spacing) < 0 with p < {a:g} over independent runs."),
        "C7": ("", "No spring breaks before air entry at that bond. Rule: frac_spring_after_water == 1 and "
               "n_spring_failures_intact_water == 0 in every run (with spring failures) of every dataset."),
        "C8": ("convergence", c8_statement(None)),
        "C10": ("experiments", "Cracking proceeds in three stages over a drying, as in thin clay layers (Tang et al. "
                "2011): a slow initiation, a fast main stage and a steady end. Rule: per run of the stages study, "
                f"the main stage of {s['c10_metric']} (from {s['c10_fraction']:g} to {1 - s['c10_fraction']:g} of "
                "its final value) is faster in water content than its initial stage (from the first spring "
                "failure) and than its final stage (to the end of the drying); a run that reaches "
                f"{1 - s['c10_fraction']:g} only after the drying ended has no final stage. Over the runs, more "
                f"than half show each (exact sign tests, one-sided, each p < {a:g})."),
        "C11": ("experiments", "The crack intersections become stable before the crack length does (Tang et al. "
                f"2011). Rule: per run, the junction count reaches {s['c11_level']:g} of its final value at an "
                "earlier step of the drying clock than the network length; over the runs with a difference, more "
                f"than half do (exact sign test, one-sided, p < {a:g})."),
        "C12": ("experiments", "The cracks of a first drying meet at about right angles, in T junctions (Goehring "
                "et al. 2010: dominated by 90-degree joints). Rule: over the runs of the stages study, the mean "
                f"per-run share of T junctions among the degree-3 junctions exceeds {s['c12_t_share']:g} "
                f"(one-sided t test, p < {a:g}); the regular and irregular packings of the junction control "
                "study are set beside (the triangular lattice's own angles are 60 and 120 degrees)."),
        "C13": ("", "The model gives the crack counts of the Peron et al. (2009) bar and plates that the paper "
                f"reports. Not testable here: {WHY['C13']}."),
        "C9": ("experiments", "The cells of a drying layer grow with its thickness as measured in drying experiments: "
               f"mean cell area ~ h^b with b = {s['c9_exponent']:.3g} (Ma, Lowensohn & Burton 2019; a spacing "
               "proportional to the thickness would give b = 2). Rule: over the plates of the thickness series, "
               f"the least-squares slope of ln({s['c9_area']}) on ln(h) over the runs has a {1 - a:.0%} "
               f"interval within +-{s['c9_margin']:g} of {s['c9_exponent']:.3g} (holds), wholly outside that band "
               "(does not hold), or neither (undecided). With two thicknesses the slope is the log-ratio of the "
               "geometric mean areas over the log-ratio of the thicknesses."),
    }


def c8_statement(tolerance) -> str:
    """C8's statement with its tolerance (the workflow config's ``convergence.tolerance``)."""
    tol = "the configured tolerance" if tolerance is None else f"{100 * tolerance:g} %"
    return ("The crack statistics converge as the lattice is refined (mesh objectivity: a property this model's "
            "fracture-energy law must have, not a claim of the paper). Rule: in every scene of the convergence "
            "study, the 95 % interval of the relative change of every metric in the fracture-energy law between "
            f"the two finest spacings lies within +-{tol} (undecided when an interval straddles it); paper mode "
            "is reported beside.")


def _g(x, digits: int = 3) -> str:
    """A number for the measured text: 3 significant digits, 'n/a' for NaN."""
    x = float(x)
    return "n/a" if not np.isfinite(x) else f"{x:.{digits}g}"


def _ci_text(st: dict) -> str:
    return f"mean {_g(st['mean'])} (95 % CI {_g(st['ci_low'])} to {_g(st['ci_high'])}, n = {int(st['n'])})"


def _effect_text(effect: str, estimate, ci) -> str:
    """'<effect>: <estimate> [<ci low>, <ci high>]' (the interval left out when there is none)."""
    if not effect:
        return ""
    interval = f" [{_g(ci[0])}, {_g(ci[1])}]" if np.isfinite(ci[0]) and np.isfinite(ci[1]) else ""
    return f"{effect}: {_g(estimate)}{interval}"


class _Rows:
    """Builds the rows of one evaluation (the statements depend on the settings)."""

    def __init__(self, settings: dict):
        self.s = settings
        self.statements = statements(settings)

    def row(self, claim: str, holds, measured: str, n_runs: int, *, kind: str = "claim", test: str = "",
            null: str = "", n=None, effect: str = "", estimate=np.nan, ci=(np.nan, np.nan), p=np.nan,
            **numbers) -> dict:
        figure, statement = self.statements[claim]
        clean = {k: (v if isinstance(v, (int, np.integer)) else float(v)) for k, v in numbers.items()}
        return {"claim": claim, "kind": kind, "statement": statement, "figure": figure,
                "holds": None if holds is None else bool(holds), "test": test, "null": null,
                "n": int(n_runs if n is None else n), "effect": effect, "estimate": float(estimate),
                "ci_low": float(ci[0]), "ci_high": float(ci[1]), "p_value": float(p),
                "effect_text": _effect_text(effect, estimate, ci), "p_text": _g(p, 2) if np.isfinite(p) else "",
                "measured": measured,
                "n_runs": int(n_runs), **clean}

    def no_data(self, claim: str, why: str, kind: str = "claim") -> dict:
        return self.row(claim, None, f"no data: {why}", 0, kind=kind)


def _order(ds: xr.Dataset) -> tuple[str, str]:
    return study_param_dim(ds), "seed"


def _flat(ds: xr.Dataset, var: str) -> np.ndarray:
    """A variable of every run, flattened in (<param>, seed) order (NaN where absent)."""
    if var not in ds:
        return np.full(ds.sizes[study_param_dim(ds)] * ds.sizes["seed"], np.nan)
    return np.asarray(ds[var].transpose(*_order(ds)).values, dtype=np.float64).ravel()


def _grid(ds: xr.Dataset, var: str) -> np.ndarray:
    """A variable as (<param>, seed) (NaN where absent)."""
    return _flat(ds, var).reshape(ds.sizes[study_param_dim(ds)], ds.sizes["seed"])


def _param_values(ds: xr.Dataset) -> np.ndarray:
    return np.asarray(ds[study_param_dim(ds)].values, dtype=np.float64)


def _param_flat(ds: xr.Dataset) -> np.ndarray:
    """The swept parameter's value of every run, in the order of :func:`_flat`."""
    dim = study_param_dim(ds)
    grid = np.broadcast_to(_param_values(ds)[:, None], (ds.sizes[dim], ds.sizes["seed"]))
    return grid.ravel()


def _flat_paths(ds: xr.Dataset) -> list[str]:
    """run_path of every run, in the order of :func:`_flat` ('' where none)."""
    if "run_path" not in ds:
        return []
    return list(np.asarray(ds.run_path.transpose(*_order(ds)).values).ravel().astype(str))


def _ran(ds: xr.Dataset) -> np.ndarray:
    """Mask of the (param, seed) cells that hold a run."""
    return np.isfinite(_flat(ds, "graph_n_broken_bonds"))


def _free_run_checks(free_runs) -> tuple[np.ndarray, np.ndarray, list]:
    """max |strain_length - eps_s| and broken springs of each free run, and final eps_v (3D)."""
    err, broken, eps_v = [], [], []
    for src in free_runs:
        ds = load_run(src)
        diff = np.abs(ds.strain_length.values - ds.eps_s.values)
        diff = diff[np.isfinite(diff)]
        err.append(diff.max() if diff.size else np.nan)
        broken.append(float(ds.bond_broken.values.sum()))
        if int(ds.attrs["dim"]) == 3:
            e = [float(ds[f"strain_{k}"].values[-1]) for k in ("length", "width", "height")]
            eps_v.append((1 - (1 - e[0]) * (1 - e[1]) * (1 - e[2]), float(ds.attrs["scene.drying.eps_v_final"])))
    return np.array(err), np.array(broken), eps_v


def claim_c1(rows: _Rows, free: xr.Dataset | None, free_runs=()) -> dict:
    """C1 (a consistency check) from the free runs' time series (or the free dataset's
    ``shrinkage_error_max``)."""
    kind = "consistency check"
    runs = list(free_runs)
    if not runs and free is not None:
        runs = [p for p in _flat_paths(free) if p and Path(p).is_file()]
    if runs:
        err, broken, eps_v = _free_run_checks(runs)
    elif free is not None and "shrinkage_error_max" in free:
        ok = _ran(free)
        err, broken, eps_v = _flat(free, "shrinkage_error_max")[ok], _flat(free, "graph_n_broken_bonds")[ok], []
    else:
        return rows.no_data("C1", "no free-drying runs", kind)
    if err.size == 0 or not np.isfinite(err).all():
        return rows.row("C1", None, f"no data: strain time series missing in {int(np.sum(~np.isfinite(err)))} runs",
                        err.size, kind=kind)
    limit = rows.s["c1_max_strain_error"]
    holds = bool((err < limit).all() and (broken == 0).all())
    text = (f"consistency check ({WHY['C1']}); max |strain_length - eps_s| per run: largest {_g(err.max())}, "
            f"mean {_g(err.mean())}; broken springs: {int(broken.sum())} in total, runs with any: "
            f"{int((broken > 0).sum())} of {err.size}")
    if eps_v:
        ev = np.array(eps_v)
        text += f"; final eps_v {_ci_text(mean_confidence_interval(ev[:, 0]))} vs calibrated {_g(ev[0, 1])}"
    return rows.row("C1", holds, text, err.size, kind=kind, test=f"every run: max strain error < {limit:g}, "
                    "no broken spring", null="none (a rule on every run)", effect="largest max strain error",
                    estimate=err.max(), strain_error_max=float(err.max()), n_broken_total=int(broken.sum()))


def _control_scenes(bar, plate, sizes, controls: dict, ratio: float,
                    extra=()) -> list[tuple[str, np.ndarray, dict]]:
    """(scene name, broken springs of its r = 0 runs, {metric: (r = 0 values, r = ratio values)}) of
    every crack scene with a control: the bar's r = 0 point, the plate's and each plate spacing's
    control study, and ``extra`` (name, study dataset, control dataset) scenes."""
    out = []
    compare = ("net_n_segments", "net_density_per_m")

    def pair(ds0, mask0, ds1, mask1):
        return {m: (_flat(ds0, m)[mask0], _flat(ds1, m)[mask1]) for m in compare}

    if bar is not None:
        r, ok = _param_flat(bar), _ran(bar)
        if (ok & (r == 0)).any():
            out.append(("bar", _flat(bar, "graph_n_broken_bonds")[ok & (r == 0)],
                        pair(bar, ok & (r == 0), bar, ok & np.isclose(r, ratio))))
    def plate_scene(name, study, ctrl):
        c_ok = _ran(ctrl)
        return (name, _flat(ctrl, "graph_n_broken_bonds")[c_ok],
                pair(ctrl, c_ok, study, _ran(study)) if study is not None else {})

    if controls.get("fig10") is not None:
        out.append(plate_scene("3D plate", plate, controls["fig10"]))
    ctrl = controls.get("fig11")
    if ctrl is not None:
        d0, ok0 = _param_flat(ctrl), _ran(ctrl)
        d1 = _param_flat(sizes) if sizes is not None else None
        for d in np.unique(d0[ok0]):
            m0 = ok0 & (d0 == d)
            cmp = pair(ctrl, m0, sizes, _ran(sizes) & np.isclose(d1, d)) if sizes is not None else {}
            out.append((f"2D plate d = {d * 1e3:g} mm", _flat(ctrl, "graph_n_broken_bonds")[m0], cmp))
    out += [plate_scene(name, study, ctrl) for name, study, ctrl in extra]
    return out


def claim_c2(rows: _Rows, bar: xr.Dataset | None, plate=None, sizes=None, controls: dict | None = None,
             extra=()) -> dict:
    """C2 per crack scene: no r = 0 run breaks a spring; each control is set beside its r > 0 runs."""
    ratio = rows.s["c2_control_ratio"]
    scenes = _control_scenes(bar, plate, sizes, controls or {}, ratio, extra)
    if not scenes:
        return rows.no_data("C2", "no run at random ratio 0")
    parts, total, cracked, worst = [], 0, 0, 0.0
    scenes = [sc for sc in scenes if sc[1].size]  # a control study none of whose runs ran says nothing
    if not scenes:
        return rows.no_data("C2", "no r = 0 run finished")
    for name, nb0, cmp in scenes:
        total += nb0.size
        cracked += int((nb0 > 0).sum())
        worst = max(worst, float(nb0.max()) if nb0.size else 0.0)
        text = (f"{name}: r = 0 runs with a broken spring {int((nb0 > 0).sum())} of {nb0.size}, broken springs "
                f"per run {_ci_text(mean_confidence_interval(nb0))}")
        seg0, seg1 = (v[np.isfinite(v)] for v in cmp.get("net_n_segments", (np.zeros(0), np.zeros(0))))
        if seg1.size:
            text += (f"; crack segments at r = 0 {_g(seg0.mean()) if seg0.size else 'n/a'} against "
                     f"{_g(seg1.mean())} at r = {ratio * 100:g} % (means, n = {seg0.size} and {seg1.size})")
        parts.append(text)
    holds = cracked == 0
    return rows.row("C2", holds, "; ".join(parts), total, test="every r = 0 run of every scene: no broken spring",
                    null="none (a rule on every run; one cracking run refutes)",
                    effect="share of r = 0 runs with a broken spring", estimate=cracked / total,
                    n_broken_max=worst, n_control_runs_cracked=cracked, n_scenes=len(scenes))


def _per_param_text(ds: xr.Dataset, var: str, scale: float, unit: str) -> str:
    dim = study_param_dim(ds)
    da = ds[var].transpose(dim, "seed")
    st = mean_confidence_interval(da.values, axis=1)
    parts = [f"{_g(p * scale)} {unit}: {_g(m)} [{_g(lo)}, {_g(hi)}]"
             for p, m, lo, hi in zip(da[dim].values, st["mean"], st["ci_low"], st["ci_high"])]
    return "; ".join(parts)


def claim_c3(rows: _Rows, bar: xr.Dataset | None) -> dict:
    """C3: Page's trend tests, seeds as blocks, of crack count (up) and mean crack-segment length
    (down) over the random ratios r > 0."""
    if bar is None:
        return rows.no_data("C3", "no bar dataset")
    s = rows.s
    count_var, length_var = s["c3_count"], s["c3_length"]
    if count_var not in bar:
        return rows.no_data("C3", f"the bar dataset has no {count_var}")
    r = _param_values(bar)
    levels = np.flatnonzero(r > 0)
    count = _grid(bar, count_var)[levels].T  # (seed, r > 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        size = np.where(count > 0, _grid(bar, length_var)[levels].T / np.where(count > 0, count, 1.0), np.nan)
    more = paired_trend_test(count, increasing=True)
    smaller = paired_trend_test(size, increasing=False)
    n_runs = int(np.isfinite(count).sum())
    if not np.isfinite(more["p"]):
        return rows.row("C3", None, f"no data: trend undefined ({more['n_blocks']} complete seeds over "
                        f"{more['n_levels']} levels r > 0, or a constant {count_var})", n_runs)
    a = s["alpha"]
    if more["p"] >= a:
        holds = False
    else:  # undecided when the size trend is undefined (no seed with a segment at every level)
        holds = bool(smaller["p"] < a) if np.isfinite(smaller["p"]) else None
    text = (f"{count_var} vs r: Page L = {_g(more['page_l'])}, p = {_g(more['p'], 2)} (n = {more['n_blocks']} seeds "
            f"x {more['n_levels']} levels), per-seed Spearman rho mean {_g(more['rho_mean'])} (95 % CI "
            f"{_g(more['rho_ci_low'])} to {_g(more['rho_ci_high'])}); mean crack-segment length ({length_var} / "
            f"{count_var}) vs r: p(falling) = {_g(smaller['p'], 2)} (n = {smaller['n_blocks']} seeds), rho mean "
            f"{_g(smaller['rho_mean'])} (95 % CI {_g(smaller['rho_ci_low'])} to {_g(smaller['rho_ci_high'])}); "
            f"mean {count_var} per run (95 % CI) by r: {_per_param_text(bar, count_var, 100, '%')}")
    row = rows.row("C3", holds, text, n_runs, test="Page's L trend test, seeds as blocks, levels r > 0 "
                    "(count rising; mean segment length falling)", null="no trend with r within seeds",
                    n=more["n_blocks"], effect=f"per-seed Spearman rho of {count_var} with r",
                    estimate=more["rho_mean"], ci=(more["rho_ci_low"], more["rho_ci_high"]),
                    p=max(more["p"], smaller["p"]) if np.isfinite(smaller["p"]) else more["p"],
                    p_cracks=more["p"], p_crack_length=smaller["p"], rho_cracks=more["rho_mean"],
                    rho_crack_length=smaller["rho_mean"])
    row["undecided"] = holds is None
    return row


def claim_c4(rows: _Rows, bar: xr.Dataset | None) -> dict:
    """C4: offset of the bar's first crack from its middle, one mean per seed over r > 0."""
    if bar is None:
        return rows.no_data("C4", "no bar dataset")
    r = _param_values(bar)
    off = _grid(bar, "first_crack_offset_from_middle")[r > 0]  # (r > 0, seed)
    n_runs = int(np.isfinite(off).sum())
    with np.errstate(invalid="ignore"):
        per_seed = np.array([np.nanmean(c) if np.isfinite(c).any() else np.nan for c in off.T])
    limit = rows.s["c4_min_offset"]
    st = one_sample_greater(per_seed, limit)
    if st["n"] < 2:
        return rows.row("C4", None, f"no data: {st['n']} seeds with a crack (need 2)", n_runs)
    p = st["p"]
    text = (f"first_crack_offset_from_middle per seed (mean over r > 0): mean {_g(st['mean'])} (95 % CI "
            f"{_g(st['ci_low'])} to {_g(st['ci_high'])}, n = {st['n']} seeds, {n_runs} runs), one-sided t test "
            f"against {limit:g}: p = {_g(p, 2)}; runs range {_g(np.nanmin(off))} to {_g(np.nanmax(off))}")
    return rows.row("C4", None if not np.isfinite(p) else bool(p < rows.s["alpha"]), text, n_runs,
                    test=f"one-sided one-sample t test of the per-seed mean offset against {limit:g}",
                    null=f"mean offset <= {limit:g} (the first crack at or near the middle)", n=st["n"],
                    effect="mean first-crack offset from the middle", estimate=st["mean"],
                    ci=(st["ci_low"], st["ci_high"]), p=p, offset_mean=st["mean"], offset_ci_low=st["ci_low"],
                    offset_ci_high=st["ci_high"])


def _plate_plan(plate: xr.Dataset) -> tuple[float, float] | None:
    """Plan size (length, width) of the plate runs from the first run file, None without one."""
    for p in _flat_paths(plate):
        if p and Path(p).is_file():
            attrs = load_run(p).attrs
            return float(attrs["domain_length"]), float(attrs["domain_width"])
    return None


def _corner_distance(plate: xr.Dataset, plan) -> np.ndarray | None:
    """First crack to the nearest plan corner / half the diagonal, per run (NaN: no crack)."""
    if "first_crack_corner_distance" in plate:
        return _flat(plate, "first_crack_corner_distance")
    if plan is None:
        return None
    lx, ly = plan
    x, y = _flat(plate, "first_crack_x_m"), _flat(plate, "first_crack_y_m")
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


def _plate_numbers(ds: xr.Dataset, s: dict, plan) -> dict | None:
    ok = _ran(ds)
    dist = _corner_distance(ds, plan)
    if dist is None or not ok.any():
        return None
    started = ok & np.isfinite(dist)
    near = int((dist[started] < s["c5_corner_distance"]).sum())
    t, y, x = (float(np.nansum(_flat(ds, f"net_n_{k}")[ok])) for k in ("T", "Y", "X"))
    return {"runs": int(ok.sum()), "started": int(started.sum()), "near": near, "T": t, "Y": y, "X": x,
            "dist": dist[started]}


def claim_c5(rows: _Rows, plate: xr.Dataset | None, control: xr.Dataset | None = None) -> dict:
    """C5: the first crack near a corner more often than random initiation gives, and most
    degree-3 junctions T-shaped (the crack network's junction types)."""
    if plate is None:
        return rows.no_data("C5", "no plate dataset")
    s = rows.s
    plan = _plate_plan(plate)
    nums = _plate_numbers(plate, s, plan)
    if nums is None:
        return rows.no_data("C5", "first-crack positions or plate size missing")
    p0 = corner_area_share(s["c5_corner_distance"], plan)
    corner = binomial_test(nums["near"], nums["started"], p0)
    t, y = int(nums["T"]), int(nums["Y"])
    tee = binomial_test(t, t + y, s["c5_t_share"])
    shape = "plan from the run files" if plan is not None else "a square plan assumed"
    text = (f"first crack within {s['c5_corner_distance']:g} half diagonals of a corner in {nums['near']} of "
            f"{nums['started']} runs (corner area share {_g(p0)}, {shape}; binomial p = {_g(corner['p'], 2)}); "
            f"corner distance / half diagonal {_ci_text(mean_confidence_interval(nums['dist']))}; crack-network "
            f"junctions over the runs: T {t}, Y {y}, X {int(nums['X'])}; T share of degree-3 junctions "
            f"{_g(tee['share'])} (95 % CI {_g(tee['ci_low'])} to {_g(tee['ci_high'])}, n = {t + y} junctions, "
            f"binomial p against {s['c5_t_share']:g} = {_g(tee['p'], 2)}; junctions of one plate are not "
            "independent)")
    if control is not None:
        c = _plate_numbers(control, s, plan)
        if c is not None:
            ct = c["T"] / (c["T"] + c["Y"]) if c["T"] + c["Y"] > 0 else np.nan
            text += (f"; r = 0 control: first crack near a corner in {c['near']} of {c['started']} runs, T {int(c['T'])}, "
                     f"Y {int(c['Y'])}, X {int(c['X'])} (T share {_g(ct)})")
    if t + y == 0:  # no junction to type: undecided, unless the corner test has already failed
        failed = bool(np.isfinite(corner["p"]) and corner["p"] >= s["alpha"])
        return rows.row("C5", False if failed else None, "no degree-3 junctions; " + text, nums["runs"],
                        corner_share=corner["share"], p_corner=corner["p"])
    a = s["alpha"]
    holds = bool(corner["p"] < a and tee["p"] < a) if np.isfinite(corner["p"]) else None
    return rows.row("C5", holds, text, nums["runs"], test="exact binomial tests (one-sided): first cracks near a "
                    "corner against the corner area share; T junctions against c5_t_share",
                    null=f"initiation uniform over the plate (p0 = {_g(p0)}); T share <= {s['c5_t_share']:g}",
                    n=nums["started"], effect="share of first cracks near a corner", estimate=corner["share"],
                    ci=(corner["ci_low"], corner["ci_high"]), p=max(corner["p"], tee["p"]),
                    corner_share=corner["share"], p_corner=corner["p"], t_share=tee["share"], p_t_share=tee["p"],
                    corner_area_share=p0)


def claim_c6(rows: _Rows, sizes: xr.Dataset | None) -> dict:
    """C6 (not testable here, WHY['C6']): the trend of crack density with particle spacing, reported."""
    kind = "not testable here"
    if sizes is None:
        return rows.no_data("C6", "no particle-size dataset", kind)
    s = rows.s
    density, count = s["c6_density"], s["c6_count"]
    d, ok = _param_flat(sizes), _ran(sizes)
    dens = trend_test(d[ok], _flat(sizes, density)[ok])
    cracks = trend_test(d[ok], _flat(sizes, count)[ok])
    if not np.isfinite(dens["spearman_rho"]):
        return rows.row("C6", None, f"no data: trend undefined (n = {dens['n']} runs, or a constant {density})",
                        dens["n"], kind=kind)
    trend = bool(dens["spearman_rho"] < 0 and dens["spearman_p"] < s["alpha"])
    text = (f"not testable here ({WHY['C6']}); the trend is {'present' if trend else 'absent'}: {density} vs "
            f"spacing: Spearman rho = {_g(dens['spearman_rho'])} (p = {_g(dens['spearman_p'], 2)}); {count} vs "
            f"spacing: rho = {_g(cracks['spearman_rho'])} (p = {_g(cracks['spearman_p'], 2)}); n = {dens['n']} runs; "
            f"mean {density} (1/m, 95 % CI) by d: {_per_param_text(sizes, density, 1e3, 'mm')}; mean {count} by d: "
            f"{_per_param_text(sizes, count, 1e3, 'mm')}")
    return rows.row("C6", None, text, dens["n"], kind=kind, test="Spearman rank correlation over independent runs",
                    null="no monotonic relation of crack density with spacing",
                    effect=f"Spearman rho of {density} with spacing", estimate=dens["spearman_rho"],
                    p=dens["spearman_p"], trend_present=int(trend), rho_density=dens["spearman_rho"],
                    p_density=dens["spearman_p"], rho_cracks=cracks["spearman_rho"], p_cracks=cracks["spearman_p"])


def claim_c7(rows: _Rows, datasets) -> dict:
    """C7 (a consistency check, WHY['C7']) over every run of every dataset: no spring failure with
    its water bond still intact."""
    kind = "consistency check"
    frac, intact, n_fail, n_runs = [], [], 0, 0
    for ds in datasets:
        ok = _ran(ds)
        n_runs += int(ok.sum())
        f, i = _flat(ds, "frac_spring_after_water")[ok], _flat(ds, "n_spring_failures_intact_water")[ok]
        tested = np.isfinite(f)
        frac.append(f[tested])
        intact.append(i[tested])
        sp = _flat(ds, "n_spring_failures")[ok]
        n_fail += int(sp[np.isfinite(sp) & (sp > 0)].sum())
    frac = np.concatenate(frac) if frac else np.zeros(0)
    intact = np.concatenate(intact) if intact else np.zeros(0)
    if frac.size == 0:
        return rows.row("C7", None, f"no data: no spring failed in the {n_runs} runs given", n_runs, kind=kind)
    bad = (frac < 1) | (intact > 0)
    text = (f"consistency check ({WHY['C7']}); {frac.size} of {n_runs} runs have spring failures ({n_fail} in "
            f"total); runs with a spring broken while its water bond was intact: {int(bad.sum())}; smallest "
            f"frac_spring_after_water {_g(frac.min())}; springs broken with intact water bond: "
            f"{int(intact[intact > 0].sum())}")
    return rows.row("C7", bool(not bad.any()), text, n_runs, kind=kind, test="every run with spring failures: "
                    "each spring after its water bond", null="none (a rule on every run)", n=frac.size,
                    effect="runs violating the order", estimate=int(bad.sum()), frac_min=float(frac.min()),
                    n_runs_violating=int(bad.sum()))


def claim_c8(rows: _Rows, convergence: dict | None, tolerance: float | None) -> dict:
    """C8 from :func:`dlsm.analysis.study.convergence.convergence`: in the fracture-energy law, the
    change of every metric between the two finest spacings, with its 95 % interval, within
    ``tolerance`` (an equivalence test: holds when every interval lies within +-tolerance, does not
    hold when one lies wholly outside, undecided otherwise: more seeds needed)."""
    if not convergence or tolerance is None:
        row = rows.no_data("C8", "no convergence study")
        row["statement"] = c8_statement(tolerance)
        return row
    parts, changes, verdicts = [], [], []
    for scene, laws in convergence.items():
        law, paper = laws.get("law", {}), laws.get("paper", {})
        items = []
        for m, r in law.items():
            c, lo, hi = r["change_signed"], r["change_ci_low"], r["change_ci_high"]
            p = paper.get(m, {}).get("change_finest", np.nan)
            d = r["spacing"]
            fine = f"{_g(r['mean'][0])} [{_g(r['ci_low'][0])}, {_g(r['ci_high'][0])}]"
            verdict = {True: "within", False: "outside", None: "undecided"}[r["within"]]
            items.append(f"{m} {100 * c:+.3g} % (95 % CI {_g(100 * lo)} to {_g(100 * hi)} %: {verdict}; paper mode "
                         f"{_g(100 * p)} %; at d = {d[0] * 1e3:g} mm {fine})")
            changes.append(c)
            verdicts.append(r["within"])
        n_seeds = int(min((int(r["n"].min()) for r in law.values()), default=0))
        parts.append(f"{scene} (n = {n_seeds} seeds per spacing): change between the two finest spacings: "
                     + "; ".join(items))
    finite = [abs(c) for c in changes if np.isfinite(c)]
    worst = max(finite) if finite else np.nan
    holds = combined_verdict(verdicts)
    text = "; ".join(parts)
    if holds is None and verdicts:
        text = "undecided: some intervals are wider than the tolerance (more seeds needed); " + text
    row = rows.row("C8", holds, text, len(verdicts),
                   test="equivalence: the 95 % Welch interval of each metric's relative change between the two "
                   "finest spacings against +-tolerance", null="the change exceeds the tolerance",
                   n=len(verdicts), effect="largest relative change", estimate=worst, change_max=worst,
                   n_outside=int(sum(v is False for v in verdicts)),
                   n_undecided=int(sum(v is None for v in verdicts)))
    row["statement"] = c8_statement(tolerance)
    row["undecided"] = holds is None and bool(verdicts)
    return row


def claim_c9(rows: _Rows, series) -> dict:
    """C9 from :func:`dlsm.analysis.study.thickness.area_exponent` over ``series``, a list of
    (thickness [m], study dataset, spacing [m]) of the same plate: an equivalence test of the
    exponent against the published one."""
    s = rows.s
    if len(series) < 2:
        return rows.no_data("C9", "fewer than two plate thicknesses")
    fit = area_exponent({h: _flat(ds, s["c9_area"])[_ran(ds)] for h, ds, _ in series}, s["alpha"])
    b, lo, hi, ref, margin = fit["exponent"], fit["ci_low"], fit["ci_high"], s["c9_exponent"], s["c9_margin"]
    if not np.isfinite(b):
        return rows.no_data("C9", "too few runs with a cell")
    holds = equivalence_verdict(lo - ref, hi - ref, margin)
    per = "; ".join(f"h = {h * 1e3:g} mm (d = {d * 1e3:g} mm, {int(round(h / d))} layers): n = {fit['by_thickness'][h][0]} "
                    f"runs, mean cell area {_g(fit['by_thickness'][h][1] * 1e6)} mm^2"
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


def evaluate_claims(free: xr.Dataset | None, bar: xr.Dataset | None, plate: xr.Dataset | None,
                    sizes: xr.Dataset | None, free_runs=(), all_datasets=(), controls: dict | None = None,
                    settings: dict | None = None, convergence: dict | None = None,
                    convergence_tolerance: float | None = None, thickness_series=(),
                    scene_controls=()) -> list[dict]:
    """Decide claims C1-C9 from the study datasets.

    Parameters
    ----------
    free, bar, plate, sizes : xarray.Dataset or None
        Study datasets of the free bar (Fig 3), the constrained bar swept in random_ratio (Fig 9),
        the plate (Fig 10) and the plate swept in spacing (Fig 11); None when missing.
    free_runs : sequence of path or Dataset
        Free-drying run files for C1 (default: the free dataset's ``run_path``).
    all_datasets : sequence of xarray.Dataset
        Further datasets checked for C7 (with the four above).
    controls : dict, optional
        ``{"fig10": dataset, "fig11": dataset}``: the r = 0 control studies of the plates (C2, and
        beside C5).
    settings : dict, optional
        Overrides of :data:`DEFAULTS` (the workflow config's ``claims:``).
    convergence : dict, optional
        :func:`dlsm.analysis.study.convergence.convergence` of the convergence study (C8), with
        ``convergence_tolerance`` (the workflow config's ``convergence.tolerance``).
    thickness_series : sequence, optional
        (thickness [m], study dataset, spacing [m], control dataset or None) of the plates of the
        workflow config's ``thickness_series`` (C9; a control not already in ``controls`` joins C2).
    scene_controls : sequence, optional
        (scene name, study dataset, control dataset) of further crack scenes whose r = 0 control
        joins C2 (the workflow config's ``scene_controls``).

    Returns
    -------
    list of dict
        One row per claim, C1 to C9 (module docstring; rules in each ``statement``).
    """
    rows = _Rows(check_claim_settings(settings or {}))
    controls = {k: v for k, v in (controls or {}).items() if v is not None}
    named = [ds for ds in (free, bar, plate, sizes, *controls.values()) if ds is not None]
    c7_sets = list({id(ds): ds for ds in [*named, *all_datasets]}.values())
    series = [t for t in thickness_series if t[1] is not None]
    known = {id(ds) for ds in controls.values()}
    extra = [(f"3D plate h = {h * 1e3:g} mm, d = {d * 1e3:g} mm", ds, ctrl) for h, ds, d, ctrl in series
             if ctrl is not None and id(ctrl) not in known]
    extra += [(name, ds, ctrl) for name, ds, ctrl in scene_controls if ctrl is not None and id(ctrl) not in known]
    return [claim_c1(rows, free, free_runs), claim_c2(rows, bar, plate, sizes, controls, extra), claim_c3(rows, bar),
            claim_c4(rows, bar), claim_c5(rows, plate, controls.get("fig10")), claim_c6(rows, sizes),
            claim_c7(rows, c7_sets), claim_c8(rows, convergence, convergence_tolerance),
            claim_c9(rows, [(h, ds, d) for h, ds, d, _ in series])]


def holds_text(holds, kind: str = "claim", undecided: bool = False) -> str:
    """'holds', 'does not hold', 'undecided' (data, but a test that cannot tell), 'no data', or
    'not testable here' for such a claim."""
    if kind == "not testable here":
        return kind
    if holds is None:
        return "undecided" if undecided else "no data"
    return "holds" if holds else "does not hold"


def verdict_text(row: dict) -> str:
    """holds_text of a claim row."""
    return holds_text(row["holds"], row.get("kind", "claim"), bool(row.get("undecided")))


def write_claims_csv(rows: list[dict], path) -> Path:
    """Write the claims table (:data:`CSV_COLUMNS`) as CSV, atomically.

    Parameters
    ----------
    rows : list of dict
        From :func:`evaluate_claims`.
    path : str or Path
        Output file; its folder is created.

    Returns
    -------
    Path
    """
    def cell(row, key):
        if key == "holds":
            return verdict_text(row)
        v = row.get(key, "")
        if isinstance(v, float):
            return "" if not np.isfinite(v) else f"{v:.4g}"
        return v

    def write(tmp: Path) -> None:
        with open(tmp, "w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(CSV_COLUMNS)
            for row in rows:
                writer.writerow([cell(row, k) for k in CSV_COLUMNS])

    return atomic_write(path, write)
