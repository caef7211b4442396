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
    directions (dlsm.analysis.study.pipeline_null.study_t_null) with its interval, or, where it
    could not be measured (no run files: crafted data), the setting ``fallback`` as a point."""
    if measured is not None and np.isfinite(measured.get("share", np.nan)):
        return {**measured, "measured": True}
    return {"share": float(fallback), "ci_low": float(fallback), "ci_high": float(fallback), "measured": False}


def t_share_test(shares, null: dict) -> dict:
    """One-sided t tests over runs of the per-run T shares against a null with an interval
    (t_share_null): ``p`` of the mean above its upper bound (holds when rejected), ``p_less`` of
    the mean below its lower bound (does not hold when rejected); mean, ci and n of the shares."""
    from dlsm.analysis.study.statistics import one_sample_greater

    above, below = one_sample_greater(shares, null["ci_high"]), one_sample_greater(shares, null["ci_low"])
    return {**above, "p_less": below["p_less"]}


def null_text(null: dict) -> str:
    """How a T-share null reads in a row's measured text and its null column."""
    if not null["measured"]:
        return f"{g(null['share'], 4)} (random branch directions, exact angles)"
    return (f"{g(null['share'])} [{g(null['ci_low'])}, {g(null['ci_high'])}], the pipeline's T share for "
            f"{null['stars']} stars of three random branch directions of {g(null['branch_m'] * 1e3)} mm on the "
            f"study's lattice (T {null['T']}, Y {null['Y']})")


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


def undecided_prefix(holds, test: dict, null: float) -> str:
    """'undecided: ...; ' for a directional claim that neither test decided (the interval holds the
    null, or the runs have no spread to test), '' otherwise."""
    if holds is not None:
        return ""
    if not np.isfinite(test.get("p", np.nan)):
        why = "too few" if test["n"] < 2 else "no spread"
        return f"undecided: no test possible (n = {test['n']}, {why}); "
    return f"undecided: neither one-sided test rejects {g(null)}; "


def sign_text(name: str, t: dict) -> str:
    """'<name> in k of n runs (share, 95 % CI, sign test p)'."""
    return (f"{name} in {t['k']} of {t['n']} runs (share {g(t['share'])}, 95 % CI {g(t['ci_low'])} to "
            f"{g(t['ci_high'])}, sign test p = {g(t['p'], 2)})")
