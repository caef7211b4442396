from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from pathlib import Path

from dlsm.analysis.present.boundary_conditions_figure import boundary_conditions_figure
from dlsm.analysis.present.sections import write_section
from dlsm.analysis.study.boundary_conditions import boundary_lines, boundary_study
from dlsm.dataset import load_run

datasets = {Path(p).stem: load_run(p) for p in snakemake.input.datasets}
result = boundary_study(datasets, list(snakemake.params.entries))
boundary_conditions_figure(result, Path(snakemake.output.figure[0]).with_suffix(""))
write_section(snakemake.output.section, "boundary_conditions", boundary_lines(result))
