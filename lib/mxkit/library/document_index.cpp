// Building a DocumentIndex: the definition records of one document's top-level elements.
#include "mxkit/library/document_index.h"

#include "mxkit/model/qualified_name.h"
#include "mxkit/resolve/loader.h"

namespace mxkit {
namespace {

NodeDef nodeDefOf(const Element& element, std::string name, const std::string& ns) {
    NodeDef nd;
    nd.element = &element;
    nd.name = std::move(name);
    nd.node = qualifyName(ns, element.attribute("node"));
    nd.version = std::string(element.attribute("version"));
    nd.isDefaultVersion = element.attribute("isdefaultversion") == "true";
    nd.inherit = qualifyName(ns, element.attribute("inherit"));
    nd.target = std::string(element.attribute("target"));
    nd.inputs.reserve(element.children.size());
    for (const Element& child : element.children) {
        if (!child.isElement()) continue;
        bool input = child.is("input") || child.is("token");
        if (!input && !child.is("output")) continue;
        PortDef port{std::string(child.name()), std::string(child.type()), &child};
        (input ? nd.inputs : nd.outputs).push_back(std::move(port));
    }
    // Before 1.38 a single-output nodedef could give its type on itself instead of an <output>.
    if (nd.outputs.empty() && !element.type().empty() && element.type() != "multioutput")
        nd.outputs.push_back({"out", std::string(element.type()), &element});
    nd.type = nd.outputs.size() == 1 ? nd.outputs.front().type
              : nd.outputs.empty()   ? std::string(element.type())
                                     : std::string("multioutput");
    return nd;
}

TypeDef typeDefOf(const Element& element, std::string name) {
    TypeDef def;
    def.name = std::move(name);
    def.semantic = element.hasAttribute("semantic") ? std::string(element.attribute("semantic")) : "default";
    def.inherit = std::string(element.attribute("inherit"));
    for (const Element& member : element.children)
        if (member.isElement() && member.is("member"))
            def.members.push_back(
                {std::string(member.name()), std::string(member.type()), std::string(member.attribute("value"))});
    def.location = element.location;
    return def;
}

}  // namespace

std::shared_ptr<const DocumentIndex> indexDocument(const Document& document) {
    auto index = std::make_shared<DocumentIndex>();
    const std::string rootNamespace(document.root.attribute("namespace"));
    index->entries.reserve(document.root.children.size());
    for (const Element& element : document.root.children) {
        if (!element.isElement() || isIncludeElement(element, document.xincludePrefix)) continue;
        // The namespace in force at the element (MaterialX's getQualifiedName): its own, else the root's. An
        // element an XInclude brought in carries its file's root namespace itself (resolve/loader.h).
        const Attribute* own = element.findAttribute("namespace");
        const std::string& ns = own ? own->value : rootNamespace;
        DocumentIndex::Entry entry;
        entry.element = &element;
        std::string_view name = element.name();
        if (!ns.empty() && !name.empty() && !isQualifiedBy(ns, name))
            name = index->qualifiedNames.emplace_back(qualifyName(ns, name));
        entry.name = name;

        if (element.is("nodedef")) {
            entry.nodedef = &index->nodeDefs.emplace_back(nodeDefOf(element, std::string(name), ns));
        } else if (element.is("implementation") || (element.is("nodegraph") && element.hasAttribute("nodedef"))) {
            ImplementationDef& impl = index->implementations.emplace_back();
            impl.kind = element.is("nodegraph") ? ImplementationDef::Kind::NodeGraph
                                                : ImplementationDef::Kind::Implementation;
            impl.element = &element;
            impl.name = std::string(name);
            impl.nodedef = qualifyName(ns, element.attribute("nodedef"));
            impl.target = std::string(element.attribute("target"));
            entry.implementation = &impl;
        } else if (element.is("typedef")) {
            entry.typeDef = &index->typeDefs.emplace_back(typeDefOf(element, std::string(name)));
        } else if (element.is("targetdef")) {
            entry.targetDef = true;
            entry.targetInherit = element.attribute("inherit");
        }
        index->entries.push_back(entry);
    }
    return index;
}

}  // namespace mxkit
