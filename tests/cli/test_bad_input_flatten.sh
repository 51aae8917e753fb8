# Bad input to mxflatten, as a user gives it: every case checks the exit code, a message naming the file,
# and that nothing outside the intended output was created or changed.
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/snapshot.sh"
DATA="$SOURCE/tests/data/read"
CASE="$WORK/case"
mkdir -p "$CASE/pkg" "$CASE/inputs"
cp "$DATA/cycle_a.mtlx" "$DATA/cycle_b.mtlx" "$DATA/self_include.mtlx" "$DATA/ok.mtlx" "$CASE/inputs/"
: >"$CASE/inputs/empty.mtlx"
printf '\x00\x01\x02\xff\xfe garbage' >"$CASE/inputs/binary.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <nodedef name="ND_x" node="x">\n    <output na' >"$CASE/inputs/truncated.mtlx"
printf '<?xml version="1.0"?>\n<html/>\n' >"$CASE/inputs/html.mtlx"
# One file above the document's folder and one by absolute path: both lie outside any package made from it.
printf 'not an image, but a file all the same' >"$CASE/above.png"
printf 'not an image either' >"$CASE/absolute.png"
cat >"$CASE/inputs/escape.mtlx" <<XML
<?xml version="1.0"?>
<materialx version="1.39">
  <image name="img" type="color3">
    <input name="file" type="filename" value="../above.png"/>
  </image>
  <image name="abs" type="color3">
    <input name="file" type="filename" value="$CASE/absolute.png"/>
  </image>
</materialx>
XML
echo "precious" >"$CASE/pkg/keep.txt"

flatten_bad() {  # NAME FILE PATTERN: flattening FILE to out.mtlx fails (1) naming FILE, and writes nothing
  local before
  before=$(snapshot "$CASE")
  run "mxflatten: $1" mxflatten "$2" -o "$CASE/out.mtlx"
  expect_rc 1
  grep -qE -- "$3" "$WORK/stdout" "$WORK/stderr" && ok || fail "no message matching: $3"
  expect_unchanged "$CASE" "$before"
}
flatten_bad "empty file" "$CASE/inputs/empty.mtlx" "empty.mtlx: error"
flatten_bad "binary file" "$CASE/inputs/binary.mtlx" "binary.mtlx:1:[0-9]+: error"
flatten_bad "truncated file" "$CASE/inputs/truncated.mtlx" "truncated.mtlx:4:[0-9]+: error"
flatten_bad "not MaterialX" "$CASE/inputs/html.mtlx" "html.mtlx:2:1: error"
flatten_bad "XInclude cycle" "$CASE/inputs/cycle_a.mtlx" "cycle_b.mtlx:3:3: error: include cycle"
flatten_bad "self-include" "$CASE/inputs/self_include.mtlx" "self_include.mtlx:3:3: error"

before=$(snapshot "$CASE")
run "mxflatten: missing file" mxflatten "$CASE/inputs/none.mtlx" -o "$CASE/out.mtlx"
expect_rc 2
expect_err "none.mtlx"
expect_unchanged "$CASE" "$before"

# Output onto the input: mxflatten reads the input whole before it writes, so the file is replaced by its
# flattened self, a complete document (written to a temporary file and renamed).
cp "$CASE/inputs/ok.mtlx" "$CASE/self.mtlx"
run "mxflatten: -o onto the input" mxflatten "$CASE/self.mtlx" -o "$CASE/self.mtlx"
expect_rc 0
run "mxlint: what -o onto the input left" mxlint "$CASE/self.mtlx"
expect_rc 0
grep -q "<materialx" "$CASE/self.mtlx" && ok || fail "the input is no longer a document"
rm -f "$CASE/self.mtlx"
run "mxflatten: -o onto the input through another path" mxflatten "$CASE/inputs/ok.mtlx" -o "$CASE/inputs/../inputs/ok.mtlx"
expect_rc 0
[ -s "$CASE/inputs/ok.mtlx" ] && ok || fail "the input was lost"
run "mxlint: the input after -o onto itself" mxlint "$CASE/inputs/ok.mtlx"
expect_rc 0
cp "$DATA/ok.mtlx" "$CASE/inputs/ok.mtlx"

before=$(snapshot "$CASE")
run "mxflatten: -o into a missing folder" mxflatten "$CASE/inputs/ok.mtlx" -o "$CASE/no/such/out.mtlx"
[ "$rc" -ne 0 ] && ok || fail "writing into a missing folder succeeded"
expect_unchanged "$CASE" "$before"

before=$(snapshot "$CASE")
run "mxflatten: package over a non-empty folder" mxflatten "$CASE/inputs/ok.mtlx" --package "$CASE/pkg"
expect_rc 2
expect_err "pkg"
expect_unchanged "$CASE" "$before"
[ "$(cat "$CASE/pkg/keep.txt")" = precious ] && ok || fail "a file in the package folder was changed"

before=$(snapshot "$CASE")
run "mxflatten: filenames escaping the package" mxflatten "$CASE/inputs/escape.mtlx" --package "$CASE/newpkg"
expect_rc 0
# Nothing may be written outside the package folder: an escaping or absolute file is copied *into* the
# package under a safe name (docs/mxflatten.md), and the document refers to the copy.
expect_unchanged "$CASE" "$before" newpkg
! grep -qs '\.\./' "$CASE/newpkg"/*.mtlx && ok || fail "the packaged document still refers outside the package"
! grep -qs "\"$CASE" "$CASE/newpkg"/*.mtlx && ok || fail "the packaged document still refers to an absolute path"
[ "$(ls "$CASE/newpkg/textures" | wc -l)" -eq 2 ] && ok || fail "the two escaping files were not copied into the package"

finish
