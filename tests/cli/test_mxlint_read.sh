# mxlint reports read errors with file:line:col and exits 1; clean files exit 0; bad usage exits 2.
. "$(dirname "$0")/lib.sh"
DATA="$SOURCE/tests/data/read"

run "clean document" mxlint "$DATA/ok.mtlx"
expect_rc 0
expect_err "1 file\(s\) checked, 0 error"

run "malformed XML" mxlint "$DATA/malformed.mtlx"
expect_rc 1
expect_out "malformed.mtlx:5:5: error: malformed XML: closing tag </nodedef> does not match.*\[xml/syntax\]"

run "empty file" mxlint "$DATA/empty.mtlx"
expect_rc 1
expect_out "empty.mtlx: error: the file is empty.*\[xml/empty\]"

printf '\x00\x01\x02\xff\xfe garbage' > "$WORK/binary.mtlx"
run "binary file" mxlint "$WORK/binary.mtlx"
expect_rc 1
expect_out "binary.mtlx:1:[0-9]+: error: .*\[xml/encoding\]"

run "not MaterialX" mxlint "$DATA/not_materialx.mtlx"
expect_rc 1
expect_out "not_materialx.mtlx:1:1: error: the root element is <html>"

run "missing include" mxlint "$DATA/missing_include.mtlx"
expect_rc 1
expect_out "missing_include.mtlx:3:3: error: cannot find included file 'nowhere.mtlx'.*\[xinclude/unresolved\]"

run "include cycle" mxlint "$DATA/cycle_a.mtlx"
expect_rc 1
expect_out "error: include cycle: cycle_a.mtlx -> cycle_b.mtlx -> cycle_a.mtlx \[xinclude/cycle\]"

run "self include" mxlint "$DATA/self_include.mtlx"
expect_rc 1
expect_out "self_include.mtlx:3:3: error: the document includes itself"

run "syntax error in an included file" mxlint "$DATA/includes_broken.mtlx"
expect_rc 1
expect_out "malformed.mtlx:5:5: error: malformed XML: closing tag </nodedef> does not match"
expect_out "includes_broken.mtlx:3:3: note: included from here"

run "a folder is searched recursively and sorted" mxlint "$DATA"
expect_rc 1
expect_err "[0-9]+ file\(s\) checked"

run "nonexistent path" mxlint "$WORK/none.mtlx"
expect_rc 2
expect_err "does not exist"

run "no path" mxlint
expect_rc 2
expect_err "no PATH given"

run "leniency is an info-level finding (a note), exit 0" mxlint "$DATA/raw_lt.mtlx"
expect_rc 0
expect_out "raw_lt.mtlx:4:[0-9]+: note: .*raw '<'.*\[xml/raw-lt-in-attribute\]"

run "quiet prints errors only" mxlint -q "$DATA/ok.mtlx"
expect_rc 0
[ -z "$out$err" ] && ok || fail "expected no output"

# 100,000 nested elements: a clear error, no crash.
{ printf '<materialx version="1.39">'; for i in $(seq 100000); do printf '<a>'; done; for i in $(seq 100000); do printf '</a>'; done; printf '</materialx>'; } > "$WORK/deep.mtlx"
run "deep nesting" mxlint "$WORK/deep.mtlx"
expect_rc 1
expect_out "deep.mtlx:1:[0-9]+: error: elements nest deeper than 256 levels"

# The search path: --path first, then MATERIALX_SEARCH_PATH, then the libraries.
mkdir -p "$WORK/p1" "$WORK/e1" "$WORK/e2"
current="print-search-path"
MATERIALX_SEARCH_PATH="$WORK/e1:$WORK/e2" "$BIN/mxlint" --path "$WORK/p1" --print-search-path >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
[ "$(sed -n 2p "$WORK/stdout")" = "$WORK/p1	--path" ] && ok || fail "line 2 should be the --path entry"
[ "$(sed -n 3p "$WORK/stdout")" = "$WORK/e1	MATERIALX_SEARCH_PATH" ] && ok || fail "line 3 should be the first environment entry"
[ "$(sed -n 4p "$WORK/stdout")" = "$WORK/e2	MATERIALX_SEARCH_PATH" ] && ok || fail "line 4 should be the second environment entry"
expect_out "library$"

run "--no-default-libraries drops the embedded libraries" mxlint --no-default-libraries --print-search-path
expect_no_out "library$"

# An include found through --path.
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <nodedef name="ND_x" node="x"><output name="out" type="float"/></nodedef>\n</materialx>\n' > "$WORK/p1/found.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <xi:include href="found.mtlx"/>\n</materialx>\n' > "$WORK/uses_path.mtlx"
run "include through --path" mxlint --path "$WORK/p1" "$WORK/uses_path.mtlx"
expect_rc 0
run "the same include without --path" mxlint "$WORK/uses_path.mtlx"
expect_rc 1
current="include through MATERIALX_SEARCH_PATH"
MATERIALX_SEARCH_PATH="$WORK/e1:$WORK/p1" "$BIN/mxlint" "$WORK/uses_path.mtlx" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
finish
