# The naming/, layout/, coverage/ and reference/ families as a user drives them: --target and the
# configuration's targets, folder fixtures, and what each family reports on its fixtures.
. "$(dirname "$0")/lib.sh"
LINT="$SOURCE/tests/data/lint"

run "coverage: nothing is checked without a target" mxlint --no-config --select coverage/missing-implementation "$LINT/coverage/missing-implementation.mtlx"
expect_rc 0
[ -z "$out" ] && ok || fail "no findings expected without --target"

run "coverage: --target cpu" mxlint --no-config --target cpu --select coverage "$LINT/coverage/missing-implementation.mtlx"
expect_rc 0
expect_out "missing-implementation.mtlx:12:.*nodedef 'ND_cov_b_float' has no implementation or nodegraph for target cpu \[coverage/missing-implementation\]"
expect_out "missing-implementation.mtlx:31:.*nodedef 'ND_cov_d_float' is implemented by a nodegraph that uses 'ND_cov_b_float', which has no implementation for target cpu"
expect_out "missing-implementation.mtlx:43:.*nodedef 'ND_cov_f_vector3' has no implementation or nodegraph for target cpu"
expect_no_out "ND_cov_[ghi]"
[ "$(echo "$out" | grep -c 'coverage/missing-implementation')" -eq 3 ] && ok || fail "three findings for cpu"

run "coverage: the embedded libraries are covered for cpu (closures and shaders are declared unimplemented)" mxlint --no-config --target cpu "$SOURCE/libraries"
expect_rc 0
[ -z "$out" ] && ok || fail "no findings expected on libraries/ for cpu"
expect_err "0 error\(s\), 0 warning\(s\), 0 info\(s\)"

run "coverage: --target is repeatable, one finding per target" mxlint --no-config --target cpu --target genglsl --select coverage/missing-implementation "$LINT/coverage/missing-implementation.mtlx"
expect_out "ND_cov_a_float' has no implementation or nodegraph for target genglsl"
expect_out "ND_cov_b_float' has no implementation or nodegraph for target cpu"
expect_no_out "ND_cov_b_float' has no implementation or nodegraph for target genglsl"

mkdir -p "$WORK/proj"
cp "$LINT/coverage/missing-implementation.mtlx" "$WORK/proj/"
printf '{"targets": ["cpu"]}\n' > "$WORK/proj/.mxlint.json"
run "coverage: the configuration's targets" mxlint --select coverage "$WORK/proj/missing-implementation.mtlx"
[ "$(echo "$out" | grep -c 'target cpu \[coverage/missing-implementation\]')" -eq 3 ] && ok || fail "three findings from the config's targets"
printf '{"targets": "cpu"}\n' > "$WORK/proj/.mxlint.json"
run "coverage: targets must be a list" mxlint "$WORK/proj/missing-implementation.mtlx"
expect_rc 2

run "layout: a library folder" mxlint --no-config --select layout "$LINT/layout/layoutlib"
expect_rc 1
expect_out "layoutlib_extra.mtlx:4:.*layoutlib_extra.mtlx is not XIncluded by layoutlib_defs.mtlx .*\[layout/not-included\]"
expect_out "layoutlib_defs.mtlx:14:.*for target genosl is in layoutlib/, not in layoutlib/genosl/ \[layout/implementation-location\]"
expect_out "glsl_nodes.mtlx:4:.*not named layoutlib_genglsl_impl.mtlx .*\[layout/impl-file-name\]"
expect_out "layoutlib_genglsl_impl.mtlx:5:.*error: implementation 'IM_twice_float_genglsl': source file 'mx_twice.glsl' is found neither.*\[layout/source-missing\]"
expect_no_out "layoutlib_ng.mtlx"
run "layout: --path finds a source" mxlint --no-config --select layout/source-missing --path "$LINT/coverage/src" "$LINT/layout/layoutlib"
expect_rc 1
mkdir -p "$WORK/src" && printf 'void mx_twice_float() {}\n' > "$WORK/src/mx_twice.glsl"
run "layout: --path finds a source that is not beside the implementation" mxlint --no-config --select layout/source-missing --path "$WORK/src" "$LINT/layout/layoutlib"
expect_rc 0

run "layout: one missing-defs finding per library" mxlint --no-config --select layout/missing-defs "$LINT/layout/nodefs" "$LINT/layout/nodefs/misc_defs.mtlx"
[ "$(echo "$out" | grep -c 'layout/missing-defs')" -eq 2 ] && ok || fail "the same file linted twice: once each"
expect_out "has no nodefs_defs.mtlx"

run "reference: missing files and UDIM tiles" mxlint --no-config --select reference "$LINT/reference/missing-file.mtlx"
expect_rc 0
expect_out "missing-file.mtlx:12:.*file 'stone.png' \(resolved: 'textures/stone.png'\) does not exist"
expect_out "missing-file.mtlx:16:.*no UDIM tile 1001-1100 exists"
[ "$(echo "$out" | grep -c 'reference/missing-file')" -eq 2 ] && ok || fail "exactly two"

run "naming: the conventional name in the message" mxlint --no-config --select naming "$LINT/naming/nodedef.mtlx"
expect_out "nodedef 'ND_logic_and3_boolean' does not follow the naming convention for node 'and3' \(output boolean\): it should be 'ND_and3_boolean' \[naming/nodedef\]"
expect_no_out "ND_logical_and"
expect_no_out "ND_blend3_color3FA"

run "the embedded libraries and examples have no layout, naming or reference findings" mxlint --no-config --select naming,layout,reference,coverage "$SOURCE/libraries" "$SOURCE/examples"
expect_rc 0
[ -z "$out" ] && ok || fail "no findings expected"
finish
