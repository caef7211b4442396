PAPER = config["paper"]
FIGS = config["figures"]


rule fig03:
    """Paper Fig 3: free-drying strains against water content."""
    input:
        runs=lambda wc: runs_of(PAPER["fig03"]),
    output:
        multiext(f"{FIGS}/fig03", ".pdf", ".png"),
    params:
        code=RESULTS_CODE,
    log:
        f"{RESULTS}/logs/fig03.log",
    script:
        "../scripts/figure.py"


rule fig08:
    """Paper Fig 8: the free bar at the first and last frame."""
    input:
        runs=lambda wc: runs_of(PAPER["fig08"])[:1],
    output:
        multiext(f"{FIGS}/fig08", ".pdf", ".png"),
    params:
        code=RESULTS_CODE,
    log:
        f"{RESULTS}/logs/fig08.log",
    script:
        "../scripts/figure.py"


rule fig09:
    """Paper Fig 9: crack maps for each random ratio and crack count against r."""
    input:
        runs=lambda wc: list(runs_of(PAPER["fig09"]).values()),
        dataset=lambda wc: dataset_of(PAPER["fig09"]),
    output:
        multiext(f"{FIGS}/fig09", ".pdf", ".png"),
    params:
        code=RESULTS_CODE,
        values=lambda wc: list(runs_of(PAPER["fig09"]).keys()),
    log:
        f"{RESULTS}/logs/fig09.log",
    script:
        "../scripts/figure.py"


rule fig10:
    """Paper Fig 10: plate crack maps and junction angles."""
    input:
        runs=lambda wc: runs_of(PAPER["fig10"]),
        dataset=lambda wc: dataset_of(PAPER["fig10"]),
        control=lambda wc: control_datasets("fig10"),
    output:
        multiext(f"{FIGS}/fig10", ".pdf", ".png"),
    params:
        code=RESULTS_CODE,
    log:
        f"{RESULTS}/logs/fig10.log",
    script:
        "../scripts/figure.py"


rule fig11:
    """Paper Fig 11: crack maps for each particle size and crack statistics against d."""
    input:
        runs=lambda wc: list(runs_of(PAPER["fig11"]).values()),
        dataset=lambda wc: dataset_of(PAPER["fig11"]),
        control=lambda wc: control_datasets("fig11"),
    output:
        multiext(f"{FIGS}/fig11", ".pdf", ".png"),
    params:
        code=RESULTS_CODE,
        values=lambda wc: list(runs_of(PAPER["fig11"]).keys()),
    log:
        f"{RESULTS}/logs/fig11.log",
    script:
        "../scripts/figure.py"


rule sweep_figure:
    """Trend figure of an extra sweep (config 'extra'): crack statistics against its parameter."""
    input:
        dataset=f"{RESULTS}/datasets/{{study}}.nc",
    output:
        multiext(f"{FIGS}/sweep_{{study}}", ".pdf", ".png"),
    params:
        code=RESULTS_CODE,
    log:
        f"{RESULTS}/logs/sweep_{{study}}.log",
    script:
        "../scripts/sweep_figure.py"
