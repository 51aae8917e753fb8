#include "mxkit/semantics/inheritance.h"

namespace mxkit {

std::string_view inheritedAttribute(const ElementPath& path, std::string_view attribute) {
    for (auto it = path.rbegin(); it != path.rend(); ++it)
        if (const Attribute* a = (*it)->findAttribute(attribute)) return a->value;
    return {};
}

std::string_view activeColorSpace(const ElementPath& path) { return inheritedAttribute(path, "colorspace"); }
std::string_view activeFilePrefix(const ElementPath& path) { return inheritedAttribute(path, "fileprefix"); }
std::string_view activeGeomPrefix(const ElementPath& path) { return inheritedAttribute(path, "geomprefix"); }
std::string_view activeNamespace(const ElementPath& path) { return inheritedAttribute(path, "namespace"); }

std::string qualifiedName(const ElementPath& path, std::string_view name) {
    std::string_view ns = activeNamespace(path);
    if (ns.empty() || name.empty()) return std::string(name);
    if (name.size() > ns.size() && name.compare(0, ns.size(), ns) == 0 && name[ns.size()] == ':')
        return std::string(name);
    return std::string(ns) + ":" + std::string(name);
}

}  // namespace mxkit
