#!/usr/bin/env bash
# Cold runs of the tools on one small document with the embedded libraries: each run is a new process that
# reads and indexes the libraries. Prints the best and median wall time of RUNS runs.
# Usage: bench/cold_start.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
runs=${RUNS:-20}
doc="$here/../tests/data/eval/graph.mtlx"

timeit="$build/bench/mxkit_bench_timeit"
[ -x "$timeit" ] || { echo "build $timeit first (ninja -C $build mxkit_bench_timeit)" >&2; exit 2; }
# Each sample is a new process timed by mxkit_bench_timeit: a shell loop around `date` would add two
# forks and a shell start (~10 ms here) to every run.
measure() {
  local label=$1
  shift
  printf '%-28s %s\n' "$label" "$("$timeit" "$runs" "$@")"
}

measure "mxeval (small document)" "$build/apps/mxeval" "$doc" g/out
measure "mxlint (small document)" "$build/apps/mxlint" "$doc"
measure "mxlint --version" "$build/apps/mxlint" --version
