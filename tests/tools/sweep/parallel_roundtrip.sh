#!/bin/bash
# Round trip of `furuta sweep` through GNU parallel: shards run as separate processes, merged.
#
#   parallel_roundtrip.sh FURUTA STUDY WORKDIR
#
# FURUTA is the furuta binary, STUDY a study file, WORKDIR a scratch directory (its subdirectories
# local/, parallel/, long.yaml, local-long/ and killed/ are laid anew). The test
#   1. installs Debian's `parallel` when missing (as root; otherwise it is skipped);
#   2. runs the study locally into WORKDIR/local, the reference;
#   3. runs its 5 shards with `parallel -j 2 FURUTA sweep STUDY --shard {}/5 --resume --quiet`,
#      merges them and compares runs.csv and runs.json with the reference (cmp);
#   4. the same study with runs LONG_SCALE times as long (WORKDIR/long.yaml, so that a shard
#      lasts long enough to be interrupted), locally into WORKDIR/local-long, then into
#      WORKDIR/killed: starts shard 2 alone, interrupts it (SIGINT to its process group, as
#      Ctrl-C) after 0.5 s and checks that it exits 130; runs the other four with parallel;
#      checks that `furuta sweep merge` then refuses (exit 2, naming shard 2, no runs.csv left);
#      resumes shard 2 with --resume, merges and compares with WORKDIR/local-long.
# Exit 0 when every check passed, 1 on a failed check, 77 when the test cannot run here (skipped).
set -u
umask 022

# shellcheck source=roundtrip_lib.sh
. "$(dirname "$(realpath "$0")")/roundtrip_lib.sh"
roundtrip_args "$@"
N=5             # shards
KILLED=2        # the shard interrupted mid-run
LONG_SCALE=300  # the interrupted study's runs last this many times the study's

[ -x "$FURUTA" ] || fail "$FURUTA: not an executable"
[ -f "$STUDY" ] || fail "$STUDY: no such study file"

if ! command -v parallel >/dev/null 2>&1; then
  [ "$(id -u)" = 0 ] || skip "GNU parallel is missing and installing it needs root"
  command -v apt-get >/dev/null 2>&1 || skip "GNU parallel is missing and there is no apt-get"
  note "installing parallel"
  export DEBIAN_FRONTEND=noninteractive
  if ! apt-get install -y --no-install-recommends parallel >"$WORKDIR/apt.log" 2>&1; then
    apt-get update >>"$WORKDIR/apt.log" 2>&1
    apt-get install -y --no-install-recommends parallel >>"$WORKDIR/apt.log" 2>&1 \
      || skip "apt-get install parallel failed (see $WORKDIR/apt.log)"
  fi
fi
# Debian's moreutils also has a `parallel`, of another syntax: this test needs GNU's.
parallel --version 2>/dev/null | grep -q "GNU parallel" \
  || skip "$(command -v parallel) is not GNU parallel"

rm -rf "$WORKDIR/local" "$WORKDIR/parallel" "$WORKDIR/local-long" "$WORKDIR/killed"

# shards STUDY DIR SHARD...: the given shards of STUDY into DIR, two at a time.
shards() {
  local study=$1 dir=$2
  shift 2
  parallel --will-cite -j 2 --halt never "$FURUTA" sweep "$study" --shard {}/$N --resume --quiet \
    -o "$dir" ::: "$@" >"$dir.parallel-out" 2>&1
}

# --- the local reference -------------------------------------------------------------------------
t0=$(date +%s.%N)
local_run "$STUDY" local
note "local run: $(elapsed "$t0") s"

# --- all shards ----------------------------------------------------------------------------------
P=$WORKDIR/parallel
mkdir -p "$P"
t0=$(date +%s.%N)
shards "$STUDY" "$P" $(seq 0 $((N - 1))) \
  || fail "parallel: a shard failed: $(tail -5 "$P.parallel-out")"
note "$N shards with parallel -j 2: $(elapsed "$t0") s"
"$FURUTA" sweep merge "$P" >"$P.merge-out" 2>&1 || fail "merge $P: $(cat "$P.merge-out")"
same_as "$WORKDIR/local" "$P"

# --- a shard interrupted mid-run, resumed ---------------------------------------------------------
LONG=$WORKDIR/long.yaml
long_study "$STUDY" "$LONG" $LONG_SCALE
t0=$(date +%s.%N)
local_run "$LONG" local-long
note "local run of the study with runs $LONG_SCALE times as long: $(elapsed "$t0") s"
K=$WORKDIR/killed
mkdir -p "$K"
# Job control on for the background start: the shard gets a process group of its own, and
# without it bash starts background commands with SIGINT ignored.
set -m
ts=$(date +%s.%N)
"$FURUTA" sweep "$LONG" --shard $KILLED/$N --quiet -o "$K" >"$K.shard-out" 2>&1 &
pid=$!
set +m
sleep 0.5
# To its process group, as Ctrl-C at a terminal does (and as Slurm signals every process of a
# job step): the compiler that `--model auto` may be running gets it too.
kill -INT -- -$pid 2>/dev/null
wait $pid
rc=$?
J=$K/shards/shard-$KILLED-of-$N.partial.csv
took=$(elapsed "$ts")
if [ $rc = 0 ]; then
  # Finished before the interrupt came, or ignored it: only the first is fine.
  awk -v t="$took" 'BEGIN { exit !(t < 1.0) }' \
    || fail "shard $KILLED exited 0 $took s after its start although interrupted at 0.5 s"
  note "shard $KILLED finished within 0.5 s, before the interrupt; nothing to resume"
else
  [ $rc = 130 ] || fail "shard $KILLED interrupted: exit $rc, expected 130: $(cat "$K.shard-out")"
  [ ! -e "$K/shards/shard-$KILLED-of-$N.csv" ] \
    || fail "shard $KILLED interrupted, yet its file $K/shards/shard-$KILLED-of-$N.csv exists"
  if [ -f "$J" ]; then
    note "shard $KILLED interrupted (exit 130); its journal holds $(wc -l <"$J") line(s)"
  else
    note "shard $KILLED interrupted (exit 130) before its first run finished: no journal"
  fi
fi
others=()
for ((i = 0; i < N; i++)); do [ $i = $KILLED ] || others+=("$i"); done
shards "$LONG" "$K" "${others[@]}" || fail "parallel: a shard failed: $(tail -5 "$K.parallel-out")"
if [ $rc = 130 ]; then
  "$FURUTA" sweep merge "$K" >"$K.merge-out" 2>&1
  mrc=$?
  [ $mrc = 2 ] \
    || fail "merge with shard $KILLED interrupted: exit $mrc, expected 2: $(cat "$K.merge-out")"
  grep -q "shard-$KILLED-of-$N\|shard $KILLED\b\|$KILLED/$N" "$K.merge-out" \
    || fail "merge's refusal does not name shard $KILLED: $(cat "$K.merge-out")"
  [ ! -e "$K/runs.csv" ] || fail "merge refused but left $K/runs.csv"
  note "merge refused (exit 2): $(head -1 "$K.merge-out")"
  t0=$(date +%s.%N)
  "$FURUTA" sweep "$LONG" --shard $KILLED/$N --resume --quiet -o "$K" >"$K.resume-out" 2>&1 \
    || fail "shard $KILLED --resume: $(tail -5 "$K.resume-out")"
  note "shard $KILLED resumed: $(elapsed "$t0") s"
  [ ! -e "$J" ] || fail "shard $KILLED resumed and finished, yet its journal $J is still there"
fi
"$FURUTA" sweep merge "$K" >"$K.merge-out" 2>&1 || fail "merge $K: $(cat "$K.merge-out")"
same_as "$WORKDIR/local-long" "$K"
echo "PASSED: GNU parallel round trip"
exit 0
