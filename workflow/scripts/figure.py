from pathlib import Path

from dlsm.analysis.present import figures

name = snakemake.rule
out_stem = Path(snakemake.output[0]).with_suffix("")
runs = list(snakemake.input.runs)
network = snakemake.config.get("crack_network") or {}  # the same settings as the per-run metrics
if name == "fig03":
    figures.fig03(runs, out_stem)
elif name == "fig08":
    figures.fig08(runs[0], out_stem)
elif name == "fig10":
    figures.fig10(runs, snakemake.input.dataset, out_stem, network)
else:  # fig09, fig11: one map per swept value
    by_value = dict(zip(snakemake.params["values"], runs))
    getattr(figures, name)(by_value, snakemake.input.dataset, out_stem, network)
