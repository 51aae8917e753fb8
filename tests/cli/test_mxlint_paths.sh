# mxlint's paths as a pipeline meets them: findings and baselines keyed on the path from the project root
# whatever the spelling (pre-commit passes single staged files), stale baseline entries, exclude globs,
# hidden and git-ignored entries, --fix across the project and its refusals, --diff writing nothing.
. "$(dirname "$0")/lib.sh"
LINT="$SOURCE/tests/data/lint"
FIXLIB="$SOURCE/tests/data/lint/naming/support/fixlib"

# A project: a .mxlint.json at its top, two library-less documents with findings in libraries/bxdf.
P="$WORK/proj"
mkdir -p "$P/libraries/bxdf" "$P/other"
echo '{}' > "$P/.mxlint.json"
cp "$LINT/spec/missing-version.mtlx" "$P/libraries/bxdf/warns.mtlx"
cp "$LINT/spec/unknown-node.mtlx" "$P/libraries/bxdf/errs.mtlx"
cp "$LINT/spec/missing-version.mtlx" "$P/other/warns2.mtlx"
cd "$P"

# ---- Baselines: the same keys from every spelling ------------------------------------------------------
run "--write-baseline with '.'" mxlint --write-baseline base.json .
expect_rc 0
expect_err "recorded 4 finding\(s\) in base.json"
grep -q '"file": "libraries/bxdf/errs.mtlx"' base.json && ok || fail "baseline paths are relative to the project root"
grep -q '"\./' base.json && fail "no ./ in baseline paths" || ok
cp base.json base-orig.json
for spelling in libraries ./libraries "$P/libraries" libraries/bxdf/errs.mtlx ./libraries/bxdf/../bxdf/errs.mtlx "$P/libraries/bxdf/errs.mtlx"; do
  run "--baseline hides the recorded findings: mxlint $spelling" mxlint --baseline base.json "$spelling"
  expect_rc 0
  expect_err "0 error\(s\), 0 warning\(s\), 0 info\(s\), [23] hidden by the baseline"
  [ -z "$out" ] && ok || fail "nothing is reported"
done
cd "$P/libraries/bxdf"
run "--baseline from a subfolder, a single file as pre-commit passes it" mxlint --baseline ../../base.json errs.mtlx
expect_rc 0
expect_err "0 warning\(s\), 0 info\(s\), 2 hidden by the baseline"
cd "$P"
mkdir -p "$WORK/git" && cp -r "$P/libraries" "$WORK/git/"
if command -v git >/dev/null; then
  git -C "$WORK/git" init -q
  cd "$WORK/git/libraries"
  run "without .mxlint.json the git top level is the root (--no-config too)" mxlint --no-config --write-baseline "$WORK/gitbase.json" bxdf
  grep -q '"file": "libraries/bxdf/errs.mtlx"' "$WORK/gitbase.json" && ok || fail "keyed from the git top level: $(cat "$WORK/gitbase.json")"
  cd "$P"
fi

# ---- Stale entries --------------------------------------------------------------------------------------
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n</materialx>\n' > "$P/libraries/bxdf/warns.mtlx"
run "a fixed finding's entry is reported as lint/stale-baseline, at its line in the baseline" mxlint --baseline base.json libraries
expect_rc 0
expect_out "^base.json:[0-9]+:1: warning: the baseline entry for libraries/bxdf/warns.mtlx \[spec/missing-version\] .* matches no finding any more.* \[lint/stale-baseline\]"
line=$(grep -n '"file": "libraries/bxdf/warns.mtlx"' base.json | cut -d: -f1)
expect_out "^base.json:$((line - 1)):1: "
run "an entry of a file not linted is not stale" mxlint --baseline base.json libraries/bxdf/errs.mtlx
expect_no_out "stale-baseline"
run "--ignore lint/stale-baseline silences it" mxlint --baseline base.json --ignore lint/stale-baseline libraries
[ -z "$out" ] && ok || fail "nothing is reported"
run "--write-baseline on a subset keeps the other files' entries" mxlint --write-baseline base.json libraries/bxdf/errs.mtlx
expect_err "recorded 2 finding\(s\) in base.json \(dropped 0 stale entries, kept 2 of files not linted\)"
grep -q 'libraries/bxdf/warns.mtlx' base.json && grep -q 'other/warns2.mtlx' base.json && ok || fail "entries of files not linted are kept"
run "--write-baseline prunes the stale entries of the files it lints" mxlint --write-baseline base.json libraries
expect_err "dropped 1 stale entry, kept 1 of files not linted"
grep -q 'libraries/bxdf/warns.mtlx' base.json && fail "the stale entry is dropped" || ok
run "after pruning nothing is stale" mxlint --baseline base.json .
expect_no_out "stale-baseline"
expect_rc 0
echo 'not json' > notabaseline.txt
run "--write-baseline onto a file that is no baseline: exit 2, file kept" mxlint --write-baseline notabaseline.txt libraries
expect_rc 2
expect_err "'notabaseline.txt' exists and is not a baseline"
[ "$(cat notabaseline.txt)" = "not json" ] && ok || fail "the file is kept"

# ---- Exclude, hidden and ignored entries ---------------------------------------------------------------
E="$WORK/excl"
mkdir -p "$E/lib" "$E/.hidden" "$E/vendor/x" "$E/build" "$E/lib/old"
for f in lib/a.mtlx .hidden/h.mtlx vendor/x/v.mtlx build/b.mtlx lib/old/o.mtlx lib/keep_old.mtlx; do cp "$LINT/spec/missing-version.mtlx" "$E/$f"; done
cd "$E"
run "a folder's hidden entries are skipped" mxlint --no-config .
expect_err "^mxlint: 5 file\(s\) checked"
expect_no_out "hidden"
run "--no-ignore lints them" mxlint --no-config --no-ignore .
expect_err "^mxlint: 6 file\(s\) checked"
run "a hidden folder named on the command line is linted" mxlint --no-config .hidden
expect_err "^mxlint: 1 file\(s\) checked"
run "--exclude: a name anywhere, a path from the root" mxlint --no-config --exclude old --exclude 'vendor/**' --exclude '*_old.mtlx' .
expect_err "^mxlint: 2 file\(s\) checked"
expect_no_out "vendor|old"
run "--exclude applies to files named on the command line" mxlint --no-config --exclude 'vendor/**' vendor/x/v.mtlx lib/a.mtlx
expect_err "^mxlint: 1 file\(s\) checked"
echo '{"exclude": ["vendor", "lib/old/**"]}' > .mxlint.json
run ".mxlint.json exclude" mxlint .
expect_err "^mxlint: 3 file\(s\) checked"
expect_no_out "vendor/|lib/old/"
printf '{\n  "exclude": "vendor"\n}\n' > .mxlint.json
run "bad input: exclude not a list" mxlint .
expect_rc 2
expect_err "\.mxlint\.json:2:3: error: 'exclude' must be a list of strings"
printf '{\n  "exclude": ["/abs"]\n}\n' > .mxlint.json
run "bad input: an absolute exclude glob" mxlint .
expect_rc 2
expect_err "\.mxlint\.json:2:3: error: 'exclude' globs are relative"
rm .mxlint.json
run "bad input: --exclude with an absolute glob" mxlint --no-config --exclude /x .
expect_rc 2
expect_err "--exclude '/x': a glob is relative to the project root"
run "bad input: --exclude without a glob" mxlint --no-config . --exclude
expect_rc 2
if command -v git >/dev/null; then
  git init -q "$E" && printf 'build/\n*.tmp.mtlx\n' > "$E/.gitignore"
  cp "$LINT/spec/missing-version.mtlx" "$E/lib/scratch.tmp.mtlx"
  cp "$LINT/spec/missing-version.mtlx" "$E/lib/tracked.tmp.mtlx"
  git -C "$E" add -f lib/tracked.tmp.mtlx
  run "git-ignored entries are skipped; a tracked file matching .gitignore is not" mxlint --no-config .
  expect_err "^mxlint: 5 file\(s\) checked"
  expect_no_out "build/b.mtlx|scratch.tmp.mtlx"
  expect_out "tracked.tmp.mtlx"
  run "--no-ignore lints ignored files too" mxlint --no-config --no-ignore .
  expect_err "^mxlint: 8 file\(s\) checked"
  run "an ignored file named on the command line is linted" mxlint --no-config build/b.mtlx
  expect_err "^mxlint: 1 file\(s\) checked"
  mkdir -p "$WORK/nogit" && ln -sf /bin/false "$WORK/nogit/git"
  run_nogit() { current="$1"; shift; PATH="$WORK/nogit" "$BIN/mxlint" "$@" </dev/null >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?; out=$(cat "$WORK/stdout"); }
  run_nogit "when git fails, a note says .gitignore is not applied" --no-config .
  expect_rc 0
  expect_err "note: git could not list the ignored files below '.'.*\.gitignore is not applied"
fi

# ---- --fix across the project --------------------------------------------------------------------------
F="$WORK/fixproj"
mkdir -p "$F/libs" "$F/materials"
echo '{}' > "$F/.mxlint.json"
cp -r "$FIXLIB" "$F/libs/fixlib"
cat > "$F/materials/uses.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <fixme name="f1" type="float" nodedef="ND_fixme_boolean4"/>
</materialx>
XML
cp -r "$F" "$WORK/fixproj-orig"
cd "$F"
run "--diff prints the renames across the project as a diff" mxlint --diff --select naming libs/fixlib
expect_rc 1
expect_out "^--- materials/uses.mtlx"
expect_out "^\+  <fixme name=\"f1\" type=\"float\" nodedef=\"ND_fixme_float\"/>"
diff -r "$WORK/fixproj-orig" "$F" >/dev/null && ok || fail "--diff wrote nothing"
run "--fix on the library renames the reference in a material outside it" mxlint --fix --select naming libs/fixlib
expect_rc 0
grep -q 'nodedef="ND_fixme_float"' materials/uses.mtlx && ok || fail "the material's reference is renamed"
run "the material lints clean of the missing nodedef" mxlint materials/uses.mtlx
expect_no_out "does not exist"
cd "$WORK" && rm -rf "$F" && cp -r "$WORK/fixproj-orig" "$F" && cd "$F"
ln -s "$WORK/nowhere.mtlx" "$F/materials/dangling.mtlx"
run "--fix refuses when a document under the root cannot be read, naming it" mxlint --fix --select naming libs/fixlib
expect_rc 2
expect_err "not renamed .*ND_fixme_boolean4.*: cannot read 'materials/dangling.mtlx', which may refer to them; nothing was changed"
rm "$F/materials/dangling.mtlx"
diff -r "$WORK/fixproj-orig" "$F" >/dev/null && ok || fail "nothing changed: $(diff -r "$WORK/fixproj-orig" "$F")"
cd "$WORK"
finish
