rule probe:
    """Accuracy probes of one knob setting (dlsm.accuracy): modulus, wave speed and free
    shrinkage against their analytic values, one JSON per sweep point."""
    input:
        scene=scene_of,
        calibration=f"{RESULTS}/calibration.yaml",
    output:
        f"{RESULTS}/probes/{{study}}/{{point}}.json",
    params:
        case=lambda wc: points_of(wc.study)[wc.point],
    threads: config["threads"]
    resources:
        mem_mb=2000,
        runtime=30,
    log:
        f"{RESULTS}/logs/probe/{{study}}/{{point}}.log",
    script:
        "../scripts/probe.py"


rule speed_error:
    """Speed against error of the numerical knobs (config 'speed_error': study -> reference)."""
    input:
        datasets=[f"{RESULTS}/datasets/{s}.nc" for s in config.get("speed_error", {})],
        probes=[p for s in config.get("speed_error", {}) for p in probes_of(s)],
    output:
        table=os.path.join(os.path.dirname(config["report"]), "speed_error.csv"),
        figure=multiext(f"{FIGS}/speed_error", ".pdf", ".png"),
    params:
        references=config.get("speed_error", {}),
    log:
        f"{RESULTS}/logs/speed_error.log",
    script:
        "../scripts/speed_error.py"
