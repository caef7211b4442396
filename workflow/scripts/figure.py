from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from pathlib import Path

from dlsm.analysis.present import figures

name = snakemake.rule
out_stem = Path(snakemake.output[0]).with_suffix("")
runs = list(snakemake.input.runs)
_control = snakemake.input.get("control")  # the r = 0 control dataset (config `controls`), if any
_control = _control[0] if _control else None
network = snakemake.config.get("crack_network") or {}  # the same settings as the per-run metrics
if name == "fig03":
    figures.fig03(runs, out_stem)
elif name == "fig08":
    figures.fig08(runs[0], out_stem)
elif name == "fig10":
    figures.fig10(runs, snakemake.input.dataset, out_stem, network, control=_control)
elif name == "fig11":
    figures.fig11(dict(zip(snakemake.params["values"], runs)), snakemake.input.dataset, out_stem, network,
                  control=_control)
else:  # fig09: one map per random ratio (its own r = 0 point is the control)
    figures.fig09(dict(zip(snakemake.params["values"], runs)), snakemake.input.dataset, out_stem, network)
