# mxlint --lsp driven over stdio as an editor drives it (tests/cli/lsp_session.py): initialize, didOpen with
# diagnostics at their exact range, the quick fix, hover, go to definition, didChange, shutdown and exit;
# and bad input (bad framing, no JSON, requests before initialize, input ending mid-message).
. "$(dirname "$0")/lib.sh"
command -v python3 >/dev/null || { echo "skipped: python3 is not installed"; exit 77; }
cp -r "$SOURCE/tests/data/lsp" "$WORK/project"
current="the LSP session"
python3 "$SOURCE/tests/cli/lsp_session.py" "$BIN/mxlint" "$WORK/project" >"$WORK/stdout" 2>"$WORK/stderr"
rc=$?
cat "$WORK/stdout"
expect_rc 0

run "--lsp takes no PATH" mxlint --lsp doc.mtlx
expect_rc 2
expect_err "--lsp takes no PATH"
run "--help mentions --lsp" mxlint --help
expect_out "--lsp"
finish
