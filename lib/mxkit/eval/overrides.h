#pragma once
// Input overrides given on a command line or in a test case: NODE.INPUT=VALUE, where NODE is a name path
// ("n1", "graph1/n1").

#include <optional>
#include <string>
#include <string_view>

#include "mxkit/eval/definitions.h"
#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"

namespace mxkit::eval {

struct InputOverride {
    std::string node;   // name path
    std::string input;
    std::string value;  // in the document's value syntax
};

// Parses "graph1/n1.in2=0.5, 0.5"; nothing when the text has no '.' before '=' or no '='.
std::optional<InputOverride> parseInputOverride(std::string_view text);

// Sets the input's value on the node, replacing any connection. An input the node does not set yet is
// added with the type its nodedef gives it. Returns an error when the node, its nodedef or the input does
// not exist, or the value does not parse as the input's type.
std::optional<Diagnostic> applyInputOverride(Document& document, const InputOverride& override,
                                             const DefinitionLookup& definitions);

// The element at a name path below the root ("graph1/n1"), or null.
Element* findByNamePath(Element& root, std::string_view namePath);

}  // namespace mxkit::eval
