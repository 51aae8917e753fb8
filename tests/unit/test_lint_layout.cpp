// layout/ rules on library trees made for the test (the fixtures under tests/data/lint/layout are folders
// that always hold their defs file).

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "mxkit/lint/linter.h"
#include "temp_tree.h"

namespace fs = std::filesystem;
using namespace mxkit;
using namespace mxkit::lint;

namespace {

const char* kNodedefs = R"(<?xml version="1.0"?>
<materialx version="1.39">
  <nodedef name="ND_foo_float" node="foo">
    <input name="amount" type="float" value="1"/>
    <output name="out" type="float"/>
  </nodedef>
</materialx>
)";

// A material document that brings its own nodedef along: not a file of a library.
const char* kMaterialWithNodedef = R"(<?xml version="1.0"?>
<materialx version="1.39">
  <nodedef name="ND_bar_float" node="bar">
    <output name="out" type="float"/>
  </nodedef>
  <bar name="b" type="float"/>
</materialx>
)";

std::vector<std::string> missingDefs(const fs::path& file) {
    LintOptions options;
    options.useConfig = false;
    options.environmentSearchPath = false;
    options.select = std::vector<std::string>{"layout/missing-defs"};
    FileLint result = Linter(options).lintFile(file);
    std::vector<std::string> messages;
    for (const Finding& f : result.findings) messages.push_back(f.diagnostic.message);
    return messages;
}

}  // namespace

TEST_CASE("layout/missing-defs: a folder of nodedef files without any *_defs.mtlx is a library without its defs file") {
    mxkit_test::TempTree tree;
    fs::path nodes = tree.write("foo/foo_nodes.mtlx", kNodedefs);
    std::vector<std::string> found = missingDefs(nodes);
    REQUIRE(found.size() == 1);
    CHECK(found[0].find("holds node definitions (foo_nodes.mtlx) but no *_defs.mtlx") != std::string::npos);
    CHECK(found[0].find("foo_defs.mtlx") != std::string::npos);

    // One finding for the folder: the second file of definitions leaves it to the first.
    fs::path more = tree.write("foo/foo_nodes2.mtlx", kNodedefs);
    CHECK(missingDefs(more).empty());
    CHECK(missingDefs(nodes).size() == 1);

    // With a defs file it is an ordinary library, and complete.
    tree.write("foo/foo_defs.mtlx", "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\"/>\n");
    CHECK(missingDefs(nodes).empty());
    CHECK(missingDefs(tree / "foo/foo_defs.mtlx").empty());
}

TEST_CASE("layout/missing-defs: only files of definitions named after their folder make it a library") {
    mxkit_test::TempTree tree;
    // A material document that brings its own nodedef along is no file of a library, whatever its name.
    fs::path material = tree.write("looks/looks_a_material.mtlx", kMaterialWithNodedef);
    CHECK(missingDefs(material).empty());
    // ... and does not take the finding from the folder's file of definitions.
    fs::path nodes = tree.write("looks/looks_b_nodes.mtlx", kNodedefs);
    CHECK(missingDefs(nodes).size() == 1);
    // A folder of test documents holds definitions too, not named as a library's files.
    fs::path test = tree.write("tests/shader_ops.mtlx", kNodedefs);
    CHECK(missingDefs(test).empty());
}
