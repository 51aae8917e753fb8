# Documents built from the glTF and USD helper nodes (libraries/bxdf/bxdf_ng.mtlx), shaped like MaterialX's
# Examples/GltfPbr/gltf_pbr_boombox.mtlx: their data outputs evaluate, missing textures give a warning and
# the nodes' defaults, and the material bakes.
. "$(dirname "$0")/lib.sh"
DATA="$SOURCE/tests/data/eval"

cp "$DATA/gltf_textured.mtlx" "$WORK/"
DOC="$WORK/gltf_textured.mtlx"
run "the base texture is baked beside the document" mxbake "$DOC" base_texture -o "$WORK/textures/base.exr" --resolution 4 --depth float --no-fold-constants
expect_rc 0
[ -f "$WORK/textures/base.exr" ] && ok || fail "no textures/base.exr"

run "a ramp texture (the texture coordinates) is baked beside the document" mxbake "$DOC" ramp -o "$WORK/textures/ramp.exr" --resolution 8 --depth float
expect_rc 0
# (0.25, 0.75) - pivot (0, 1) = (0.25, -0.25); * 2 = (0.5, -0.5); + pivot = (0.5, 0.5); + (0.1, -0.2) = (0.6, 0.3),
# where the bilinear lookup of a linear ramp is exact
run "gltf_image undoes glTF's texture transform" mxeval "$DOC" image_ramp_placed --uv 0.25,0.75
expect_rc 0
expect_out "^0.6, 0.3, 0$"

run "gltf_colorimage reads the texture, tinted by its colour" mxeval "$DOC" image_basecolor
expect_rc 0
expect_out "^outcolor: 0.5, 0.25, 0.5$"
expect_out "^outa: 0.75$"

run "gltf_image with a missing texture: its default and a warning" mxeval "$DOC" image_orm
expect_rc 0
expect_out "^1, 0.5, 0$"
expect_err "gltf_textured.mtlx:[0-9]+:[0-9]+: warning: image 'textures/orm.png' is not found.*\[eval/missing-texture\]"

run "gltf_image: the default times the factor" mxeval "$DOC" image_emission
expect_out "^0.1, 0.2, 0.3$"

run "gltf_normalmap with a missing texture: the flat normal" mxeval "$DOC" image_normal
expect_rc 0
expect_out "^0, 0, 1$"

# Only its base colour texture was baked beside it: the others bake their default with --allow-missing.
run "the glTF material bakes" mxbake "$DOC" -o "$WORK/baked" --resolution 4 --allow-missing
expect_rc 0
[ -f "$WORK/baked/Material_textured_base_color.png" ] && ok || fail "no base colour image"
[ -f "$WORK/baked/gltf_textured_baked.mtlx" ] && ok || fail "no baked document"

if [ -n "$CORPUS" ] && [ -d "$CORPUS/materialx" ]; then
  # Its images are not in the corpus: with --allow-missing the textures give UsdUVTexture's fallback.
  run "the corpus's UsdUVTexture material bakes" mxbake "$CORPUS/materialx/resources/Materials/TestSuite/pbrlib/surfaceshader/usd_uv_texture.mtlx" -o "$WORK/usd" --resolution 4 --allow-missing
  expect_rc 0
fi
finish
