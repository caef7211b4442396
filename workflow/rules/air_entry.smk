rule air_entry_margin:
    """The air-entry margin of a crack scene (claim C2, dlsm.studies.air_entry): peak effective
    strain over the air-entry strain at r = 0 with failure off, one JSON per r = 0 sweep point."""
    input:
        scene=scene_of,
        calibration=f"{RESULTS}/calibration.yaml",
    output:
        f"{RESULTS}/air_entry/{{study}}/{{point}}.json",
    params:
        code=SIMULATION_CODE,
        case=lambda wc: points_of(wc.study)[wc.point],
        overrides=lambda wc: points_of(wc.study)[wc.point].overrides,
    threads: config["threads"]
    resources:
        mem_mb=2000,
        runtime=60,
    log:
        f"{RESULTS}/logs/air_entry/{{study}}/{{point}}.log",
    script:
        "../scripts/air_entry.py"
