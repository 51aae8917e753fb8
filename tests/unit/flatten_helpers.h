#pragma once
// Shared by the test_flatten_*.cpp tests: temporary folders of small files, the embedded libraries loaded
// once, and flattening a file as mxflatten does.

#include <doctest/doctest.h>

#include "temp_tree.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <array>
#include <vector>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/flatten/flatten.h"
#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"
#include "mxkit/library/library.h"

namespace flattentest {

namespace fs = std::filesystem;

using mxkit_test::TempTree;

inline std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string mtlx(const std::string& body) {
    return "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n" + body +
           "</materialx>\n";
}

// examples/libraries, which holds studiolib.
inline fs::path examplesLibraries() { return fs::path(MXKIT_TEST_DATA).parent_path().parent_path() / "examples/libraries"; }

// The embedded libraries, loaded once for all tests.
inline const mxkit::LibrarySet& embedded() {
    static mxkit::LibrarySet set = mxkit::loadLibraries(mxkit::LibraryRootOptions{});
    return set;
}

// The search path mxflatten builds: --path folders, then the library roots.
inline mxkit::SearchPath searchPath(const std::vector<fs::path>& paths = {}) {
    mxkit::SearchPath s;
    for (const fs::path& p : paths) s.addPath(p);
    for (const fs::path& root : embedded().roots()) s.addLibraryRoot(root);
    return s;
}

inline mxkit::FlattenResult flatten(const fs::path& file, const std::vector<fs::path>& paths = {},
                                    mxkit::FlattenOptions options = {}) {
    return mxkit::flattenDocument(file, searchPath(paths), embedded(), options);
}

inline std::string errorsOf(const mxkit::Diagnostics& diagnostics) {
    std::string out;
    for (const mxkit::Diagnostic& d : diagnostics)
        if (d.severity == mxkit::Severity::Error) out += mxkit::formatDiagnostic(d) + "\n";
    return out;
}

// Flattens `file` and writes it to `out`, failing the test on any error; returns the written text.
inline std::string flattenToFile(const fs::path& file, const fs::path& out, const std::vector<fs::path>& paths = {},
                                 mxkit::FlattenOptions options = {},
                                 mxkit::PathStyle style = mxkit::PathStyle::Relative) {
    mxkit::FlattenResult r = flatten(file, paths, options);
    INFO(errorsOf(r.diagnostics));
    REQUIRE(r.document);
    std::optional<mxkit::Diagnostic> failed = mxkit::writeFlattened(std::move(*r.document), out, style);
    REQUIRE_FALSE(failed);
    return readText(out);
}

// The values of an element of `doc` at one point, evaluated with `libraries`; fails the test when it does not
// compile.
inline std::vector<std::vector<float>> evaluate(const mxkit::Document& doc, const std::string& path,
                                                const mxkit::LibrarySet& libraries, const std::array<float, 2>& uv) {
    mxkit::eval::LibraryLookup lookup(doc, libraries);
    mxkit::eval::CompileResult compiled = mxkit::eval::compile(doc, path, "", lookup);
    std::string why;
    for (const mxkit::Diagnostic& d : compiled.diagnostics) why += mxkit::formatDiagnostic(d) + "\n";
    INFO(path << ": " << why);
    REQUIRE(compiled.program);
    mxkit::eval::EvalPoint point;
    point.uv = uv;
    return mxkit::eval::evaluateAt(*compiled.program, point);
}

}  // namespace flattentest
