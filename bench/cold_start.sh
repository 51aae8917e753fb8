#!/usr/bin/env bash
# Cold runs of the tools on one small document with the embedded libraries: each run is a new process that
# reads and indexes the libraries. Prints the best and median wall time of RUNS runs.
# Usage: bench/cold_start.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
runs=${RUNS:-20}
doc="$here/../tests/data/eval/graph.mtlx"

measure() {
  local label=$1
  shift
  local times=()
  for ((i = 0; i < runs; i++)); do
    local start end
    start=$(date +%s%N)
    "$@" >/dev/null 2>&1 || true
    end=$(date +%s%N)
    times+=($(( (end - start) / 1000 )))
  done
  local sorted
  sorted=$(printf '%s\n' "${times[@]}" | sort -n)
  local best median
  best=$(echo "$sorted" | head -n 1)
  median=$(echo "$sorted" | sed -n "$((runs / 2 + 1))p")
  printf '%-28s best %6.1f ms   median %6.1f ms   (%d runs)\n' "$label" "$(echo "$best / 1000" | bc -l)" "$(echo "$median / 1000" | bc -l)" "$runs"
}

measure "mxeval (small document)" "$build/apps/mxeval" "$doc" g/out
measure "mxlint (small document)" "$build/apps/mxlint" "$doc"
measure "mxlint --version" "$build/apps/mxlint" --version
