from dlsm.analysis.reproduction_report import make_report

make_report(snakemake.input, snakemake.output, snakemake.params)
