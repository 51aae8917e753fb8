# Bad input to mxflatten, as a user gives it: every case checks the exit code, a message naming the file,
# and that nothing outside the intended output was created or changed. mxflatten is being written on
# another branch: until its --help stops saying "Not yet", the script reports itself skipped, and each case
# that needs a flag checks that --help offers it.
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/snapshot.sh"
if ! has_flag mxflatten; then
  echo "skipped: mxflatten is not implemented in this build (its --help says 'Not yet')"
  exit 77
fi
DATA="$SOURCE/tests/data/read"
CASE="$WORK/case"
mkdir -p "$CASE/pkg" "$CASE/inputs"
cp "$DATA/cycle_a.mtlx" "$DATA/cycle_b.mtlx" "$DATA/self_include.mtlx" "$DATA/ok.mtlx" "$CASE/inputs/"
: >"$CASE/inputs/empty.mtlx"
printf '\x00\x01\x02\xff\xfe garbage' >"$CASE/inputs/binary.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <nodedef name="ND_x" node="x">\n    <output na' >"$CASE/inputs/truncated.mtlx"
printf '<?xml version="1.0"?>\n<html/>\n' >"$CASE/inputs/html.mtlx"
cat >"$CASE/inputs/escape.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <image name="img" type="color3">
    <input name="file" type="filename" value="../../../../etc/passwd"/>
  </image>
  <image name="abs" type="color3">
    <input name="file" type="filename" value="/etc/hostname"/>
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
if has_flag mxflatten -o; then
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

  # Output onto the input: the input must survive whole, whatever the tool decides.
  cp "$CASE/inputs/ok.mtlx" "$CASE/self.mtlx"
  before=$(snapshot "$CASE")
  run "mxflatten: -o onto the input" mxflatten "$CASE/self.mtlx" -o "$CASE/self.mtlx"
  if [ "$rc" -eq 0 ]; then
    # Allowed only if the result is the flattened input, a complete document.
    run "mxlint: what -o onto the input left" mxlint "$CASE/self.mtlx"
    expect_rc 0
  else
    expect_rc 2
    expect_err "self.mtlx"
    expect_unchanged "$CASE" "$before"
  fi
  rm -f "$CASE/self.mtlx"
  before=$(snapshot "$CASE")
  run "mxflatten: -o onto the input through another path" mxflatten "$CASE/inputs/ok.mtlx" -o "$CASE/inputs/../inputs/ok.mtlx"
  [ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] && ok || fail "expected 0 or 2"
  [ -s "$CASE/inputs/ok.mtlx" ] && ok || fail "the input was lost"
  run "mxlint: the input after -o onto itself" mxlint "$CASE/inputs/ok.mtlx"
  expect_rc 0
  cp "$DATA/ok.mtlx" "$CASE/inputs/ok.mtlx"

  before=$(snapshot "$CASE")
  run "mxflatten: -o into a missing folder" mxflatten "$CASE/inputs/ok.mtlx" -o "$CASE/no/such/out.mtlx"
  [ "$rc" -ne 0 ] && ok || fail "writing into a missing folder succeeded"
  expect_unchanged "$CASE" "$before"
else
  skip_case "mxflatten -o cases" "mxflatten --help offers no -o"
fi

if has_flag mxflatten --package; then
  before=$(snapshot "$CASE")
  run "mxflatten: package over a non-empty folder" mxflatten "$CASE/inputs/ok.mtlx" --package "$CASE/pkg"
  expect_rc 2
  expect_err "pkg"
  expect_unchanged "$CASE" "$before"
  [ "$(cat "$CASE/pkg/keep.txt")" = precious ] && ok || fail "a file in the package folder was changed"

  before=$(snapshot "$CASE")
  run "mxflatten: filenames escaping the package" mxflatten "$CASE/inputs/escape.mtlx" --package "$CASE/newpkg"
  [ "$rc" -eq 1 ] || [ "$rc" -eq 0 ] && ok || fail "expected 0 (resources kept out) or 1"
  # Nothing may be written outside the package folder: an escaping or absolute file is copied *into* the
  # package under a safe name (docs/mxflatten.md), and the document refers to the copy.
  expect_unchanged "$CASE" "$before" newpkg
  if [ -d "$CASE/newpkg" ]; then
    ! grep -qs '\.\./' "$CASE/newpkg"/*.mtlx && ok || fail "the packaged document still refers outside the package"
  fi
else
  skip_case "mxflatten --package cases" "mxflatten --help offers no --package"
fi

finish
