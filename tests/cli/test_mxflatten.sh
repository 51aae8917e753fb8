# mxflatten: exit codes, messages, bad usage, -o and --package as a user runs them.
. "$(dirname "$0")/lib.sh"

LIBS="$SOURCE/examples/libraries"
mkdir -p "$WORK/src/tex"
printf 'pixels' > "$WORK/src/tex/wood.png"
cat > "$WORK/src/m.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39" xmlns:xi="http://www.w3.org/2001/XInclude">
  <xi:include href="studiolib/studiolib_defs.mtlx" />
  <nodegraph name="NG">
    <image name="img" type="color3"><input name="file" type="filename" value="tex/wood.png" /></image>
    <studio_tint name="warm" type="color3"><input name="in" type="color3" nodename="img" /></studio_tint>
    <output name="out" type="color3" nodename="warm" />
  </nodegraph>
</materialx>
XML

# Bad usage: exit 2, with a hint.
run "no arguments" mxflatten
expect_rc 2
run "no -o nor --package" mxflatten "$WORK/src/m.mtlx"
expect_rc 2
expect_err "give -o OUT.mtlx or --package DIR"
expect_err "--help"
run "-o and --package together" mxflatten "$WORK/src/m.mtlx" -o "$WORK/a.mtlx" --package "$WORK/p"
expect_rc 2
run "a bad --paths value" mxflatten "$WORK/src/m.mtlx" -o "$WORK/a.mtlx" --paths sideways
expect_rc 2
run "--force without --package" mxflatten "$WORK/src/m.mtlx" -o "$WORK/a.mtlx" --force
expect_rc 2
expect_err "go with --package"
run "an input that does not exist" mxflatten "$WORK/nothing.mtlx" -o "$WORK/a.mtlx"
expect_rc 2
expect_err "nothing.mtlx"
[ ! -e "$WORK/a.mtlx" ] && ok || fail "an output was written"
run "a --path that is not a folder" mxflatten "$WORK/src/m.mtlx" -o "$WORK/a.mtlx" --path "$WORK/nowhere"
expect_rc 2
expect_err "nowhere' is not a folder"
run "a --library that is not a folder" mxflatten "$WORK/src/m.mtlx" -o "$WORK/a.mtlx" --library "$WORK/src/m.mtlx"
expect_rc 2
run "-o into a folder that does not exist" mxflatten "$WORK/src/m.mtlx" -o "$WORK/no/such/a.mtlx"
expect_rc 2
expect_err "does not exist"
run "--package into a folder that does not exist" mxflatten "$WORK/src/m.mtlx" --package "$WORK/no/such/pkg"
expect_rc 2
[ ! -e "$WORK/no" ] && ok || fail "a folder was created"
run "a library folder without --package" mxflatten "$LIBS/studiolib" -o "$WORK/a.mtlx"
expect_rc 2
expect_err "packaged with --package OUT"
run "--target with a document" mxflatten "$WORK/src/m.mtlx" --package "$WORK/p" --target genglsl
expect_rc 2
expect_err "go with --package of a library folder"
[ ! -e "$WORK/p" ] && ok || fail "something was written"
run "--allow-missing without --package" mxflatten "$WORK/src/m.mtlx" -o "$WORK/a.mtlx" --allow-missing
expect_rc 2

# Could not flatten: exit 1 with file:line:col.
run "a missing include" mxflatten "$SOURCE/tests/data/read/missing_include.mtlx" -o "$WORK/a.mtlx"
expect_rc 1
expect_err "missing_include.mtlx:[0-9]+:[0-9]+: error: .*\[xinclude/unresolved\]"
[ ! -e "$WORK/a.mtlx" ] && ok || fail "an output was written"
run "malformed XML" mxflatten "$SOURCE/tests/data/read/malformed.mtlx" -o "$WORK/a.mtlx"
expect_rc 1
expect_err "malformed.mtlx:[0-9]+:[0-9]+: error"
run "studiolib not on the search path" mxflatten "$WORK/src/m.mtlx" -o "$WORK/a.mtlx"
expect_rc 1
expect_err "m.mtlx:3:3: error: cannot find included file 'studiolib/studiolib_defs.mtlx'"

# -o: inlined, paths relative to OUT by default, absolute on request.
mkdir -p "$WORK/out"
run "-o" mxflatten "$WORK/src/m.mtlx" -o "$WORK/out/flat.mtlx" --path "$LIBS"
expect_rc 0
[ -z "$err" ] && ok || fail "expected no output on stderr"
grep -q 'value="../src/tex/wood.png"' "$WORK/out/flat.mtlx" && ok || fail "relative path not rewritten"
grep -q 'ND_studio_tint_color3' "$WORK/out/flat.mtlx" && ok || fail "studiolib not inlined"
grep -q 'ND_studio_brick_color3' "$WORK/out/flat.mtlx" && fail "unused definition kept" || ok
grep -q 'xi:include' "$WORK/out/flat.mtlx" && fail "an include is left" || ok
run "--keep-unused" mxflatten "$WORK/src/m.mtlx" -o "$WORK/out/keep.mtlx" --path "$LIBS" --keep-unused
expect_rc 0
grep -q 'ND_studio_brick_color3' "$WORK/out/keep.mtlx" && ok || fail "--keep-unused dropped a definition"
run "--paths absolute" mxflatten "$WORK/src/m.mtlx" -o "$WORK/out/abs.mtlx" --path "$LIBS" --paths absolute
expect_rc 0
grep -q "value=\"$WORK/src/tex/wood.png\"" "$WORK/out/abs.mtlx" && ok || fail "absolute path not written"
run "--flatten-graphs -v" mxflatten "$WORK/src/m.mtlx" -o "$WORK/out/graphs.mtlx" --path "$LIBS" --flatten-graphs -v
expect_rc 0
expect_err "1 graphs flattened"
grep -q 'studio_tint' "$WORK/out/graphs.mtlx" && fail "studio_tint is still there" || ok
grep -q 'name="warm_faded"' "$WORK/out/graphs.mtlx" && ok || fail "the graph's nodes are not there"
run "--library instead of an include" mxflatten "$SOURCE/examples/libraries/studiolib/studiolib_mtls.mtlx" -o "$WORK/out/mtls.mtlx" --flatten-graphs
expect_rc 0

# Determinism: the same input, the same bytes.
mxflatten_twice() { "$BIN/mxflatten" "$WORK/src/m.mtlx" -o "$WORK/out/$1.mtlx" --path "$LIBS" --flatten-graphs; }
mxflatten_twice one && mxflatten_twice two
current="deterministic output"
cmp -s "$WORK/out/one.mtlx" "$WORK/out/two.mtlx" && ok || fail "two runs differ"

# -o onto the input itself.
cp "$WORK/src/m.mtlx" "$WORK/src/self.mtlx"
run "-o onto the input" mxflatten "$WORK/src/self.mtlx" -o "$WORK/src/self.mtlx" --path "$LIBS"
expect_rc 0
grep -q 'ND_studio_tint_color3' "$WORK/src/self.mtlx" && ok || fail "the input was not replaced by its flattened form"
grep -q 'value="tex/wood.png"' "$WORK/src/self.mtlx" && ok || fail "the relative path changed"

# --package.
run "--package" mxflatten "$WORK/src/m.mtlx" --package "$WORK/pkg" --path "$LIBS"
expect_rc 0
[ -f "$WORK/pkg/m.mtlx" ] && [ -f "$WORK/pkg/manifest.json" ] && [ -f "$WORK/pkg/textures/wood.png" ] && ok || fail "package layout"
grep -q 'value="textures/wood.png"' "$WORK/pkg/m.mtlx" && ok || fail "package filename not rewritten"
sum=$(sha256sum "$WORK/pkg/textures/wood.png" | cut -d' ' -f1)
grep -q "\"sha256\": \"$sum\"" "$WORK/pkg/manifest.json" && ok || fail "manifest sha256 differs from sha256sum"
run "--package onto a non-empty folder" mxflatten "$WORK/src/m.mtlx" --package "$WORK/pkg" --path "$LIBS"
expect_rc 2
expect_err "is not empty; give --force"
run "--package --force" mxflatten "$WORK/src/m.mtlx" --package "$WORK/pkg" --path "$LIBS" --force
expect_rc 0
run "re-packaging a package from its own files" mxflatten "$WORK/pkg/m.mtlx" --package "$WORK/pkg" --force
expect_rc 0
[ "$(cat "$WORK/pkg/textures/wood.png")" = "pixels" ] && ok || fail "the texture was lost"
grep -q "\"sha256\": \"$sum\"" "$WORK/pkg/manifest.json" && ok || fail "manifest of the re-package"
run "--paths with --package" mxflatten "$WORK/src/m.mtlx" --package "$WORK/pkg2" --paths absolute
expect_rc 2

# A missing texture: an error for a package (no package left), a warning with --allow-missing.
sed 's/tex\/wood.png/tex\/gone.png/' "$WORK/src/m.mtlx" > "$WORK/src/gone.mtlx"
run "missing file" mxflatten "$WORK/src/gone.mtlx" --package "$WORK/pkg3" --path "$LIBS"
expect_rc 1
expect_err "gone.mtlx:5:[0-9]+: error: referenced file '.*gone.png' does not exist \[package/missing\]"
[ ! -e "$WORK/pkg3" ] && ok || fail "a partial package was left"
run "missing file, --allow-missing" mxflatten "$WORK/src/gone.mtlx" --package "$WORK/pkg3" --path "$LIBS" --allow-missing
expect_rc 0
expect_err "warning: referenced file .*gone.png' does not exist; the reference is kept"
run "missing file, -q" mxflatten "$WORK/src/gone.mtlx" --package "$WORK/pkg4" --path "$LIBS" --allow-missing -q
expect_rc 0
[ -z "$err" ] && ok || fail "-q printed a warning"
run "missing file with -o is a warning" mxflatten "$WORK/src/gone.mtlx" -o "$WORK/out/gone.mtlx" --path "$LIBS"
expect_rc 0
expect_err "warning: file 'tex/gone.png' is not found"

# Material packages as archives: deterministic, checked by mxlint in memory, refused when taken.
run "material package as .mtlz" mxflatten "$WORK/src/m.mtlx" --package "$WORK/m.mtlz" --path "$LIBS"
expect_rc 0
run "the same again, as .zip" mxflatten "$WORK/src/m.mtlx" --package "$WORK/m2.zip" --path "$LIBS"
expect_rc 0
cmp -s "$WORK/m.mtlz" "$WORK/m2.zip" && ok || fail "the same inputs gave different archives"
run "mxlint checks the material archive" mxlint "$WORK/m.mtlz" --library "$LIBS"
expect_rc 0
run "an existing archive without --force" mxflatten "$WORK/src/m.mtlx" --package "$WORK/m.mtlz" --path "$LIBS"
expect_rc 2
expect_err "exists; give --force"
mkdir -p "$WORK/folder.zip"
run "a folder named x.zip is never written into" mxflatten "$WORK/src/m.mtlx" --package "$WORK/folder.zip" --path "$LIBS"
expect_rc 2
expect_err "is not a file"

# Library packages: studiolib for all targets and for one, as a folder and an archive.
run "library package, all targets" mxflatten "$LIBS/studiolib" --package "$WORK/lib"
expect_rc 0
[ -f "$WORK/lib/studiolib/genglsl/mx_studio_tint_color3.glsl" ] && ok || fail "the genglsl source is not packaged"
[ ! -e "$WORK/lib/studiolib/studiolib_mtls.mtlx" ] && ok || fail "a document that defines nothing was packaged"
grep -q '"name": "studiolib"' "$WORK/lib/manifest.json" && ok || fail "the manifest does not name the library"
run "library package, genosl only, as .mtlz" mxflatten "$LIBS/studiolib" --package "$WORK/lib.mtlz" --target genosl
expect_rc 0
run "the same again" mxflatten "$LIBS/studiolib" --package "$WORK/lib2.mtlz" --target genosl
cmp -s "$WORK/lib.mtlz" "$WORK/lib2.mtlz" && ok || fail "the same inputs gave different archives"
run "mxlint checks the library folder package" mxlint "$WORK/lib"
expect_rc 0
run "mxlint checks the library archive" mxlint "$WORK/lib.mtlz"
expect_rc 0
# The documents of an archive are linted too, in memory; a finding in one is named ARCHIVE!/ENTRY.
mkdir -p "$WORK/findlib"
cp -r "$LIBS/studiolib" "$WORK/findlib/studiolib"
sed -i 's|</materialx>|  <nodegraph name="NG_studio_broken"><no_such_node name="n" type="float" /><output name="out" type="float" nodename="n" /></nodegraph>\n</materialx>|' \
  "$WORK/findlib/studiolib/studiolib_ng.mtlx"
run "library package of a library with a finding in a document" mxflatten "$WORK/findlib/studiolib" --package "$WORK/find.zip"
expect_rc 0
run "mxlint: a finding inside an archive's document" mxlint "$WORK/find.zip" --no-color
expect_out "find\.zip!/studiolib/studiolib_ng\.mtlx:[0-9]+:[0-9]+: "
expect_no_out "package/"
run "mxlint --format json: the archive and the entry apart" mxlint "$WORK/find.zip" --format json
expect_out '"entry": "studiolib/studiolib_ng.mtlx"'
expect_out '"archive": ".*find\.zip"'
run "mxlint --format sarif: the entry as a nested artifact" mxlint "$WORK/find.zip" --format sarif
expect_out '"parentIndex": 0'
expect_out '"uri": "studiolib/studiolib_ng.mtlx"'
[ "$(ls "$WORK" | grep -c find)" -eq 2 ] && ok || fail "something of the archive was unpacked"
printf 'tint' > "$WORK/tint.mtlx"
cat > "$WORK/tint.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <studio_tint name="t" type="color3"><input name="in" type="color3" value="0.5, 0.25, 1.0" /></studio_tint>
</materialx>
XML
run "mxeval with the original library" mxeval "$WORK/tint.mtlx" t --library "$LIBS"
expect_rc 0
cp "$WORK/stdout" "$WORK/original.txt"
run "mxeval with --library pkg.mtlz" mxeval "$WORK/tint.mtlx" t --library "$WORK/lib.mtlz"
expect_rc 0
cmp -s "$WORK/stdout" "$WORK/original.txt" && ok || fail "the archive evaluates otherwise than the original"
run "mxeval with --library pkg/" mxeval "$WORK/tint.mtlx" t --library "$WORK/lib"
cmp -s "$WORK/stdout" "$WORK/original.txt" && ok || fail "the folder package evaluates otherwise than the original"
# A textured library node evaluated from an archive: its image (a bake, a real EXR) is read from the
# archive through a private copy under $TMPDIR that is gone when mxeval exits.
mkdir -p "$WORK/texlib" "$WORK/tmp"
cp -r "$LIBS/studiolib" "$WORK/texlib/studiolib"
run "an image for the textured node" mxbake "$SOURCE/examples/materials/marble.mtlx" NG_marble/base_color \
  -o "$WORK/texlib/studiolib/resources/marble.exr" --size 16x8 --depth float --geometry uv
expect_rc 0
sed -i 's|</materialx>|  <nodedef name="ND_studio_marbled_color3" node="studio_marbled"><input name="texcoord" type="vector2" defaultgeomprop="UV0" /><output name="out" type="color3" /></nodedef>\n  <nodegraph name="NG_studio_marbled_color3" nodedef="ND_studio_marbled_color3"><image name="img" type="color3"><input name="file" type="filename" value="resources/marble.exr" /><input name="texcoord" type="vector2" interfacename="texcoord" /></image><output name="out" type="color3" nodename="img" /></nodegraph>\n</materialx>|' \
  "$WORK/texlib/studiolib/studiolib_defs.mtlx"
run "textured library package as .mtlz" mxflatten "$WORK/texlib/studiolib" --package "$WORK/tex.mtlz"
expect_rc 0
run "textured library package as a folder" mxflatten "$WORK/texlib/studiolib" --package "$WORK/texpkg"
expect_rc 0
cat > "$WORK/marbled.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <studio_marbled name="m" type="color3" />
</materialx>
XML
run "mxeval of the textured node from the folder" mxeval "$WORK/marbled.mtlx" m --uv 0.3,0.7 --library "$WORK/texpkg"
expect_rc 0
cp "$WORK/stdout" "$WORK/from-folder.txt"
grep -qE '0\.[0-9]*[1-9]' "$WORK/from-folder.txt" && ok || fail "the texture was not read (zeros)"
TMPDIR="$WORK/tmp" run "mxeval of the textured node from the archive" mxeval "$WORK/marbled.mtlx" m --uv 0.3,0.7 --library "$WORK/tex.mtlz"
expect_rc 0
cmp -s "$WORK/stdout" "$WORK/from-folder.txt" && ok || fail "the archive's texture evaluates otherwise than the folder's"
[ -z "$(ls -A "$WORK/tmp")" ] && ok || fail "the private copy of the archive's image was left behind"
# Tampered, then an archive of it: mxlint reports both.
printf 'x' >> "$WORK/lib/studiolib/studiolib_ng.mtlx"
run "mxlint: a tampered library package" mxlint "$WORK/lib"
expect_rc 1
expect_out "package/hash-mismatch"
printf 'not a zip' > "$WORK/bogus.zip"
run "mxlint: an archive that is no zip" mxlint "$WORK/bogus.zip"
expect_rc 2
expect_err "not a readable zip archive"
run "--library: an archive that is no zip" mxeval "$WORK/tint.mtlx" t --library "$WORK/bogus.zip"
expect_rc 1
expect_err "library archive refused"
# A library with a layout error (an implementation source that is missing) is refused, located.
mkdir -p "$WORK/badlib"
cp -r "$LIBS/studiolib" "$WORK/badlib/studiolib"
rm "$WORK/badlib/studiolib/genglsl/mx_studio_tint_color3.glsl"
run "a library with layout errors is refused" mxflatten "$WORK/badlib/studiolib" --package "$WORK/badpkg"
expect_rc 1
expect_err "studiolib_genglsl_impl.mtlx:[0-9]+:[0-9]+: error: .*\\[layout/source-missing\\]"
expect_err "give --allow-lint-errors"
[ ! -e "$WORK/badpkg" ] && ok || fail "a refused library was packaged"
run "--allow-lint-errors lets the lint pass; the missing source still stops it" mxflatten "$WORK/badlib/studiolib" --package "$WORK/badpkg" --allow-lint-errors
expect_rc 1
expect_err "warning: .*\\[layout/source-missing\\]"
expect_err "implementation source 'mx_studio_tint_color3.glsl' does not exist"
[ ! -e "$WORK/badpkg" ] && ok || fail "a refused library was packaged"

# A filename escaping upwards stays inside the package.
mkdir -p "$WORK/deep/a/b"
printf 'secret' > "$WORK/secret.txt"
cat > "$WORK/deep/a/b/esc.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <image name="img" type="color3"><input name="file" type="filename" value="../../../secret.txt" /></image>
</materialx>
XML
run "path-escaping filename" mxflatten "$WORK/deep/a/b/esc.mtlx" --package "$WORK/deep/a/b/pkg"
expect_rc 0
[ -f "$WORK/deep/a/b/pkg/textures/secret.txt" ] && ok || fail "not copied into the package"
grep -q '\.\./' "$WORK/deep/a/b/pkg/esc.mtlx" && fail "the package document still points outside" || ok
finish
