#pragma once
// mxkit's public C++ API: the few calls a pipeline makes — load the libraries, read, lint, look up a
// nodedef, evaluate, flatten, bake — each a thin call into the module that does the work (docs/api.md).
//
// Everything here is a value: results carry their diagnostics (file:line:col, severity, message, code)
// instead of throwing, as the rest of mxkit does. Besides this header a consumer needs only
// mxkit/model/diagnostic.h and mxkit/model/source_location.h (included here) and mxkit/version.h.

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/diagnostic.h"

namespace mxkit {

class LibrarySet;
class SearchPath;

// "0.1.0": the version of libmxkit the program runs with (not the one it was compiled against).
std::string version();
// "1.39": the MaterialX version mxkit reads and writes.
std::string materialxVersion();

// The folder of the embedded standard libraries (stdlib, pbrlib, bxdf, ...) this process uses: an override
// (setLibrariesFolder, else MXKIT_LIBRARIES), else share/mxkit/libraries beside libmxkit, else the source
// tree's libraries/ for a libmxkit in a build tree. Nothing when none is there.
std::optional<std::filesystem::path> librariesFolder();
// Uses `folder` as the embedded libraries' folder from now on (nothing: back to the search). Call it before
// loading Libraries.
void setLibrariesFolder(std::optional<std::filesystem::path> folder);

// What to load: the embedded libraries unless `useDefaultLibraries` is false, then each of `folders` (a
// studio's library roots, mxlint's --library), with `searchPaths` (--path) and MATERIALX_SEARCH_PATH for
// the files documents refer to.
struct LibrarySettings {
    bool useDefaultLibraries = true;
    std::vector<std::filesystem::path> folders;
    std::vector<std::filesystem::path> searchPaths;
    bool environmentSearchPath = true;
};

// Loaded node libraries and the search path that goes with them; what every call below reads documents
// against. Loading never throws: problems (the embedded libraries missing, a folder that is not one, a bad
// library file) are in diagnostics().
class Libraries {
public:
    explicit Libraries(const LibrarySettings& settings = {});
    // Only the library folder `folder`, without the embedded ones.
    static Libraries fromFolder(const std::filesystem::path& folder);
    ~Libraries();
    Libraries(Libraries&&) noexcept;
    Libraries& operator=(Libraries&&) noexcept;

    const Diagnostics& diagnostics() const;
    // True when nothing at error level happened while loading.
    bool ok() const;
    // The library roots loaded, in order.
    std::vector<std::filesystem::path> roots() const;
    const LibrarySettings& settings() const;

    // The internal objects, for code built with mxkit's own headers (the tools).
    const LibrarySet& set() const;
    const SearchPath& searchPath() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A nodedef as the libraries define it: its own ports and those it inherits.
struct Port {
    std::string name;
    std::string type;
    std::string value;  // the default, as written; empty when none
};
struct NodeDefInfo {
    std::string name;      // "ND_image_color3"
    std::string node;      // the category it defines, "image"
    std::string type;      // the output type, or "multioutput"
    std::string version;   // empty when unversioned
    std::vector<Port> inputs;
    std::vector<Port> outputs;
    SourceLocation location;
};
// The nodedef named `name`, or nothing.
std::optional<NodeDefInfo> findNodeDef(const Libraries& libraries, std::string_view name);
// The nodedef the node at `elementPath` ("n1", "graph1/n1") of `file` resolves to, as every mxkit tool
// resolves it; nothing with the reason in `diagnostics` when it resolves to none.
std::optional<NodeDefInfo> resolveNodeDef(const std::filesystem::path& file, std::string_view elementPath,
                                          const Libraries& libraries, Diagnostics& diagnostics);

// A document read with its XIncludes expanded: what is in it at the top level, and every problem reading
// it (XML syntax, includes, version upgrade notes).
struct TopLevelElement {
    std::string category;  // "nodedef", "nodegraph", "surfacematerial", ...
    std::string name;
    std::string type;      // empty when it has none
    SourceLocation location;
};
struct DocumentInfo {
    bool ok = false;  // read, with no error
    Diagnostics diagnostics;
    std::string version;                        // the MaterialX version the file declares
    std::vector<TopLevelElement> elements;
    std::vector<std::filesystem::path> files;  // every file read, the top one first
};
DocumentInfo readDocument(const std::filesystem::path& file, const Libraries& libraries);

// Linting, as mxlint does it (docs/lint.md): with the configuration found beside each file, unless
// `useConfig` is false or `configFile` names one.
struct LintSettings {
    LibrarySettings libraries;
    std::optional<std::vector<std::string>> select;  // rule ids or families; none: the configuration's
    std::vector<std::string> ignore;
    std::vector<std::string> targets;
    bool useConfig = true;
    std::optional<std::filesystem::path> configFile;
    bool warningsAsErrors = false;
    unsigned threads = 0;  // 0: one per core
};
struct LintFinding {
    Diagnostic diagnostic;  // code is the rule id ("naming/nodedef")
    std::string element;    // "ND_foo", "NG_bar/node1"; empty when about the file as a whole
};
struct LintReport {
    std::vector<LintFinding> findings;  // sorted by file, line, column, rule
    // Linting could not run (a bad configuration, the libraries missing): the reason; findings are empty.
    std::optional<Diagnostic> fatal;
    std::size_t errors() const;
    std::size_t warnings() const;
};
// `paths` are files and folders, collected as mxlint collects them (docs/lint.md, "Paths, the project root and
// what is linted": hidden, git-ignored and excluded entries skipped); package folders get their package check.
LintReport lintFiles(const std::vector<std::filesystem::path>& paths, const LintSettings& settings = {});
// Lints `text` as if it were the contents of `file` (which need not exist): relative references and the
// configuration are looked up from the file's folder.
LintReport lintString(std::string_view text, const std::filesystem::path& file, const LintSettings& settings = {});

// One point to evaluate at, and what to evaluate (docs/mxeval.md): `element` names a node ("n1",
// "graph1/n1"), a nodegraph output ("graph1/out") or a top-level output; `output` one output of a
// multi-output node.
struct EvalSettings {
    std::string output;
    std::array<float, 2> uv{0.5f, 0.5f};
    std::optional<std::array<float, 3>> position;  // default: on `geometry` at uv
    // The surface the point lies on: the plane (u, v, 0), or mxbake's default quad (2u - 1, 2v - 1, 0), whose
    // position also moves twice as far per texel for derivative nodes (docs/mxbake.md, "Sampling").
    enum class Geometry { Plane, BakeQuad } geometry = Geometry::Plane;
    std::array<float, 3> normal{0.0f, 0.0f, 1.0f};
    float frame = 1.0f;
    float time = 0.0f;
    std::array<int, 2> resolution{1024, 1024};  // the bake the point is a texel of (derivatives, blur)
    bool footprint = false;  // texture lookups filter over that texel, as the bake's do (else: at the point)
    std::vector<std::string> overrides;         // "NODE.INPUT=VALUE", as mxeval --set
};
struct OutputValue {
    std::string name;
    std::string type;
    std::vector<float> components;  // booleans and integers as 0/1 and whole numbers
    std::string text;               // in the document's value syntax ("0.5, 0.25, 1")
};
struct Evaluation {
    bool ok = false;
    Diagnostics diagnostics;
    std::vector<OutputValue> outputs;
    std::size_t instructions = 0, registers = 0;  // the size of the compiled program
    bool constant = false;                        // the program reads no geometry
};
Evaluation evaluate(const std::filesystem::path& file, std::string_view element, const EvalSettings& settings,
                    const Libraries& libraries);

// Flattening, as mxflatten does it (docs/mxflatten.md): XIncludes inlined, filenames rebased, unused
// definitions dropped, custom nodegraph instances replaced by their graphs with `flattenGraphs`.
struct FlattenSettings {
    bool keepUnused = false;
    bool flattenGraphs = false;
    bool absolutePaths = false;  // filenames absolute rather than relative to the output's folder
};
struct Flattening {
    bool ok = false;
    Diagnostics diagnostics;
    std::vector<std::filesystem::path> files;  // every file read
    std::size_t graphsFlattened = 0, definitionsDropped = 0;
};
Flattening flattenFile(const std::filesystem::path& input, const std::filesystem::path& output,
                       const FlattenSettings& settings, const Libraries& libraries);

// Baking, as mxbake does it (docs/mxbake.md): `element` empty bakes every material of the document to
// images in the folder `output` with a baked document beside them; a node or "graph/out" bakes one image
// to the file `output`. Nothing is written unless everything succeeds.
struct BakeSettings {
    std::string element;
    int width = 1024, height = 1024;
    std::string format;  // "png", "exr", "tif", "jpg"; empty: from the output's extension, else png
    int samples = 1;
    int threads = 0;  // 0: every core
    bool foldConstants = true;
};
struct BakedImage {
    std::string material;
    std::string input;  // the shader input; empty for a single bake
    std::string type;
    bool folded = false;  // folded to the constant `value` instead of an image
    std::string value;
    std::filesystem::path path;
};
struct Baking {
    bool ok = false;
    Diagnostics diagnostics;
    std::vector<BakedImage> outputs;
    std::optional<std::filesystem::path> document;  // the baked document, for material bakes
};
Baking bakeFile(const std::filesystem::path& file, const std::filesystem::path& output, const BakeSettings& settings,
                const Libraries& libraries);

}  // namespace mxkit
