# Crack metrics, one job per study: the analysis of a run takes under a second to 8 s, but a job
# pays about 7 s to start Python, import the analysis and compile skan's numba graph code, so a
# job per run would spend most of its time starting. One job per study pays it once.
for _study, _cases in CASES.items():

    rule:
        name:
            f"analyze_{_study}"
        input:
            [f"{RESULTS}/runs/{_study}/{c}.nc" for c in _cases],
        output:
            [f"{RESULTS}/metrics/{_study}/{c}.json" for c in _cases],
        params:
            cases=list(_cases.values()),
            crack_network=config.get("crack_network", {}),
        resources:
            mem_mb=2000,
            runtime=30,
        log:
            f"{RESULTS}/logs/analyze/{_study}.log",
        script:
            "../scripts/analyze_study.py"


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
