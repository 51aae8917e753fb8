#!/bin/sh
# Packaging ~300 MB of generated textures: mxflatten --package to a folder and to a .mtlz, then mxlint
# checking each (every file's SHA-256 again). Prints the wall time of each step.
#   bench/package_textures.sh [BUILD_DIR] [COUNT] [MB_EACH]     (default: build 30 10)
set -eu
BUILD=${1:-build}
COUNT=${2:-30}
MB=${3:-10}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$WORK/src/tex"
{
    echo '<?xml version="1.0"?>'
    echo '<materialx version="1.39">'
    i=1
    while [ "$i" -le "$COUNT" ]; do
        # Incompressible bytes under an image name: what packaging does with them does not depend on them.
        head -c "$((MB * 1048576))" /dev/urandom > "$WORK/src/tex/layer$i.png"
        echo "  <image name=\"img$i\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"tex/layer$i.png\" /></image>"
        i=$((i + 1))
    done
    echo '</materialx>'
} > "$WORK/src/big.mtlx"
sync
timed() {
    label=$1
    shift
    start=$(date +%s.%N)
    "$@" > /dev/null
    end=$(date +%s.%N)
    echo "$label: $(echo "$end - $start" | bc) s"
}
echo "$((COUNT * MB)) MB in $COUNT textures"
timed "mxflatten --package folder" "$BUILD/apps/mxflatten" "$WORK/src/big.mtlx" --package "$WORK/pkg"
timed "mxflatten --package .mtlz " "$BUILD/apps/mxflatten" "$WORK/src/big.mtlx" --package "$WORK/pkg.mtlz"
timed "mxlint folder             " "$BUILD/apps/mxlint" -q "$WORK/pkg"
timed "mxlint .mtlz              " "$BUILD/apps/mxlint" -q "$WORK/pkg.mtlz"
timed "sha256sum (coreutils)     " sh -c "cat '$WORK'/src/tex/*.png | sha256sum"
