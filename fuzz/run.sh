#!/usr/bin/env bash
# Runs each fuzz target for a fixed number of executions and prints, per target, the executions done, the
# time taken and the findings (crash, leak, timeout and out-of-memory inputs saved in the findings folder).
#   fuzz/run.sh [RUNS] [TARGET...]      RUNS default 100000; TARGETs: reader value xinclude compile lint
# FUZZ_BUILD names the build folder (default build-fuzz, configured with -DMXKIT_FUZZ=ON). FUZZ_SECONDS > 0
# also stops each target after that many seconds. FUZZ_TIMEOUT (default 25) is the wall time in seconds after
# which one input counts as a hang: raise it when the fuzzers share a loaded machine at a low priority, where
# a starved process can take tens of seconds over an input that needs milliseconds (or over the first image
# read, which loads the OpenImageIO plugin: about 2 s under AddressSanitizer). The seed corpus is rebuilt there for each run
# (fuzz/make_corpus.sh, in fuzz-corpus-PID, removed at the end); inputs the fuzzer finds go to
# FUZZ_BUILD/fuzz-work/TARGET and are kept between runs.
set -uo pipefail
SOURCE=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(realpath -m "${FUZZ_BUILD:-$SOURCE/build-fuzz}")
RUNS=${1:-100000}
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(reader value xinclude compile lint)
# Seeds in a folder of this run's own, so that two runs side by side do not rebuild each other's.
SEEDS="$BUILD/fuzz-corpus-$$"
trap 'rm -rf "$SEEDS"' EXIT
"$SOURCE/fuzz/make_corpus.sh" "$SEEDS" >/dev/null
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$SOURCE/tests/lsan.supp}
status=0
printf '%-10s %12s %8s %9s  %s\n' target executions seconds findings folder
for t in "${TARGETS[@]}"; do
  exe="$BUILD/fuzz/fuzz_$t"
  [ -x "$exe" ] || { echo "$t: $exe is not built (cmake -DMXKIT_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14)"; status=2; continue; }
  work="$BUILD/fuzz-work/$t" findings="$BUILD/fuzz-findings/$t"
  mkdir -p "$work" "$findings"
  log="$BUILD/fuzz-findings/$t.log"
  # The xinclude and lint targets touch files: those run from a scratch folder of their own.
  (cd "$findings" && "$exe" -runs="$RUNS" -max_total_time="${FUZZ_SECONDS:-0}" -max_len=32768 -timeout="${FUZZ_TIMEOUT:-25}" -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$findings/" "$work" "$SEEDS/$t") >"$log" 2>&1
  rc=$?
  execs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' | tail -1)
  secs=$(grep -Eo 'Done [0-9]+ runs in [0-9]+ second' "$log" | grep -Eo 'in [0-9]+' | grep -Eo '[0-9]+' | tail -1)
  found=$(find "$findings" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  printf '%-10s %12s %8s %9s  %s\n' "$t" "${execs:-?}" "${secs:-?}" "$found" "$findings"
  if [ "$rc" -ne 0 ] || [ "$found" -gt 0 ]; then
    status=1
    grep -E 'ERROR|SUMMARY|runtime error|==[0-9]+==' "$log" | head -5 | sed 's/^/    /'
  fi
done
exit $status
