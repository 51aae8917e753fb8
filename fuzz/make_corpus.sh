#!/usr/bin/env bash
# Builds the seed corpora for the fuzz targets in OUT (default build-fuzz/fuzz-corpus), from tests/data and
# the shared MaterialX corpus (MXKIT_CORPUS_DIR, default ../shared/corpus). Nothing here is committed: the
# seeds are copied at run time.
set -euo pipefail
SOURCE=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$SOURCE/build-fuzz/fuzz-corpus}
CORPUS=${MXKIT_CORPUS_DIR:-$SOURCE/../shared/corpus}
MAX_BYTES=32768  # the targets run with -max_len=32768; larger seeds would be cut anyway
rm -rf "$OUT"
mkdir -p "$OUT"/{reader,value,xinclude,compile,lint}

# Documents: the project's test data and examples, and the official libraries and test suite.
docs=()
while IFS= read -r -d '' f; do docs+=("$f"); done < <(
  find "$SOURCE/tests/data" "$SOURCE/examples" "$SOURCE/libraries" "$CORPUS/materialx" -name '*.mtlx' \
    -size -${MAX_BYTES}c -print0 2>/dev/null | LC_ALL=C sort -z)
i=0
for f in "${docs[@]}"; do
  i=$((i + 1))
  for t in reader compile lint; do cp "$f" "$OUT/$t/doc$i.mtlx"; done
done

# Values: one byte choosing the type (its index in fuzz_value.cpp's list), then the text.
v=0
value() { v=$((v + 1)); { printf "\\$(printf '%03o' "$1")"; printf '%s' "$2"; } >"$OUT/value/v$v"; }
value 0 "0.5"; value 0 "-1e-38"; value 0 " 3 "; value 0 "nan"; value 1 "42"; value 1 "-2147483648"
value 2 "true"; value 2 "false"; value 3 "hello"; value 4 "textures/grid.<UDIM>.png"; value 6 "0.1, 0.2, 0.3"
value 7 "1,1,1,1"; value 8 "0.5,0.5"; value 9 "1, 2, 3"; value 10 "0,0,0,1"; value 11 "1,0,0, 0,1,0, 0,0,1"
value 12 "1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1"; value 13 "0.1, 0.2, 0.3"; value 14 "1, 2, 3"
value 15 "true, false"; value 16 "a, b\\, c, d\\;e"; value 17 "0.1,0.2,0.3, 0.4,0.5,0.6"; value 19 "0,0, 1,1"
value 27 "{1; 0.2, 0.3; text}"; value 27 "{0.0,1.0}"; value 27 "{\\;\\{\\}\\\\}"; value 23 ""

# XInclude trees: four files separated by lines '----' (see fuzz_xinclude.cpp).
x=0
tree() { x=$((x + 1)); printf '%s\n----\n%s\n----\n%s\n----\n%s' "$1" "$2" "$3" "$4" >"$OUT/xinclude/t$x"; }
head='<?xml version="1.0"?>'
m() { printf '%s\n<materialx version="1.39" xmlns:xi="http://www.w3.org/2001/XInclude">\n%s\n</materialx>' "$head" "$1"; }
nd='<nodedef name="ND_n" node="n"><output name="out" type="float"/></nodedef>'
tree "$(m '<xi:include href="b.mtlx"/>')" "$(m "$nd")" "$(m '')" "$(m '')"
tree "$(m '<xi:include href="b.mtlx"/>')" "$(m '<xi:include href="a.mtlx"/>')" "$(m '')" "$(m '')"
tree "$(m '<xi:include href="a.mtlx"/>')" "$(m '')" "$(m '')" "$(m '')"
tree "$(m '<xi:include href="sub/c.mtlx"/>')" "$(m "$nd")" "$(m '<xi:include href="../b.mtlx"/><xi:include href="d.mtlx"/>')" "$(m "$nd")"
tree "$(m '<xi:include href="d.mtlx"/><xi:include href="b.mtlx"/>')" "$(m '<xi:include href="d.mtlx"/>')" "$(m '')" "$(m '<xi:include href="../a.mtlx"/>')"
tree "$(m '<xi:include href="nowhere.mtlx"/><xi:include href="sub"/><xi:include href=""/>')" "" "garbage" "$(m '')"
tree "$(printf '%s\n<materialx version="1.39" colorspace="lin_rec709" namespace="ns">\n<xi:include href="b.mtlx"/>\n</materialx>' "$head")" "$(m "$nd")" "" ""
for f in "$SOURCE"/tests/data/read/*.mtlx; do
  tree "$(cat "$f")" "$(m '<xi:include href="a.mtlx"/>')" "$(m '')" "$(m '')"
done
echo "seed corpus in $OUT: $(ls "$OUT/reader" | wc -l) documents, $(ls "$OUT/value" | wc -l) values, $(ls "$OUT/xinclude" | wc -l) include trees"
