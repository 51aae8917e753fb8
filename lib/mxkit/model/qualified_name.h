#pragma once
// A name as a namespace means it: the one rule the definition index (library/document_index.cpp), nodedef
// resolution and the inheritance functions (semantics/) all apply. It lives with the model because the
// library layer below the semantic layer needs it too.

#include <string>
#include <string_view>

namespace mxkit {

// `name` qualified by the namespace `ns`, as MaterialX's Element::getQualifiedName does it: "ns:name",
// unless `ns` is empty or the name already starts with "ns:" (a name prefixed by another namespace is
// qualified again: "other:x" in "ns" is "ns:other:x"). An empty name stays empty: it stands for an
// attribute that is absent, which no namespace qualifies.
std::string qualifyName(std::string_view ns, std::string_view name);

// Whether `name` is qualified by `ns` already, so that qualifyName gives it back unchanged.
bool isQualifiedBy(std::string_view ns, std::string_view name);

}  // namespace mxkit
