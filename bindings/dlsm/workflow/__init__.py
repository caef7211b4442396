"""The workflow layer: what the Snakemake scripts call (one tested function per step), the
expansion of a study into runs, and the checks of the workflow config."""
