from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from dlsm.analysis.present.sections import simplifications_lines, write_section
from dlsm.workflow.steps import simplifications_case

simplifications_case(snakemake.input.scene, snakemake.input.calibration, snakemake.params.overrides,
                     snakemake.input.plate_3d, snakemake.input.plate_2d, snakemake.params.spacing,
                     snakemake.output.table)
write_section(snakemake.output.section, "simplifications", simplifications_lines(snakemake.output.table))
