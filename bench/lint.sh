#!/usr/bin/env bash
# mxlint benchmarks; prints figures (median of REPEAT runs, default 11).
#  1. the whole corpus in one mxlint run, against `xmllint --noout` on the same files;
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

# median_ms CMD...: runs CMD REPEAT times, prints the median wall time in ms with two decimals.
median_ms() {
  local times=() start end
  for ((i = 0; i < repeat; i++)); do
    start=$(date +%s%N)
    "$@" >/dev/null 2>&1 || true
    end=$(date +%s%N)
    times+=($(( (end - start) / 1000 )))
  done
  local m
  m=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$((repeat / 2 + 1))p")
  printf '%d.%02d' $((m / 1000)) $(((m % 1000) / 10))
}

if [ -d "$corpus" ]; then
  mapfile -t files < <(find "$corpus" -name '*.mtlx' | sort)
  printf 'corpus, %d files, one run:\n' "${#files[@]}"
  printf '  mxlint (official libraries):  %s ms\n' "$(median_ms "$mxlint" --no-config --no-default-libraries --library "$corpus/libraries" "$corpus")"
  printf '  mxlint (embedded libraries):  %s ms\n' "$(median_ms "$mxlint" --no-config "$corpus")"
  if command -v xmllint >/dev/null; then
    printf '  xmllint --noout:              %s ms\n' "$(median_ms xmllint --noout "${files[@]}")"
  fi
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
