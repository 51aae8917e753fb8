#include "mxkit/diff/version.h"

#include <memory>

#include "mxkit/library/default_libraries.h"

namespace mxkit::diff {
namespace {

// A library folder or a library package archive (.zip, .mtlz) is a root, as for --library; else one file.
void addPath(LibrarySet& set, const std::filesystem::path& path) {
    if (isLibraryRoot(path)) set.addRoot(path);
    else set.addFile(path);
}

Diagnostic noLibrary(std::string message) {
    Diagnostic d;
    d.code = "diff/no-library";
    d.message = std::move(message);
    return d;
}

}  // namespace

SourceLocation LibraryVersion::shown(const SourceLocation& location) const {
    if (!location.file || shownAs.empty()) return location;
    const std::string& file = *location.file;
    const std::string from = readFrom.generic_string();
    if (file.compare(0, from.size(), from) != 0) return location;
    SourceLocation out = location;
    std::string rest = file.substr(from.size());
    if (!shownAs.empty() && shownAs.back() == ':' && !rest.empty() && rest.front() == '/') rest.erase(0, 1);
    out.file = std::make_shared<std::string>(shownAs + rest);
    return out;
}

std::optional<LibraryVersion> loadVersion(const std::filesystem::path& path, std::string label,
                                          const VersionOptions& options, Diagnostics& diagnostics) {
    std::error_code ec;
    if (!isLibraryRoot(path) && !std::filesystem::is_regular_file(path, ec)) {
        diagnostics.push_back(noLibrary("'" + path.string() + "' is neither a .mtlx file, a library folder nor a library archive"));
        return std::nullopt;
    }
    LibraryVersion version;
    version.label = std::move(label);
    version.readFrom = path;
    addPath(version.definitions, path);
    addPath(version.evaluation, path);
    if (options.useDefaultLibraries) {
        std::optional<std::filesystem::path> embedded = options.embeddedRoot ? options.embeddedRoot : embeddedLibraryRoot();
        if (embedded) {
            version.evaluation.addRoot(*embedded);
            version.embedded.addRoot(*embedded);
        }
    }
    bool anyRead = false;
    for (const LibraryFile* f : version.definitions.files()) anyRead = anyRead || f->document != nullptr;
    for (const Diagnostic& d : version.definitions.diagnostics()) diagnostics.push_back(d);
    if (!anyRead) {
        diagnostics.push_back(noLibrary("no MaterialX file could be read from '" + path.string() + "'"));
        return std::nullopt;
    }
    return version;
}

}  // namespace mxkit::diff
