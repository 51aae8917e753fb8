# Texture lookups and colour spaces from the command line: mxeval at a point samples the full-resolution
# image, as a texel of a bake (--resolution) it filters over the texel as mxbake does; colour-space names
# beyond MaterialX's come from the OpenColorIO config $OCIO names, and an unreadable config is a warning
# at the value, not a crash.
. "$(dirname "$0")/lib.sh"
CASE="$WORK/case"
mkdir -p "$CASE"

# A 64x64 texture of one-texel checks (black and white), baked by mxbake itself.
cat >"$CASE/checks.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="NG_checks">
    <texcoord name="uv" type="vector2" />
    <checkerboard name="checks" type="color3">
      <input name="texcoord" type="vector2" nodename="uv" />
      <input name="uvtiling" type="vector2" value="32, 32" />
    </checkerboard>
    <output name="out" type="color3" nodename="checks" />
  </nodegraph>
</materialx>
XML
run "the check texture bakes" mxbake "$CASE/checks.mtlx" NG_checks/out -o "$CASE/checks.exr" --size 64x64 --depth float
expect_rc 0

# The same texture read back, shrunk 8 times: a texel of a 8x8 bake covers 8x8 checks.
cat >"$CASE/read.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <image name="tex" type="color3">
    <input name="file" type="filename" value="checks.exr" />
  </image>
</materialx>
XML
run "mxeval at a point takes the texel there" mxeval "$CASE/read.mtlx" tex --uv 0.0078125,0.9921875
expect_rc 0
expect_out '^(0|1), (0|1), (0|1)$'
run "mxeval as a texel of an 8x8 bake averages its 8x8 checks" mxeval "$CASE/read.mtlx" tex --uv 0.0625,0.9375 --resolution 8
expect_rc 0
near_half='0\.(4[5-9][0-9]*|5|5[0-4][0-9]*)'
expect_out "^$near_half, $near_half, $near_half\$"

# UDIM tiles read at a transformed coordinate: the point's uv picks the tile (the MaterialX specification's
# <UDIM> token), so uv * 4 at (1.5, 0.5) reads tile 1002, not 1027. The tiles are uniform colours baked by
# mxbake itself.
for tile in 1001:0.25,0.5,0.75 1002:0.125,0.375,0.625; do
  cat >"$CASE/flat.mtlx" <<XML
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="NG_flat">
    <constant name="c" type="color3"><input name="value" type="color3" value="${tile#*:}" /></constant>
    <output name="out" type="color3" nodename="c" />
  </nodegraph>
</materialx>
XML
  run "tile ${tile%%:*} bakes" mxbake "$CASE/flat.mtlx" NG_flat/out -o "$CASE/flat.${tile%%:*}.exr" --size 4x4 --depth float
  expect_rc 0
done
cat >"$CASE/udim.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="NG_udim">
    <texcoord name="uv" type="vector2" />
    <multiply name="uv4" type="vector2">
      <input name="in1" type="vector2" nodename="uv" />
      <input name="in2" type="float" value="4" />
    </multiply>
    <image name="tex" type="color3">
      <input name="file" type="filename" value="flat.&lt;UDIM&gt;.exr" />
      <input name="texcoord" type="vector2" nodename="uv4" />
      <input name="default" type="color3" value="1, 0, 1" />
    </image>
    <output name="out" type="color3" nodename="tex" />
  </nodegraph>
</materialx>
XML
run "uv * 4 at a point of tile 1001 reads tile 1001" mxeval "$CASE/udim.mtlx" NG_udim/out --uv 0.5,0.5
expect_rc 0
expect_out '^0\.25, 0\.5, 0\.75$'
run "uv * 4 at a point of tile 1002 reads tile 1002" mxeval "$CASE/udim.mtlx" NG_udim/out --uv 1.5,0.5
expect_rc 0
expect_out '^0\.125, 0\.375, 0\.625$'
run "a point in tile 1003, which has no file, gets the default" mxeval "$CASE/udim.mtlx" NG_udim/out --uv 2.5,0.5
expect_rc 0
expect_out '^1, 0, 1$'

# A colour space of a config the test writes: "doubled" holds half of the reference "lin".
cat >"$CASE/config.ocio" <<'YAML'
ocio_profile_version: 1
roles:
  default: lin
  scene_linear: lin
displays:
  screen:
    - !<View> {name: raw, colorspace: lin}
colorspaces:
  - !<ColorSpace>
    name: lin
  - !<ColorSpace>
    name: doubled
    to_reference: !<MatrixTransform> {matrix: [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]}
YAML
cat >"$CASE/colour.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39" colorspace="lin">
  <constant name="c" type="color3">
    <input name="value" type="color3" value="0.25, 0.5, 1" colorspace="doubled" />
  </constant>
</materialx>
XML
OCIO="$CASE/config.ocio" run "a value in a colour space of \$OCIO's config is converted" mxeval "$CASE/colour.mtlx" c
expect_rc 0
expect_out '^0\.5, 1, 2$'
unset OCIO
run "without \$OCIO the name is unknown: a warning at the value, the value unconverted" mxeval "$CASE/colour.mtlx" c
expect_rc 0
expect_out '^0\.25, 0\.5, 1$'
expect_err "colour\.mtlx:4:[0-9]+: warning: .*unknown colour space 'doubled'.*OCIO"
echo "this: is: not [ a config" >"$CASE/bad.ocio"
OCIO="$CASE/bad.ocio" run "an unreadable \$OCIO config is named in the warning" mxeval "$CASE/colour.mtlx" c
expect_rc 0
expect_out '^0\.25, 0\.5, 1$'
expect_err "colour\.mtlx:4:[0-9]+: warning: .*bad\.ocio' cannot be read"
# The fourth channel is stored and read as it is: a color4 bake to PNG reads back unchanged, not divided by
# its alpha when written nor multiplied by it when read (as MaterialX's renderers sample a straight PNG).
cat >"$CASE/color4.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="NG">
    <constant name="k" type="color4"><input name="value" type="color4" value="0.6, 0.2, 0.1, 0.25" /></constant>
    <output name="out" type="color4" nodename="k" />
  </nodegraph>
</materialx>
XML
run "a color4 bakes to an RGBA PNG" mxbake "$CASE/color4.mtlx" NG/out -o "$CASE/color4.png" --resolution 4
expect_rc 0
cat >"$CASE/read4.mtlx" <<'XML'
<?xml version="1.0"?>
<materialx version="1.39">
  <image name="img" type="color4"><input name="file" type="filename" value="color4.png" colorspace="srgb_texture" /></image>
</materialx>
XML
run "the RGBA PNG reads back as baked, alpha not multiplied into colour" mxeval "$CASE/read4.mtlx" img --uv 0.5,0.5
expect_rc 0
expect_out '^0\.(59|60)[0-9]*, 0\.(19|20)[0-9]*, 0\.(09|10)[0-9]*, 0\.25[0-9]*$'
finish
