// mxdiff on the whole official library set against a copy with one input default changed: loading both
// versions, the interface comparison and the evaluation of what the change reaches, timed in one process.
// Usage: mxkit_bench_diff [--repeat N] [LIBRARIES_DIR]   (default: ../shared/corpus/materialx/libraries)
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <sstream>
#include <vector>

#include "mxkit/diff/diff.h"
#include "mxkit/diff/git.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    int repeat = 5;
    fs::path libraries = "../shared/corpus/materialx/libraries";
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else libraries = argv[i];
    }
    fs::path defs = libraries / "stdlib" / "stdlib_defs.mtlx";
    if (!fs::is_regular_file(defs)) {
        fmt::print(stderr, "usage: mxkit_bench_diff [--repeat N] [LIBRARIES_DIR]  ({} not found)\n", defs.string());
        return 2;
    }
    // NEW: a copy whose ND_add_float has another default for in2.
    mxkit::diff::TemporaryFolder copy;
    fs::copy(libraries, copy.path() / "libraries", fs::copy_options::recursive);
    fs::path changed = copy.path() / "libraries" / "stdlib" / "stdlib_defs.mtlx";
    std::stringstream text;
    text << std::ifstream(changed).rdbuf();
    std::string s = text.str();
    std::size_t at = s.find("name=\"ND_add_float\"");
    at = at == std::string::npos ? at : s.find("name=\"in2\"", at);
    at = at == std::string::npos ? at : s.find("value=\"", at);
    if (at == std::string::npos) {
        fmt::print(stderr, "mxkit_bench_diff: ND_add_float/in2 not found in {}\n", defs.string());
        return 2;
    }
    std::size_t end = s.find('"', at + 7);
    s.replace(at, end + 1 - at, "value=\"0.25\"");
    std::ofstream(changed, std::ios::binary) << s;

    std::vector<double> passes;
    std::size_t changes = 0, evaluated = 0, nodedefs = 0;
    for (int r = 0; r < repeat; ++r) {
        auto start = std::chrono::steady_clock::now();
        mxkit::Diagnostics problems;
        mxkit::diff::VersionOptions options;
        auto oldVersion = mxkit::diff::loadVersion(libraries, "old", options, problems);
        auto newVersion = mxkit::diff::loadVersion(copy.path() / "libraries", "new", options, problems);
        if (!oldVersion || !newVersion) return 2;
        mxkit::diff::DiffResult result = mxkit::diff::compareLibraries(*oldVersion, *newVersion);
        passes.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        changes = result.changes.size();
        evaluated = result.evaluated;
        nodedefs = newVersion->definitions.nodeDefs().size();
    }
    fmt::print("{} nodedefs, {} change(s), {} nodedef(s) evaluated per pass\n", nodedefs, changes, evaluated);
    fmt::print("first pass {:.1f} ms (files read), median {:.1f} ms, best {:.1f} ms, {} passes\n", passes.front(),
               [&] { auto p = passes; std::sort(p.begin(), p.end()); return p[p.size() / 2]; }(),
               *std::min_element(passes.begin(), passes.end()), repeat);
    return 0;
}
