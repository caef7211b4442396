rule orientation:
    """Figure orientation and paper/orientation.csv: crack directions against the packing."""
    input:
        datasets=lambda wc: [dataset_of(s) for s in config["orientation"]["studies"]],
    output:
        figure=multiext(f"{FIGS}/orientation", ".pdf", ".png"),
        table=os.path.join(os.path.dirname(config["report"]), "orientation.csv"),
        section=f"{RESULTS}/sections/orientation.md",
    params:
        code=RESULTS_CODE,
        orientation=config.get("orientation"),
        scenes=lambda wc: {s: config["studies"][s] for s in config["orientation"]["studies"]},
    log:
        f"{RESULTS}/logs/orientation.log",
    script:
        "../scripts/orientation.py"
