from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from pathlib import Path

from dlsm.analysis.present.sweep_figure import sweep_figure

sweep_figure(snakemake.input.dataset, Path(snakemake.output[0]).with_suffix(""))
