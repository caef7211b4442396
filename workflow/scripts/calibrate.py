from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from dlsm.workflow.steps import write_calibration

write_calibration(snakemake.params.anchors, snakemake.output[0])
