# mxbake as a user runs it: material bakes into a folder, single images, exit codes and bad usage.
. "$(dirname "$0")/lib.sh"

MAT="$SOURCE/examples/materials"

# Every example material bakes into a folder, with a baked document beside the images.
for file in "$MAT"/*.mtlx; do
  name=$(basename "$file" .mtlx)
  run "bake $name" mxbake "$file" -o "$WORK/out" --resolution 64 --report "$WORK/$name.json"
  expect_rc 0
  expect_out "image"
  [ -f "$WORK/out/${name}_baked.mtlx" ] && ok || fail "no baked document for $name"
  grep -q '"status": "ok"' "$WORK/$name.json" && ok || fail "report of $name does not say ok"
  grep -q '"folded": false' "$WORK/$name.json" && ok || fail "report of $name lists no image"
done
[ -f "$WORK/out/M_marble_base_color.png" ] && ok || fail "no marble base_color image"
ls -a "$WORK/out" | grep -q '\.tmp$' && fail "temporary files left behind" || ok

# The baked document's images are where it says, relative to it.
run "baked document names its images relatively" mxbake "$MAT/marble.mtlx" -o "$WORK/rel" --resolution 32
expect_rc 0
grep -q 'value="M_marble_base_color.png"' "$WORK/rel/marble_baked.mtlx" && ok || fail "image path not relative"
grep -q 'colorspace="srgb_texture"' "$WORK/rel/marble_baked.mtlx" && ok || fail "no srgb_texture tag"
grep -q 'nodegraph\|xi:include' "$WORK/rel/marble_baked.mtlx" && fail "the baked document still has graphs or includes" || ok
run "the baked document reads cleanly" mxlint "$WORK/rel/marble_baked.mtlx"
expect_rc 0

# One graph output to one image file, format from the extension.
run "bake a graph output to an exr" mxbake "$MAT/marble.mtlx" NG_marble/base_color -o "$WORK/one.exr" --size 40x20 --depth float
expect_rc 0
[ -s "$WORK/one.exr" ] && ok || fail "no exr written"

# UDIMs: one image per tile, and a shard takes every N-th tile.
run "bake UDIM tiles" mxbake "$MAT/marble.mtlx" -o "$WORK/udim" --resolution 16 --udims 1001,1002
expect_rc 0
[ -f "$WORK/udim/M_marble_base_color.1001.png" ] && [ -f "$WORK/udim/M_marble_base_color.1002.png" ] && ok || fail "UDIM images missing"
grep -q 'M_marble_base_color.&lt;UDIM&gt;.png\|M_marble_base_color.<UDIM>.png' "$WORK/udim/marble_baked.mtlx" && ok || fail "no <UDIM> in the baked document"
run "bake a shard" mxbake "$MAT/marble.mtlx" -o "$WORK/shard" --resolution 16 --udims 1001,1002,1003 --shard 1/2
expect_rc 0
[ -f "$WORK/shard/M_marble_base_color.1002.png" ] && [ ! -f "$WORK/shard/M_marble_base_color.1001.png" ] && ok || fail "shard 1/2 baked the wrong tiles"

# Same bytes with 1 and 2 threads.
mxbake_det() { "$BIN/mxbake" "$MAT/marble.mtlx" NG_marble/base_color -o "$1" --resolution 100 --threads "$2" </dev/null; }
mxbake_det "$WORK/t1.png" 1 && mxbake_det "$WORK/t2.png" 2 && cmp -s "$WORK/t1.png" "$WORK/t2.png" && ok || fail "1 and 2 threads differ"

# Something that cannot be baked: exit 1 with file:line, existing output untouched.
cat >"$WORK/broken.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="g">
    <no_such_node name="n" type="color3" />
    <output name="out" type="color3" nodename="n" />
  </nodegraph>
</materialx>
XML
echo "previous" >"$WORK/keep.png"
run "a graph that does not compile" mxbake "$WORK/broken.mtlx" g/out -o "$WORK/keep.png"
expect_rc 1
expect_err "broken.mtlx:4:5: error"
[ "$(cat "$WORK/keep.png")" = "previous" ] && ok || fail "existing image was clobbered"

# Bad usage: exit 2.
run "resolution 0" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --resolution 0
expect_rc 2
expect_err "resolution"
run "negative resolution" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --resolution=-4
expect_rc 2
run "bad size" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --size 12by4
expect_rc 2
run "absurd size" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --resolution 1000000
expect_rc 2
expect_err "TiB"
run "unknown format" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --format bmp
expect_rc 2
expect_err "unknown --format"
run "depth the format cannot hold" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --format jpg --depth 16
expect_rc 2
run "unknown depth" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --depth 12
expect_rc 2
for s in 2/2 -1/2 1 a/b 0/0; do
  run "bad shard $s" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --shard "$s"
  expect_rc 2
  expect_err "shard"
done
run "bad udims" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --udims 1001,99
expect_rc 2
run "bad samples" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --samples 0
expect_rc 2
run "bad progress" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --progress sometimes
expect_rc 2
run "unknown template variable" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --name '$SHADER.$EXT'
expect_rc 2
run "no output" mxbake "$MAT/marble.mtlx"
expect_rc 2
run "missing file" mxbake "$WORK/nothing.mtlx" -o "$WORK/bad"
expect_rc 2
run "a material bake into an image name" mxbake "$MAT/marble.mtlx" -o "$WORK/bad.png"
expect_rc 2
expect_err "folder"
run "unknown element" mxbake "$MAT/marble.mtlx" NoSuch -o "$WORK/bad.png"
expect_rc 2
[ ! -e "$WORK/bad" ] && ok || fail "a usage error wrote output"

# Progress: off when stderr is not a terminal, drawn when asked for.
run "progress on" mxbake "$MAT/marble.mtlx" -o "$WORK/prog" --resolution 128 --progress on
expect_rc 0
expect_err "tiles"
run "progress auto, not a terminal" mxbake "$MAT/marble.mtlx" -o "$WORK/prog" --resolution 128
expect_rc 0
[ -z "$err" ] && ok || fail "progress printed without a terminal"
# A studio library through --library: its custom nodes bake; a custom shader cannot be carried over.
STUDIO="$SOURCE/examples/libraries/studiolib/studiolib_mtls.mtlx"
run "a studio material with --library" mxbake "$STUDIO" M_studio_brickwall --library "$SOURCE/examples/libraries" -o "$WORK/studio" --resolution 32 -q
expect_rc 0
[ -f "$WORK/studio/M_studio_brickwall_base_color.png" ] && ok || fail "the brick wall image is missing"
run "the materials file includes its definitions, so it bakes on its own too" mxbake "$STUDIO" M_studio_brickwall -o "$WORK/studio2" --resolution 32 -q
expect_rc 0
run "a custom shader node is refused with its location" mxbake "$STUDIO" M_studio_red_plastic --library "$SOURCE/examples/libraries" -o "$WORK/studio3" --resolution 32
expect_rc 1
expect_err "studiolib_mtls.mtlx:[0-9]+:[0-9]+: error: shader 'SR_red_plastic' uses nodedef 'ND_studio_plastic_surfaceshader', which is not a standard library definition"
run "--library that is not a folder" mxbake "$STUDIO" --library "$WORK/nowhere" -o "$WORK/studio4"
expect_rc 2
finish
