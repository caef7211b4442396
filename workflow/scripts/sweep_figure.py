from pathlib import Path

from dlsm.analysis.present.sweep_figure import sweep_figure

sweep_figure(snakemake.input.dataset, Path(snakemake.output[0]).with_suffix(""))
