# mxlint's lint layer as a user drives it: formats, selection, configuration, suppressions, baselines,
# library context, exit codes and bad input.
. "$(dirname "$0")/lib.sh"
LINT="$SOURCE/tests/data/lint"

# ---- Formats -------------------------------------------------------------------------------------------
run "text: file:line:col: severity: message [rule]" mxlint --no-config "$LINT/spec/duplicate-name.mtlx"
expect_rc 1
expect_out "duplicate-name.mtlx:6:5: error: another element in the same scope is already named 'n1' \[spec/duplicate-name\]"
expect_out "^  .*duplicate-name.mtlx:4:5: note: the first 'n1' is here"
expect_err "1 file\(s\) checked, 1 error\(s\), 0 warning\(s\), 0 info\(s\)"

run "json" mxlint --no-config --format json "$LINT/spec/duplicate-name.mtlx" "$LINT/spec/missing-version.mtlx"
expect_rc 1
echo "$out" > "$WORK/report.json"
python3 - "$WORK/report.json" <<'PY' && ok || fail "json report shape"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["tool"] == "mxlint" and r["version"]
assert len(r["files"]) == 2
d = r["diagnostics"]
assert {x["rule"] for x in d} == {"spec/duplicate-name", "spec/missing-version"}, d
dup = [x for x in d if x["rule"] == "spec/duplicate-name"][0]
assert dup["severity"] == "error" and dup["line"] == 6 and dup["column"] == 5 and dup["element"] == "NG_a/n1", dup
assert dup["file"].endswith("tests/data/lint/spec/duplicate-name.mtlx")
assert r["summary"] == {"files": 2, "errors": 1, "warnings": 1, "infos": 0}, r["summary"]
PY

run "sarif" mxlint --no-config --format sarif "$LINT/spec/graph-cycle.mtlx"
expect_rc 1
echo "$out" > "$WORK/report.sarif"
python3 - "$WORK/report.sarif" <<'PY' && ok || fail "sarif shape"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["version"] == "2.1.0"
run = s["runs"][0]
rules = run["tool"]["driver"]["rules"]
res = run["results"]
assert len(res) == 2 and all(x["ruleId"] == "spec/graph-cycle" for x in res)
r = rules[res[0]["ruleIndex"]]
assert r["id"] == "spec/graph-cycle" and r["shortDescription"]["text"] and r["fullDescription"]["text"] and r["help"]["text"]
loc = res[0]["locations"][0]["physicalLocation"]
assert loc["artifactLocation"]["uri"].endswith("graph-cycle.mtlx") and loc["region"]["startLine"] == 9
PY

run "github" mxlint --no-config --format github "$LINT/spec/unknown-colorspace.mtlx" "$LINT/spec/invalid-name.mtlx"
expect_rc 1
expect_out "^::warning file=.*unknown-colorspace.mtlx,line=5,col=59,title=spec/unknown-colorspace::unknown colour space 'sRGB'"
expect_out "^::error file=.*invalid-name.mtlx,line=4,col=14,title=spec/invalid-name::"
run "github: info is a notice" mxlint --no-config --format github "$LINT/xml/raw-lt-in-attribute.mtlx"
expect_rc 0
expect_out "^::notice file="

run "-o writes the report to a file, nothing on stdout" mxlint --no-config --format json -o "$WORK/out.json" "$LINT/spec/duplicate-name.mtlx"
expect_rc 1
[ -z "$out" ] && ok || fail "stdout should be empty"
python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$WORK/out.json" && ok || fail "out.json is not JSON"
ls "$WORK" | grep -q '\.tmp' && fail "temporary file left behind" || ok
run "-o into a missing folder: exit 2" mxlint --no-config -o "$WORK/nowhere/out.txt" "$LINT/spec/duplicate-name.mtlx"
expect_rc 2

run "--statistics" mxlint --no-config --statistics "$LINT/spec"
expect_rc 1
expect_out "^ +[0-9]+  spec/invalid-connection +A connection names nothing"
expect_no_out "\[spec/"

run "--quiet prints error-level findings only" mxlint --no-config -q "$LINT/spec/defaultgeomprop-value.mtlx" "$LINT/spec/version.mtlx"
expect_rc 1
expect_out "\[spec/version\]"
expect_no_out "defaultgeomprop-value"
[ -z "$err" ] && ok || fail "quiet: stderr should be empty"

# ---- Rules ---------------------------------------------------------------------------------------------
run "--list-rules" mxlint --list-rules
expect_rc 0
expect_out "^spec/graph-cycle +error +Nodes of a graph feed themselves"
expect_out "^xml/syntax "
run "--list-rules --select" mxlint --list-rules --select xinclude
expect_no_out "^spec/"
expect_out "^xinclude/cycle"
run "--list-rules --format markdown is docs/rules/README.md" mxlint --list-rules --format markdown
expect_rc 0
[ "$out" = "$(cat "$SOURCE/docs/rules/README.md")" ] && ok || fail "docs/rules/README.md is stale (scripts/generate-rule-docs.sh)"
for family in lint spec xinclude xml; do
  run "docs/rules/$family.md is up to date" mxlint --list-rules --format markdown --select "$family"
  [ "$out" = "$(cat "$SOURCE/docs/rules/$family.md")" ] && ok || fail "docs/rules/$family.md is stale (scripts/generate-rule-docs.sh)"
done
run "--explain" mxlint --explain spec/multioutput
expect_rc 0
expect_out "^spec/multioutput \(error by default\)"
expect_out "^What it does"
expect_out "^Fix"
run "--explain an unknown rule" mxlint --explain spec/nope
expect_rc 2
expect_err "no rule 'spec/nope'"
run "--format markdown without --list-rules" mxlint --format markdown "$LINT/spec/version.mtlx"
expect_rc 2

run "--select a family" mxlint --no-config --select xml "$LINT/spec/duplicate-name.mtlx"
expect_rc 0
run "--select an id, comma lists" mxlint --no-config --select spec/version,spec/duplicate-name "$LINT/spec"
expect_rc 1
expect_no_out "\[spec/(graph-cycle|unknown-node)\]"
expect_out "\[spec/duplicate-name\]"
run "--ignore" mxlint --no-config --ignore spec/duplicate-name "$LINT/spec/duplicate-name.mtlx"
expect_rc 0
run "--select with an unknown rule" mxlint --no-config --select spec/nope "$LINT/spec"
expect_rc 2
expect_err "'spec/nope' names no rule or family"
run "--ignore with an unknown family" mxlint --no-config --ignore naming2 "$LINT/spec"
expect_rc 2
run "--warnings-as-errors" mxlint --no-config --warnings-as-errors "$LINT/spec/missing-version.mtlx"
expect_rc 1
expect_out "error: the <materialx> element has no version attribute"
run "warnings alone exit 0" mxlint --no-config "$LINT/spec/missing-version.mtlx"
expect_rc 0
run "--target is accepted and repeatable" mxlint --no-config --target genglsl --target genosl "$LINT/spec/missing-version.mtlx"
expect_rc 0
run "bad --format" mxlint --format yaml "$LINT/spec"
expect_rc 2
run "unknown flag" mxlint --frobnicate "$LINT/spec"
expect_rc 2
run "--library that is not a folder" mxlint --library "$WORK/nolib" "$LINT/spec"
expect_rc 2

# ---- Threads: the same report however many files are linted at once --------------------------------------
run "--threads 1" mxlint --no-config --format json "$LINT"
one_thread="$out"
[ "$rc" -eq 1 ] && ok || fail "expected exit code 1 (the fixtures have error-level findings)"
for threads in 2 3 0; do
  run "--threads $threads gives the --threads 1 report" mxlint --no-config --threads $threads --format json "$LINT"
  [ "$out" = "$one_thread" ] && ok || fail "the report differs from the one-thread report"
done
for bad in -1 abc 2x ""; do
  run "--threads '$bad'" mxlint --no-config --threads "$bad" "$LINT/spec/version.mtlx"
  expect_rc 2
  expect_err "--threads '$bad' is not a whole number >= 0"
done

# ---- Configuration -------------------------------------------------------------------------------------
mkdir -p "$WORK/proj/sub/deeper" "$WORK/proj/legacy"
cp "$LINT/spec/duplicate-name.mtlx" "$WORK/proj/sub/deeper/a.mtlx"
cp "$LINT/spec/missing-version.mtlx" "$WORK/proj/sub/deeper/b.mtlx"
cp "$LINT/spec/duplicate-name.mtlx" "$WORK/proj/legacy/old.mtlx"
printf '{\n  "severity": {"spec/missing-version": "error"},\n  "per-file-ignores": {"legacy/**": ["spec"]}\n}\n' > "$WORK/proj/.mxlint.json"
run "config: severity override, per-file-ignores" mxlint "$WORK/proj"
expect_rc 1
expect_out "b.mtlx:3:1: error: the <materialx> element has no version attribute"
expect_no_out "old.mtlx"
printf '{"ignore": ["spec/duplicate-name"]}\n' > "$WORK/proj/sub/.mxlint.json"
run "config: the nearest one wins" mxlint "$WORK/proj/sub/deeper/a.mtlx"
expect_rc 0
run "--no-config" mxlint --no-config "$WORK/proj/sub/deeper/a.mtlx"
expect_rc 1
run "--config FILE for every path" mxlint --config "$WORK/proj/.mxlint.json" "$WORK/proj/sub/deeper/b.mtlx"
expect_rc 1
expect_out "error: the <materialx> element has no version attribute"
printf '{\n  "select": ["spec"],\n  "colour": true\n}\n' > "$WORK/proj/sub/.mxlint.json"
run "config: unknown key -> exit 2 with file:line:col" mxlint "$WORK/proj/sub/deeper/a.mtlx"
expect_rc 2
expect_err "proj/sub/.mxlint.json:3:3: error: unknown key 'colour'"
printf '{\n  "ignore": "spec"\n}\n' > "$WORK/proj/sub/.mxlint.json"
run "config: bad type" mxlint "$WORK/proj/sub/deeper/a.mtlx"
expect_rc 2
expect_err ".mxlint.json:2:3: error: 'ignore' must be a list of strings"
printf '{\n  "ignore": ["spec",\n' > "$WORK/proj/sub/.mxlint.json"
run "config: invalid JSON" mxlint "$WORK/proj/sub/deeper/a.mtlx"
expect_rc 2
expect_err ".mxlint.json:[0-9]+:[0-9]+: error: invalid JSON"
printf '{"severity": {"spec/duplicate-name": "fatal"}}' > "$WORK/proj/sub/.mxlint.json"
run "config: bad severity" mxlint "$WORK/proj/sub/deeper/a.mtlx"
expect_rc 2
printf '{"libraries": ["nope"]}' > "$WORK/proj/sub/.mxlint.json"
run "config: missing library folder" mxlint "$WORK/proj/sub/deeper/a.mtlx"
expect_rc 2
expect_err "library folder .*nope.* does not exist"
run "--config: missing file" mxlint --config "$WORK/none.json" "$WORK/proj"
expect_rc 2
rm "$WORK/proj/sub/.mxlint.json"

# ---- Baselines -----------------------------------------------------------------------------------------
mkdir -p "$WORK/base"
cp "$LINT/spec/unknown-node.mtlx" "$WORK/base/doc.mtlx"
run "--write-baseline records and exits 0" mxlint --no-config --write-baseline "$WORK/base/known.json" "$WORK/base/doc.mtlx"
expect_rc 0
grep -q '"rule": "spec/unknown-node"' "$WORK/base/known.json" && ok || fail "baseline lacks the finding"
# Shift every line down and add a new problem: only the new one is reported.
{ head -2 "$WORK/base/doc.mtlx"; printf '  <!-- a comment -->\n\n  <unknownthing name="fresh" type="float"/>\n'; tail -n +3 "$WORK/base/doc.mtlx"; } > "$WORK/base/shifted.mtlx"
mv "$WORK/base/shifted.mtlx" "$WORK/base/doc.mtlx"
run "--baseline hides exactly the recorded findings" mxlint --no-config --baseline "$WORK/base/known.json" "$WORK/base/doc.mtlx"
expect_rc 1
expect_out "doc.mtlx:5:3: error: no nodedef defines a node 'unknownthing'"
expect_no_out "multiplyy"
expect_err "1 hidden by the baseline"
run "--write-baseline into a missing folder: exit 2" mxlint --no-config --write-baseline "$WORK/nowhere/known.json" "$WORK/base/doc.mtlx"
expect_rc 2
printf 'not json' > "$WORK/base/bad.json"
run "--baseline: not a baseline" mxlint --no-config --baseline "$WORK/base/bad.json" "$WORK/base/doc.mtlx"
expect_rc 2
run "--baseline: missing file" mxlint --no-config --baseline "$WORK/base/none.json" "$WORK/base/doc.mtlx"
expect_rc 2

# ---- Library context -----------------------------------------------------------------------------------
mkdir -p "$WORK/foo/materials"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <nodedef name="ND_foo_float" node="foo">\n    <input name="amount" type="float" value="1"/>\n    <output name="out" type="float"/>\n  </nodedef>\n</materialx>\n' > "$WORK/foo/foo_defs.mtlx"
printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <foo name="f" type="float">\n    <input name="amount" type="float" value="2"/>\n  </foo>\n</materialx>\n' > "$WORK/foo/materials/foo_mtls.mtlx"
cp "$WORK/foo/materials/foo_mtls.mtlx" "$WORK/loose.mtlx"
run "a file in a library folder sees its library's nodedefs" mxlint --no-config "$WORK/foo/materials/foo_mtls.mtlx"
expect_rc 0
run "the same file outside the library does not" mxlint --no-config "$WORK/loose.mtlx"
expect_rc 1
expect_out "no nodedef defines a node 'foo'"
run "--library makes them known" mxlint --no-config --library "$WORK/foo" "$WORK/loose.mtlx"
expect_rc 0

# ---- The project's own files -----------------------------------------------------------------------------
run "the embedded libraries and examples lint without errors" mxlint --no-config "$SOURCE/libraries" "$SOURCE/examples"
expect_rc 0
expect_err "0 error\(s\)"
run "-o into a folder that does not exist names the file" mxlint "$SOURCE/examples" -o "$WORK/no/such/folder/report.sarif" --format sarif
expect_rc 2
expect_err "mxlint: error: cannot write '$WORK/no/such/folder/report.sarif': No such file or directory"
mkdir -p "$WORK/dangling"
cp "$SOURCE/examples/materials/brick_tiles.mtlx" "$WORK/dangling/b.mtlx"
ln -s "$WORK/nowhere" "$WORK/dangling/a_link.mtlx"
run "a dangling link in a folder does not end the walk" mxlint --no-config "$WORK/dangling"
expect_rc 1
expect_err "2 file\\(s\\) checked, 1 error"
expect_out "a_link.mtlx"
mkdir -p "$WORK/latin1"
cp "$SOURCE/examples/materials/brick_tiles.mtlx" "$WORK/latin1/$(printf 'caf\351.mtlx')"
run "a file name that is not UTF-8 in a JSON report" mxlint --no-config --format json "$WORK/latin1"
expect_rc 0
expect_out '"files"'
finish
