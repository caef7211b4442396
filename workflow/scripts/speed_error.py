from pathlib import Path

from dlsm.analysis.present.speed_error_figure import plot
from dlsm.analysis.study.speed_error import speed_error_rows, write_table

studies = list(snakemake.params.references)
rows = speed_error_rows(dict(zip(studies, snakemake.input.datasets)), snakemake.params.references,
                        probe_paths=snakemake.input.probes)
write_table(rows, snakemake.output.table)
plot(rows, Path(snakemake.output.figure[0]).with_suffix(""))
