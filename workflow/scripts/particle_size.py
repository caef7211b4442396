from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from pathlib import Path

from dlsm.analysis.present.particle_size_figure import particle_size_figure
from dlsm.analysis.present.sections import write_section
from dlsm.analysis.study.particle_size import particle_size_lines, particle_size_study
from dlsm.dataset import load_run

result = particle_size_study(load_run(snakemake.input.paper), load_run(snakemake.input.law),
                             list(snakemake.params.metrics))
particle_size_figure(result, Path(snakemake.output.figure[0]).with_suffix(""))
write_section(snakemake.output.section, "particle_size", particle_size_lines(result))
