#include "mxkit/lsp/hover.h"

#include <fmt/core.h>

namespace mxkit::lsp {
namespace {

// "in: float = 0.5", "file: filename (uniform)", "normal: vector3 = geomprop Nworld".
std::string portLine(const std::string& name, std::string_view type, const Element* element) {
    std::string line = fmt::format("{}: {}", name, type);
    if (!element) return line;
    if (element->hasAttribute("value")) line += fmt::format(" = {}", element->attribute("value"));
    else if (element->hasAttribute("defaultgeomprop")) line += fmt::format(" = geomprop {}", element->attribute("defaultgeomprop"));
    else if (element->hasAttribute("interfacename")) line += fmt::format(" = interface {}", element->attribute("interfacename"));
    std::vector<std::string> notes;
    if (element->is("token")) notes.push_back("token");
    if (element->attribute("uniform") == "true") notes.push_back("uniform");
    if (element->hasAttribute("enum")) notes.push_back(fmt::format("one of {}", element->attribute("enum")));
    for (std::size_t i = 0; i < notes.size(); ++i) line += (i == 0 ? "  (" : ", ") + notes[i] + (i + 1 == notes.size() ? ")" : "");
    return line;
}

std::string definedAt(const SourceLocation& where) {
    if (!where.file) return {};
    return fmt::format("\n\n*{}*", where.str());
}

std::string docOf(const Element& element) {
    std::string_view doc = element.attribute("doc");
    return doc.empty() ? std::string() : fmt::format("\n\n{}", doc);
}

std::string interfaceOf(const Element& graph) {
    std::string text = fmt::format("```\nnodegraph {}\n", graph.name());
    for (const Element* input : graph.childElements())
        if (input->is("input") || input->is("token")) text += "  input  " + portLine(std::string(input->name()), input->type(), input) + "\n";
    for (const Element* output : graph.childElements("output"))
        text += "  output " + portLine(std::string(output->name()), output->type(), nullptr) + "\n";
    return text + "```" + docOf(graph) + definedAt(graph.location);
}

}  // namespace

std::string nodeDefSignature(const DocumentView& view, const NodeDef& nodedef) {
    std::string heading = fmt::format("nodedef {} (node {}", nodedef.name, nodedef.node);
    if (nodedef.element && nodedef.element->hasAttribute("nodegroup")) heading += fmt::format(", nodegroup {}", nodedef.element->attribute("nodegroup"));
    if (!nodedef.version.empty()) heading += fmt::format(", version {}", nodedef.version);
    if (!nodedef.target.empty()) heading += fmt::format(", target {}", nodedef.target);
    std::string text = "```\n" + heading + ")\n";
    for (const PortDef& input : view.inputsOf(nodedef)) text += "  input  " + portLine(input.name, input.type, input.element) + "\n";
    for (const PortDef& output : view.outputsOf(nodedef)) text += "  output " + portLine(output.name, output.type, nullptr) + "\n";
    text += "```";
    if (nodedef.element) text += docOf(*nodedef.element) + definedAt(nodedef.element->location);
    return text;
}

std::optional<nlohmann::json> hover(const DocumentView& view, const TextLines& lines, Position position) {
    Target target = view.targetAt(lines, lines.offsetOf(position));
    std::string text;
    switch (target.kind) {
    case Target::Kind::None: return std::nullopt;
    case Target::Kind::NodeCategory:
    case Target::Kind::NodeDef: {
        std::vector<const NodeDef*> nodedefs = view.nodeDefsOf(target);
        if (nodedefs.empty()) {
            text = target.kind == Target::Kind::NodeDef ? fmt::format("no nodedef '{}'", target.value)
                                                         : fmt::format("no nodedef for node '{}'", target.value);
            break;
        }
        constexpr std::size_t kShown = 6;
        if (nodedefs.size() > 1) text = fmt::format("{} nodedefs of node '{}', none of which this node matches\n\n", nodedefs.size(), target.value);
        for (std::size_t i = 0; i < nodedefs.size() && i < kShown; ++i) text += (i ? "\n\n---\n\n" : "") + nodeDefSignature(view, *nodedefs[i]);
        if (nodedefs.size() > kShown) text += fmt::format("\n\n… and {} more", nodedefs.size() - kShown);
        break;
    }
    case Target::Kind::NodeGraph: {
        const Element* graph = view.nodeGraphOf(target);
        text = graph ? interfaceOf(*graph) : fmt::format("no nodegraph '{}'", target.value);
        break;
    }
    case Target::Kind::InterfaceName: {
        const Element* input = view.interfaceInputOf(target);
        text = input ? fmt::format("```\ninterface input {}\n```", portLine(std::string(input->name()), input->type(), input)) +
                           docOf(*input) + definedAt(input->location)
                     : fmt::format("no interface input '{}'", target.value);
        break;
    }
    case Target::Kind::Include: {
        std::optional<std::filesystem::path> file = view.includedFileOf(target);
        text = file ? fmt::format("includes `{}`", file->string()) : fmt::format("cannot find included file '{}'", target.value);
        break;
    }
    }
    Range range{lines.positionOf(target.span.from), lines.positionOf(target.span.to)};
    return nlohmann::json{{"contents", {{"kind", "markdown"}, {"value", text}}}, {"range", toJson(range)}};
}

}  // namespace mxkit::lsp
