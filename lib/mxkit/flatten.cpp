#include "mxkit/flatten.h"

#include "mxkit/api_error.h"
#include "mxkit/flatten/flatten.h"

namespace mxkit {

// ---- Flatten

Flattening flattenFile(const std::filesystem::path& input, const std::filesystem::path& output,
                       const FlattenSettings& settings, const Libraries& libraries) {
    Flattening result;
    if (std::optional<std::string> problem = checkOutputFolder(output)) {
        result.diagnostics.push_back(apiError("flatten/output", *problem));
        return result;
    }
    FlattenOptions options;
    options.keepUnused = settings.keepUnused;
    options.flattenGraphs = settings.flattenGraphs;
    FlattenResult flattened = flattenDocument(input, libraries.searchPath(), libraries.set(), options);
    result.diagnostics = std::move(flattened.diagnostics);
    result.files = std::move(flattened.files);
    result.graphsFlattened = flattened.graphsFlattened;
    result.definitionsDropped = flattened.definitionsDropped;
    if (!flattened.document) return result;
    if (std::optional<Diagnostic> failed = writeFlattened(std::move(*flattened.document), output,
                                                          settings.absolutePaths ? PathStyle::Absolute : PathStyle::Relative)) {
        result.diagnostics.push_back(std::move(*failed));
        return result;
    }
    result.ok = true;
    return result;
}

}  // namespace mxkit
