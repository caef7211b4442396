"""Reading the study datasets the way every claim does, and the numbers of the measured text.

A study dataset has the dims (<swept parameter>, seed); runs are read flattened in that order.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from dlsm.analysis.study.aggregate import study_param_dim


def g(x, digits: int = 3) -> str:
    """A number for the measured text: 3 significant digits, 'n/a' for NaN."""
    x = float(x)
    return "n/a" if not np.isfinite(x) else f"{x:.{digits}g}"


def ci_text(st: dict) -> str:
    """'mean m (95 % CI lo to hi, n = k)' of a mean_confidence_interval result."""
    return f"mean {g(st['mean'])} (95 % CI {g(st['ci_low'])} to {g(st['ci_high'])}, n = {int(st['n'])})"


def effect_text(effect: str, estimate, ci) -> str:
    """'<effect>: <estimate> [<ci low>, <ci high>]' (the interval left out when there is none)."""
    if not effect:
        return ""
    interval = f" [{g(ci[0])}, {g(ci[1])}]" if np.isfinite(ci[0]) and np.isfinite(ci[1]) else ""
    return f"{effect}: {g(estimate)}{interval}"


def _order(ds: xr.Dataset) -> tuple[str, str]:
    return study_param_dim(ds), "seed"


def flat(ds: xr.Dataset, var: str) -> np.ndarray:
    """A variable of every run, flattened in (<param>, seed) order (NaN where absent)."""
    if var not in ds:
        return np.full(ds.sizes[study_param_dim(ds)] * ds.sizes["seed"], np.nan)
    return np.asarray(ds[var].transpose(*_order(ds)).values, dtype=np.float64).ravel()


def grid(ds: xr.Dataset, var: str) -> np.ndarray:
    """A variable as (<param>, seed) (NaN where absent)."""
    return flat(ds, var).reshape(ds.sizes[study_param_dim(ds)], ds.sizes["seed"])


def param_values(ds: xr.Dataset) -> np.ndarray:
    """The swept parameter's values."""
    return np.asarray(ds[study_param_dim(ds)].values, dtype=np.float64)


def param_flat(ds: xr.Dataset) -> np.ndarray:
    """The swept parameter's value of every run, in the order of :func:`flat`."""
    dim = study_param_dim(ds)
    return np.broadcast_to(param_values(ds)[:, None], (ds.sizes[dim], ds.sizes["seed"])).ravel()


def flat_paths(ds: xr.Dataset) -> list[str]:
    """run_path of every run, in the order of :func:`flat` ('' where none)."""
    if "run_path" not in ds:
        return []
    return list(np.asarray(ds.run_path.transpose(*_order(ds)).values).ravel().astype(str))


def ran(ds: xr.Dataset) -> np.ndarray:
    """Mask of the (param, seed) cells that hold a run."""
    return np.isfinite(flat(ds, "graph_n_broken_bonds"))


def per_param_text(ds: xr.Dataset, var: str, scale: float, unit: str) -> str:
    """'p unit: mean [lo, hi]; ...' of a variable per swept value, over seeds."""
    from dlsm.analysis.study.statistics import mean_confidence_interval

    dim = study_param_dim(ds)
    da = ds[var].transpose(dim, "seed")
    st = mean_confidence_interval(da.values, axis=1)
    return "; ".join(f"{g(p * scale)} {unit}: {g(m)} [{g(lo)}, {g(hi)}]"
                     for p, m, lo, hi in zip(da[dim].values, st["mean"], st["ci_low"], st["ci_high"]))


def t_shares(ds: xr.Dataset, mask=None) -> np.ndarray:
    """Per-run share of T junctions among the degree-3 junctions (NaN for a run with none)."""
    ok = ran(ds) if mask is None else mask
    t, y = flat(ds, "net_n_T")[ok], flat(ds, "net_n_Y")[ok]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(t + y > 0, t / (t + y), np.nan)


def t_share_null(measured: dict | None, fallback: float) -> dict:
    """The null a T-share test is against: the pipeline's measured share for random branch
    directions (dlsm.analysis.study.pipeline_null.study_t_null: a share of NaN with its ``why``
    where it could not be measured, which leaves the test undecided), or, for data without a
    measurement at all (``measured`` None: crafted data), the setting ``fallback`` as an exact
    value (no sampling error)."""
    if measured is not None:
        return {**measured, "measured": True}
    return {"share": float(fallback), "ci_low": float(fallback), "ci_high": float(fallback), "T": 0, "Y": 0,
            "measured": False}


def stem_null(measured: dict | None, fallback: float) -> dict:
    """One of C14's bounds as a null for :func:`share_test`: the share of T stems the pipeline
    reports as youngest for aged stars (``measured``, dlsm.analysis.study.pipeline_null.study_t_null's
    ``stem_*`` fields; NaN with its ``why`` where it could not be measured), or, for data without a
    measurement (None: crafted data), ``fallback`` as an exact value."""
    if measured is None:
        return {"share": float(fallback), "ci_low": float(fallback), "ci_high": float(fallback), "nodes": 0,
                "stars": 0, "measured": False}
    if "stem_share" not in measured:
        return {"share": np.nan, "ci_low": np.nan, "ci_high": np.nan, "nodes": 0, "stars": 0,
                "why": "the stars carry no ages", "measured": True}
    return {"share": float(measured["stem_share"]), "ci_low": float(measured["stem_ci_low"]),
            "ci_high": float(measured["stem_ci_high"]), "nodes": int(measured["stem_T"]),
            "stars": measured.get("stars", 0), "why": measured.get("why", "") or "no aged T node found",
            "measured": True}


def share_test(shares, null: dict) -> dict:
    """One-sided tests over runs that the mean per-run share lies above (``p``) or below
    (``p_less``) the null's share p0, with the null's own sampling error: t = (mean - p0) / sqrt(s^2
    / n + p0 (1 - p0) / N), N the null's nodes (``nodes``, else its degree-3 nodes T + Y; none for
    an exact null), n - 1 degrees of freedom; mean, ci and n of the shares. NaN p for fewer than 2
    runs, no spread or an unmeasured null."""
    from scipy import stats

    from dlsm.analysis.study.statistics import one_sample_greater

    v = np.asarray(shares, np.float64).ravel()
    v = v[np.isfinite(v)]
    p0 = float(null["share"])
    nodes = int(null["nodes"]) if "nodes" in null else int(null.get("T", 0)) + int(null.get("Y", 0))
    out = {**one_sample_greater(v, p0 if np.isfinite(p0) else 0.5), "p": np.nan, "p_less": np.nan}
    if v.size >= 2 and np.ptp(v) > 0 and np.isfinite(p0):
        se = np.sqrt(v.var(ddof=1) / v.size + (p0 * (1 - p0) / nodes if nodes else 0.0))
        t = (out["mean"] - p0) / se
        out.update(p=float(stats.t.sf(t, v.size - 1)), p_less=float(stats.t.cdf(t, v.size - 1)))
    return out


def null_text(null: dict) -> str:
    """How a T-share null reads in a row's measured text and its null column."""
    if not null["measured"]:
        return f"{g(null['share'], 4)} (random branch directions, exact angles)"
    if not np.isfinite(null["share"]):
        return f"not measurable ({null.get('why', '')}), the pipeline's T share for random branch directions"
    opened = f", open {g(null['width_m'] * 1e3)} mm," if null.get("width_m") else ""
    return (f"{g(null['share'])} [{g(null['ci_low'])}, {g(null['ci_high'])}], the pipeline's T share for "
            f"{null['stars']} stars of three random branch directions of {g(null['branch_m'] * 1e3)} mm{opened} "
            f"on the study's lattice (T {null['T']}, Y {null['Y']})")


def packing_groups(ds: xr.Dataset) -> dict:
    """{packing kind: run mask} of the junction control study (swept in packing.kind by a table)."""
    if "kind" in ds.coords:
        kinds = np.broadcast_to(np.asarray(ds["kind"].values)[:, None], ds["net_n_T"].shape).ravel()
        return {str(k): ran(ds) & (kinds == k) for k in np.unique(kinds)}
    return {"all": ran(ds)}


def stage_results(s: dict, table) -> tuple[list[dict], dict] | None:
    """(per-run stage numbers, their sign tests) of the drying-stages table (C10, C11;
    dlsm.analysis.study.drying_stages), None without a table."""
    from dlsm.analysis.study.drying_stages import per_run, read_histories, stage_tests

    if table is None or len(table) == 0:
        return None
    runs = per_run(read_histories(table), s["c10_metric"], s["c10_fraction"], s["c11_level"])
    return runs, stage_tests(runs, s["alpha"])


def undecided_prefix(holds, test: dict, null) -> str:
    """'undecided: ...; ' for a directional claim that neither test decided (the interval holds the
    null, the runs have no spread to test, or the null is NaN: not measured), '' otherwise;
    ``null`` a number or the words for it."""
    if holds is not None:
        return ""
    if not isinstance(null, str) and not np.isfinite(null):
        return "undecided: the null could not be measured; "
    if not np.isfinite(test.get("p", np.nan)):
        why = "too few" if test["n"] < 2 else "no spread"
        return f"undecided: no test possible (n = {test['n']}, {why}); "
    return f"undecided: neither one-sided test rejects {null if isinstance(null, str) else g(null)}; "


def sign_text(name: str, t: dict) -> str:
    """'<name> in k of n runs (share, 95 % CI, sign test p)'."""
    return (f"{name} in {t['k']} of {t['n']} runs (share {g(t['share'])}, 95 % CI {g(t['ci_low'])} to "
            f"{g(t['ci_high'])}, sign test p = {g(t['p'], 2)})")
