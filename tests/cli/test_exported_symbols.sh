# libmxkit exports its public API and nothing else (docs/api.md, "Exported symbols"): each function the
# public headers mark MXKIT_API (mxkit/export.h), once; no internal namespace (mxkit::lint, mxkit::eval, ...),
# which the tools and tests have compiled in instead; nothing of fmt, nlohmann::json, pugixml or the
# standard library's templates, which a consumer's own copies would clash with.
. "$(dirname "$0")/lib.sh"
rc=0
: >"$WORK/stdout"
: >"$WORK/stderr"
lib=$(ls "$(dirname "$BIN")"/lib/libmxkit.so.*.* 2>/dev/null | head -n 1)
current="libmxkit is built"
[ -n "$lib" ] && [ -f "$lib" ] || { fail "no libmxkit.so.* beside the tools' build folder"; finish; }

# Defined dynamic symbols, demangled, each once (a constructor's or destructor's complete-object and
# base-object variants demangle alike); undefined ones are imports.
nm -D --defined-only --demangle "$lib" | sed 's/^[0-9a-f]* [A-Za-z] //' | sort -u >"$WORK/symbols"
# The declared API: the name each MXKIT_API declaration of the public headers declares ("lintFiles",
# "~Libraries", "operator=").
find "$SOURCE/lib/mxkit" -name '*.h' ! -name export.h -exec grep -h 'MXKIT_API' {} + |
  sed -E 's/^.*MXKIT_API (.*[^A-Za-z0-9_~])?((~?[A-Za-z_][A-Za-z0-9_]*)|(operator[^(]*))\(.*$/\2/' >"$WORK/declared"
current="the public headers declare an API"
[ "$(wc -l <"$WORK/declared")" -ge 30 ] && ok || fail "only $(wc -l <"$WORK/declared") MXKIT_API declarations"

# Each symbol's qualified name, without its parameters and ABI tags: "mxkit::SourceLocation::str".
sed -E 's/\[abi:[a-z0-9]+\]//g; s/^([^(]*)\(.*$/\1/' "$WORK/symbols" >"$WORK/names"
current="every exported symbol is a declared call of namespace mxkit or of one of its public classes"
grep -vE '^mxkit::([A-Z][A-Za-z0-9]*::)?(~?[A-Za-z_][A-Za-z0-9_]*|operator.*)$' "$WORK/names" >"$WORK/foreign"
[ -s "$WORK/foreign" ] && fail "$(wc -l <"$WORK/foreign") other symbols exported, e.g.: $(head -n 5 "$WORK/foreign" | tr '\n' '|')" || ok
sed -E 's/^.*:://' "$WORK/names" | sort >"$WORK/exported-names"
sort "$WORK/declared" >"$WORK/declared-names"
current="the exported symbols are the declared API, one for one"
diff "$WORK/declared-names" "$WORK/exported-names" >"$WORK/difference" && ok ||
  fail "$(wc -l <"$WORK/symbols") exported, $(wc -l <"$WORK/declared") declared; declared only: $(sed -n 's/^< //p' "$WORK/difference" | tr '\n' ' ' | head -c 300); exported only: $(sed -n 's/^> //p' "$WORK/difference" | tr '\n' ' ' | head -c 300)"
for call in 'mxkit::lintFiles(' 'mxkit::lintString(' 'mxkit::evaluate(' 'mxkit::checkEvalSettings(' 'mxkit::flattenFile(' \
            'mxkit::bakeFile(' 'mxkit::diffLibraries(' 'mxkit::Libraries::Libraries(' 'mxkit::formatDiagnostic('; do
  current="the public call $call is exported"
  grep -qxF "${call%(}" "$WORK/names" && ok || fail "not exported"
done

current="no internals exported"
grep -E '^mxkit::[a-z][a-z0-9_]*::' "$WORK/symbols" >"$WORK/internal"
[ -s "$WORK/internal" ] && fail "$(wc -l <"$WORK/internal") internal symbols, e.g. $(head -n 3 "$WORK/internal" | tr '\n' '|')" || ok
grep -qF 'mxkit::Libraries::set(' "$WORK/symbols" && fail "Libraries::set, which returns an internal type, is exported" || ok
# In the name itself (a template function's name starts with its return type, "mxkit::Attribute*
# std::__do_uninit_copy<...>"), not in its parameters.
for ns in fmt:: nlohmann:: pugi:: std:: tinyobj:: tinygltf::; do
  current="no $ns symbol exported"
  grep -qE "(^|[ <])$ns" "$WORK/names" && fail "$(grep -cE "(^|[ <])$ns" "$WORK/names") exported" || ok
done
finish
