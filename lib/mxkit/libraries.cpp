#include "mxkit/libraries.h"

#include "mxkit/api_error.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/library/library.h"
#include "mxkit/resolve/loader.h"
#include "mxkit/semantics/inheritance.h"
#include "mxkit/semantics/resolution.h"
#include "mxkit/version.h"

namespace mxkit {
namespace {

std::vector<Port> portsOf(const std::vector<PortDef>& defs) {
    std::vector<Port> ports;
    for (const PortDef& p : defs)
        ports.push_back({p.name, p.type, p.element ? std::string(p.element->attribute("value")) : std::string()});
    return ports;
}

NodeDefInfo infoOf(const NodeDef& nodedef, std::vector<PortDef> inputs) {
    NodeDefInfo info{nodedef.name, nodedef.node, nodedef.type, nodedef.version, portsOf(inputs),
                     portsOf(nodedef.outputs), {}};
    if (nodedef.element) info.location = nodedef.element->location;
    return info;
}

}  // namespace

std::string version() { return MXKIT_VERSION; }
std::string materialxVersion() { return kMaterialXVersion; }

std::optional<std::filesystem::path> librariesFolder() { return embeddedLibraryRoot(); }
void setLibrariesFolder(std::optional<std::filesystem::path> folder) { setEmbeddedLibraryRoot(std::move(folder)); }

// ---- Libraries

struct Libraries::Impl {
    LibrarySettings settings;
    SearchPath searchPath;
    LibrarySet set;
    Diagnostics diagnostics;
};

Libraries::Libraries(const LibrarySettings& settings) {
    SearchPath searchPath;
    for (const std::filesystem::path& p : settings.searchPaths) searchPath.addPath(p);
    if (settings.environmentSearchPath) searchPath.addEnvironmentFromProcess();
    LibraryRootOptions rootOptions;
    rootOptions.useDefaultLibraries = settings.useDefaultLibraries;
    Diagnostics problems;
    for (const std::filesystem::path& folder : settings.folders) {
        if (isLibraryRoot(folder))  // a folder, or a library package archive (.zip, .mtlz)
            rootOptions.extraRoots.push_back(folder);
        else
            problems.push_back(apiError("library/not-a-folder", "library '" + folder.string() + "' is not a folder or an archive"));
    }
    for (const std::filesystem::path& root : libraryRoots(rootOptions)) searchPath.addLibraryRoot(root);
    LibraryOptions libraryOptions;
    libraryOptions.searchPath = searchPath;
    LibrarySet set = loadLibraries(rootOptions, libraryOptions);
    problems.insert(problems.end(), set.diagnostics().begin(), set.diagnostics().end());
    impl_ = std::make_unique<Impl>(Impl{settings, std::move(searchPath), std::move(set), std::move(problems)});
}

Libraries Libraries::fromFolder(const std::filesystem::path& folder) {
    LibrarySettings settings;
    settings.useDefaultLibraries = false;
    settings.folders = {folder};
    return Libraries(settings);
}

Libraries::~Libraries() = default;
Libraries::Libraries(Libraries&&) noexcept = default;
Libraries& Libraries::operator=(Libraries&&) noexcept = default;

const Diagnostics& Libraries::diagnostics() const { return impl_->diagnostics; }
bool Libraries::ok() const { return !hasErrors(impl_->diagnostics); }
std::vector<std::filesystem::path> Libraries::roots() const { return impl_->set.roots(); }
const LibrarySettings& Libraries::settings() const { return impl_->settings; }
const LibrarySet& Libraries::set() const { return impl_->set; }
const SearchPath& Libraries::searchPath() const { return impl_->searchPath; }

// ---- Nodedefs and documents

std::optional<NodeDefInfo> findNodeDef(const Libraries& libraries, std::string_view name) {
    const LibrarySet& set = libraries.set();
    const NodeDef* nodedef = set.nodeDef(name);
    if (!nodedef) return std::nullopt;
    return infoOf(*nodedef, set.allInputs(*nodedef));
}

std::optional<NodeDefInfo> resolveNodeDef(const std::filesystem::path& file, std::string_view elementPath,
                                          const Libraries& libraries, Diagnostics& diagnostics) {
    LoadResult loaded = loadDocument(file, libraries.searchPath());
    diagnostics.insert(diagnostics.end(), loaded.diagnostics.begin(), loaded.diagnostics.end());
    if (!loaded.document || hasErrors(loaded.diagnostics)) return std::nullopt;
    const Document& doc = *loaded.document;
    // The chain from the root down: what the node inherits (its namespace) depends on it.
    ElementPath path{&doc.root};
    for (std::string_view rest = elementPath; !rest.empty();) {
        std::size_t slash = rest.find('/');
        const Element* child = path.back()->findChild(rest.substr(0, slash));
        if (!child) {
            diagnostics.push_back(apiError("api/no-element", "no element '" + std::string(elementPath) + "'", doc.root.location));
            return std::nullopt;
        }
        path.push_back(child);
        rest = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
    }
    if (path.size() < 2) {
        diagnostics.push_back(apiError("api/no-element", "no element path given (\"n1\", \"graph1/n1\")", doc.root.location));
        return std::nullopt;
    }
    DocumentDefinitions definitions(doc, libraries.set());
    std::string why;
    DocumentDefinitions::Found found = definitions.nodedefFor(*path.back(), why, activeNamespace(path));
    if (!found) {
        diagnostics.push_back(apiError("api/no-nodedef", "no nodedef for '" + std::string(elementPath) + "'" +
                                                          (why.empty() ? "" : ": " + why),
                                    path.back()->location));
        return std::nullopt;
    }
    return infoOf(*found.nodedef, definitions.allInputs(*found.nodedef));
}

DocumentInfo readDocument(const std::filesystem::path& file, const Libraries& libraries) {
    DocumentInfo info;
    LoadResult loaded = loadDocument(file, libraries.searchPath());
    info.diagnostics = std::move(loaded.diagnostics);
    info.files = std::move(loaded.files);
    if (!loaded.document) return info;
    info.version = std::string(loaded.document->version());
    for (const Element* e : loaded.document->root.childElements())
        info.elements.push_back({e->category, std::string(e->name()), std::string(e->type()), e->location});
    info.ok = !hasErrors(info.diagnostics);
    return info;
}

}  // namespace mxkit
