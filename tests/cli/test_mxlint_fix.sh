# mxlint --fix on a temporary copy of a small library (tests/data/lint/naming/support/fixlib): misnamed
# definitions are renamed, every reference is updated, nothing else changes, and a second lint is clean.
. "$(dirname "$0")/lib.sh"
FIXLIB="$SOURCE/tests/data/lint/naming/support/fixlib"

cp -r "$FIXLIB" "$WORK/fixlib"
run "before: the naming rules find the misnamed definitions" mxlint --no-config --select naming "$WORK/fixlib"
expect_rc 0
expect_out "fixlib_defs.mtlx:6:.*nodedef 'ND_fixme_boolean4' .*it should be 'ND_fixme_float' \[naming/nodedef\]"
expect_out "fixlib_ng.mtlx:4:.*it should be 'NG_fixme_color3' \[naming/nodegraph\]"
expect_out "fixlib_genglsl_impl.mtlx:4:.*it should be 'IM_fixme_float_genglsl' \[naming/implementation\]"
expect_out "fixlib_genglsl_impl.mtlx:5:.*it should be 'IM_fixme_color3_genglsl' \[naming/implementation\]"

run "--fix renames and reports each rename and each file written" mxlint --no-config --fix "$WORK/fixlib"
expect_rc 0
expect_err "renamed nodedef ND_fixme_boolean4 to ND_fixme_float"
expect_err "renamed nodegraph NG_NG_fixme_color3 to NG_fixme_color3"
expect_err "renamed implementation IM_fixme_boolean4_genglsl to IM_fixme_float_genglsl"
expect_err "renamed implementation IMPL_fixme_color3_genglsl to IM_fixme_color3_genglsl"
expect_err "wrote .*fixlib_defs.mtlx \(1 change\(s\)\)"
expect_err "wrote .*fixlib_ng.mtlx \(2 change\(s\)\)"
expect_err "wrote .*fixlib_genglsl_impl.mtlx \(4 change\(s\)\)"
expect_err "0 error\(s\), 0 warning\(s\)"
[ "$(echo "$err" | grep -c '^mxlint: wrote')" -eq 3 ] && ok || fail "three files written"
ls "$WORK/fixlib" "$WORK/fixlib/genglsl" | grep -q '\.tmp' && fail "temporary file left behind" || ok

# Nothing but the renamed values changed: the files equal the originals with the names substituted.
for f in fixlib_defs.mtlx fixlib_ng.mtlx genglsl/fixlib_genglsl_impl.mtlx genglsl/mx_fixme.glsl; do
  current="only the names change in $f"
  sed -e 's/ND_fixme_boolean4/ND_fixme_float/g' -e 's/NG_NG_fixme_color3/NG_fixme_color3/g' \
      -e 's/IM_fixme_boolean4_genglsl/IM_fixme_float_genglsl/g' -e 's/IMPL_fixme_color3_genglsl/IM_fixme_color3_genglsl/g' \
      "$FIXLIB/$f" | cmp -s - "$WORK/fixlib/$f" && ok || fail "$(diff <(sed -e 's/ND_fixme_boolean4/ND_fixme_float/g' "$FIXLIB/$f") "$WORK/fixlib/$f")"
done
grep -q "nodedef='ND_fixme_float'" "$WORK/fixlib/fixlib_ng.mtlx" && ok || fail "the single-quoted reference is updated"
grep -q '<!-- The type token is no type of the definition: ND_fixme_float. -->' "$WORK/fixlib/fixlib_defs.mtlx" && ok || fail "comments are kept"

run "after --fix a second lint is clean" mxlint --no-config "$WORK/fixlib"
expect_rc 0
[ -z "$out" ] && ok || fail "no findings expected"
run "--fix with nothing to fix writes nothing" mxlint --no-config --fix "$WORK/fixlib"
expect_rc 0
echo "$err" | grep -q "wrote" && fail "nothing should be written" || ok

# A rename onto a name the library already uses is not made.
cp -r "$FIXLIB" "$WORK/taken"
sed -i 's|</materialx>|  <nodedef name="ND_fixme_float" node="other"><output name="out" type="float"/></nodedef>\n</materialx>|' "$WORK/taken/fixlib_defs.mtlx"
run "--fix does not rename onto a taken name" mxlint --no-config --fix --select naming "$WORK/taken"
expect_err "not renamed nodedef ND_fixme_boolean4 to ND_fixme_float: that name is taken"
grep -q 'name="ND_fixme_boolean4"' "$WORK/taken/fixlib_defs.mtlx" && ok || fail "the nodedef keeps its name"

# Suppressed findings are not fixed.
cp -r "$FIXLIB" "$WORK/quiet"
sed -i 's|  <nodedef name="ND_fixme_boolean4"|  <!-- mxlint: disable=naming/nodedef -->\n  <nodedef name="ND_fixme_boolean4"|' "$WORK/quiet/fixlib_defs.mtlx"
run "--fix leaves suppressed findings alone" mxlint --no-config --fix --select naming "$WORK/quiet"
grep -q 'name="ND_fixme_boolean4"' "$WORK/quiet/fixlib_defs.mtlx" && ok || fail "suppressed: not renamed"
expect_err "renamed nodegraph NG_NG_fixme_color3 to NG_fixme_color3"

cp -r "$FIXLIB" "$WORK/q"
run "--fix -q: fixes, prints nothing" mxlint --no-config --fix -q "$WORK/q"
expect_rc 0
[ -z "$err$out" ] && ok || fail "nothing printed with -q"
grep -q 'name="ND_fixme_float"' "$WORK/q/fixlib_defs.mtlx" && ok || fail "-q still fixes"

# Bad usage and files that cannot be written.
run "--fix with --write-baseline: exit 2" mxlint --no-config --fix --write-baseline "$WORK/b.json" "$WORK/fixlib"
expect_rc 2
expect_err "contradict"
cp -r "$FIXLIB" "$WORK/readonly"
chmod a-w "$WORK/readonly"
if [ "$(id -u)" -ne 0 ]; then
  run "--fix in a folder that cannot be written: exit 2, files unchanged" mxlint --no-config --fix "$WORK/readonly"
  expect_rc 2
  expect_err "error"
  cmp -s "$FIXLIB/fixlib_defs.mtlx" "$WORK/readonly/fixlib_defs.mtlx" && ok || fail "the file must be unchanged"
fi
chmod u+w "$WORK/readonly"

# All files or none: when one of the files a rename touches cannot be written (here: over the file-size
# limit, which holds for root too), no file changes, not even those that could be written.
cp -r "$FIXLIB" "$WORK/partial"
printf '<!-- %s -->\n' "$(head -c 3000 /dev/zero | tr '\0' x)" >> "$WORK/partial/fixlib_ng.mtlx"
cp -r "$WORK/partial" "$WORK/partial.orig"
current="--fix with one file that cannot be written: exit 2"
(trap '' XFSZ; ulimit -f 2; "$BIN/mxlint" --no-config --fix "$WORK/partial" </dev/null >"$WORK/stdout" 2>"$WORK/stderr")
rc=$?
err=$(cat "$WORK/stderr")
expect_rc 2
expect_err "fixlib_ng.mtlx"
expect_err "no file was changed"
diff -r "$WORK/partial.orig" "$WORK/partial" >/dev/null && ok || fail "every file must be unchanged: $(diff -r "$WORK/partial.orig" "$WORK/partial" | head -5)"
echo "$err" | grep -q "^mxlint: wrote" && fail "no file may be reported written" || ok
finish
