// Every fixture under tests/data/lint/<family>/ is linted; its findings must be exactly the ones written in
// its `<!-- expect: RULE[, RULE] -->` comments, each on the line above the line it is about. Files under a
// support/ folder are helpers that fixtures include; they are not fixtures themselves. A fixture that needs
// --target (the coverage rules) names the targets in a `<!-- fixture-targets: T[, T] -->` comment.
// Folder fixtures (a library tree, for the layout rules) are fixtures file by file: each file of the tree
// holds the expectations about itself.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "mxkit/lint/linter.h"

namespace fs = std::filesystem;
using namespace mxkit;
using namespace mxkit::lint;

namespace {

fs::path lintData() { return fs::path(MXKIT_TEST_DATA) / "lint"; }

std::vector<fs::path> fixtures() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(lintData())) {
        if (!entry.is_regular_file() || entry.path().extension() != ".mtlx") continue;
        std::string relative = entry.path().lexically_relative(lintData()).generic_string();
        if (relative.find("support/") != std::string::npos) continue;
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// (line, rule) pairs, as a multiset.
using Expectations = std::multiset<std::pair<unsigned, std::string>>;

Expectations expectationsOf(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string line;
    Expectations expected;
    std::vector<std::string> pending;
    unsigned number = 0;
    while (std::getline(in, line)) {
        ++number;
        std::size_t at = line.find("<!-- expect:");
        if (at != std::string::npos) {
            std::string list = line.substr(at + 12, line.find("-->", at) - at - 12);
            std::stringstream items(list);
            std::string item;
            while (std::getline(items, item, ',')) {
                item.erase(0, item.find_first_not_of(" \t"));
                item.erase(item.find_last_not_of(" \t") + 1);
                if (!item.empty()) pending.push_back(item);
            }
            continue;
        }
        for (const std::string& rule : pending) expected.emplace(number, rule);
        pending.clear();
    }
    return expected;
}

// The targets a `<!-- fixture-targets: ... -->` comment asks for; empty without one.
std::vector<std::string> targetsOf(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string line;
    std::vector<std::string> targets;
    while (std::getline(in, line)) {
        std::size_t at = line.find("<!-- fixture-targets:");
        if (at == std::string::npos) continue;
        std::stringstream items(line.substr(at + 21, line.find("-->", at) - at - 21));
        std::string item;
        while (std::getline(items, item, ',')) {
            item.erase(0, item.find_first_not_of(" \t"));
            item.erase(item.find_last_not_of(" \t") + 1);
            if (!item.empty()) targets.push_back(item);
        }
    }
    return targets;
}

std::string describe(const Expectations& e) {
    std::string out;
    for (const auto& [line, rule] : e) out += "  line " + std::to_string(line) + ": " + rule + "\n";
    return out.empty() ? "  (none)\n" : out;
}

}  // namespace

TEST_CASE("lint fixtures: findings are exactly the expectations") {
    std::vector<fs::path> files = fixtures();
    REQUIRE(files.size() > 30);
    LintOptions options;
    options.useConfig = false;
    options.environmentSearchPath = false;
    Linter linter(options);
    for (const fs::path& file : files) {
        CAPTURE(file.string());
        std::vector<std::string> targets = targetsOf(file);
        std::optional<Linter> withTargets;
        if (!targets.empty()) {
            LintOptions targeted = options;
            targeted.targets = targets;
            withTargets.emplace(targeted);
        }
        FileLint result = (withTargets ? *withTargets : linter).lintFile(file);
        REQUIRE_FALSE(result.fatal);
        Expectations found;
        std::error_code ec;
        for (const Finding& f : result.findings)
            if (fs::equivalent(f.diagnostic.location.path(), file, ec)) found.emplace(f.diagnostic.location.line, f.diagnostic.code);
        Expectations expected = expectationsOf(file);
        CHECK_MESSAGE(found == expected, "expected:\n" << describe(expected) << "found:\n" << describe(found));
    }
}

TEST_CASE("lint fixtures: every rule has one") {
    std::set<std::string> expected;
    for (const fs::path& file : fixtures())
        for (const auto& [line, rule] : expectationsOf(file)) expected.insert(rule);
    // xml/empty and xml/unreadable cannot hold an expectation comment: tests/cli/test_mxlint_read.sh and
    // test_mxlint.sh cover them.
    for (const Rule* rule : allRules()) {
        if (rule->id == "xml/empty" || rule->id == "xml/unreadable") continue;
        // lint/stale-baseline is about a baseline file: test_lint.cpp and tests/cli/test_mxlint_paths.sh cover it.
        if (rule->id == "lint/stale-baseline") continue;
        // The package/ rules check package folders, not files: tests/unit/test_lint_package.cpp covers them.
        if (rule->family() == "package") continue;
        CHECK_MESSAGE(expected.count(std::string(rule->id)), "no fixture expects " << rule->id);
    }
}
