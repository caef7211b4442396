from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from pathlib import Path

from dlsm.analysis.present.claims_history import changelog_since_report, committed_claims
from dlsm.analysis.present.reproduction_report import make_report
from dlsm.workflow.steps import study_scene

# Snakemake's objects as plain paths and values; each study's scene as its runs start from (the
# base scene with the study's `set`, before calibration), for the parameter table and the captions.
studies = snakemake.params.studies
make_report(
    report_path=snakemake.output.report,
    claims_path=snakemake.input.claims,
    dataset_paths=list(snakemake.input.datasets),
    calibration_path=snakemake.input.calibration,
    figure_paths=list(snakemake.input.figures),
    section_paths=list(snakemake.input.sections),
    paper=dict(snakemake.params.paper),
    scenes={name: study_scene(spec) for name, spec in studies.items()},
    sweeps={name: spec.get("sweep") or {} for name, spec in studies.items()},
    parameter_sources_path=Path("config/parameter_sources.yaml"),
    # the claims of the report before this one: paper/claims.csv as committed at HEAD
    previous_claims=committed_claims(Path.cwd(), str(Path(snakemake.output.report).parent / "claims.csv")),
    # why, where the CHANGELOG says: its entries since the commit that report was made at
    changelog_since=changelog_since_report(Path.cwd(), str(Path(snakemake.output.report).parent / "provenance.json")),
)
