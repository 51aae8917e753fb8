// The naming convention function (mxkit/library/naming.h), and the naming baseline of libraries/.
#include <doctest/doctest.h>

#include <fstream>
#include <set>

#include "our_libraries.h"

using namespace mxkit;

namespace {

DefinitionSignature sig(std::string node, std::vector<std::string> outputs, std::vector<std::string> inputs,
                        std::string target = {}, std::string version = {}) {
    return {std::move(node), std::move(outputs), std::move(inputs), std::move(target), std::move(version)};
}

}  // namespace

TEST_CASE("nodedef names: ND_node_outputtype, or ND_node_inputtype_outputtype") {
    auto add = sig("add", {"color3"}, {"color3", "float"});
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_add_color3", add));
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_add_float_color3", add));
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_add_color3_color3", add));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_add_vector3", add));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_add", add));  // add has many nodedefs
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "IM_add_color3", add));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_adder_color3", add));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_add__color3", add));
    // The input type comes before the output type, never after.
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_add_color3_float", add));
}

TEST_CASE("the latitude the official libraries establish") {
    auto add = sig("add", {"color3"}, {"color3", "float"});
    // Qualifier capitals after a type token tell variants apart.
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_add_color3FA", add));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_add_color3fa", add));
    // A type that is no type of the definition is a slip, qualifier or not.
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_add_boolean4", add));
    // Types match whatever their case.
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_mix_bsdf", sig("mix", {"BSDF"}, {"BSDF", "float"})));
    // An input type alone: dotproduct's output is a float.
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_dotproduct_vector3", sig("dotproduct", {"float"}, {"vector3", "vector3"})));
    // A node's only definition may leave its type out; a node with several may not.
    auto material = sig("surfacematerial", {"material"}, {"surfaceshader"});
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_surfacematerial", material));
    material.onlyDefinition = true;
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_surfacematerial", material));
    // The node part must be the node.
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_logical_and", sig("and", {"boolean"}, {"boolean", "boolean"})));
    // Wrong or doubled prefixes.
    CHECK_FALSE(followsNamingConvention(DefinitionKind::Implementation, "IMP_add_color3", add));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeGraph, "NG_NG_add_color3", add));
    CHECK(conventionalName(DefinitionKind::NodeDef, add) == "ND_add_color3");
}

TEST_CASE("multi-output nodes are named by an input type, or by their common output type") {
    auto separate3 = sig("separate3", {"float", "float", "float"}, {"color3"});
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_separate3_color3", separate3));
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_separate3_float", separate3));
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_separate3_color3_float", separate3));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_separate3_vector3", separate3));
    auto mixed = sig("split", {"float", "vector2"}, {"vector3"});
    CHECK(followsNamingConvention(DefinitionKind::NodeDef, "ND_split_vector3", mixed));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeDef, "ND_split_float", mixed));
    CHECK(conventionalName(DefinitionKind::NodeDef, mixed) == "ND_split_vector3");
}

TEST_CASE("target and version suffixes, in that order, only when the definition has them") {
    auto s = sig("standard_surface", {"surfaceshader"}, {"float"}, "genglsl", "1.0.0");
    CHECK(followsNamingConvention(DefinitionKind::Implementation, "IM_standard_surface_surfaceshader", s));
    CHECK(followsNamingConvention(DefinitionKind::Implementation, "IM_standard_surface_surfaceshader_genglsl", s));
    CHECK(followsNamingConvention(DefinitionKind::Implementation, "IM_standard_surface_surfaceshader_100", s));
    CHECK(followsNamingConvention(DefinitionKind::Implementation, "IM_standard_surface_surfaceshader_genglsl_100", s));
    CHECK(followsNamingConvention(DefinitionKind::Implementation, "IM_standard_surface_surfaceshader_1_0_0", s));
    CHECK(followsNamingConvention(DefinitionKind::Implementation, "IM_standard_surface_surfaceshader_1_0", s));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::Implementation, "IM_standard_surface_surfaceshader_100_genglsl", s));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::Implementation, "IM_standard_surface_surfaceshader_2_0", s));
    CHECK_FALSE(followsNamingConvention(DefinitionKind::NodeGraph, "NG_standard_surface_surfaceshader_genosl", s));
    CHECK(followsNamingConvention(DefinitionKind::NodeGraph, "NG_standard_surface_surfaceshader_100", s));
    CHECK(conventionalName(DefinitionKind::Implementation, s) == "IM_standard_surface_surfaceshader_genglsl_100");
    auto plain = sig("image", {"color3"}, {"filename"});
    CHECK_FALSE(followsNamingConvention(DefinitionKind::Implementation, "IM_image_color3_cpu", plain));
    plain.target = "cpu";
    CHECK(followsNamingConvention(DefinitionKind::Implementation, "IM_image_color3_cpu", plain));
}

namespace {

std::set<std::string> readBaseline(const std::filesystem::path& path) {
    std::ifstream in(path);
    REQUIRE_MESSAGE(in, "cannot read " << path.string());
    std::set<std::string> names;
    std::string line;
    while (std::getline(in, line)) {
        line = line.substr(0, line.find('#'));
        line.erase(line.find_last_not_of(" \t\r") + 1);
        line.erase(0, line.find_first_not_of(" \t"));
        if (line.empty()) continue;
        CHECK_MESSAGE(names.insert(line).second, line << " is listed twice");
    }
    return names;
}

}  // namespace

TEST_CASE("every definition name in libraries/ follows the convention or is in the naming baseline") {
    std::set<std::string> baseline = readBaseline(ourlibs::root() / "naming_exceptions.txt");
    std::vector<Document> documents;
    for (const std::string& file : ourlibs::definitionFiles()) documents.push_back(ourlibs::load(file));
    for (const std::string& file : ourlibs::files())
        if (file.find("_impl.mtlx") != std::string::npos) documents.push_back(ourlibs::load(file));
    std::map<std::string, const Element*> nodedefs;
    for (const Document& d : documents)
        for (const Element* nd : d.root.childElements("nodedef")) nodedefs[std::string(nd->name())] = nd;
    REQUIRE(nodedefs.size() > 700);

    std::set<std::string> usedExceptions;
    std::size_t conventional = 0;
    for (const auto& [name, nd] : nodedefs) {
        bool follows = followsNamingConvention(DefinitionKind::NodeDef, name, ourlibs::signatureOf(*nd, nodedefs));
        if (follows) ++conventional;
        CHECK_MESSAGE(!(follows && baseline.count(name)), name << " follows the convention: remove it from the baseline");
        CHECK_MESSAGE((follows || baseline.count(name)), name << " breaks the convention and is not in the baseline");
        if (!follows) usedExceptions.insert(name);
    }
    // Implementations and nodegraphs follow the convention, or mirror a baselined nodedef's name.
    std::size_t implementations = 0;
    for (const Document& d : documents)
        for (const std::string category : {"implementation", "nodegraph"})
            for (const Element* e : d.root.childElements(category)) {
                std::string name(e->name());
                auto nd = nodedefs.find(std::string(e->attribute("nodedef")));
                REQUIRE_MESSAGE(nd != nodedefs.end(), name << " implements an unknown nodedef");
                DefinitionSignature s = ourlibs::signatureOf(*nd->second, nodedefs);
                s.target = std::string(e->attribute("target"));
                DefinitionKind kind = category == std::string("nodegraph") ? DefinitionKind::NodeGraph : DefinitionKind::Implementation;
                std::string rest = nd->first.substr(3);
                bool mirrors = baseline.count(nd->first) &&
                               (name == std::string(definitionPrefix(kind)) + rest ||
                                (!s.target.empty() && name == std::string(definitionPrefix(kind)) + rest + "_" + s.target));
                CHECK_MESSAGE((followsNamingConvention(kind, name, s) || mirrors || baseline.count(name)),
                              name << " breaks the convention and is not in the baseline");
                ++implementations;
            }
    for (const std::string& name : baseline)
        CHECK_MESSAGE(usedExceptions.count(name), name << " is in the baseline but is no definition in libraries/ that breaks the convention");
    MESSAGE(nodedefs.size() << " nodedefs (" << conventional << " conventional, " << usedExceptions.size()
                            << " baselined), " << implementations << " implementations/nodegraphs checked");
}

TEST_CASE("definition names are unique across libraries/") {
    std::map<std::string, std::map<std::string, std::string>> seen;  // category -> name -> file
    for (const std::string& file : ourlibs::files()) {
        mxkit::ReadResult read = mxkit::readDocumentFromFile(ourlibs::root() / file);
        REQUIRE_MESSAGE(read.document, file);
        for (const Element* e : read.document->root.childElements()) {
            if (e->name().empty()) continue;
            auto [at, fresh] = seen[e->category].emplace(std::string(e->name()), file);
            CHECK_MESSAGE(fresh, e->category << " " << e->name() << " is defined in " << at->second << " and " << file);
        }
    }
    CHECK(seen["nodedef"].size() == 703 + 42 + 26 + 15 + 4 + 20 + 3 + 3);
    CHECK(seen["targetdef"].size() == 7);
}
