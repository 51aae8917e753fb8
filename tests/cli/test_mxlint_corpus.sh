# mxlint over the whole shared corpus in one run: no crash, every report format well-formed.
. "$(dirname "$0")/lib.sh"
need_corpus
MX="$CORPUS/materialx"

run "the corpus against the official libraries" mxlint --no-config --no-default-libraries --library "$MX/libraries" "$MX"
[ "$rc" -eq 1 ] && ok || fail "expected exit code 1 (the known findings, tests/corpus/test_lint_corpus.cpp)"
expect_err "[0-9]+ file\(s\) checked, 3 error\(s\)"

run "the corpus against the embedded libraries" mxlint --no-config "$MX"
[ "$rc" -le 1 ] && ok || fail "expected exit code 0 or 1"
expect_err "[0-9]+ file\(s\) checked"

# Files linted at once share the library sets the run builds: the report must not depend on the threads.
run "the corpus, one thread, json" mxlint --no-config --threads 1 --format json "$MX"
one_thread="$out"
run "the corpus, two threads, json: the one-thread report" mxlint --no-config --threads 2 --format json "$MX"
[ -n "$out" ] && [ "$out" = "$one_thread" ] && ok || fail "the two-thread report differs from the one-thread report"

for format in json sarif; do
  run "the corpus as $format" mxlint --no-config --no-default-libraries --library "$MX/libraries" --format $format -o "$WORK/report.$format" "$MX"
  [ "$rc" -le 1 ] && ok || fail "expected exit code 0 or 1"
  python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$WORK/report.$format" && ok || fail "$format report is not JSON"
done
# The naming rules over the official libraries: the names outside the convention that are not baselined
# (docs/lint.md; the Lama nodedefs and the NG_ graphs named after them are, in libraries/naming_exceptions.txt):
# IMP_/IMPL_ prefixes (the Lama ones among them), NG_NG_gltf_image, and the IM_geompropvalue_{string,filename}_*
# implementations of geompropvalueuniform. 34 on the corpus's commit.
run "naming over the official libraries" mxlint --no-config --no-default-libraries --library "$MX/libraries" --select naming "$MX/libraries"
expect_rc 0
[ "$(echo "$out" | grep -c '\[naming/')" -eq 34 ] && ok || fail "expected 34 naming findings, got $(echo "$out" | grep -c '\[naming/')"
expect_out "'NG_NG_gltf_image_color3_color3_1_0' .*it should be 'NG_gltf_image_color3_color3_1_0'"
expect_out "'IM_geompropvalue_string_genglsl' .*node 'geompropvalueuniform'"
expect_no_out "ND_add_color3FA|ND_ifgreater_floatI|ND_dotproduct_vector3|'IM_add_float_genglsl'|ND_logical_and"

run "layout over the official libraries: the *_ng.mtlx files MaterialX loads by scanning" mxlint --no-config --no-default-libraries --library "$MX/libraries" --select layout "$MX/libraries"
expect_rc 0
for lib in stdlib pbrlib nprlib cmlib; do expect_out "${lib}_ng.mtlx is not XIncluded by ${lib}_defs.mtlx"; done
expect_out "has no bxdf_defs.mtlx"
expect_no_out "layout/source-missing"
finish
