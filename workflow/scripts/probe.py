from dlsm.workflow.steps import probe_case

case = snakemake.params.case
probe_case(snakemake.input.scene, snakemake.input.calibration, case, snakemake.output[0])
