from pathlib import Path

from dlsm.analysis.present.boundary_conditions_figure import boundary_conditions_figure
from dlsm.analysis.study.boundary_conditions import boundary_study
from dlsm.dataset import load_run

datasets = {Path(p).stem: load_run(p) for p in snakemake.input.datasets}
boundary_conditions_figure(boundary_study(datasets, list(snakemake.params.entries)),
                           Path(snakemake.output.figure[0]).with_suffix(""))
