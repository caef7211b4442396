from dlsm.workflow.job_log import log_job

log_job(snakemake)  # the job's output and errors go to its log (results/logs/), first

from pathlib import Path

from dlsm.analysis.present.sections import SectionInputs, write_generic_section
from dlsm.dataset import load_run
from dlsm.workflow.steps import study_scene

name = snakemake.wildcards.section
inputs = SectionInputs(
    block=snakemake.params.block,
    datasets={Path(p).stem: load_run(p) for p in snakemake.input.datasets},
    files=tuple(snakemake.input.files),
    scenes={s: study_scene(spec) for s, spec in snakemake.params.scenes.items()},
    claims=dict(snakemake.params.claims),
)
write_generic_section(snakemake.output[0], name, inputs)
