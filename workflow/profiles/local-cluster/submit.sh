#!/usr/bin/env bash
# Submit a Snakemake job script: run it detached, record its exit code, print a job id.
set -euo pipefail
jobscript="$1"
dir="${TMPDIR:-/tmp}/dlsm-local-cluster"
mkdir -p "$dir"
id="job$$_$RANDOM"
nohup bash -c "bash '$jobscript' > '$dir/$id.out' 2>&1; echo \$? > '$dir/$id.rc'" > /dev/null 2>&1 &
echo "$id"
