# mxeval: values at a point, JSON output, overrides, library unit tests, and every way of getting it wrong.
. "$(dirname "$0")/lib.sh"
DATA="$SOURCE/tests/data/eval"

run "a nodegraph output at the default point" mxeval "$DATA/graph.mtlx" g/out
expect_rc 0
expect_out "^1, 0.5, 0.25$"

run "--uv" mxeval "$DATA/graph.mtlx" g/out --uv 0.25,1
expect_rc 0
expect_out "^0.5, 1, 0.25$"

run "--json" mxeval "$DATA/graph.mtlx" g/out --json --uv 0.5,0.5
expect_rc 0
expect_out '^\{"element":"g/out","output":"out","type":"color3","value":\[1.0,0.5,0.25\]\}$'

run "a scalar in JSON is a number" mxeval "$DATA/graph.mtlx" top --json
expect_out '"value":3.5'

run "a node inside a graph, and a multi-output node" mxeval "$DATA/graph.mtlx" g/parts --uv 0.75,0.5
expect_rc 0
expect_out "^outx: 0.75$"
expect_out "^outy: 0.5$"
run "--output picks one output" mxeval "$DATA/graph.mtlx" g/parts --output outy --uv 0.75,0.5
expect_out "^0.5$"

run "--set" mxeval "$DATA/graph.mtlx" top --set top.in2=10
expect_out "^11.5$"
run "--set a bad value" mxeval "$DATA/graph.mtlx" top --set top.in2=banana
expect_rc 1
expect_err "'banana' is not a float value for 'top.in2'"
run "--set an unknown input" mxeval "$DATA/graph.mtlx" top --set top.nope=1
expect_rc 1
expect_err "has no input 'nope'"
run "--set without NODE.INPUT" mxeval "$DATA/graph.mtlx" top --set nonsense
expect_rc 2
expect_err "--set takes NODE.INPUT=VALUE"

run "a cycle" mxeval "$DATA/graph.mtlx" cycle_a
expect_rc 1
expect_err "graph.mtlx:2[0-9]:3: error: node 'cycle_[ab]' is part of a cycle"
run "an unknown node" mxeval "$DATA/graph.mtlx" unknown
expect_rc 1
expect_err "graph.mtlx:[0-9]+:3: error: no nodedef for <mystery> 'unknown'"
run "nothing of that name" mxeval "$DATA/graph.mtlx" ghost
expect_rc 1
expect_err "no element 'ghost'"
# A document redefining a library nodedef with other ports cannot run the library's kernel, which reads
# its ports by position: an error at the document's nodedef, not a crash.
cat > "$WORK/redefined.mtlx" <<'EOF'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodedef name="ND_heighttonormal_vector3" node="heighttonormal">
    <input name="in" type="float" value="0.0" />
    <input name="scale" type="float" value="1.0" />
    <output name="out" type="vector3" />
  </nodedef>
  <heighttonormal name="h" type="vector3" nodedef="ND_heighttonormal_vector3">
    <input name="in" type="float" value="0.5" />
  </heighttonormal>
</materialx>
EOF
run "a redefined nodedef with other ports than its kernel's" mxeval "$WORK/redefined.mtlx" h
expect_rc 1
expect_err "redefined.mtlx:3:3: error: nodedef 'ND_heighttonormal_vector3' of 'h' has the ports [(]in float, scale float, -> out vector3[)] but its CPU kernel"
expect_err "eval/kernel-interface"
run "a missing file" mxeval "$WORK/none.mtlx" x
expect_rc 2
expect_err "does not exist"
run "malformed XML" mxeval "$SOURCE/tests/data/read/malformed.mtlx" x
expect_rc 1
expect_err "malformed.mtlx:5:5: error: malformed XML"
run "--uv with one number" mxeval "$DATA/graph.mtlx" g/out --uv 0.5
expect_rc 2
expect_err "--uv takes U,V"
run "--position with words" mxeval "$DATA/graph.mtlx" g/out --position a,b,c
expect_rc 2
run "--geometry quad puts the point on mxbake's quad" mxeval "$DATA/graph.mtlx" g/out --geometry quad --uv 0.25,0.75
expect_rc 0
run "--geometry with an unknown surface" mxeval "$DATA/graph.mtlx" g/out --geometry sphere
expect_rc 2
expect_err "--geometry is uv or quad, not 'sphere'"
run "only a file" mxeval "$DATA/graph.mtlx"
expect_rc 2
expect_err "give FILE and ELEMENT"
run "--library that is not a folder" mxeval --library "$WORK/nowhere" "$DATA/graph.mtlx" top
expect_rc 2
run "without the default libraries nothing resolves" mxeval --no-default-libraries "$DATA/graph.mtlx" top
expect_rc 1
expect_err "no nodedef for <add> 'top'"

run "unit tests pass" mxeval --test "$DATA/graph_tests.json"
expect_rc 0
expect_out "^4 passed, 0 failed$"
expect_out "^PASS .*graph_tests.json:4:5: uv centre$"
run "failing unit tests" mxeval --test "$DATA/failing_tests.json"
expect_rc 1
expect_out "^FAIL .*failing_tests.json:4:5: wrong on purpose: component 1 is 3.5"
expect_out "^FAIL .*: a cycle: .*part of a cycle"
expect_out "^0 passed, 2 failed$"
run "malformed test JSON" mxeval --test "$DATA/malformed_tests.json"
expect_rc 2
expect_err "malformed_tests.json:5:[0-9]+: error: malformed JSON"
run "test JSON that breaks the schema" mxeval --test "$DATA/bad_schema_tests.json"
expect_rc 2
expect_err "unknown key 'extra'"
expect_err "needs \"element\""
expect_err "'expected' must be a number or an array of numbers"
run "--test with no files" mxeval --test
expect_rc 2
run "a missing test file" mxeval --test "$WORK/none.json"
expect_rc 2
expect_err "cannot read the test file"
run "vector components separated by spaces, as MaterialX reads them" mxeval "$DATA/separators.mtlx" spaces
expect_rc 0
expect_out "^1.5, 2.25$"
run "commas and spaces mixed, doubled and at the ends" mxeval "$DATA/separators.mtlx" mixed
expect_rc 0
expect_out "^0.5, 0.25, 0.125$"
run "two space-separated components for a vector3" mxeval "$DATA/separators.mtlx" too_few
expect_rc 1
expect_err "separators.mtlx:13:5: error: bad vector3 value '1 2': vector3 needs 3 components, got 2"

# A texture that cannot be read: mxeval warns at the input naming it and evaluates the default (exit 0).
cat > "$WORK/notex.mtlx" <<'EOF'
<?xml version="1.0"?>
<materialx version="1.39">
  <tiledimage name="tex" type="color3">
    <input name="file" type="filename" value="nothere.png" />
    <input name="default" type="color3" value="0.25, 0.5, 1" />
  </tiledimage>
</materialx>
EOF
run "a missing texture evaluates its default, with a warning" mxeval "$WORK/notex.mtlx" tex
expect_rc 0
expect_out "^0.25, 0.5, 1$"
expect_err "notex.mtlx:4:5: warning: image 'nothere.png' is not found .*; using the default value \[eval/missing-texture\]"
finish
