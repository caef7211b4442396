rule convergence:
    """Figure convergence and paper/convergence.csv (claim C8): the convergence studies against d."""
    input:
        datasets=lambda wc: [dataset_of(s) for modes in config["convergence"]["scenes"].values()
                             for s in modes.values()],  # law, paper and any controls
    output:
        figure=multiext(f"{FIGS}/convergence", ".pdf", ".png"),
        table=os.path.join(os.path.dirname(config["report"]), "convergence.csv"),
        section=f"{RESULTS}/sections/convergence.md",
    params:
        code=RESULTS_CODE,
        convergence=config.get("convergence"),
    log:
        f"{RESULTS}/logs/convergence.log",
    script:
        "../scripts/convergence.py"
