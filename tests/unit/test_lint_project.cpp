// The project root and the paths keyed on it (baselines, SARIF, GitLab, JUnit), which files a run lints
// (exclude globs, hidden entries), and the formats built on them.

#include <doctest/doctest.h>

#include <filesystem>
#include <regex>

#include <nlohmann/json.hpp>

#include "mxkit/lint/baseline.h"
#include "mxkit/lint/project.h"
#include "mxkit/lint/report.h"
#include "mxkit/lint/report_junit.h"
#include "temp_tree.h"

namespace fs = std::filesystem;
using namespace mxkit;
using namespace mxkit::lint;

namespace {

Finding at(const std::string& file, std::uint32_t line, std::string rule = "spec/unknown-node",
           Severity severity = Severity::Error, std::string message = "no nodedef 'x'") {
    Finding f;
    f.diagnostic.code = std::move(rule);
    f.diagnostic.severity = severity;
    f.diagnostic.message = std::move(message);
    f.diagnostic.location.file = std::make_shared<std::string>(file);
    f.diagnostic.location.line = line;
    f.diagnostic.location.column = line ? 5 : 0;
    f.element = "NG_a/n1";
    return f;
}

// Runs the block with the working folder set to `folder`, restoring it afterwards.
class InFolder {
public:
    explicit InFolder(const fs::path& folder) : before_(fs::current_path()) { fs::current_path(folder); }
    ~InFolder() { fs::current_path(before_); }

private:
    fs::path before_;
};

}  // namespace

TEST_CASE("lint project paths: every spelling of a file is the same project path") {
    mxkit_test::TempTree tree;
    tree.write("libraries/bxdf/a.mtlx", "<materialx/>");
    InFolder here(tree.root());
    ProjectPaths paths(fs::current_path());
    for (const std::string& spelling : std::vector<std::string>{"libraries/bxdf/a.mtlx", "./libraries/bxdf/a.mtlx", "libraries//bxdf/./a.mtlx",
                                 "libraries/x/../bxdf/a.mtlx", (tree.root() / "libraries/bxdf/a.mtlx").string()}) {
        CAPTURE(spelling);
        CHECK(paths(spelling) == "libraries/bxdf/a.mtlx");
    }
    // Outside the root: absolute, with '/'.
    CHECK(paths("/elsewhere/./b.mtlx") == "/elsewhere/b.mtlx");
}

TEST_CASE("lint project root: .mxlint.json, else the git top level, else the working folder") {
    mxkit_test::TempTree tree;
    tree.write("repo/.git/HEAD", "ref: refs/heads/main\n");
    tree.write("repo/sub/deeper/x.mtlx", "<materialx/>");
    {
        InFolder here(tree / "repo/sub/deeper");
        ProjectRoot root = findProjectRoot(std::nullopt, true);
        CHECK(root.folder == (tree / "repo").lexically_normal());
        CHECK(root.origin == "git");
    }
    tree.write("repo/sub/.mxlint.json", "{}");
    {
        InFolder here(tree / "repo/sub/deeper");
        CHECK(findProjectRoot(std::nullopt, true).folder == (tree / "repo/sub").lexically_normal());
        // --no-config: the configuration file does not make the root.
        CHECK(findProjectRoot(std::nullopt, false).folder == (tree / "repo").lexically_normal());
        // --config FILE: its folder.
        CHECK(findProjectRoot(tree / "repo/sub/deeper/../../cfg.json", true).folder == (tree / "repo").lexically_normal());
    }
    tree.write("plain/y.mtlx", "<materialx/>");
    {
        InFolder here(tree / "plain");
        ProjectRoot root = findProjectRoot(std::nullopt, true);
        CHECK(root.folder == (tree / "plain").lexically_normal());
        CHECK(root.origin == "working folder");
    }
}

TEST_CASE("lint baseline: keyed on the project path, stale entries reported, written baselines pruned") {
    mxkit_test::TempTree tree;
    InFolder here(tree.root());
    ProjectPaths paths(fs::current_path());
    std::vector<Finding> written{at("./lib/a.mtlx", 10), at("lib/b.mtlx", 3, "spec/missing-version", Severity::Warning, "no version")};
    BaselineResult read = parseBaseline(formatBaseline(written, paths), tree / "baseline.json");
    REQUIRE(read.baseline);
    CHECK(read.baseline->entries[0].file == "lib/a.mtlx");
    // Entry lines point into the baseline file, for the stale finding's location.
    CHECK(read.baseline->entries[0].line == 4);
    CHECK(read.baseline->entries[1].line > read.baseline->entries[0].line);

    // The same finding, spelt absolutely, is hidden; b.mtlx's finding is gone: its entry is stale, but only
    // when b.mtlx was linted.
    std::vector<Finding> now{at((tree / "lib/a.mtlx").string(), 12)};
    BaselineMatch match = applyBaseline(*read.baseline, now, paths, {"lib/a.mtlx", "lib/b.mtlx"});
    CHECK(match.kept.empty());
    CHECK(match.hidden == 1);
    REQUIRE(match.stale.size() == 1);
    CHECK(match.stale[0].file == "lib/b.mtlx");
    CHECK(applyBaseline(*read.baseline, now, paths, {"lib/a.mtlx"}).stale.empty());
    std::vector<Finding> stale = staleBaselineFindings(*read.baseline, match.stale, Severity::Warning);
    REQUIRE(stale.size() == 1);
    CHECK(stale[0].diagnostic.code == "lint/stale-baseline");
    CHECK(stale[0].diagnostic.location.line == read.baseline->entries[1].line);
    CHECK(stale[0].diagnostic.message.find("lib/b.mtlx [spec/missing-version]") != std::string::npos);

    // Rewriting after linting a.mtlx alone keeps b.mtlx's entry; after linting both, drops it.
    nlohmann::json kept = nlohmann::json::parse(formatBaseline(now, paths, &*read.baseline, {"lib/a.mtlx"}));
    CHECK(kept["findings"].size() == 2);
    nlohmann::json pruned = nlohmann::json::parse(formatBaseline(now, paths, &*read.baseline, {"lib/a.mtlx", "lib/b.mtlx"}));
    REQUIRE(pruned["findings"].size() == 1);
    CHECK(pruned["findings"][0]["file"] == "lib/a.mtlx");
}

TEST_CASE("lint exclude globs: a name anywhere, or a path from the root") {
    CHECK(excludedBy({"build"}, "build"));
    CHECK(excludedBy({"build"}, "sub/build/x.mtlx"));
    CHECK_FALSE(excludedBy({"build"}, "builds/x.mtlx"));
    CHECK(excludedBy({"*_old.mtlx"}, "lib/a_old.mtlx"));
    CHECK(excludedBy({"vendor/**"}, "vendor"));
    CHECK(excludedBy({"vendor/**"}, "vendor/a/b.mtlx"));
    CHECK_FALSE(excludedBy({"vendor/**"}, "lib/vendor/b.mtlx"));
    CHECK(excludedBy({"**/vendor/*.mtlx"}, "lib/vendor/b.mtlx"));
    CHECK_FALSE(excludedBy({}, "a.mtlx"));
}

TEST_CASE("lint collectFiles: hidden entries and exclude globs are skipped, a missing path is an error") {
    mxkit_test::TempTree tree;
    tree.write("a.mtlx", "<materialx/>");
    tree.write(".hidden/b.mtlx", "<materialx/>");
    tree.write("sub/.c.mtlx", "<materialx/>");
    tree.write("sub/d.mtlx", "<materialx/>");
    tree.write("old/e.mtlx", "<materialx/>");
    CollectOptions options;
    options.root = tree.root();
    options.exclude = {"old"};
    Collected found = collectFiles({tree.root().string()}, options);
    REQUIRE_FALSE(found.error);
    REQUIRE(found.files.size() == 2);
    CHECK(found.files[0].filename() == "a.mtlx");
    CHECK(found.files[1].filename() == "d.mtlx");
    // Named explicitly, a hidden file is linted; an excluded one is not.
    Collected named = collectFiles({(tree / ".hidden/b.mtlx").string(), (tree / "old/e.mtlx").string()}, options);
    REQUIRE(named.files.size() == 1);
    CHECK(named.files[0].filename() == "b.mtlx");
    // A configuration's exclude, relative to its folder.
    tree.write("sub/.mxlint.json", "{\"exclude\": [\"d.mtlx\"]}");
    options.exclude.clear();
    options.configFor = [](const fs::path& p) {
        std::optional<fs::path> file = findConfig(p);
        return file ? readConfig(*file) : ConfigResult{};
    };
    Collected configured = collectFiles({(tree / "sub").string()}, options);
    CHECK(configured.files.empty());
    tree.write("sub/.mxlint.json", "{\"exclude\": \"d.mtlx\"}");
    Collected bad = collectFiles({(tree / "sub").string()}, options);
    REQUIRE(bad.error);
    CHECK(bad.error->message.find("'exclude' must be a list of strings") != std::string::npos);
    Collected missing = collectFiles({(tree / "nope").string()}, CollectOptions{});
    REQUIRE(missing.error);
    CHECK(missing.error->message.find("does not exist") != std::string::npos);
}

TEST_CASE("lint SARIF: percent-encoded URIs under the project root, file:// elsewhere, a region on every result") {
    LintReport report;
    report.root = "/proj";
    report.files = {"/proj/lib/edge #1 ä.mtlx"};
    report.findings = {at("/proj/lib/edge #1 ä.mtlx", 4), at("/proj/lib/edge #1 ä.mtlx", 0, "xml/empty"),
                       at("/other/x y.mtlx", 2)};
    nlohmann::json sarif = nlohmann::json::parse(formatReport(report, ReportFormat::Sarif));
    const nlohmann::json& run = sarif["runs"][0];
    CHECK(run["originalUriBaseIds"]["PROJECTROOT"]["uri"] == "file:///proj/");
    const nlohmann::json& first = run["results"][0]["locations"][0]["physicalLocation"];
    CHECK(first["artifactLocation"]["uri"] == "lib/edge%20%231%20%C3%A4.mtlx");
    CHECK(first["artifactLocation"]["uriBaseId"] == "PROJECTROOT");
    // A finding about the whole file is shown at its first line.
    CHECK(run["results"][1]["locations"][0]["physicalLocation"]["region"]["startLine"] == 1);
    const nlohmann::json& outside = run["results"][2]["locations"][0]["physicalLocation"]["artifactLocation"];
    CHECK(outside["uri"] == "file:///other/x%20y.mtlx");
    CHECK_FALSE(outside.contains("uriBaseId"));
    CHECK(run["artifacts"][0]["location"]["uri"] == "lib/edge%20%231%20%C3%A4.mtlx");
    for (const nlohmann::json& rule : run["tool"]["driver"]["rules"]) {
        CAPTURE(rule["id"]);
        REQUIRE(rule.contains("helpUri"));
        std::string family = rule["id"].get<std::string>().substr(0, rule["id"].get<std::string>().find('/'));
        CHECK(std::regex_search(rule["helpUri"].get<std::string>(), std::regex("^file:///.*/docs/rules/" + family + "\\.md#")));
    }
}

TEST_CASE("lint GitLab Code Quality and JUnit reports") {
    LintReport report;
    report.root = "/proj";
    report.files = {"/proj/a.mtlx", "/proj/b.mtlx", "/proj/c.mtlx"};
    report.findings = {at("/proj/a.mtlx", 4), at("/proj/a.mtlx", 9), at("/proj/b.mtlx", 2, "spec/missing-version", Severity::Warning, "no version & <x>")};
    nlohmann::json gitlab = nlohmann::json::parse(formatReport(report, ReportFormat::Gitlab));
    REQUIRE(gitlab.size() == 3);
    CHECK(gitlab[0]["check_name"] == "spec/unknown-node");
    CHECK(gitlab[0]["severity"] == "major");
    CHECK(gitlab[2]["severity"] == "minor");
    CHECK(gitlab[0]["location"]["path"] == "a.mtlx");
    CHECK(gitlab[0]["location"]["lines"]["begin"] == 4);
    // Two identical findings in one file still have fingerprints of their own; a finding's fingerprint
    // does not change when it moves to another line.
    CHECK(gitlab[0]["fingerprint"] != gitlab[1]["fingerprint"]);
    LintReport moved = report;
    moved.findings[0].diagnostic.location.line = 40;
    CHECK(nlohmann::json::parse(formatReport(moved, ReportFormat::Gitlab))[0]["fingerprint"] == gitlab[0]["fingerprint"]);

    std::string junit = formatReport(report, ReportFormat::Junit);
    CHECK(junit.find("<testsuites name=\"mxlint\" tests=\"3\" failures=\"1\"") != std::string::npos);
    CHECK(junit.find("<testcase name=\"a.mtlx\" classname=\"mxlint\" file=\"a.mtlx\" line=\"4\"") != std::string::npos);
    CHECK(junit.find("<failure message=\"2 error(s); the first: no nodedef 'x' [spec/unknown-node]\" type=\"spec/unknown-node\">") != std::string::npos);
    CHECK(junit.find("no version &amp; &lt;x&gt;") != std::string::npos);
    CHECK(junit.find("<testcase name=\"c.mtlx\" classname=\"mxlint\" file=\"c.mtlx\" time=\"0.000\"/>") != std::string::npos);
}

TEST_CASE("JUnit writer: escapes what XML cannot hold") {
    JUnitCase c;
    c.name = "a\"b<c>&\x01";
    c.classname = "k";
    std::string xml = formatJUnit("s", {JUnitSuite{"suite", {c}, 0.5}});
    CHECK(xml.find("name=\"a&quot;b&lt;c&gt;&amp;?\"") != std::string::npos);
    CHECK(xml.find("time=\"0.500\"") != std::string::npos);
}
