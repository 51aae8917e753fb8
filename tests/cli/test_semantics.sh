# What a user sees of the shared reading of a document (docs/semantics.md): namespaces, what an included
# root hands down, which file a filename names, and colour values tagged with a colour space.
. "$(dirname "$0")/lib.sh"
LINT="$SOURCE/tests/data/lint"

# ---- namespace: an included root's and an element's own qualify the names they define ----
NS="$LINT/spec/namespace-include.mtlx"
run "<ns:node> resolves through the included root's namespace" mxeval "$NS" by_category
expect_rc 0
expect_out "^1.5$"
run "nodedef=\"ns:ND_x\" resolves" mxeval "$NS" by_nodedef
expect_rc 0
expect_out "^2.5$"
run "an element's own namespace" mxeval "$NS" own_namespace
expect_rc 0
expect_out "^6$"
run "an unqualified category does not reach a namespaced nodedef" mxeval "$NS" unqualified
expect_rc 1
expect_err "no nodedef for <addhalf>"
run "mxlint agrees: only the unqualified node is unknown" mxlint "$NS"
expect_rc 1
expect_out "namespace-include.mtlx:27:3: error: .*\[spec/unknown-node\]"
expect_no_out "by_category|by_nodedef|own_namespace"
run "mxflatten keeps the namespaced definitions the nodes use" mxflatten "$NS" -o "$WORK/ns_flat.mtlx"
expect_rc 0
run "the flattened namespaced document gives the same values" mxeval "$WORK/ns_flat.mtlx" by_category
expect_out "^1.5$"
run "the flattened document's own namespace" mxeval "$WORK/ns_flat.mtlx" own_namespace
expect_out "^6$"

# ---- inside a namespace, a name qualified by it is tried first (MaterialX's Node::getNodeDef) ----
UNQ="$LINT/spec/namespace-unqualified.mtlx"
run "a namespaced library's graph uses its own <inc> and nodedef=\"ND_inc_float\" unprefixed" mxeval "$UNQ" out
expect_rc 0
expect_out "^2.5$"
run "outside the namespace, <inc> has no nodedef" mxeval "$UNQ" outside
expect_rc 1
expect_err "no nodedef for <inc>"
run "mxlint agrees: only the node outside the namespace is unknown" mxlint "$UNQ"
expect_rc 1
expect_out "namespace-unqualified.mtlx:11:3: error: .*\[spec/unknown-node\]"
expect_no_out "namespaced_graph_defs.mtlx"
mkdir -p "$WORK/nslib/ns"
cp "$LINT/spec/support/namespaced_graph_defs.mtlx" "$WORK/nslib/ns/ns_defs.mtlx"
cat >"$WORK/nslib/use.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <ns:inc2 name="twice" type="float"><input name="in" type="float" value="0.5"/></ns:inc2>
</materialx>
XML
run "the same library loaded with --library: its file root's namespace is in force in its graphs" mxeval "$WORK/nslib/use.mtlx" twice --library "$WORK/nslib/ns"
expect_rc 0
expect_out "^2.5$"
run "mxlint agrees on the library itself" mxlint "$WORK/nslib/ns/ns_defs.mtlx"
expect_rc 0
run "mxflatten keeps the definitions the unprefixed names use" mxflatten "$UNQ" -o "$WORK/unq_flat.mtlx"
expect_rc 0
run "the flattened document gives the same value" mxeval "$WORK/unq_flat.mtlx" out
expect_out "^2.5$"
run "mxflatten --flatten-graphs: the inlined nodes keep the namespace they resolve in" mxflatten "$UNQ" --flatten-graphs -o "$WORK/unq_graphs.mtlx"
expect_rc 0
run "the graph-flattened document gives the same value" mxeval "$WORK/unq_graphs.mtlx" out
expect_out "^2.5$"

# ---- images to read: baked from constants (float EXR, no colour transform) ----
mkdir -p "$WORK/src"
cat >"$WORK/src/const.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="half">
    <constant name="c" type="color3"><input name="value" type="color3" value="0.5, 0.5, 0.5"/></constant>
    <output name="out" type="color3" nodename="c"/>
  </nodegraph>
  <nodegraph name="quarter">
    <constant name="c" type="color3"><input name="value" type="color3" value="0.25, 0.25, 0.25"/></constant>
    <output name="out" type="color3" nodename="c"/>
  </nodegraph>
</materialx>
XML
mkdir -p "$WORK/lib/maps" "$WORK/doc/tex" "$WORK/cwd" "$WORK/flat"
run "an image to read" mxbake "$WORK/src/const.mtlx" half/out -o "$WORK/lib/maps/a.exr" --size 4x4 --depth float --no-fold-constants
expect_rc 0
run "a second image" mxbake "$WORK/src/const.mtlx" quarter/out -o "$WORK/doc/tex/c.1002.exr" --size 4x4 --depth float --no-fold-constants
expect_rc 0
cp "$WORK/lib/maps/a.exr" "$WORK/cwd/only_in_cwd.exr"

# ---- an included root's fileprefix: the same value before and after mxflatten ----
cat >"$WORK/lib/inc.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39" fileprefix="maps/">
  <nodegraph name="g">
    <image name="i" type="color3"><input name="file" type="filename" value="a.exr"/></image>
    <output name="out" type="color3" nodename="i"/>
  </nodegraph>
</materialx>
XML
cat >"$WORK/main.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39" xmlns:xi="http://www.w3.org/2001/XInclude">
  <xi:include href="lib/inc.mtlx"/>
</materialx>
XML
run "an included root's fileprefix is applied to its image" mxeval "$WORK/main.mtlx" g/out --uv 0.5,0.5
expect_rc 0
expect_out "^0.5, 0.5, 0.5$"
run "flatten the document" mxflatten "$WORK/main.mtlx" -o "$WORK/flat/main.mtlx"
expect_rc 0
run "the flattened document gives the same value" mxeval "$WORK/flat/main.mtlx" g/out --uv 0.5,0.5
expect_rc 0
expect_out "^0.5, 0.5, 0.5$"

# ---- a UDIM set without tile 1001: lint, eval and bake see the same tiles ----
cat >"$WORK/doc/udim.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="g">
    <image name="i" type="color3"><input name="file" type="filename" value="tex/c.<UDIM>.exr"/></image>
    <output name="out" type="color3" nodename="i"/>
  </nodegraph>
</materialx>
XML
run "lint: the UDIM set has a tile" mxlint "$WORK/doc/udim.mtlx"
expect_rc 0
run "eval: tile 1002 is read" mxeval "$WORK/doc/udim.mtlx" g/out --uv 1.5,0.5
expect_rc 0
expect_out "^0.25, 0.25, 0.25$"
run "bake: the tiles on disk" mxbake "$WORK/doc/udim.mtlx" g/out -o "$WORK/baked/out.<UDIM>.exr" --size 4x4 --depth float
expect_rc 0
[ -f "$WORK/baked/out.1002.exr" ] && ok || fail "no baked tile 1002"
cat >"$WORK/baked/read.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="g">
    <image name="i" type="color3"><input name="file" type="filename" value="out.1002.exr"/></image>
    <output name="out" type="color3" nodename="i"/>
  </nodegraph>
</materialx>
XML
run "the baked tile holds the image, not black" mxeval "$WORK/baked/read.mtlx" g/out --uv 0.5,0.5
expect_out "^0.25, 0.25, 0.25$"

# ---- a missing image: warned at the user's input, never read from the working folder ----
cat >"$WORK/doc/missing.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="g">
    <tiledimage name="t" type="color3">
      <input name="file" type="filename" value="only_in_cwd.exr"/>
      <input name="default" type="color3" value="0.1, 0.2, 0.3"/>
    </tiledimage>
    <output name="out" type="color3" nodename="t"/>
  </nodegraph>
</materialx>
XML
# run_in_cwd NAME TOOL ARGS... : `run`, from a working folder that holds the file the document names.
run_in_cwd() {
  current="$1"
  local tool="$2"
  shift 2
  (cd "$WORK/cwd" && "$BIN/$tool" "$@" </dev/null >"$WORK/stdout" 2>"$WORK/stderr")
  rc=$?
}
run_in_cwd "a missing image is warned about at the user's input" mxeval "$WORK/doc/missing.mtlx" g/out
expect_rc 0
expect_err "missing.mtlx:5:7: warning: image 'only_in_cwd.exr' is not found"
expect_out "^0.1, 0.2, 0.3$"

# ---- colour values tagged with a colour space are converted to the document's ----
cat >"$WORK/doc/tagged.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39" colorspace="lin_rec709">
  <nodegraph name="g">
    <constant name="c" type="color3"><input name="value" type="color3" value="0.5, 0.5, 0.5" colorspace="srgb_texture"/></constant>
    <output name="out" type="color3" nodename="c"/>
  </nodegraph>
  <nodegraph name="inherits" colorspace="srgb_texture">
    <constant name="c" type="color3"><input name="value" type="color3" value="0.5, 0.5, 0.5"/></constant>
    <output name="out" type="color3" nodename="c"/>
  </nodegraph>
  <nodegraph name="vector">
    <constant name="c" type="vector3"><input name="value" type="vector3" value="0.5, 0.5, 0.5" colorspace="srgb_texture"/></constant>
    <output name="out" type="vector3" nodename="c"/>
  </nodegraph>
</materialx>
XML
run "a tagged colour value" mxeval "$WORK/doc/tagged.mtlx" g/out
expect_out "^0.21404114, 0.21404114, 0.21404114$"
run "a colour value inheriting the tag" mxeval "$WORK/doc/tagged.mtlx" inherits/out
expect_out "^0.21404114, 0.21404114, 0.21404114$"
run "a vector is not a colour" mxeval "$WORK/doc/tagged.mtlx" vector/out
expect_out "^0.5, 0.5, 0.5$"

finish
