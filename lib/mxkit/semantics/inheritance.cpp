#include "mxkit/semantics/inheritance.h"

#include "mxkit/model/qualified_name.h"

namespace mxkit {

std::string_view inheritedAttribute(const ElementPath& path, std::string_view attribute) {
    for (auto it = path.rbegin(); it != path.rend(); ++it)
        if (const Attribute* a = (*it)->findAttribute(attribute)) return a->value;
    return {};
}

std::string_view activeColorSpace(const ElementPath& path) { return inheritedAttribute(path, "colorspace"); }

std::string_view workingColorSpace(const Element& root) {
    std::string_view declared = root.attribute("colorspace");
    return declared.empty() ? std::string_view("lin_rec709") : declared;
}
std::string_view activeFilePrefix(const ElementPath& path) { return inheritedAttribute(path, "fileprefix"); }
std::string_view activeGeomPrefix(const ElementPath& path) { return inheritedAttribute(path, "geomprefix"); }
std::string_view activeNamespace(const ElementPath& path) { return inheritedAttribute(path, "namespace"); }

std::string qualifiedName(const ElementPath& path, std::string_view name) {
    return qualifyName(activeNamespace(path), name);
}

}  // namespace mxkit
