#include "mxkit/mxkit.h"

#include <system_error>

#include "mxkit/bake/baker.h"
#include "mxkit/bake/tile_renderer.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/eval/overrides.h"
#include "mxkit/flatten/flatten.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/library/library.h"
#include "mxkit/lint/linter.h"
#include "mxkit/lint/project.h"
#include "mxkit/model/value.h"
#include "mxkit/resolve/loader.h"
#include "mxkit/semantics/inheritance.h"
#include "mxkit/semantics/resolution.h"
#include "mxkit/version.h"

namespace mxkit {
namespace {

Diagnostic error(std::string code, std::string message, SourceLocation where = {}) {
    return Diagnostic{Severity::Error, std::move(code), std::move(message), std::move(where), {}};
}

// The value in the document's syntax, typed as the output is.
std::string formatComponents(const std::string& type, const std::vector<float>& components) {
    Value v;
    v.typeName = type;
    std::optional<TypeKind> kind = builtinType(type);
    v.kind = kind ? *kind : TypeKind::Float;
    if (v.kind == TypeKind::Integer || v.kind == TypeKind::Boolean) {
        for (float f : components) v.integers.push_back(static_cast<int>(f));
    } else {
        v.floats = components;
    }
    return formatValue(v);
}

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

lint::LintOptions lintOptionsOf(const LintSettings& settings) {
    lint::LintOptions options;
    options.paths = settings.libraries.searchPaths;
    options.libraries = settings.libraries.folders;
    options.useDefaultLibraries = settings.libraries.useDefaultLibraries;
    options.environmentSearchPath = settings.libraries.environmentSearchPath;
    options.select = settings.select;
    options.ignore = settings.ignore;
    options.targets = settings.targets;
    options.useConfig = settings.useConfig;
    options.configFile = settings.configFile;
    options.warningsAsErrors = settings.warningsAsErrors;
    return options;
}

// The libraries missing stop a lint run, as they stop mxlint: every node would be reported unknown.
std::optional<Diagnostic> librariesMissing(const LibrarySettings& settings) {
    if (!settings.useDefaultLibraries) return std::nullopt;
    LibraryRootSearch search = findEmbeddedLibraryRoot();
    if (search.root) return std::nullopt;
    return error("library/no-embedded-root", librariesNotFoundMessage(search));
}

void collect(LintReport& report, lint::FileLint&& lint) {
    if (lint.fatal && !report.fatal) report.fatal = std::move(lint.fatal);
    for (lint::Finding& f : lint.findings) report.findings.push_back({std::move(f.diagnostic), std::move(f.element)});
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
            problems.push_back(error("library/not-a-folder", "library '" + folder.string() + "' is not a folder or an archive"));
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
            diagnostics.push_back(error("api/no-element", "no element '" + std::string(elementPath) + "'", doc.root.location));
            return std::nullopt;
        }
        path.push_back(child);
        rest = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
    }
    if (path.size() < 2) {
        diagnostics.push_back(error("api/no-element", "no element path given (\"n1\", \"graph1/n1\")", doc.root.location));
        return std::nullopt;
    }
    DocumentDefinitions definitions(doc, libraries.set());
    std::string why;
    DocumentDefinitions::Found found = definitions.nodedefFor(*path.back(), why, activeNamespace(path));
    if (!found) {
        diagnostics.push_back(error("api/no-nodedef", "no nodedef for '" + std::string(elementPath) + "'" +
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

// ---- Lint

std::size_t LintReport::errors() const {
    std::size_t n = 0;
    for (const LintFinding& f : findings) n += f.diagnostic.severity == Severity::Error;
    return n;
}

std::size_t LintReport::warnings() const {
    std::size_t n = 0;
    for (const LintFinding& f : findings) n += f.diagnostic.severity == Severity::Warning;
    return n;
}

LintReport lintFiles(const std::vector<std::filesystem::path>& paths, const LintSettings& settings) {
    LintReport report;
    if ((report.fatal = librariesMissing(settings.libraries))) return report;
    lint::Linter linter(lintOptionsOf(settings));
    // The files mxlint would lint for the same paths: one answer (lint/project.h), exclusions included.
    lint::CollectOptions gather;
    gather.root = lint::findProjectRoot(settings.configFile, settings.useConfig).folder;
    if (settings.useConfig) gather.configFor = [&linter](const std::filesystem::path& p) { return linter.configFor(p); };
    std::vector<std::string> inputs;
    for (const std::filesystem::path& p : paths) inputs.push_back(p.string());
    lint::Collected collected = lint::collectFiles(inputs, gather);
    if (collected.error) {
        report.fatal = std::move(collected.error);
        return report;
    }
    for (lint::FileLint& lint : linter.lintFiles(collected.files, settings.threads)) collect(report, std::move(lint));
    for (const std::filesystem::path& package : collected.packages) collect(report, linter.lintPackage(package));
    if (report.fatal) report.findings.clear();
    return report;
}

LintReport lintString(std::string_view text, const std::filesystem::path& file, const LintSettings& settings) {
    LintReport report;
    if ((report.fatal = librariesMissing(settings.libraries))) return report;
    lint::Linter linter(lintOptionsOf(settings));
    collect(report, linter.lintText(file, text));
    if (report.fatal) report.findings.clear();
    return report;
}

// ---- Evaluate

Evaluation evaluate(const std::filesystem::path& file, std::string_view element, const EvalSettings& settings,
                    const Libraries& libraries) {
    Evaluation result;
    std::vector<eval::InputOverride> overrides;
    for (const std::string& text : settings.overrides) {
        std::optional<eval::InputOverride> o = eval::parseInputOverride(text);
        if (!o) {
            result.diagnostics.push_back(error("eval/override", "an override is NODE.INPUT=VALUE, not '" + text + "'"));
            return result;
        }
        overrides.push_back(std::move(*o));
    }
    const SearchPath& searchPath = libraries.searchPath();
    LoadResult loaded = loadDocument(file, searchPath);
    result.diagnostics = std::move(loaded.diagnostics);
    if (!loaded.document || hasErrors(result.diagnostics)) return result;
    Document& doc = *loaded.document;
    eval::LibraryLookup definitions(doc, libraries.set());
    for (const eval::InputOverride& o : overrides) {
        if (std::optional<Diagnostic> problem = eval::applyInputOverride(doc, o, definitions)) {
            result.diagnostics.push_back(std::move(*problem));
            return result;
        }
    }
    eval::CompileOptions options;
    options.searchPath = &searchPath;
    eval::CompileResult compiled = eval::compile(doc, element, settings.output, definitions, options);
    result.diagnostics.insert(result.diagnostics.end(), compiled.diagnostics.begin(), compiled.diagnostics.end());
    if (!compiled.program) return result;

    eval::EvalPoint point;
    point.uv = settings.uv;
    const bake::BakeGeometry surface =
        settings.geometry == EvalSettings::Geometry::BakeQuad ? bake::BakeGeometry::Quad : bake::BakeGeometry::Uv;
    point.position = settings.position ? *settings.position : bake::bakePosition(surface, settings.uv[0], settings.uv[1], 0, 0);
    point.positionPerUv = bake::bakePositionPerUv(surface);
    point.normal = settings.normal;
    point.frame = settings.frame;
    point.time = settings.time;
    point.resolution = settings.resolution;
    point.footprint = settings.footprint;
    std::vector<std::vector<float>> values = eval::evaluateAt(*compiled.program, point);
    const auto& outs = compiled.program->outputs;
    for (std::size_t i = 0; i < outs.size(); ++i)
        result.outputs.push_back({outs[i].name, outs[i].type, values[i], formatComponents(outs[i].type, values[i])});
    result.instructions = compiled.program->instructions.size();
    result.registers = compiled.program->registers.size();
    result.constant = !compiled.program->readsGeometry;
    result.ok = true;
    return result;
}

// ---- Flatten

Flattening flattenFile(const std::filesystem::path& input, const std::filesystem::path& output,
                       const FlattenSettings& settings, const Libraries& libraries) {
    Flattening result;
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

// ---- Bake

Baking bakeFile(const std::filesystem::path& file, const std::filesystem::path& output, const BakeSettings& settings,
                const Libraries& libraries) {
    Baking result;
    bake::BakeOptions options;
    options.element = settings.element;
    options.output = output;
    options.width = settings.width;
    options.height = settings.height;
    options.samples = settings.samples;
    options.threads = settings.threads;
    options.foldConstants = settings.foldConstants;
    options.searchPath = &libraries.searchPath();
    if (!settings.format.empty()) {
        options.format = bake::parseImageFormat(settings.format);
        if (!options.format) {
            result.diagnostics.push_back(error("bake/options", "unknown image format '" + settings.format + "' (png, exr, tif, jpg)"));
            return result;
        }
    }
    std::optional<std::string> problem = bake::checkImageSize(options.width, options.height);
    if (!problem) problem = bake::checkBakeOptions(options);
    if (problem) {
        result.diagnostics.push_back(error("bake/options", *problem));
        return result;
    }
    LoadResult loaded = loadDocument(file, libraries.searchPath());
    result.diagnostics = std::move(loaded.diagnostics);
    if (!loaded.document || hasErrors(result.diagnostics)) return result;
    bake::BakeResult baked = bake::bake(*loaded.document, libraries.set(), options);
    result.diagnostics.insert(result.diagnostics.end(), baked.diagnostics.begin(), baked.diagnostics.end());
    for (const bake::BakedOutput& o : baked.outputs)
        result.outputs.push_back({o.material, o.input, o.type, o.folded, o.value, o.path});
    result.document = baked.document;
    result.ok = baked.status == bake::BakeResult::Status::Ok;
    return result;
}

}  // namespace mxkit
