rule probe:
    """Accuracy probes of one knob setting (dlsm.studies.accuracy): modulus, wave speed and free
    shrinkage against their analytic values, one JSON per sweep point."""
    input:
        scene=scene_of,
        calibration=f"{RESULTS}/calibration.yaml",
    output:
        f"{RESULTS}/probes/{{study}}/{{point}}.json",
    params:
        code=SIMULATION_CODE,
        case=lambda wc: points_of(wc.study)[wc.point],
        # Snakemake tracks only params of builtin types (not the Case): the overrides dict makes
        # a changed study rerun its probes.
        overrides=lambda wc: points_of(wc.study)[wc.point].overrides,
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
        datasets=[f"{RESULTS}/datasets/{s}.nc" for s in (config.get("speed_error") or {})],
        probes=[p for s in (config.get("speed_error") or {}) for p in probes_of(s)],
    output:
        table=os.path.join(os.path.dirname(config["report"]), "speed_error.csv"),
        figure=multiext(f"{FIGS}/speed_error", ".pdf", ".png"),
        section=f"{RESULTS}/sections/speed_error.md",
    params:
        code=RESULTS_CODE,
        references=(config.get("speed_error") or {}),
        paper=config["paper"],
        scenes=lambda wc: {config["paper"][f]: config["studies"][config["paper"][f]] for f in ("fig03", "fig09")},
    log:
        f"{RESULTS}/logs/speed_error.log",
    script:
        "../scripts/speed_error.py"


rule simplifications:
    """Cost saved and error paid by each simplification: skipped laws and sparse output on the
    bar (fig09 study's scene), 2D plan view against the 3D plate (fig10 / fig11 datasets)."""
    input:
        scene=lambda wc: config["studies"][config["paper"]["fig09"]]["scene"],
        calibration=f"{RESULTS}/calibration.yaml",
        plate_3d=lambda wc: dataset_of(config["paper"]["fig10"]),
        plate_2d=lambda wc: dataset_of(config["paper"]["fig11"]),
    output:
        table=os.path.join(os.path.dirname(config["report"]), "simplifications.csv"),
        section=f"{RESULTS}/sections/simplifications.md",
    params:
        code=RESULTS_CODE,  # it runs its own scenes but also reads the analysis datasets
        overrides=lambda wc: {
            **(config["studies"][config["paper"]["fig09"]].get("set") or {}),
            "heterogeneity.random_ratio": 0.1,
        },
        spacing=lambda wc: plate_spacing(),
    log:
        f"{RESULTS}/logs/simplifications.log",
    script:
        "../scripts/simplifications.py"
