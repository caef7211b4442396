#!/usr/bin/env bash
# `make test-slurm`: the reduced workflow (config/ci.yaml) through a real SLURM, with the
# profile users run on their cluster (workflow/profiles/slurm) and the SLURM executor plugin.
#
#   1. installs what is missing: Debian's slurmctld, slurmd, slurm-client and munge, and the
#      project's `cluster` extra (snakemake-executor-plugin-slurm) into .venv;
#   2. starts a throwaway one-node SLURM cluster on this machine: its own munge key and socket,
#      a generated slurm.conf, state, spool and logs, all under one temporary folder, on free
#      ports; outside it only a link /etc/slurm/slurm.conf to the generated file, for the run
#      (why: below), and not on a machine that has a SLURM configuration of its own;
#   3. runs Snakemake with `--profile workflow/profiles/slurm` (unmodified: its empty
#      slurm_partition means the cluster's default partition, here `debug`);
#   4. checks Snakemake's exit code, every SLURM job's end state and exit code (the job
#      completion log, one line per job) and the outputs: report.md, claims.csv, every figure;
#   5. on exit, whatever happened: cancels leftover jobs, stops slurmd, slurmctld and munged,
#      removes the link and the temporary folder (KEEP=1 keeps the folder, for a look at the
#      logs; a failed run keeps it too). Installed packages stay installed.
#
# Needs root, or sudo, for the packages and for slurmd (it starts jobs as their user).
# Environment: VENV (default .venv), KEEP=1, SLURM_TEST_TIMEOUT (seconds for the workflow,
# default 3600), SLURM_TEST_CPUS (CPUs of the node, default 2).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$ROOT"
VENV=${VENV:-.venv}
PY="$ROOT/$VENV/bin/python"
CPUS=${SLURM_TEST_CPUS:-2}
TIMEOUT=${SLURM_TEST_TIMEOUT:-3600}

log() { printf '[test-slurm %s] %s\n' "$(date +%H:%M:%S)" "$*"; }
die() { log "FAILED: $*"; exit 1; }

if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
[ -x "$PY" ] || die "no $VENV: run 'make setup' first"

# ---------------------------------------------------------------------------------------------
# 1. What it needs, installed when missing.
# ---------------------------------------------------------------------------------------------
# The daemons and clients from Debian (slurm-wlm is the meta-package of slurmctld + slurmd).
# No slurmdbd/MariaDB: the plugin's status queries fall back to squeue when accounting is off
# (below), and the job completion log gives every job's state and exit code.
missing=()
for pkg in slurmctld slurmd slurm-client munge; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${missing[*]} (apt)"
  # Debian starts a package's service on install where systemd runs; policy-rc.d answering 101
  # stops that, so no system munged/slurmd is left running (or enabled) after this test.
  policy_added=0
  if [ ! -e /usr/sbin/policy-rc.d ]; then
    printf '#!/bin/sh\nexit 101\n' | $SUDO tee /usr/sbin/policy-rc.d >/dev/null
    $SUDO chmod +x /usr/sbin/policy-rc.d
    policy_added=1
  fi
  install_ok=1
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null \
    || { $SUDO apt-get update -q >/dev/null && \
         $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null; } \
    || install_ok=0
  [ $policy_added = 1 ] && $SUDO rm -f /usr/sbin/policy-rc.d
  [ $install_ok = 1 ] || die "apt-get install ${missing[*]}"
  if [ -d /run/systemd/system ]; then
    for unit in munge slurmd slurmctld; do $SUDO systemctl disable "$unit" >/dev/null 2>&1 || true; done
  fi
fi
# The executor plugin: the requirements of the project's `cluster` extra, read from
# pyproject.toml. Installed on their own, not as `pip install -e '.[cluster]'`, which would
# rebuild the package itself (`make setup` has installed it already).
if ! "$PY" -c "import snakemake_executor_plugin_slurm" 2>/dev/null; then
  mapfile -t cluster_reqs < <("$PY" -c 'import tomllib
for r in tomllib.load(open("pyproject.toml", "rb"))["project"]["optional-dependencies"]["cluster"]: print(r)')
  log "installing the cluster extra: ${cluster_reqs[*]}"
  "$PY" -m pip install --quiet "${cluster_reqs[@]}"
fi
log "$(slurmctld -V), $(munged -V 2>&1 | head -1), plugin $("$PY" -c \
  'import importlib.metadata as m; print(m.version("snakemake-executor-plugin-slurm"))')"

# ---------------------------------------------------------------------------------------------
# 2. A throwaway one-node cluster.
# ---------------------------------------------------------------------------------------------
T=$(mktemp -d "${TMPDIR:-/tmp}/dlsm-slurm.XXXXXX")
chmod 755 "$T"     # slurmd and munged check that the folders above their files are not open
mkdir -p "$T"/{etc,munge,state,spool,log,run,results}
chmod 700 "$T/munge"

cleanup() {
  rc=$?
  set +e
  trap - EXIT INT TERM
  log "cleaning up"
  if [ -S "$T/munge/munge.socket" ] && [ -f "$T/run/slurmctld.pid" ]; then
    # Jobs still queued or running (an interrupted workflow) are cancelled first: slurmstepd
    # would otherwise keep their processes after slurmd is gone.
    scancel --full --quiet $(squeue -h -o %i 2>/dev/null) 2>/dev/null
    for _ in $(seq 30); do [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break; sleep 1; done
  fi
  # Stop the daemons by their own pid files (never by name: another SLURM may run here).
  for pidfile in "$T/run/slurmd.pid" "$T/run/slurmctld.pid" "$T/run/munged.pid"; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null
    for _ in $(seq 30); do kill -0 "$pid" 2>/dev/null || break; sleep 0.5; done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null
  done
  # The link at the default path, only if it is ours.
  if [ "${ETC_LINKED:-0}" = 1 ] && [ "$(readlink "$ETC_CONF")" = "$SLURM_CONF" ]; then
    $SUDO rm -f "$ETC_CONF"
  fi
  if [ "${KEEP:-0}" = 1 ]; then log "kept $T"; else rm -rf "$T"; fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

free_port() { "$PY" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# munge: a fresh key and a private socket. SLURM's AuthInfo (below) points its authentication
# and credentials at this socket, so a system munged (if any) is neither needed nor used.
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
munged --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.socket" \
  --pid-file="$T/run/munged.pid" --log-file="$T/log/munged.log" --seed-file="$T/munge/munged.seed" \
  || { cat "$T/log/munged.log" 2>/dev/null; die "munged did not start"; }

NODE=$(hostname -s)
# RealMemory: what the node has (MB), less 5 %; slurmd drains a node that has less than this.
MEM_MB=$(awk '/^MemTotal:/ {printf "%d", $2 / 1024 * 0.95}' /proc/meminfo)
CTLD_PORT=$(free_port)
SLURMD_PORT=$(free_port)
while [ "$SLURMD_PORT" = "$CTLD_PORT" ]; do SLURMD_PORT=$(free_port); done
export SLURM_CONF="$T/etc/slurm.conf"
: > "$T/etc/plugstack.conf"      # no SPANK plugins (not /etc/slurm/plugstack.conf)
cat > "$SLURM_CONF" <<EOF
# Generated by tests/slurm/run_reduced_workflow.sh: a throwaway one-node cluster.
ClusterName=dlsmtest
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/munge.socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
PlugStackConfig=$T/etc/plugstack.conf
# No cgroups in a container: processes tracked through /proc, no task binding, no accounting
# gathering (each of these would need a writable cgroup hierarchy).
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
# No slurmdbd: the job completion log records every job's end state and exit code instead.
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$T/log/jobcomp.log
# Finished jobs stay visible to squeue for an hour: the plugin's status queries use squeue when
# there is no accounting, and it wants MinJobAge well above its status interval.
MinJobAge=3600
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=10
# The node as written here, whatever slurmd detects (sockets and threads of a VM vary).
SlurmdParameters=config_overrides
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=debug Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF

# The configuration must also be at SLURM's default path, /etc/slurm/slurm.conf: inside a job
# the jobstep plugin (snakemake-executor-plugin-slurm-jobstep 0.6) removes every SLURM_*
# variable but the job's identity from the environment of its `srun`, SLURM_CONF included, and
# srun then finds no configuration. A link there, removed on exit; a machine that has its own
# /etc/slurm/slurm.conf is left alone (the test stops: run the workflow on that SLURM instead).
ETC_CONF=/etc/slurm/slurm.conf
if [ -L "$ETC_CONF" ] && [[ "$(readlink "$ETC_CONF")" == */dlsm-slurm.*/etc/slurm.conf ]] \
   && [ ! -e "$ETC_CONF" ]; then
  $SUDO rm -f "$ETC_CONF"        # left by a run of this test that was killed (SIGKILL)
fi
[ -e "$ETC_CONF" ] || [ -L "$ETC_CONF" ] && die "$ETC_CONF exists: this machine has a SLURM of its own"
$SUDO mkdir -p /etc/slurm
$SUDO ln -s "$SLURM_CONF" "$ETC_CONF"
ETC_LINKED=1

log "starting slurmctld and slurmd (node $NODE, $CPUS CPUs, $MEM_MB MB, ports $CTLD_PORT/$SLURMD_PORT)"
slurmctld -c -f "$SLURM_CONF" || { cat "$T/log/slurmctld.log"; die "slurmctld did not start"; }
slurmd -f "$SLURM_CONF" || { cat "$T/log/slurmd.log"; die "slurmd did not start"; }
# The node registers with slurmctld within seconds; jobs are submitted once it is idle.
state=""
for _ in $(seq 60); do
  state=$(sinfo -h -n "$NODE" -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || { sinfo; tail -20 "$T/log/slurmctld.log" "$T/log/slurmd.log"; die "node $NODE is '$state', not idle"; }
sinfo

# A one-line job first: if this fails, the cluster is at fault, not the workflow.
srun -N1 -n1 -t 1 true || { tail -20 "$T/log/slurmd.log"; die "srun true failed"; }

# ---------------------------------------------------------------------------------------------
# 3. The reduced workflow through the SLURM profile.
# ---------------------------------------------------------------------------------------------
# Only what this single-machine test needs differs from the profile, on the command line:
#   outputs under the temporary folder (--config), the plugin's job logs there too
#   (--slurm-logdir), a short first status check (the plugin waits 40 s by default, right for
#   a busy cluster, slow for 80 short jobs), and job status from squeue: this cluster has no
#   accounting database, so sacct (the plugin's choice when it is installed) answers only
#   "Slurm accounting storage is disabled"; squeue still lists finished jobs for MinJobAge.
#   On a real cluster the plugin's default, sacct, is right. Everything else is the profile's.
log "snakemake --profile workflow/profiles/slurm --configfile config/ci.yaml"
start=$(date +%s)
sm_rc=0
PATH="$ROOT/$VENV/bin:$PATH" timeout "$TIMEOUT" "$PY" -m snakemake -s workflow/Snakefile \
  --profile workflow/profiles/slurm --configfile config/ci.yaml \
  --config results="$T/results" figures="$T/results/figures" report="$T/results/report.md" \
  --slurm-logdir "$T/log/jobs" --slurm-init-seconds-before-status-checks 5 --slurm-status-command squeue \
  > "$T/log/snakemake.log" 2>&1 || sm_rc=$?
wall=$(( $(date +%s) - start ))
tail -25 "$T/log/snakemake.log"

# ---------------------------------------------------------------------------------------------
# 4. Checks.
# ---------------------------------------------------------------------------------------------
fail=0
[ "$sm_rc" = 0 ] || { log "snakemake exited with $sm_rc (log: $T/log/snakemake.log)"; fail=1; KEEP=1; }

# Every job SLURM ran, from the job completion log: JobId=... JobName=... JobState=... ExitCode=...
jobcomp="$T/log/jobcomp.log"
[ -s "$jobcomp" ] || { log "no job completion log"; fail=1; touch "$jobcomp"; }
# The srun check above is job 1; the workflow's jobs are the rest.
njobs=$(grep -vc ' Name=true ' "$jobcomp" || true)
nbad=$(grep -v ' Name=true ' "$jobcomp" | grep -vc 'JobState=COMPLETED .*ExitCode=0:0' || true)
partitions=$(grep -v ' Name=true ' "$jobcomp" | sed -n 's/.* Partition=\([^ ]*\) .*/\1/p' | sort -u | tr '\n' ' ')
if [ "$nbad" != 0 ]; then
  log "$nbad SLURM job(s) did not complete with exit code 0:"
  grep -v ' Name=true ' "$jobcomp" | grep -v 'JobState=COMPLETED .*ExitCode=0:0' | cut -c1-300
  fail=1; KEEP=1
fi
# Snakemake's own count of the jobs it submitted (all but the local `all` rule).
expected=$(sed -n 's/^total *\([0-9]*\)$/\1/p' "$T/log/snakemake.log" | head -1)
expected=$(( ${expected:-1} - 1 ))
[ "$njobs" = "$expected" ] || { log "SLURM ran $njobs jobs, Snakemake planned $expected"; fail=1; }

# The outputs: the report, the claims table and every figure PNG that the report shows.
out="$T/results"
for f in report.md claims.csv; do [ -s "$out/$f" ] || { log "missing $f"; fail=1; }; done
if [ -s "$out/report.md" ]; then
  pngs=$(grep -o '[A-Za-z0-9_./-]*\.png' "$out/report.md" | sort -u)
  [ -n "$pngs" ] || { log "the report shows no figure"; fail=1; }
  for p in $pngs; do
    [ -s "$out/$p" ] || [ -s "$out/figures/$(basename "$p")" ] || { log "missing figure $p"; fail=1; }
  done
fi
for p in fig03 fig08 fig09 fig10 fig11 speed_error; do
  [ -s "$out/figures/$p.png" ] || { log "missing figure $p.png"; fail=1; }
done
nfig=$(find "$out/figures" -name '*.png' 2>/dev/null | wc -l)

log "SLURM ran $njobs workflow jobs (partition: ${partitions:-?}), $nbad failed; $nfig figure PNGs; workflow wall time ${wall}s (${SECONDS}s with the cluster's setup); snakemake rc $sm_rc"
[ "$fail" = 0 ] || die "see above"
log "PASSED"
