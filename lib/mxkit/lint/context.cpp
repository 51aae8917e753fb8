#include "mxkit/lint/context.h"

#include <algorithm>

#include "mxkit/semantics/inheritance.h"

namespace mxkit::lint {

std::string elementPath(const std::vector<const Element*>& ancestry) {
    std::string path;
    for (const Element* e : ancestry) {
        if (!path.empty()) path += '/';
        path += e->name().empty() ? std::string_view(e->category) : e->name();
    }
    return path;
}

std::string ElementPaths::pathOf(const Element& element) const {
    if (!indexed_) {
        for (const Element* root : roots_)
            forEachElement(*root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
                parents_.emplace(&e, ancestry.empty() ? nullptr : ancestry.back());
            });
        indexed_ = true;
    }
    auto found = parents_.find(&element);
    if (found == parents_.end()) return {};
    std::vector<const Element*> chain{&element};
    for (const Element* parent = found->second; parent; parent = parents_.at(parent)) chain.push_back(parent);
    std::reverse(chain.begin(), chain.end());
    return elementPath(chain);
}

void Findings::add(const Element& element, std::string message, const SourceLocation* where,
                   std::vector<Diagnostic::Related> related) {
    Finding f;
    f.diagnostic.code = std::string(rule_->id);
    f.diagnostic.severity = rule_->severity;
    f.diagnostic.message = std::move(message);
    f.diagnostic.location = where ? *where : element.location;
    f.diagnostic.related = std::move(related);
    if (paths_) f.element = paths_->pathOf(element);
    // An element outside the linted documents (a library's definition) goes by its name.
    if (f.element.empty()) f.element = std::string(element.name());
    items_.push_back(std::move(f));
}

void Findings::addAt(SourceLocation where, std::string message, std::string elementPath,
                     std::vector<Diagnostic::Related> related) {
    Finding f;
    f.diagnostic.code = std::string(rule_->id);
    f.diagnostic.severity = rule_->severity;
    f.diagnostic.message = std::move(message);
    f.diagnostic.location = std::move(where);
    f.diagnostic.related = std::move(related);
    f.element = std::move(elementPath);
    items_.push_back(std::move(f));
}

namespace {
const Document& emptyDocument() {
    static const Document empty;
    return empty;
}
}  // namespace

Definitions::Definitions(const LibrarySet& libraries, const Document* document)
    : definitions_(document ? *document : emptyDocument(), libraries, DocumentDefinitions::Borrow{}),
      document_(document), types_(&libraries.types()) {
    for (const TypeDef& t : own().typeDefs()) types_.add(t);
}

bool Definitions::knownType(std::string_view type) const {
    if (builtinType(type)) return true;
    if (type == "multioutput" || type == "none") return true;
    return types_.find(type) != nullptr;
}

const std::vector<const NodeDef*>& Definitions::nodeDefsFor(std::string_view category) const {
    auto found = nodeDefsFor_.find(category);
    if (found != nodeDefsFor_.end()) return found->second;
    std::vector<const NodeDef*>& all = nodeDefsFor_[std::string(category)];
    all = own().nodeDefsFor(category);
    for (const NodeDef* n : libraries().nodeDefsFor(category))
        if (!own().nodeDef(n->name)) all.push_back(n);
    // (A nodedef's own namespace= qualifies its node when definitions are indexed: library/document_index.cpp.)
    return all;
}

const NodeDef* Definitions::nodeDefOfGraph(const Element& graph) const {
    if (std::string_view written = graph.attribute("nodedef"); !written.empty()) {
        // The name as the graph means it: qualified by the namespace in force at it, as definitions are
        // indexed (a nodedef brought in by a namespaced XInclude is "ns:ND_x").
        if (document_)
            if (const NodeDef* n = nodeDef(qualifiedName({&document_->root, &graph}, written))) return n;
        return nodeDef(written);
    }
    // The order of elements("implementation"): the document's, then the libraries' it does not shadow. The
    // cheap nodegraph= test comes first: building that list for every graph dominated linting libraries.
    if (!graphImplementations_) {
        graphImplementations_.emplace();
        for (const Element* impl : elements("implementation"))
            if (impl->hasAttribute("nodegraph")) (*graphImplementations_)[impl->attribute("nodegraph")].push_back(impl);
    }
    auto found = graphImplementations_->find(graph.name());
    if (found == graphImplementations_->end()) return nullptr;
    for (const Element* impl : found->second)
        if (const NodeDef* n = nodeDef(impl->attribute("nodedef"))) return n;
    return nullptr;
}

const NodeDef* Definitions::nodeDef(std::string_view name) const {
    if (const NodeDef* n = own().nodeDef(name)) return n;
    return libraries().nodeDef(name);
}

NodeDefResolution Definitions::resolveNodeDef(const Element& node) const {
    auto found = resolved_.find(&node);
    if (found == resolved_.end()) found = resolved_.emplace(&node, definitions_.resolve(node, {}, namespaceAt(node))).first;
    return found->second;
}

std::string_view Definitions::namespaceAt(const Element& node) const {
    if (std::string_view ns = node.attribute("namespace"); !ns.empty()) return ns;
    if (!document_) return {};
    if (!graphNamespaces_) {
        // Only the nodes of graphs that carry a namespace (their own, or an included root's) are indexed.
        graphNamespaces_.emplace();
        for (const Element& graph : document_->root.children)
            if (graph.isElement() && graph.is("nodegraph"))
                if (std::string_view ns = graph.attribute("namespace"); !ns.empty())
                    for (const Element& child : graph.children) graphNamespaces_->emplace(&child, ns);
    }
    if (auto in = graphNamespaces_->find(&node); in != graphNamespaces_->end()) return in->second;
    return document_->root.attribute("namespace");
}

const std::vector<PortDef>& Definitions::allInputs(const NodeDef& nodedef) const {
    auto found = allInputs_.find(&nodedef);
    if (found != allInputs_.end()) return found->second;
    std::vector<PortDef>& inputs = allInputs_[&nodedef];
    inputs = definitions_.allInputs(nodedef);
    return inputs;
}

std::vector<PortDef> Definitions::allOutputs(const NodeDef& nodedef) const { return definitions_.allOutputs(nodedef); }

const Element* Definitions::element(std::string_view name) const {
    if (const Element* e = own().element(name)) return e;
    return libraries().element(name);
}

const std::vector<const Element*>& Definitions::elements(std::string_view category) const {
    auto found = elements_.find(category);
    if (found != elements_.end()) return found->second;
    std::vector<const Element*>& all = elements_[std::string(category)];
    all = own().elements(category);
    for (const Element* e : libraries().elements(category))
        if (!own().element(e->name())) all.push_back(e);
    return all;
}

}  // namespace mxkit::lint
