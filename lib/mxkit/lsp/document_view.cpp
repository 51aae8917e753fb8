#include "mxkit/lsp/document_view.h"

#include "mxkit/io/reader.h"
#include "mxkit/model/categories.h"
#include "mxkit/resolve/loader.h"
#include "mxkit/semantics/connections.h"
#include "mxkit/semantics/inheritance.h"

namespace mxkit::lsp {
namespace {

bool covers(const Span& span, std::size_t offset) { return offset >= span.from && offset <= span.to; }

}  // namespace

DocumentView::DocumentView(std::string_view text, const std::string& path, const LibrarySet& libraries,
                           const SearchPath& searchPath)
    : path_(path), searchPath_(&searchPath) {
    ReadResult read = readDocumentFromString(text, path);
    if (!read.document) return;
    raw_ = *read.document;
    LoadResult loaded = expandIncludes(std::move(*read.document), searchPath);
    if (!loaded.document) return;
    expanded_ = std::move(loaded.document);
    definitions_ = std::make_unique<lint::Definitions>(libraries, &*expanded_);
}

Target DocumentView::targetAt(const TextLines& lines, std::size_t offset) const {
    Target found;
    if (!raw_) return found;
    std::string_view text = lines.text();
    lint::forEachElement(raw_->root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        if (found.kind != Target::Kind::None || !e.location.known()) return;
        auto take = [&](Target::Kind kind, std::string value, Span span) {
            found.kind = kind;
            found.path = {&raw_->root};
            found.path.insert(found.path.end(), ancestry.begin(), ancestry.end());
            found.path.push_back(&e);
            found.value = std::move(value);
            found.span = span;
        };
        const Element& parent = ancestry.empty() ? raw_->root : *ancestry.back();
        if (isNodeElement(e) && isGraphElement(parent)) {
            std::size_t tag = lines.offsetOfLocation(e.location.line, e.location.column);
            Span name{tag + 1, tag + 1 + e.category.size()};
            if (tag < text.size() && text[tag] == '<' && covers(name, offset))
                return take(Target::Kind::NodeCategory, e.category, name);
        }
        bool include = isIncludeElement(e, raw_->xincludePrefix);
        for (const Attribute& a : e.attributes) {
            Target::Kind kind = Target::Kind::None;
            if (a.name == "nodedef") kind = Target::Kind::NodeDef;
            else if (a.name == "nodegraph") kind = Target::Kind::NodeGraph;
            else if (a.name == "interfacename") kind = Target::Kind::InterfaceName;
            else if (a.name == "href" && include) kind = Target::Kind::Include;
            if (kind == Target::Kind::None || !a.location.known()) continue;
            std::optional<Span> value = attributeValueAt(text, lines.offsetOfLocation(a.location.line, a.location.column));
            if (value && covers(*value, offset)) return take(kind, a.value, *value);
        }
    });
    return found;
}

std::vector<const NodeDef*> DocumentView::nodeDefsOf(const Target& target) const {
    if (!definitions_ || target.path.empty()) return {};
    const Element& holder = *target.path.back();
    if (target.kind == Target::Kind::NodeCategory || (target.kind == Target::Kind::NodeDef && isNodeElement(holder))) {
        NodeDefResolution resolved = definitions_->resolveNodeDef(holder);
        if (resolved.nodedef) return {resolved.nodedef};
        if (target.kind == Target::Kind::NodeDef) return {};
        const std::vector<const NodeDef*>& candidates = definitions_->nodeDefsFor(qualifiedName(target.path, holder.category));
        return candidates.empty() ? definitions_->nodeDefsFor(holder.category) : candidates;
    }
    if (target.kind != Target::Kind::NodeDef) return {};
    if (holder.is("nodegraph")) {
        const NodeDef* nodedef = definitions_->nodeDefOfGraph(holder);
        return nodedef ? std::vector<const NodeDef*>{nodedef} : std::vector<const NodeDef*>{};
    }
    // An implementation's nodedef=: the name as the namespace in force means it, else as written.
    if (const NodeDef* n = definitions_->nodeDef(qualifiedName(target.path, target.value))) return {n};
    if (const NodeDef* n = definitions_->nodeDef(target.value)) return {n};
    return {};
}

const Element* DocumentView::nodeGraphOf(const Target& target) const {
    if (!definitions_ || target.kind != Target::Kind::NodeGraph) return nullptr;
    const Element* e = definitions_->element(qualifiedName(target.path, target.value));
    if (!e) e = definitions_->element(target.value);
    return e && e->is("nodegraph") ? e : nullptr;
}

const Element* DocumentView::interfaceInputOf(const Target& target) const {
    if (target.kind != Target::Kind::InterfaceName) return nullptr;
    for (std::size_t i = target.path.size() - 1; i-- > 0;) {
        const Element& graph = *target.path[i];
        if (!graph.is("nodegraph")) continue;
        if (const Element* own = compoundInterfaceInput(graph, target.value)) return own;
        if (!definitions_) return nullptr;
        if (const NodeDef* nodedef = definitions_->nodeDefOfGraph(graph))
            for (const PortDef& port : definitions_->allInputs(*nodedef))
                if (port.name == target.value) return port.element;
        return nullptr;
    }
    return nullptr;
}

std::optional<std::filesystem::path> DocumentView::includedFileOf(const Target& target) const {
    if (target.kind != Target::Kind::Include || target.value.empty()) return std::nullopt;
    return findIncludedFile(target.value, path_, *searchPath_);
}

std::vector<PortDef> DocumentView::inputsOf(const NodeDef& nodedef) const {
    return definitions_ ? definitions_->allInputs(nodedef) : nodedef.inputs;
}

std::vector<PortDef> DocumentView::outputsOf(const NodeDef& nodedef) const {
    return definitions_ ? definitions_->allOutputs(nodedef) : nodedef.outputs;
}

}  // namespace mxkit::lsp
