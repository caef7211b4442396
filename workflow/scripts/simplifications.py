from dlsm.workflow.steps import simplifications_case

simplifications_case(snakemake.input.scene, snakemake.input.calibration, snakemake.params.overrides,
                     snakemake.input.plate_3d, snakemake.input.plate_2d, snakemake.params.spacing,
                     snakemake.output[0])
