#include "mxkit/flatten/unused_definitions.h"

#include <set>

#include "mxkit/flatten/definitions.h"

namespace mxkit {

bool isDefinitionElement(const Element& e) {
    if (!e.isElement()) return false;
    return e.is("nodedef") || e.is("implementation") || e.is("typedef") ||
           (e.is("nodegraph") && e.hasAttribute("nodedef"));
}

namespace {

class UsageScan {
public:
    UsageScan(const Document& doc, const LibrarySet& libraries)
        : defs_(doc, libraries), namespace_(doc.root.attribute("namespace")) {}

    // An element and everything below it: each node instance marks the nodedef it resolves to.
    void visit(const Element& element) {
        if (!element.is("input") && !element.is("output") && !element.is("token")) {
            std::string why;
            std::string_view ns = element.attribute("namespace");
            FlattenDefinitions::Found found = defs_.nodedefFor(element, why, ns.empty() ? namespace_ : ns);
            if (found.nodedef && found.set == &defs_.own()) use(*found.nodedef);
        }
        scan(element);
    }
    // The nodes of a graph see the namespace in force at it (semantics/resolution.h), its own else the root's.
    void scan(const Element& element) {
        std::string_view outer = namespace_;
        if (element.is("nodegraph") && element.hasAttribute("namespace")) namespace_ = element.attribute("namespace");
        for (const Element* c : element.childElements()) visit(*c);
        namespace_ = outer;
    }
    void use(const NodeDef& nodedef) {
        for (const NodeDef* nd : defs_.own().inheritChain(nodedef)) {
            if (!usedNodeDefs.insert(nd->name).second) continue;
            usedNodeDefNames.insert(std::string(nd->element->name()));
            for (const ImplementationDef* impl : defs_.own().implementationsOf(nd->name)) {
                usedImplementations.insert(impl->element);
                if (impl->kind == ImplementationDef::Kind::NodeGraph) scan(*impl->element);
            }
        }
    }

    std::set<std::string> usedNodeDefs;      // qualified, as the index names them ("ns:ND_x")
    std::set<std::string> usedNodeDefNames;  // as written in their name attribute
    std::set<const Element*> usedImplementations;  // elements of the own set's copy

private:
    FlattenDefinitions defs_;
    std::string_view namespace_;
};

void collectTypes(const Element& e, std::set<std::string>& types) {
    if (std::string_view t = e.type(); !t.empty()) types.insert(std::string(t));
    for (const Element* c : e.childElements()) collectTypes(*c, types);
}

}  // namespace

std::size_t dropUnusedDefinitions(Document& document, const LibrarySet& libraries) {
    UsageScan usage(document, libraries);
    for (const Element* top : document.root.childElements())
        if (!isDefinitionElement(*top)) usage.visit(*top);
    // Implementations are matched by name: the scan saw the own set's copies.
    std::set<std::string> usedImplementationNames;
    for (const Element* e : usage.usedImplementations) usedImplementationNames.insert(std::string(e->name()));

    auto keep = [&](const Element& e) {
        if (!isDefinitionElement(e)) return true;
        // By the name as written, as implementations are: a namespace qualifies the names the scan saw.
        if (e.is("nodedef")) return usage.usedNodeDefNames.count(std::string(e.name())) != 0;
        if (e.is("typedef")) return true;  // decided below, once the other definitions are settled
        return usedImplementationNames.count(std::string(e.name())) != 0;
    };
    std::size_t removed = 0;
    auto sweep = [&](auto&& keepElement) {
        std::vector<Element> kept;
        for (Element& e : document.root.children) {
            if (keepElement(e)) {
                kept.push_back(std::move(e));
                continue;
            }
            ++removed;
            // Its description: a comment right before it, with at most whitespace between.
            while (!kept.empty() && kept.back().kind == NodeKind::Text) kept.pop_back();
            if (!kept.empty() && kept.back().isComment()) kept.pop_back();
        }
        document.root.children = std::move(kept);
    };
    sweep(keep);
    std::set<std::string> types;
    for (const Element* top : document.root.childElements())
        if (!top->is("typedef")) collectTypes(*top, types);
    // A kept struct keeps the types of its members, and theirs in turn (a struct of structs).
    for (bool grew = true; grew;) {
        grew = false;
        for (const Element* top : document.root.childElements())
            if (top->is("typedef") && types.count(std::string(top->name())))
                for (const Element* member : top->childElements())
                    if (!member->type().empty()) grew = types.insert(std::string(member->type())).second || grew;
    }
    sweep([&](const Element& e) { return !e.isElement() || !e.is("typedef") || types.count(std::string(e.name())); });
    return removed;
}

}  // namespace mxkit
