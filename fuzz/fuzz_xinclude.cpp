// Fuzz target: the XInclude / search-path resolver over a small virtual file tree. The input is split at
// each line "----" into up to four files, written to a temporary folder:
//   a.mtlx, b.mtlx, sub/c.mtlx, lib/d.mtlx
// lib/ is on the search path (as a library root), so files can include each other by relative path, by
// search path, through sub/ and .., and themselves. Then loadDocument(a.mtlx).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include "mxkit/resolve/loader.h"

namespace fs = std::filesystem;

namespace {
const fs::path& folder() {
    static fs::path dir = [] {
        std::string pattern = (fs::temp_directory_path() / "mxkit-fuzz-xinclude.XXXXXX").string();
        if (!mkdtemp(pattern.data())) std::abort();
        fs::create_directories(fs::path(pattern) / "sub");
        fs::create_directories(fs::path(pattern) / "lib");
        static fs::path made = pattern;
        std::atexit([] { std::error_code ec; fs::remove_all(made, ec); });
        return fs::path(pattern);
    }();
    return dir;
}
void write(const fs::path& path, std::string_view text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), std::streamsize(text.size()));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const char* const kNames[] = {"a.mtlx", "b.mtlx", "sub/c.mtlx", "lib/d.mtlx"};
    std::string_view text(reinterpret_cast<const char*>(data), size);
    const fs::path& dir = folder();
    for (int i = 0; i < 4; ++i) {
        std::size_t end = text.find("\n----\n");
        std::string_view part = text.substr(0, end);
        write(dir / kNames[i], i < 3 || end == std::string_view::npos ? part : text);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 6);
    }
    mxkit::SearchPath searchPath;
    searchPath.addLibraryRoot(dir / "lib");
    mxkit::LoadResult loaded = mxkit::loadDocument(dir / "a.mtlx", searchPath);
    (void)loaded;
    return 0;
}
