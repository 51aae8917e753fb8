// mxdiff's comparison: each interface change kind on a small library pair (tests/data/diff/kinds), rename
// detection, a reordered and reformatted library that is no change, and a look change computed by hand.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "mxkit/diff/content.h"
#include "mxkit/diff/diff.h"
#include "mxkit/diff/documents.h"
#include "mxkit/diff/git.h"
#include "mxkit/diff/report.h"
#include "temp_tree.h"

using namespace mxkit;
using namespace mxkit::diff;
using mxkit_test::TempTree;
namespace fs = std::filesystem;

namespace {

fs::path data(const std::string& relative) { return fs::path(MXKIT_TEST_DATA) / "diff" / relative; }

LibraryVersion version(const fs::path& path, bool embedded = false) {
    Diagnostics problems;
    VersionOptions options;
    options.useDefaultLibraries = embedded;
    std::optional<LibraryVersion> v = loadVersion(path, path.filename().string(), options, problems);
    REQUIRE(v);
    return std::move(*v);
}

using Row = std::tuple<std::string, std::string, std::string>;  // kind, element, severity

std::vector<Row> rows(const std::vector<Change>& changes) {
    std::vector<Row> out;
    for (const Change& c : changes) out.emplace_back(c.kind, c.element, impactWord(c.impact));
    std::sort(out.begin(), out.end());
    return out;
}

const Change* find(const std::vector<Change>& changes, const std::string& kind, const std::string& element) {
    for (const Change& c : changes)
        if (c.kind == kind && c.element == element) return &c;
    return nullptr;
}

}  // namespace

TEST_CASE("mxdiff: each interface change kind, with its severity") {
    LibraryVersion oldVersion = version(data("kinds/old.mtlx"));
    LibraryVersion newVersion = version(data("kinds/new.mtlx"));
    InterfaceDiff d = compareInterfaces(oldVersion, newVersion);
    std::vector<Row> expected = {
        {"default-version-moved", "ND_vers_v2", "look"},
        {"implementation-added", "ND_impl_float", "compatible"},
        {"implementation-removed", "ND_impl_float", "breaking"},
        {"inherit-changed", "ND_child", "look"},
        {"input-added", "ND_ports_float/added_default", "compatible"},
        {"input-added", "ND_ports_float/added_nodefault", "breaking"},
        {"input-default-changed", "ND_ports_float/dflt", "look"},
        {"input-enum-changed", "ND_ports_float/choice", "look"},
        {"input-enum-changed", "ND_ports_float/more", "compatible"},
        {"input-removed", "ND_ports_float/gone", "breaking"},
        {"input-renamed", "ND_ports_float/new_in", "breaking"},
        {"input-type-changed", "ND_ports_float/retype", "breaking"},
        {"nodedef-added", "ND_added_float", "compatible"},
        {"nodedef-removed", "ND_removed_float", "breaking"},
        {"nodedef-renamed", "ND_newname_float", "breaking"},
        {"nodegroup-changed", "ND_group_float", "compatible"},
        {"output-added", "ND_outs/d", "compatible"},
        {"output-added", "ND_single_float/extra", "breaking"},
        {"output-removed", "ND_outs/c", "breaking"},
        {"output-type-changed", "ND_outs/b", "breaking"},
        {"typedef-changed", "T_added", "compatible"},
        {"typedef-changed", "T_changed", "breaking"},
        {"typedef-changed", "T_gone", "breaking"},
        {"version-changed", "ND_ver_float", "breaking"},
    };
    CHECK(rows(d.changes) == expected);

    SUBCASE("values and locations") {
        const Change* renamed = find(d.changes, "nodedef-renamed", "ND_newname_float");
        REQUIRE(renamed);
        CHECK(*renamed->oldValue == "ND_oldname_float");
        CHECK(*renamed->newValue == "ND_newname_float");
        CHECK(d.matched.at("ND_newname_float") == "ND_oldname_float");
        const Change* input = find(d.changes, "input-renamed", "ND_ports_float/new_in");
        REQUIRE(input);
        CHECK(*input->oldValue == "old_in");
        const Change* dflt = find(d.changes, "input-default-changed", "ND_ports_float/dflt");
        REQUIRE(dflt);
        CHECK(*dflt->oldValue == "0.2");
        CHECK(*dflt->newValue == "0.3");
        CHECK(dflt->location.line == 17);  // in NEW
        CHECK(dflt->location.path().find("new.mtlx") != std::string::npos);
        const Change* removed = find(d.changes, "nodedef-removed", "ND_removed_float");
        REQUIRE(removed);
        CHECK(removed->location.path().find("old.mtlx") != std::string::npos);  // a removal points into OLD
        CHECK(removed->location.line == 6);
        const Change* target = find(d.changes, "implementation-removed", "ND_impl_float");
        REQUIRE(target);
        CHECK(*target->oldValue == "genosl");
    }
}

TEST_CASE("mxdiff: a nodedef with another implementation is not taken for a rename") {
    TempTree tree;
    std::string head = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n";
    fs::path o = tree.write("old.mtlx", head + R"(<nodedef name="ND_a" node="n"><output name="out" type="float"/></nodedef>
<implementation name="IM_a" nodedef="ND_a" target="genglsl" function="f"/></materialx>)");
    fs::path n = tree.write("new.mtlx", head + R"(<nodedef name="ND_b" node="n"><output name="out" type="float"/></nodedef>
<implementation name="IM_b" nodedef="ND_b" target="genglsl" function="g"/></materialx>)");
    InterfaceDiff d = compareInterfaces(version(o), version(n));
    CHECK(rows(d.changes) == std::vector<Row>{{"nodedef-added", "ND_b", "compatible"}, {"nodedef-removed", "ND_a", "breaking"}});
}

TEST_CASE("mxdiff: a library reordered and reformatted is no change") {
    LibraryVersion oldVersion = version(data("reorder/old.mtlx"), true);
    LibraryVersion newVersion = version(data("reorder/new.mtlx"), true);
    DiffResult d = compareLibraries(oldVersion, newVersion);
    CHECK(d.changes.empty());
    CHECK(d.evaluated == 0);  // nothing even asks to be evaluated
    CHECK(normalizedValue("0.5, 0.5") == normalizedValue("0.5 0.5"));
    CHECK(normalizedValue(" 1 ,2 ") == "1,2");
}

TEST_CASE("mxdiff: a look change whose delta is known") {
    LibraryVersion oldVersion = version(data("look/old.mtlx"), true);
    LibraryVersion newVersion = version(data("look/new.mtlx"), true);
    DiffResult d = compareLibraries(oldVersion, newVersion);
    std::string firstNote = d.notes.empty() ? std::string() : d.notes.front().message;
    INFO(firstNote);
    CHECK(d.evaluated == 1);  // ND_tweak_float; ND_same_float is unchanged
    REQUIRE(d.changes.size() == 1);
    const Change& c = d.changes[0];
    CHECK(c.kind == "look-changed");
    CHECK(c.element == "ND_tweak_float/out");
    CHECK(c.impact == Impact::Look);
    // old 2 in, new in + 0.5: |in - 0.5| is largest, 0.5, at the default in = 1.
    REQUIRE(c.lookDelta);
    CHECK(*c.lookDelta == doctest::Approx(0.5).epsilon(1e-6));

    SUBCASE("the random input values stay within the ui range and are seeded") {
        const NodeDef* nd = newVersion.evaluation.nodeDef("ND_tweak_float");
        REQUIRE(nd);
        auto sets = sampleInputValues(newVersion.evaluation, *nd, LookOptions{});
        REQUIRE(sets.size() == 8);
        CHECK(sets[0].empty());
        for (std::size_t s = 1; s < sets.size(); ++s) {
            REQUIRE(sets[s].size() == 1);
            float v = std::stof(sets[s][0].second);
            CHECK(v >= 0.0f);
            CHECK(v <= 1.0f);
        }
        CHECK(sampleInputValues(newVersion.evaluation, *nd, LookOptions{}) == sets);
    }
}

TEST_CASE("mxdiff: --documents lists the nodes and materials using a changed nodedef") {
    TempTree tree;
    fs::path doc = tree.write("uses.mtlx", R"(<?xml version="1.0"?>
<materialx version="1.39">
  <ports name="p1" type="float">
    <input name="dflt" type="float" value="0.7" />
  </ports>
  <standard_surface name="ss" type="surfaceshader">
    <input name="base" type="float" nodename="p1" />
  </standard_surface>
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="ss" />
  </surfacematerial>
  <group name="g1" type="float" />
</materialx>
)");
    LibraryVersion oldVersion = version(data("kinds/old.mtlx"), true);
    LibraryVersion newVersion = version(data("kinds/new.mtlx"), true);
    InterfaceDiff d = compareInterfaces(oldVersion, newVersion);
    Diagnostics problems = markAffected(d.changes, d, oldVersion, {doc}, SearchPath{});
    CHECK(problems.empty());
    const Change* gone = find(d.changes, "input-removed", "ND_ports_float/gone");
    REQUIRE(gone);
    REQUIRE(gone->affected.size() == 2);
    CHECK(gone->affected[0].find(":3:3: p1") != std::string::npos);
    CHECK(gone->affected[1].find(":9:3: material M") != std::string::npos);
    // A compatible change lists nobody.
    const Change* group = find(d.changes, "nodegroup-changed", "ND_group_float");
    REQUIRE(group);
    CHECK(group->affected.empty());
}

TEST_CASE("mxdiff: JSON report") {
    LibraryVersion oldVersion = version(data("kinds/old.mtlx"));
    LibraryVersion newVersion = version(data("kinds/new.mtlx"));
    InterfaceDiff d = compareInterfaces(oldVersion, newVersion);
    DiffReport report{"old.mtlx", "new.mtlx", d.changes};
    nlohmann::json j = nlohmann::json::parse(formatReport(report, ReportFormat::Json));
    CHECK(j["tool"] == "mxdiff");
    CHECK(j["old"] == "old.mtlx");
    CHECK(j["summary"]["breaking"] == 13);
    CHECK(j["summary"]["look"] == 4);
    CHECK(j["summary"]["compatible"] == 7);
    CHECK(j["changes"].size() == d.changes.size());
    for (const auto& c : j["changes"]) {
        CHECK(c.contains("kind"));
        CHECK(!c.contains("look_delta"));
    }
    nlohmann::json sarif = nlohmann::json::parse(formatReport(report, ReportFormat::Sarif));
    CHECK(sarif["runs"][0]["tool"]["driver"]["name"] == "mxdiff");
    CHECK(sarif["runs"][0]["results"].size() == d.changes.size());
}

TEST_CASE("mxdiff: a git revision's library, read with git show") {
    if (std::system("git --version > /dev/null 2>&1") != 0) return;
    TempTree tree;
    tree.write("repo/lib/a.mtlx", "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                                  "<nodedef name=\"ND_a\" node=\"a\"><input name=\"x\" type=\"float\" value=\"1\"/>"
                                  "<output name=\"out\" type=\"float\"/></nodedef></materialx>\n");
    std::string repo = (tree / "repo").string();
    std::string git = "git -C '" + repo + "' -c user.name=t -c user.email=t@t ";
    REQUIRE(std::system((git + "init -q && " + git + "add . && " + git + "commit -q -m one").c_str()) == 0);
    tree.write("repo/lib/a.mtlx", "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                                  "<nodedef name=\"ND_a\" node=\"a\"><output name=\"out\" type=\"float\"/></nodedef></materialx>\n");
    TemporaryFolder into;
    Extracted at = extractAtRevision("HEAD", tree / "repo/lib", into.path());
    REQUIRE(at.error.empty());
    CHECK(at.shownAs == "HEAD:lib");
    LibraryVersion oldVersion = version(at.path);
    oldVersion.shownAs = at.shownAs;
    InterfaceDiff d = compareInterfaces(oldVersion, version(tree / "repo/lib"));
    REQUIRE(d.changes.size() == 1);
    CHECK(d.changes[0].kind == "input-removed");
    CHECK(d.changes[0].location.path() == "HEAD:lib/a.mtlx");

    CHECK(!extractAtRevision("no-such-revision", tree / "repo/lib", into.path()).error.empty());
    CHECK(!extractAtRevision("HEAD", tree.root(), into.path()).error.empty());  // not a working tree
}

TEST_CASE("mxdiff: coverage through target inheritance, and an implementation for every target") {
    TempTree tree;
    std::string head = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                       "<targetdef name=\"glsl\"/><targetdef name=\"msl\" inherit=\"glsl\"/><targetdef name=\"osl\"/>\n"
                       "<nodedef name=\"ND_n\" node=\"n\"><output name=\"out\" type=\"float\"/></nodedef>\n";
    // OLD: a graph for every target; NEW: glsl and osl implementations, msl by inheriting glsl.
    fs::path o = tree.write("old.mtlx", head + "<nodegraph name=\"NG_n\" nodedef=\"ND_n\"><constant name=\"c\" type=\"float\"/>"
                                               "<output name=\"out\" type=\"float\" nodename=\"c\"/></nodegraph></materialx>");
    fs::path n = tree.write("new.mtlx", head + "<implementation name=\"IM_n_glsl\" nodedef=\"ND_n\" target=\"glsl\" function=\"f\"/>"
                                               "<implementation name=\"IM_n_osl\" nodedef=\"ND_n\" target=\"osl\" function=\"f\"/></materialx>");
    CHECK(compareInterfaces(version(o), version(n)).changes.empty());
    // Without the osl implementation, osl is no longer covered.
    fs::path lost = tree.write("lost.mtlx", head + "<implementation name=\"IM_n_glsl\" nodedef=\"ND_n\" target=\"glsl\" function=\"f\"/></materialx>");
    InterfaceDiff d = compareInterfaces(version(o), version(lost));
    REQUIRE(d.changes.size() == 1);
    CHECK(d.changes[0].kind == "implementation-removed");
    CHECK(*d.changes[0].oldValue == "osl");
}

TEST_CASE("mxdiff: a nodedef whose inputs differ from those its native kernel takes is not evaluated") {
    // As 1.38's heighttonormal: no texcoord input, which the 1.39 kernel takes by position.
    TempTree tree;
    auto library = [&](const std::string& file, const std::string& scale) {
        return tree.write(file, "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                                "<nodedef name=\"ND_heighttonormal_vector3\" node=\"heighttonormal\">"
                                "<input name=\"in\" type=\"float\" value=\"0.0\"/><input name=\"scale\" type=\"float\" value=\"" +
                                    scale + "\"/><output name=\"out\" type=\"vector3\"/></nodedef></materialx>\n");
    };
    DiffResult d = compareLibraries(version(library("old.mtlx", "1.0"), true), version(library("new.mtlx", "2.0"), true));
    CHECK(d.evaluated == 0);
    REQUIRE(d.notes.size() == 1);
    CHECK(d.notes[0].message.find("the native kernel of ND_heighttonormal_vector3 takes other inputs") != std::string::npos);
    REQUIRE(d.changes.size() == 1);
    CHECK(d.changes[0].kind == "input-default-changed");
}

TEST_CASE("mxdiff: a legacy OLD is compared as upgraded to 1.39") {
    // 1.36: the nodedef's type is its output, its uniform inputs are parameters; 1.39 reads it as NEW says.
    TempTree tree;
    fs::path o = tree.write("old.mtlx", "<?xml version=\"1.0\"?>\n<materialx version=\"1.36\">\n"
                                        "<nodedef name=\"ND_pick_float\" node=\"pick\" type=\"float\">"
                                        "<parameter name=\"mode\" type=\"string\" value=\"a\"/>"
                                        "<input name=\"in\" type=\"float\" value=\"0.5\"/></nodedef></materialx>\n");
    fs::path n = tree.write("new.mtlx", "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                                        "<nodedef name=\"ND_pick_float\" node=\"pick\">"
                                        "<input name=\"mode\" type=\"string\" value=\"a\" uniform=\"true\"/>"
                                        "<input name=\"in\" type=\"float\" value=\"0.5\"/><output name=\"out\" type=\"float\"/>"
                                        "</nodedef></materialx>\n");
    InterfaceDiff d = compareInterfaces(version(o), version(n));
    CHECK(rows(d.changes).empty());
}
