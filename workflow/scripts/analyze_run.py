from dlsm.analysis.measure.run_metrics import analyze_run, write_metrics

case = snakemake.params.case
params = {**dict(case.params), "seed": case.seed, "run": case.id}
write_metrics(snakemake.output[0], analyze_run(snakemake.input[0], snakemake.params.crack_network), params)
