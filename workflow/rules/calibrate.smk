rule calibrate:
    """Material parameters the paper omits, from the published anchors in config['calibration']."""
    output:
        f"{RESULTS}/calibration.yaml",
    params:
        anchors=config["calibration"],
    log:
        f"{RESULTS}/logs/calibrate.log",
    script:
        "../scripts/calibrate.py"
