#pragma once
// What libmxkit exports. The library is compiled with hidden visibility (-fvisibility=hidden
// -fvisibility-inlines-hidden): only the declarations of the public headers marked MXKIT_API are in its
// dynamic symbol table, so that a program linking it sees the documented API (docs/api.md) and nothing of
// the internals, fmt, nlohmann::json or pugixml compiled into it. mxkit's tools and tests compile the same
// code into themselves, where the mark changes nothing. tests/cli/test_exported_symbols.sh checks the list.

#if defined(__GNUC__) || defined(__clang__)
#define MXKIT_API __attribute__((visibility("default")))
#else
#define MXKIT_API
#endif
