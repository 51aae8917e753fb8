# mxbake --mesh: a bake onto a small OBJ quad works and writes one image; bad meshes and bad mesh flags exit 2
# naming the file or flag, and change nothing. --transform places the object for world-space nodes, in
# mxbake and mxeval alike, and a bad matrix is a usage error of both.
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
cat >"$CASE/world.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="g">
    <position name="p" type="vector3"><input name="space" type="string" value="world"/></position>
    <output name="out" type="vector3" nodename="p"/>
  </nodegraph>
</materialx>
XML
MOVE="1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1"
printf '1 0 0 0\n0 1 0 0\n0 0 1 0\n10 0 0 1\n' >"$CASE/move.txt"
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

run "mxbake --transform: a quad moved in the world" mxbake "$CASE/world.mtlx" g/out --mesh "$CASE/quad.obj" \
  --resolution 8 --transform "$MOVE" -o "$WORK/moved.exr"
expect_rc 0
run "mxbake --transform-file" mxbake "$CASE/world.mtlx" g/out --resolution 8 --transform-file "$CASE/move.txt" -o "$WORK/moved2.exr"
expect_rc 0
run "mxeval --transform: world position moved" mxeval "$CASE/world.mtlx" g/out --uv 0.5,0.5 --transform "$MOVE"
expect_rc 0
expect_out "^10.5, 0.5, 0$"
run "mxeval --transform-file" mxeval "$CASE/world.mtlx" g/out --uv 0.5,0.5 --transform-file "$CASE/move.txt"
expect_out "^10.5, 0.5, 0$"
run "mxeval without --transform: world is object" mxeval "$CASE/world.mtlx" g/out --uv 0.5,0.5
expect_out "^0.5, 0.5, 0$"
for bad in "1,2,3|a matrix has 16 numbers \(4 rows of 4\), this has 3" \
           "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,x|'x' \(number 16 of the matrix\) is not a number" \
           "nan,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1|number 1 of the matrix is not finite" \
           "0,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1|the matrix is singular"; do
  run "mxeval --transform ${bad%%|*}" mxeval "$CASE/world.mtlx" g/out --transform "${bad%%|*}"
  expect_rc 2
  expect_err "mxeval: error: --transform: ${bad#*|}"
done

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
mesh_bad "a malformed --transform" "--transform: a matrix has 16 numbers \(4 rows of 4\), this has 15" \
  --mesh "$CASE/quad.obj" --transform "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0"
mesh_bad "a singular --transform" "--transform: the matrix is singular" --mesh "$CASE/quad.obj" \
  --transform "1,0,0,0, 2,0,0,0, 0,0,1,0, 0,0,0,1"
mesh_bad "a NaN in --transform" "--transform: number 13 of the matrix is not finite \(nan\)" --mesh "$CASE/quad.obj" \
  --transform "1,0,0,0, 0,1,0,0, 0,0,1,0, nan,0,0,1"
mesh_bad "a projection in --transform" "not \(0, 0, 0, 1\)" --mesh "$CASE/quad.obj" \
  --transform "1,0,0,0.5, 0,1,0,0, 0,0,1,0, 0,0,0,1"
mesh_bad "--transform and --transform-file" "give --transform or --transform-file, not both" --mesh "$CASE/quad.obj" \
  --transform "$MOVE" --transform-file "$CASE/move.txt"
mesh_bad "an unreadable --transform-file" "--transform-file: .*none.txt: cannot be read" --mesh "$CASE/quad.obj" \
  --transform-file "$CASE/none.txt"

finish
