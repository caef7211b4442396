from dlsm.analysis.measure.run_metrics import analyze_run, write_metrics

# One study's runs in one process: crack metrics of each run -> its metrics JSON (atomically).
for case, run, out in zip(snakemake.params.cases, snakemake.input, snakemake.output):
    params = {**dict(case.params), "seed": case.seed, "run": case.id}
    write_metrics(out, analyze_run(run, snakemake.params.crack_network), params)
    print(f"analysed {run}", flush=True)
