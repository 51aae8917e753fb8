# mxlint on packages as a user runs it: mxflatten --package, move the folder, lint it with the embedded
# libraries and no search path (clean, exit 0), then break it one way at a time (exit 1 and the rule).
# Also: examples/packages/tiled_checker/ is what mxflatten makes of its source, and lints clean.
. "$(dirname "$0")/lib.sh"
unset MATERIALX_SEARCH_PATH

SRC="$SOURCE/examples/packages/sources/tiled_checker.mtlx"
EXAMPLE="$SOURCE/examples/packages/tiled_checker"

mkdir -p "$WORK/made"
run "package the example" mxflatten "$SRC" --package "$WORK/made/pkg"
expect_rc 0
mkdir -p "$WORK/moved" && mv "$WORK/made/pkg" "$WORK/moved/pkg" && rm -rf "$WORK/made"
PKG="$WORK/moved/pkg"

run "a moved package lints clean with no --path" mxlint --no-config "$PKG"
expect_rc 0
[ -z "$out" ] && ok || fail "findings on a clean package"
expect_err "2 file\(s\) checked, 0 error\(s\), 0 warning\(s\)"

run "the manifest stands for its package" mxlint --no-config "$PKG/manifest.json"
expect_rc 0
expect_err "2 file\(s\) checked"

run "the document given alone brings its package pass" mxlint --no-config -v "$PKG/tiled_checker.mtlx"
expect_rc 0
expect_err "checked package"

run "json report lists the manifest" mxlint --no-config --format json "$PKG"
expect_rc 0
expect_out "manifest.json"

# Each breakage on a fresh copy: exactly the expected rule.
fresh() { rm -rf "$WORK/b" && cp -r "$PKG" "$WORK/b"; }

fresh
printf 'X' | dd of="$WORK/b/textures/checker.1001.png" bs=1 seek=40 conv=notrunc 2>/dev/null
run "an edited texture byte" mxlint --no-config "$WORK/b"
expect_rc 1
expect_out "manifest.json:[0-9]+:[0-9]+: error: 'textures/checker.1001.png' has SHA-256 [0-9a-f]+; the manifest says [0-9a-f]+ \[package/hash-mismatch\]"
[ "$(grep -c '\[package/' "$WORK/stdout")" = 1 ] && ok || fail "not exactly one package finding"

fresh
rm "$WORK/b/textures/checker.1002.png"
run "a deleted tile" mxlint --no-config "$WORK/b"
expect_rc 1
expect_out "tiled_checker.mtlx:[0-9]+:[0-9]+: error: tile 'textures/checker.1002.png' of 'textures/checker.<UDIM>.png' is listed in the manifest but not in the package \[package/missing-file\]"
[ "$(grep -c '\[package/' "$WORK/stdout")" = 1 ] && ok || fail "not exactly one package finding"

fresh
echo "left over" > "$WORK/b/textures/notes.txt"
run "a stray file is a warning" mxlint --no-config "$WORK/b"
expect_rc 0
expect_out "notes.txt: warning: 'textures/notes.txt' is in the package but not in its manifest \[package/unlisted-file\]"
run "a stray file with --warnings-as-errors" mxlint --no-config --warnings-as-errors "$WORK/b"
expect_rc 1

fresh
sed -i 's|textures/checker.&lt;UDIM&gt;.png|../x.png|' "$WORK/b/tiled_checker.mtlx"
run "a filename rewritten to ../x.png" mxlint --no-config --select package "$WORK/b"
expect_rc 1
expect_out "error: '../x.png' is outside the package: a package must hold every file it references \[package/escaping-path\]"

fresh
sed -i 's|<materialx version="1.39"|<materialx version="1.39" xmlns:xi="http://www.w3.org/2001/XInclude"|; s|^\(  <nodegraph \)|  <xi:include href="extra.mtlx" />\n\1|' "$WORK/b/tiled_checker.mtlx"
run "an xi:include added" mxlint --no-config --select package/xinclude "$WORK/b"
expect_rc 1
expect_out "tiled_checker.mtlx:[0-9]+:[0-9]+: error: the packaged document still includes 'extra.mtlx' \[package/xinclude\]"

fresh
sed -i '3s/^/,/' "$WORK/b/manifest.json"
run "a corrupt manifest" mxlint --no-config --select package/manifest "$WORK/b"
expect_rc 1
expect_out "manifest.json:3:[0-9]+: error: manifest.json is not valid JSON: .* \[package/manifest\]"

fresh
rm "$WORK/b/tiled_checker.mtlx"
run "the document is gone" mxlint --no-config "$WORK/b"
expect_rc 1
expect_out "error: the document 'tiled_checker.mtlx' the manifest names is not in the package \[package/manifest\]"

run "ignored by --ignore" mxlint --no-config --ignore package "$WORK/b"
expect_rc 0

# The committed example is what mxflatten makes of its source, byte for byte (manifest included: its
# "source" paths are relative to the source document), and lints clean.
run "re-generate the example package" mxflatten "$SRC" --package "$WORK/regen"
expect_rc 0
(cd "$EXAMPLE" && find . -type f | sort) > "$WORK/committed.list"
(cd "$WORK/regen" && find . -type f | sort) > "$WORK/regen.list"
cmp -s "$WORK/committed.list" "$WORK/regen.list" && ok || fail "the example package has other files: $(diff "$WORK/committed.list" "$WORK/regen.list")"
while read -r f; do
  cmp -s "$EXAMPLE/$f" "$WORK/regen/$f" && ok || fail "$f differs"
done < "$WORK/committed.list"

run "the example package lints clean" mxlint --no-config "$EXAMPLE"
expect_rc 0
[ -z "$out" ] && ok || fail "findings on the example package"

finish
