// Reads every .mtlx below the given folders, REPEAT times in one process, and prints the time per pass.
// Usage: mxkit_bench_read [--repeat N] [--with-includes] FOLDER...
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/core.h>
#include <vector>

#include "mxkit/io/reader.h"
#include "mxkit/resolve/loader.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    int repeat = 20;
    bool withIncludes = false;
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
            repeat = std::max(1, std::atoi(argv[++i]));
        } else if (!std::strcmp(argv[i], "--with-includes")) {
            withIncludes = true;
        } else {
            std::error_code ec;
            for (auto it = fs::recursive_directory_iterator(argv[i], ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
                if (it->path().extension() == ".mtlx") files.push_back(it->path());
        }
    }
    if (files.empty()) {
        fmt::print(stderr, "usage: mxkit_bench_read [--repeat N] [--with-includes] FOLDER...\n");
        return 2;
    }
    std::sort(files.begin(), files.end());
    std::uintmax_t bytes = 0;
    for (const auto& f : files) bytes += fs::file_size(f);

    mxkit::SearchPath searchPath;
    std::size_t elements = 0, failures = 0;
    std::vector<double> passes;
    for (int r = 0; r < repeat; ++r) {
        auto start = std::chrono::steady_clock::now();
        for (const auto& f : files) {
            if (withIncludes) {
                mxkit::LoadResult loaded = mxkit::loadDocument(f, searchPath);
                failures += !loaded.document;
                if (loaded.document) elements += loaded.document->root.children.size();
            } else {
                mxkit::ReadResult read = mxkit::readDocumentFromFile(f);
                failures += !read.document;
                if (read.document) elements += read.document->root.children.size();
            }
        }
        passes.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(passes.begin(), passes.end());
    double median = passes[passes.size() / 2];
    fmt::print("files: {}  bytes: {}  repeat: {}  failures: {}\n", files.size(), bytes, repeat, failures / repeat);
    fmt::print("mxkit read{}: median {:.2f} ms per pass, best {:.2f} ms ({:.1f} MB/s)\n",
               withIncludes ? " with XIncludes" : "", median, passes.front(), bytes / 1e3 / median);
    return 0;
}
