# Shared helpers for the CLI tests: run a tool as a user would and check what it did.
# Each test script sources this, calls `run` and the `expect_*` checks, and ends with `finish`.
set -u

BIN="${MXKIT_BIN:?MXKIT_BIN must name the folder holding the built tools}"
SOURCE="${MXKIT_SOURCE:?MXKIT_SOURCE must name the source tree}"
CORPUS="${MXKIT_CORPUS_DIR:-}"
export NO_COLOR=1

WORK=$(mktemp -d "${TMPDIR:-/tmp}/mxkit-cli.XXXXXX")
trap 'rm -rf "$WORK"' EXIT

passed=0
failed=0
current=""

# run NAME TOOL ARGS... : runs the tool with stdin closed; sets $rc, $out, $err.
run() {
  current="$1"
  shift
  local tool="$1"
  shift
  "$BIN/$tool" "$@" </dev/null >"$WORK/stdout" 2>"$WORK/stderr"
  rc=$?
  out=$(cat "$WORK/stdout")
  err=$(cat "$WORK/stderr")
}

fail() {
  failed=$((failed + 1))
  echo "FAIL: $current: $*"
  echo "  exit code: $rc"
  echo "  stdout: $(head -c 2000 "$WORK/stdout")"
  echo "  stderr: $(head -c 2000 "$WORK/stderr")"
}
ok() { passed=$((passed + 1)); }

expect_rc() { [ "$rc" -eq "$1" ] && ok || fail "expected exit code $1"; }
expect_out() { grep -qE -- "$1" "$WORK/stdout" && ok || fail "stdout does not match: $1"; }
expect_err() { grep -qE -- "$1" "$WORK/stderr" && ok || fail "stderr does not match: $1"; }
expect_no_out() { grep -qE -- "$1" "$WORK/stdout" && fail "stdout unexpectedly matches: $1" || ok; }

# A test that needs the shared corpus calls this; without it the script reports itself skipped.
need_corpus() {
  if [ -z "$CORPUS" ] || [ ! -d "$CORPUS/materialx" ]; then
    echo "skipped: the shared MaterialX corpus is not here (MXKIT_CORPUS_DIR='$CORPUS')"
    exit 77
  fi
}

finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
