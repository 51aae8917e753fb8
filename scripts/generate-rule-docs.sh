#!/usr/bin/env bash
# Regenerates docs/rules/ from the rule files (lib/mxkit/lint/rules/*/*.cpp) through a built mxlint.
# tests/unit/test_lint.cpp fails while the committed pages differ from what the rules generate.
#   scripts/generate-rule-docs.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
mxlint="${1:-$here/build}/apps/mxlint"
out="$here/docs/rules"
mkdir -p "$out"
"$mxlint" --list-rules --format markdown -o "$out/README.md"
for family in $("$mxlint" --list-rules | cut -d/ -f1 | sort -u); do
  "$mxlint" --list-rules --format markdown --select "$family" -o "$out/$family.md"
done
echo "wrote $(ls "$out" | wc -l) page(s) to docs/rules/"
