#pragma once
// JUnit XML, as CI systems read test results (GitLab's `artifacts:reports:junit`, Jenkins, GitHub test
// reporters): <testsuites> of <testsuite>s of <testcase>s, each passed or holding a <failure>. Written by
// mxlint --format junit (a test case per file linted) and mxeval --test --junit (a test case per test).
// tests/data/report/junit.xsd is the subset of the format written here.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mxkit::lint {

struct JUnitCase {
    std::string name, classname;
    std::string file;        // the file attribute, when not empty
    std::uint32_t line = 0;  // the line attribute, when not 0
    double seconds = 0;
    struct Failure {
        std::string message, type, text;
    };
    std::optional<Failure> failure;
    std::string systemOut;  // what passed but is worth showing (warnings)
};

struct JUnitSuite {
    std::string name;
    std::vector<JUnitCase> cases;
    double seconds = 0;
};

// The document, with totals on each suite and on <testsuites name="`name`">.
std::string formatJUnit(const std::string& name, const std::vector<JUnitSuite>& suites);

}  // namespace mxkit::lint
