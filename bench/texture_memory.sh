#!/usr/bin/env bash
# Peak memory of a bake that reads a 4096 x 4096 texture, against the same bake reading none.
#
#   bench/texture_memory.sh [BUILD_DIR] [SIZE]
#
# Writes a 4096² 8-bit RGB PNG (a checkerboard with noise, baked by mxbake itself) and the same texels as a
# tiled half-float EXR without MIP levels and as a tiled MIP-mapped .tx (mxkit_bench_texture_file, OpenImageIO
# directly), then bakes a graph that reads each through <tiledimage> (uvtiling 3: minified, so MIP levels
# are used) at SIZE² (default 1024) and, for the process's own cost, a graph of the same size with no
# image. Peak resident memory comes from /usr/bin/time -v (GNU time). The difference is what the texture
# costs; the process alone (OpenImageIO's libraries loaded) is most of the rest. Target: every bake under
# 150 MB.
set -euo pipefail
build=${1:-build}
size=${2:-1024}
mxbake="$build/apps/mxbake"
texfile="$build/bench/mxkit_bench_texture_file"
[ -x "$mxbake" ] || { echo "no $mxbake: build first" >&2; exit 2; }
[ -x "$texfile" ] || { echo "no $texfile: build the target mxkit_bench_texture_file" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "needs GNU time (/usr/bin/time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cat > "$work/pattern.mtlx" <<'EOF'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="NG_pattern">
    <texcoord name="uv" type="vector2" />
    <checkerboard name="checks" type="color3">
      <input name="texcoord" type="vector2" nodename="uv" />
      <input name="uvtiling" type="vector2" value="256, 256" />
    </checkerboard>
    <noise2d name="grain" type="color3">
      <input name="texcoord" type="vector2" nodename="uv" />
      <input name="amplitude" type="vector3" value="0.3, 0.3, 0.3" />
      <input name="pivot" type="float" value="0.5" />
    </noise2d>
    <add name="sum" type="color3">
      <input name="in1" type="color3" nodename="checks" />
      <input name="in2" type="color3" nodename="grain" />
    </add>
    <clamp name="pattern" type="color3">
      <input name="in" type="color3" nodename="sum" />
    </clamp>
    <output name="out" type="color3" nodename="pattern" />
  </nodegraph>
</materialx>
EOF
cat > "$work/textured.in" <<'EOF'
<?xml version="1.0"?>
<materialx version="1.39">
  <nodegraph name="NG_textured">
    <tiledimage name="tex" type="color3">
      <input name="file" type="filename" value="texture4k.EXT" />
      <input name="uvtiling" type="vector2" value="3, 3" />
    </tiledimage>
    <output name="out" type="color3" nodename="tex" />
  </nodegraph>
</materialx>
EOF

"$mxbake" "$work/pattern.mtlx" NG_pattern/out -o "$work/texture4k.png" --size 4096x4096 > /dev/null
"$texfile" exr "$work/texture4k.png" "$work/texture4k.exr"
"$texfile" tx "$work/texture4k.png" "$work/texture4k.tx"

peak() {  # prints "<peak KB> <seconds>" of one command
    /usr/bin/time -v "$@" 2> "$work/time.txt" > /dev/null
    awk -F': ' '/Maximum resident set size/ {kb=$2} /Elapsed \(wall clock\)/ {t=$2} END {print kb, t}' "$work/time.txt"
}
read -r plain ptime < <(peak "$mxbake" "$work/pattern.mtlx" NG_pattern/out -o "$work/plain.png" --size "${size}x${size}")
echo "bake ${size}² reading no image:       peak $((plain / 1024)) MB, $ptime"
for ext in png exr tx; do
    case $ext in
        png) what="a 4096² 8-bit PNG";;
        exr) what="a 4096² tiled half EXR";;
        tx) what="a 4096² MIP-mapped .tx";;
    esac
    sed "s/texture4k.EXT/texture4k.$ext/" "$work/textured.in" > "$work/textured.mtlx"
    read -r textured ttime < <(peak "$mxbake" "$work/textured.mtlx" NG_textured/out -o "$work/textured.png" --size "${size}x${size}")
    printf 'bake %s² reading %-24s peak %d MB (the texture: %d MB), %s\n' "$size" "$what:" $((textured / 1024)) \
        $(((textured - plain) / 1024)) "$ttime"
done
