#include "mxkit/eval/overrides.h"

#include "mxkit/model/value.h"
#include "mxkit/model/wording.h"

namespace mxkit::eval {

std::optional<InputOverride> parseInputOverride(std::string_view text) {
    std::size_t eq = text.find('=');
    if (eq == std::string_view::npos) return std::nullopt;
    std::string_view target = text.substr(0, eq);
    std::size_t dot = target.rfind('.');
    if (dot == std::string_view::npos || dot == 0 || dot + 1 == target.size()) return std::nullopt;
    return InputOverride{std::string(target.substr(0, dot)), std::string(target.substr(dot + 1)),
                         std::string(text.substr(eq + 1))};
}

Element* findByNamePath(Element& root, std::string_view namePath) {
    Element* at = &root;
    while (!namePath.empty()) {
        std::size_t slash = namePath.find('/');
        std::string_view part = namePath.substr(0, slash);
        at = at->findChild(part);
        if (!at) return nullptr;
        namePath = slash == std::string_view::npos ? std::string_view() : namePath.substr(slash + 1);
    }
    return at == &root ? nullptr : at;
}

std::optional<Diagnostic> applyInputOverride(Document& document, const InputOverride& override,
                                             const DefinitionLookup& definitions) {
    auto fail = [&](std::string message, const SourceLocation& where) {
        return Diagnostic{Severity::Error, "eval/override", std::move(message), where, {}};
    };
    Element* node = findByNamePath(document.root, override.node);
    if (!node) return fail("no node '" + override.node + "' to set '" + override.input + "' on", document.root.location);
    std::string why;
    const Element* nodedef = definitions.nodedefFor(*node, why);
    if (!nodedef) return fail("no nodedef for '" + override.node + "'" + (why.empty() ? "" : ": " + why), node->location);
    const Element* declared = nullptr;
    for (const Element* input : definitions.inputsOf(*nodedef))
        if (input->name() == override.input) declared = input;
    if (!declared)
        return fail("nodedef '" + std::string(nodedef->name()) + "' of '" + override.node + "' has no input '" +
                        override.input + "'",
                    node->location);
    std::string type(declared->type());
    ValueResult parsed = parseValue(type, override.value);
    if (!parsed)
        return fail("'" + override.value + "' is not " + withArticle(type) + " value for '" + override.node + "." + override.input +
                        "': " + (parsed.error ? parsed.error->message : std::string()),
                    node->location);
    Element* input = nullptr;
    for (Element& c : node->children)
        if (c.isElement() && c.is("input") && c.name() == override.input) input = &c;
    if (!input) {
        Element e = makeElement("input", override.input);
        e.setAttribute("type", type);
        e.location = node->location;
        input = &node->addChild(std::move(e));
    }
    for (const char* connection : {"nodename", "nodegraph", "output", "interfacename"}) input->removeAttribute(connection);
    input->setAttribute("value", override.value);
    return std::nullopt;
}

}  // namespace mxkit::eval
