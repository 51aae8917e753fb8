# The machine formats CI systems read: SARIF 2.1.0 (GitHub code scanning), GitLab Code Quality, JUnit XML
# (mxlint --format junit, mxeval --test --format junit), each checked against its format, with bad input.
# SARIF is validated against the SARIF 2.1.0 JSON schema when MXKIT_SARIF_SCHEMA names a copy of it and
# python3 has jsonschema (the schema is not part of mxkit); its structure is checked in any case.
. "$(dirname "$0")/lib.sh"
LINT="$SOURCE/tests/data/lint"
XSD="$SOURCE/tests/data/report/junit.xsd"
DATA="$SOURCE/tests/data/eval"

P="$WORK/proj"
mkdir -p "$P/lib"
echo '{}' > "$P/.mxlint.json"
cp "$LINT/spec/duplicate-name.mtlx" "$P/lib/edge #1 ä.mtlx"
cp "$LINT/spec/missing-version.mtlx" "$P/lib/plain.mtlx"
cd "$P"

# ---- SARIF ----------------------------------------------------------------------------------------------
run "sarif" mxlint --format sarif ./lib
expect_rc 1
echo "$out" > "$WORK/report.sarif"
python3 - "$WORK/report.sarif" "$P" "${MXKIT_SARIF_SCHEMA:-}" <<'PY' && ok || fail "sarif format"
import json, sys, urllib.parse
s = json.load(open(sys.argv[1]))
root = sys.argv[2]
run = s["runs"][0]
base = run["originalUriBaseIds"]["PROJECTROOT"]["uri"]
assert base == "file://" + urllib.parse.quote(root) + "/", base
uris = [r["locations"][0]["physicalLocation"]["artifactLocation"] for r in run["results"]]
uris += [a["location"] for a in run["artifacts"]]
assert "lib/edge%20%231%20%C3%A4.mtlx" in [u["uri"] for u in uris], uris
for u in uris:
    assert not u["uri"].startswith("./") and " " not in u["uri"] and "#" not in u["uri"], u
    assert u.get("uriBaseId") == "PROJECTROOT" or u["uri"].startswith("file:///"), u
    assert all(ord(c) < 128 for c in u["uri"]), u
for r in run["results"]:
    for loc in r["locations"] + r.get("relatedLocations", []):
        assert loc["physicalLocation"]["region"]["startLine"] >= 1, r
for rule in run["tool"]["driver"]["rules"]:
    family, name = rule["id"].split("/")
    assert rule["helpUri"].startswith("file:///") and rule["helpUri"].endswith("/docs/rules/%s.md#%s" % (family, name)), rule["helpUri"]
# A file-level finding (missing-version has a line, so check the rule exists and the region rule above holds).
schema = sys.argv[3]
if schema:
    import jsonschema
    jsonschema.Draft4Validator(json.load(open(schema))).validate(s)
    print("validated against", schema)
PY
[ -n "${MXKIT_SARIF_SCHEMA:-}" ] || echo "note: MXKIT_SARIF_SCHEMA not set: SARIF checked for structure only, not against the schema"
run "sarif: a file outside the project root has a file:// URI" mxlint --format sarif "$LINT/spec/missing-version.mtlx"
expect_out "\"uri\": \"file:///.*/tests/data/lint/spec/missing-version.mtlx\""

# ---- GitLab Code Quality --------------------------------------------------------------------------------
run "gitlab" mxlint --format gitlab lib
expect_rc 1
echo "$out" > "$WORK/gl.json"
python3 - "$WORK/gl.json" <<'PY' && ok || fail "gitlab code quality format"
import json, sys
issues = json.load(open(sys.argv[1]))
assert isinstance(issues, list) and len(issues) >= 2
prints = set()
for i in issues:
    assert set(i) >= {"description", "check_name", "fingerprint", "severity", "location"}, i
    assert i["severity"] in {"info", "minor", "major", "critical", "blocker"}, i
    assert isinstance(i["description"], str) and i["description"]
    assert i["location"]["path"] in {"lib/edge #1 ä.mtlx", "lib/plain.mtlx"}, i
    assert isinstance(i["location"]["lines"]["begin"], int) and i["location"]["lines"]["begin"] >= 1
    prints.add(i["fingerprint"])
assert len(prints) == len(issues), "fingerprints are unique"
assert any(i["check_name"] == "spec/duplicate-name" and i["severity"] == "major" for i in issues)
PY
run "gitlab: no findings is an empty array" mxlint --format gitlab --select xinclude lib
expect_rc 0
[ "$out" = "[]" ] && ok || fail "expected []"

# ---- JUnit ----------------------------------------------------------------------------------------------
run "junit" mxlint --format junit lib
expect_rc 1
echo "$out" > "$WORK/lint.xml"
xmllint --noout --schema "$XSD" "$WORK/lint.xml" 2>"$WORK/xsd.err" && ok || fail "junit schema: $(cat "$WORK/xsd.err")"
expect_out '<testsuites name="mxlint" tests="2" failures="1"'
expect_out '<testcase name="lib/edge #1 ä.mtlx" classname="mxlint" file="lib/edge #1 ä.mtlx" line="6"'
expect_out '<failure message="1 error\(s\); the first: another element'
expect_out '<system-out>.*missing-version'
run "junit -o FILE" mxlint --format junit -o "$WORK/lint2.xml" lib
[ -z "$out" ] && xmllint --noout --schema "$XSD" "$WORK/lint2.xml" 2>/dev/null && ok || fail "-o writes valid junit"
run "bad input: --format bogus" mxlint --format bogus lib
expect_rc 2
run "bad input: --format junit with a missing path writes nothing" mxlint --format junit "$WORK/none.mtlx"
expect_rc 2
[ -z "$out" ] && ok || fail "no partial report"

run "mxeval --test --format junit" mxeval --test --format junit "$DATA/graph_tests.json" "$DATA/failing_tests.json"
expect_rc 1
echo "$out" > "$WORK/eval.xml"
xmllint --noout --schema "$XSD" "$WORK/eval.xml" 2>"$WORK/xsd.err" && ok || fail "mxeval junit schema: $(cat "$WORK/xsd.err")"
expect_out '<testsuites name="mxeval" tests="6" failures="2"'
expect_out '<testsuite name=".*graph_tests.json" tests="4" failures="0"'
expect_out '<testcase name="uv centre" classname=".*graph_tests.json" file=".*graph_tests.json" line="4"'
expect_out '<failure message="component 1 is 3.5'
expect_err "^4 passed, 2 failed$"
expect_no_out "^PASS|^FAIL"
run "bad input: mxeval --format junit without --test" mxeval --format junit "$DATA/graph.mtlx" top
expect_rc 2
expect_err "--format junit is only for --test"
run "bad input: mxeval --format bogus" mxeval --test --format bogus "$DATA/graph_tests.json"
expect_rc 2
run "bad input: mxeval --test --format junit on a malformed test file: exit 2, no report" mxeval --test --format junit "$DATA/malformed_tests.json"
expect_rc 2
[ -z "$out" ] && ok || fail "no partial report"
cd "$WORK"
finish
