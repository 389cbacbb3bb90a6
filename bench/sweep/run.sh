#!/usr/bin/env bash
# The speed of furuta sweep (docs/benchmarks.md): whole-process wall times of the 10,000-run
# study bench/sweep/balance_10k.yaml on this machine, against baselines run by this script:
#   compiled model + ARKODE explicit RK (the default), 2 threads     <- the configuration measured
#   compiled model + explicit RK, 1 thread                            (the threads' speed-up)
#   interpreted model + explicit RK, 2 threads                        (what compiling buys)
#   interpreted model + CVODE, 2 threads, 1,000 of the runs           (the plant's integrator)
# Each line reports the runs' success count: configurations of the same runs should agree (the
# models and integrators differ in the last digits, not in the outcome); the script says so
# when they do not.
# Usage: bench/sweep/run.sh [FURUTA]   (default build/tools/cli/furuta)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
furuta=${1:-$root/build/tools/cli/furuta}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
study=$root/bench/sweep/balance_10k.yaml
sed 's/^seeds: 1000$/seeds: 100/' "$study" > "$work/balance_1k.yaml"
sed -i "s|^spec: ../../examples|spec: $root/examples|" "$work/balance_1k.yaml"

# run NAME THREADS STUDY ARGS...: wall seconds and successes of one whole process.
run() {
  local name=$1 threads=$2 s=$3; shift 3
  local t0 t1
  t0=$(date +%s.%N)
  "$furuta" sweep "$s" -o "$work/$name" --no-plots --quiet --threads "$threads" "$@"
  t1=$(date +%s.%N)
  local runs successes
  runs=$(($(wc -l < "$work/$name/runs.csv") - 1))
  successes=$(awk -F, 'NR > 1 { s += $6 } END { print s }' "$work/$name/runs.csv")
  awk -v n="$name" -v a="$t0" -v b="$t1" -v r="$runs" -v k="$successes" -v c="$threads" \
    'BEGIN { w = b - a; printf "%-28s %6d runs %8.1f s %8.1f runs/s %6.0fx real time per core  %d successes\n", n, r, w, r / w, r * 10 / w / c, k }'
  echo "$name $runs $(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }') $successes" >> "$work/results"
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
run compiled_erk_2threads 2 "$study" --model compiled
run compiled_erk_1thread 1 "$study" --model compiled
run interpreted_erk_2threads 2 "$study" --model interpreted
sed 's/^integrator: .*//' "$work/balance_1k.yaml" > "$work/cvode.yaml"
echo "integrator: cvode" >> "$work/cvode.yaml"
run compiled_erk_1k 2 "$work/balance_1k.yaml" --model compiled
run interpreted_cvode_1k 2 "$work/cvode.yaml" --model interpreted
awk '{ rate[$1] = $2 / $3; k[$1] = $4 }
     END {
       printf "ratios (runs/s against the baseline in this script):\n"
       printf "  2 threads vs 1:                  %.2fx\n", rate["compiled_erk_2threads"] / rate["compiled_erk_1thread"]
       printf "  compiled vs interpreted model:    %.2fx\n", rate["compiled_erk_2threads"] / rate["interpreted_erk_2threads"]
       printf "  explicit RK + compiled vs CVODE + interpreted (1,000 runs): %.2fx\n", rate["compiled_erk_1k"] / rate["interpreted_cvode_1k"]
       if (k["compiled_erk_2threads"] != k["compiled_erk_1thread"] || k["compiled_erk_2threads"] != k["interpreted_erk_2threads"] ||
           k["compiled_erk_1k"] != k["interpreted_cvode_1k"]) print "note: the success counts differ between configurations (borderline runs)"
     }' "$work/results"
