# mxlint over the whole shared corpus in one run: no crash, every report format well-formed.
. "$(dirname "$0")/lib.sh"
need_corpus
MX="$CORPUS/materialx"

run "the corpus against the official libraries" mxlint --no-config --no-default-libraries --library "$MX/libraries" "$MX"
[ "$rc" -eq 1 ] && ok || fail "expected exit code 1 (the known findings, tests/corpus/test_lint_corpus.cpp)"
expect_err "[0-9]+ file\(s\) checked, 4 error\(s\)"

run "the corpus against the embedded libraries" mxlint --no-config "$MX"
[ "$rc" -le 1 ] && ok || fail "expected exit code 0 or 1"
expect_err "[0-9]+ file\(s\) checked"

for format in json sarif; do
  run "the corpus as $format" mxlint --no-config --no-default-libraries --library "$MX/libraries" --format $format -o "$WORK/report.$format" "$MX"
  [ "$rc" -le 1 ] && ok || fail "expected exit code 0 or 1"
  python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$WORK/report.$format" && ok || fail "$format report is not JSON"
done
finish
