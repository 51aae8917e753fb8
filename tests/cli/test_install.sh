# `cmake --install` gives the tools, libmxkit with headers, a CMake package and share/mxkit/libraries; an
# installed tool finds its libraries there, and a project builds against mxkit::mxkit.
. "$(dirname "$0")/lib.sh"
BUILD_DIR="$(dirname "$BIN")"
prefix="$WORK/prefix"

current="cmake --install"
cmake --install "$BUILD_DIR" --prefix "$prefix" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
for f in bin/mxlint bin/mxflatten bin/mxeval bin/mxbake include/mxkit/io/reader.h include/mxkit/version.h \
         lib/cmake/mxkit/mxkitConfig.cmake lib/libmxkit_oiio.so share/mxkit/libraries; do
  [ -e "$prefix/$f" ] && ok || fail "$f is not installed"
done
ls "$prefix"/lib*/libmxkit.so* >/dev/null 2>&1 && ok || fail "libmxkit.so is not installed"

# The installed tool runs from anywhere and uses the installed libraries, not the source tree.
current="installed mxlint"
(cd "$WORK" && env -u MXKIT_LIBRARIES_DIR "$prefix/bin/mxlint" --print-search-path) >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
expect_out "^$prefix/share/mxkit/libraries	library$"
"$prefix/bin/mxlint" --version >"$WORK/stdout" 2>&1; rc=$?
expect_rc 0

current="find_package(mxkit)"
# MXKIT_CONSUMER_FLAGS: compiler and linker flags the consumer needs to link this build (set for
# sanitized builds by tests/CMakeLists.txt).
cmake -S "$SOURCE/tests/install/consumer" -B "$WORK/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_FLAGS="${MXKIT_CONSUMER_FLAGS:-}" -DCMAKE_EXE_LINKER_FLAGS="${MXKIT_CONSUMER_FLAGS:-}" >"$WORK/stdout" 2>"$WORK/stderr" \
  && cmake --build "$WORK/consumer" >>"$WORK/stdout" 2>>"$WORK/stderr"; rc=$?
expect_rc 0
current="consumer runs"
LD_LIBRARY_PATH="$prefix/lib:$prefix/lib64" "$WORK/consumer/consumer" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
expect_out "consumer linked mxkit [0-9.]+, read version 1.39"
finish
