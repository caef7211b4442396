rule analyze_run:
    """Crack metrics of one run (bond graph and raster): results/metrics/{study}/{case}.json."""
    input:
        f"{RESULTS}/runs/{{study}}/{{case}}.nc",
    output:
        f"{RESULTS}/metrics/{{study}}/{{case}}.json",
    params:
        case=lambda wc: CASES[wc.study][wc.case],
        crack_network=config.get("crack_network", {}),
    resources:
        mem_mb=2000,
        runtime=10,
    log:
        f"{RESULTS}/logs/analyze/{{study}}/{{case}}.log",
    script:
        "../scripts/analyze_run.py"


rule aggregate:
    """All runs of a study as one xarray dataset with dims (swept parameter, seed)."""
    input:
        metrics=lambda wc: [f"{RESULTS}/metrics/{wc.study}/{c}.json" for c in CASES[wc.study]],
        runs=lambda wc: [f"{RESULTS}/runs/{wc.study}/{c}.nc" for c in CASES[wc.study]],
    output:
        f"{RESULTS}/datasets/{{study}}.nc",
    params:
        swept=lambda wc: swept_keys(config["studies"][wc.study]),
    log:
        f"{RESULTS}/logs/aggregate/{{study}}.log",
    script:
        "../scripts/aggregate.py"
