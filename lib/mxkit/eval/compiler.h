#pragma once
// The compiler: turns the node graph behind one element of a document into a flat Program.
//
// Each node is resolved to its nodedef, then to its implementation for target `cpu`: a native kernel, or a
// nodegraph that is expanded inline (recursively, so custom library nodes work exactly like stdlib ones).
// Inputs take their connection, their value, the nodedef's default, or the nodedef's defaultgeomprop.
// Everything that does not vary per point is folded at compile time. Cycles, missing nodedefs and nodes with
// no CPU implementation are errors at the element's file:line.

#include <optional>
#include <string>
#include <string_view>

#include "mxkit/eval/definitions.h"
#include "mxkit/eval/program.h"
#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit::eval {

struct CompileOptions {
    std::string target = "cpu";
    bool foldConstants = true;
    const SearchPath* searchPath = nullptr;  // for filename inputs (images); null: document-relative only
    std::size_t maxGraphDepth = 2000;        // nodes upstream of one another, a guard for the compiler's stack
    std::size_t maxInstructions = 1000000;
};

struct CompileResult {
    std::optional<Program> program;
    Diagnostics diagnostics;
};

// `elementPath` names what to evaluate: a top-level node ("n1"), a node in a nodegraph ("graph1/n1"), a
// nodegraph output ("graph1/out") or a top-level output ("out"). `output` picks one output of a
// multi-output node (empty: all of its outputs).
CompileResult compile(const Document& document, std::string_view elementPath, std::string_view output,
                      const DefinitionLookup& definitions, const CompileOptions& options = {});

// Floats per value of a MaterialX type held in a register (color3: 3, matrix44: 16, integer: 1);
// 0 for types with no register (string, filename) and -1 for types that cannot be evaluated (closures).
int registerComponents(std::string_view type);

}  // namespace mxkit::eval
