# `cmake --install` gives the tools (stripped), libmxkit with its public headers only, a CMake package
# naming the installed libraries, share/mxkit/{libraries,schemas,docs}, the licence, man pages and shell
# completions; an installed tool finds its libraries there, and a project built against mxkit::mxkit with
# find_package finds the same ones, lints and evaluates with them.
. "$(dirname "$0")/lib.sh"
BUILD_DIR="$(dirname "$BIN")"
prefix="$WORK/prefix"

current="cmake --install"
cmake --install "$BUILD_DIR" --prefix "$prefix" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
for f in bin/mxlint bin/mxflatten bin/mxeval bin/mxbake include/mxkit/mxkit.h include/mxkit/version.h \
         lib/cmake/mxkit/mxkitConfig.cmake lib/libmxkit_oiio.so lib/libmxkit_png.so share/mxkit/libraries/stdlib/stdlib_defs.mtlx \
         share/mxkit/libraries/naming_exceptions.txt share/mxkit/schemas/lint-report.schema.json \
         share/mxkit/docs/lint.md share/mxkit/docs/rules share/doc/mxkit/LICENSE \
         share/man/man1/mxlint.1 share/man/man1/mxflatten.1 share/man/man1/mxeval.1 share/man/man1/mxbake.1 share/man/man1/mxdiff.1 \
         share/bash-completion/completions/mxlint share/zsh/site-functions/_mxlint \
         share/fish/vendor_completions.d/mxlint.fish; do
  [ -e "$prefix/$f" ] && ok || fail "$f is not installed"
done
ls "$prefix"/lib*/libmxkit.so* >/dev/null 2>&1 && ok || fail "libmxkit.so is not installed"
current="the kernels' sources stay out of share/"
[ -z "$(find "$prefix/share/mxkit/libraries" -name '*.cpp' -o -name '*.h')" ] && ok || fail "kernel sources installed"

# Stripped: no debug sections, no static symbol table (the dynamic one stays).
for f in "$prefix"/bin/mx* "$prefix"/lib/libmxkit.so.*.* "$prefix"/lib/libmxkit_oiio.so "$prefix"/lib/libmxkit_png.so; do
  current="$(basename "$f") is stripped"
  sections=$(readelf -S -W "$f" 2>&1)
  echo "$sections" | grep -qE '\.debug_|\.symtab' && fail "$(echo "$sections" | grep -oE '\.debug_[a-z]+|\.symtab' | sort -u | tr '\n' ' ')" || ok
done
current="install size"
size=$(du -sk "$prefix" | cut -f1)
# Sanitized builds' binaries are several times larger; the figure is for the normal build.
[ -n "${MXKIT_CONSUMER_FLAGS:-}" ] || [ "$size" -lt 20000 ] && ok || fail "the install takes ${size} KiB"

# Headers: one per capability over the shared libraries.h, the umbrella mxkit.h, and what they include;
# exactly those, each compiling alone against the install; no internals.
current="the installed headers are the public ones"
(cd "$prefix/include" && find mxkit -name '*.h' | sort) >"$WORK/installed"
printf '%s\n' mxkit/bake.h mxkit/diff.h mxkit/eval.h mxkit/export.h mxkit/flatten.h mxkit/libraries.h mxkit/lint.h \
  mxkit/model/diagnostic.h mxkit/model/source_location.h mxkit/mxkit.h mxkit/version.h >"$WORK/expected"
diff "$WORK/expected" "$WORK/installed" >"$WORK/stderr" && ok || fail "installed headers differ: $(tr '\n' ' ' <"$WORK/stderr")"
current="no internals installed"
for internal in lint/rules lint/linter.h eval/compiler.h io/reader.h bake/baker.h bake/prepare.h diff/diff.h api_error.h; do
  [ ! -e "$prefix/include/mxkit/$internal" ] && ok || fail "include/mxkit/$internal is installed"
done
while read -r header; do
  current="$header compiles alone against the install"
  printf '#include "%s"\n#include "%s"\n' "$header" "$header" >"$WORK/header.cpp"
  c++ -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -I "$prefix/include" "$WORK/header.cpp" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
  expect_rc 0
done <"$WORK/installed"

# The installed tool runs from anywhere and uses the installed libraries, not the source tree; found on
# PATH too (argv[0] is then a bare name, which says nothing of where the tool is).
current="installed mxlint"
(cd "$WORK" && env -u MXKIT_LIBRARIES_DIR "$prefix/bin/mxlint" --print-search-path) >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
expect_out "^$prefix/share/mxkit/libraries	library$"
current="installed mxlint run from PATH"
(cd "$WORK" && env -u MXKIT_LIBRARIES -u MXKIT_LIBRARIES_DIR PATH="$prefix/bin:$PATH" mxlint --print-search-path) \
  >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
expect_out "^$prefix/share/mxkit/libraries	library$"
# The tools have mxkit's code compiled in (they call internals libmxkit does not export), and the image
# plugin the few helpers it calls: neither loads libmxkit. The plugin is found beside the tools' folder.
for f in "$prefix"/bin/mx* "$prefix"/lib/libmxkit_oiio.so; do
  current="$(basename "$f") does not need libmxkit"
  readelf -d "$f" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
  expect_rc 0
  expect_no_out "NEEDED.*libmxkit"
done
printf '%s\n' '<?xml version="1.0"?>' '<materialx version="1.39">' \
  '  <constant name="c" type="color3"><input name="value" type="color3" value="0.5, 0.25, 1"/></constant>' \
  '</materialx>' >"$WORK/constant.mtlx"
# A PNG is written by libmxkit_png, an EXR by libmxkit_oiio: both must be found from the installed tool.
for ext in png exr; do
  current="installed mxbake loads the plugin that writes .$ext"
  (cd "$WORK" && env -u MXKIT_LIBRARIES -u MXKIT_LIBRARIES_DIR -u MXKIT_IMAGE_PLUGIN -u MXKIT_PNG_PLUGIN \
     PATH="$prefix/bin:$PATH" mxbake constant.mtlx c -o "$WORK/constant.$ext" --resolution 4) >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
  expect_rc 0
  [ -s "$WORK/constant.$ext" ] && ok || fail "no constant.$ext written"
done
"$prefix/bin/mxlint" --version >"$WORK/stdout" 2>&1; rc=$?
expect_rc 0

# Man pages render and say what --help says; completions load.
current="man page"
if command -v man >/dev/null 2>&1; then
  MANWIDTH=200 man -l "$prefix/share/man/man1/mxlint.1" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
  expect_rc 0
  expect_out "mxlint - Lint MaterialX documents"
  expect_out "--write-baseline FILE"
else
  grep -q '^\.SH OPTIONS' "$prefix/share/man/man1/mxlint.1" && ok || fail "no OPTIONS section"
fi
current="bash completion"
bash -c '. "$1"; COMP_WORDS=(mxlint --form); COMP_CWORD=1; _mxlint; printf "%s\n" "${COMPREPLY[@]}"
         COMP_WORDS=(mxlint --format s); COMP_CWORD=2; _mxlint; printf "%s\n" "${COMPREPLY[@]}"' sh \
  "$prefix/share/bash-completion/completions/mxlint" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
expect_out "^--format$"
expect_out "^sarif$"
[ ! -s "$WORK/stderr" ] && ok || fail "the bash completion printed errors"
for tool in mxflatten mxeval mxbake mxdiff; do
  current="bash completion of $tool"
  bash -c '. "$1"; COMP_WORDS=("$2" --vers); COMP_CWORD=1; "_$2"; printf "%s\n" "${COMPREPLY[@]}"' sh \
    "$prefix/share/bash-completion/completions/$tool" "$tool" >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
  expect_rc 0
  expect_out "^--version$"
done
# No zsh here: its completions are checked for balanced quoting, which bash parses the same way.
for tool in mxlint mxflatten mxeval mxbake mxdiff; do
  current="zsh completion of $tool"
  head -n 1 "$prefix/share/zsh/site-functions/_$tool" | grep -qx "#compdef $tool" && ok || fail "no #compdef line"
  bash -n "$prefix/share/zsh/site-functions/_$tool" 2>"$WORK/stderr" && ok || fail "unbalanced quoting"
done

current="find_package(mxkit)"
# MXKIT_CONSUMER_FLAGS: compiler and linker flags the consumer needs to link this build (set for
# sanitized builds by tests/CMakeLists.txt).
cmake -S "$SOURCE/tests/install/consumer" -B "$WORK/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_FLAGS="${MXKIT_CONSUMER_FLAGS:-}" -DCMAKE_EXE_LINKER_FLAGS="${MXKIT_CONSUMER_FLAGS:-}" >"$WORK/stdout" 2>"$WORK/stderr" \
  && cmake --build "$WORK/consumer" >>"$WORK/stdout" 2>>"$WORK/stderr"; rc=$?
expect_rc 0
current="mxkit_LIBRARIES_DIR"
grep -q "CONSUMER_LIBRARIES_DIR=\\\\\"$prefix/share/mxkit/libraries\\\\\"" "$WORK/consumer/build.ninja" && ok ||
  fail "the package's mxkit_LIBRARIES_DIR is not $prefix/share/mxkit/libraries"
current="consumer runs"
mkdir -p "$WORK/docs"
LD_LIBRARY_PATH="$prefix/lib:$prefix/lib64" env -u MXKIT_LIBRARIES "$WORK/consumer/consumer" "$WORK/docs" \
  >"$WORK/stdout" 2>"$WORK/stderr"; rc=$?
expect_rc 0
expect_out "consumer linked mxkit [0-9.]+, runs [0-9.]+, reads MaterialX 1.39"
expect_out "^libraries: $prefix/share/mxkit/libraries \(package: $prefix/share/mxkit/libraries\)$"
expect_out "bad.mtlx:3:3: error: .*\[spec/unknown-node\]"
expect_out "^good: 0 error\(s\), bad: [1-9][0-9]* error\(s\)$"
expect_out "^m = 0.125$"
finish
