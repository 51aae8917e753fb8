# The C++ API example (examples/api) built against the build tree, as a studio's own program would link
# libmxkit: run from a folder of its own, it finds the standard libraries from libmxkit's location, lints
# and evaluates; and every tool says "libraries not found" (exit 2) instead of node errors when they are not.
. "$(dirname "$0")/lib.sh"
BUILD_DIR="$(dirname "$BIN")"
LIBDIR="$BUILD_DIR/lib"
DOC="$SOURCE/tests/data/eval/graph.mtlx"

current="compile examples/api"
${CXX:-c++} -std=c++17 ${MXKIT_CONSUMER_FLAGS:-} -I"$SOURCE/lib" "$SOURCE/examples/api/lint_and_eval.cpp" \
  -L"$LIBDIR" -lmxkit -Wl,-rpath,"$LIBDIR" -o "$WORK/lint_and_eval" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0

current="the example evaluates with the embedded libraries"
(cd "$WORK" && env -u MXKIT_LIBRARIES -u MXKIT_LIBRARIES_DIR ./lint_and_eval "$DOC" g/out 0.25 0.75) >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
expect_out "^g/out out = 0.5, 0.75, 0.25$"
expect_out "^lint: [0-9]+ errors"
# The unknown node of the fixture is the only unknown node: the standard ones all resolve.
[ "$(grep -c 'spec/unknown-node' "$WORK/stdout")" -eq 1 ] && ok || fail "expected exactly one spec/unknown-node"

# The same program built with CMake against the installed package: the installed libmxkit finds
# <prefix>/share/mxkit/libraries.
current="examples/api against the installed package"
prefix="$WORK/prefix"
cmake --install "$BUILD_DIR" --prefix "$prefix" >"$WORK/stdout" 2>"$WORK/stderr" \
  && cmake -S "$SOURCE/examples/api" -B "$WORK/example" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
       -DCMAKE_CXX_FLAGS="${MXKIT_CONSUMER_FLAGS:-}" -DCMAKE_EXE_LINKER_FLAGS="${MXKIT_CONSUMER_FLAGS:-}" >>"$WORK/stdout" 2>>"$WORK/stderr" \
  && cmake --build "$WORK/example" >>"$WORK/stdout" 2>>"$WORK/stderr"; rc=$?
expect_rc 0
current="the installed example evaluates with the installed libraries"
(cd "$WORK" && env -u MXKIT_LIBRARIES -u MXKIT_LIBRARIES_DIR LD_LIBRARY_PATH="$prefix/lib:$prefix/lib64" \
   "$WORK/example/lint_and_eval" "$DOC" g/out 0.25 0.75) >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
expect_out "^g/out out = 0.5, 0.75, 0.25$"
[ "$(grep -c 'spec/unknown-node' "$WORK/stdout")" -eq 1 ] && ok || fail "expected exactly one spec/unknown-node"
# Moved away from the libraries, it says where it looked.
current="the installed example without its share folder"
mv "$prefix/share/mxkit/libraries" "$prefix/share/mxkit/moved"
(cd "$WORK" && env -u MXKIT_LIBRARIES -u MXKIT_LIBRARIES_DIR LD_LIBRARY_PATH="$prefix/lib:$prefix/lib64" \
   "$WORK/example/lint_and_eval" "$DOC" top) >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 2
expect_err "libraries not found: $prefix/share/mxkit/libraries \(beside libmxkit\)"

current="the example without libraries"
(cd "$WORK" && MXKIT_LIBRARIES="$WORK/nowhere" ./lint_and_eval "$DOC" top) >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 2
expect_err "libraries not found: $WORK/nowhere \(MXKIT_LIBRARIES\)"

for tool in mxlint mxeval mxflatten mxbake; do
  case $tool in
    mxlint) args=("$DOC") ;;
    mxeval) args=("$DOC" top) ;;
    mxflatten) args=("$DOC" -o "$WORK/flat.mtlx") ;;
    mxbake) args=("$DOC" top -o "$WORK/top.png") ;;
  esac
  current="$tool without libraries"
  MXKIT_LIBRARIES="$WORK/nowhere" "$BIN/$tool" "${args[@]}" </dev/null >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
  expect_rc 2
  expect_err "^$tool: error: libraries not found: $WORK/nowhere \(MXKIT_LIBRARIES\)"
  grep -q "unknown-node\|no nodedef" "$WORK/stderr" "$WORK/stdout" && fail "node errors reported" || ok
  [ ! -e "$WORK/flat.mtlx" ] && [ ! -e "$WORK/top.png" ] && ok || fail "wrote output"
done

current="--no-default-libraries needs no embedded libraries"
MXKIT_LIBRARIES="$WORK/nowhere" "$BIN/mxeval" --no-default-libraries --library "$SOURCE/libraries" "$DOC" top \
  </dev/null >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
expect_out "^3.5$"
finish
