#!/usr/bin/env bash
# mxlint benchmarks; prints figures (median of REPEAT runs, default 11).
#  1. the whole corpus in one mxlint run, against `xmllint --noout` on the same files (in turns), target <= 1.5x;
#  2. one small file, cold (a new process that loads the embedded libraries), target <= 15 ms;
#  3. a generated 20,000-node document against a 2,000-node one, target <= 12x.
# Usage: bench/lint.sh [BUILD_DIR] [CORPUS_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
corpus=${2:-$here/../../shared/corpus/materialx}
repeat=${REPEAT:-11}
mxlint="$build/apps/mxlint"
work=$(mktemp -d "${TMPDIR:-/tmp}/mxlint-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT

# median_ms CMD...: runs CMD REPEAT times as new processes (mxkit_bench_timeit, no shell in the loop),
# prints the median wall time in ms.
timeit="$build/bench/mxkit_bench_timeit"
[ -x "$timeit" ] || { echo "build $timeit first (ninja -C $build mxkit_bench_timeit)" >&2; exit 2; }
median_ms() {
  "$timeit" "$repeat" "$@" | awk '{ print $5 }'
}

if [ -d "$corpus" ]; then
  mapfile -t files < <(find "$corpus" -name '*.mtlx' | sort)
  printf 'corpus, %d files, one run:\n' "${#files[@]}"
  # against_xmllint LABEL MXLINT-ARGS...: mxlint and `xmllint --noout` on the same files, in turns; the
  # ratio is the median of the two's times in the same turn (the target: at most 1.5).
  against_xmllint() {
    local label=$1; shift
    if command -v xmllint >/dev/null; then
      "$timeit" "$repeat" "$mxlint" "$@" --vs xmllint --noout "${files[@]}" |
        awk -v label="$label" 'NR == 1 { m = $5 } NR == 2 { x = $5 } NR == 3 { r = $3 }
          END { printf "  %-30s %7s ms, xmllint %7s ms: ratio %s (target <= 1.5)\n", label, m, x, r }'
    else
      printf '  %-30s %7s ms (no xmllint here to compare with)\n' "$label" "$(median_ms "$mxlint" "$@")"
    fi
  }
  # mxlint lints files on every core by default (--threads 0); one thread is the like-for-like figure.
  against_xmllint 'mxlint (embedded libraries):' --no-config "$corpus"
  against_xmllint 'mxlint (embedded, 1 thread):' --no-config --threads 1 "$corpus"
  # The corpus keeps MaterialX's libraries under materialx/libraries (its README); older layouts at the top.
  official="$corpus/materialx/libraries"
  [ -d "$official" ] || official="$corpus/libraries"
  against_xmllint 'mxlint (official libraries):' --no-config --no-default-libraries --library "$official" "$corpus"
fi

small="$here/../tests/data/lint/spec/duplicate-name.mtlx"
printf 'one small file, cold, embedded libraries: %s ms (target <= 15)\n' "$(median_ms "$mxlint" --no-config "$small")"
printf 'one small file, cold, no libraries:       %s ms\n' "$(median_ms "$mxlint" --no-config --no-default-libraries "$small")"

# A nodegraph of N nodes: chains of 10 add nodes, each fed by the previous one and an interface input.
generate() {
  local n=$1 out=$2
  {
    printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <nodegraph name="NG_big">\n'
    printf '    <input name="offset" type="float" value="0.5"/>\n'
    for ((i = 0; i < n; i++)); do
      if ((i % 10 == 0)); then
        printf '    <add name="n%d" type="float">\n      <input name="in1" type="float" value="1"/>\n' "$i"
      else
        printf '    <add name="n%d" type="float">\n      <input name="in1" type="float" nodename="n%d"/>\n' "$i" $((i - 1))
      fi
      printf '      <input name="in2" type="float" interfacename="offset"/>\n    </add>\n'
    done
    printf '    <output name="out" type="float" nodename="n%d"/>\n  </nodegraph>\n</materialx>\n' $((n - 1))
  } > "$out"
}
generate 2000 "$work/n2000.mtlx"
generate 20000 "$work/n20000.mtlx"
small_ms=$(median_ms "$mxlint" --no-config "$work/n2000.mtlx")
big_ms=$(median_ms "$mxlint" --no-config "$work/n20000.mtlx")
printf '2,000-node document:  %s ms\n20,000-node document: %s ms\n' "$small_ms" "$big_ms"
awk -v a="$small_ms" -v b="$big_ms" 'BEGIN { printf "ratio: %.1fx (target <= 12x)\n", b / a }'
