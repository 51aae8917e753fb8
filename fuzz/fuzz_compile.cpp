// Fuzz target: document -> program (eval::compile, with a LibraryLookup over the embedded libraries, loaded
// once), then one evaluation at the default point. The compiler's limits keep their defaults.
// Each top-level node, output and nodegraph output is compiled (at most 16 per input).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"

using namespace mxkit;

namespace {
const LibrarySet& libraries() {
    static LibrarySet set = loadLibraries(LibraryRootOptions{});
    return set;
}
void compileAndRun(const Document& document, const std::string& path, const eval::DefinitionLookup& lookup) {
    eval::CompileResult compiled = eval::compile(document, path, "", lookup);
    if (compiled.program) eval::evaluateAt(*compiled.program, eval::EvalPoint{});
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    if (libraries().nodeDefs().empty()) std::abort();  // the embedded libraries must be found
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    ReadResult read = readDocumentFromString(text, "fuzz.mtlx");
    if (!read.document) return 0;
    const Document& document = *read.document;
    eval::LibraryLookup lookup(document, libraries());
    int budget = 16;
    for (const Element* child : document.root.childElements()) {
        if (budget <= 0) break;
        std::string name(child->name());
        if (name.empty() || child->category == "nodedef" || child->category == "implementation" ||
            child->category == "typedef")
            continue;
        if (child->category == "nodegraph") {
            for (const Element* out : child->childElements("output")) {
                if (budget-- <= 0) break;
                compileAndRun(document, name + "/" + std::string(out->name()), lookup);
            }
            continue;
        }
        --budget;
        compileAndRun(document, name, lookup);
    }
    return 0;
}
