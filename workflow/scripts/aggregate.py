from dlsm.analysis.study.aggregate import aggregate_study, write_dataset

ds = aggregate_study(snakemake.wildcards.study, snakemake.input.metrics, snakemake.input.runs,
                     snakemake.params.swept)
write_dataset(ds, snakemake.output[0])
