#!/usr/bin/env bash
# Times reading the whole corpus in one process with mxkit, against `xmllint --noout` on the same files
# (Debian package libxml2-utils). Both run REPEAT passes; the median pass is reported.
# Usage: bench/read_vs_xmllint.sh [BUILD_DIR] [CORPUS_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
corpus=${2:-$here/../../shared/corpus/materialx}
repeat=${REPEAT:-20}
command -v xmllint >/dev/null || { echo "xmllint not found: apt-get install libxml2-utils" >&2; exit 2; }
[ -d "$corpus" ] || { echo "no corpus at $corpus" >&2; exit 2; }

"$build/bench/mxkit_bench_read" --repeat "$repeat" "$corpus"

mapfile -t files < <(find "$corpus" -name '*.mtlx' | sort)
times=()
for ((i = 0; i < repeat; i++)); do
  start=$(date +%s%N)
  xmllint --noout "${files[@]}" >/dev/null 2>&1 || true  # one corpus file has a raw '<' that xmllint rejects
  end=$(date +%s%N)
  times+=($(( (end - start) / 1000 )))
done
median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$((repeat / 2 + 1))p")
printf 'xmllint --noout: median %d.%02d ms per pass (one process, %d files)\n' $((median / 1000)) $(((median % 1000) / 10)) "${#files[@]}"
