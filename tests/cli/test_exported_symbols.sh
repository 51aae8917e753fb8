# libmxkit exports mxkit's own symbols only (cmake/mxkit.map): no fmt, nlohmann::json, pugixml or
# standard-library template code compiled into it, which a consumer's own copies would clash with.
. "$(dirname "$0")/lib.sh"
lib=$(ls "$(dirname "$BIN")"/lib/libmxkit.so.*.* 2>/dev/null | head -n 1)
current="libmxkit is built"
[ -n "$lib" ] && [ -f "$lib" ] || { fail "no libmxkit.so.* beside the tools' build folder"; finish; }

# Defined dynamic symbols, demangled; the version script leaves undefined ones (imports) alone.
nm -D --defined-only --demangle "$lib" | sed 's/^[0-9a-f]* [A-Za-z] //' >"$WORK/symbols"
current="libmxkit exports symbols"
[ "$(wc -l <"$WORK/symbols")" -gt 100 ] && ok || fail "only $(wc -l <"$WORK/symbols") exported symbols"
grep -q '^mxkit::lint::Linter::lintFile' "$WORK/symbols" && ok || fail "mxkit::lint::Linter::lintFile is not exported"
for call in 'mxkit::lintFiles(' 'mxkit::evaluate(' 'mxkit::checkEvalSettings(' 'mxkit::flattenFile(' 'mxkit::bakeFile(' \
            'mxkit::diffLibraries(' 'mxkit::Libraries::Libraries('; do
  grep -qF "$call" "$WORK/symbols" && ok || fail "the public call $call is not exported"
done
grep -q '^typeinfo for mxkit::' "$WORK/symbols" && ok || fail "no typeinfo of mxkit's classes is exported"
grep -q '^vtable for mxkit::' "$WORK/symbols" && ok || fail "no vtable of mxkit's classes is exported"

# Everything else is foreign: whatever names another namespace first (a std:: function of an mxkit type
# included), a global function, a C symbol.
current="no foreign exported symbols"
grep -vE '^((vtable|VTT|typeinfo|typeinfo name|guard variable|(non-virtual|virtual|covariant return) thunk) for |construction vtable for .*-in-|(non-virtual|virtual|covariant return) thunk to )?mxkit::' \
  "$WORK/symbols" >"$WORK/foreign"
[ -s "$WORK/foreign" ] && fail "$(wc -l <"$WORK/foreign") foreign symbols exported, e.g.: $(head -n 5 "$WORK/foreign" | tr '\n' '|')" || ok
for ns in fmt:: nlohmann:: pugi::; do
  grep -q "^$ns" "$WORK/symbols" && fail "a $ns symbol is exported" || ok
done
finish
