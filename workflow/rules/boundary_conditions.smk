rule boundary_conditions:
    """Figure boundary_conditions: crack statistics against restraint parameters the paper does not give."""
    input:
        datasets=lambda wc: [dataset_of(e["study"]) for e in config["boundary_conditions"]],
    output:
        figure=multiext(f"{FIGS}/boundary_conditions", ".pdf", ".png"),
        section=f"{RESULTS}/sections/boundary_conditions.md",
    params:
        code=RESULTS_CODE,
        entries=lambda wc: [dict(e) for e in config["boundary_conditions"]],
    log:
        f"{RESULTS}/logs/boundary_conditions.log",
    script:
        "../scripts/boundary_conditions.py"
