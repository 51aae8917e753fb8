# Bad input to mxbake, as a user gives it: the exit code, a message naming the file or the flag, and no file
# created or changed outside the intended output. A failed bake over an existing image leaves it intact.
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/snapshot.sh"
DATA="$SOURCE/tests/data/read"
CASE="$WORK/case"
mkdir -p "$CASE"
cp "$DATA/cycle_a.mtlx" "$DATA/cycle_b.mtlx" "$DATA/self_include.mtlx" "$CASE/"
: >"$CASE/empty.mtlx"
printf '\x00\x01\x02\xff\xfe garbage' >"$CASE/binary.mtlx"
cat >"$CASE/good.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <constant name="c" type="color3">
    <input name="value" type="color3" value="0.5, 0.25, 1"/>
  </constant>
</materialx>
XML
cat >"$CASE/cycle.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <add name="a" type="color3">
    <input name="in1" type="color3" nodename="b"/>
  </add>
  <add name="b" type="color3">
    <input name="in1" type="color3" nodename="a"/>
  </add>
</materialx>
XML
cat >"$CASE/missing_texture.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <image name="tex" type="color3">
    <input name="file" type="filename" value="nothere.png"/>
  </image>
</materialx>
XML
cat >"$CASE/negative.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <position name="p" type="vector3"/>
</materialx>
XML
printf 'an existing image that must survive' >"$CASE/existing.png"
cp "$SOURCE/tests/data/bake/multioutput.mtlx" "$SOURCE/tests/data/bake/custom_shader.mtlx" "$CASE/"

bake_bad() {  # NAME CODE PATTERN ARGS...: mxbake ARGS exits CODE with PATTERN, and changes nothing
  local name=$1 code=$2 pattern=$3 before
  shift 3
  before=$(snapshot "$CASE")
  run "mxbake: $name" mxbake "$@"
  expect_rc "$code"
  grep -qE -- "$pattern" "$WORK/stdout" "$WORK/stderr" && ok || fail "no message matching: $pattern"
  expect_unchanged "$CASE" "$before"
}

bake_bad "empty file" 1 "empty.mtlx: error" "$CASE/empty.mtlx" -o "$CASE/out.png"
bake_bad "binary file" 1 "binary.mtlx:1:[0-9]+: error" "$CASE/binary.mtlx" -o "$CASE/out.png"
bake_bad "XInclude cycle" 1 "cycle_b.mtlx:3:3: error: include cycle" "$CASE/cycle_a.mtlx" -o "$CASE/out.png"
bake_bad "self-include" 1 "self_include.mtlx:3:3: error" "$CASE/self_include.mtlx" -o "$CASE/out.png"
bake_bad "missing file" 2 "none.mtlx" "$CASE/none.mtlx" -o "$CASE/out.png"
bake_bad "a graph cycle" 1 "cycle.mtlx:[36]:3: error: .*cycle" "$CASE/cycle.mtlx" a -o "$CASE/out.png"
# A failed bake over an existing image: the image survives byte for byte.
bake_bad "a failed bake over an existing image" 1 "cycle.mtlx:[36]:3: error" "$CASE/cycle.mtlx" a -o "$CASE/existing.png"
[ "$(cat "$CASE/existing.png")" = "an existing image that must survive" ] && ok || fail "the existing image was changed"

# A texture that cannot be read: an error at the node's file input, no image.
bake_bad "a missing texture" 1 "missing_texture.mtlx:4:5: error: image 'nothere.png' is not found.*--allow-missing" \
  "$CASE/missing_texture.mtlx" tex -o "$CASE/out.png"
bake_bad "a missing texture over an existing image" 1 "missing_texture.mtlx:4:5: error" "$CASE/missing_texture.mtlx" tex -o "$CASE/existing.png"
[ "$(cat "$CASE/existing.png")" = "an existing image that must survive" ] && ok || fail "the existing image was changed"
# A value 8-bit pixels cannot hold (the quad's negative positions) is refused, not clipped, and no half-made
# file is left for the PNG library to complain about.
bake_bad "a negative value into an 8-bit PNG" 1 "negative.mtlx:3:3: error: p \(a vector3\): texel \(0, 0\) channel 0 is -0.875.*\[bake/range\]" \
  "$CASE/negative.mtlx" p -o "$CASE/out.png" --resolution 8
grep -q libpng "$WORK/stderr" && fail "the PNG library complained: $(cat "$WORK/stderr")" || ok
bake_bad "--geometry that is neither quad nor uv" 2 "--geometry must be quad or uv" "$CASE/good.mtlx" c --geometry sphere -o "$CASE/out.png"

# --node-output: an output the node does not have, one without ELEMENT, one for a material.
bake_bad "an output the node does not have" 1 "multioutput.mtlx:[0-9]+:3: error: 'parts' has no output 'nope'" \
  "$CASE/multioutput.mtlx" parts --node-output nope -o "$CASE/out.exr"
bake_bad "--node-output without ELEMENT" 2 "--node-output outy needs the ELEMENT" "$CASE/multioutput.mtlx" --node-output outy -o "$CASE/out"
bake_bad "--node-output on a material" 2 "--node-output names an output of a node, but 'M_fixture' is a material bake" \
  "$CASE/custom_shader.mtlx" M_fixture --node-output out -o "$CASE/out"

# --preview and --coverage-mask: a sheet that cannot be written where asked, a mask a format cannot hold.
mkdir -p "$CASE/folder.png"
bake_bad "--preview into a missing folder" 2 "--preview '.*/nowhere/p.png': the folder '.*/nowhere' does not exist" \
  "$CASE/good.mtlx" c -o "$CASE/out.png" --preview "$CASE/nowhere/p.png"
bake_bad "--preview that is not a png" 2 "--preview '.*p.jpg' must name a .png file" "$CASE/good.mtlx" c -o "$CASE/out.png" --preview "$CASE/p.jpg"
bake_bad "--preview that is a folder" 2 "is a folder" "$CASE/good.mtlx" c -o "$CASE/out.png" --preview "$CASE/folder.png"
bake_bad "--preview where nothing can be written" 2 "--preview '/proc/mxkit-preview.png' cannot be written" \
  "$CASE/good.mtlx" c -o "$CASE/out.png" --preview /proc/mxkit-preview.png
bake_bad "--preview over the image baked" 2 "--preview '.*out.png' is where c is written" "$CASE/good.mtlx" c -o "$CASE/out.png" --preview "$CASE/out.png"
bake_bad "--preview over the existing image baked" 2 "is where c is written" "$CASE/good.mtlx" c -o "$CASE/existing.png" --preview "$CASE/./existing.png"
[ "$(cat "$CASE/existing.png")" = "an existing image that must survive" ] && ok || fail "the existing image was changed"
bake_bad "--preview over the coverage mask" 2 "is where the coverage mask is written" "$CASE/good.mtlx" c -o "$CASE/out.png" --mask \
  --preview "$CASE/out_coverage.png"
bake_bad "--preview and --report on one file" 2 "--preview and --report name the same file" "$CASE/good.mtlx" c -o "$CASE/out.png" \
  --preview "$CASE/r.png" --report "$CASE/r.png"
bake_bad "--preview of a shard" 2 "a shard writes only part of it" "$CASE/good.mtlx" c -o "$CASE/out.png" --preview "$CASE/p.png" --shard 1/2
bake_bad "--preview of a failed bake" 1 "bake/range" "$CASE/negative.mtlx" p -o "$CASE/out.png" --resolution 8 --preview "$CASE/p.png" --mask
bake_bad "--coverage-mask into exr" 2 "--coverage-mask writes exact 8-bit single-channel images, which exr cannot hold" \
  "$CASE/good.mtlx" c -o "$CASE/out.exr" --coverage-mask
bake_bad "--coverage-mask into jpg" 2 "which jpg cannot hold \(it is lossy\)" "$CASE/good.mtlx" c -o "$CASE/out.jpg" --mask

for res in 0 -1 -512 abc 1e9 99999999999 2147483648 65537; do
  bake_bad "resolution $res" 2 "resolution|too large" "$CASE/good.mtlx" c --resolution "$res" -o "$CASE/out.png"
done
bake_bad "absurd resolution over an existing image" 2 "resolution|too large" "$CASE/good.mtlx" c --resolution 1000000 -o "$CASE/existing.png"
[ "$(cat "$CASE/existing.png")" = "an existing image that must survive" ] && ok || fail "the existing image was changed"

finish
