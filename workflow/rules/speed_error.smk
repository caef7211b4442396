rule speed_error:
    """Speed against error of the numerical knobs (config 'speed_error': study -> finest end)."""
    input:
        datasets=[f"{RESULTS}/datasets/{s}.nc" for s in config.get("speed_error", {})],
    output:
        table=os.path.join(os.path.dirname(config["report"]), "speed_error.csv"),
        figure=multiext(f"{FIGS}/speed_error", ".pdf", ".png"),
    params:
        references=config.get("speed_error", {}),
    log:
        f"{RESULTS}/logs/speed_error.log",
    script:
        "../scripts/speed_error.py"
