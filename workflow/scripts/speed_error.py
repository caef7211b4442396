from pathlib import Path

from dlsm.analysis.speed_error import speed_error

studies = list(snakemake.params.references)
speed_error(dict(zip(studies, snakemake.input.datasets)), snakemake.params.references,
            snakemake.output.table, Path(snakemake.output.figure[0]).with_suffix(""),
            probe_paths=snakemake.input.probes)
