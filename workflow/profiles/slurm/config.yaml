# SLURM profile: `snakemake -s workflow/Snakefile --profile workflow/profiles/slurm`
# Needs `pip install -e '.[cluster]'` (snakemake-executor-plugin-slurm). Every job but `all` is
# one SLURM job (sbatch), `threads` cores each. Tested on a real one-node SLURM by
# `make test-slurm` (tests/slurm/run_reduced_workflow.sh), which uses this file unchanged.
#
# What you change for your cluster is marked YOURS; the same can be given on the command line,
# e.g. --default-resources slurm_partition=short slurm_account=proj42 mem_mb=2000 runtime=60
# (a command-line --default-resources replaces this whole block: repeat mem_mb and runtime).
executor: slurm
jobs: 200                 # YOURS: the most jobs in the queue at once (your site's limit)
latency-wait: 60          # seconds to wait for outputs on a slow shared file system
retries: 1
rerun-incomplete: true
default-resources:
  slurm_partition: ""     # YOURS: "" = the cluster's default partition (the one `sinfo` stars)
  slurm_account: ""       # YOURS: "" = none, or the one of your recent jobs (sacct)
  mem_mb: 2000            # YOURS if your nodes are small: memory per job (sbatch --mem)
  runtime: 60             # minutes per job (sbatch -t)
set-resources:            # YOURS per rule, for larger scenes (d = 1 mm plates, 3D)
  simulate:
    mem_mb: 4000
    runtime: 120
