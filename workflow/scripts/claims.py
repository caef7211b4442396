from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

import json
from pathlib import Path

from dlsm.analysis.present.reproduction_report import claim_rows, write_claims
from dlsm.analysis.study.claims.table import with_replication
from dlsm.analysis.study.convergence import read_convergence_json
from dlsm.workflow.steps import study_scene

studies = snakemake.params.studies
rows = claim_rows(
    dataset_paths=list(snakemake.input.datasets),
    paper=dict(snakemake.params.paper),
    scenes={name: study_scene(spec) for name, spec in studies.items()},
    controls=dict(snakemake.params.controls),
    claim_settings=dict(snakemake.params.claims),
    # the convergence study as the rule convergence computed it (main or fresh twins)
    convergence=(read_convergence_json(snakemake.input.convergence[0])[snakemake.params.convergence_result]
                 if snakemake.input.convergence else None),
    convergence_tolerance=snakemake.params.convergence_tolerance,
    thickness_series=[dict(e) for e in snakemake.params.thickness_series],
    scene_controls=[dict(e) for e in snakemake.params.scene_controls],
    experiments=dict(snakemake.params.experiments),
    drying_stages_table=snakemake.input.drying_stages[0] if snakemake.input.drying_stages else None,
    network_settings=dict(snakemake.params.crack_network),  # the T-share null measured as the runs are
    null_seed=2 if snakemake.params.convergence_result == "fresh" else 1,  # the twins' null drawn anew
)
fresh = getattr(snakemake.input, "fresh", [])
if fresh:  # the same claims decided on fresh seeds (rule claims_fresh): each row's replication verdict
    rows = with_replication(rows, json.loads(Path(fresh[0]).read_text()))
write_claims(rows, snakemake.output.csv, snakemake.output.rows)
