# SLURM profile: `snakemake -s workflow/Snakefile --profile workflow/profiles/slurm`
# Needs `pip install snakemake-executor-plugin-slurm` (the `cluster` extra of pyproject.toml).
# Each simulation is one job of `threads` cores; set your partition/account below or with
# --default-resources slurm_partition=... slurm_account=...
executor: slurm
jobs: 200
latency-wait: 60
retries: 1
rerun-incomplete: true
default-resources:
  slurm_partition: "compute"
  slurm_account: ""
  mem_mb: 2000
  runtime: 60
set-resources:
  simulate:
    mem_mb: 4000
    runtime: 120
