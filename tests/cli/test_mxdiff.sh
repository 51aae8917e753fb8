#!/usr/bin/env bash
# mxdiff as a user runs it: two files, two folders, --git on a repository made here, formats, exit codes.
source "$(dirname "$0")/lib.sh"
DATA="$SOURCE/tests/data/diff"

# The JSON report on stdout follows schemas/mxdiff-report.schema.json (checked where python3-jsonschema is).
expect_schema() {
  python3 -c "import jsonschema" 2>/dev/null || return 0
  python3 -c "import json, sys, jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), json.load(open(sys.argv[2])))" \
    "$WORK/stdout" "$SOURCE/schemas/mxdiff-report.schema.json" && ok || fail "the JSON report does not follow its schema"
}

run "--version" mxdiff --version
expect_rc 0
expect_out "^mxdiff "
run "--help" mxdiff --help
expect_rc 0
expect_out "--max-look-delta"

run "each interface change, text" mxdiff --no-look "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 1
expect_out "kinds/new.mtlx:17:5: look: the default of input 'dflt' of ND_ports_float changes from '0.2' to '0.3' \[input-default-changed\]"
expect_out "kinds/old.mtlx:6:3: breaking: nodedef ND_removed_float .* is removed \[nodedef-removed\]"
expect_out "breaking: nodedef ND_oldname_float is renamed ND_newname_float"
expect_err "13 breaking, 4 look, 7 compatible change"

run "quiet text keeps the breaking changes only" mxdiff --no-look -q "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 1
expect_out "nodedef-removed"
expect_no_out "input-default-changed"

run "json" mxdiff --no-look --format json "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 1
expect_out '"tool": "mxdiff"'
expect_out '"breaking": 13'
expect_schema
run "sarif" mxdiff --no-look --format sarif "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 1
expect_out '"name": "mxdiff"'
expect_out '"ruleId": "input-removed"'
run "github" mxdiff --no-look --format github "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 1
expect_out "^::error file=.*kinds/old.mtlx,line=6,col=3,title=nodedef-removed::"
expect_out "^::warning file=.*title=input-default-changed::"

run "-o writes the report" mxdiff --no-look --format json -o "$WORK/report.json" "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 1
[ -s "$WORK/report.json" ] && ok || fail "no report written"

run "a reordered, reformatted library is no change" mxdiff "$DATA/reorder/old.mtlx" "$DATA/reorder/new.mtlx"
expect_rc 0
expect_err "0 breaking, 0 look, 0 compatible"

run "a look change is reported with its delta" mxdiff "$DATA/look/old.mtlx" "$DATA/look/new.mtlx"
expect_rc 0
expect_out "look: output 'out' of ND_tweak_float evaluates differently .*largest difference 0.5\) \[look-changed\]"
run "a look change in JSON" mxdiff --format json "$DATA/look/old.mtlx" "$DATA/look/new.mtlx"
expect_out '"look_delta": 0.5'
expect_schema
run "--max-look-delta below it fails" mxdiff --max-look-delta 0.1 "$DATA/look/old.mtlx" "$DATA/look/new.mtlx"
expect_rc 1
expect_err "a look change above 0.1"
run "--max-look-delta above it passes" mxdiff --max-look-delta 0.6 "$DATA/look/old.mtlx" "$DATA/look/new.mtlx"
expect_rc 0

run "--images writes thumbnails, a contact sheet and an index" mxdiff --images "$WORK/images" "$DATA/look/old.mtlx" "$DATA/look/new.mtlx"
expect_rc 0
for f in ND_tweak_float_out_before.png ND_tweak_float_out_after.png ND_tweak_float_out_difference.png contact_sheet.png index.md; do
  [ -s "$WORK/images/$f" ] && ok || fail "--images did not write $f"
done
grep -q "ND_tweak_float/out" "$WORK/images/index.md" && ok || fail "index.md does not name the change"
run "--images with --no-look" mxdiff --no-look --images "$WORK/images2" "$DATA/look/old.mtlx" "$DATA/look/new.mtlx"
expect_rc 2
run "--images into a folder that cannot be made" mxdiff --images "$WORK/report.json/images" "$DATA/look/old.mtlx" "$DATA/look/new.mtlx"
expect_rc 2
expect_err "cannot make the folder"

# --git on a repository made here.
repo="$WORK/repo"
mkdir -p "$repo/lib"
cp "$DATA/kinds/old.mtlx" "$repo/lib/defs.mtlx"
git -C "$repo" init -q && git -C "$repo" add . &&
  git -C "$repo" -c user.name=t -c user.email=t@t commit -q -m old || { echo "skipped: git cannot commit here"; exit 77; }
run "--git with no change" mxdiff --git HEAD "$repo/lib"
expect_rc 0
expect_err "0 breaking, 0 look, 0 compatible"
cp "$DATA/kinds/new.mtlx" "$repo/lib/defs.mtlx"
run "--git against the working tree" mxdiff --no-look --git HEAD "$repo/lib"
expect_rc 1
expect_out "^HEAD:lib/defs.mtlx:6:3: breaking: nodedef ND_removed_float"
expect_out "lib/defs.mtlx:17:5: look: the default of input 'dflt'"
cd "$repo"
run "--git from inside the working tree" mxdiff --no-look --git HEAD lib
expect_rc 1
expect_out "^HEAD:lib/defs.mtlx:6:3: breaking"
cd - >/dev/null
run "--git with a revision that does not exist" mxdiff --git no-such-rev "$repo/lib"
expect_rc 2
expect_err "'no-such-rev' is no revision"
run "--git outside a repository" mxdiff --git HEAD "$DATA"
if git -C "$DATA" rev-parse 2>/dev/null; then ok; else expect_rc 2; fi

# --documents
cat > "$WORK/uses.mtlx" <<'DOC'
<?xml version="1.0"?>
<materialx version="1.39">
  <ports name="p1" type="float" />
</materialx>
DOC
run "--documents lists the nodes using a breaking change" mxdiff --no-look --documents "$WORK/uses.mtlx" "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 1
expect_out "^  used by .*uses.mtlx:3:3: p1$"

# Library packages (mxflatten --package), archives included, compare as library folders do.
mkdir -p "$WORK/v2" && cp -r "$SOURCE/examples/libraries/studiolib" "$WORK/v2/"
sed -i 's/value="1.0, 0.85, 0.7"/value="1.0, 0.8, 0.7"/' "$WORK/v2/studiolib/studiolib_defs.mtlx"
run "package the library" mxflatten --package "$WORK/v1.zip" "$SOURCE/examples/libraries/studiolib"
expect_rc 0
run "package its next version" mxflatten --package "$WORK/v2.mtlz" "$WORK/v2/studiolib"
expect_rc 0
run "two library archives" mxdiff --no-look "$WORK/v1.zip" "$WORK/v2.mtlz"
expect_out "v2\.mtlz!/studiolib/studiolib_defs.mtlx:14:5: look: the default of input 'tint' of ND_studio_tint_color3 changes from '1.0,0.85,0.7' to '1.0,0.8,0.7'"
run "an archive against itself" mxdiff --no-look "$WORK/v1.zip" "$WORK/v1.zip"
expect_rc 0
expect_no_out "input-"

# Bad input.
run "one version only" mxdiff "$DATA/kinds/old.mtlx"
expect_rc 2
expect_err "give OLD and NEW"
run "a version that does not exist" mxdiff "$DATA/kinds/old.mtlx" "$WORK/none.mtlx"
expect_rc 2
expect_err "is neither a .mtlx file, a library folder nor a library archive"
printf '<materialx version="1.39"><nodedef name="x"' > "$WORK/broken.mtlx"
run "a version that is not XML" mxdiff "$DATA/kinds/old.mtlx" "$WORK/broken.mtlx"
expect_rc 2
expect_err "broken.mtlx:1:"
run "a bad format" mxdiff --format xml "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 2
run "a negative --max-look-delta" mxdiff --max-look-delta -1 "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 2
run "--documents that do not exist" mxdiff --documents "$WORK/none.mtlx" "$DATA/kinds/old.mtlx" "$DATA/kinds/new.mtlx"
expect_rc 2
finish
