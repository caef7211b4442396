"""C1 (a consistency check): free drying follows the calibrated strain curve and never cracks."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import ci_text, flat, flat_paths, g, ran
from dlsm.analysis.study.statistics import mean_confidence_interval
from dlsm.dataset import load_run

SETTINGS = {"c1_max_strain_error": Setting(0.005, 0.0, np.inf)}  # max |strain_length - eps_s| of a free run
WHY = ("a free body under a uniform eigenstrain carries no stress, so it can neither misfit nor crack unless "
       "the integrator or the drying law is wrong")


def statement(s: dict) -> str:
    return ("Free drying follows the calibrated strain curve and never cracks. Rule: in every free run "
            f"max |strain_length - eps_s| < {s['c1_max_strain_error']:g} and no spring breaks.")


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


def decide(rows, inp) -> dict:
    """From the free runs' time series (or the free dataset's shrinkage_error_max)."""
    free, runs = inp.free, list(inp.free_runs)
    if not runs and free is not None:
        runs = [p for p in flat_paths(free) if p and Path(p).is_file()]
    if runs:
        err, broken, eps_v = _free_run_checks(runs)
    elif free is not None and "shrinkage_error_max" in free:
        ok = ran(free)
        err, broken, eps_v = flat(free, "shrinkage_error_max")[ok], flat(free, "n_broken_final")[ok], []
    else:
        return rows.no_data("C1", "no free-drying runs")
    if err.size == 0 or not np.isfinite(err).all():
        return rows.row("C1", None, f"no data: strain time series missing in {int(np.sum(~np.isfinite(err)))} runs",
                        err.size)
    limit = rows.s["c1_max_strain_error"]
    holds = bool((err < limit).all() and (broken == 0).all())
    text = (f"consistency check ({WHY}); max |strain_length - eps_s| per run: largest {g(err.max())}, "
            f"mean {g(err.mean())}; broken springs: {int(broken.sum())} in total, runs with any: "
            f"{int((broken > 0).sum())} of {err.size}")
    if eps_v:
        ev = np.array(eps_v)
        text += f"; final eps_v {ci_text(mean_confidence_interval(ev[:, 0]))} vs calibrated {g(ev[0, 1])}"
    return rows.row("C1", holds, text, err.size, test=f"every run: max strain error < {limit:g}, "
                    "no broken spring", null="none (a rule on every run)", effect="largest max strain error",
                    estimate=err.max(), strain_error_max=float(err.max()), n_broken_total=int(broken.sum()))


CLAIM = Claim("C1", "fig03", "consistency check", SETTINGS, statement, decide, registered="2026-12-17", rule_sha="26516949884f")
