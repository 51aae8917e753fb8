#include "mxkit/flatten/inline_includes.h"

#include "mxkit/library/core_libraries.h"
#include "mxkit/resolve/canonical_path.h"

namespace mxkit {

namespace fs = std::filesystem;

bool isCoreInclude(std::string_view href, const std::optional<fs::path>& resolved, const SearchPath& searchPath) {
    fs::path written{std::string(href)};
    if (written.is_relative() && isCoreLibraryFile(written)) return true;
    if (!resolved) return false;
    fs::path file = canonicalPath(*resolved);
    for (const SearchPathEntry& entry : searchPath.entries()) {
        if (entry.origin != "library") continue;
        fs::path root = canonicalPath(entry.directory);
        fs::path relative = file.lexically_relative(root);
        if (relative.empty() || *relative.begin() == "..") continue;
        if (isCoreLibraryFile(root.filename() / relative)) return true;
    }
    return false;
}

InlineResult inlineIncludes(const fs::path& file, const SearchPath& searchPath, const InlineOptions& options) {
    InlineOptions inlining = options;
    inlining.dropInclude = [&searchPath](std::string_view href,
                                         const std::optional<fs::path>& resolved) -> std::optional<DroppedInclude> {
        if (!isCoreInclude(href, resolved, searchPath)) return std::nullopt;
        return DroppedInclude{"flatten/core-include", "the XInclude of core library file '" + std::string(href) +
                                                          "' is dropped: every MaterialX application loads it"};
    };
    InlineResult result = loadDocument(file, searchPath, inlining);
    // No include is left; the namespace declaration for them goes too.
    if (result.document) result.document->root.removeAttribute("xmlns:" + result.document->xincludePrefix);
    return result;
}

}  // namespace mxkit
