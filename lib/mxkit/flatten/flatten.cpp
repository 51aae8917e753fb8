#include "mxkit/flatten/flatten.h"

#include "mxkit/flatten/unused_definitions.h"
#include "mxkit/io/writer.h"

namespace mxkit {

namespace fs = std::filesystem;

FlattenResult flattenDocument(const fs::path& input, const SearchPath& searchPath, const LibrarySet& libraries,
                              const FlattenOptions& options) {
    FlattenResult result;
    InlineResult inlined = inlineIncludes(input, searchPath, options.inlining);
    result.diagnostics = std::move(inlined.diagnostics);
    result.files = std::move(inlined.files);
    if (!inlined.document || hasErrors(result.diagnostics)) return result;
    Document document = std::move(*inlined.document);

    rebaseFilenames(document, searchPath, result.diagnostics);
    if (options.flattenGraphs) {
        result.graphsFlattened = flattenGraphs(document, libraries, searchPath, result.diagnostics, options.graphs);
        if (hasErrors(result.diagnostics)) return result;
    }
    if (!options.keepUnused) result.definitionsDropped = dropUnusedDefinitions(document, libraries);
    result.document = std::move(document);
    return result;
}

std::optional<std::string> checkOutputFolder(const fs::path& output) {
    std::error_code ec;
    fs::path target = fs::absolute(output, ec).lexically_normal();
    if (!target.has_filename()) target = target.parent_path();  // "out/" names the folder out
    if (fs::is_directory(target.parent_path(), ec)) return std::nullopt;
    return "the folder of '" + output.string() + "' does not exist";
}

std::optional<Diagnostic> writeFlattened(Document document, const fs::path& output, PathStyle paths) {
    std::error_code ec;
    fs::path folder = fs::absolute(output, ec).parent_path();
    writeFilenames(document, paths, folder);
    return writeDocumentToFile(document, output);
}

}  // namespace mxkit
