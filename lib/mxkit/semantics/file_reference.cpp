#include "mxkit/semantics/file_reference.h"

#include <system_error>

#include "mxkit/resolve/canonical_path.h"
#include "mxkit/semantics/inheritance.h"

namespace mxkit {

namespace fs = std::filesystem;

namespace {

FileReference::Kind kindOf(const std::string& resolved, const std::vector<std::string>& unresolved) {
    using Kind = FileReference::Kind;
    if (resolved.empty()) return Kind::Empty;
    if (isUriReference(resolved)) return Kind::Uri;
    if (!unresolved.empty() || hasHostToken(resolved)) return Kind::Open;
    if (!hasGeometryToken(resolved)) return Kind::File;
    // <UDIM> and <UVTILE> are known tokens; any other geometry token (<geomname>...) varies per object.
    SubstitutionContext tile;
    tile.udim = 1001;
    tile.uvTile = std::make_pair(1, 1);
    return hasGeometryToken(substituteFilename(resolved, tile).text) ? Kind::Open : Kind::Tiles;
}

void locate(FileReference& r, const SearchPath& searchPath) {
    if (!r.local()) return;
    fs::path reference{r.resolved};
    fs::path directory = fs::path(r.documentFile).parent_path();
    // A document read from no file has no folder of its own to look beside.
    const fs::path* beside = r.documentFile.empty() ? nullptr : &directory;
    if (r.kind == FileReference::Kind::File) {
        // A name found in a folder is spelled lexically normal already (SearchPath::find): only a relative
        // folder, or a name absolute as written, is made so here. (Lint asks this of every implementation.)
        if (std::optional<fs::path> found = searchPath.find(reference, beside))
            r.located = found->is_absolute() && !reference.is_absolute() ? std::move(*found) : absoluteNormal(*found);
    } else {
        for (const fs::path& candidate : searchPath.candidates(reference, beside)) {
            fs::path pattern = absoluteNormal(candidate);
            std::vector<FileTile> tiles = existingTiles(pattern.string());
            if (tiles.empty()) continue;
            r.located = std::move(pattern);
            r.tiles = std::move(tiles);
            break;
        }
    }
    if (!r.found()) r.expected = absoluteNormal(reference.is_absolute() ? reference : directory / reference);
}

}  // namespace

SubstitutionResult resolveFilenameValue(const ElementPath& path,
                                        const std::map<std::string, std::string>& interfaceTokens) {
    if (path.empty()) return {};
    const Element& input = *path.back();
    std::string value(input.attribute("value"));
    if (input.type() != "filename") return {value, {}};

    SubstitutionContext context;
    context.tokens = visibleTokens(path, interfaceTokens);
    // Only the interface tokens are known here; geometry and host tokens stay for a later stage, so they
    // are not "unresolved" in this result's sense.
    SubstitutionResult substituted = substituteFilename(std::string(activeFilePrefix(path)) + value, context);
    SubstitutionResult result{std::move(substituted.text), {}};
    for (std::string& token : substituted.unresolved)
        if (token.front() == '[') result.unresolved.push_back(std::move(token));
    return result;
}

FileReference resolveFileReference(const ElementPath& path, const SearchPath& searchPath,
                                   const std::map<std::string, std::string>& interfaceTokens,
                                   const std::string& documentFile) {
    FileReference r;
    if (path.empty()) return r;
    const Element& holder = *path.back();
    r.value = std::string(holder.attribute("value"));
    r.colorspace = std::string(activeColorSpace(path));
    r.documentFile = holder.location.path().empty() ? documentFile : holder.location.path();
    SubstitutionResult resolved = resolveFilenameValue(path, interfaceTokens);
    r.resolved = std::move(resolved.text);
    r.unresolved = std::move(resolved.unresolved);
    // A URI stays one under a fileprefix: the prefix is a folder, and a remote name has none.
    r.kind = isUriReference(r.value) ? FileReference::Kind::Uri : kindOf(r.resolved, r.unresolved);
    locate(r, searchPath);
    return r;
}

FileReference locateReference(std::string name, const std::string& documentFile, const SearchPath& searchPath) {
    FileReference r;
    r.value = name;
    r.resolved = std::move(name);
    r.documentFile = documentFile;
    r.kind = kindOf(r.resolved, r.unresolved);
    locate(r, searchPath);
    return r;
}

FileReference resolveImplementationFile(const Element& implementation, const SearchPath& searchPath,
                                        const std::string& documentFile) {
    std::string holder = implementation.location.path().empty() ? documentFile : implementation.location.path();
    return locateReference(std::string(implementation.attribute("file")), holder, searchPath);
}

}  // namespace mxkit
