// The lint framework: rule registry, configuration, globs, baselines, report formats, generated docs.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mxkit/lint/baseline.h"
#include "mxkit/lint/config.h"
#include "mxkit/lint/linter.h"
#include "mxkit/lint/report.h"
#include "mxkit/lint/rules/spec/spec_graph.h"
#include "temp_tree.h"

namespace fs = std::filesystem;
using namespace mxkit;
using namespace mxkit::lint;

namespace {

Finding finding(std::string rule, Severity severity, std::string file, unsigned line, std::string message,
                std::string element = "NG_a/n1") {
    Finding f;
    f.diagnostic.code = std::move(rule);
    f.diagnostic.severity = severity;
    f.diagnostic.message = std::move(message);
    f.diagnostic.location.file = std::make_shared<std::string>(std::move(file));
    f.diagnostic.location.line = line;
    f.diagnostic.location.column = 3;
    f.element = std::move(element);
    return f;
}

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST_CASE("lint registry: ids, texts, families") {
    std::set<std::string_view> ids;
    REQUIRE(allRules().size() >= 30);
    std::regex idPattern("^[a-z]+/[a-z0-9-]+$");
    for (const Rule* r : allRules()) {
        CAPTURE(std::string(r->id));
        CHECK(ids.insert(r->id).second);
        CHECK(std::regex_match(std::string(r->id), idPattern));
        CHECK_FALSE(r->summary.empty());
        CHECK_FALSE(r->what.empty());
        CHECK_FALSE(r->why.empty());
        CHECK_FALSE(r->fix.empty());
        CHECK(findRule(r->id) == r);
        CHECK(explainRule(*r).find(r->what) != std::string::npos);
    }
    CHECK(ruleMatches("spec", "spec/duplicate-name"));
    CHECK(ruleMatches("spec/duplicate-name", "spec/duplicate-name"));
    CHECK_FALSE(ruleMatches("spe", "spec/duplicate-name"));
    CHECK_FALSE(ruleMatches("spec/duplicate", "spec/duplicate-name"));
    CHECK(patternKnown("xml"));
    CHECK_FALSE(patternKnown("naming/nope"));
}

TEST_CASE("lint docs: docs/rules/ is what the rules generate") {
    fs::path docs = fs::path(MXKIT_TEST_DATA).parent_path().parent_path() / "docs" / "rules";
    CHECK_MESSAGE(readText(docs / "README.md") == rulesIndexMarkdown(),
                  "docs/rules/README.md is stale: run scripts/generate-rule-docs.sh");
    for (const std::string& family : ruleFamilies())
        CHECK_MESSAGE(readText(docs / (family + ".md")) == rulesMarkdown(family),
                      "docs/rules/" << family << ".md is stale: run scripts/generate-rule-docs.sh");
}

TEST_CASE("lint config: every key") {
    std::string text = R"({
  "select": ["spec", "xml"],
  "ignore": ["spec/unknown-colorspace"],
  "severity": {"spec/duplicate-definition": "error", "xml": "off", "spec/enum-value": "info"},
  "per-file-ignores": {"legacy/**/*.mtlx": ["spec"], "old.mtlx": ["spec/version"]},
  "targets": ["genglsl"],
  "libraries": ["libs"],
  "paths": ["textures"]
})";
    ConfigResult r = parseConfig(text, "/studio/.mxlint.json");
    REQUIRE_FALSE(r.error);
    const LintConfig& c = *r.config;
    REQUIRE(c.select);
    CHECK(c.select->size() == 2);
    CHECK(c.ignore == std::vector<std::string>{"spec/unknown-colorspace"});
    CHECK(c.severity.size() == 3);
    CHECK(c.targets == std::vector<std::string>{"genglsl"});
    CHECK(c.libraries == std::vector<fs::path>{"/studio/libs"});
    CHECK(c.paths == std::vector<fs::path>{"/studio/textures"});

    LintOptions options;
    const Rule* dup = findRule("spec/duplicate-definition");
    const Rule* color = findRule("spec/unknown-colorspace");
    const Rule* syntax = findRule("xml/syntax");
    const Rule* enumValue = findRule("spec/enum-value");
    const Rule* unused = findRule("lint/unused-suppression");
    CHECK(effectiveSeverity(*dup, options, &c, "/studio/a.mtlx") == Severity::Error);
    CHECK_FALSE(effectiveSeverity(*color, options, &c, "/studio/a.mtlx"));
    CHECK_FALSE(effectiveSeverity(*syntax, options, &c, "/studio/a.mtlx"));  // xml: off
    CHECK(effectiveSeverity(*enumValue, options, &c, "/studio/a.mtlx") == Severity::Note);
    CHECK_FALSE(effectiveSeverity(*unused, options, &c, "/studio/a.mtlx"));  // not selected
    CHECK_FALSE(effectiveSeverity(*dup, options, &c, "/studio/legacy/x/y.mtlx"));
    CHECK_FALSE(effectiveSeverity(*findRule("spec/version"), options, &c, "/studio/sub/old.mtlx"));
    CHECK(effectiveSeverity(*findRule("spec/version"), options, &c, "/studio/sub/new.mtlx"));
    // The command line's --select replaces the configuration's; --ignore adds to it.
    options.select = std::vector<std::string>{"lint"};
    CHECK(effectiveSeverity(*unused, options, &c, "/studio/a.mtlx"));
    CHECK_FALSE(effectiveSeverity(*dup, options, &c, "/studio/a.mtlx"));
    options.select.reset();
    options.ignore = {"spec/duplicate-definition"};
    CHECK_FALSE(effectiveSeverity(*dup, options, &c, "/studio/a.mtlx"));
    options.ignore.clear();
    options.warningsAsErrors = true;
    CHECK(effectiveSeverity(*findRule("spec/missing-version"), options, nullptr, "/a.mtlx") == Severity::Error);
}

TEST_CASE("lint config: bad input is an error with file:line:col") {
    struct Case {
        const char* text;
        unsigned line, column;
        const char* message;
    };
    for (const Case& c : {Case{"{\n  \"selct\": []\n}", 2, 3, "unknown key 'selct'"},
                          Case{"{\n  \"select\": \"spec\"\n}", 2, 3, "'select' must be a list of strings"},
                          Case{"{\n  \"ignore\": [\"nosuch/rule\"]\n}", 2, 3, "names no rule or family"},
                          Case{"{\n  \"severity\": {\n    \"spec\": \"loud\"\n  }\n}", 3, 5, "must be \"error\""},
                          Case{"{\n  \"per-file-ignores\": {\"*.mtlx\": \"spec\"}\n}", 2, 24, "must be a list"},
                          Case{"[1, 2]", 1, 1, "must be a JSON object"},
                          Case{"{\n  \"select\": [\"spec\",\n}", 3, 1, "invalid JSON"}}) {
        CAPTURE(c.text);
        ConfigResult r = parseConfig(c.text, "/p/.mxlint.json");
        REQUIRE(r.error);
        CHECK(r.error->location.line == c.line);
        CHECK(r.error->location.column == c.column);
        CHECK(r.error->message.find(c.message) != std::string::npos);
        CHECK(r.error->location.path() == "/p/.mxlint.json");
    }
}

TEST_CASE("lint config: found by walking up, nearest wins") {
    fs::path root = fs::temp_directory_path() / "mxkit_lint_config_walk";
    fs::remove_all(root);
    fs::create_directories(root / "a" / "b");
    std::ofstream(root / ".mxlint.json") << "{}";
    std::ofstream(root / "a" / "b" / ".mxlint.json") << "{}";
    CHECK(findConfig(root / "a" / "b" / "x.mtlx") == root / "a" / "b" / ".mxlint.json");
    CHECK(findConfig(root / "a" / "x.mtlx") == root / ".mxlint.json");
    CHECK(findConfig(root / "a") == root / ".mxlint.json");
    fs::remove_all(root);
}

TEST_CASE("lint glob") {
    CHECK(globMatches("*.mtlx", "a.mtlx"));
    CHECK_FALSE(globMatches("*.mtlx", "d/a.mtlx"));
    CHECK(globMatches("**/*.mtlx", "a.mtlx"));
    CHECK(globMatches("**/*.mtlx", "d/e/a.mtlx"));
    CHECK(globMatches("legacy/**", "legacy/x/y.mtlx"));
    CHECK(globMatches("a?c.mtlx", "abc.mtlx"));
    CHECK_FALSE(globMatches("a?c.mtlx", "a/c.mtlx"));
    CHECK_FALSE(globMatches("legacy/*.mtlx", "legacy/x/y.mtlx"));
}

TEST_CASE("lint baseline: keyed on file, rule, element and message, not the line") {
    std::vector<Finding> before{finding("spec/unknown-node", Severity::Error, "lib/a.mtlx", 10, "no nodedef 'x'"),
                                finding("spec/unknown-node", Severity::Error, "lib/a.mtlx", 12, "no nodedef 'x'")};
    ProjectPaths paths(fs::current_path());
    BaselineResult read = parseBaseline(formatBaseline(before, paths), "baseline.json");
    REQUIRE(read.baseline);
    CHECK(read.baseline->entries.size() == 2);
    // The same findings moved down by 5 lines, plus a third identical one and a new one: only the new
    // ones remain.
    std::vector<Finding> after{finding("spec/unknown-node", Severity::Error, "lib/a.mtlx", 15, "no nodedef 'x'"),
                               finding("spec/unknown-node", Severity::Error, "lib/a.mtlx", 17, "no nodedef 'x'"),
                               finding("spec/unknown-node", Severity::Error, "lib/a.mtlx", 19, "no nodedef 'x'"),
                               finding("spec/unknown-node", Severity::Error, "lib/a.mtlx", 20, "no nodedef 'y'", "NG_a/n2")};
    BaselineMatch match = applyBaseline(*read.baseline, after, paths, {"lib/a.mtlx"});
    std::vector<Finding>& left = match.kept;
    CHECK(match.hidden == 2);
    CHECK(match.stale.empty());
    REQUIRE(left.size() == 2);
    CHECK(left[0].diagnostic.location.line == 19);
    CHECK(left[1].diagnostic.message == "no nodedef 'y'");
    for (const char* bad : {"", "[]", "{\"findings\": []}", "{\"mxlint-baseline\": 1, \"findings\": [{\"file\": 1}]}"}) {
        CAPTURE(bad);
        CHECK(parseBaseline(bad, "b.json").error);
    }
}

TEST_CASE("lint reports: json, sarif, github, text") {
    LintReport report;
    report.files = {"lib/a.mtlx", "lib/b.mtlx"};
    report.findings = {finding("spec/unknown-node", Severity::Error, "lib/a.mtlx", 4, "no nodedef, really: 100%"),
                       finding("spec/missing-version", Severity::Warning, "lib/b.mtlx", 2, "no version", ""),
                       finding("xml/raw-lt-in-attribute", Severity::Note, "lib/b.mtlx", 7, "raw '<'")};

    nlohmann::json json = nlohmann::json::parse(formatReport(report, ReportFormat::Json));
    CHECK(json["tool"] == "mxlint");
    CHECK(json["files"].size() == 2);
    REQUIRE(json["diagnostics"].size() == 3);
    CHECK(json["diagnostics"][0]["rule"] == "spec/unknown-node");
    CHECK(json["diagnostics"][0]["severity"] == "error");
    CHECK(json["diagnostics"][0]["file"] == "lib/a.mtlx");
    CHECK(json["diagnostics"][0]["line"] == 4);
    CHECK(json["diagnostics"][0]["column"] == 3);
    CHECK(json["diagnostics"][0]["element"] == "NG_a/n1");
    CHECK(json["diagnostics"][2]["severity"] == "info");
    CHECK(json["summary"] == nlohmann::json{{"files", 2}, {"errors", 1}, {"warnings", 1}, {"infos", 1}});

    nlohmann::json sarif = nlohmann::json::parse(formatReport(report, ReportFormat::Sarif));
    CHECK(sarif["version"] == "2.1.0");
    const nlohmann::json& run = sarif["runs"][0];
    CHECK(run["tool"]["driver"]["name"] == "mxlint");
    CHECK(run["tool"]["driver"]["rules"].size() == allRules().size());
    REQUIRE(run["results"].size() == 3);
    const nlohmann::json& first = run["results"][0];
    CHECK(first["ruleId"] == "spec/unknown-node");
    CHECK(first["level"] == "error");
    CHECK(run["results"][2]["level"] == "note");
    std::size_t index = first["ruleIndex"];
    CHECK(run["tool"]["driver"]["rules"][index]["id"] == "spec/unknown-node");
    CHECK_FALSE(run["tool"]["driver"]["rules"][index]["fullDescription"]["text"].get<std::string>().empty());
    CHECK_FALSE(run["tool"]["driver"]["rules"][index]["help"]["text"].get<std::string>().empty());
    CHECK(first["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] == "lib/a.mtlx");
    CHECK(first["locations"][0]["physicalLocation"]["region"]["startLine"] == 4);

    std::string github = formatReport(report, ReportFormat::Github);
    CHECK(github.find("::error file=lib/a.mtlx,line=4,col=3,title=spec/unknown-node::no nodedef, really: 100%25\n") != std::string::npos);
    CHECK(github.find("::warning file=lib/b.mtlx,line=2,col=3,title=spec/missing-version::no version\n") != std::string::npos);
    CHECK(github.find("::notice file=lib/b.mtlx,line=7") != std::string::npos);

    std::string text = formatReport(report, ReportFormat::Text);
    CHECK(text.find("lib/a.mtlx:4:3: error: no nodedef, really: 100% [spec/unknown-node]\n") == 0);
    CHECK(text.find("\x1b[") == std::string::npos);
    CHECK(formatReport(report, ReportFormat::Text, true).find("\x1b[") != std::string::npos);

    std::string stats = formatStatistics(report.findings);
    CHECK(stats.find("spec/unknown-node") != std::string::npos);
}

TEST_CASE("lint library context: a file in a library folder sees its library's definitions") {
    fs::path root = fs::temp_directory_path() / "mxkit_lint_library_context";
    fs::remove_all(root);
    fs::create_directories(root / "foo" / "materials");
    std::ofstream(root / "foo" / "foo_defs.mtlx")
        << "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <nodedef name=\"ND_foo_float\" node=\"foo\">\n"
           "    <input name=\"amount\" type=\"float\" value=\"1\"/>\n    <output name=\"out\" type=\"float\"/>\n"
           "  </nodedef>\n</materialx>\n";
    std::string material = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <foo name=\"f\" type=\"float\">\n"
                           "    <input name=\"amount\" type=\"float\" value=\"2\"/>\n  </foo>\n</materialx>\n";
    std::ofstream(root / "foo" / "materials" / "foo_mtls.mtlx") << material;
    std::ofstream(root / "outside.mtlx") << material;
    CHECK(findLibraryContext(root / "foo" / "materials" / "foo_mtls.mtlx").name == "foo");
    CHECK(findLibraryContext(root / "outside.mtlx").folder.empty());

    LintOptions options;
    options.useConfig = false;
    Linter linter(options);
    FileLint inside = linter.lintFile(root / "foo" / "materials" / "foo_mtls.mtlx");
    CHECK(inside.findings.empty());
    FileLint outside = linter.lintFile(root / "outside.mtlx");
    REQUIRE(outside.findings.size() == 1);
    CHECK(outside.findings[0].diagnostic.code == "spec/unknown-node");
    CHECK(outside.findings[0].element == "f");
    fs::remove_all(root);
}

TEST_CASE("lint library context: the cache gives the same answers, for every folder on the way up") {
    mxkit_test::TempTree tree;
    tree.write("foo/foo_defs.mtlx", "<materialx version=\"1.39\"/>\n");
    fs::path deep = tree.write("foo/materials/deeper/a.mtlx", "<materialx version=\"1.39\"/>\n");
    fs::path outside = tree.write("elsewhere/b.mtlx", "<materialx version=\"1.39\"/>\n");
    LibraryContextCache cache;
    CHECK(findLibraryContext(deep, &cache).name == "foo");
    // The folders between the file and its library were remembered with the library's answer.
    REQUIRE(cache.folders.count(fs::absolute(tree / "foo/materials").lexically_normal()) == 1);
    CHECK(cache.folders.at(fs::absolute(tree / "foo/materials").lexically_normal()).name == "foo");
    CHECK(findLibraryContext(tree / "foo/materials/c.mtlx", &cache).name == "foo");
    CHECK(findLibraryContext(outside, &cache).folder.empty());
    CHECK(findLibraryContext(outside, &cache).folder == findLibraryContext(outside).folder);
}

TEST_CASE("lint library context: the library folder is spelled as the file is, when dropping names gives it") {
    mxkit_test::TempTree tree;
    tree.write("libs/foo/foo_defs.mtlx", "<materialx version=\"1.39\">\n  <nodedef name=\"ND_foo_float\" node=\"foo\">"
                                         "<output name=\"out\" type=\"float\"/></nodedef>\n</materialx>\n");
    tree.write("libs/foo/materials/m.mtlx", "<materialx version=\"1.39\"/>\n");
    tree.write("other/x.mtlx", "<materialx version=\"1.39\"/>\n");
    fs::path before = fs::current_path();
    fs::current_path(tree.root());
    CHECK(findLibraryContext("libs/foo/materials/m.mtlx").folder == fs::path("libs/foo"));
    CHECK(findLibraryContext("other/../libs/foo/materials/m.mtlx").folder == fs::path("other/../libs/foo"));
    // A ".." among the names to drop: the absolute, lexically normal folder instead.
    CHECK(findLibraryContext("libs/foo/materials/../materials/m.mtlx").folder ==
          fs::absolute("libs/foo").lexically_normal());
    CHECK(findLibraryContext("libs/foo/foo_defs.mtlx").folder == fs::path("libs/foo"));
    // One cache, several spellings: each file gets the folder spelled its own way.
    LibraryContextCache cache;
    CHECK(findLibraryContext("libs/foo/materials/m.mtlx", &cache).folder == fs::path("libs/foo"));
    CHECK(findLibraryContext(tree / "libs/foo/foo_defs.mtlx", &cache).folder ==
          fs::absolute(tree / "libs/foo").lexically_normal());
    CHECK(findLibraryContext("other/../libs/foo/foo_defs.mtlx", &cache).folder == fs::path("other/../libs/foo"));
    CHECK(findLibraryContext("libs/foo/materials/../materials/m.mtlx", &cache).folder ==
          fs::absolute("libs/foo").lexically_normal());
    // The library's own file, given so, is linted from the read its library set made with that spelling.
    LintOptions options;
    options.useConfig = false;
    options.useDefaultLibraries = false;
    Linter linter(options);
    FileLint lint = linter.lintFile("other/../libs/foo/foo_defs.mtlx");
    CHECK_FALSE(lint.fatal);
    CHECK(sharedLibraryRead("other/../libs/foo/foo_defs.mtlx", options.load.limits));
    fs::current_path(before);
}

TEST_CASE("lint lintFiles: the order of the files whatever the threads - a fatal file in its place") {
    mxkit_test::TempTree tree;
    std::vector<fs::path> files;
    for (int i = 0; i < 12; ++i)
        files.push_back(tree.write("f" + std::to_string(i) + ".mtlx",
                                   "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <nope" + std::to_string(i) +
                                       " name=\"n" + std::to_string(i) + "\" type=\"float\"/>\n</materialx>\n"));
    LintOptions options;
    options.useConfig = false;
    Linter one(options);
    std::vector<FileLint> sequential = one.lintFiles(files, 1);
    Linter four(options);
    std::size_t progressCalls = 0;
    std::vector<FileLint> parallel = four.lintFiles(files, 4, [&](std::size_t done, const fs::path&) {
        ++progressCalls;
        CHECK(done == progressCalls);  // one call at a time, counting up
    });
    CHECK(progressCalls == files.size());
    REQUIRE(parallel.size() == files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        REQUIRE(parallel[i].findings.size() == sequential[i].findings.size());
        REQUIRE(parallel[i].findings.size() == 1);
        CHECK(parallel[i].findings[0].diagnostic.code == "spec/unknown-node");
        CHECK(parallel[i].findings[0].element == "n" + std::to_string(i));
    }

    // A configuration that cannot be read makes the lint of the files below it fatal.
    fs::path badConfig = tree.write("broken/.mxlint.json", "{ \"select\": [");
    fs::path underBad = tree.write("broken/x.mtlx", "<materialx version=\"1.39\"/>\n");
    LintOptions configured;
    Linter withConfig(configured);
    std::vector<fs::path> mixed{files[0], files[1], underBad, files[2]};
    std::vector<FileLint> results = withConfig.lintFiles(mixed, 2);
    REQUIRE(results.size() == 4);
    CHECK_FALSE(results[0].fatal);
    CHECK_FALSE(results[1].fatal);
    CHECK(results[0].findings.size() == 1);
    CHECK(results[1].findings.size() == 1);
    REQUIRE(results[2].fatal);
    CHECK(results[2].fatal->code == "config/syntax");
    CHECK(results[2].fatal->location.path() == badConfig.string());
    CHECK_FALSE(results[3].fatal);
    CHECK(results[3].findings.size() == 1);
}

TEST_CASE("isNonNodeCategory: definitions, ports and document structure are not nodes, node categories are") {
    for (const char* c : {"input", "output", "token", "parameter", "nodedef", "nodegraph", "implementation", "typedef",
                          "member", "unittypedef", "unitdef", "unit", "geompropdef", "targetdef", "attributedef",
                          "look", "lookgroup", "materialassign", "visibility", "propertyset", "propertysetassign",
                          "propertyassign", "property", "variantset", "variant", "variantassign", "collection",
                          "geominfo", "geomprop", "backdrop", "comment", "generic", "newline", "material",
                          "shaderref", "bindinput", "bindparam", "bindtoken", "override", "materialinherit",
                          "xi:include", "xinclude:include"}) {
        INFO(std::string(c));
        CHECK(mxkit::isNonNodeCategory(c));
    }
    for (const char* c : {"add", "image", "constant", "surfacematerial", "standard_surface", "inputs", "outputs",
                          "looks", "", "include", "studio:tint", "nodedefs", "propertysetassignx"}) {
        INFO(std::string(c));
        CHECK_FALSE(mxkit::isNonNodeCategory(c));
    }
}

TEST_CASE("LintContext::shared: one object per type, made on first use and kept") {
    lint::LintContext context;
    struct Counter {
        int n = 0;
    };
    context.shared<Counter>().n += 2;
    context.shared<Counter>().n += 3;
    CHECK(context.shared<Counter>().n == 5);
    CHECK(&context.shared<Counter>() == &context.shared<Counter>());
    CHECK(context.shared<std::string>().empty());  // another type, another object
}
