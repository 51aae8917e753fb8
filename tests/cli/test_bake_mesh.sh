# mxbake --mesh: a bake onto a small OBJ quad works and writes one image; bad meshes and bad mesh flags exit 2
# naming the file or flag, and change nothing.
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/snapshot.sh"
CASE="$WORK/case"
mkdir -p "$CASE"
cat >"$CASE/graph.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="g">
    <position name="p" type="vector3"/>
    <output name="out" type="vector3" nodename="p"/>
  </nodegraph>
</materialx>
XML
quad() {  # FILE U0 U1: a quad over u U0..U1, v 0..1
  printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt %s 0\nvt %s 0\nvt %s 1\nvt %s 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n' \
    "$2" "$3" "$3" "$2" >"$1"
}
quad "$CASE/quad.obj" 0 1
quad "$CASE/wide.obj" 0 2
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$CASE/nouv.obj"
printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n' >"$CASE/flat.obj"

run "mxbake --mesh: a quad" mxbake "$CASE/graph.mtlx" g/out --mesh "$CASE/quad.obj" --resolution 8 -o "$WORK/quad.exr"
expect_rc 0
[ -f "$WORK/quad.exr" ] && ok || fail "quad.exr not written"
run "mxbake --mesh: two tiles" mxbake "$CASE/graph.mtlx" g/out --mesh "$CASE/wide.obj" --resolution 8 -o "$WORK/w.<UDIM>.exr"
expect_rc 0
[ -f "$WORK/w.1001.exr" ] && [ -f "$WORK/w.1002.exr" ] && ok || fail "w.1001.exr and w.1002.exr not both written"

mesh_bad() {  # NAME PATTERN ARGS...: mxbake ARGS exits 2 with PATTERN, and changes nothing
  local name=$1 pattern=$2 before
  shift 2
  before=$(snapshot "$CASE")
  run "mxbake --mesh: $name" mxbake "$CASE/graph.mtlx" g/out --resolution 8 -o "$CASE/out.exr" "$@"
  expect_rc 2
  grep -qE -- "$pattern" "$WORK/stdout" "$WORK/stderr" && ok || fail "no message matching: $pattern"
  expect_unchanged "$CASE" "$before"
}
mesh_bad "a missing mesh" "none.obj: cannot read OBJ" --mesh "$CASE/none.obj"
mesh_bad "an unknown format" "graph.mtlx: unknown mesh format '.mtlx'" --mesh "$CASE/graph.mtlx"
mesh_bad "no uvs" "nouv.obj: the mesh has no texture coordinates" --mesh "$CASE/nouv.obj"
mesh_bad "a degenerate triangle" "flat.obj: triangle 0 is degenerate" --mesh "$CASE/flat.obj"
mesh_bad "a uv set it lacks" "uv set 2 does not exist" --mesh "$CASE/quad.obj" --uv-set 2
mesh_bad "a bad --uv-set" "--uv-set 'x'" --mesh "$CASE/quad.obj" --uv-set x
mesh_bad "a bad --padding" "--padding -1 is outside 0..1024" --mesh "$CASE/quad.obj" --padding -1
mesh_bad "uvs beyond --udims 1001" "outside the unit square, and UDIMs are off" --mesh "$CASE/wide.obj" --udims 1001
mesh_bad "two tiles without <UDIM>" "needs '<UDIM>'" --mesh "$CASE/wide.obj"

finish
