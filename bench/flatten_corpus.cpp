// Flattens every .mtlx below the given folders (with --flatten-graphs), REPEAT times in one process, and
// prints the time per pass; the libraries are loaded once, outside the timing.
// Usage: mxkit_bench_flatten [--repeat N] [--path DIR] FOLDER...
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/core.h>
#include <vector>

#include "mxkit/flatten/flatten.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    int repeat = 5;
    std::vector<fs::path> files;
    mxkit::SearchPath searchPath;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
            repeat = std::max(1, std::atoi(argv[++i]));
        } else if (!std::strcmp(argv[i], "--path") && i + 1 < argc) {
            searchPath.addPath(argv[++i]);
        } else {
            std::error_code ec;
            for (auto it = fs::recursive_directory_iterator(argv[i], ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
                if (it->path().extension() == ".mtlx") files.push_back(it->path());
        }
    }
    if (files.empty()) {
        fmt::print(stderr, "usage: mxkit_bench_flatten [--repeat N] [--path DIR] FOLDER...\n");
        return 2;
    }
    std::sort(files.begin(), files.end());
    mxkit::LibrarySet libraries = mxkit::loadLibraries(mxkit::LibraryRootOptions{});
    for (const fs::path& root : libraries.roots()) searchPath.addLibraryRoot(root);
    mxkit::FlattenOptions options;
    options.flattenGraphs = true;

    std::vector<double> passes;
    std::size_t flattened = 0, instances = 0;
    for (int r = 0; r < repeat; ++r) {
        flattened = instances = 0;
        auto start = std::chrono::steady_clock::now();
        for (const fs::path& f : files) {
            mxkit::FlattenResult result = mxkit::flattenDocument(f, searchPath, libraries, options);
            flattened += result.document ? 1 : 0;
            instances += result.graphsFlattened;
        }
        passes.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(passes.begin(), passes.end());
    fmt::print("{} documents, {} flattened, {} graph instances replaced per pass\n", files.size(), flattened, instances);
    fmt::print("median {:.1f} ms per pass ({:.2f} ms per document), best {:.1f} ms, {} passes\n", passes[passes.size() / 2],
               passes[passes.size() / 2] / static_cast<double>(files.size()), passes.front(), repeat);
    return 0;
}
