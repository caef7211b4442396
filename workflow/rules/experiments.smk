rule drying_stages:
    """paper/drying_stages.csv: the stages table of the stages study (claims C10-C12), as the
    rule study_stages computed it."""
    input:
        table=stage_tables(),
    output:
        table=os.path.join(os.path.dirname(config["report"]), "drying_stages.csv"),
    params:
        code=RESULTS_CODE,
    log:
        f"{RESULTS}/logs/drying_stages.log",
    run:
        import shutil

        from dlsm.atomic import atomic_write

        atomic_write(output.table, lambda tmp: shutil.copyfile(input.table[0], tmp))


rule study_stages:
    """results/stages/<study>.csv: the crack network at every frame of a drying-process study
    (claims C10 and C14 per ingredient, section drying_process)."""
    input:
        dataset=lambda wc: dataset_of(wc.study),
    output:
        table=f"{RESULTS}/stages/{{study}}.csv",
    wildcard_constraints:
        study="|".join(stage_studies()) or "none",
    # Above every simulation (simulate_priority is at most about 30), as the analyze rules are: a
    # stages table is one long serial job, so it starts as soon as its study is measured rather
    # than last and alone.
    priority: 100
    params:
        code=MEASURE_CODE,
        crack_network=(config.get("crack_network") or {}),
    log:
        f"{RESULTS}/logs/stages/{{study}}.log",
    script:
        "../scripts/drying_stages.py"


rule experiments_figure:
    """Figure experiments: the model against drying experiments (C9-C12)."""
    input:
        table=rules.drying_stages.output.table,
        stages=lambda wc: dataset_of(config["experiments"]["stages"]),
        control=lambda wc: [dataset_of(config["experiments"]["junction_control"])]
        if config["experiments"].get("junction_control")
        else [],
        thickness=lambda wc: [dataset_of(s) for s in thickness_series_studies()],
        claims=f"{RESULTS}/claims.json",  # rule claims: C12's null as it measured it
    output:
        figure=multiext(f"{FIGS}/experiments", ".pdf", ".png"),
    params:
        code=RESULTS_CODE,
        claims=config.get("claims") or {},
        thickness_series=config.get("thickness_series") or [],
        scenes=lambda wc: {s: config["studies"][s] for s in thickness_series_studies()},
    log:
        f"{RESULTS}/logs/experiments_figure.log",
    script:
        "../scripts/experiments_figure.py"
