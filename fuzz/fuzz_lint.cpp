// Fuzz target: mxlint's reading path as it stands (loadDocument with the embedded libraries on the search
// path, then nodedef resolution of every node instance against the loaded libraries and the document's
// own definitions). TO EXTEND when mxlint's rules land: run the whole rule set over the loaded document
// here (the lint entry point the tool calls), so that every rule is fuzzed too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include "mxkit/library/default_libraries.h"
#include "mxkit/library/library.h"
#include "mxkit/resolve/loader.h"

namespace fs = std::filesystem;
using namespace mxkit;

namespace {
const LibrarySet& libraries() {
    static LibrarySet set = loadLibraries(LibraryRootOptions{});
    return set;
}
const fs::path& file() {
    static fs::path path = [] {
        std::string pattern = (fs::temp_directory_path() / "mxkit-fuzz-lint.XXXXXX").string();
        if (!mkdtemp(pattern.data())) std::abort();
        static fs::path made = pattern;
        std::atexit([] { std::error_code ec; fs::remove_all(made, ec); });
        return fs::path(pattern) / "input.mtlx";
    }();
    return path;
}
void resolveNodes(const Element& parent, const LibrarySet& own, int depth) {
    if (depth > 4) return;
    for (const Element* child : parent.childElements()) {
        if (child->category == "nodegraph") {
            resolveNodes(*child, own, depth + 1);
            continue;
        }
        if (child->category == "input" || child->category == "output" || child->category == "nodedef")
            continue;
        NodeDefResolution r = own.resolveNodeDef(*child);
        (void)r;
        NodeDefResolution l = libraries().resolveNodeDef(*child, "cpu");
        (void)l;
    }
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    if (libraries().nodeDefs().empty()) std::abort();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    {
        std::ofstream out(file(), std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    SearchPath searchPath;
    if (auto root = embeddedLibraryRoot()) searchPath.addLibraryRoot(*root);
    LoadResult loaded = loadDocument(file(), searchPath);
    if (!loaded.document) return 0;
    LibrarySet own;
    own.addDocument(*loaded.document);
    resolveNodes(loaded.document->root, own, 0);
    return 0;
}
