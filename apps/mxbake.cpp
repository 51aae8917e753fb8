// mxbake: Bake MaterialX materials and node graphs to texture images on the CPU.
//
// Not yet in this version: baking (it needs the CPU evaluator). The tool exists so that scripts and packaging can rely on its name,
// --help and --version; run on any input, it says that it cannot do the work yet and exits 2.

#include <fmt/core.h>

#include "common/cli.h"

int main(int argc, char** argv) {
    CLI::App app{"Bake MaterialX materials and node graphs to texture images on the CPU.\n\n"
                 "Not yet in this version: baking (it needs the CPU evaluator). Running it on a document\n"
                 "exits with status 2 and says so.",
                 "mxbake"};
    std::vector<std::string> args;
    std::string output;
    app.add_option("ARGS", args, "Arguments (not processed yet)");
    app.add_option("-o,--output", output, "Output path (not processed yet)");
    mxkit::cli::addVersionFlag(app, "mxbake");
    if (int rc = mxkit::cli::parse(app, argc, argv); rc >= 0) return rc;
    fmt::print(stderr, "mxbake: error: not available yet in this version of mxkit (baking (it needs the CPU evaluator) is still to come)\n");
    return mxkit::cli::kExitUsage;
}
