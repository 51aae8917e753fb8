# The GitHub Action (action.yml) and the GitLab CI template (ci/mxlint.gitlab-ci.yml): their YAML is what
# the runners expect, and their shell steps, run as the runners run them (tests/cli/ci_recipes.py), lint,
# write a SARIF or Code Quality report, keep it on findings and fail the job on error-level ones. The
# steps that build mxlint when none is installed take minutes and are not run here (docs/ci-recipes.md).
. "$(dirname "$0")/lib.sh"
python3 -c 'import yaml' 2>/dev/null || { echo "skipped: python3 with PyYAML is not installed (Debian: python3-yaml)"; exit 77; }
runner() { python3 "$SOURCE/tests/cli/ci_recipes.py" "$@" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?; }
work="$WORK/project"
mkdir -p "$work"
bad='<?xml version="1.0"?>
<materialx version="1.39">
  <no_such_node name="n" type="float"/>
</materialx>'
echo "$bad" >"$work/material.mtlx"

current="action: a bad file"
runner github "$SOURCE/action.yml" "$work" mxlint="$BIN/mxlint" paths=material.mtlx
expect_rc 1
expect_out "^::error file=material.mtlx,line=3,col=3,title=spec/unknown-node::"
expect_out "^step uses: github/codeql-action/upload-sarif@v3 \{'sarif_file': 'mxlint.sarif', 'category': 'mxlint'\}$"
expect_out "^step failed: Fail on error-level findings \(exit code 1\)$"
python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["runs"][0]["results"]; sys.exit(not (len(r)==1 and r[0]["ruleId"]=="spec/unknown-node"))' \
  "$work/mxlint.sarif" && ok || fail "mxlint.sarif does not hold the one finding"

current="action: fail-on-error false"
runner github "$SOURCE/action.yml" "$work" mxlint="$BIN/mxlint" paths=material.mtlx fail-on-error=false annotations=false
expect_rc 0
expect_out "^step skipped: Fail on error-level findings$"
expect_no_out "^::error"

current="action: mxlint from PATH, a clean file"
sed -i 's/no_such_node/constant/' "$work/material.mtlx"
PATH="$BIN:$PATH" runner github "$SOURCE/action.yml" "$work" sarif-file=out/report.sarif
expect_rc 0
expect_out "^mxlint [0-9]"
expect_out "'sarif_file': 'out/report.sarif'"
expect_out "^step skipped: Fail on error-level findings$"
[ -s "$work/out/report.sarif" ] && ok || fail "no SARIF report in out/"

current="action: mxlint cannot run"
runner github "$SOURCE/action.yml" "$work" mxlint="$BIN/mxlint" args=--no-such-option
expect_rc 2
expect_out "^::error title=mxlint::mxlint could not run \(exit code 2\)$"
expect_no_out "^step uses:"

echo "$bad" >"$work/material.mtlx"
current="gitlab: a bad file"
runner gitlab "$SOURCE/ci/mxlint.gitlab-ci.yml" "$work" MXLINT="$BIN/mxlint"
expect_rc 1
expect_out "report: gl-code-quality-report.json$"
expect_out "material.mtlx:3:3: error: .*\[spec/unknown-node\]"
python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); sys.exit(not (len(r)==1 and r[0]["check_name"]=="spec/unknown-node" and r[0]["location"]=={"path":"material.mtlx","lines":{"begin":3}}))' \
  "$work/gl-code-quality-report.json" && ok || fail "the Code Quality report does not hold the one finding"

current="gitlab: a clean file with MXLINT_PATHS and MXLINT_ARGS"
mkdir -p "$work/sub"
echo "$bad" | sed 's/no_such_node/constant/' >"$work/sub/good.mtlx"
runner gitlab "$SOURCE/ci/mxlint.gitlab-ci.yml" "$work" MXLINT="$BIN/mxlint" MXLINT_PATHS=sub MXLINT_ARGS=--no-config
expect_rc 0
[ "$(tr -d ' \n' <"$work/gl-code-quality-report.json")" = "[]" ] && ok || fail "the report of a clean project is not []"

current="gitlab: no mxlint and nothing to build it from"
PATH=/usr/bin:/bin runner gitlab "$SOURCE/ci/mxlint.gitlab-ci.yml" "$work"
expect_rc 2
expect_err "no mxlint in the image; set MXLINT, MXKIT_SOURCE or MXKIT_GIT_URL"
finish
