from dlsm.workflow.steps import simulate_case

simulate_case(snakemake.input.scene, snakemake.input.calibration, snakemake.params.overrides,
              snakemake.output[0], threads=snakemake.threads)
