# The pre-commit hooks of .pre-commit-hooks.yaml, run by the Debian pre-commit against a temporary git
# repository (`pre-commit try-repo`, offline): mxlint fails on a bad file and passes once it is fixed;
# mxlint-fix rewrites a fixable file, failing that once, then passes. The tools are taken from PATH as an
# installed mxkit's would be. (The mxlint-build hooks compile mxkit first, minutes: docs/ci-recipes.md.)
. "$(dirname "$0")/lib.sh"
command -v pre-commit >/dev/null 2>&1 || { echo "skipped: pre-commit is not installed"; exit 77; }
command -v git >/dev/null 2>&1 || { echo "skipped: git is not installed"; exit 77; }
git -C "$SOURCE" rev-parse --git-dir >/dev/null 2>&1 || { echo "skipped: $SOURCE is not a git checkout"; exit 77; }

export PATH="$BIN:$PATH" PRE_COMMIT_HOME="$WORK/pre-commit-cache"
export GIT_AUTHOR_NAME=mxkit GIT_AUTHOR_EMAIL=mxkit@example.invalid GIT_COMMITTER_NAME=mxkit GIT_COMMITTER_EMAIL=mxkit@example.invalid
repo="$WORK/repo"
mkdir -p "$repo"
git -C "$repo" init -q .

# try HOOK: runs the hook of this source tree (with its uncommitted changes) on every file of the repository.
try() {
  current="$1"
  (cd "$repo" && git add -A && pre-commit try-repo "$SOURCE" "$2" --all-files) >"$WORK/stdout" 2>"$WORK/stderr"
  rc=$?
}

cat >"$repo/material.mtlx" <<'MTLX'
<?xml version="1.0"?>
<materialx version="1.39">
  <no_such_node name="n" type="float"/>
</materialx>
MTLX
echo "not MaterialX" >"$repo/notes.txt"
try "mxlint on a bad file" mxlint
expect_rc 1
expect_out "material.mtlx:3:3: error: .*\[spec/unknown-node\]"
expect_no_out "notes.txt"

sed -i 's/no_such_node/constant/' "$repo/material.mtlx"
try "mxlint once the file is fixed" mxlint
expect_rc 0
expect_out "^mxlint\.+Passed$"

cp -r "$SOURCE/tests/data/lint/naming/support/fixlib" "$repo/fixlib"
try "mxlint-fix renames the misnamed definitions" mxlint-fix
expect_rc 1
expect_out "files were modified by this hook"
expect_out "renamed nodedef ND_fixme_boolean4 to ND_fixme_float"
grep -q 'name="ND_fixme_float"' "$repo/fixlib/fixlib_defs.mtlx" && ok || fail "fixlib_defs.mtlx is not fixed"
try "mxlint-fix on fixed files" mxlint-fix
expect_rc 0
expect_out "^mxlint --fix\.+Passed$"
finish
