#include "mxkit/model/qualified_name.h"

namespace mxkit {

bool isQualifiedBy(std::string_view ns, std::string_view name) {
    // The prefix is what stands before the first separator, so "a:b:c" is qualified by "a" only.
    const std::size_t colon = name.find(':');
    return colon != std::string_view::npos && name.substr(0, colon) == ns;
}

std::string qualifyName(std::string_view ns, std::string_view name) {
    if (ns.empty() || name.empty() || isQualifiedBy(ns, name)) return std::string(name);
    std::string qualified;
    qualified.reserve(ns.size() + 1 + name.size());
    qualified.append(ns).append(1, ':').append(name);
    return qualified;
}

}  // namespace mxkit
