#!/usr/bin/env bash
# Run the workflow so that running it again resumes it after any interruption, a hard kill
# (SIGKILL, a batch time limit, the OOM killer, a power loss) included. Used by `make paper` and
# `make paper-ci`; arguments are passed to snakemake.
#
# Snakemake leaves its lock (.snakemake/locks) behind when killed outright, and refuses to start
# until it is cleared. Clearing it is safe only when no other instance is running: this script
# holds an exclusive flock on .snakemake/dlsm-run.flock for its whole run, so while it holds it, no
# other run started this way can be alive, and a Snakemake lock found then is stale. (A snakemake
# started by hand does not take the flock: stop it first.) Temporary files of killed jobs are
# removed by the workflow's onstart handler (workflow/Snakefile), under Snakemake's own lock.
set -euo pipefail
SNAKEMAKE=${SNAKEMAKE:-snakemake}
mkdir -p .snakemake
exec 9>.snakemake/dlsm-run.flock
if ! flock --nonblock 9; then
  echo "run_resumable: another workflow run holds .snakemake/dlsm-run.flock; wait for it to finish" >&2
  exit 75
fi
if [ -n "$(ls -A .snakemake/locks 2>/dev/null)" ]; then
  echo "run_resumable: clearing the stale Snakemake lock of an interrupted run" >&2
  "$SNAKEMAKE" -s workflow/Snakefile --unlock --quiet "$@" >/dev/null
fi
# Snakemake's default job rate limit (100/1s) re-runs a scheduling round every second, and each
# round reads the size of every input of every ready job: with a study's analysis waiting on its
# ~900 run files that kept Snakemake's own process at 76 % of a core (py-spy, 2026-12-24). Rounds
# still follow every finished job; the limit below only re-checks once a minute.
"$SNAKEMAKE" -s workflow/Snakefile --rerun-incomplete --max-jobs-per-timespan 10000/1m "$@"
