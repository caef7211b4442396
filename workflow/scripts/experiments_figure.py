from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

import json
from pathlib import Path

import numpy as np
import pandas as pd

from dlsm.analysis.present.experiments_figure import experiments_figure
from dlsm.analysis.study.claims import check_claim_settings
from dlsm.analysis.study.drying_stages import per_run, read_histories
from dlsm.analysis.study.claims.data import flat, packing_groups, ran, t_shares
from dlsm.analysis.study.thickness import area_exponent, thickness_series_points
from dlsm.dataset import load_run
from dlsm.workflow.steps import study_scene

s = check_claim_settings(dict(snakemake.params.claims))
histories = read_histories(pd.read_csv(snakemake.input.table))
stages = load_run(snakemake.input.stages)
shares = {"stages study": t_shares(stages)}
for path in snakemake.input.control:
    control = load_run(path)
    shares.update({f"{kind} packing": t_shares(control, m) for kind, m in packing_groups(control).items()})
datasets = {Path(p).stem: load_run(p) for p in snakemake.input.thickness}
scenes = {name: study_scene(spec) for name, spec in snakemake.params.scenes.items()}
points = thickness_series_points([dict(e, control=None) for e in snakemake.params.thickness_series], datasets, scenes)
thickness = {h: np.where(ran(ds), flat(ds, s["c9_area"]), np.nan) for h, ds, _, _ in points if ds is not None}
c12 = next((r for r in json.loads(Path(snakemake.input.claims).read_text()) if r["claim"] == "C12"), {})
c12 = {k: c12[k] for k in ("t_null", "t_null_low", "t_null_high") if k in c12} or {"t_null": s["c12_t_share"]}
experiments_figure({"histories": histories, "metric": s["c10_metric"], "fraction": s["c10_fraction"],
                    "runs": per_run(histories, s["c10_metric"], s["c10_fraction"], s["c11_level"]),
                    "thickness": thickness, "fit": area_exponent(thickness, s["alpha"]) if thickness else {},
                    "t_shares": shares, "t_null": c12},
                   Path(snakemake.output.figure[0]).with_suffix(""))
