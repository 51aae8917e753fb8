#include "mxkit/lsp/definition.h"

namespace mxkit::lsp {

nlohmann::json definition(const DocumentView& view, const TextLines& lines, Position position, const TextSource& texts) {
    nlohmann::json locations = nlohmann::json::array();
    Target target = view.targetAt(lines, lines.offsetOf(position));
    auto add = [&](const Element* element) {
        if (!element) return;
        if (std::optional<nlohmann::json> location = locationJson(element->location, texts)) locations.push_back(*location);
    };
    switch (target.kind) {
    case Target::Kind::None: break;
    case Target::Kind::NodeCategory:
    case Target::Kind::NodeDef:
        for (const NodeDef* nodedef : view.nodeDefsOf(target)) add(nodedef->element);
        break;
    case Target::Kind::NodeGraph: add(view.nodeGraphOf(target)); break;
    case Target::Kind::InterfaceName: add(view.interfaceInputOf(target)); break;
    case Target::Kind::Include:
        if (std::optional<std::filesystem::path> file = view.includedFileOf(target))
            locations.push_back({{"uri", uriOf(*file)}, {"range", toJson(Range{})}});
        break;
    }
    return locations;
}

}  // namespace mxkit::lsp
