# mxbake as a user runs it: material bakes into a folder, single images, exit codes and bad usage.
. "$(dirname "$0")/lib.sh"

MAT="$SOURCE/examples/materials"

# The JSON report follows schemas/bake-report.schema.json (checked where python3-jsonschema is).
expect_schema() {  # FILE
  python3 -c "import jsonschema" 2>/dev/null || return 0
  python3 -c "import json, sys, jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), json.load(open(sys.argv[2])))" \
    "$1" "$SOURCE/schemas/bake-report.schema.json" && ok || fail "the report $1 does not follow its schema"
}

# Every example material bakes into a folder, with a baked document beside the images.
for file in "$MAT"/*.mtlx; do
  name=$(basename "$file" .mtlx)
  run "bake $name" mxbake "$file" -o "$WORK/out" --resolution 64 --report "$WORK/$name.json"
  expect_rc 0
  expect_out "image"
  [ -f "$WORK/out/${name}_baked.mtlx" ] && ok || fail "no baked document for $name"
  grep -q '"status": "ok"' "$WORK/$name.json" && ok || fail "report of $name does not say ok"
  grep -q '"folded": false' "$WORK/$name.json" && ok || fail "report of $name lists no image"
  expect_schema "$WORK/$name.json"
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

# The baked document re-evaluates to the original: mxeval on its image node at texel centres
# u = (x + 0.5) / W, v = 1 - (y + 0.5) / H against mxeval on the source graph at the same point of the bake
# quad, position (2u - 1, 2v - 1, 0). Float EXR holds the values
# (linear filtering at a texel centre returns the texel); 8-bit sRGB PNG is within half a code value times
# the slope of sRGB decoding (at most 2.27): 1.14/255.
# close A B TOL: every component of "a, b, c" A within TOL of B's.
close() { awk -v a="$1" -v b="$2" -v tol="$3" 'BEGIN { n = split(a, x, ", "); m = split(b, y, ", "); if (n != m) exit 1;
  for (i = 1; i <= n; i++) { d = x[i] - y[i]; if (d < 0) d = -d; if (d > tol) exit 1 } }'; }
# texel_pos X Y W H: the bake quad's position at the centre of texel (X, Y) of a WxH image.
texel_pos() { awk -v x="$1" -v y="$2" -v w="$3" -v h="$4" 'BEGIN { printf "%.6f,%.6f,0", 2 * (x + 0.5) / w - 1, 1 - 2 * (y + 0.5) / h }'; }
for depth in float 8; do
  if [ "$depth" = float ]; then fmt=exr tol=0.00001; else fmt=png tol=0.0045; fi
  run "bake marble to $fmt $depth for re-evaluation" mxbake "$MAT/marble.mtlx" -o "$WORK/rt_$fmt" --size 16x8 --format $fmt --depth $depth
  expect_rc 0
  for xy in "0 0" "5 3" "15 7" "9 6"; do
    set -- $xy
    uv=$(awk -v x="$1" -v y="$2" 'BEGIN { printf "%.6f,%.6f", (x + 0.5) / 16, 1 - (y + 0.5) / 8 }')
    pos=$(texel_pos "$1" "$2" 16 8)
    run "original at $uv" mxeval "$MAT/marble.mtlx" NG_marble/base_color --uv "$uv" --position "$pos"
    expect_rc 0
    want=$out
    run "baked $fmt at $uv" mxeval "$WORK/rt_$fmt/marble_baked.mtlx" SR_marble_base_color --uv "$uv"
    expect_rc 0
    close "$out" "$want" "$tol" && ok || fail "baked $out, original $want (tolerance $tol)"
  done
done

# --geometry uv bakes the unit square, position (u, v, 0): mxeval's default point.
run "bake marble on the uv square" mxbake "$MAT/marble.mtlx" NG_marble/base_color -o "$WORK/uvsq.exr" --size 16x8 --depth float --geometry uv
expect_rc 0
run "bake marble on the quad" mxbake "$MAT/marble.mtlx" NG_marble/base_color -o "$WORK/quad.exr" --size 16x8 --depth float
expect_rc 0
cmp -s "$WORK/uvsq.exr" "$WORK/quad.exr" && fail "the two geometries gave the same marble" || ok
# Texel (11, 3) of 16x8 is centred at uv (0.71875, 0.5625).
run "the uv-square bake at one texel" mxbake "$MAT/marble.mtlx" -o "$WORK/uvdoc" --size 16x8 --format exr --depth float --geometry uv
expect_rc 0
run "its baked document there" mxeval "$WORK/uvdoc/marble_baked.mtlx" SR_marble_base_color --uv 0.71875,0.5625
expect_rc 0
baked=$out
run "mxeval's default point there" mxeval "$MAT/marble.mtlx" NG_marble/base_color --uv 0.71875,0.5625
expect_rc 0
close "$baked" "$out" 0.00001 && ok || fail "uv-square bake $baked, mxeval $out"
run "--geometry takes quad or uv" mxbake "$MAT/marble.mtlx" -o "$WORK/bad" --geometry sphere
expect_rc 2
expect_err "--geometry must be quad or uv"

# One graph output to one image file, format from the extension.
run "bake a graph output to an exr" mxbake "$MAT/marble.mtlx" NG_marble/base_color -o "$WORK/one.exr" --size 40x20 --depth float
expect_rc 0
[ -s "$WORK/one.exr" ] && ok || fail "no exr written"

# A single-output bake writes its image even when the graph is uniform.
cat >"$WORK/flat.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="NG_flat">
    <constant name="grey" type="float"><input name="value" type="float" value="0.5" /></constant>
    <output name="out" type="float" nodename="grey" />
  </nodegraph>
</materialx>
XML
run "bake a constant graph output" mxbake "$WORK/flat.mtlx" NG_flat/out -o "$WORK/flat.png" --resolution 4
expect_rc 0
expect_out "1 image written"
[ -s "$WORK/flat.png" ] && ok || fail "no image written for a constant graph"

# A texture that cannot be read fails the bake (the report says which), unless --allow-missing.
cat >"$WORK/notex.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <image name="tex" type="color3">
    <input name="file" type="filename" value="nothere.png" />
  </image>
</materialx>
XML
run "a missing texture fails the bake" mxbake "$WORK/notex.mtlx" tex -o "$WORK/notex.png" --resolution 4 --report "$WORK/notex.json"
expect_rc 1
[ ! -e "$WORK/notex.png" ] && ok || fail "an image was written despite the missing texture"
grep -q '"status": "failed"' "$WORK/notex.json" && ok || fail "the report of a missing texture does not say failed"
grep -A3 '"missing"' "$WORK/notex.json" | grep -q "nothere.png" && ok || fail "the report does not list the missing texture"
expect_schema "$WORK/notex.json"
run "--allow-missing bakes the default" mxbake "$WORK/notex.mtlx" tex -o "$WORK/notex.png" --resolution 4 --report "$WORK/notex.json" --allow-missing
expect_rc 0
expect_err "notex.mtlx:4:5: warning: image 'nothere.png' is not found"
[ -s "$WORK/notex.png" ] && ok || fail "--allow-missing wrote no image"
grep -q '"status": "ok"' "$WORK/notex.json" && ok || fail "the report does not say ok"
grep -A3 '"missing"' "$WORK/notex.json" | grep -q "nothere.png" && ok || fail "the report of --allow-missing does not list the missing texture"

# A file that exists but is no image, read through tiledimage's library graph: the same, at the user's input.
printf 'not a PNG' >"$WORK/garbage.png"
cat >"$WORK/garbage.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <tiledimage name="tex" type="color3">
    <input name="uvtiling" type="vector2" value="2, 2" />
    <input name="file" type="filename" value="garbage.png" />
  </tiledimage>
</materialx>
XML
run "an unreadable texture fails the bake" mxbake "$WORK/garbage.mtlx" tex -o "$WORK/garbage_out.png" --resolution 4 --report "$WORK/garbage.json"
expect_rc 1
expect_err "garbage.mtlx:5:5: error: cannot read image '[^']*garbage.png'.*--allow-missing.*\[bake/missing-texture\]"
[ ! -e "$WORK/garbage_out.png" ] && ok || fail "an image was written despite the unreadable texture"
grep -A3 '"missing"' "$WORK/garbage.json" | grep -q '"location": ".*garbage.mtlx:5:5"' && ok || fail "the report does not place the unreadable texture at its input"
grep -A3 '"missing"' "$WORK/garbage.json" | grep -q "using the default" && fail "the report's missing entry says the default is used" || ok
run "--allow-missing bakes an unreadable texture's default" mxbake "$WORK/garbage.mtlx" tex -o "$WORK/garbage_out.png" --resolution 4 --allow-missing
expect_rc 0
expect_err "garbage.mtlx:5:5: warning: cannot read image .*\[eval/missing-texture\]"

# UDIMs: one image per tile, and a shard takes every N-th tile.
run "bake UDIM tiles" mxbake "$MAT/marble.mtlx" -o "$WORK/udim" --resolution 16 --udims 1001,1002
expect_rc 0
[ -f "$WORK/udim/M_marble_base_color.1001.png" ] && [ -f "$WORK/udim/M_marble_base_color.1002.png" ] && ok || fail "UDIM images missing"
grep -q 'M_marble_base_color.&lt;UDIM&gt;.png\|M_marble_base_color.<UDIM>.png' "$WORK/udim/marble_baked.mtlx" && ok || fail "no <UDIM> in the baked document"
run "bake a shard" mxbake "$MAT/marble.mtlx" -o "$WORK/shard" --resolution 16 --udims 1001,1002,1003 --shard 1/2
expect_rc 0
[ -f "$WORK/shard/M_marble_base_color.1002.png" ] && [ ! -f "$WORK/shard/M_marble_base_color.1001.png" ] && ok || fail "shard 1/2 baked the wrong tiles"

# Shards together give exactly the files of one unsharded bake, baked document included, whether they
# run one after the other or at the same time into one folder.
shardargs=("$MAT/brick_tiles.mtlx" --resolution 24 --udims 1001,1002,1011)
run "unsharded reference" mxbake "${shardargs[@]}" -o "$WORK/whole"
expect_rc 0
run "shard 0/2" mxbake "${shardargs[@]}" -o "$WORK/sharded" --shard 0/2
expect_rc 0
run "shard 1/2" mxbake "${shardargs[@]}" -o "$WORK/sharded" --shard 1/2
expect_rc 0
[ "$(ls -A "$WORK/whole" | wc -l)" -gt 3 ] && ok || fail "the reference bake wrote too few files to mean anything"
diff -r "$WORK/whole" "$WORK/sharded" >/dev/null && ok || fail "two shards differ from one unsharded bake: $(diff -rq "$WORK/whole" "$WORK/sharded")"
for i in 0 1 2; do "$BIN/mxbake" "${shardargs[@]}" -o "$WORK/together" --shard "$i/3" -q </dev/null & done
wait
current="three shards at once into one folder"
diff -r "$WORK/whole" "$WORK/together" >/dev/null && ok || fail "$(diff -rq "$WORK/whole" "$WORK/together")"
ls -A "$WORK/together" | grep -q '\.tmp$' && fail "temporaries left behind" || ok
run "a shard has its own images only" mxbake "${shardargs[@]}" -o "$WORK/one_shard" --shard 1/2
expect_rc 0
[ "$(ls "$WORK/one_shard" | wc -l)" -lt "$(ls "$WORK/whole" | wc -l)" ] && ok || fail "shard 1/2 wrote every image"
cmp -s "$WORK/one_shard/brick_tiles_baked.mtlx" "$WORK/whole/brick_tiles_baked.mtlx" && ok || fail "a shard's baked document differs"

# Baked documents pass mxlint (with its real rules): every example material, then the whole folder.
for file in "$MAT"/*.mtlx; do
  run "bake $(basename "$file") for mxlint" mxbake "$file" -o "$WORK/linted" --resolution 16 -q
  expect_rc 0
done
run "mxlint on the folder of baked documents" mxlint "$WORK/linted"
expect_rc 0
expect_no_out "error"
[ "$(ls "$WORK/linted"/*_baked.mtlx | wc -l)" -eq "$(ls "$MAT"/*.mtlx | wc -l)" ] && ok || fail "a baked document is missing"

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
run "a custom shader the document XIncludes bakes, its nodedef carried along" mxbake "$STUDIO" M_studio_red_plastic --library "$SOURCE/examples/libraries" -o "$WORK/studio3" --resolution 32
expect_rc 0
grep -q 'name="ND_studio_plastic_surfaceshader"' "$WORK/studio3/studiolib_mtls_M_studio_red_plastic_baked.mtlx" && ok || fail "the shader's nodedef is not in the baked document"
grep -q 'name="ND_studio_brick' "$WORK/studio3/studiolib_mtls_M_studio_red_plastic_baked.mtlx" && fail "a nodedef the shader does not use was carried" || ok
cat >"$WORK/plastic.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <studio_plastic name="SR_plastic" type="surfaceshader">
    <input name="roughness" type="float" value="0.3" />
  </studio_plastic>
  <surfacematerial name="M_plastic" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR_plastic" />
  </surfacematerial>
</materialx>
XML
run "a custom shader only a --library defines is refused with its location" mxbake "$WORK/plastic.mtlx" --library "$SOURCE/examples/libraries" -o "$WORK/studio5" --resolution 32
expect_rc 1
expect_err "plastic.mtlx:3:3: error: shader 'SR_plastic' uses nodedef 'ND_studio_plastic_surfaceshader' of a library that is not standard: .*XInclude its definitions"
[ -e "$WORK/studio5" ] && [ -n "$(ls -A "$WORK/studio5")" ] && fail "a refused bake wrote files" || ok
# texel_uv X Y W H: the uv of texel (X, Y)'s centre in a W x H image, as mxeval --uv takes it.
texel_uv() { awk -v x="$1" -v y="$2" -v w="$3" -v h="$4" 'BEGIN { printf "%.6f,%.6f", (x + 0.5) / w, 1 - (y + 0.5) / h }'; }
BAKEDATA="$SOURCE/tests/data/bake"
# image_reader DOC TYPE IMAGE: writes DOC, whose node 'img' reads IMAGE (beside DOC) as TYPE.
image_reader() {
  printf '<?xml version="1.0"?>\n<materialx version="1.39">\n  <image name="img" type="%s"><input name="file" type="filename" value="%s" /></image>\n</materialx>\n' "$2" "$3" >"$1"
}

# A material on the document's own shader node: the baked document carries the shader's definitions (and
# those its graph uses), lints clean on its own, and its images re-evaluate to the source graph's values.
run "a material on the document's own shader bakes" mxbake "$BAKEDATA/custom_shader.mtlx" -o "$WORK/custom" --size 8x4 --format exr --depth float
expect_rc 0
CUSTOM="$WORK/custom/custom_shader_baked.mtlx"
for name in ND_fixture_surface NG_fixture_surface ND_fixture_boost_color3 NG_fixture_boost_color3; do
  grep -q "name=\"$name\"" "$CUSTOM" && ok || fail "$name is not in the baked document"
done
grep -q 'ND_fixture_unused_float\|NG_pattern' "$CUSTOM" && fail "the baked document carries what the shader does not need" || ok
run "the baked document of a custom shader lints clean" mxlint "$CUSTOM"
expect_rc 0
for input in tint roughness; do
  for xy in "0 0" "7 3" "4 1"; do
    set -- $xy
    uv=$(texel_uv "$1" "$2" 8 4)
    run "original $input at $uv" mxeval "$BAKEDATA/custom_shader.mtlx" "NG_pattern/$input" --uv "$uv"
    want=$out
    run "baked $input at $uv" mxeval "$CUSTOM" "SR_fixture_$input" --uv "$uv"
    expect_rc 0
    close "$out" "$want" 0.00001 && ok || fail "baked $out, original $want"
  done
done
# In a folder named like a core library (as MaterialX's TestSuite/pbrlib/), given relatively: the document's
# own definitions are still its own and carried.
mkdir -p "$WORK/rel/pbrlib" && cp -r "$BAKEDATA/custom_shader.mtlx" "$BAKEDATA/textures" "$WORK/rel/pbrlib/"
current="a custom shader in a folder named pbrlib, given relatively"
(cd "$WORK/rel" && "$BIN/mxbake" pbrlib/custom_shader.mtlx -o out --resolution 4 -q) </dev/null >"$WORK/stdout" 2>"$WORK/stderr"
rc=$?
expect_rc 0
grep -q 'name="ND_fixture_surface"' "$WORK/rel/out/custom_shader_baked.mtlx" && ok || fail "the shader's nodedef was taken for a core library's"

# One output of a multi-output node: --node-output, as mxeval --output.
run "a multi-output node needs --node-output" mxbake "$BAKEDATA/multioutput.mtlx" parts -o "$WORK/parts.exr" --resolution 8
expect_rc 1
expect_err "'parts' has 3 outputs \(outx, outy, outz\); name one: --node-output outx"
run "bake one output of a multi-output node" mxbake "$BAKEDATA/multioutput.mtlx" parts --node-output outy -o "$WORK/parts_y.exr" --size 8x4 --depth float
expect_rc 0
image_reader "$WORK/read_parts.mtlx" float parts_y.exr
for xy in "0 0" "5 2" "7 3"; do
  set -- $xy
  uv=$(texel_uv "$1" "$2" 8 4)
  run "outy at $uv" mxeval "$BAKEDATA/multioutput.mtlx" parts --output outy --uv "$uv"
  want=$out
  run "baked outy at $uv" mxeval "$WORK/read_parts.mtlx" img --uv "$uv"
  expect_rc 0
  close "$out" "$want" 0.00001 && ok || fail "baked $out, mxeval $want"
done

# A derivative node (heighttonormal) depends on the texel size: mxeval --resolution N gives a bake at N's
# texel centres, and at the default (1024) it does not.
run "bake heighttonormal at 8x8" mxbake "$BAKEDATA/heighttonormal.mtlx" NG_bumps/out -o "$WORK/normal.exr" --resolution 8 --depth float
expect_rc 0
image_reader "$WORK/read_normal.mtlx" vector3 normal.exr
differs=0
for xy in "0 0" "3 5" "7 7"; do
  set -- $xy
  uv=$(texel_uv "$1" "$2" 8 8)
  run "baked normal at $uv" mxeval "$WORK/read_normal.mtlx" img --uv "$uv"
  baked=$out
  run "mxeval --resolution 8 at $uv" mxeval "$BAKEDATA/heighttonormal.mtlx" NG_bumps/out --uv "$uv" --geometry quad --resolution 8
  expect_rc 0
  close "$out" "$baked" 0.00001 && ok || fail "mxeval $out, baked $baked"
  run "mxeval --size 8x8 at $uv" mxeval "$BAKEDATA/heighttonormal.mtlx" NG_bumps/out --uv "$uv" --geometry quad --size 8x8
  close "$out" "$baked" 0.00001 && ok || fail "mxeval --size $out, baked $baked"
  run "mxeval at the default resolution at $uv" mxeval "$BAKEDATA/heighttonormal.mtlx" NG_bumps/out --uv "$uv" --geometry quad
  close "$out" "$baked" 0.001 || differs=1
done
[ "$differs" = 1 ] && ok || fail "heighttonormal gives the same at 1024 as at 8: the resolution is not exercised"

# --preview and --coverage-mask: a contact sheet and a mask per tile, written with the bake and listed in
# the report (which still follows its schema).
run "bake marble with a preview and coverage masks" mxbake "$MAT/marble.mtlx" -o "$WORK/pv" --resolution 32 --udims 1001,1002 \
  --preview "$WORK/pv/sheet.png" --coverage-mask --report "$WORK/pv.json" -v
expect_rc 0
expect_out "sheet.png"
[ -s "$WORK/pv/sheet.png" ] && ok || fail "no preview written"
[ -s "$WORK/pv/marble_coverage.1001.png" ] && [ -s "$WORK/pv/marble_coverage.1002.png" ] && ok || fail "no coverage masks"
expect_schema "$WORK/pv.json"
python3 - "$WORK/pv.json" <<'PY' && ok || fail "the report does not list the outputs' tiles, the masks and the preview"
import json, sys
r = json.load(open(sys.argv[1]))
base = [o for o in r["outputs"] if o["input"] == "base_color"][0]
assert [t["udim"] for t in base["tiles"]] == [1001, 1002], base
assert all(t["coverage"] == 1 for t in base["tiles"])
assert base["shared_by"] == [], base  # marble.mtlx reads base_color once
assert len(r["coverage_masks"]) == 2 and r["preview"].endswith("sheet.png")
PY
run "mxbake --mask is --coverage-mask" mxbake "$MAT/marble.mtlx" NG_marble/base_color -o "$WORK/one_mask.png" --resolution 8 --mask
expect_rc 0
[ -s "$WORK/one_mask_coverage.png" ] && ok || fail "no mask beside a single image"

run "--library that is not a folder" mxbake "$STUDIO" --library "$WORK/nowhere" -o "$WORK/studio4"
expect_rc 2

# PNG files are written by libmxkit_png alone: a PNG bake of a procedural material never loads the
# OpenImageIO plugin (here one that cannot be loaded); an EXR bake needs it, and says so.
export MXKIT_IMAGE_PLUGIN="$WORK/no-such-plugin.so"
run "a PNG bake without the OpenImageIO plugin" mxbake "$MAT/marble.mtlx" -o "$WORK/noplugin" --resolution 16
expect_rc 0
[ -s "$WORK/noplugin/M_marble_base_color.png" ] && ok || fail "no image written"
run "an EXR bake needs the OpenImageIO plugin" mxbake "$MAT/marble.mtlx" NG_marble/base_color -o "$WORK/noplugin.exr" --resolution 16
expect_rc 1
expect_err "cannot load the image plugin"
[ -e "$WORK/noplugin.exr" ] && fail "an EXR was written" || ok
unset MXKIT_IMAGE_PLUGIN
finish
