// mxflatten: Write self-contained MaterialX documents and verifiable packages.
//
// Not yet in this version: inlining XIncludes, flattening node graphs and writing packages. The tool exists so that scripts and packaging can rely on its name,
// --help and --version; run on any input, it says that it cannot do the work yet and exits 2.

#include <fmt/core.h>

#include "common/cli.h"

int main(int argc, char** argv) {
    CLI::App app{"Write self-contained MaterialX documents and verifiable packages.\n\n"
                 "Not yet in this version: inlining XIncludes, flattening node graphs and writing packages. Running it on a document\n"
                 "exits with status 2 and says so.",
                 "mxflatten"};
    std::vector<std::string> args;
    std::string output;
    app.add_option("ARGS", args, "Arguments (not processed yet)");
    app.add_option("-o,--output", output, "Output path (not processed yet)");
    mxkit::cli::addVersionFlag(app, "mxflatten");
    if (int rc = mxkit::cli::parse(app, argc, argv); rc >= 0) return rc;
    fmt::print(stderr, "mxflatten: error: not available yet in this version of mxkit (inlining XIncludes, flattening node graphs and writing packages is still to come)\n");
    return mxkit::cli::kExitUsage;
}
