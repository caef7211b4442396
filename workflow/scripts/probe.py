from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from dlsm.workflow.steps import probe_case

case = snakemake.params.case
probe_case(snakemake.input.scene, snakemake.input.calibration, case, snakemake.output[0])
