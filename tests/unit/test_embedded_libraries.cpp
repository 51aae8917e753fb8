// Our embedded libraries (the project's libraries/ folder), loaded as the tools load them.
#include <doctest/doctest.h>

#include <filesystem>

#include "../library_checks.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/library/library.h"

using namespace mxkit;

TEST_CASE("the embedded libraries load cleanly and their nodegraphs are well formed") {
    std::optional<std::filesystem::path> root = embeddedLibraryRoot();
    REQUIRE_MESSAGE(root, "tests run from the build tree find the source tree's libraries/");
    LibraryRootOptions rootOptions;
    LibrarySet set = loadLibraries(rootOptions);
    REQUIRE(set.roots().size() == 1);
    test::checkCleanLoad(set);

    // The supplemental graphs follow the seed's naming convention, one per nodedef they implement.
    std::size_t supplemental = 0;
    for (const Element* ng : set.elements("nodegraph")) {
        if (set.fileOf(ng)->path.filename() != "stdlib_ng.mtlx") continue;
        CAPTURE(ng->name());
        std::string_view nodedef = ng->attribute("nodedef");
        REQUIRE(nodedef.substr(0, 3) == "ND_");
        CHECK(ng->name().substr(3) == nodedef.substr(3));
        ++supplemental;
    }
    CHECK(supplemental == 61);

    // With our own nodedefs present (libraries/stdlib/stdlib_defs.mtlx), the full checks apply to them;
    // until then the corpus tests check the graphs against the official nodedefs.
    if (std::filesystem::exists(*root / "stdlib" / "stdlib_defs.mtlx")) {
        test::checkSupplementalCoverage(set);
        test::checkImplementingNodeGraphs(set);
    }
}
