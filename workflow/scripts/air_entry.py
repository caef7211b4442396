from dlsm.workflow.steps import air_entry_case

air_entry_case(snakemake.input.scene, snakemake.input.calibration, snakemake.params.case, snakemake.output[0])
