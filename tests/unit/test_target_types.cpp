// Which output types a target declares it does not implement (mxkit/library/target_types.h).
#include <doctest/doctest.h>

#include <algorithm>

#include "mxkit/io/reader.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/library/target_types.h"

using namespace mxkit;

namespace {

LibrarySet setOf(const char* text) {
    ReadResult read = readDocumentFromString(text, "targets.mtlx");
    REQUIRE(read.document);
    LibrarySet set;
    set.addDocument(*read.document);
    return set;
}

}  // namespace

TEST_CASE("target types: a targetdef's list, inherited from the nearest base that declares one") {
    LibrarySet set = setOf(R"(<?xml version="1.0"?>
<materialx version="1.39">
  <targetdef name="base" unimplementedtypes=" BSDF,  surfaceshader ,material," />
  <targetdef name="child" inherit="base" />
  <targetdef name="grandchild" inherit="child" unimplementedtypes="EDF" />
  <targetdef name="plain" />
  <targetdef name="loop_a" inherit="loop_b" />
  <targetdef name="loop_b" inherit="loop_a" />
  <nodedef name="ND_not_a_target" node="x"><output name="out" type="float"/></nodedef>
</materialx>)");
    CHECK(unimplementedTypes(set, "base") == std::vector<std::string>{"BSDF", "surfaceshader", "material"});
    CHECK(unimplementedTypes(set, "child") == std::vector<std::string>{"BSDF", "surfaceshader", "material"});
    CHECK(unimplementedTypes(set, "grandchild") == std::vector<std::string>{"EDF"});
    CHECK(unimplementedTypes(set, "plain").empty());
    CHECK(unimplementedTypes(set, "nosuch").empty());
    CHECK(unimplementedTypes(set, "loop_a").empty());
    CHECK(unimplementedTypes(set, "ND_not_a_target").empty());

    const std::vector<std::string> declared = unimplementedTypes(set, "base");
    CHECK(implementable({{"out", "float", nullptr}}, declared));
    CHECK_FALSE(implementable({{"out", "BSDF", nullptr}}, declared));
    CHECK_FALSE(implementable({{"weight", "float", nullptr}, {"shader", "surfaceshader", nullptr}}, declared));
    CHECK(implementable({{"out", "BSDF", nullptr}}, {}));

    // A nodedef element's own outputs
    CHECK(implementable(*set.element("ND_not_a_target"), declared));
    Element closure = makeElement("nodedef", "ND_c");
    Element out = makeElement("output", "out");
    out.setAttribute("type", "surfaceshader");
    closure.addChild(std::move(out));
    CHECK_FALSE(implementable(closure, declared));
    CHECK(implementable(closure, {"BSDF"}));
}

TEST_CASE("target types: the embedded cpu target leaves closures, shaders and materials unimplemented") {
    LibrarySet set = loadLibraries(LibraryRootOptions{});
    const std::vector<std::string> cpu = unimplementedTypes(set, "cpu");
    for (const char* type : {"BSDF", "EDF", "VDF", "surfaceshader", "displacementshader", "volumeshader", "lightshader", "material"})
        CHECK_MESSAGE(std::find(cpu.begin(), cpu.end(), type) != cpu.end(), type);
    for (const char* type : {"float", "color3", "vector2", "matrix44", "integer", "boolean", "string", "filename"})
        CHECK_MESSAGE(std::find(cpu.begin(), cpu.end(), type) == cpu.end(), type);
    CHECK(unimplementedTypes(set, "genglsl").empty());
}
