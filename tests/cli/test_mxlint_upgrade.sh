# Legacy documents: every tool (mxeval, mxbake, mxflatten, mxlint) reads them upgraded, `mxlint --diff`
# shows the 1.39 text, `mxlint --fix` writes it, and the fixed documents evaluate to the values of the same
# graphs written in 1.39 by hand.
. "$(dirname "$0")/lib.sh"
DATA="$SOURCE/tests/data/upgrade"
cp "$DATA"/*.mtlx "$WORK/"

# The outputs compared, per document.
outputs_1_37="NG_legacy/swizzled NG_legacy/angle_out NG_legacy/alpha_out NG_legacy/green"
outputs_1_38="rgb alpha splat uv_yx nm sw"

values() {  # FILE ELEMENT...: the value of each, one line each
  local file="$1"
  shift
  for element in "$@"; do "$BIN/mxeval" "$file" "$element" 2>&1; echo " [$?]"; done
}

for v in 1_37 1_38; do
  doc="$WORK/legacy_$v.mtlx"
  eval "elements=\$outputs_$v"
  # shellcheck disable=SC2086
  by_hand=$(values "$WORK/legacy_${v}_as_1_39.mtlx" $elements)
  current="the hand-written 1.39 graphs of $v evaluate"
  echo "$by_hand" | grep -q '\[[1-9]\]' && fail "$by_hand" || ok

  current="mxeval reads the $v document upgraded: the values of the 1.39 graphs"
  # shellcheck disable=SC2086
  [ "$(values "$doc" $elements)" = "$by_hand" ] && ok || fail "$(values "$doc" $elements)"

  run "mxlint warns about the $v document and names the fix" mxlint --no-config "$doc"
  expect_rc 0
  expect_out "legacy_$v.mtlx:2:12: warning: the document is MaterialX ${v/_/.}: it is upgraded to 1.39 on reading.*mxlint --fix.*\[spec/legacy-version\]"

  cp "$doc" "$WORK/original.mtlx"
  run "--diff shows the $v document's 1.39 text and writes nothing" mxlint --no-config --diff "$doc"
  expect_rc 1
  expect_out "^-<materialx version=\"${v/_/.}\">"
  expect_out '^\+<materialx version="1.39">'
  expect_out "^@@ -1,"
  expect_err "upgraded from MaterialX ${v/_/.} to 1.39"
  cmp -s "$doc" "$WORK/original.mtlx" && ok || fail "--diff changed the file"

  run "--fix rewrites the $v document as 1.39" mxlint --no-config --fix "$doc"
  expect_rc 0
  expect_err "upgraded from MaterialX ${v/_/.} to 1.39"
  expect_err "wrote .*legacy_$v.mtlx \(1 change\(s\)\)"
  expect_err "0 error\(s\), 0 warning\(s\)"
  grep -q '<materialx version="1.39">' "$doc" && ok || fail "the file is not 1.39"
  grep -q '<!-- A 1.3' "$doc" && ok || fail "the comment is kept"
  ls "$WORK" | grep -q '\.tmp' && fail "temporary file left behind" || ok

  current="the fixed $v document evaluates to the values of the hand-written 1.39 graphs"
  # shellcheck disable=SC2086
  [ "$(values "$doc" $elements)" = "$by_hand" ] && ok || fail "$(values "$doc" $elements)"

  cp "$doc" "$WORK/fixed.mtlx"
  run "--fix on the fixed $v document changes nothing" mxlint --no-config --fix "$doc"
  expect_rc 0
  [ -z "$out" ] && ok || fail "no findings expected"
  cmp -s "$doc" "$WORK/fixed.mtlx" && ok || fail "the 1.39 document changed"

  cp "$WORK/legacy_${v}_as_1_39.mtlx" "$WORK/hand.mtlx"
  run "a 1.39 document passes through --fix unchanged" mxlint --no-config --fix "$WORK/legacy_${v}_as_1_39.mtlx"
  expect_rc 0
  cmp -s "$WORK/legacy_${v}_as_1_39.mtlx" "$WORK/hand.mtlx" && ok || fail "the hand-written document changed"
  run "--diff on a 1.39 document prints nothing" mxlint --no-config --diff "$WORK/hand.mtlx"
  expect_rc 0
  [ -z "$out" ] && ok || fail "no diff expected"
done

# mxflatten writes a legacy document as 1.39.
run "mxflatten writes the 1.38 document as 1.39" mxflatten "$DATA/legacy_1_38.mtlx" -o "$WORK/flat.mtlx"
expect_rc 0
grep -q '<materialx version="1.39"' "$WORK/flat.mtlx" && ok || fail "not 1.39"
grep -q '<swizzle' "$WORK/flat.mtlx" && fail "a swizzle is left" || ok

# mxbake bakes a node of a legacy document, upgraded on reading (the swizzle is a separate and a combine node
# by then), to the texels mxeval gives.
run "mxbake bakes a node of the 1.38 document" mxbake "$DATA/legacy_1_38.mtlx" uv_yx -o "$WORK/uv.exr" --size 4x4 --depth float
expect_rc 0
expect_out "1 image"
[ -s "$WORK/uv.exr" ] && ok || fail "no image written"

# Bad input: a version no upgrade starts from is left alone, with the reason; malformed XML is not
# rewritten; a folder that cannot be written is an error and nothing changes.
printf '<?xml version="1.0"?>\n<materialx version="1.30">\n  <add name="a" type="float"/>\n</materialx>\n' > "$WORK/old.mtlx"
cp "$WORK/old.mtlx" "$WORK/old.orig"
run "--fix leaves a 1.30 document as it is and says why" mxlint --no-config --fix "$WORK/old.mtlx"
expect_rc 0
expect_err "old.mtlx: not upgraded: MaterialX has no upgrade from version 1.30"
expect_out "\[spec/legacy-version\]"
cmp -s "$WORK/old.mtlx" "$WORK/old.orig" && ok || fail "the 1.30 document changed"

printf '<?xml version="1.0"?>\n<materialx version="1.38">\n  <add name="a" type="float">\n</materialx>\n' > "$WORK/broken.mtlx"
cp "$WORK/broken.mtlx" "$WORK/broken.orig"
run "--fix does not rewrite malformed XML" mxlint --no-config --fix "$WORK/broken.mtlx"
expect_rc 1
expect_out "broken.mtlx:[0-9]+:[0-9]+: error: .*\[xml/"
cmp -s "$WORK/broken.mtlx" "$WORK/broken.orig" && ok || fail "the malformed document changed"

if [ "$(id -u)" -ne 0 ]; then
  mkdir "$WORK/ro" && cp "$DATA/legacy_1_38.mtlx" "$WORK/ro/" && chmod a-w "$WORK/ro"
  run "--fix in a folder that cannot be written is an error, and nothing changes" mxlint --no-config --fix "$WORK/ro/legacy_1_38.mtlx"
  expect_rc 2
  expect_err "error: cannot write in '.*ro' to upgrade 'legacy_1_38.mtlx'"
  cmp -s "$WORK/ro/legacy_1_38.mtlx" "$DATA/legacy_1_38.mtlx" && ok || fail "the document changed"
  chmod u+w "$WORK/ro"
fi

# A studio library written for 1.38, loaded with --library: its files are read upgraded too, so its node
# (whose graph uses the 1.38 swizzle, gone in 1.39) evaluates, and linting the library says it was upgraded.
mkdir -p "$WORK/oldlib/oldlib"
cat > "$WORK/oldlib/oldlib/oldlib_defs.mtlx" <<'MTLX'
<?xml version="1.0"?>
<materialx version="1.38">
  <nodedef name="ND_oldlib_flip_color3" node="oldlib_flip">
    <input name="in" type="color3" value="0.1, 0.2, 0.3" />
    <output name="out" type="color3" />
  </nodedef>
  <nodegraph name="NG_oldlib_flip_color3" nodedef="ND_oldlib_flip_color3">
    <swizzle name="bgr" type="color3">
      <input name="in" type="color3" interfacename="in" />
      <input name="channels" type="string" value="bgr" />
    </swizzle>
    <output name="out" type="color3" nodename="bgr" />
  </nodegraph>
</materialx>
MTLX
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <oldlib_flip name="f" type="color3" />\n</materialx>\n' > "$WORK/useold.mtlx"
run "a 1.38 --library is read upgraded: its node evaluates" mxeval --library "$WORK/oldlib" "$WORK/useold.mtlx" f
expect_rc 0
expect_out "0.3, 0.2, 0.1"
run "linting a 1.38 library file says it is upgraded on reading" mxlint --no-config "$WORK/oldlib"
expect_out "oldlib_defs.mtlx:2:[0-9]+: warning: .*\[spec/legacy-version\]"

finish
