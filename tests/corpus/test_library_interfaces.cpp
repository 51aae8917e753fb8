// mxkit's libraries/ against the official MaterialX libraries: the interface of every official nodedef (of
// every library: stdlib, pbrlib, bxdf with Lama and the translation nodes, cmlib, lights, nprlib), the data
// types, units and geometric properties, the targets and the CPU implementations. The interface is every
// attribute of the nodedef and of each of its inputs, outputs and tokens, except documentation and purely-UI
// attributes (docs/libraries.md, "What is kept"); values compare after normalising whitespace.
#include <doctest/doctest.h>

#include <filesystem>
#include <map>
#include <set>

#include "../unit/our_libraries.h"
#include "corpus.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/target_types.h"

using namespace mxkit;

namespace {

const std::set<std::string>& leftOut() {
    static const std::set<std::string> names = {"doc",       "uiname",    "uifolder", "uimin",      "uimax",
                                                "uisoftmin", "uisoftmax", "uistep",   "uiadvanced", "hint"};
    return names;
}

// Runs of whitespace become one space, and none is kept at either end or beside a comma.
std::string normalise(std::string_view text) {
    std::string out;
    bool space = false;
    for (char c : text) {
        if (std::isspace(static_cast<unsigned char>(c))) {
            space = true;
            continue;
        }
        if (space && !out.empty() && out.back() != ',' && c != ',') out += ' ';
        space = false;
        out += c;
    }
    return out;
}

std::map<std::string, std::string> interfaceAttributes(const Element& e) {
    std::map<std::string, std::string> out;
    for (const Attribute& a : e.attributes)
        if (!leftOut().count(a.name)) out[a.name] = normalise(a.value);
    return out;
}

void compareAttributes(const std::string& where, const Element& ours, const Element& official,
                       std::vector<std::string>& differences) {
    auto a = interfaceAttributes(ours), b = interfaceAttributes(official);
    for (const auto& [name, value] : b) {
        auto at = a.find(name);
        if (at == a.end()) differences.push_back(where + ": attribute '" + name + "' is missing (official '" + value + "')");
        else if (at->second != value)
            differences.push_back(where + ": attribute '" + name + "' is '" + at->second + "', official '" + value + "'");
    }
    for (const auto& [name, value] : a)
        if (!b.count(name)) differences.push_back(where + ": attribute '" + name + "' ('" + value + "') is not official");
}

// Attributes, then the children in order (category and name), then each child recursively.
void compareElements(const std::string& where, const Element& ours, const Element& official,
                     std::vector<std::string>& differences) {
    compareAttributes(where, ours, official, differences);
    std::vector<const Element*> a = ours.childElements(), b = official.childElements();
    auto describe = [](const std::vector<const Element*>& list) {
        std::string s;
        for (const Element* e : list) s += (s.empty() ? "" : " ") + e->category + ":" + std::string(e->name());
        return s;
    };
    if (describe(a) != describe(b)) {
        differences.push_back(where + ": children are [" + describe(a) + "], official [" + describe(b) + "]");
        return;
    }
    for (std::size_t i = 0; i < a.size(); ++i)
        compareElements(where + " " + a[i]->category + " '" + std::string(a[i]->name()) + "'", *a[i], *b[i], differences);
}

Document readOfficial(const std::string& relative) {
    ReadResult read = readDocumentFromFile(corpusRoot() / "materialx/libraries" / relative);
    REQUIRE_MESSAGE(read.document, "cannot read the official " << relative);
    return std::move(*read.document);
}

std::map<std::string, const Element*> byName(const std::vector<Document>& documents, std::string_view category) {
    std::map<std::string, const Element*> out;
    for (const Document& d : documents)
        for (const Element* e : d.root.childElements(category)) out[std::string(e->name())] = e;
    return out;
}

void report(const std::vector<std::string>& differences) {
    for (const std::string& d : differences) FAIL_CHECK(d);
    CHECK(differences.empty());
}

// The official definition files: every .mtlx of the corpus's libraries/ outside the target folders (those
// hold implementations and source code, which mxkit does not carry).
std::vector<Document> officialDefinitionFiles() {
    std::vector<Document> out;
    const std::filesystem::path root = corpusRoot() / "materialx/libraries";
    for (const std::filesystem::path& file : corpusDocuments("materialx/libraries")) {
        std::string relative = std::filesystem::relative(file, root).generic_string();
        if (relative.find("/gen") != std::string::npos || relative.rfind("targets/", 0) == 0) continue;
        out.push_back(readOfficial(relative));
    }
    return out;
}

// Every .mtlx of libraries/, each read alone (XIncludes not expanded, so nothing is counted twice).
std::vector<Document> ourFiles() {
    std::vector<Document> out;
    for (const std::string& file : ourlibs::files()) {
        ReadResult read = readDocumentFromFile(ourlibs::root() / file);
        REQUIRE_MESSAGE(read.document, "cannot read " << file);
        out.push_back(std::move(*read.document));
    }
    return out;
}

// Compares the elements of one category by name: each official one must be in libraries/ with the same
// interface, and each of ours must be official.
std::size_t compareCategory(const char* category, const std::vector<Document>& ours, const std::vector<Document>& official,
                            std::vector<std::string>& differences) {
    auto mine = byName(ours, category), theirs = byName(official, category);
    std::size_t compared = 0;
    for (const auto& [name, e] : theirs) {
        auto at = mine.find(name);
        if (at == mine.end()) {
            differences.push_back(std::string(category) + " " + name + " is missing from libraries/");
            continue;
        }
        compareElements(std::string(category) + " " + name, *at->second, *e, differences);
        ++compared;
    }
    for (const auto& [name, e] : mine)
        if (!theirs.count(name))
            differences.push_back(std::string(category) + " " + name + " is not an official " + category);
    return compared;
}

}  // namespace

TEST_CASE("every official nodedef has the same interface in libraries/") {
    std::vector<Document> ours = ourFiles(), official = officialDefinitionFiles();
    std::vector<std::string> differences;
    std::size_t compared = compareCategory("nodedef", ours, official, differences);
    report(differences);
    // stdlib 703, pbrlib 42, bxdf 26 (+ 15 Lama, 4 translation), cmlib 20, lights 3, nprlib 3.
    CHECK(compared == 703 + 42 + 26 + 15 + 4 + 20 + 3 + 3);
    MESSAGE("compared " << compared << " nodedefs, " << differences.size() << " differences");
}

TEST_CASE("the official data types, units and geometric properties are those of libraries/") {
    std::vector<Document> ours = ourFiles(), official = officialDefinitionFiles();
    std::vector<std::string> differences;
    std::size_t compared = 0;
    for (const char* category : {"typedef", "unittypedef", "unitdef", "geompropdef"})
        compared += compareCategory(category, ours, official, differences);
    // Nodegraphs and implementations are mxkit's own; any other category would be a definition this test does
    // not compare yet.
    const std::set<std::string> known = {"nodedef",     "nodegraph", "implementation", "typedef",
                                         "unittypedef", "unitdef",   "geompropdef"};
    for (const Document& d : official)
        for (const Element* e : d.root.childElements())
            if (!known.count(e->category)) differences.push_back("official " + e->category + " " + std::string(e->name()) + " is not compared");
    report(differences);
    // stdlib's 28 types, pbrlib's BSDF, EDF and VDF, 2 unit types with their 2 unitdefs, 9 geomprops + Vworld.
    CHECK(compared == 28 + 3 + 2 + 2 + 9 + 1);
}

TEST_CASE("the targets library holds the official targetdefs, with their inherit relations, and cpu") {
    Document ours = ourlibs::load("targets/targets_defs.mtlx");
    std::map<std::string, const Element*> mine;
    for (const Element* t : ours.root.childElements("targetdef")) mine[std::string(t->name())] = t;
    std::vector<std::string> differences;
    std::size_t compared = 0;
    for (const char* file : {"genglsl", "genosl", "genmdl", "genmsl", "genslangl", "essl"}) {
        Document official = readOfficial(std::string("targets/") + file + ".mtlx");
        for (const Element* t : official.root.childElements("targetdef")) {
            auto at = mine.find(std::string(t->name()));
            if (at == mine.end()) differences.push_back("targetdef " + std::string(t->name()) + " is missing");
            else compareElements("targetdef " + at->first, *at->second, *t, differences), ++compared;
        }
    }
    report(differences);
    CHECK(compared == 6);
    REQUIRE(mine.count("cpu"));
    CHECK(mine["cpu"]->attribute("inherit").empty());
    CHECK(mine.size() == 7);
}

TEST_CASE("stdlib's cpu implementations cover every data-typed nodedef the supplemental nodegraphs do not") {
    Document defs = ourlibs::load("stdlib/stdlib_defs.mtlx");
    Document impls = ourlibs::load("stdlib/cpu/stdlib_cpu_impl.mtlx");
    const std::set<std::string> byGraphs = {"tiledimage", "triplanarprojection", "ramp4",     "place2d",
                                            "safepower",  "contrast",            "range",     "hsvadjust",
                                            "saturate",   "separate2",           "separate3", "separate4"};
    // What the cpu target implements, as its targetdef declares it (mxkit/library/target_types.h).
    Document targets = ourlibs::load("targets/targets_defs.mtlx");
    const std::vector<std::string> unimplemented = unimplementedTypes(
        [&](std::string_view name) -> const Element* {
            for (const Element* t : targets.root.childElements("targetdef"))
                if (t->name() == name) return t;
            return nullptr;
        },
        "cpu");
    REQUIRE(!unimplemented.empty());
    std::map<std::string, const Element*> implementationOf;
    for (const Element* im : impls.root.childElements("implementation")) {
        std::string nodedef(im->attribute("nodedef"));
        CHECK_MESSAGE(implementationOf.emplace(nodedef, im).second, nodedef << " has two cpu implementations");
        CHECK(im->attribute("target") == "cpu");
    }
    std::size_t expected = 0;
    for (const Element* nd : defs.root.childElements("nodedef")) {
        std::string name(nd->name());
        bool wanted = implementable(*nd, unimplemented) && !byGraphs.count(std::string(nd->attribute("node")));
        auto at = implementationOf.find(name);
        CHECK_MESSAGE(wanted == (at != implementationOf.end()),
                      name << (wanted ? " has no cpu implementation" : " must not have a cpu implementation"));
        if (at == implementationOf.end()) continue;
        ++expected;
        CHECK(at->second->name() == "IM_" + name.substr(3) + "_cpu");
        CHECK(at->second->attribute("function") == "mx_" + std::string(nd->attribute("node")));
        implementationOf.erase(at);
    }
    for (const auto& [nodedef, im] : implementationOf) FAIL_CHECK(im->name() << " implements unknown nodedef " << nodedef);
    CHECK(expected > 550);
    MESSAGE(expected << " cpu implementations");
}
