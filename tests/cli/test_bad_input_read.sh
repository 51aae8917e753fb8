# Bad input to the reading path, as a user (or another program) gives it, through mxlint and mxeval: each
# case checks the exit code, a message naming the file (and line where there is one), and that no file in
# the work folder was created or changed.
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/snapshot.sh"
DATA="$SOURCE/tests/data/read"
CASE="$WORK/case"
mkdir -p "$CASE/sub"

cp "$DATA/cycle_a.mtlx" "$DATA/cycle_b.mtlx" "$DATA/self_include.mtlx" "$DATA/malformed.mtlx" "$CASE/"
: >"$CASE/empty.mtlx"
printf '\x00\x01\x02\xff\xfe\x89PNG garbage' >"$CASE/binary.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <nodedef name="ND_x" node="x">\n    <output na' >"$CASE/truncated.mtlx"
printf '<?xml version="1.0"?>\n<html>\n  <body/>\n</html>\n' >"$CASE/not_materialx.mtlx"
printf '{"materialx": "1.39", "nodes": []}\n' >"$CASE/json.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <constant name="c\xc3\x28" type="float"/>\n</materialx>\n' >"$CASE/bad_utf8.mtlx"
printf '\xff\xfe<\x00m\x00' >"$CASE/utf16.mtlx"
cat >"$CASE/entities.mtlx" <<'XML'
<?xml version="1.0"?>
<!DOCTYPE lolz [
 <!ENTITY lol "lol">
 <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
 <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
 <!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
 <!ENTITY lol9 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
 <!ENTITY ext SYSTEM "file:///etc/passwd">
]>
<materialx version="1.39">
  <constant name="c" type="string" doc="&lol9;&ext;">
    <input name="value" type="string" value="&lol9;"/>
  </constant>
</materialx>
XML
# 100,000 nested elements on one line (a generator gone wrong).
{
  printf '<?xml version="1.0"?>\n<materialx version="1.39">'
  printf '<nodegraph name="g">%.0s' {1..100000}
  printf '</nodegraph>%.0s' {1..100000}
  printf '</materialx>\n'
} >"$CASE/deep.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <xi:include href="sub/inc.mtlx"/>\n</materialx>\n' >"$CASE/includes_sub.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <xi:include href="../includes_sub.mtlx"/>\n</materialx>\n' >"$CASE/sub/inc.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <xi:include href="missing/nowhere.mtlx"/>\n</materialx>\n' >"$CASE/missing_include.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <xi:include href="sub"/>\n</materialx>\n' >"$CASE/include_folder.mtlx"
# nodegraph= without output= naming a nodegraph that has no output (mxlint crashed on it).
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <nodegraph name="g">\n    <constant name="c" type="float"/>\n  </nodegraph>\n  <add name="a" type="float">\n    <input name="in1" type="float" nodegraph="g"/>\n  </add>\n  <output name="o" type="float" nodename="a"/>\n</materialx>\n' >"$CASE/no_output.mtlx"
BEFORE=$(snapshot "$CASE")

# check_both NAME FILE ELEMENT RC PATTERN: mxlint FILE and mxeval FILE ELEMENT both exit RC with PATTERN
# in their messages (mxlint prints diagnostics on stdout, mxeval on stderr), and touch nothing.
check_both() {
  local name=$1 file=$2 element=$3 code=$4 pattern=$5
  run "mxlint: $name" mxlint "$file"
  expect_rc "$code"
  expect_out "$pattern"
  expect_unchanged "$CASE" "$BEFORE"
  run "mxeval: $name" mxeval "$file" "$element"
  expect_rc "$code"
  expect_err "$pattern"
  expect_unchanged "$CASE" "$BEFORE"
}

check_both "empty file" "$CASE/empty.mtlx" c 1 "empty.mtlx: error: the file is empty.*\[xml/empty\]"
check_both "binary file" "$CASE/binary.mtlx" c 1 "binary.mtlx:1:[0-9]+: error: .*\[xml/encoding\]"
check_both "truncated file" "$CASE/truncated.mtlx" c 1 "truncated.mtlx:4:[0-9]+: error: malformed XML.*\[xml/syntax\]"
check_both "HTML, not MaterialX" "$CASE/not_materialx.mtlx" c 1 "not_materialx.mtlx:2:1: error: the root element is <html>.*\[xml/not-materialx\]"
check_both "JSON, not MaterialX" "$CASE/json.mtlx" c 1 "json.mtlx:1:[0-9]+: error: .*\[xml/(syntax|no-root)\]"
check_both "invalid UTF-8" "$CASE/bad_utf8.mtlx" c 1 "bad_utf8.mtlx:3:20: error: invalid UTF-8 \(byte 0xC3\).*\[xml/encoding\]"
check_both "UTF-16" "$CASE/utf16.mtlx" c 1 "utf16.mtlx:1:1: error: .*\[xml/encoding\]"
check_both "malformed XML" "$CASE/malformed.mtlx" c 1 "malformed.mtlx:5:5: error: malformed XML.*\[xml/syntax\]"
check_both "100,000 nested elements" "$CASE/deep.mtlx" g 1 "deep.mtlx:2:[0-9]+: error: elements nest deeper than 256 levels.*\[xml/(too-deep|syntax)\]"
check_both "XInclude cycle" "$CASE/cycle_a.mtlx" x 1 "cycle_b.mtlx:3:3: error: include cycle: cycle_a.mtlx -> cycle_b.mtlx -> cycle_a.mtlx \[xinclude/cycle\]"
check_both "self-include" "$CASE/self_include.mtlx" x 1 "self_include.mtlx:3:3: error: the document includes itself.*\[xinclude/cycle\]"
check_both "XInclude cycle through a subfolder and .." "$CASE/includes_sub.mtlx" x 1 "inc.mtlx:3:3: error: include cycle: .*\[xinclude/cycle\]"
check_both "missing included file" "$CASE/missing_include.mtlx" x 1 "missing_include.mtlx:3:3: error: cannot find included file 'missing/nowhere.mtlx'.*\[xinclude/unresolved\]"
check_both "nodegraph= naming a nodegraph with no output" "$CASE/no_output.mtlx" o 1 "no_output.mtlx:7:[0-9]+: error: nodegraph 'g' has no output"
check_both "a folder included as a file" "$CASE/include_folder.mtlx" x 1 "include_folder.mtlx:3:3: error: .*sub.*"

# Entity expansion: the DOCTYPE is ignored (the reader warns; mxlint's xml/doctype rule makes it an error),
# no entity is expanded (no billion laughs, no file read through an external entity), and reading finishes
# at once.
run "mxlint: entity-expansion DOCTYPE" mxlint "$CASE/entities.mtlx"
expect_rc 1
expect_out "entities.mtlx:2:1: (warning|error): a DOCTYPE is ignored.*\[xml/doctype\]"
expect_no_out "root:"
expect_unchanged "$CASE" "$BEFORE"
run "mxeval: entity-expansion DOCTYPE" mxeval "$CASE/entities.mtlx" c
expect_no_out "lollollol"
expect_no_out "root:"
expect_unchanged "$CASE" "$BEFORE"

# Missing files and folders: a usage error (2), naming the path.
run "mxlint: missing file" mxlint "$CASE/none.mtlx"
expect_rc 2
expect_err "'$CASE/none.mtlx' does not exist"
run "mxlint: missing folder" mxlint "$CASE/no/such/folder"
expect_rc 2
expect_err "'$CASE/no/such/folder' does not exist"
run "mxeval: missing file" mxeval "$CASE/none.mtlx" c
expect_rc 2
expect_err "'$CASE/none.mtlx' does not exist"
run "mxeval: a folder given as the file" mxeval "$CASE/sub" c
expect_rc 1
expect_err "sub: error: cannot read: it is a directory \[io/unreadable\]"
run "mxlint: a missing --library folder" mxlint --library "$CASE/nolib" "$CASE/cycle_a.mtlx"
[ "$rc" -ne 0 ] && ok || fail "a missing --library folder is accepted silently"
run "mxeval: a missing --library folder" mxeval --library "$CASE/nolib" "$CASE/cycle_a.mtlx" x
expect_rc 2
expect_err "nolib' is not a folder"
expect_unchanged "$CASE" "$BEFORE"

# A folder of bad files: every file is reported, none stops the others.
run "mxlint: a folder of bad files" mxlint "$CASE"
expect_rc 1
expect_out "empty.mtlx: error"
expect_out "deep.mtlx:2:[0-9]+: error"
expect_out "utf16.mtlx:1:1: error"
expect_err "[0-9]+ file\(s\) checked"
expect_unchanged "$CASE" "$BEFORE"

finish
