from dlsm.pipeline import write_calibration

write_calibration(snakemake.params.anchors, snakemake.output[0])
