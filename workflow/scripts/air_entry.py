from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from dlsm.workflow.steps import air_entry_case

air_entry_case(snakemake.input.scene, snakemake.input.calibration, snakemake.params.case, snakemake.output[0])
