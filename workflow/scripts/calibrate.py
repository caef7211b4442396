from dlsm.workflow.steps import write_calibration

write_calibration(snakemake.params.anchors, snakemake.output[0])
