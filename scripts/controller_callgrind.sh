#!/usr/bin/env bash
# Instructions per step of the exported firmware controller (float, built for the host as
# in tests/firmware), counted with valgrind --tool=callgrind, in balance and in swing-up
# mode: Ir(2N steps) − Ir(N steps), divided by N, so that start-up, the walk to upright and
# the catch cancel out. Also per function (inclusive), the same difference.
#
#   scripts/controller_callgrind.sh [BUILD_DIR] [N]      (defaults: build, 1000)
#
# Needs the target furuta_controller_steps (cmake --build BUILD_DIR --target
# furuta_controller_steps) and valgrind.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
n=${2:-1000}
exe=$build/tests/firmware/furuta_controller_steps
[[ -x $exe ]] || { echo "$exe not found: cmake --build $build --target furuta_controller_steps" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "valgrind not found" >&2; exit 2; }
command -v callgrind_annotate >/dev/null || { echo "callgrind_annotate not found" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# run MODE STEPS: total Ir to stdout; per-function inclusive Ir in $tmp/MODE.STEPS.functions
run() {
  local out=$tmp/$1.$2
  valgrind --tool=callgrind --callgrind-out-file="$out.cg" "$exe" "$1" "$2" >"$out.stdout" 2>"$out.log" ||
    { cat "$out.log" "$out.stdout" >&2; echo "furuta_controller_steps $1 $2 failed" >&2; exit 1; }
  callgrind_annotate --inclusive=yes --threshold=100 "$out.cg" 2>/dev/null |
    awk '/^ *[0-9,]+ +\([ 0-9.]+%\) +/ && !/PROGRAM TOTALS/ {
           ir = $1; gsub(",", "", ir); line = $0
           sub(/^ *[0-9,]+ +\([ 0-9.]+%\) +/, "", line)  # "file:function [object]"
           sub(/ \[[^]]*\]$/, "", line); sub(/^[^:]*:/, "", line)
           gsub(/\(anonymous namespace\)::/, "", line)
           sub(/\(.*$/, "", line); sub(/^.*::/, "", line)
           if (line != "" && line !~ /^0x/) sum[line] += ir }
         END { for (f in sum) print sum[f] "\t" f }' \
      >"$out.functions"
  sed -n 's/^==[0-9]*== Collected : \([0-9]*\)$/\1/p' "$out.log"
}

echo "Instructions per controller step (host x86-64, $(basename "$(command -v "${CXX:-g++}")") build of the float controller, callgrind Ir;"
echo "difference of $n and $((2 * n)) steps, divided by $n)"
for mode in balance swingup; do
  a=$(run $mode "$n")
  b=$(run $mode $((2 * n)))
  printf '%-8s %8.0f instructions per step   (%s)\n' "$mode" \
    "$(awk -v a="$a" -v b="$b" -v n="$n" 'BEGIN { print (b - a) / n }')" \
    "$(cat "$tmp/$mode.$((2 * n)).stdout")"
  # Per function: the same difference, largest first (functions called by step only).
  awk -F'\t' -v n="$n" 'NR == FNR { a[$2] = $1; next }
       { d = ($1 - a[$2]) / n; if (d >= 5) printf "           %8.0f  %s\n", d, $2 }' \
    "$tmp/$mode.$n.functions" "$tmp/$mode.$((2 * n)).functions" |
    grep -v -e ' main$' -e ' 0x' -e 'below main' -e '_start' -e 'run_step' | sort -k1,1nr | head -10
done
