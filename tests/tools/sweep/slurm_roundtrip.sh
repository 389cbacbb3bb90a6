#!/bin/bash
# Round trip of `furuta sweep` through a Slurm job array on a one-node cluster on this machine.
#
#   slurm_roundtrip.sh FURUTA STUDY WORKDIR
#
# FURUTA is the furuta binary, STUDY a study file, WORKDIR a scratch directory (its subdirectories
# slurm/, munge/, local*/, cluster*/ and long.yaml are laid anew). The test
#   1. installs Debian's slurm-wlm and munge when missing (as root; otherwise it is skipped);
#   2. starts its own munged (own key, socket under WORKDIR/munge) and slurmctld + slurmd for one
#      node on localhost from WORKDIR/slurm/slurm.conf (SLURM_CONF for the commands, -f for the
#      daemons; ports of its own; state, spool, logs and pid files under WORKDIR/slurm) and waits
#      until sinfo shows the node idle;
#   3. runs the study locally into WORKDIR/local, the reference;
#   4. writes the job-array script with `furuta sweep STUDY --slurm --array-size 4`, submits it,
#      waits for the array, merges, and compares runs.csv and runs.json with the reference (cmp);
#   5. the same study with runs LONG_SCALE times as long (WORKDIR/long.yaml, so that an element
#      lasts long enough to be cancelled while it runs), locally into WORKDIR/local-long, then as
#      an array into WORKDIR/cluster-killed: cancels element 2 as soon as it runs, checks that
#      `furuta sweep merge` then refuses (exit 2, naming shard 2, no runs.csv left), resubmits
#      element 2 alone (it resumes its journal), merges and compares with WORKDIR/local-long.
# It stops the daemons it started by their pid files (trap EXIT). Exit 0 when every check passed,
# 1 on a failed check, 77 when the test cannot run here (skipped).
set -u
umask 022

# shellcheck source=roundtrip_lib.sh
. "$(dirname "$(realpath "$0")")/roundtrip_lib.sh"
roundtrip_args "$@"
ARRAY=4         # array size of the round trip
KILLED=2        # the element cancelled while running
LONG_SCALE=300  # the cancelled array's runs last this many times the study's
# Every wait ends by this deadline, before CTest's TIMEOUT (600 s) would kill the script without
# its EXIT trap and leave the daemons running.
DEADLINE=$(($(date +%s) + 540))
left() { echo $((DEADLINE - $(date +%s))); }


[ -x "$FURUTA" ] || fail "$FURUTA: not an executable"
[ -f "$STUDY" ] || fail "$STUDY: no such study file"

# --- 1. Slurm and MUNGE --------------------------------------------------------------------------
need_install=0
for c in slurmctld slurmd sbatch squeue sinfo scancel scontrol munged; do
  command -v "$c" >/dev/null 2>&1 || need_install=1
done
if [ $need_install = 1 ]; then
  [ "$(id -u)" = 0 ] || skip "Slurm or MUNGE is missing and installing them needs root"
  command -v apt-get >/dev/null 2>&1 || skip "Slurm or MUNGE is missing and there is no apt-get"
  note "installing slurm-wlm and munge"
  export DEBIAN_FRONTEND=noninteractive
  if ! apt-get install -y --no-install-recommends slurm-wlm munge >"$WORKDIR/apt.log" 2>&1; then
    apt-get update >>"$WORKDIR/apt.log" 2>&1
    apt-get install -y --no-install-recommends slurm-wlm munge >>"$WORKDIR/apt.log" 2>&1 \
      || skip "apt-get install slurm-wlm munge failed (see $WORKDIR/apt.log)"
  fi
fi
# Slurm's daemons run here as root (SlurmUser=root): they could not run the jobs of another user
# otherwise, and a one-node test cluster has no slurm account to run as.
[ "$(id -u)" = 0 ] || skip "the test cluster's daemons run as root, and this is not root"

SL=$WORKDIR/slurm
MU=$WORKDIR/munge
# Daemons left by an earlier run of this test that was killed (a CTest timeout gives no EXIT
# trap): stopped by their pid files, when the process is still the one started on WORKDIR; the
# jobs of that cluster first (slurmd's end leaves them running).
ours() { tr '\0' ' ' <"/proc/$1/cmdline" 2>/dev/null | grep -qF "$WORKDIR/"; }
if [ -f "$SL/slurmctld.pid" ] && ours "$(cat "$SL/slurmctld.pid")"; then
  old=$(SLURM_CONF=$SL/slurm.conf squeue -h -o %A 2>/dev/null)
  if [ -n "$old" ]; then
    note "cancelling the jobs of an earlier run: $(echo $old)"
    # shellcheck disable=SC2086
    SLURM_CONF=$SL/slurm.conf scancel $old
    for _ in $(seq 30); do
      [ -z "$(SLURM_CONF=$SL/slurm.conf squeue -h -o %A 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
fi
for f in "$SL/slurmd.pid" "$SL/slurmctld.pid" "$MU/munged.pid"; do
  [ -f "$f" ] || continue
  pid=$(cat "$f")
  if [ -n "$pid" ] && ours "$pid"; then
    note "stopping $pid left by an earlier run ($f)"
    kill -TERM "$pid"
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  fi
done
rm -rf "$SL" "$MU" "$WORKDIR/local" "$WORKDIR/cluster" "$WORKDIR/local-long" \
  "$WORKDIR/cluster-killed"
mkdir -p "$SL/state" "$SL/spool" "$SL/log" "$MU" || fail "cannot create $SL and $MU"
chmod 0755 "$MU" # munged wants its socket directory searchable by all

started_munged=0
JOBS=""    # the jobs submitted, cancelled on the way out (stopping slurmd leaves them running)
stop_daemons() {
  local f pid j
  if [ -n "$JOBS" ] && [ -f "$SL/slurmctld.pid" ]; then
    for j in $JOBS; do scancel "$j" 2>/dev/null; done
    for _ in $(seq 30); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  for f in "$SL/slurmd.pid" "$SL/slurmctld.pid"; do
    [ -f "$f" ] || continue
    pid=$(cat "$f")
    [ -n "$pid" ] && kill -TERM "$pid" 2>/dev/null
  done
  for f in "$SL/slurmd.pid" "$SL/slurmctld.pid"; do
    [ -f "$f" ] || continue
    pid=$(cat "$f")
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
  done
  if [ $started_munged = 1 ] && [ -f "$MU/munged.pid" ]; then
    pid=$(cat "$MU/munged.pid")
    [ -n "$pid" ] && kill -TERM "$pid" 2>/dev/null
  fi
}
trap stop_daemons EXIT
trap 'fail "interrupted by a signal"' INT TERM HUP
# Variables of a Slurm job around this test (ctest run inside an allocation) would be taken by
# sbatch and squeue as the test cluster's.
for v in $(env | sed -n 's/^\(SLURM_[A-Za-z0-9_]*\)=.*/\1/p'); do unset "$v"; done

# MUNGE: a daemon of the test's own on a socket under WORKDIR, with a key of its own, so that
# neither the machine's munged (if any) nor its key is touched.
KEY=$MU/munge.key
if [ ! -f "$KEY" ]; then
  if command -v mungekey >/dev/null 2>&1; then
    mungekey --create --keyfile="$KEY" >/dev/null 2>&1
  fi
  [ -f "$KEY" ] || dd if=/dev/urandom of="$KEY" bs=1024 count=1 status=none
  chmod 0600 "$KEY"
fi
SOCK=$MU/munge.socket.2
munged --socket="$SOCK" --key-file="$KEY" --log-file="$MU/munged.log" \
  --pid-file="$MU/munged.pid" --seed-file="$MU/munged.seed" >"$MU/munged.out" 2>&1 \
  || skip "munged does not start: $(cat "$MU/munged.out")"
started_munged=1
munge --socket="$SOCK" -n | unmunge --socket="$SOCK" >/dev/null 2>&1 \
  || skip "munged started but does not encode/decode credentials (see $MU/munged.log)"

# Ports: two adjacent ones not listened on now, away from Slurm's defaults 6817/6818.
port_free() { ! ss -Hltn "sport = :$1" 2>/dev/null | grep -q .; }
CTLD_PORT=""
for base in $(seq $((17000 + $$ % 400 * 10)) 10 21000) $(seq 17000 10 21000); do
  if port_free "$base" && port_free $((base + 1)); then CTLD_PORT=$base; break; fi
done
[ -n "$CTLD_PORT" ] || skip "no two free ports between 17000 and 21000"
SLURMD_PORT=$((CTLD_PORT + 1))

HOST=$(hostname -s)
CPUS=$(nproc)
MEM_MB=$(free -m | awk '/^Mem:/ { print $2 }')
REAL_MEM=$((MEM_MB * 9 / 10))   # a little under the total: slurmd drains a node that has less
export SLURM_CONF=$SL/slurm.conf
cat >"$SLURM_CONF" <<EOF
# One-node test cluster of tests/tools/sweep/slurm_roundtrip.sh; everything under $SL.
ClusterName=furutatest
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCK
StateSaveLocation=$SL/state
SlurmdSpoolDir=$SL/spool
SlurmctldPidFile=$SL/slurmctld.pid
SlurmdPidFile=$SL/slurmd.pid
SlurmctldLogFile=$SL/log/slurmctld.log
SlurmdLogFile=$SL/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
KillWait=10
MailProg=/bin/true
MinJobAge=600
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$REAL_MEM State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF

logs() { tail -3 "$SL/log/$1.out" "$SL/log/$1.log" 2>/dev/null; }
slurmctld -f "$SLURM_CONF" -i >"$SL/log/slurmctld.out" 2>&1 \
  || skip "slurmctld does not start: $(logs slurmctld)"
slurmd -f "$SLURM_CONF" >"$SL/log/slurmd.out" 2>&1 || skip "slurmd does not start: $(logs slurmd)"

note "waiting for node $HOST to be idle (ports $CTLD_PORT/$SLURMD_PORT)"
state=""
for _ in $(seq 60); do
  state=$(sinfo -h -n "$HOST" -o %T 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || skip "node $HOST is not idle after 60 s (sinfo says '$state'); see $SL/log"
note "node $HOST idle: $CPUS CPUs, RealMemory=$REAL_MEM MB"

# --- helpers -------------------------------------------------------------------------------------
# wait_gone JOBID: polls squeue until the job (all its array elements) has left the queue.
wait_gone() {
  while [ -n "$(squeue -h -j "$1" -o %i 2>/dev/null)" ]; do
    [ "$(left)" -gt 0 ] || { squeue -j "$1"; fail "job $1 still queued at the test's deadline"; }
    sleep 0.5
  done
}
# element_state JOBID ELEMENT: the element's JobState as scontrol reports it.
element_state() {
  scontrol -o show job "$1_$2" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1
}
# submit SCRIPT [sbatch options]: submits, sets JOB_ID and records the job in JOBS.
submit() {
  local script=$1 out
  shift
  out=$(sbatch --parsable "$@" "$script" 2>&1) || fail "sbatch $* $script: $out"
  JOB_ID=${out%%;*}
  JOBS="$JOBS $JOB_ID"
}
# write_script STUDY DIR: `furuta sweep STUDY --slurm` into DIR; checks the script's array line.
write_script() {
  local study=$1
  shift
  "$FURUTA" sweep "$study" --slurm --array-size $ARRAY -o "$1" >"$1.slurm-out" 2>&1 \
    || fail "furuta sweep --slurm -o $1: $(cat "$1.slurm-out")"
  [ -f "$1/sweep.sbatch" ] || fail "furuta sweep --slurm wrote no $1/sweep.sbatch"
  grep -q "^#SBATCH --array=0-$((ARRAY - 1))\$" "$1/sweep.sbatch" \
    || fail "$1/sweep.sbatch has no '#SBATCH --array=0-$((ARRAY - 1))' line"
  grep -q "sbatch" "$1.slurm-out" || fail "furuta sweep --slurm did not print the sbatch command"
  grep -q "merge" "$1.slurm-out" || fail "furuta sweep --slurm did not print the merge command"
}

# --- 3. the local reference ----------------------------------------------------------------------
t0=$(date +%s.%N)
local_run "$STUDY" local "$(left)"
note "local run: $(elapsed "$t0") s"

# --- 4. the whole array --------------------------------------------------------------------------
C=$WORKDIR/cluster
mkdir -p "$C"
write_script "$STUDY" "$C"
t0=$(date +%s.%N)
submit "$C/sweep.sbatch"
JOB=$JOB_ID
note "array job $JOB submitted"
wait_gone "$JOB"
note "array of $ARRAY done: $(elapsed "$t0") s"
for ((i = 0; i < ARRAY; i++)); do
  s=$(element_state "$JOB" $i)
  [ "$s" = COMPLETED ] || fail "element $i of job $JOB ended $s (log: $C/slurm/shard-$i.log)"
done
"$FURUTA" sweep merge "$C" >"$C.merge-out" 2>&1 || fail "merge $C: $(cat "$C.merge-out")"
same_as "$WORKDIR/local" "$C"

# --- 5. an element cancelled while running, then resubmitted alone --------------------------------
LONG=$WORKDIR/long.yaml
long_study "$STUDY" "$LONG" $LONG_SCALE
t0=$(date +%s.%N)
local_run "$LONG" local-long "$(left)"
note "local run of the study with runs $LONG_SCALE times as long: $(elapsed "$t0") s"
K=$WORKDIR/cluster-killed
mkdir -p "$K"
write_script "$LONG" "$K"
t0=$(date +%s.%N)
submit "$K/sweep.sbatch"
JOB=$JOB_ID
note "array job $JOB submitted; element $KILLED is cancelled as soon as it runs"
s=""
while [ "$(left)" -gt 0 ]; do
  s=$(squeue -h -j "${JOB}_$KILLED" -o %T 2>/dev/null)
  [ "$s" = RUNNING ] && break
  [ -z "$s" ] && break # left the queue before it was seen running
  sleep 0.05
done
cancelled=0
if [ "$s" = RUNNING ]; then
  sleep 0.5 # let it finish some runs, so that its journal has something to resume
  scancel "${JOB}_$KILLED" || fail "scancel ${JOB}_$KILLED"
  cancelled=1
fi
wait_gone "$JOB"
s=$(element_state "$JOB" $KILLED)
if [ $cancelled = 1 ] && [ "$s" = CANCELLED ]; then
  note "element $KILLED cancelled while running"
  P=$K/shards/shard-$KILLED-of-$ARRAY.partial.csv
  if [ -f "$P" ]; then
    note "its journal $P holds $(wc -l <"$P") line(s)"
  else
    note "it left no journal $P (cancelled before its first run finished)"
  fi
  "$FURUTA" sweep merge "$K" >"$K.merge-out" 2>&1
  rc=$?
  [ $rc = 2 ] \
    || fail "merge with element $KILLED cancelled: exit $rc, expected 2: $(cat "$K.merge-out")"
  grep -q "shard-$KILLED-of-$ARRAY\|shard $KILLED\b\|$KILLED/$ARRAY" "$K.merge-out" \
    || fail "merge's refusal does not name shard $KILLED: $(cat "$K.merge-out")"
  [ ! -e "$K/runs.csv" ] || fail "merge refused but left $K/runs.csv"
  note "merge refused (exit 2): $(head -1 "$K.merge-out")"
  # --open-mode=append: the resubmitted element writes on after the cancelled one's log.
  submit "$K/sweep.sbatch" --array=$KILLED --open-mode=append
  JOB2=$JOB_ID
  note "element $KILLED resubmitted as job $JOB2"
  wait_gone "$JOB2"
  s=$(element_state "$JOB2" $KILLED)
  [ "$s" = COMPLETED ] \
    || fail "resubmitted element $KILLED ended $s (log: $K/slurm/shard-$KILLED.log)"
else
  note "element $KILLED ended $s before it could be cancelled; nothing to resubmit"
  [ "$s" = COMPLETED ] || fail "element $KILLED of job $JOB ended $s"
fi
for ((i = 0; i < ARRAY; i++)); do
  [ $i = $KILLED ] && continue
  s=$(element_state "$JOB" $i)
  [ "$s" = COMPLETED ] || fail "element $i of job $JOB ended $s (log: $K/slurm/shard-$i.log)"
done
"$FURUTA" sweep merge "$K" >"$K.merge-out" 2>&1 || fail "merge $K: $(cat "$K.merge-out")"
note "cancelled array, resubmission included: $(elapsed "$t0") s"
same_as "$WORKDIR/local-long" "$K"
echo "PASSED: slurm round trip"
exit 0
