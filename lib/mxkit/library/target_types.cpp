#include "mxkit/library/target_types.h"

#include <algorithm>

namespace mxkit {
namespace {

std::vector<std::string> splitTypeList(std::string_view list) {
    std::vector<std::string> types;
    std::size_t start = 0;
    while (start < list.size()) {
        std::size_t end = std::min(list.find(',', start), list.size());
        std::string_view item = list.substr(start, end - start);
        std::size_t first = item.find_first_not_of(" \t\r\n");
        if (first != std::string_view::npos) {
            std::size_t last = item.find_last_not_of(" \t\r\n");
            types.emplace_back(item.substr(first, last - first + 1));
        }
        start = end + 1;
    }
    return types;
}

}  // namespace

std::vector<std::string> unimplementedTypes(const std::function<const Element*(std::string_view)>& targetDef,
                                            std::string_view target) {
    std::vector<std::string> seen;
    std::string current(target);
    while (!current.empty() && std::find(seen.begin(), seen.end(), current) == seen.end()) {
        seen.push_back(current);
        const Element* def = targetDef(current);
        if (!def) break;
        if (def->hasAttribute(kUnimplementedTypesAttribute)) return splitTypeList(def->attribute(kUnimplementedTypesAttribute));
        current = std::string(def->attribute("inherit"));
    }
    return {};
}

std::vector<std::string> unimplementedTypes(const LibrarySet& libraries, std::string_view target) {
    return unimplementedTypes(
        [&](std::string_view name) -> const Element* {
            const Element* e = libraries.element(name);
            return e && e->is("targetdef") ? e : nullptr;
        },
        target);
}

bool implementable(const std::vector<PortDef>& outputs, const std::vector<std::string>& unimplemented) {
    for (const PortDef& output : outputs)
        if (std::find(unimplemented.begin(), unimplemented.end(), output.type) != unimplemented.end()) return false;
    return true;
}

bool implementable(const Element& nodedef, const std::vector<std::string>& unimplemented) {
    for (const Element* output : nodedef.childElements("output"))
        if (std::find(unimplemented.begin(), unimplemented.end(), output->type()) != unimplemented.end()) return false;
    return true;
}

}  // namespace mxkit
