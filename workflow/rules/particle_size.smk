rule particle_size:
    """Figure particle_size: Fig 11 twice (paper mode against d, the law against the heterogeneity length)."""
    input:
        paper=lambda wc: dataset_of(config["particle_size"]["paper"]),
        law=lambda wc: dataset_of(config["particle_size"]["law"]),
    output:
        figure=multiext(f"{FIGS}/particle_size", ".pdf", ".png"),
        section=f"{RESULTS}/sections/particle_size.md",
    params:
        code=RESULTS_CODE,
        metrics=lambda wc: list(config["particle_size"]["metrics"]),
    log:
        f"{RESULTS}/logs/particle_size.log",
    script:
        "../scripts/particle_size.py"
