# shellcheck shell=bash
# What slurm_roundtrip.sh and parallel_roundtrip.sh share (sourced).

# roundtrip_args "$@": the scripts' arguments FURUTA STUDY WORKDIR, as absolute paths in
# $FURUTA, $STUDY and $WORKDIR (WORKDIR created).
roundtrip_args() {
  if [ $# -ne 3 ]; then
    echo "usage: $0 FURUTA STUDY WORKDIR" >&2
    exit 2
  fi
  FURUTA=$(realpath "$1")
  STUDY=$(realpath "$2")
  mkdir -p "$3" || exit 1
  WORKDIR=$(realpath "$3")
}

# local_run STUDY NAME [LIMIT]: the reference, `furuta sweep STUDY -o $WORKDIR/NAME` on this
# machine (its output in $WORKDIR/NAME.out), within LIMIT seconds (0 or none: no limit).
local_run() {
  local study=$1 name=$2 limit=${3:-0}
  timeout "$limit" "$FURUTA" sweep "$study" -o "$WORKDIR/$name" --quiet >"$WORKDIR/$name.out" 2>&1 \
    || fail "local run of $study (exit $?): $(tail -5 "$WORKDIR/$name.out")"
}

skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }
note() { echo "-- $*"; }
# elapsed T0: seconds since T0 (a `date +%s.%N`), one decimal.
elapsed() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

# same_as REF DIR: cmp of DIR's runs.csv and runs.json with REF's (the local run's).
same_as() {
  local f
  for f in runs.csv runs.json; do
    cmp "$1/$f" "$2/$f" || fail "$2/$f differs from the local run's ($1/$f)"
  done
  note "$2: runs.csv and runs.json equal the local run's ($1) byte for byte"
}

# long_study STUDY OUT SCALE: writes OUT, the study STUDY with its `duration:` times SCALE and its
# `spec:` made absolute (OUT lives elsewhere). The round trips stop a shard of this one mid-run:
# a shard of a small study is done before an interrupt could reach it.
long_study() {
  local study=$1 out=$2 scale=$3 spec dur
  spec=$(sed -n 's/^spec:[[:space:]]*\([^#[:space:]]*\).*/\1/p' "$study" | tr -d "\"'")
  dur=$(sed -n 's/^duration:[[:space:]]*\([0-9.eE+-]*\).*/\1/p' "$study")
  [ -n "$spec" ] || fail "$study: no 'spec:' line to rewrite for the longer study"
  [ -n "$dur" ] || fail "$study: no plain 'duration:' line to lengthen for the longer study"
  case $spec in /*) ;; *) spec=$(dirname "$study")/$spec ;; esac
  sed -e "s|^spec:.*|spec: $spec|" \
      -e "s|^duration:.*|duration: $(awk -v d="$dur" -v k="$scale" 'BEGIN { print d * k }')|" \
      "$study" >"$out" || fail "cannot write $out"
}
