# A stand-in "cluster" on this machine, to prove the jobs are cluster-ready (tests/test_workflow.py):
# the cluster-generic executor submits every job through submit.sh, which runs it detached and
# prints a job id; status.sh reports running / success / failed from the job's exit code.
executor: cluster-generic
cluster-generic-submit-cmd: "workflow/profiles/local-cluster/submit.sh"
cluster-generic-status-cmd: "workflow/profiles/local-cluster/status.sh"
seconds-between-status-checks: 1
jobs: 2
latency-wait: 5
# Six simulations per submission: a submitted job pays about 6 s to start Snakemake and import
# the engine, more than a CI-sized simulation takes (measured 2026-12-17: 57 simulate jobs of
# 8-9 s each in the reduced workflow). A group job runs its members one after another.
groups:
  - simulate=sims
group-components:
  - sims=6
