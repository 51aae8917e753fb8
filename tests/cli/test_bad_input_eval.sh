# Bad documents and arguments for evaluation (mxeval) and for lint's graph checks: exit code, a message at
# the file and line, and no file created or changed.
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/snapshot.sh"
CASE="$WORK/case"
mkdir -p "$CASE"

cat >"$CASE/values.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <constant name="banana" type="float">
    <input name="value" type="float" value="banana"/>
  </constant>
  <constant name="short" type="color3">
    <input name="value" type="color3" value="0.5, 0.5"/>
  </constant>
  <constant name="huge" type="float">
    <input name="value" type="float" value="1e999"/>
  </constant>
  <constant name="nan" type="float">
    <input name="value" type="float" value="nan"/>
  </constant>
  <constant name="matrix" type="matrix33">
    <input name="value" type="matrix33" value="1,0,0, 0,1,0, 0,0"/>
  </constant>
  <constant name="notbool" type="boolean">
    <input name="value" type="boolean" value="yes please"/>
  </constant>
  <constant name="fine" type="float">
    <input name="value" type="float" value="0.25"/>
  </constant>
</materialx>
XML
# Ports that name each other with no node between them: a graph's output reading an interface input that
# reads that output, and a top-level input naming itself.
cat >"$CASE/port_cycles.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <input name="self" type="float" interfacename="self"/>
  <add name="a" type="float">
    <input name="in1" type="float" interfacename="self"/>
  </add>
  <nodegraph name="g">
    <input name="gi" type="float" nodegraph="g" output="go"/>
    <output name="go" type="float" interfacename="gi"/>
  </nodegraph>
  <output name="o" type="float" nodegraph="g" output="go"/>
</materialx>
XML
cat >"$CASE/cycles.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <add name="a" type="float">
    <input name="in1" type="float" nodename="b"/>
  </add>
  <add name="b" type="float">
    <input name="in1" type="float" nodename="a"/>
  </add>
  <multiply name="self" type="float">
    <input name="in1" type="float" nodename="self"/>
  </multiply>
  <nodegraph name="graph">
    <add name="x" type="float">
      <input name="in1" type="float" nodename="y"/>
    </add>
    <add name="y" type="float">
      <input name="in1" type="float" nodename="x"/>
    </add>
    <output name="out" type="float" nodename="x"/>
  </nodegraph>
  <output name="loop" type="float" nodename="a"/>
</materialx>
XML
cat >"$CASE/unknown.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <frobnicate name="f" type="float"/>
  <add name="wrongtype" type="banana">
    <input name="in1" type="float" value="1"/>
  </add>
  <add name="dangling" type="float">
    <input name="in1" type="float" nodename="nowhere"/>
  </add>
  <nodegraph name="graph">
    <output name="out" type="float" nodename="missing"/>
  </nodegraph>
  <surfacematerial name="closure" type="material"/>
</materialx>
XML
BEFORE=$(snapshot "$CASE")

# eval_case NAME CODE PATTERN ARGS...: mxeval ARGS exits CODE, PATTERN is on stderr, nothing changes.
eval_case() {
  local name=$1 code=$2 pattern=$3
  shift 3
  run "mxeval: $name" mxeval "$@"
  expect_rc "$code"
  expect_err "$pattern"
  expect_unchanged "$CASE" "$BEFORE"
}

eval_case "unparsable float" 1 "values.mtlx:4:5: error: bad float value 'banana'.*\[eval/value\]" "$CASE/values.mtlx" banana
eval_case "too few components" 1 "values.mtlx:7:5: error: .*color3.*\[eval/value\]" "$CASE/values.mtlx" short
eval_case "a float out of range" 1 "values.mtlx:10:5: error: .*1e999.*\[eval/value\]" "$CASE/values.mtlx" huge
eval_case "a short matrix" 1 "values.mtlx:16:5: error: .*matrix33.*\[eval/value\]" "$CASE/values.mtlx" matrix
eval_case "not a boolean" 1 "values.mtlx:19:5: error: .*boolean.*\[eval/value\]" "$CASE/values.mtlx" notbool
run "mxeval: the good value beside bad ones" mxeval "$CASE/values.mtlx" fine
expect_rc 0
expect_out "^0.25$"
eval_case "a cycle of two nodes" 1 "cycles.mtlx:[36]:3: error: node '[ab]' is part of a cycle.*\[eval/cycle\]" "$CASE/cycles.mtlx" a
eval_case "a node connected to itself" 1 "cycles.mtlx:9:3: error: node 'self' is part of a cycle.*\[eval/cycle\]" "$CASE/cycles.mtlx" self
eval_case "an interface input and a graph output reading each other" 1 "port_cycles.mtlx:[0-9]+:5: error: .*is part of a cycle.*\\[eval/cycle\\]" "$CASE/port_cycles.mtlx" o
eval_case "a top-level input naming itself" 1 "port_cycles.mtlx:3:3: error: 'self' is part of a cycle.*\\[eval/cycle\\]" "$CASE/port_cycles.mtlx" a
eval_case "a cycle inside a nodegraph" 1 "cycles.mtlx:1[36]:5: error: node 'graph/[xy]' is part of a cycle.*\[eval/cycle\]" "$CASE/cycles.mtlx" graph/out
eval_case "an output into a cycle" 1 "cycles.mtlx:[0-9]+:3: error: .*cycle.*\[eval/cycle\]" "$CASE/cycles.mtlx" loop
eval_case "an unknown node category" 1 "unknown.mtlx:3:3: error: no nodedef for <frobnicate> 'f'.*\[eval/no-nodedef\]" "$CASE/unknown.mtlx" f
eval_case "an unknown type" 1 "unknown.mtlx:4:3: error: .*\[eval/[a-z-]+\]" "$CASE/unknown.mtlx" wrongtype
eval_case "a connection to no node" 1 "unknown.mtlx:(7|8):[0-9]+: error: .*nowhere.*\[eval/[a-z-]+\]" "$CASE/unknown.mtlx" dangling
eval_case "a nodegraph output to no node" 1 "unknown.mtlx:11:5: error: .*missing.*\[eval/[a-z-]+\]" "$CASE/unknown.mtlx" graph/out
eval_case "a closure cannot be evaluated" 1 "unknown.mtlx:13:3: error: .*\[eval/[a-z-]+\]" "$CASE/unknown.mtlx" closure
eval_case "no such element" 1 "unknown.mtlx:[0-9]+:[0-9]+: error: no element 'nothere' to evaluate.*\[eval/no-element\]" "$CASE/unknown.mtlx" nothere
eval_case "no such element in a nodegraph" 1 "unknown.mtlx:10:3: error: nodegraph 'graph' has no element 'nothere' \[eval/no-element\]" "$CASE/unknown.mtlx" graph/nothere
eval_case "an empty element path" 1 "error: .*\[eval/no-element\]" "$CASE/unknown.mtlx" ""

# Bad arguments: usage errors (2) that say what was wrong.
eval_case "an unparsable --uv" 2 "--uv takes U,V, not 'half,way'" "$CASE/values.mtlx" fine --uv half,way
eval_case "--uv with three numbers" 2 "--uv takes U,V" "$CASE/values.mtlx" fine --uv 0.1,0.2,0.3
eval_case "an unparsable --position" 2 "--position takes X,Y,Z" "$CASE/values.mtlx" fine --position 1,2
eval_case "--set without =" 2 "--set takes NODE.INPUT=VALUE" "$CASE/values.mtlx" fine --set fine.value
eval_case "--set an unparsable value" 1 "error: .*banana" "$CASE/values.mtlx" fine --set fine.value=banana
eval_case "--set an input of no node" 1 "error: .*ghost" "$CASE/values.mtlx" fine --set ghost.value=1
eval_case "a non-numeric --frame" 2 "frame" "$CASE/values.mtlx" fine --frame soon
for res in 0 -8 abc 8x8; do
  eval_case "--resolution $res" 2 "--resolution '$res' is not a positive whole number" "$CASE/values.mtlx" fine --resolution "$res"
done
for size in 8 0x8 8x -4x4 axb; do
  eval_case "--size $size" 2 "--size '$size' is not WxH with positive whole numbers" "$CASE/values.mtlx" fine --size "$size"
done
eval_case "--resolution and --size" 2 "give --resolution or --size, not both" "$CASE/values.mtlx" fine --resolution 8 --size 8x8
eval_case "one argument" 2 "give FILE and ELEMENT" "$CASE/values.mtlx"
eval_case "--test on a missing test file" 2 "error" --test "$CASE/none.json"

# Lint's graph checks: a cycle is an error-level finding at the node.
run "mxlint: a cycle of two nodes" mxlint "$CASE/cycles.mtlx"
expect_rc 1
expect_out "cycles.mtlx:[0-9]+:[0-9]+: error: .*cycle"
expect_unchanged "$CASE" "$BEFORE"

finish
