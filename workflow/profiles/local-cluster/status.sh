#!/usr/bin/env bash
# Status of a job submitted by submit.sh: running, success or failed.
dir="${TMPDIR:-/tmp}/dlsm-local-cluster"
rc_file="$dir/$1.rc"
if [ ! -f "$rc_file" ]; then echo running; exit 0; fi
if [ "$(cat "$rc_file")" = "0" ]; then echo success; else echo failed; fi
