# Crack metrics and the study's dataset, one job per study: the analysis of a run takes under a
# second to 8 s, but a job pays about 7 s to start Python, import the analysis and compile skan's
# numba graph code, so a job per run would spend most of its time starting. One job per study
# pays it once, and collects the study's dataset in the same process (a separate job for that
# paid the start again: about 10 s for each of the 20 CI studies, measured 2026-12-17).
for _study, _cases in CASES.items():

    rule:
        name:
            f"analyze_{_study}"
        input:
            [f"{RESULTS}/runs/{_study}/{c}.nc" for c in _cases],
        output:
            metrics=[f"{RESULTS}/metrics/{_study}/{c}.json" for c in _cases],
            dataset=f"{RESULTS}/datasets/{_study}.nc",
        # Above every simulation (simulate_priority), so that a study is measured as soon as its
        # runs exist and the measuring (with the stages tables after it) does not queue up at the end.
        priority: 100
        params:
            code=MEASURE_CODE,
            study=_study,
            cases=list(_cases.values()),
            crack_network=(config.get("crack_network") or {}),
            swept=swept_keys(config["studies"][_study]),
        resources:
            mem_mb=2000,
            runtime=30,
        log:
            f"{RESULTS}/logs/analyze/{_study}.log",
        script:
            "../scripts/analyze_study.py"
